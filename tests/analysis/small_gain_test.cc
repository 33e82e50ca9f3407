#include "analysis/small_gain.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>

#include "analysis/delay_margin.h"
#include "analysis/delay_system.h"
#include "analysis/dense_eigen.h"
#include "analysis/eigen_solvers.h"
#include "fleet/model.h"
#include "support/delay_systems.h"

namespace formation {
namespace {

using testing::Benchmark;
using testing::Pentagon;

constexpr Gains kPentagonGains{1.0, 3.0, 4.0, 4.0};
constexpr double kPentagonTheorem2 = 0.2235;   // analyze, Theorem 2 T_max (docs/errata.md)
constexpr double kBenchmarkTheorem2 = 0.9946;  // issue 11's table

double Relative(double value, double reference) { return std::abs(value / reference - 1.0); }

TEST(SmallGainTest, LoopIsTheProtocolsTransferMatrix) {
  // G(s) = -K s (sI - A_cl)^-1 E of the reduced realisation equals s Q (s^3 I + Q)^-1.
  const StateSpace g = SmallGainLoop(ReducedConsensusSystem(Pentagon(), kPentagonGains));
  EXPECT_EQ(g.states(), 14);
  EXPECT_EQ(g.channels(), 5);
  EXPECT_TRUE(g.D.isApprox(kPentagonGains.k3 * Eigen::MatrixXd::Identity(5, 5)));
  for (double omega : {1e-3, 0.7, 4.5, 60.0}) {
    const Eigen::MatrixXcd a = FrequencyResponse(g, omega);
    const Eigen::MatrixXcd b = ConsensusFrequencyResponse(Pentagon(), kPentagonGains, omega);
    EXPECT_LT((a - b).norm(), 1e-9 * (1.0 + b.norm())) << "omega " << omega;
  }
}

TEST(SmallGainTest, DenseEigenvaluesMatchEigen) {
  const Eigen::MatrixXd m = Eigen::MatrixXd::Random(30, 30);
  int info = -1;
  Eigen::VectorXcd lapack = DenseEigenvalues(m, &info);
  Eigen::VectorXcd eigen = EigenEigenvalues(m);
  ASSERT_EQ(info, 0);
  auto order = [](std::complex<double> a, std::complex<double> b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  };
  std::sort(lapack.begin(), lapack.end(), order);
  std::sort(eigen.begin(), eigen.end(), order);
  EXPECT_LT((lapack - eigen).norm(), 1e-9);
}

TEST(SmallGainTest, PentagonMatchesTheIssuesTable) {
  SmallGainOptions unscaled;
  unscaled.scaling = SmallGainScaling::kNone;
  const SmallGainResult plain = SmallGainTmax(Pentagon(), kPentagonGains, unscaled);
  ASSERT_EQ(plain.status, SmallGainStatus::kCertified) << plain.reason;
  EXPECT_LT(Relative(plain.t_max_s, 0.2129), 0.005) << plain.t_max_s;
  EXPECT_DOUBLE_EQ(plain.unscaled_t_s, plain.t_max_s);

  const SmallGainResult scaled = SmallGainTmax(Pentagon(), kPentagonGains);
  ASSERT_EQ(scaled.status, SmallGainStatus::kCertified) << scaled.reason;
  EXPECT_EQ(scaled.scaling, SmallGainScaling::kFull);
  EXPECT_LT(Relative(scaled.t_max_s, kPentagonTheorem2), 0.01) << scaled.t_max_s;
  EXPECT_NEAR(scaled.unscaled_t_s, plain.t_max_s, 1e-4 * plain.t_max_s);
  // Bruinsma-Steinbuch bracket: the measured gain is within the tolerance of the certified one.
  EXPECT_LE(scaled.gain_lower, scaled.gain_upper);
  EXPECT_GT(scaled.gain_lower, scaled.gain_upper / (1.0 + 2e-4));
}

TEST(SmallGainTest, ClassicBenchmarkMatchesTheIssuesTable) {
  const DelaySystem system = Benchmark();
  SmallGainOptions unscaled;
  unscaled.scaling = SmallGainScaling::kNone;
  const SmallGainResult plain = SmallGainTmax(system, unscaled);
  ASSERT_EQ(plain.status, SmallGainStatus::kCertified) << plain.reason;
  EXPECT_LT(Relative(plain.t_max_s, 0.6180), 0.005) << plain.t_max_s;

  const SmallGainResult scaled = SmallGainTmax(system);
  ASSERT_EQ(scaled.status, SmallGainStatus::kCertified) << scaled.reason;
  const double exact = ExactDelayMargin(system).tau_s;
  EXPECT_GE(scaled.t_max_s, 0.97 * kBenchmarkTheorem2) << scaled.t_max_s;
  EXPECT_LE(scaled.t_max_s, exact);
}

TEST(SmallGainTest, Ring20MatchesTheIssuesTable) {
  const Fleet fleet = LoadFleet(FORMATION_SOURCE_DIR "/models/ring20.xml");
  SmallGainOptions unscaled;
  unscaled.scaling = SmallGainScaling::kNone;
  const SmallGainResult plain = SmallGainTmax(fleet.topology, fleet.gains, unscaled);
  ASSERT_EQ(plain.status, SmallGainStatus::kCertified) << plain.reason;
  EXPECT_LT(Relative(plain.t_max_s, 0.1147), 0.005) << plain.t_max_s;
  const SmallGainResult scaled = SmallGainTmax(fleet.topology, fleet.gains);
  ASSERT_EQ(scaled.status, SmallGainStatus::kCertified) << scaled.reason;
  EXPECT_GE(scaled.t_max_s, plain.t_max_s);
  EXPECT_LE(scaled.t_max_s, ExactConsensusMargin(fleet.topology, fleet.gains).tau_s);
}

// The twin of the certificate: 10 % above the reported T, the guaranteed test refuses, with a
// frequency at which the scaled gain exceeds 1 / T as the witness.
TEST(SmallGainTest, TenPercentAboveTheBoundIsRefused) {
  const SmallGainResult result = SmallGainTmax(Pentagon(), kPentagonGains);
  ASSERT_EQ(result.status, SmallGainStatus::kCertified);
  const StateSpace g = SmallGainLoop(ReducedConsensusSystem(Pentagon(), kPentagonGains));
  HinfTest test;
  EXPECT_TRUE(VerifySmallGain(g, result.x, result.t_max_s, &test));
  EXPECT_EQ(test.status, HinfTestStatus::kBelow);
  EXPECT_FALSE(VerifySmallGain(g, result.x, 1.1 * result.t_max_s, &test));
  EXPECT_EQ(test.status, HinfTestStatus::kNotBelow);
  EXPECT_FALSE(test.axis_frequencies.empty());
  EXPECT_GE(test.witness_gain, 1.0 / (1.1 * result.t_max_s));

  const DelaySystem benchmark = Benchmark();
  const SmallGainResult classic = SmallGainTmax(benchmark);
  ASSERT_EQ(classic.status, SmallGainStatus::kCertified);
  EXPECT_FALSE(VerifySmallGain(SmallGainLoop(benchmark), classic.x, 1.1 * classic.t_max_s));
}

TEST(SmallGainTest, HamiltonianTestBracketsTheNorm) {
  // ||G||_inf of G(s) = 1 / (s + 1) is 1 (at omega = 0).
  StateSpace g{Eigen::MatrixXd::Constant(1, 1, -1.0), Eigen::MatrixXd::Ones(1, 1),
               Eigen::MatrixXd::Ones(1, 1), Eigen::MatrixXd::Zero(1, 1)};
  EXPECT_EQ(HinfNormBelow(g, 1.001).status, HinfTestStatus::kBelow);
  EXPECT_EQ(HinfNormBelow(g, 0.999).status, HinfTestStatus::kNotBelow);
  // A lightly damped resonance, peak ~100 at w = 1: the coarse grid below sees at most 1.33; the
  // Hamiltonian sees the peak (imaginary eigenvalues at gamma = 30, a witness above 30 near w = 1).
  StateSpace r{(Eigen::MatrixXd(2, 2) << 0, 1, -1, -0.01).finished(),
               (Eigen::MatrixXd(2, 1) << 0, 1).finished(),
               (Eigen::MatrixXd(1, 2) << 1, 0).finished(), Eigen::MatrixXd::Zero(1, 1)};
  const std::vector<double> coarse{0.1, 0.5, 2.0, 10.0};
  const HinfTest below_peak = HinfNormBelow(r, 30.0);
  EXPECT_EQ(below_peak.status, HinfTestStatus::kNotBelow);
  EXPECT_EQ(below_peak.axis_frequencies.size(), 2u);
  EXPECT_GT(below_peak.witness_gain, 29.9);
  EXPECT_NEAR(below_peak.witness_frequency, 1.0, 0.05);
  const HinfNormResult norm = HinfNorm(r, {}, nullptr, coarse);
  ASSERT_EQ(norm.status, HinfNormStatus::kConverged);
  const double exact = 1.0 / (0.01 * std::sqrt(1.0 - 0.01 * 0.01 / 4.0));
  EXPECT_LE(norm.lower, exact * (1.0 + 1e-12));
  EXPECT_GE(norm.upper, exact);
  EXPECT_LT(norm.upper, exact * (1.0 + 2e-4));
  EXPECT_GE(norm.hamiltonian_tests, 1);
}

TEST(SmallGainTest, UnstableLoopIsReportedAsSuch) {
  // The paper's gains are unstable on its graph even without delay (docs/errata.md item 2).
  const SmallGainResult result = SmallGainTmax(Pentagon(), Gains{2.0, 2.0, 2.5, 4.0});
  EXPECT_EQ(result.status, SmallGainStatus::kUnstableWithoutDelay);
  EXPECT_EQ(result.t_max_s, 0.0);
  EXPECT_EQ(ToString(result.status), "unstable_without_delay");
}

TEST(SmallGainTest, RejectsBadInput) {
  DelaySystem empty_b = Benchmark();
  empty_b.B.setZero();
  EXPECT_THROW(SmallGainTmax(empty_b), std::invalid_argument);
  const StateSpace g = SmallGainLoop(Benchmark());
  EXPECT_THROW(HinfNormBelow(g, 0.0), std::invalid_argument);
  EXPECT_THROW(VerifySmallGain(g, Eigen::MatrixXd::Identity(2, 2), -1.0), std::invalid_argument);
  EXPECT_THROW(ScaledLoop(g, -Eigen::MatrixXd::Identity(2, 2)), std::invalid_argument);
}

// zgesdd's top triplet (the diagonal scaling's gradient, 16 to 100 drones) against Eigen's Jacobi.
TEST(SmallGainTest, LargestSingularTripletMatchesJacobi) {
  const Eigen::MatrixXcd m = Eigen::MatrixXcd::Random(30, 20);
  Eigen::VectorXcd u, v, ju, jv;
  const double sigma = LargestSingularTriplet(m, &u, &v);
  const double reference = JacobiTopSingularTriplet(m, &ju, &jv);
  EXPECT_NEAR(sigma, reference, 1e-12 * reference);
  EXPECT_LT((m * v - sigma * u).norm(), 1e-12 * sigma);
  EXPECT_LT((m.adjoint() * u - sigma * v).norm(), 1e-12 * sigma);
  EXPECT_NEAR(std::abs(u.dot(ju)), 1.0, 1e-10);  // the same vector up to a phase
  // A rank-one matrix: its triplet is known exactly.
  const Eigen::VectorXcd a = Eigen::VectorXcd::Random(30).normalized();
  const Eigen::VectorXcd b = Eigen::VectorXcd::Random(20).normalized();
  EXPECT_NEAR(LargestSingularTriplet(3.0 * a * b.adjoint(), &u, &v), 3.0, 1e-12);
  EXPECT_NEAR(std::abs(a.dot(u)), 1.0, 1e-12);
  EXPECT_NEAR(std::abs(b.dot(v)), 1.0, 1e-12);
  EXPECT_EQ(LargestSingularTriplet(Eigen::MatrixXcd(0, 3), &u, &v), 0.0);
}

}  // namespace
}  // namespace formation
