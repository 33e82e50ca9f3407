// The baseline the design is measured against: random search over the same gain box for a given
// wall time (bench/design_bench.cc).
//
// Each sample k is log-uniform in [lo, hi]^4 (seeded, deterministic sequence). It is rejected when
// the decay rate is below min_decay (eigenvalues of the reduced A + B), pruned when its exact
// constant-delay margin (an upper bound on T_max) or one Theorem 1 solve at the best T so far
// shows it cannot beat the incumbent, and otherwise certified by the same CSDP bisection as the
// design (CertifyGains). The pruning only makes the baseline stronger for a given time.
#ifndef FORMATION_SRC_DESIGN_RANDOM_SEARCH_H_
#define FORMATION_SRC_DESIGN_RANDOM_SEARCH_H_

#include <cstdint>

#include "design/gain_design.h"

namespace formation {

struct RandomSearchOptions {
  double d = 0.5;
  double min_decay = 0.15;
  GainBounds bounds;
  double wall_s = 60.0;        // stops starting new samples after this long
  int max_samples = 1000000;   // or after this many
  std::uint64_t seed = 1;
  double tolerance_s = 1e-4;   // bisection tolerance of the certification
};

struct RandomSearchResult {
  bool found = false;          // some sample certified
  GainCertificate best;        // the best certified sample
  int samples = 0;
  int decay_rejected = 0;      // below min_decay
  int pruned = 0;              // could not beat the incumbent
  int certified = 0;           // full bisections run
  double wall_s = 0.0;
};

// Preconditions (std::invalid_argument): as DesignGains, wall_s > 0.
RandomSearchResult RandomSearchGains(const Topology& topology, const RandomSearchOptions& options);

}  // namespace formation

#endif  // FORMATION_SRC_DESIGN_RANDOM_SEARCH_H_
