#include "fleet/graph.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <complex>

#include "support/delay_systems.h"

namespace formation {
namespace {

// The paper's graph: N1={2}, N2={3,5}, N3={4}, N4={1}, N5={3} (zero-based in delay_systems.h).
Topology PaperTopology() { return testing::Pentagon(); }

TEST(GraphTest, LaplacianFromNeighbourSets) {
  const Eigen::MatrixXd laplacian = InNeighbourLaplacian(PaperTopology());
  Eigen::MatrixXd expected(5, 5);
  expected << 1, -1, 0, 0, 0,  //
      0, 2, -1, 0, -1,         //
      0, 0, 1, -1, 0,          //
      -1, 0, 0, 1, 0,          //
      0, 0, -1, 0, 1;
  EXPECT_EQ(laplacian, expected);
  EXPECT_NEAR((laplacian * Eigen::VectorXd::Ones(5)).norm(), 0.0, 1e-15);
}

TEST(GraphTest, PaperLaplacianHasComplexEigenvalues) {
  // The eigenvalues {0, 1 +- j, 2, 2} are why the paper's printed gains are unstable.
  Eigen::EigenSolver<Eigen::MatrixXd> solver(InNeighbourLaplacian(PaperTopology()));
  std::vector<std::complex<double>> eig(solver.eigenvalues().begin(), solver.eigenvalues().end());
  auto has = [&](std::complex<double> z) {
    return std::any_of(eig.begin(), eig.end(), [&](auto e) { return std::abs(e - z) < 1e-6; });
  };
  EXPECT_TRUE(has({0, 0}));
  EXPECT_TRUE(has({1, 1}));
  EXPECT_TRUE(has({1, -1}));
  EXPECT_TRUE(has({2, 0}));
}

TEST(GraphTest, InformedMatrixIsDiagonalIndicator) {
  const Eigen::MatrixXd h = InformedMatrix(PaperTopology());
  EXPECT_EQ(h.diagonal(), (Eigen::VectorXd(5) << 0, 1, 0, 0, 1).finished());
  EXPECT_EQ(h.sum(), 2.0);
}

TEST(GraphTest, EveryDroneReachableInPaperGraph) {
  EXPECT_TRUE(UnreachableFromInformed(PaperTopology()).empty());
}

TEST(GraphTest, CutOffDronesAreNamed) {
  // Drone 0 hears only drone 1, drone 1 hears only drone 0: nobody passes xi* to them.
  Topology topology{{{1}, {0}, {3}, {2}}, {false, false, true, false}};
  EXPECT_EQ(UnreachableFromInformed(topology), (std::vector<int>{0, 1}));
}

}  // namespace
}  // namespace formation
