// The formation/* custom fields of one compiled model (<custom><numeric>/<text>, models/README.md),
// read by name; every message names the file and the field. The loader's modules share it.
#ifndef FORMATION_SRC_FLEET_CUSTOM_FIELDS_H_
#define FORMATION_SRC_FLEET_CUSTOM_FIELDS_H_

#include <mujoco/mujoco.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "base/errors.h"

namespace formation {

class CustomFields {
 public:
  CustomFields(const mjModel* model, const std::string& source) : m_(model), source_(source) {}

  const std::string& source() const { return source_; }
  std::string Field(const std::string& name) const { return "field '" + name + "'"; }
  [[noreturn]] void Fail(const std::string& name, const std::string& what) const {
    throw InputError(source_ + ": custom " + Field(name) + ": " + what);
  }

  std::optional<std::string> Text(const std::string& name) const {
    const int id = mj_name2id(m_, mjOBJ_TEXT, name.c_str());
    if (id < 0) return std::nullopt;
    return std::string(m_->text_data + m_->text_adr[id]);
  }
  std::string RequiredText(const std::string& name, const std::string& expected) const {
    auto text = Text(name);
    if (!text) {
      throw InputError(source_ + ": missing <custom><text name=\"" + name + "\">: expected " +
                       expected);
    }
    return *text;
  }

  std::optional<std::vector<double>> Numeric(const std::string& name) const {
    const int id = mj_name2id(m_, mjOBJ_NUMERIC, name.c_str());
    if (id < 0) return std::nullopt;
    const mjtNum* data = m_->numeric_data + m_->numeric_adr[id];
    std::vector<double> values(data, data + m_->numeric_size[id]);
    for (double v : values) {
      if (!std::isfinite(v)) Fail(name, "expected finite numbers, got " + std::to_string(v));
    }
    return values;
  }
  std::vector<double> RequiredNumeric(const std::string& name, int size,
                                      const std::string& expected) const {
    auto values = Numeric(name);
    if (!values) {
      throw InputError(source_ + ": missing <custom><numeric name=\"" + name + "\">: expected " +
                       expected);
    }
    if (static_cast<int>(values->size()) != size) {
      Fail(name, "expected " + std::to_string(size) + " numbers (" + expected + "), got " +
                     std::to_string(values->size()));
    }
    return *values;
  }
  double Scalar(const std::string& name, double fallback) const {
    auto values = Numeric(name);
    if (!values) return fallback;
    if (values->size() != 1) {
      Fail(name, "expected one number, got " + std::to_string(values->size()));
    }
    return (*values)[0];
  }

 private:
  const mjModel* m_;
  std::string source_;
};

}  // namespace formation

#endif  // FORMATION_SRC_FLEET_CUSTOM_FIELDS_H_
