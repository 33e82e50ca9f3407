// `formation design` as a library call: its flags (as text, checked here with the flag's name in
// every message), the design (gain_design.h) and the optional copy of the model with the
// designed gains, shared by the CLI and the Python binding.
#ifndef FORMATION_SRC_DESIGN_DESIGN_REQUEST_H_
#define FORMATION_SRC_DESIGN_DESIGN_REQUEST_H_

#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "design/design_report.h"
#include "design/gain_design.h"
#include "fleet/model.h"

namespace formation {

// The flags of `formation design`, as typed (defaults are the CLI's).
struct DesignRequest {
  std::string model;  // a fleet file's path (the CLI resolves shipped names first)
  std::string d;      // empty: the model's formation/delay_rate_bound
  std::string min_decay = "0.15";
  std::string gain_bounds = "0.05:20";
  std::string starts = "4";
  std::string seed = "1";
  std::string start_gains;  // empty: the model's
  std::string max_iterations = "300";
  std::string time_limit = "1200";
  std::string bound = "auto";  // theorem1 | smallgain | auto
  bool limited_memory = false;
  bool verbose = false;
  std::string write_model;  // empty: none
};

// --bound auto: Theorem 1 (Ipopt on the LMI, O(n^6) per solve) up to this many drones, the
// small-gain certificate above.
inline constexpr int kAutoTheorem1MaxDrones = 6;

// Checks the flags against the fleet. Throws InputError naming the flag.
GainDesignOptions ToDesignOptions(const DesignRequest& request, const Fleet& fleet);

struct DesignOutcome {
  GainDesignOptions options;
  GainDesignResult result;
  DesignSubject subject;  // ToJson(result, options, subject) is what `design --json` prints
  bool designed = false;  // status designed_and_certified (the model copy is written then)
};

// Loads the model, checks every flag and --write-model (output_paths.h) before the design, designs,
// and writes the model copy when the design is certified. `progress` receives --verbose's lines.
DesignOutcome RunDesign(const DesignRequest& request,
                        std::function<void(const std::string&)> progress = nullptr);

}  // namespace formation

#endif  // FORMATION_SRC_DESIGN_DESIGN_REQUEST_H_
