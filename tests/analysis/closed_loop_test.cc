#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <fstream>
#include <string>
#include <vector>

#include "analysis/delay_system.h"
#include "analysis/eigen_solvers.h"
#include "base/errors.h"
#include "support/delay_systems.h"
#include "support/temp_dir.h"

namespace formation {
namespace {

using testing::Pentagon;

// The paper's B as printed: -k2 L + k4 H and +k3 I in the acceleration rows.
DelaySystem AsPrinted(const Topology& topology, const Gains& g) {
  DelaySystem system = ReducedConsensusSystem(topology, g);
  const int n = topology.size();
  system.B.block(2 * n - 1, n - 1, n, n) += 2.0 * g.k4 * InformedMatrix(topology);
  system.B.block(2 * n - 1, 2 * n - 1, n, n) += 2.0 * g.k3 * Eigen::MatrixXd::Identity(n, n);
  return system;
}

std::vector<std::complex<double>> Eigenvalues(const Eigen::MatrixXd& m) {
  const Eigen::VectorXcd values = EigenEigenvalues(m);
  std::vector<std::complex<double>> eig(values.begin(), values.end());
  std::sort(eig.begin(), eig.end(), [](auto a, auto b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  return eig;
}

TEST(ClosedLoopTest, FullSystemHasTheStabilisingSigns) {
  const Gains g{1, 3, 4, 4};
  const DelaySystem full = FullConsensusSystem(Pentagon(), g);
  ASSERT_EQ(full.size(), 15);
  const Eigen::MatrixXd l = InNeighbourLaplacian(Pentagon());
  const Eigen::MatrixXd h = InformedMatrix(Pentagon());
  EXPECT_TRUE(full.B.block(10, 0, 5, 5).isApprox(-1.0 * l));
  EXPECT_TRUE(full.B.block(10, 5, 5, 5).isApprox(-(3.0 * l + 4.0 * h)));
  EXPECT_TRUE(full.B.block(10, 10, 5, 5).isApprox(-4.0 * Eigen::MatrixXd::Identity(5, 5)));
  EXPECT_TRUE(full.B.topRows(10).isZero());
  EXPECT_TRUE(full.A.block(0, 5, 5, 5).isIdentity());
  EXPECT_TRUE(full.A.block(5, 10, 5, 5).isIdentity());
}

TEST(ClosedLoopTest, TranslationIsAnEquilibriumOfTheFullSystem) {
  // L 1 = 0: [1; 0; 0] is in the kernel of A and B, so the full loop has the root s = 0.
  const DelaySystem full = FullConsensusSystem(Pentagon(), Gains{1, 3, 4, 4});
  Eigen::VectorXd translation = Eigen::VectorXd::Zero(15);
  translation.head(5).setOnes();
  EXPECT_NEAR((full.A * translation).norm(), 0.0, 1e-15);
  EXPECT_NEAR((full.B * translation).norm(), 0.0, 1e-15);
  EXPECT_NEAR(SpectralAbscissa(full), 0.0, 1e-9);
}

TEST(ClosedLoopTest, ReductionIsExact) {
  // Tr A = Ar Tr, Tr B = Br Tr with Tr = diag(E, I, I), and spec(A + B e^{-s tau}) = spec of the
  // reduced loop plus the zero mode, for any s.
  const Gains g{0.5, 2, 4, 4};
  const DelaySystem full = FullConsensusSystem(Pentagon(), g);
  const DelaySystem reduced = ReducedConsensusSystem(Pentagon(), g);
  ASSERT_EQ(reduced.size(), 14);
  Eigen::MatrixXd tr = Eigen::MatrixXd::Zero(14, 15);
  tr.block(0, 0, 4, 1).setConstant(-1.0);
  tr.block(0, 1, 4, 4).setIdentity();
  tr.block(4, 5, 10, 10).setIdentity();
  EXPECT_NEAR((tr * full.A - reduced.A * tr).norm(), 0.0, 1e-14);
  EXPECT_NEAR((tr * full.B - reduced.B * tr).norm(), 0.0, 1e-14);
  for (double z : {1.0, 0.3, -0.7}) {  // e^{-s tau} for a few real s tau
    std::vector<std::complex<double>> full_eig = Eigenvalues(full.A + z * full.B);
    std::vector<std::complex<double>> reduced_eig = Eigenvalues(reduced.A + z * reduced.B);
    reduced_eig.push_back(0.0);
    std::sort(reduced_eig.begin(), reduced_eig.end(), [](auto a, auto b) {
      return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
    });
    ASSERT_EQ(full_eig.size(), reduced_eig.size());
    for (size_t i = 0; i < full_eig.size(); ++i) {
      EXPECT_NEAR(std::abs(full_eig[i] - reduced_eig[i]), 0.0, 1e-6) << "z=" << z << " i=" << i;
    }
  }
}

TEST(ClosedLoopTest, SpectralAbscissaOfTheProjectAndPaperGains) {
  EXPECT_NEAR(SpectralAbscissa(ReducedConsensusSystem(Pentagon(), Gains{1, 3, 4, 4})), -0.19, 0.01);
  EXPECT_NEAR(SpectralAbscissa(ReducedConsensusSystem(Pentagon(), Gains{2, 2, 2.5, 4})), 0.129,
              0.001);
}

TEST(ClosedLoopTest, PrintedSignsArePositiveFeedback) {
  // Twin of the test above: the paper's printed B is unstable even for stabilising gains, with
  // its largest real eigenvalue at +3.11 for the paper's gains.
  EXPECT_GT(SpectralAbscissa(AsPrinted(Pentagon(), Gains{1, 3, 4, 4})), 0.5);
  EXPECT_NEAR(SpectralAbscissa(AsPrinted(Pentagon(), Gains{2, 2, 2.5, 4})), 3.11, 0.01);
}

TEST(ClosedLoopTest, RejectsBadTopologies) {
  EXPECT_THROW(ReducedConsensusSystem(Topology{{{}}, {true}}, Gains{}), std::invalid_argument);
  EXPECT_THROW(FullConsensusSystem(Topology{{{1}, {5}}, {true, false}}, Gains{}),
               std::invalid_argument);
  EXPECT_THROW(FullConsensusSystem(Topology{{{0}, {0}}, {true, false}}, Gains{}),
               std::invalid_argument);
  EXPECT_THROW(FullConsensusSystem(Topology{{{1}, {0}}, {true}}, Gains{}), std::invalid_argument);
}

// --- JSON input -----------------------------------------------------------------------------

// The JSON inputs of this file's tests, removed at exit.
const formation::testing::TempDir& InputDir() {
  static const formation::testing::TempDir dir("closed_loop_test");
  return dir;
}

std::string WriteFile(const std::string& name, const std::string& text) {
  const std::string path = InputDir().Path(name);
  std::ofstream(path) << text;
  return path;
}

// The InputError message of loading `text`, or "" if it loaded.
std::string LoadError(const std::string& name, const std::string& text) {
  try {
    LoadDelaySystemJson(WriteFile(name, text));
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(DelaySystemJsonTest, LoadsAGenericSystem) {
  const DelaySystem system = LoadDelaySystemJson(
      WriteFile("benchmark.json", R"({"A": [[-2, 0], [0, -0.9]], "B": [[-1, 0], [-1, -1]]})"));
  ASSERT_EQ(system.size(), 2);
  EXPECT_EQ(system.A(1, 1), -0.9);
  EXPECT_EQ(system.B(1, 0), -1.0);
  EXPECT_EQ(system.B(0, 1), 0.0);
}

TEST(DelaySystemJsonTest, NonSquareAIsRejectedNamingTheField) {
  const std::string message =
      LoadError("nonsquare.json", R"({"A": [[1, 2, 3], [4, 5, 6]], "B": [[1, 0], [0, 1]]})");
  EXPECT_NE(message.find("nonsquare.json"), std::string::npos) << message;
  EXPECT_NE(message.find("\"A\""), std::string::npos) << message;
  EXPECT_NE(message.find("square"), std::string::npos) << message;
  EXPECT_NE(message.find("2x3"), std::string::npos) << message;
}

TEST(DelaySystemJsonTest, EveryMalformedInputIsNamed) {
  struct Case {
    const char* text;
    const char* must_contain;
  };
  const Case cases[] = {
      {R"({"A": [[1]]})", "field \"B\" is missing"},
      {R"({"B": [[1]]})", "field \"A\" is missing"},
      {R"({"A": [[1, 0], [0]], "B": [[1, 0], [0, 1]]})", "\"A\" row 1: has 1 entries"},
      {R"({"A": [[1, "x"], [0, 1]], "B": [[1, 0], [0, 1]]})",
       "\"A\" row 0 entry 1: expected a number"},
      {R"({"A": [[1, 0], [0, 1]], "B": [[1]]})", "field \"B\": expected 2x2"},
      {R"({"A": [[1e999]], "B": [[0]]})", "finite"},
      {R"({"A": [], "B": [[0]]})", "non-empty array of rows"},
      {R"({"A": 3, "B": [[0]]})", "non-empty array of rows"},
      {R"([1, 2])", "expected an object"},
      {R"({"A": [[1]], "B": )", "not valid JSON"},
  };
  for (const Case& c : cases) {
    const std::string message = LoadError("bad.json", c.text);
    EXPECT_NE(message.find("bad.json"), std::string::npos) << c.text << " -> " << message;
    EXPECT_NE(message.find(c.must_contain), std::string::npos) << c.text << " -> " << message;
  }
}

TEST(DelaySystemJsonTest, MissingFileIsAnInputError) {
  EXPECT_THROW(LoadDelaySystemJson(InputDir().Path("no_such_file.json")), InputError);
}

}  // namespace
}  // namespace formation
