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
//   smallgain_tmax_s    the rate-free small-gain certificate (small_gain.h): any tau(t) in [0, T],
//                       O(n^3) per frequency instead of the LMIs' O(n^6);
//   seconds             the wall time of each bound computed (theorem1, theorem2, wirtinger,
//                       smallgain, exact; the exact margin's with its check);
//
// each T_max with its status (tmax.h). The exact margin is an upper bound for all three and closes
// their brackets. Overall status, in this order:
//   unstable_without_delay  !StableWithoutDelay: spectral abscissa >= 0 up to rounding (every
//                           T_max 0, no SDP solved);
//   margin_check_failed     the pseudospectral check disagrees with the sweep's margin;
//   solver_failed           some LMI search had CSDP fail on every trial, or the small-gain
//                           test failed in LAPACK;
//   certified               every certificate that was run certified a positive T_max;
//   not_certified           otherwise.
#ifndef FORMATION_SRC_ANALYSIS_ANALYZE_H_
#define FORMATION_SRC_ANALYSIS_ANALYZE_H_

#include <optional>
#include <string>

#include "analysis/delay_margin.h"
#include "analysis/delay_system.h"
#include "analysis/small_gain.h"
#include "analysis/tmax.h"
#include "fleet/gains.h"
#include "fleet/graph.h"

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
  bool smallgain = true;      // small_gain.h
  bool exact = true;          // the exact constant-delay margin (else no bracket for the LMIs)
  bool verify_margin = true;  // its check: pseudospectral, O((17 n)^3); fleets: see AnalyzeFleet
  TmaxOptions tmax;           // tolerance etc.; upper_bound_s is set from the exact margin
  DelayMarginOptions margin;
  SmallGainOptions small_gain;
};

// Wall time of each bound, unset when not computed.
struct BoundSeconds {
  std::optional<double> theorem1, theorem2, wirtinger, smallgain, exact;
};

struct AnalysisReport {
  int state_dimension = 0;
  double d = 0.0;
  double spectral_abscissa = 0.0;
  DelayMarginResult exact_margin;
  std::optional<bool> margin_verified;                      // unset when not checked
  std::optional<TmaxResult> theorem1, theorem2, wirtinger;  // unset when not run
  std::optional<SmallGainResult> smallgain;                 // unset when not run
  AnalysisStatus status = AnalysisStatus::kNotCertified;
  double seconds = 0.0;
  BoundSeconds bound_seconds;
};

// Preconditions: ValidateDelaySystem (InputError); 0 <= d < 1 (InputError naming d).
AnalysisReport Analyze(const DelaySystem& system, double d, const AnalysisOptions& options = {});

// The formation loop of `topology` with `gains` (its reduced system, delay_system.h), with the
// methods that scale: the exact margin from the n x n characteristic matrix, checked by
// VerifyConsensusMargin (delay_margin.h) instead of the pseudospectral spectrum, and the
// small-gain bound on n x n frequency responses. Preconditions: those of ReducedConsensusSystem
// (std::invalid_argument), 0 <= d < 1 (InputError).
AnalysisReport AnalyzeFleet(const Topology& topology, const Gains& gains, double d,
                            const AnalysisOptions& options = {});

}  // namespace formation

#endif  // FORMATION_SRC_ANALYSIS_ANALYZE_H_
