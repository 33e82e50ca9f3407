#include "analysis/delay_verdict.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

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

NetworkSpec Network(double rate_hz, const std::string& loss, const std::string& jitter) {
  NetworkSpec network;
  network.broadcast_rate_hz = rate_hz;
  network.loss = ParseLossSpec(loss, "test");
  network.jitter = ParseJitterSpec(jitter, "test");
  return network;
}

TEST(DelayVerdictTest, NetworkIsJudgedByItsWorstCaseAgeAgainstTheRateFreeBounds) {
  const AnalysisReport report = Report();  // rate-free: Theorem 2 0.2, small-gain 0.25
  const DelayLaw latency = ParseDelayLaw("const:0.01", "test");
  // 0.01 + 0.02 + 3 / 20 = 0.18 <= 0.25.
  const NetworkSpec capped = Network(20, "bernoulli:0.2:2", "uniform:0:0.02");
  EXPECT_NEAR(NetworkAgeBound(report, latency, capped).worst_age_s, 0.18, 1e-12);
  EXPECT_DOUBLE_EQ(NetworkAgeBound(report, latency, capped).certified_t_s, 0.25);
  EXPECT_EQ(Verdict(report, latency, capped), DelayVerdict::kCertifiedNetwork);
  // The twin: K = 4 gives 0.03 + 5 / 20 = 0.28 > 0.25, although the latency alone (0.01 s) is
  // certified by every theorem.
  EXPECT_EQ(Verdict(report, latency, Network(20, "bernoulli:0.2:4", "uniform:0:0.02")),
            DelayVerdict::kNotCertified);
  EXPECT_EQ(Verdict(report, latency), DelayVerdict::kCertifiedTheorem1);
  // Without a burst cap the age has no bound: never certified, the exceedance bound reported.
  const NetworkSpec uncapped = Network(20, "bernoulli:0.2", "uniform:0:0.02");
  const NetworkAge age = NetworkAgeBound(report, latency, uncapped);
  EXPECT_TRUE(std::isinf(age.worst_age_s));
  ASSERT_TRUE(age.exceedance_per_link_hour.has_value());
  // k = floor((0.25 - 0.03) 20) = 4 losses in a row, 72000 broadcasts an hour.
  EXPECT_NEAR(*age.exceedance_per_link_hour, std::min(1.0, 72000 * std::pow(0.2, 4)), 1e-12);
  EXPECT_EQ(Verdict(report, latency, uncapped), DelayVerdict::kNotCertified);
  // Continuous reading keeps the delay-law verdict.
  EXPECT_EQ(Verdict(report, latency, NetworkSpec{}), DelayVerdict::kCertifiedTheorem1);
}

TEST(DelayVerdictTest, TheoremOneNeverCertifiesANetwork) {
  // The age grows at rate 1 between packets, past any d < 1: Theorem 1 alone covers nothing.
  AnalysisReport report = Report();
  report.theorem2.reset();
  report.smallgain.reset();
  EXPECT_EQ(Verdict(report, ParseDelayLaw("none", "test"), Network(100, "none", "none")),
            DelayVerdict::kNotCertified);
}

}  // namespace
}  // namespace formation
