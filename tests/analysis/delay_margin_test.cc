// The exact constant-delay margin (frequency sweep + Newton), checked against closed forms and
// reference figures (0.1 %), and against the pseudospectral spectrum on both sides.
#include "analysis/delay_margin.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "base/demand.h"
#include "support/delay_systems.h"

namespace formation {
namespace {

using testing::Benchmark;
using testing::Pentagon;

DelaySystem Scalar(double a, double b) {  // x' = -a x - b x(t - tau)
  return DelaySystem{Eigen::MatrixXd::Constant(1, 1, -a), Eigen::MatrixXd::Constant(1, 1, -b)};
}

// Stable just below the margin, unstable just above, by the independent pseudospectral method.
void ExpectCrossingAt(const DelaySystem& system, double tau) {
  EXPECT_LT(RightmostRoot(system, 0.999 * tau).real(), 0.0);
  EXPECT_GT(RightmostRoot(system, 1.001 * tau).real(), 0.0);
}

TEST(DelayMarginTest, ScalarClosedForm) {
  // b > a > 0: root j w with w = sqrt(b^2 - a^2), tau* = arccos(-a / b) / w.
  const double a = 1.0, b = 2.0;
  const DelayMarginResult result = ExactDelayMargin(Scalar(a, b));
  ASSERT_EQ(result.status, DelayMarginStatus::kFound);
  const double omega = std::sqrt(b * b - a * a);
  EXPECT_NEAR(result.omega_rad_s, omega, 1e-9);
  EXPECT_NEAR(result.tau_s, std::acos(-a / b) / omega, 1e-9);
  EXPECT_GT(result.direction, 0.0);
}

TEST(DelayMarginTest, ScalarStableForAllDelays) {
  // Twin: |b| < a is stable for every constant delay; nothing crosses.
  const DelayMarginResult result = ExactDelayMargin(Scalar(2.0, 1.0));
  EXPECT_EQ(result.status, DelayMarginStatus::kStableForAllDelays);
  EXPECT_TRUE(std::isinf(result.tau_s));
}

TEST(DelayMarginTest, Benchmark) {
  const DelayMarginResult result = ExactDelayMargin(Benchmark());
  ASSERT_EQ(result.status, DelayMarginStatus::kFound);
  EXPECT_NEAR(result.tau_s, 6.1726, 0.001 * 6.1726);
  EXPECT_NEAR(result.spectral_abscissa, -1.9, 1e-12);
  ExpectCrossingAt(Benchmark(), result.tau_s);
}

TEST(DelayMarginTest, PentagonReferenceGains) {
  const DelaySystem system = ReducedConsensusSystem(Pentagon(), Gains{0.5, 2, 4, 4});
  const DelayMarginResult result = ExactDelayMargin(system);
  ASSERT_EQ(result.status, DelayMarginStatus::kFound);
  EXPECT_NEAR(result.tau_s, 0.2607, 0.001 * 0.2607);
  ExpectCrossingAt(system, result.tau_s);
}

TEST(DelayMarginTest, PentagonProjectGainsCrossWhereTheSpectrumSays) {
  const DelaySystem system = ReducedConsensusSystem(Pentagon(), Gains{1, 3, 4, 4});
  const DelayMarginResult result = ExactDelayMargin(system);
  ASSERT_EQ(result.status, DelayMarginStatus::kFound);
  ExpectCrossingAt(system, result.tau_s);
  // The crossing root satisfies the characteristic equation.
  bool converged = false;
  const std::complex<double> s =
      RefineRoot(system, result.tau_s, {0.0, result.omega_rad_s}, &converged);
  EXPECT_TRUE(converged);
  EXPECT_NEAR(s.real(), 0.0, 1e-9);
  EXPECT_NEAR(s.imag(), result.omega_rad_s, 1e-9);
}

TEST(DelayMarginTest, UnstableWithoutDelay) {
  const DelaySystem paper = ReducedConsensusSystem(Pentagon(), Gains{2, 2, 2.5, 4});
  const DelayMarginResult result = ExactDelayMargin(paper);
  EXPECT_EQ(result.status, DelayMarginStatus::kUnstableWithoutDelay);
  EXPECT_EQ(result.tau_s, 0.0);
  EXPECT_NEAR(result.spectral_abscissa, 0.129, 0.001);
}

TEST(DelayMarginTest, PseudospectralRootsConvergeToTheCharacteristicRoots) {
  // Scalar: roots of s + a + b e^{-s tau} = 0. The rightmost approximations satisfy it.
  const DelaySystem system = Scalar(1.0, 2.0);
  const double tau = 0.8;
  const Eigen::VectorXcd roots = PseudospectralRoots(system, tau, 24);
  int checked = 0;
  for (const std::complex<double>& s : roots) {
    if (s.real() < -3.0) continue;  // only the rightmost are spectrally accurate
    EXPECT_LT(std::abs(s + 1.0 + 2.0 * std::exp(-s * tau)), 1e-8) << s;
    ++checked;
  }
  EXPECT_GE(checked, 2);
  // tau = 0 is the delay-free spectrum.
  EXPECT_NEAR(PseudospectralRoots(system, 0.0, 10)(0).real(), -3.0, 1e-12);
}

}  // namespace
}  // namespace formation

namespace formation {
namespace {

// The n x n characteristic matrix gives the margin of the (3n - 1)-state sweep, for the project's
// pentagon gains and for gains that cross at another frequency.
TEST(ConsensusMarginTest, MatchesTheStateSpaceSweep) {
  for (const Gains& gains : {Gains{1, 3, 4, 4}, Gains{0.5, 2, 4, 4}, Gains{2.5, 10, 5.9, 10}}) {
    const DelayMarginResult generic = ExactDelayMargin(ReducedConsensusSystem(Pentagon(), gains));
    const DelayMarginResult scaled = ExactConsensusMargin(Pentagon(), gains);
    ASSERT_EQ(scaled.status, DelayMarginStatus::kFound);
    EXPECT_NEAR(scaled.tau_s, generic.tau_s, 1e-9 * generic.tau_s) << gains.k1;
    EXPECT_NEAR(scaled.omega_rad_s, generic.omega_rad_s, 1e-6 * generic.omega_rad_s);
    EXPECT_GT(scaled.direction, 0.0);
    EXPECT_TRUE(VerifyConsensusMargin(Pentagon(), gains, scaled));
  }
}

// The argument principle counts no root in Re s > 0 below the margin and the crossing pair above.
TEST(ConsensusMarginTest, ArgumentPrincipleCountsTheCrossingPair) {
  const Gains gains{1, 3, 4, 4};
  const DelayMarginResult margin = ExactConsensusMargin(Pentagon(), gains);
  EXPECT_EQ(ConsensusRightHalfPlaneRoots(Pentagon(), gains, 0.5 * margin.tau_s), 0);
  EXPECT_EQ(ConsensusRightHalfPlaneRoots(Pentagon(), gains, 1.01 * margin.tau_s), 2);
  // Far above, more roots have crossed (the count agrees with the pseudospectral spectrum).
  const DelaySystem system = ReducedConsensusSystem(Pentagon(), gains);
  const Eigen::VectorXcd roots = PseudospectralRoots(system, 3.0 * margin.tau_s, 24);
  int right = 0;
  for (const auto& r : roots) right += r.real() > 1e-6 ? 1 : 0;
  EXPECT_EQ(ConsensusRightHalfPlaneRoots(Pentagon(), gains, 3.0 * margin.tau_s), right);
}

// Twin: a wrong margin (10 % low, or its frequency off) fails the check.
TEST(ConsensusMarginTest, CheckRefusesAWrongMargin) {
  const Gains gains{1, 3, 4, 4};
  DelayMarginResult margin = ExactConsensusMargin(Pentagon(), gains);
  ASSERT_TRUE(VerifyConsensusMargin(Pentagon(), gains, margin));
  DelayMarginResult low = margin;
  low.tau_s *= 0.9;
  EXPECT_FALSE(VerifyConsensusMargin(Pentagon(), gains, low));
  DelayMarginResult high = margin;
  high.tau_s *= 1.1;
  EXPECT_FALSE(VerifyConsensusMargin(Pentagon(), gains, high));
}

// The crossing root followed from tau* crosses the axis there; on the pentagon (roots far apart)
// it is the root that Newton from j omega* finds at the end point directly.
TEST(ConsensusMarginTest, FollowedRootCrossesTheAxisAtTheMargin) {
  const Gains gains{1, 3, 4, 4};
  const DelayMarginResult margin = ExactConsensusMargin(Pentagon(), gains);
  bool below_ok = false, above_ok = false, direct_ok = false;
  const auto below = FollowConsensusRoot(Pentagon(), gains, margin, -1, &below_ok);
  const auto above = FollowConsensusRoot(Pentagon(), gains, margin, 1, &above_ok);
  ASSERT_TRUE(below_ok && above_ok);
  EXPECT_LT(below.real(), 0.0);
  EXPECT_GT(above.real(), 0.0);
  const auto direct = RefineConsensusRoot(Pentagon(), gains, 1.001 * margin.tau_s,
                                          {0.0, margin.omega_rad_s}, &direct_ok);
  ASSERT_TRUE(direct_ok);
  EXPECT_NEAR(std::abs(above - direct), 0.0, 1e-8);
  EXPECT_THROW(FollowConsensusRoot(Pentagon(), gains, margin, 0, &direct_ok), DemandError);
}

TEST(ConsensusMarginTest, UnstableWithoutDelay) {
  const DelayMarginResult margin = ExactConsensusMargin(Pentagon(), Gains{2, 2, 2.5, 4});
  EXPECT_EQ(margin.status, DelayMarginStatus::kUnstableWithoutDelay);
  EXPECT_EQ(margin.tau_s, 0.0);
}

}  // namespace
}  // namespace formation
