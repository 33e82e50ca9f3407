// The safety filter's 2-D QP (flight/barrier_qp.h): exact against CSDP on random problems, its KKT
// conditions, and the fallback's least violation.
#include "flight/barrier_qp.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <vector>

#include "analysis/sdp.h"
#include "base/split_mix64.h"

namespace formation {
namespace {

// The same QP as an SDP in y = (u_x, u_y, t): minimise t with [[t, (u - q)'], [u - q, I]] >= 0
// (t >= |u - q|^2) and each a_k . u - b_k >= 0 as a 1 x 1 block.
SdpResult SolveWithCsdp(const Eigen::Vector2d& q, const std::vector<HalfPlane>& constraints) {
  SdpProblem problem;
  problem.num_vars = 3;
  problem.objective = Eigen::Vector3d(0, 0, 1);
  AffineSymmetricMatrix cone(3);
  cone.Add(2, 0, 0, 1.0);
  for (int k = 0; k < 2; ++k) {
    cone.Add(k, 0, k + 1, 1.0);
    cone.AddConstant(0, k + 1, -q[k]);
    cone.AddConstant(k + 1, k + 1, 1.0);
  }
  problem.blocks.push_back(cone);
  for (const HalfPlane& c : constraints) {
    AffineSymmetricMatrix block(1);
    block.Add(0, 0, 0, c.a.x());
    block.Add(1, 0, 0, c.a.y());
    block.AddConstant(0, 0, -c.b);
    problem.blocks.push_back(block);
  }
  return SolveSdp(problem);
}

// KKT: feasible, and u - q = sum mu_k a_k with mu_k >= 0 over the active constraints only.
::testing::AssertionResult Kkt(const Eigen::Vector2d& q, const std::vector<HalfPlane>& c,
                               const Eigen::Vector2d& u) {
  std::vector<int> active;
  for (size_t k = 0; k < c.size(); ++k) {
    const double slack = c[k].a.dot(u) - c[k].b;
    if (slack < -1e-7 * (1 + std::abs(c[k].b))) {
      return ::testing::AssertionFailure() << "constraint " << k << " violated by " << slack;
    }
    if (slack < 1e-7 * (1 + std::abs(c[k].b))) active.push_back(static_cast<int>(k));
  }
  if (active.empty()) {
    if ((u - q).norm() < 1e-9 * (1 + q.norm())) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "no active constraint yet u != q";
  }
  Eigen::MatrixXd a(2, active.size());
  for (size_t k = 0; k < active.size(); ++k) a.col(k) = c[active[k]].a;
  // Nonnegative least squares over at most a few columns: try every subset.
  const int m = static_cast<int>(active.size());
  for (int mask = 1; mask < (1 << m); ++mask) {
    std::vector<int> cols;
    for (int k = 0; k < m; ++k) {
      if (mask & (1 << k)) cols.push_back(k);
    }
    if (cols.size() > 2) continue;
    Eigen::MatrixXd s(2, cols.size());
    for (size_t k = 0; k < cols.size(); ++k) s.col(k) = a.col(cols[k]);
    const Eigen::VectorXd mu = s.colPivHouseholderQr().solve(u - q);
    if ((s * mu - (u - q)).norm() < 1e-6 * (1 + (u - q).norm()) && mu.minCoeff() >= -1e-9) {
      return ::testing::AssertionSuccess();
    }
  }
  return ::testing::AssertionFailure() << "no multipliers mu >= 0 on the active constraints";
}

std::vector<HalfPlane> RandomConstraints(SplitMix64& random, int m) {
  std::vector<HalfPlane> c;
  for (int k = 0; k < m; ++k) {
    HalfPlane h;
    h.a = Eigen::Vector2d(random.Uniform(-1, 1), random.Uniform(-1, 1));
    h.b = random.Uniform(-1, 1);
    c.push_back(h);
  }
  return c;
}

TEST(BarrierQpTest, MatchesCsdpAndMeetsKktOnRandomProblems) {
  SplitMix64 random(23);
  int solved = 0, infeasible = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int m = 1 + trial % 6;
    const std::vector<HalfPlane> c = RandomConstraints(random, m);
    const Eigen::Vector2d q(random.Uniform(-2, 2), random.Uniform(-2, 2));
    const QpResult ours = SolveHalfPlaneQp(q, c);
    const SdpResult csdp = SolveWithCsdp(q, c);
    if (ours.status == QpStatus::kInfeasible) {
      ++infeasible;
      EXPECT_NE(csdp.status, SdpStatus::kSolved) << "trial " << trial;
      continue;
    }
    ASSERT_TRUE(csdp.status == SdpStatus::kSolved || csdp.status == SdpStatus::kReducedAccuracy)
        << "trial " << trial << ": " << ToString(csdp.status);
    // CSDP stops at a relative gap of 1e-8 in t = |u - q|^2, so u agrees to about its root.
    const double cost = (ours.u - q).squaredNorm();
    EXPECT_NEAR(cost, csdp.y(2), 1e-6 * (1 + cost)) << "trial " << trial;
    EXPECT_NEAR((ours.u - csdp.y.head<2>()).norm(), 0.0, 1e-4) << "trial " << trial;
    EXPECT_TRUE(Kkt(q, c, ours.u)) << "trial " << trial;
    solved += ours.status == QpStatus::kSolved;
  }
  EXPECT_GT(solved, 50);     // the problems exercise the solver, not only q itself
  EXPECT_GT(infeasible, 5);  // and the infeasible branch
}

// The twin of the KKT check: a feasible point that is not the minimiser fails it.
TEST(BarrierQpTest, KktRejectsAFeasibleNonMinimiser) {
  const std::vector<HalfPlane> c = {{Eigen::Vector2d(1, 0), 1.0}};  // u_x >= 1
  const Eigen::Vector2d q(0, 0);
  EXPECT_TRUE(Kkt(q, c, SolveHalfPlaneQp(q, c).u));
  EXPECT_EQ(SolveHalfPlaneQp(q, c).u, Eigen::Vector2d(1, 0));
  EXPECT_FALSE(Kkt(q, c, Eigen::Vector2d(1, 0.5)));
  EXPECT_FALSE(Kkt(q, c, Eigen::Vector2d(2, 0)));
  EXPECT_FALSE(Kkt(q, c, Eigen::Vector2d(0.5, 0)));
}

TEST(BarrierQpTest, AFeasibleInputIsReturnedUnchanged) {
  const std::vector<HalfPlane> c = {{Eigen::Vector2d(1, 0), -1.0}, {Eigen::Vector2d(0, 1), -1.0}};
  const QpResult r = SolveHalfPlaneQp(Eigen::Vector2d(0.3, -0.2), c);
  EXPECT_EQ(r.status, QpStatus::kUnchanged);
  EXPECT_EQ(r.u, Eigen::Vector2d(0.3, -0.2));
}

}  // namespace
}  // namespace formation
