#include "analysis/delay_verdict.h"

#include <gtest/gtest.h>

#include "delay_systems.h"

namespace formation {
namespace {

TmaxResult Certified(double t_max_s) {
  TmaxResult result;
  result.status = TmaxStatus::kCertified;
  result.t_max_s = t_max_s;
  return result;
}

// A report with Theorem 1 (d = 0.5) certified to 0.3, Theorem 2 to 0.2, the small-gain bound to
// 0.25, exact margin 0.4 (checked).
AnalysisReport Report() {
  AnalysisReport report;
  report.d = 0.5;
  report.status = AnalysisStatus::kCertified;
  report.theorem1 = Certified(0.3);
  report.theorem2 = Certified(0.2);
  report.exact_margin.status = DelayMarginStatus::kFound;
  report.exact_margin.tau_s = 0.4;
  report.margin_verified = true;
  report.smallgain = SmallGainResult{};
  report.smallgain->status = SmallGainStatus::kCertified;
  report.smallgain->t_max_s = 0.25;
  return report;
}

DelayVerdict VerdictFor(const AnalysisReport& report, const std::string& law) {
  return Verdict(report, ParseDelayLaw(law, "test"));
}

TEST(DelayVerdictTest, EachBoundDecidesWhatItCovers) {
  const AnalysisReport report = Report();
  // sin2:0.25 (default rate 2 rad/s): |tau'| <= 0.5 = d and 0.25 <= 0.3.
  EXPECT_EQ(VerdictFor(report, "sin2:0.25"), DelayVerdict::kCertifiedTheorem1);
  // Faster than d: Theorem 1 does not apply, Theorem 2 (any variation) does.
  EXPECT_EQ(VerdictFor(report, "random:0.15:5:1"), DelayVerdict::kCertifiedTheorem2);
  // Past Theorem 2, within the small-gain bound (also any variation).
  EXPECT_EQ(VerdictFor(report, "random:0.24:5:1"), DelayVerdict::kCertifiedSmallGain);
  // A constant delay between the LMI bounds and the exact margin.
  EXPECT_EQ(VerdictFor(report, "const:0.35"), DelayVerdict::kStableExactMargin);
  EXPECT_EQ(VerdictFor(report, "none"), DelayVerdict::kCertifiedTheorem1);
}

// Twin: past every bound, or a bound that is not certified, is not a certificate.
TEST(DelayVerdictTest, DelaysBeyondTheBoundsAreNotCertified) {
  AnalysisReport report = Report();
  EXPECT_EQ(VerdictFor(report, "const:0.4"), DelayVerdict::kNotCertified);  // at the margin
  EXPECT_EQ(VerdictFor(report, "sin2:0.31"), DelayVerdict::kNotCertified);
  EXPECT_EQ(VerdictFor(report, "random:0.26:5:1"), DelayVerdict::kNotCertified);
  report.theorem1->status = TmaxStatus::kSolverFailed;  // its T_max no longer counts
  report.theorem2.reset();                              // not run
  report.smallgain->status = SmallGainStatus::kNotCertified;
  EXPECT_EQ(VerdictFor(report, "sin2:0.1"), DelayVerdict::kNotCertified);
  report.margin_verified = false;  // a margin whose check failed decides nothing
  EXPECT_EQ(VerdictFor(report, "const:0.35"), DelayVerdict::kNotCertified);
  report.status = AnalysisStatus::kUnstableWithoutDelay;
  EXPECT_EQ(VerdictFor(report, "none"), DelayVerdict::kUnstableWithoutDelay);
}

// On a real analysis of the classic benchmark (Theorem 1 only): a constant delay is judged by
// the exact margin 6.1726 s once it is past Theorem 1's T_max (2.0068 s at d = 0.5).
TEST(DelayVerdictTest, RealAnalysisOfTheBenchmark) {
  AnalysisOptions options;
  options.theorem2 = options.wirtinger = false;
  const AnalysisReport report = Analyze(testing::Benchmark(), 0.5, options);
  EXPECT_EQ(VerdictFor(report, "const:1.9"), DelayVerdict::kCertifiedTheorem1);
  EXPECT_EQ(VerdictFor(report, "const:6.1"), DelayVerdict::kStableExactMargin);
  EXPECT_EQ(VerdictFor(report, "const:6.2"), DelayVerdict::kNotCertified);
  EXPECT_EQ(ToString(DelayVerdict::kStableExactMargin), "stable_exact_margin");
  EXPECT_EQ(ToString(DelayVerdict::kCertifiedSmallGain), "certified_smallgain");
}

}  // namespace
}  // namespace formation
