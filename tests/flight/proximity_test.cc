// The uniform grid of flight/proximity.h against every pair, on random and moving points.
#include "flight/proximity.h"

#include <gtest/gtest.h>

#include <set>
#include <tuple>
#include <vector>

#include "base/split_mix64.h"

namespace formation {
namespace {

using PairSet = std::set<std::pair<int, int>>;

PairSet BruteForce(const std::vector<Eigen::Vector2d>& p, double radius) {
  PairSet pairs;
  for (size_t i = 0; i < p.size(); ++i) {
    for (size_t j = i + 1; j < p.size(); ++j) {
      if ((p[i] - p[j]).norm() < radius) pairs.emplace(i, j);
    }
  }
  return pairs;
}

TEST(ProximityTest, FindsExactlyThePairsWithinTheRadiusAsPointsMove) {
  SplitMix64 random(7);
  std::vector<Eigen::Vector2d> p(300);
  for (auto& x : p) x = Eigen::Vector2d(random.Uniform(-100, 100), random.Uniform(-100, 100));
  ProximityGrid grid;
  for (int step = 0; step < 20; ++step) {
    for (auto& x : p) x += Eigen::Vector2d(random.Uniform(-3, 3), random.Uniform(-3, 3));
    grid.Build(p, 12.0);
    PairSet found;
    grid.ForEachPair(12.0, [&](int i, int j, double d2) {
      EXPECT_LT(i, j);
      EXPECT_DOUBLE_EQ(d2, (p[i] - p[j]).squaredNorm());
      EXPECT_TRUE(found.emplace(i, j).second) << "pair " << i << "," << j << " twice";
    });
    EXPECT_EQ(found, BruteForce(p, 12.0)) << "step " << step;
    EXPECT_FALSE(found.empty());
    // A radius below the cell, and the points near one query.
    PairSet smaller;
    grid.ForEachPair(5.0, [&](int i, int j, double) { smaller.emplace(i, j); });
    EXPECT_EQ(smaller, BruteForce(p, 5.0));
    const Eigen::Vector2d q(random.Uniform(-50, 50), random.Uniform(-50, 50));
    std::set<int> near, expected;
    grid.ForEachNear(q, 12.0, [&](int j, double) { near.insert(j); });
    for (size_t j = 0; j < p.size(); ++j) {
      if ((p[j] - q).norm() < 12.0) expected.insert(static_cast<int>(j));
    }
    EXPECT_EQ(near, expected);
  }
}

// Negative coordinates and points on cell borders.
TEST(ProximityTest, CellBordersAndNegativeCoordinates) {
  const std::vector<Eigen::Vector2d> p = {{-10, -10}, {-10, 0}, {0, 0}, {0, -10}, {-0.5, -0.5}};
  ProximityGrid grid;
  grid.Build(p, 10.0);
  PairSet found;
  grid.ForEachPair(10.0, [&](int i, int j, double) { found.emplace(i, j); });
  EXPECT_EQ(found, BruteForce(p, 10.0));
  EXPECT_EQ(found.size(), 3u);  // the inner point and three corners; the sides are 10 apart
}

TEST(ProximityTest, RadiusLargerThanTheCellIsRefused) {
  const std::vector<Eigen::Vector2d> p = {{0, 0}, {1, 1}};
  ProximityGrid grid;
  grid.Build(p, 2.0);
  EXPECT_THROW(grid.ForEachPair(2.5, [](int, int, double) {}), std::invalid_argument);
  EXPECT_THROW(grid.Build(p, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace formation
