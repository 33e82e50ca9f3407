// The stability analysis the CLI reports (`formation analyze`): for a delay system (the reduced
// formation loop, delay_system.h, or any {"A", "B"} system) at delay-derivative bound d:
//
//   spectral_abscissa   max Re eig(A + B), the delay-free loop (stable iff < 0);
//   exact_margin_s      first constant delay at which a root reaches the imaginary axis
//                       (delay_margin.h), checked by the pseudospectral spectrum at
//                       (1 -+ 1e-3) tau* (stable below, unstable above);
//   theorem1_tmax_s     largest certified T of Theorem 1 at d (time-varying delay, tau' <= d);
//   theorem2_tmax_s     the same for Theorem 2 (any time-varying delay in [0, T]);
//   wirtinger_tmax_s    largest certified constant delay of the Wirtinger LMI (lmi.h);
//
// each T_max with its status (tmax.h). The exact margin is an upper bound for all three and closes
// their brackets. Overall status, in this order:
//   unstable_without_delay  !StableWithoutDelay: spectral abscissa >= 0 up to rounding (every
//                           T_max 0, no SDP solved);
//   margin_check_failed     the pseudospectral check disagrees with the sweep's margin;
//   solver_failed           some LMI search had CSDP fail on every trial;
//   certified               every LMI that was run certified a positive T_max;
//   not_certified           otherwise.
#ifndef FORMATION_SRC_ANALYSIS_ANALYZE_H_
#define FORMATION_SRC_ANALYSIS_ANALYZE_H_

#include <optional>
#include <string>

#include "analysis/delay_margin.h"
#include "analysis/delay_system.h"
#include "analysis/tmax.h"

namespace formation {

enum class AnalysisStatus {
  kCertified,
  kNotCertified,
  kSolverFailed,
  kMarginCheckFailed,
  kUnstableWithoutDelay,
};
std::string ToString(AnalysisStatus status);

struct AnalysisOptions {
  bool theorem1 = true;
  bool theorem2 = true;
  bool wirtinger = true;      // the largest SDP: 2n(2n+1)/2 + n(n+1) variables
  bool verify_margin = true;  // pseudospectral check, O((17 n)^3)
  TmaxOptions tmax;           // tolerance etc.; upper_bound_s is set from the exact margin
  DelayMarginOptions margin;
};

struct AnalysisReport {
  int state_dimension = 0;
  double d = 0.0;
  double spectral_abscissa = 0.0;
  DelayMarginResult exact_margin;
  std::optional<bool> margin_verified;                      // unset when not checked
  std::optional<TmaxResult> theorem1, theorem2, wirtinger;  // unset when not run
  AnalysisStatus status = AnalysisStatus::kNotCertified;
  double seconds = 0.0;
};

// Preconditions: ValidateDelaySystem (InputError); 0 <= d < 1 (InputError naming d).
AnalysisReport Analyze(const DelaySystem& system, double d, const AnalysisOptions& options = {});

}  // namespace formation

#endif  // FORMATION_SRC_ANALYSIS_ANALYZE_H_
