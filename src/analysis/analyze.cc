#include "analysis/analyze.h"

#include <chrono>
#include <sstream>

#include "errors.h"

namespace formation {

std::string ToString(AnalysisStatus status) {
  switch (status) {
    case AnalysisStatus::kCertified:
      return "certified";
    case AnalysisStatus::kNotCertified:
      return "not_certified";
    case AnalysisStatus::kSolverFailed:
      return "solver_failed";
    case AnalysisStatus::kMarginCheckFailed:
      return "margin_check_failed";
    case AnalysisStatus::kUnstableWithoutDelay:
      return "unstable_without_delay";
  }
  return "unknown";
}

AnalysisReport Analyze(const DelaySystem& system, double d, const AnalysisOptions& options) {
  ValidateDelaySystem(system, "delay system");
  if (!(d >= 0.0 && d < 1.0)) {
    std::ostringstream text;
    text << "d (bound on the delay's rate of change): expected 0 <= d < 1, got " << d;
    throw InputError(text.str());
  }
  const auto start = std::chrono::steady_clock::now();
  AnalysisReport report;
  report.state_dimension = system.size();
  report.d = d;
  report.spectral_abscissa = SpectralAbscissa(system);
  report.exact_margin = ExactDelayMargin(system, options.margin);

  const bool unstable = !StableWithoutDelay(system);
  if (!unstable && options.verify_margin &&
      report.exact_margin.status == DelayMarginStatus::kFound) {
    const double tau = report.exact_margin.tau_s;
    report.margin_verified = RightmostRoot(system, (1.0 - 1e-3) * tau).real() < 0.0 &&
                             RightmostRoot(system, (1.0 + 1e-3) * tau).real() > 0.0;
  }
  TmaxOptions tmax = options.tmax;
  if (report.exact_margin.status == DelayMarginStatus::kFound) {
    tmax.upper_bound_s = report.exact_margin.tau_s;
  }
  if (options.theorem1) report.theorem1 = FindTmax(system, DelayLmi::kTheorem1, d, tmax);
  if (options.theorem2) report.theorem2 = FindTmax(system, DelayLmi::kTheorem2, d, tmax);
  if (options.wirtinger) report.wirtinger = FindTmax(system, DelayLmi::kWirtinger, d, tmax);

  bool any_run = false, all_certified = true, any_failed = false;
  for (const auto* result : {&report.theorem1, &report.theorem2, &report.wirtinger}) {
    if (!result->has_value()) continue;
    any_run = true;
    all_certified = all_certified && (*result)->status == TmaxStatus::kCertified;
    any_failed = any_failed || (*result)->status == TmaxStatus::kSolverFailed;
  }
  if (unstable) {
    report.status = AnalysisStatus::kUnstableWithoutDelay;
  } else if (report.margin_verified.has_value() && !*report.margin_verified) {
    report.status = AnalysisStatus::kMarginCheckFailed;
  } else if (any_failed) {
    report.status = AnalysisStatus::kSolverFailed;
  } else if (any_run && all_certified) {
    report.status = AnalysisStatus::kCertified;
  } else {
    report.status = AnalysisStatus::kNotCertified;
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace formation
