// Theorem 2 solved jointly for switching modes (one P, one R for every mode): one mode is
// SolveDelayLmi, the pentagon with and without a link shares a certificate, and sets of modes
// each certified alone but not together (stable oscillators whose switching diverges, the
// pentagon between its joint and its own T_max), an unstable mode, bad input.
#include "analysis/switching_lmi.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/delay_system.h"
#include "analysis/lmi.h"
#include "analysis/tmax.h"
#include "support/delay_systems.h"

namespace formation {
namespace {

using testing::Pentagon;

// models/pentagon5.xml's formation/gains.
const Gains kPentagonGains{0.3269, 1.191, 2.325, 0.9025};

// The pentagon without the link d2 <- d5 (drone 1 hears only drone 2): every drone still hears
// an informed one through the cycle 0 <- 1 <- 2 <- 3 <- 0.
Topology PentagonWithoutOneLink() {
  Topology topology = Pentagon();
  topology.neighbours[1] = {2};
  return topology;
}

std::vector<Topology> PentagonModes() { return {Pentagon(), PentagonWithoutOneLink()}; }

// x' = 0.9 A0 x + 0.1 A0 x(t - tau), A0 = [-0.1 a12; a21 -0.1]: with (a12, a21) = (1, -10) and
// (10, -1) two stable oscillators (eigenvalues -0.1 +- i sqrt(10)) whose ellipses are crossed.
DelaySystem Oscillator(double a12, double a21) {
  const Eigen::MatrixXd a0 = (Eigen::MatrixXd(2, 2) << -0.1, a12, a21, -0.1).finished();
  return DelaySystem{0.9 * a0, 0.1 * a0};
}

std::vector<DelaySystem> CrossedOscillators() { return {Oscillator(1, -10), Oscillator(10, -1)}; }

// |x(duration)| / |x(0)| of the delay-free (tau = 0) switched system x' = (A_s + B_s) x whose
// switching picks, at every step of 1 ms, the mode in which |x|^2 grows fastest (RK4 within the
// step). Any delay law in [0, T] includes tau = 0, so a common certificate would make this decay.
double WorstSwitchingGrowth(const std::vector<DelaySystem>& modes, double duration) {
  constexpr double kStep = 1e-3;
  Eigen::Vector2d x(1.0, 0.0);
  const double start = x.norm();
  for (int k = 0; k * kStep < duration; ++k) {
    Eigen::Matrix2d worst = modes.front().A + modes.front().B;
    double fastest = x.dot(worst * x);
    for (const DelaySystem& mode : modes) {
      const Eigen::Matrix2d s = mode.A + mode.B;
      const double growth = x.dot(s * x);
      if (growth > fastest) {
        fastest = growth;
        worst = s;
      }
    }
    const Eigen::Vector2d k1 = worst * x;
    const Eigen::Vector2d k2 = worst * (x + 0.5 * kStep * k1);
    const Eigen::Vector2d k3 = worst * (x + 0.5 * kStep * k2);
    const Eigen::Vector2d k4 = worst * (x + kStep * k3);
    x += kStep / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return x.norm() / start;
}

void ExpectWithin(double value, double expected, double relative) {
  EXPECT_NEAR(value, expected, relative * expected) << "got " << value << ", expected " << expected;
}

// --- One mode ---------------------------------------------------------------------------------

TEST(SwitchingLmiTest, OneModeIsSolveDelayLmiTheorem2) {
  // The same SDP: the same verdict, the same iterate, on both sides of each mode's T_max
  // (pentagon 0.3901 s, pentagon without a link 0.4151 s, an oscillator 0.0999 s).
  struct Case {
    DelaySystem system;
    double t;
  };
  const std::vector<Case> cases = {
      {ReducedConsensusSystem(Pentagon(), kPentagonGains), 0.1},
      {ReducedConsensusSystem(Pentagon(), kPentagonGains), 0.38},
      {ReducedConsensusSystem(Pentagon(), kPentagonGains), 0.40},
      {ReducedConsensusSystem(PentagonWithoutOneLink(), kPentagonGains), 0.40},
      {ReducedConsensusSystem(PentagonWithoutOneLink(), kPentagonGains), 0.45},
      {Oscillator(1, -10), 0.01},
      {Oscillator(1, -10), 0.2},
  };
  int certified = 0;
  for (const Case& c : cases) {
    SCOPED_TRACE("T = " + std::to_string(c.t) + ", n = " + std::to_string(c.system.size()));
    const LmiSolution single = SolveDelayLmi(c.system, DelayLmi::kTheorem2, c.t, 0.0);
    const std::vector<DelaySystem> modes = {c.system};
    const SwitchingLmiResult joint = SolveSwitchingLmi(modes, c.t);
    EXPECT_EQ(joint.certified(), single.certified());
    EXPECT_EQ(joint.sdp_status, single.sdp_status);
    EXPECT_NEAR(joint.margin, single.margin, 1e-12);
    EXPECT_NEAR((joint.matrices.P - single.matrices.P).norm(), 0.0, 1e-12);
    EXPECT_NEAR((joint.matrices.R - single.matrices.R).norm(), 0.0, 1e-12);
    ASSERT_EQ(joint.mode_checks.size(), 1u);
    EXPECT_NEAR(joint.normalized_margin, single.check.normalized_margin, 1e-15);
    certified += single.certified() ? 1 : 0;
  }
  // Both verdicts occur, so the agreement is not that of a constant.
  EXPECT_EQ(certified, 4);
}

// --- The pentagon with and without a link -----------------------------------------------------

TEST(SwitchingLmiTest, PentagonWithAndWithoutALinkShareACertificate) {
  const std::vector<Topology> topologies = PentagonModes();
  const double t = 0.1;
  const SwitchingLmiResult result = SolveSwitchingConsensusLmi(topologies, kPentagonGains, t);
  ASSERT_TRUE(result.certified()) << result.reason;
  EXPECT_EQ(ToString(result.status), "certified");
  ASSERT_EQ(result.mode_checks.size(), 2u);
  const std::vector<DelaySystem> modes = SwitchingConsensusModes(topologies, kPentagonGains);
  for (size_t m = 0; m < modes.size(); ++m) {
    // The same P and R certify each mode by the dense re-check, independently of the result.
    const CertificateCheck check =
        CheckCertificate(modes[m], DelayLmi::kTheorem2, t, 0.0, result.matrices);
    EXPECT_TRUE(check.certified) << "mode " << m << ": " << check.reason;
    EXPECT_LT(check.omega_max_eigenvalue, 0.0);
    EXPECT_GT(check.lyapunov_min_eigenvalue, 0.0);
    EXPECT_GT(check.normalized_margin, kMarginTolerance);
    EXPECT_TRUE(result.mode_checks[m].certified);
  }
  EXPECT_GT(result.normalized_margin, kMarginTolerance);
  // Omega is affine in [A B] after a Schur complement: the link at half weight is certified too.
  const DelaySystem half{0.5 * (modes[0].A + modes[1].A), 0.5 * (modes[0].B + modes[1].B)};
  EXPECT_TRUE(CheckCertificate(half, DelayLmi::kTheorem2, t, 0.0, result.matrices).certified);
}

TEST(SwitchingLmiTest, PentagonJointTmaxIsBelowEachModesOwn) {
  // Measured: Theorem 2 T_max 0.3901 s (pentagon), 0.4151 s (without the link), 0.3465 s jointly.
  const std::vector<DelaySystem> modes = SwitchingConsensusModes(PentagonModes(), kPentagonGains);
  const TmaxResult own0 = FindTmax(modes[0], DelayLmi::kTheorem2, 0.0);
  const TmaxResult own1 = FindTmax(modes[1], DelayLmi::kTheorem2, 0.0);
  const TmaxResult joint = FindSwitchingTmax(modes);
  ASSERT_EQ(own0.status, TmaxStatus::kCertified);
  ASSERT_EQ(own1.status, TmaxStatus::kCertified);
  ASSERT_EQ(joint.status, TmaxStatus::kCertified);
  ExpectWithin(own0.t_max_s, 0.3901, 0.005);
  ExpectWithin(own1.t_max_s, 0.4151, 0.005);
  ExpectWithin(joint.t_max_s, 0.3465, 0.005);
  EXPECT_LT(joint.t_max_s, std::min(own0.t_max_s, own1.t_max_s));
}

TEST(SwitchingLmiTest, PentagonModesEachCertifiedAloneAreNotJointlyAboveTheJointTmax) {
  // Twin of the two above: at T = 0.37 s each mode has its own certificate, no common one.
  const double t = 0.37;
  const std::vector<DelaySystem> modes = SwitchingConsensusModes(PentagonModes(), kPentagonGains);
  for (const DelaySystem& mode : modes) {
    EXPECT_TRUE(SolveDelayLmi(mode, DelayLmi::kTheorem2, t, 0.0).certified());
  }
  const SwitchingLmiResult joint = SolveSwitchingLmi(modes, t);
  EXPECT_FALSE(joint.certified());
  EXPECT_EQ(joint.status, SwitchingLmiStatus::kNotCertified);
  EXPECT_LT(joint.margin, kMarginTolerance);
  EXPECT_FALSE(joint.reason.empty());
}

// --- Stable modes whose switching diverges ----------------------------------------------------

TEST(SwitchingLmiTest, StableOscillatorsWhoseSwitchingDivergesHaveNoCommonCertificate) {
  const std::vector<DelaySystem> modes = CrossedOscillators();
  const double t = 0.01;
  std::vector<LmiSolution> own;
  for (const DelaySystem& mode : modes) {
    EXPECT_TRUE(StableWithoutDelay(mode));
    own.push_back(SolveDelayLmi(mode, DelayLmi::kTheorem2, t, 0.0));
    EXPECT_TRUE(own.back().certified()) << own.back().check.reason;
  }
  // Each mode's own certificate is not the other's.
  EXPECT_FALSE(CheckCertificate(modes[1], DelayLmi::kTheorem2, t, 0.0, own[0].matrices).certified);
  EXPECT_FALSE(CheckCertificate(modes[0], DelayLmi::kTheorem2, t, 0.0, own[1].matrices).certified);

  const SwitchingLmiResult joint = SolveSwitchingLmi(modes, t);
  EXPECT_EQ(joint.status, SwitchingLmiStatus::kNotCertified) << ToString(joint.status);
  EXPECT_LT(joint.margin, -1e-3);  // measured -2.5e-3: infeasible, not a near miss
  EXPECT_LT(joint.normalized_margin, 0.0);
  EXPECT_EQ(FindSwitchingTmax(modes).status, TmaxStatus::kNotCertified);

  // And rightly so: switching to the mode in which |x| grows fastest diverges at tau = 0 (which
  // every delay bound T covers), while either mode alone decays under the same rule (measured:
  // x 2e19 in 20 s against x 0.21 and x 0.13).
  EXPECT_GT(WorstSwitchingGrowth(modes, 20.0), 1e3);
  EXPECT_LT(WorstSwitchingGrowth({modes[0]}, 20.0), 1.0);
  EXPECT_LT(WorstSwitchingGrowth({modes[1]}, 20.0), 1.0);
}

TEST(SwitchingLmiTest, ASolverStoppedBeforeItsEndIsSolverFailed) {
  SdpOptions options;
  options.maxiter = 1;
  const SwitchingLmiResult result = SolveSwitchingLmi(CrossedOscillators(), 0.01, options);
  EXPECT_EQ(result.sdp_status, SdpStatus::kFailed);
  EXPECT_EQ(result.status, SwitchingLmiStatus::kSolverFailed);
  EXPECT_EQ(ToString(result.status), "solver_failed");
}

// --- An unstable mode -------------------------------------------------------------------------

TEST(SwitchingLmiTest, AnUnstableModeIsNeverCertified) {
  // The pentagon at the paper's gains (2, 2, 2.5, 4) is unstable without delay (lmi_test).
  const std::vector<DelaySystem> modes = {ReducedConsensusSystem(Pentagon(), kPentagonGains),
                                          ReducedConsensusSystem(Pentagon(), Gains{2, 2, 2.5, 4})};
  ASSERT_GT(SpectralAbscissa(modes[1]), 0.0);
  const double t = 0.05;
  // The stable mode alone is certified at this T (twin).
  const std::vector<DelaySystem> stable = {modes[0]};
  EXPECT_TRUE(SolveSwitchingLmi(stable, t).certified());
  const SwitchingLmiResult joint = SolveSwitchingLmi(modes, t);
  EXPECT_EQ(joint.status, SwitchingLmiStatus::kNotCertified) << ToString(joint.status);
  EXPECT_LT(joint.margin, kMarginTolerance);
  ASSERT_EQ(joint.mode_checks.size(), 2u);
  EXPECT_FALSE(joint.mode_checks[0].certified && joint.mode_checks[1].certified);
  const TmaxResult tmax = FindSwitchingTmax(modes);
  EXPECT_EQ(tmax.status, TmaxStatus::kUnstableWithoutDelay);
  EXPECT_EQ(tmax.solves, 0);
}

// --- Preconditions ----------------------------------------------------------------------------

std::string MessageOf(const std::function<void()>& call) {
  try {
    call();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no std::invalid_argument)";
}

TEST(SwitchingLmiTest, MismatchedOrBadModesThrow) {
  const DelaySystem two = Oscillator(1, -10);
  const DelaySystem three{Eigen::MatrixXd::Identity(3, 3) * -1.0, Eigen::MatrixXd::Zero(3, 3)};
  const std::vector<DelaySystem> mismatched = {two, three};
  EXPECT_EQ(MessageOf([&] { SolveSwitchingLmi(mismatched, 0.1); }),
            "SolveSwitchingLmi: mode 1 has state dimension 3, mode 0 has 2");
  EXPECT_NE(MessageOf([&] { SwitchingTheorem2Omega(mismatched, 0.1); }).find("mode 1"),
            std::string::npos);
  EXPECT_NE(MessageOf([&] { FindSwitchingTmax(mismatched); }).find("mode 1"), std::string::npos);
  EXPECT_EQ(MessageOf([&] { SolveSwitchingLmi(std::vector<DelaySystem>{}, 0.1); }),
            "SolveSwitchingLmi: need at least one mode");
  DelaySystem ragged = two;
  ragged.B = Eigen::MatrixXd::Zero(2, 3);
  EXPECT_NE(MessageOf([&] {
              SolveSwitchingLmi(std::vector<DelaySystem>{two, ragged}, 0.1);
            }).find("mode 1: A, B must be square"),
            std::string::npos);
  const std::vector<DelaySystem> good = {two, two};
  for (double t : {0.0, -1.0, std::numeric_limits<double>::infinity(),
                   std::numeric_limits<double>::quiet_NaN()}) {
    EXPECT_THROW(SolveSwitchingLmi(good, t), std::invalid_argument) << t;
  }
  // Twin: the same modes of one dimension at T > 0 are accepted.
  EXPECT_NO_THROW(SolveSwitchingLmi(good, 0.01));
}

TEST(SwitchingLmiTest, TopologiesOfDifferentSizesThrow) {
  const Topology four{{{1}, {2}, {3}, {0}}, {true, false, false, false}};
  const std::vector<Topology> mismatched = {Pentagon(), four};
  EXPECT_EQ(MessageOf([&] { SolveSwitchingConsensusLmi(mismatched, kPentagonGains, 0.1); }),
            "SwitchingConsensusModes: topology 1 has 4 drones, topology 0 has 5");
  EXPECT_EQ(MessageOf([&] { SwitchingConsensusModes(std::vector<Topology>{}, kPentagonGains); }),
            "SwitchingConsensusModes: need at least one topology");
  // Twin: two topologies of one size give two modes of dimension 3 n - 1.
  const std::vector<DelaySystem> modes = SwitchingConsensusModes(PentagonModes(), kPentagonGains);
  ASSERT_EQ(modes.size(), 2u);
  EXPECT_EQ(modes[0].size(), 14);
  EXPECT_EQ(modes[1].size(), 14);
}

}  // namespace
}  // namespace formation
