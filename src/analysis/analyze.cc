#include "analysis/analyze.h"

#include <chrono>
#include <functional>
#include <sstream>

#include "base/errors.h"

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

namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

void CheckD(double d) {
  if (!(d >= 0.0 && d < 1.0)) {
    std::ostringstream text;
    text << "d (bound on the delay's rate of change): expected 0 <= d < 1, got " << d;
    throw InputError(text.str());
  }
}

// The report from the system (for the LMIs) and the methods that differ between a generic
// system and a fleet: the exact margin, its check, and the small-gain bound.
AnalysisReport AnalyzeWith(const DelaySystem& system, double d, const AnalysisOptions& options,
                           const std::function<DelayMarginResult()>& exact_margin,
                           const std::function<bool(const DelayMarginResult&)>& verify,
                           const std::function<SmallGainResult()>& small_gain) {
  const auto start = Clock::now();
  AnalysisReport report;
  report.state_dimension = system.size();
  report.d = d;
  report.spectral_abscissa = SpectralAbscissa(system);
  const bool unstable = !StableWithoutDelay(system);
  if (options.exact) {
    const auto exact_start = Clock::now();
    report.exact_margin = exact_margin();
    if (!unstable && options.verify_margin &&
        report.exact_margin.status == DelayMarginStatus::kFound) {
      report.margin_verified = verify(report.exact_margin);
    }
    report.bound_seconds.exact = SecondsSince(exact_start);
  } else {
    report.exact_margin.spectral_abscissa = report.spectral_abscissa;
    if (unstable) {
      report.exact_margin.status = DelayMarginStatus::kUnstableWithoutDelay;
      report.exact_margin.tau_s = 0.0;
    }
  }
  TmaxOptions tmax = options.tmax;
  if (report.exact_margin.status == DelayMarginStatus::kFound) {
    tmax.upper_bound_s = report.exact_margin.tau_s;
  }
  auto timed = [](std::optional<double>* seconds, const auto& f) {
    const auto bound_start = Clock::now();
    auto value = f();
    *seconds = SecondsSince(bound_start);
    return value;
  };
  if (options.theorem1) {
    report.theorem1 = timed(&report.bound_seconds.theorem1,
                            [&] { return FindTmax(system, DelayLmi::kTheorem1, d, tmax); });
  }
  if (options.theorem2) {
    report.theorem2 = timed(&report.bound_seconds.theorem2,
                            [&] { return FindTmax(system, DelayLmi::kTheorem2, d, tmax); });
  }
  if (options.wirtinger) {
    report.wirtinger = timed(&report.bound_seconds.wirtinger,
                             [&] { return FindTmax(system, DelayLmi::kWirtinger, d, tmax); });
  }
  if (options.smallgain) report.smallgain = timed(&report.bound_seconds.smallgain, small_gain);

  bool any_run = false, all_certified = true, any_failed = false;
  for (const auto* result : {&report.theorem1, &report.theorem2, &report.wirtinger}) {
    if (!result->has_value()) continue;
    any_run = true;
    all_certified = all_certified && (*result)->status == TmaxStatus::kCertified;
    any_failed = any_failed || (*result)->status == TmaxStatus::kSolverFailed;
  }
  if (report.smallgain.has_value()) {
    any_run = true;
    all_certified = all_certified && report.smallgain->status == SmallGainStatus::kCertified;
    any_failed = any_failed || report.smallgain->status == SmallGainStatus::kSolverFailed;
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
  report.seconds = SecondsSince(start);
  return report;
}

}  // namespace

AnalysisReport Analyze(const DelaySystem& system, double d, const AnalysisOptions& options) {
  ValidateDelaySystem(system, "delay system");
  CheckD(d);
  return AnalyzeWith(
      system, d, options, [&] { return ExactDelayMargin(system, options.margin); },
      [&](const DelayMarginResult& margin) {
        const double tau = margin.tau_s;
        return RightmostRoot(system, (1.0 - 1e-3) * tau).real() < 0.0 &&
               RightmostRoot(system, (1.0 + 1e-3) * tau).real() > 0.0;
      },
      [&] { return SmallGainTmax(system, options.small_gain); });
}

AnalysisReport AnalyzeFleet(const Topology& topology, const Gains& gains, double d,
                            const AnalysisOptions& options) {
  CheckD(d);
  const DelaySystem system = ReducedConsensusSystem(topology, gains);
  return AnalyzeWith(
      system, d, options, [&] { return ExactConsensusMargin(topology, gains, options.margin); },
      [&](const DelayMarginResult& margin) {
        return VerifyConsensusMargin(topology, gains, margin);
      },
      [&] { return SmallGainTmax(topology, gains, options.small_gain); });
}

}  // namespace formation
