#include "fleet/gains.h"

#include <cmath>
#include <sstream>

#include "base/errors.h"
#include "base/parse.h"

namespace formation {

Gains ParseGains(const std::string& text, const std::string& what) {
  return GainsFromValues(ParseNumberList(text, ',', what + " '" + text + "'"), what);
}

Gains GainsFromValues(const std::vector<double>& k, const std::string& what) {
  if (k.size() != 4) {
    throw InputError(what + ": expected four gains k1,k2,k3,k4, got " + std::to_string(k.size()));
  }
  for (int i = 0; i < 4; ++i) {
    if (!(k[i] > 0.0) || !std::isfinite(k[i])) {
      std::ostringstream value;
      value << k[i];
      throw InputError(what + ": gain k" + std::to_string(i + 1) +
                       " must be a finite number > 0, got " + value.str());
    }
  }
  return Gains{k[0], k[1], k[2], k[3]};
}

}  // namespace formation
