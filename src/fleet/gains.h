// The protocol's four scalar gains (paper, eq. for u_i): k1 position consensus, k2 velocity
// consensus, k3 own-acceleration damping, k4 velocity tracking for informed drones.
#ifndef FORMATION_SRC_FLEET_GAINS_H_
#define FORMATION_SRC_FLEET_GAINS_H_

#include <array>
#include <string>
#include <vector>

namespace formation {

struct Gains {
  double k1 = 1.0;
  double k2 = 3.0;
  double k3 = 4.0;
  double k4 = 4.0;
  std::array<double, 4> AsArray() const { return {k1, k2, k3, k4}; }
};

// Parses "k1,k2,k3,k4": four finite, strictly positive numbers. Throws InputError naming
// `what` (e.g. "--gains") and what was expected.
Gains ParseGains(const std::string& text, const std::string& what);
// The same check for values already parsed (a model's custom field).
Gains GainsFromValues(const std::vector<double>& k, const std::string& what);

}  // namespace formation

#endif  // FORMATION_SRC_FLEET_GAINS_H_
