#include "analysis/network_certificate.h"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <vector>

#include "support/delay_systems.h"

namespace formation {
namespace {

using SelfTerms = NetworkSpec::SelfTerms;

const Gains kHandPicked{1, 3, 4, 4};
const Gains kShipped{0.3269, 1.191, 2.325, 0.9025};  // models/pentagon5.xml

double Unscaled(const NetworkLoop& loop) {
  SmallGainOptions options;
  options.scaling = SmallGainScaling::kNone;
  const SmallGainResult r = SmallGainTmax(loop.g, options);
  EXPECT_EQ(r.status, SmallGainStatus::kCertified) << r.reason;
  return r.t_max_s;
}

NetworkCertificate Uniform(const NetworkLoop& loop, double t) {
  return CertifyNetwork(loop, std::vector<double>(loop.channels.size(), t));
}

TEST(NetworkCertificateTest, OneChannelPerLinkAndPerDelayedSelfTerm) {
  // The pentagon has 6 directed links; the self terms add one channel per drone when delayed.
  const NetworkLoop delayed =
      NetworkSmallGainLoop(testing::Pentagon(), kShipped, SelfTerms::kDelayed);
  const NetworkLoop local = NetworkSmallGainLoop(testing::Pentagon(), kShipped, SelfTerms::kLocal);
  EXPECT_EQ(delayed.channels.size(), 11u);
  EXPECT_EQ(local.channels.size(), 6u);
  EXPECT_EQ(delayed.g.states(), 14);
  EXPECT_TRUE(delayed.g.A.isApprox(local.g.A));  // the same delay-free loop
  // Drone 1 hears 2 then 4, then its self channel.
  EXPECT_EQ(delayed.channels[2].from, 2);
  EXPECT_EQ(delayed.channels[3].from, 4);
  EXPECT_TRUE(delayed.channels[4].self());
}

// The figures of ../shared/notes/network-certificates.md (numpy + SDP outside the project):
// unscaled within 0.5 %, diagonal within 1 %.
TEST(NetworkCertificateTest, PentagonPerLinkFiguresMatchTheIndependentComputation) {
  struct Case {
    Gains gains;
    SelfTerms self;
    double unscaled, diagonal;
  };
  for (const Case& c : {Case{kHandPicked, SelfTerms::kDelayed, 0.1313, 0.1574},
                        Case{kHandPicked, SelfTerms::kLocal, 0.3218, 0.3442},
                        Case{kShipped, SelfTerms::kDelayed, 0.1397, 0.1473},
                        Case{kShipped, SelfTerms::kLocal, 0.2797, 0.2961}}) {
    const NetworkLoop loop = NetworkSmallGainLoop(testing::Pentagon(), c.gains, c.self);
    EXPECT_NEAR(Unscaled(loop), c.unscaled, 0.005 * c.unscaled);
    const NetworkCertificate cert = Uniform(loop, 0.1);
    ASSERT_EQ(cert.status, SmallGainStatus::kCertified) << cert.reason;
    EXPECT_NEAR(cert.link_t_s, c.diagonal, 0.01 * c.diagonal);
    EXPECT_EQ(cert.scaling, SmallGainScaling::kDiagonal);
  }
}

// Independent delays are a larger set than one shared delay: with the self terms delayed, the
// per-link T is below the shared-delay certificate (0.2236 s, small_gain_test).
TEST(NetworkCertificateTest, PerLinkDelaysCertifyLessThanOneSharedDelay) {
  const NetworkLoop loop =
      NetworkSmallGainLoop(testing::Pentagon(), kHandPicked, SelfTerms::kDelayed);
  const SmallGainResult shared = SmallGainTmax(testing::Pentagon(), kHandPicked);
  ASSERT_EQ(shared.status, SmallGainStatus::kCertified);
  EXPECT_LT(Uniform(loop, 0.1).link_t_s, 0.8 * shared.t_max_s);
}

// Twin: every channel 10 % above T_link is refused, and so is the guaranteed test at that T
// with the diagonal scaling that certified T_link.
TEST(NetworkCertificateTest, TenPercentAboveThePerLinkBoundIsRefused) {
  const NetworkLoop loop = NetworkSmallGainLoop(testing::Pentagon(), kShipped, SelfTerms::kLocal);
  SmallGainOptions options;
  options.scaling = SmallGainScaling::kDiagonal;
  const SmallGainResult r = SmallGainTmax(loop.g, options);
  ASSERT_EQ(r.status, SmallGainStatus::kCertified);
  EXPECT_TRUE(VerifySmallGain(loop.g, r.x, r.t_max_s));
  EXPECT_FALSE(VerifySmallGain(loop.g, r.x, 1.1 * r.t_max_s));
  const NetworkCertificate above = Uniform(loop, 1.1 * r.t_max_s);
  EXPECT_EQ(above.status, SmallGainStatus::kNotCertified);
  EXPECT_LT(above.margin, 1.0);
  EXPECT_EQ(Uniform(loop, r.t_max_s).status, SmallGainStatus::kCertified);
}

// Heterogeneous ages (issue 12): drone 1 hears drone 2 over a fresh link and drone 4 over a slow
// one (0.6 s). Taking the largest age for every link is far past T_link (0.16 s) and certifies
// nothing; the structured certificate, each channel with its own bound, covers the fleet.
TEST(NetworkCertificateTest, StructuredScalingCertifiesWhatTheUniformWorstCaseCannot) {
  const NetworkLoop loop =
      NetworkSmallGainLoop(testing::Pentagon(), kHandPicked, SelfTerms::kDelayed);
  const auto slow = [](const NetworkChannel& link) {
    return link.from == 4 && link.drone == 1 ? 0.6 : 0.05;
  };
  const std::vector<double> bounds = ChannelAgeBounds(loop, slow, 0.05);
  EXPECT_DOUBLE_EQ(bounds[4], 0.05);  // drone 1's self terms: as old as its newest packet
  const NetworkCertificate own = CertifyNetwork(loop, bounds);
  ASSERT_EQ(own.status, SmallGainStatus::kCertified) << own.reason;
  EXPECT_GT(own.margin, 1.0);
  EXPECT_EQ(Uniform(loop, 0.6).status, SmallGainStatus::kNotCertified);
  EXPECT_LT(own.link_t_s, 0.6);
  // Twin: the same bounds scaled 10 % past the margin are refused.
  std::vector<double> past = bounds;
  for (double& b : past) b *= 1.1 * own.margin;
  EXPECT_EQ(CertifyNetwork(loop, past).status, SmallGainStatus::kNotCertified);
}

TEST(NetworkCertificateTest, SelfChannelOfADroneThatHearsNobodyTakesTheLatency) {
  // Drone 0 hears nobody: it reads itself through the fleet's delay law.
  const Topology chain{{{}, {0}, {1}}, {true, false, false}};
  const NetworkLoop loop = NetworkSmallGainLoop(chain, kHandPicked, SelfTerms::kDelayed);
  const std::vector<double> bounds = ChannelAgeBounds(
      loop, [](const NetworkChannel&) { return 0.2; }, 0.01);
  ASSERT_EQ(bounds.size(), 5u);  // self 0; link 0->1, self 1; link 1->2, self 2
  EXPECT_TRUE(loop.channels[0].self());
  EXPECT_DOUBLE_EQ(bounds[0], 0.01);
  EXPECT_DOUBLE_EQ(bounds[1], 0.2);
  EXPECT_DOUBLE_EQ(bounds[2], 0.2);
}

TEST(NetworkCertificateTest, BadArgumentsAreRefused) {
  const NetworkLoop loop = NetworkSmallGainLoop(testing::Pentagon(), kShipped, SelfTerms::kLocal);
  SmallGainOptions full;
  full.scaling = SmallGainScaling::kFull;
  EXPECT_THROW(CertifyNetwork(loop, std::vector<double>(6, 0.1), full), std::invalid_argument);
  EXPECT_THROW(CertifyNetwork(loop, std::vector<double>(5, 0.1)), std::invalid_argument);
  EXPECT_THROW(CertifyNetwork(loop, std::vector<double>(6, -0.1)), std::invalid_argument);
  // An unbounded age: T_link is still computed, the bounds are not certified.
  const NetworkCertificate unbounded =
      CertifyNetwork(loop, std::vector<double>(6, std::numeric_limits<double>::infinity()));
  EXPECT_EQ(unbounded.status, SmallGainStatus::kNotCertified);
  EXPECT_GT(unbounded.link_t_s, 0.29);
}

}  // namespace
}  // namespace formation
