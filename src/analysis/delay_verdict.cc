#include "analysis/delay_verdict.h"

#include <optional>

namespace formation {
namespace {

// A T_max that counts: certified, else 0.
double Certified(const std::optional<TmaxResult>& result) {
  return result && result->status == TmaxStatus::kCertified ? result->t_max_s : 0.0;
}

}  // namespace

std::string ToString(DelayVerdict verdict) {
  switch (verdict) {
    case DelayVerdict::kUnstableWithoutDelay:
      return "unstable_without_delay";
    case DelayVerdict::kCertifiedTheorem1:
      return "certified_theorem1";
    case DelayVerdict::kCertifiedTheorem2:
      return "certified_theorem2";
    case DelayVerdict::kCertifiedSmallGain:
      return "certified_smallgain";
    case DelayVerdict::kStableExactMargin:
      return "stable_exact_margin";
    case DelayVerdict::kNotCertified:
      return "not_certified";
  }
  return "unknown";
}

DelayVerdict Verdict(const AnalysisReport& report, const DelayLaw& law) {
  if (report.status == AnalysisStatus::kUnstableWithoutDelay) {
    return DelayVerdict::kUnstableWithoutDelay;
  }
  const double peak = law.peak();
  if (law.rate_bound() <= report.d && peak <= Certified(report.theorem1)) {
    return DelayVerdict::kCertifiedTheorem1;
  }
  if (peak <= Certified(report.theorem2)) return DelayVerdict::kCertifiedTheorem2;
  if (report.smallgain && report.smallgain->status == SmallGainStatus::kCertified &&
      peak <= report.smallgain->t_max_s) {
    return DelayVerdict::kCertifiedSmallGain;
  }
  if (law.kind() == DelayLaw::Kind::kConstant && report.margin_verified.value_or(false) &&
      peak < report.exact_margin.tau_s) {
    return DelayVerdict::kStableExactMargin;
  }
  return DelayVerdict::kNotCertified;
}

}  // namespace formation
