// The domain verdict of an analysis for a given delay law: is this delay covered?
//
// For a law with peak T = max tau(t) and rate bound r >= |tau'(t)|, in this order:
//   unstable_without_delay  the analysis found the delay-free loop unstable;
//   certified_theorem1      r <= d (the report's Theorem 1 rate bound) and T <= its certified
//                           T_max (time-varying delay with tau' <= d);
//   certified_theorem2      T <= Theorem 2's certified T_max (any variation in [0, T]);
//   certified_smallgain     T <= the small-gain certificate's T (any variation in [0, T]);
//   stable_exact_margin     a constant delay T below the exact constant-delay margin, the margin
//                           computed and its check passed;
//   not_certified           otherwise (including every bound that was not run).
#ifndef FORMATION_SRC_ANALYSIS_DELAY_VERDICT_H_
#define FORMATION_SRC_ANALYSIS_DELAY_VERDICT_H_

#include <string>

#include "analysis/analyze.h"
#include "network.h"

namespace formation {

enum class DelayVerdict {
  kUnstableWithoutDelay,
  kCertifiedTheorem1,
  kCertifiedTheorem2,
  kCertifiedSmallGain,
  kStableExactMargin,
  kNotCertified,
};
std::string ToString(DelayVerdict verdict);

DelayVerdict Verdict(const AnalysisReport& report, const DelayLaw& law);

}  // namespace formation

#endif  // FORMATION_SRC_ANALYSIS_DELAY_VERDICT_H_
