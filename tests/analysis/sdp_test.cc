#include "analysis/sdp.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <stdexcept>
#include <thread>
#include <vector>

namespace formation {
namespace {

// minimise y  s.t.  [[y, 1], [1, y]] >= 0  and  y >= lower: the optimum is max(1, lower).
SdpProblem TwoByTwo(double lower) {
  SdpProblem problem;
  problem.num_vars = 1;
  AffineSymmetricMatrix lmi(2);
  lmi.AddConstant(0, 1, 1.0);
  lmi.AddIdentity(0, 1.0);
  AffineSymmetricMatrix bound(1);  // a CSDP DIAG block
  bound.Add(0, 0, 0, 1.0);
  bound.AddConstant(0, 0, -lower);
  problem.blocks = {lmi, bound};
  problem.objective = Eigen::VectorXd::Ones(1);
  return problem;
}

TEST(SdpTest, SolvesASmallLmi) {
  const SdpResult result = SolveSdp(TwoByTwo(0.0));
  ASSERT_EQ(result.status, SdpStatus::kSolved) << result.csdp_code;
  EXPECT_NEAR(result.y(0), 1.0, 1e-6);
  EXPECT_NEAR(result.objective, 1.0, 1e-6);
}

TEST(SdpTest, ScalarBlockIsActive) {
  // Twin: the DIAG block, not the 2x2 LMI, is binding now.
  const SdpResult result = SolveSdp(TwoByTwo(3.0));
  ASSERT_EQ(result.status, SdpStatus::kSolved);
  EXPECT_NEAR(result.y(0), 3.0, 1e-6);
}

TEST(SdpTest, AffineMatrixMergesAndEvaluates) {
  AffineSymmetricMatrix m(3);
  m.Add(0, 2, 0, 1.5);  // stored as (0, 2)
  m.Add(0, 0, 2, 0.5);
  m.Add(1, 1, 1, 2.0);
  m.Add(1, 1, 1, -2.0);  // cancels
  m.AddConstant(1, 1, 4.0);
  ASSERT_EQ(m.entries().size(), 2u);
  const Eigen::MatrixXd f = m.Evaluate(Eigen::Vector2d(2.0, 7.0));
  Eigen::Matrix3d expected;
  expected << 0, 0, 4, 0, 4, 0, 4, 0, 0;
  EXPECT_TRUE(f.isApprox(expected));
  EXPECT_THROW(AffineSymmetricMatrix(2, true).Add(0, 0, 1, 1.0), std::invalid_argument);
}

TEST(SdpTest, DetectsInfeasibility) {
  // y >= 1 and -y >= 0 have no solution.
  SdpProblem problem;
  problem.num_vars = 1;
  AffineSymmetricMatrix both(2, /*diagonal=*/true);
  both.Add(0, 0, 0, 1.0);
  both.AddConstant(0, 0, -1.0);
  both.Add(0, 1, 1, -1.0);
  problem.blocks = {both};
  problem.objective = Eigen::VectorXd::Ones(1);
  const SdpResult result = SolveSdp(problem);
  EXPECT_EQ(result.status, SdpStatus::kInfeasible) << result.csdp_code;
}

TEST(SdpTest, PrintsNothing) {
  testing::internal::CaptureStdout();
  SolveSdp(TwoByTwo(0.0));
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
}

TEST(SdpTest, StopEarlyHookSeesIteratesAndStops) {
  SdpOptions options;
  int calls = 0;
  options.stop_early = [&](const Eigen::VectorXd& y) {
    EXPECT_EQ(y.size(), 1);
    return ++calls == 3;
  };
  const SdpResult result = SolveSdp(TwoByTwo(0.0), options);
  EXPECT_EQ(calls, 3);
  EXPECT_EQ(result.status, SdpStatus::kStoppedEarly);
  // Twin: without the hook CSDP iterates to the optimum.
  EXPECT_EQ(SolveSdp(TwoByTwo(0.0)).status, SdpStatus::kSolved);
}

TEST(SdpTest, ExceptionsInTheHookPropagate) {
  SdpOptions options;
  options.stop_early = [](const Eigen::VectorXd&) -> bool { throw std::runtime_error("boom"); };
  EXPECT_THROW(SolveSdp(TwoByTwo(0.0), options), std::runtime_error);
  EXPECT_EQ(SolveSdp(TwoByTwo(0.0)).status, SdpStatus::kSolved);  // state was reset
}

TEST(SdpTest, ConcurrentCallsAreSerialised) {
  std::vector<double> answers(4, 0.0);
  std::vector<std::thread> threads;
  for (int i = 0; i < 4; ++i) {
    threads.emplace_back([&answers, i] { answers[i] = SolveSdp(TwoByTwo(i)).y(0); });
  }
  for (std::thread& t : threads) t.join();
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(answers[i], std::max(1.0, double(i)), 1e-6);
}

TEST(SdpTest, RejectsMalformedProblems) {
  SdpProblem unused = TwoByTwo(0.0);
  unused.num_vars = 2;
  unused.objective = Eigen::VectorXd::Ones(2);
  EXPECT_THROW(SolveSdp(unused), std::invalid_argument);  // y_1 appears nowhere
  SdpProblem short_objective = TwoByTwo(0.0);
  short_objective.objective.resize(0);
  EXPECT_THROW(SolveSdp(short_objective), std::invalid_argument);
}

}  // namespace
}  // namespace formation
