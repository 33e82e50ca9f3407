// The slot assignment against brute force over every permutation, its invariance under a
// translation of the scatter, and its preconditions.
#include "fleet/slot_assignment.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "base/demand.h"
#include "base/split_mix64.h"

namespace formation {
namespace {

std::vector<Eigen::Vector2d> Scatter(SplitMix64& random, int n, double half_width) {
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < n; ++i) {
    const double x = random.Uniform(-half_width, half_width);
    points.emplace_back(x, random.Uniform(-half_width, half_width));
  }
  return points;
}

double BruteForceCost(const std::vector<Eigen::Vector2d>& from,
                      const std::vector<Eigen::Vector2d>& to) {
  std::vector<int> sigma(from.size());
  std::iota(sigma.begin(), sigma.end(), 0);
  double best = INFINITY;
  do {
    best = std::min(best, AssignmentCost(from, to, sigma));
  } while (std::next_permutation(sigma.begin(), sigma.end()));
  return best;
}

bool IsPermutation(std::vector<int> sigma) {
  std::sort(sigma.begin(), sigma.end());
  for (size_t k = 0; k < sigma.size(); ++k) {
    if (sigma[k] != static_cast<int>(k)) return false;
  }
  return true;
}

TEST(SlotAssignmentTest, MatchesBruteForceOnSmallCases) {
  SplitMix64 random(11);
  for (int n = 1; n <= 7; ++n) {
    for (int trial = 0; trial < 20; ++trial) {
      const auto from = Scatter(random, n, 100), to = Scatter(random, n, 30);
      const std::vector<int> sigma = MinSquaredDistanceAssignment(from, to);
      ASSERT_EQ(sigma.size(), static_cast<size_t>(n));
      ASSERT_TRUE(IsPermutation(sigma));
      const double brute = BruteForceCost(from, to);
      // Integer costs at 1e-12 of the largest term: equal to brute force far inside 1e-6 m^2.
      EXPECT_NEAR(AssignmentCost(from, to, sigma), brute, 1e-6) << "n " << n << " trial " << trial;
    }
  }
}

// Twin: the brute force does tell assignments apart (the identity is worse on a crossing case).
TEST(SlotAssignmentTest, TheIdentityOfACrossingCaseCostsMore) {
  const std::vector<Eigen::Vector2d> from = {{-10, 0}, {10, 0}}, to = {{9, 0}, {-9, 0}};
  const std::vector<int> sigma = MinSquaredDistanceAssignment(from, to);
  EXPECT_EQ(sigma, (std::vector<int>{1, 0}));
  EXPECT_GT(AssignmentCost(from, to, {0, 1}), BruteForceCost(from, to) + 1);
  EXPECT_NEAR(AssignmentCost(from, to, sigma), BruteForceCost(from, to), 1e-12);
}

TEST(SlotAssignmentTest, ATranslatedScatterGetsTheSameAssignment) {
  SplitMix64 random(5);
  const auto from = Scatter(random, 40, 100), to = Scatter(random, 40, 60);
  std::vector<Eigen::Vector2d> moved = from;
  for (auto& p : moved) p += Eigen::Vector2d(250, -600);
  EXPECT_EQ(MinSquaredDistanceAssignment(from, to), MinSquaredDistanceAssignment(moved, to));
}

TEST(SlotAssignmentTest, PreconditionsAreChecked) {
  EXPECT_THROW(MinSquaredDistanceAssignment({{0, 0}}, {}), DemandError);
  EXPECT_THROW(MinSquaredDistanceAssignment({{0, NAN}}, {{0, 0}}), DemandError);
  EXPECT_TRUE(MinSquaredDistanceAssignment({}, {}).empty());
}

}  // namespace
}  // namespace formation
