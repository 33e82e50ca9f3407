// The Lyapunov-Krasovskii LMIs (assembly, CSDP solve, Eigen re-check) and their T_max search.
// Reference figures were computed independently; LMI bounds must agree to 0.5 %.
#include "analysis/lmi.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "analysis/delay_system.h"
#include "analysis/tmax.h"
#include "support/delay_systems.h"

namespace formation {
namespace {

using testing::Benchmark;
using testing::Pentagon;

TmaxOptions WithBound(double exact_margin) {
  TmaxOptions options;
  options.upper_bound_s = exact_margin;
  return options;
}

void ExpectWithin(double value, double expected, double relative) {
  EXPECT_NEAR(value, expected, relative * expected) << "got " << value << ", expected " << expected;
}

// --- Assembly ---------------------------------------------------------------------------------

Eigen::MatrixXd RandomSpd(int n, int seed) {
  std::srand(seed);
  const Eigen::MatrixXd g = Eigen::MatrixXd::Random(n, n);
  return g * g.transpose() + Eigen::MatrixXd::Identity(n, n);
}

TEST(LmiAssemblyTest, SparseTheorem1MatchesThePapersFormula) {
  // The affine map y -> Omega(y) (scaled, R = T Rt) equals the dense unscaled formula.
  const DelaySystem system = ReducedConsensusSystem(Pentagon(), Gains{1, 3, 4, 4});
  const int n = system.size();
  const double t = 0.17, d = 0.3;
  const HomogeneousLmi lmi = Theorem1Omega(system, t, d);
  const LyapunovMatrices m{RandomSpd(n, 1), RandomSpd(n, 2), RandomSpd(n, 3)};
  Eigen::VectorXd y(lmi.vars.num_scalars());
  lmi.vars.SetValue(0, m.P, &y);
  lmi.vars.SetValue(1, m.Q, &y);
  lmi.vars.SetValue(2, m.R / t, &y);
  const Eigen::MatrixXd dense = EvaluateOmega(system, DelayLmi::kTheorem1, t, d, m);
  EXPECT_NEAR((lmi.omega.Evaluate(y) - dense).norm(), 0.0, 1e-10 * dense.norm());
}

TEST(LmiAssemblyTest, SparseWirtingerMatchesTheDenseFormula) {
  const DelaySystem system = Benchmark();
  const double h = 2.5;
  const HomogeneousLmi lmi = WirtingerPhi(system, h);
  const LyapunovMatrices m{RandomSpd(4, 4), RandomSpd(2, 5), RandomSpd(2, 6)};
  Eigen::VectorXd y(lmi.vars.num_scalars());
  lmi.vars.SetValue(0, m.P, &y);
  lmi.vars.SetValue(1, m.Q, &y);
  lmi.vars.SetValue(2, m.R, &y);
  const Eigen::MatrixXd dense = EvaluateOmega(system, DelayLmi::kWirtinger, h, 0.0, m);
  EXPECT_NEAR((lmi.omega.Evaluate(y) - dense).norm(), 0.0, 1e-12 * dense.norm());
}

TEST(LmiAssemblyTest, MarginSdpKeepsTheTraceNormalisation) {
  const HomogeneousLmi lmi = Theorem2Omega(Benchmark(), 0.5);
  const MarginSdp sdp = BuildMarginSdp(lmi);
  EXPECT_EQ(sdp.sdp.num_vars, lmi.vars.num_scalars());  // one entry eliminated, t added
  const Eigen::VectorXd y = sdp.FullY(Eigen::VectorXd::Constant(sdp.sdp.num_vars, 0.1));
  double trace = 0.0;
  for (int handle : lmi.positive) trace += lmi.vars.Value(handle, y).trace();
  EXPECT_NEAR(trace, 1.0, 1e-14);
}

// --- Single solves and the certificate check -------------------------------------------------

TEST(LmiSolveTest, PentagonTheorem1IsCertifiedWellInsideTheMargin) {
  const DelaySystem system = ReducedConsensusSystem(Pentagon(), Gains{0.5, 2, 4, 4});
  const LmiSolution solution = SolveDelayLmi(system, DelayLmi::kTheorem1, 0.2, 0.5);
  ASSERT_TRUE(solution.certified()) << solution.check.reason;
  EXPECT_LT(solution.check.omega_max_eigenvalue, 0.0);
  EXPECT_GT(solution.check.lyapunov_min_eigenvalue, 0.0);
  EXPECT_GT(solution.check.normalized_margin, kMarginTolerance);
}

TEST(LmiSolveTest, TamperedCertificatesFailTheEigenCheck) {
  // Twin of the test above: the same solution, altered, no longer certifies anything.
  const DelaySystem system = ReducedConsensusSystem(Pentagon(), Gains{0.5, 2, 4, 4});
  const LmiSolution solution = SolveDelayLmi(system, DelayLmi::kTheorem1, 0.2, 0.5);
  ASSERT_TRUE(solution.certified());
  const LyapunovMatrices good = solution.matrices;

  LyapunovMatrices flipped = good;  // P indefinite
  flipped.P(0, 0) = -flipped.P(0, 0) - 1.0;
  EXPECT_FALSE(CheckCertificate(system, DelayLmi::kTheorem1, 0.2, 0.5, flipped).certified);

  LyapunovMatrices heavy_q = good;  // Omega's (1,1) block gains +Q: no longer negative
  heavy_q.Q *= 1e3;
  EXPECT_FALSE(CheckCertificate(system, DelayLmi::kTheorem1, 0.2, 0.5, heavy_q).certified);

  // The claimed certificate is checked at the claimed T only: at 3 T it fails.
  EXPECT_FALSE(CheckCertificate(system, DelayLmi::kTheorem1, 0.6, 0.5, good).certified);
  EXPECT_TRUE(CheckCertificate(system, DelayLmi::kTheorem1, 0.2, 0.5, good).certified);
}

TEST(LmiSolveTest, BeyondTheExactMarginNothingIsCertified) {
  const DelaySystem system = ReducedConsensusSystem(Pentagon(), Gains{0.5, 2, 4, 4});
  const LmiSolution solution = SolveDelayLmi(system, DelayLmi::kTheorem1, 0.3, 0.5);
  EXPECT_FALSE(solution.certified());
  EXPECT_LT(solution.margin, kMarginTolerance);
}

TEST(LmiSolveTest, FullStateSystemIsNeverCertified) {
  // The translation mode (L 1 = 0) makes the full 3n-state LMIs infeasible for every T; the
  // reduced system at the same T is certified.
  const Gains gains{0.5, 2, 4, 4};
  const DelaySystem full = FullConsensusSystem(Pentagon(), gains);
  EXPECT_FALSE(SolveDelayLmi(full, DelayLmi::kTheorem1, 0.05, 0.5).certified());
  EXPECT_TRUE(
      SolveDelayLmi(ReducedConsensusSystem(Pentagon(), gains), DelayLmi::kTheorem1, 0.05, 0.5)
          .certified());
  EXPECT_EQ(FindTmax(full, DelayLmi::kTheorem1, 0.5).status, TmaxStatus::kUnstableWithoutDelay);
}

// --- T_max: the reference figures ------------------------------------------------------------

TEST(TmaxTest, BenchmarkTheorem1) {
  const TmaxResult d0 = FindTmax(Benchmark(), DelayLmi::kTheorem1, 0.0, WithBound(6.1726));
  ASSERT_EQ(d0.status, TmaxStatus::kCertified);
  ExpectWithin(d0.t_max_s, 4.4688, 0.005);
  EXPECT_LE(d0.rejected_s - d0.t_max_s, 1e-4);
  const TmaxResult d5 = FindTmax(Benchmark(), DelayLmi::kTheorem1, 0.5, WithBound(6.1726));
  ASSERT_EQ(d5.status, TmaxStatus::kCertified);
  ExpectWithin(d5.t_max_s, 2.0068, 0.005);
}

TEST(TmaxTest, BenchmarkTheorem2) {
  const TmaxResult result = FindTmax(Benchmark(), DelayLmi::kTheorem2, 0.0, WithBound(6.1726));
  ASSERT_EQ(result.status, TmaxStatus::kCertified);
  ExpectWithin(result.t_max_s, 0.9946, 0.005);
}

TEST(TmaxTest, BenchmarkWirtingerIsTheLeastConservative) {
  const TmaxResult result = FindTmax(Benchmark(), DelayLmi::kWirtinger, 0.0, WithBound(6.1726));
  ASSERT_EQ(result.status, TmaxStatus::kCertified);
  ExpectWithin(result.t_max_s, 6.059, 0.005);
  EXPECT_LT(result.t_max_s, 6.1726);
}

TEST(TmaxTest, SearchWithoutAnUpperBoundFindsTheSameValue) {
  // Doubling from 1 / (|A| + |B|) instead of starting from the exact margin.
  const TmaxResult result = FindTmax(Benchmark(), DelayLmi::kTheorem1, 0.0);
  ASSERT_EQ(result.status, TmaxStatus::kCertified);
  ExpectWithin(result.t_max_s, 4.4688, 0.005);
}

TEST(TmaxTest, PentagonTheorems) {
  const DelaySystem system = ReducedConsensusSystem(Pentagon(), Gains{0.5, 2, 4, 4});
  const TmaxResult t1 = FindTmax(system, DelayLmi::kTheorem1, 0.5, WithBound(0.2607));
  const TmaxResult t2 = FindTmax(system, DelayLmi::kTheorem2, 0.5, WithBound(0.2607));
  ASSERT_EQ(t1.status, TmaxStatus::kCertified);
  ASSERT_EQ(t2.status, TmaxStatus::kCertified);
  ExpectWithin(t1.t_max_s, 0.2437, 0.005);
  ExpectWithin(t2.t_max_s, 0.2437, 0.005);
  EXPECT_GE(t1.t_max_s, t2.t_max_s - 1e-4);  // Theorem 2 is never less conservative
}

TEST(TmaxTest, ChangeOfBasisDoesNotChangeTmax) {
  // z -> M z maps a feasible (P, Q, R) to (M^-T P M^-1, ...): T_max is basis-independent.
  const DelaySystem system = ReducedConsensusSystem(Pentagon(), Gains{0.5, 2, 4, 4});
  std::srand(7);
  const Eigen::MatrixXd m =
      Eigen::MatrixXd::Identity(14, 14) + 0.3 * Eigen::MatrixXd::Random(14, 14);
  const Eigen::MatrixXd m_inv = m.inverse();
  const DelaySystem transformed{m * system.A * m_inv, m * system.B * m_inv};
  const TmaxResult result = FindTmax(transformed, DelayLmi::kTheorem2, 0.0, WithBound(0.2607));
  ASSERT_EQ(result.status, TmaxStatus::kCertified);
  ExpectWithin(result.t_max_s, 0.2437, 0.005);
}

TEST(TmaxTest, PapersGainsAreUnstableWithoutDelay) {
  const DelaySystem system = ReducedConsensusSystem(Pentagon(), Gains{2, 2, 2.5, 4});
  for (DelayLmi kind : {DelayLmi::kTheorem1, DelayLmi::kTheorem2, DelayLmi::kWirtinger}) {
    const TmaxResult result = FindTmax(system, kind, 0.5);
    EXPECT_EQ(result.status, TmaxStatus::kUnstableWithoutDelay) << ToString(kind);
    EXPECT_EQ(result.t_max_s, 0.0);
    EXPECT_EQ(result.solves, 0);
  }
}

TEST(TmaxTest, SearchLogic) {
  // A synthetic oracle certified exactly on [0, 0.3]: bracket and bisection find it to 1e-4.
  auto oracle = [](double t) {
    TmaxTrial trial;
    trial.certified = t <= 0.3;
    return trial;
  };
  const TmaxResult result = SearchTmax(oracle, TmaxOptions{}, 0.01);
  EXPECT_EQ(result.status, TmaxStatus::kCertified);
  EXPECT_LE(result.t_max_s, 0.3);
  EXPECT_GT(result.t_max_s, 0.3 - 1e-4);
  EXPECT_GT(result.rejected_s, 0.3);
  // Twin: an oracle that never certifies gives not_certified with T_max = 0 ...
  const TmaxResult never = SearchTmax([](double) { return TmaxTrial{}; }, TmaxOptions{}, 0.01);
  EXPECT_EQ(never.status, TmaxStatus::kNotCertified);
  EXPECT_EQ(never.t_max_s, 0.0);
  // ... and solver_failed when every trial failed.
  const TmaxResult failed = SearchTmax(
      [](double) {
        TmaxTrial trial;
        trial.solver_failed = true;
        return trial;
      },
      TmaxOptions{}, 0.01);
  EXPECT_EQ(failed.status, TmaxStatus::kSolverFailed);
  // An oracle certified everywhere is capped at max_s.
  TmaxOptions capped_options;
  capped_options.max_s = 10.0;
  const TmaxResult capped = SearchTmax(
      [](double) {
        TmaxTrial trial;
        trial.certified = true;
        return trial;
      },
      capped_options, 1.0);
  EXPECT_TRUE(capped.capped);
  EXPECT_EQ(capped.t_max_s, 10.0);
}

}  // namespace
}  // namespace formation
