#include "analysis/delay_verdict.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "support/delay_systems.h"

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

const Gains kShipped{0.3269, 1.191, 2.325, 0.9025};  // models/pentagon5.xml

// The pentagon's per-link certificate with its shipped gains (network_certificate_test): T_link
// 0.146 s with the self terms delayed, 0.296 s with them local.
TEST(DelayVerdictTest, NetworkIsJudgedByItsWorstCaseAgesPerChannel) {
  const AnalysisReport report = Report();
  const DelayLaw latency = ParseDelayLaw("const:0.01", "test");
  // 0.01 + 0.02 + 3 / 20 = 0.18 s on every link: within T_link with the self terms local ...
  NetworkSpec local = Network(20, "bernoulli:0.2:2", "uniform:0:0.02");
  local.self_terms = NetworkSpec::SelfTerms::kLocal;
  const NetworkAge age = NetworkAgeBound(testing::Pentagon(), kShipped, latency, local);
  EXPECT_NEAR(age.worst_age_s, 0.18, 1e-12);
  EXPECT_NEAR(age.certified_t_s, 0.296, 0.003);
  EXPECT_EQ(age.certificate.channels, 6);
  EXPECT_NEAR(age.certificate.margin, age.certified_t_s / 0.18, 1e-12);
  EXPECT_EQ(Verdict(report, age), DelayVerdict::kCertifiedNetwork);
  // ... the twin: not with them delayed (11 channels, T_link 0.146 s), although one shared delay
  // of 0.18 s is certified by the small-gain bound of this report (0.25 s) and of these gains.
  const NetworkAge delayed = NetworkAgeBound(testing::Pentagon(), kShipped, latency,
                                             Network(20, "bernoulli:0.2:2", "uniform:0:0.02"));
  EXPECT_EQ(delayed.certificate.channels, 11);
  EXPECT_LT(delayed.certified_t_s, 0.15);
  EXPECT_EQ(Verdict(report, delayed), DelayVerdict::kNotCertified);
  // A longer burst cap: K = 4 gives 0.03 + 5 / 20 = 0.28 s, within 0.296 s; K = 5, 0.33 s, not.
  local.loss = ParseLossSpec("bernoulli:0.2:4", "test");
  EXPECT_EQ(Verdict(report, NetworkAgeBound(testing::Pentagon(), kShipped, latency, local)),
            DelayVerdict::kCertifiedNetwork);
  local.loss = ParseLossSpec("bernoulli:0.2:5", "test");
  EXPECT_EQ(Verdict(report, NetworkAgeBound(testing::Pentagon(), kShipped, latency, local)),
            DelayVerdict::kNotCertified);
  // An unstable delay-free loop stays that.
  AnalysisReport unstable = Report();
  unstable.status = AnalysisStatus::kUnstableWithoutDelay;
  EXPECT_EQ(Verdict(unstable, age), DelayVerdict::kUnstableWithoutDelay);
}

// Heterogeneous links (issue 12): one slow link d5 -> d2 (0.55 s latency, age up to 0.6 s) among
// fresh ones (0.05 s) is certified channel by channel, where the uniform worst case (every link
// at 0.6 s) is not.
TEST(DelayVerdictTest, HeterogeneousLinksAreCertifiedChannelByChannel) {
  const Topology pentagon = testing::Pentagon();
  const DelayLaw none = ParseDelayLaw("none", "test");
  NetworkSpec network = Network(20, "none", "none");
  network.links = ParseLinkOverrides("d5->d2 latency=const:0.55", {"d1", "d2", "d3", "d4", "d5"},
                                     pentagon.neighbours, "test");
  const NetworkAge age = NetworkAgeBound(pentagon, Gains{1, 3, 4, 4}, none, network);
  EXPECT_DOUBLE_EQ(age.worst_age_s, 0.6);
  EXPECT_LT(age.certified_t_s, 0.6);
  EXPECT_GT(age.certificate.margin, 1.0);
  EXPECT_EQ(Verdict(Report(), age), DelayVerdict::kCertifiedNetwork);
  const NetworkAge uniform =
      NetworkAgeBound(pentagon, Gains{1, 3, 4, 4}, ParseDelayLaw("const:0.55", "test"),
                      Network(20, "none", "none"));
  EXPECT_DOUBLE_EQ(uniform.worst_age_s, 0.6);
  EXPECT_EQ(Verdict(Report(), uniform), DelayVerdict::kNotCertified);
}

TEST(DelayVerdictTest, UncappedLossIsNeverCertifiedAndGetsAnExceedanceBound) {
  NetworkSpec uncapped = Network(20, "bernoulli:0.2", "uniform:0:0.02");
  uncapped.self_terms = NetworkSpec::SelfTerms::kLocal;
  const NetworkAge age =
      NetworkAgeBound(testing::Pentagon(), kShipped, ParseDelayLaw("const:0.01", "test"), uncapped);
  EXPECT_TRUE(std::isinf(age.worst_age_s));
  EXPECT_EQ(Verdict(Report(), age), DelayVerdict::kNotCertified);
  ASSERT_TRUE(age.exceedance_per_link_hour.has_value());
  // k = floor((T_link - 0.03) 20) losses in a row, 72000 broadcasts an hour.
  const int k = static_cast<int>(std::floor((age.certified_t_s - 0.03) * 20));
  EXPECT_EQ(k, 5);
  EXPECT_NEAR(*age.exceedance_per_link_hour, std::min(1.0, 72000 * std::pow(0.2, k)), 1e-12);
}

// The age grows at rate 1 between packets, past any d < 1: even without latency or loss, a
// network's verdict is never Theorem 1's (nor another shared-delay bound's).
TEST(DelayVerdictTest, ANetworkIsNeverJudgedByASharedDelayBound) {
  const NetworkAge age = NetworkAgeBound(
      testing::Pentagon(), kShipped, ParseDelayLaw("none", "test"), Network(100, "none", "none"));
  EXPECT_NEAR(age.worst_age_s, 0.01, 1e-12);
  EXPECT_EQ(Verdict(Report(), age), DelayVerdict::kCertifiedNetwork);
  EXPECT_EQ(Verdict(Report(), ParseDelayLaw("none", "test")), DelayVerdict::kCertifiedTheorem1);
}

}  // namespace
}  // namespace formation
