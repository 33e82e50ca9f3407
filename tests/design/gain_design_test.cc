// Gain design: the NLP's derivatives, its CSDP-built start, the decay search, the design's
// statuses, the model surgery and the command's flags. Small fleets keep every test fast; the
// pentagon design itself is in the documented command and bench/design_bench.cc.
#include "design/gain_design.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Eigenvalues>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>

#include "analysis/delay_system.h"
#include "analysis/eigen_solvers.h"
#include "analysis/lmi.h"
#include "analysis/tmax.h"
#include "base/errors.h"
#include "design/decay_search.h"
#include "design/design_nlp.h"
#include "design/design_report.h"
#include "design/ipopt_design.h"
#include "design/model_gains.h"
#include "design/random_search.h"
#include "fleet/model.h"
#include "support/fleet_xml.h"
#include "support/subprocess.h"
#include "support/temp_dir.h"

namespace formation {
namespace {

namespace fs = std::filesystem;

// Three drones in a directed ring, drone 0 informed: reduced size 8.
Topology Ring3() {
  Topology t;
  t.neighbours = {{2}, {0}, {1}};
  t.informed = {true, false, false};
  return t;
}

Topology Pentagon() { return LoadFleet(FORMATION_SOURCE_DIR "/models/pentagon5.xml").topology; }

std::vector<double> RandomPoint(const DesignNlp& nlp, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> x(nlp.num_variables());
  for (double& v : x) v = u(rng);
  for (int i = 0; i < 5; ++i) x[i] = 1.0 + 0.5 * u(rng);
  return x;
}

// max |FD - analytic| of the Jacobian (central differences of the constraints).
double JacobianError(const DesignNlp& nlp, const std::vector<double>& x) {
  const Eigen::MatrixXd jac = nlp.DenseJacobian(x.data());
  const double h = 1e-6;
  double error = 0.0;
  std::vector<double> gp(nlp.num_constraints()), gm(nlp.num_constraints());
  for (int v = 0; v < nlp.num_variables(); ++v) {
    std::vector<double> xp = x, xm = x;
    xp[v] += h;
    xm[v] -= h;
    nlp.Constraints(xp.data(), gp.data());
    nlp.Constraints(xm.data(), gm.data());
    for (int c = 0; c < nlp.num_constraints(); ++c) {
      error = std::max(error, std::abs((gp[c] - gm[c]) / (2 * h) - jac(c, v)));
    }
  }
  return error;
}

Eigen::MatrixXd DenseHessian(const DesignNlp& nlp, const std::vector<double>& x,
                             const std::vector<double>& lambda) {
  const int nnz = nlp.hessian_nonzeros();
  std::vector<int> rows(nnz), cols(nnz);
  std::vector<double> values(nnz);
  nlp.HessianStructure(rows.data(), cols.data());
  nlp.HessianValues(x.data(), 1.0, lambda.data(), values.data());
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(nlp.num_variables(), nlp.num_variables());
  for (int i = 0; i < nnz; ++i) {
    EXPECT_GE(rows[i], cols[i]) << "Hessian entries must be in the lower triangle";
    h(rows[i], cols[i]) += values[i];
    if (rows[i] != cols[i]) h(cols[i], rows[i]) += values[i];
  }
  return h;
}

// max |FD of J' lambda - H| with H evaluated at `hessian_lambda`.
double HessianError(const DesignNlp& nlp, const std::vector<double>& x,
                    const std::vector<double>& lambda, const std::vector<double>& hessian_lambda) {
  const Eigen::MatrixXd h = DenseHessian(nlp, x, hessian_lambda);
  const Eigen::Map<const Eigen::VectorXd> l(lambda.data(), lambda.size());
  const double step = 1e-6;
  double error = 0.0;
  for (int v = 0; v < nlp.num_variables(); ++v) {
    std::vector<double> xp = x, xm = x;
    xp[v] += step;
    xm[v] -= step;
    const Eigen::VectorXd fd = (nlp.DenseJacobian(xp.data()).transpose() * l -
                                nlp.DenseJacobian(xm.data()).transpose() * l) /
                               (2 * step);
    error = std::max(error, (fd - h.col(v)).cwiseAbs().maxCoeff());
  }
  return error;
}

TEST(DesignNlpTest, SparseJacobianMatchesDenseAndFiniteDifferences) {
  const DesignNlp nlp(ReducedGainLinearSystem(Ring3()), {});
  const std::vector<double> x = RandomPoint(nlp, 1);
  const int nnz = nlp.jacobian_nonzeros();
  std::vector<int> rows(nnz), cols(nnz);
  std::vector<double> values(nnz);
  nlp.JacobianStructure(rows.data(), cols.data());
  nlp.JacobianValues(x.data(), values.data());
  Eigen::MatrixXd sparse = Eigen::MatrixXd::Zero(nlp.num_constraints(), nlp.num_variables());
  for (int i = 0; i < nnz; ++i) sparse(rows[i], cols[i]) += values[i];
  const Eigen::MatrixXd dense = nlp.DenseJacobian(x.data());
  EXPECT_EQ((sparse - dense).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_GT(dense.cwiseAbs().maxCoeff(), 1.0);
  EXPECT_LT(JacobianError(nlp, x), 1e-7);
}

TEST(DesignNlpTest, ExactHessianMatchesFiniteDifferences) {
  const DesignNlp nlp(ReducedGainLinearSystem(Ring3()), {});
  const std::vector<double> x = RandomPoint(nlp, 2);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> lambda(nlp.num_constraints());
  for (double& v : lambda) v = u(rng);
  EXPECT_LT(HessianError(nlp, x, lambda, lambda), 1e-6);
}

// Twin: the same check flags a Hessian built with one wrong multiplier.
TEST(DesignNlpTest, FiniteDifferenceCheckDetectsAWrongHessian) {
  const DesignNlp nlp(ReducedGainLinearSystem(Ring3()), {});
  const std::vector<double> x = RandomPoint(nlp, 2);
  std::vector<double> lambda(nlp.num_constraints(), 0.3);
  std::vector<double> wrong = lambda;
  wrong[5] += 0.1;  // an Omega row
  EXPECT_GT(HessianError(nlp, x, lambda, wrong), 1e-3);
}

TEST(DesignNlpTest, ReducedSystemIsLinearInTheGains) {
  const Topology topology = Pentagon();
  const GainLinearSystem system = ReducedGainLinearSystem(topology);
  const DelaySystem reference = ReducedConsensusSystem(topology, Gains{1, 3, 4, 4});
  EXPECT_EQ((system.A - reference.A).norm(), 0.0);
  EXPECT_LT((system.DelayedMatrix({1, 3, 4, 4}) - reference.B).norm(), 1e-14);
  EXPECT_EQ(system.size(), 14);
}

TEST(DesignNlpTest, SolveLyapunovSolvesTheEquation) {
  const GainLinearSystem system = ReducedGainLinearSystem(Pentagon());
  const Eigen::MatrixXd a = system.A + system.DelayedMatrix({1, 3, 4, 4});
  const Eigen::MatrixXd c = Eigen::MatrixXd::Identity(14, 14);
  const Eigen::MatrixXd x = SolveLyapunov(a, c);
  EXPECT_LT((a.transpose() * x + x * a + c).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_GT(SymmetricEigenvalues(x).minCoeff(), 0.0);  // A Hurwitz
}

// The start point built from CSDP's Theorem 1 solution satisfies every equality, and the NLP's
// Omega is lmi.h's (unscaled R = T Rt).
TEST(DesignNlpTest, CsdpStartPointIsFeasible) {
  const Topology topology = Pentagon();
  const GainLinearSystem system = ReducedGainLinearSystem(topology);
  const std::array<double, 4> k = {1, 3, 4, 4};
  const DelaySystem loop{system.A, system.DelayedMatrix(k)};
  const double t = 0.18;  // below the certified 0.2236
  const LmiSolution lmi = SolveDelayLmi(loop, DelayLmi::kTheorem1, t, 0.5);
  ASSERT_TRUE(lmi.certified());
  DesignNlpConfig config;
  config.gamma = 0.15;
  const DesignNlp nlp(system, config);
  const Eigen::MatrixXd eye = Eigen::MatrixXd::Identity(14, 14);
  std::vector<double> x;
  EXPECT_TRUE(nlp.InitialPoint(k, t, lmi.matrices.P, lmi.matrices.Q, lmi.matrices.R / t,
                               SolveLyapunov(loop.A + loop.B + 0.15 * eye, eye), &x));
  std::vector<double> g(nlp.num_constraints());
  nlp.Constraints(x.data(), g.data());
  EXPECT_LT(Eigen::Map<Eigen::VectorXd>(g.data(), g.size()).cwiseAbs().maxCoeff(), 1e-12);
  // Omega agrees with the analysis library's dense evaluation, up to the trace scaling.
  const double scale = lmi.matrices.P.trace() + lmi.matrices.Q.trace() + lmi.matrices.R.trace() / t;
  const Eigen::MatrixXd reference =
      EvaluateOmega(loop, DelayLmi::kTheorem1, t, 0.5, lmi.matrices) / scale;
  const Eigen::MatrixXd omega = nlp.Omega(x.data());
  EXPECT_LT((omega - reference).cwiseAbs().maxCoeff(), 1e-6 * 10);  // eps and clamping aside
}

// Twin: at a T beyond the certified bound the CSDP solution is not a certificate and the start
// point cannot be strictly feasible.
TEST(DesignNlpTest, StartPointBeyondTmaxIsNotStrictlyFeasible) {
  const GainLinearSystem system = ReducedGainLinearSystem(Pentagon());
  const std::array<double, 4> k = {1, 3, 4, 4};
  const DelaySystem loop{system.A, system.DelayedMatrix(k)};
  const double t = 0.3;  // above the certified 0.2236
  const LmiSolution lmi = SolveDelayLmi(loop, DelayLmi::kTheorem1, t, 0.5);
  EXPECT_FALSE(lmi.certified());
  const DesignNlp nlp(system, {});
  const Eigen::MatrixXd eye = Eigen::MatrixXd::Identity(14, 14);
  std::vector<double> x;
  EXPECT_FALSE(nlp.InitialPoint(k, t, lmi.matrices.P, lmi.matrices.Q, lmi.matrices.R / t,
                                SolveLyapunov(loop.A + loop.B + 0.15 * eye, eye), &x));
}

TEST(GainBoundsTest, ParsesValidBounds) {
  const GainBounds b = ParseGainBounds("0.05:20", "--gain-bounds");
  EXPECT_DOUBLE_EQ(b.lo, 0.05);
  EXPECT_DOUBLE_EQ(b.hi, 20.0);
}

TEST(GainBoundsTest, RejectsMalformedBoundsNamingTheFlag) {
  for (const char* bad :
       {"5:1", "1:1", "0:1", "-1:2", "abc", "1:", ":2", "1:2:3", "nan:2", "1:inf", ""}) {
    try {
      ParseGainBounds(bad, "--gain-bounds");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--gain-bounds"), std::string::npos) << e.what();
    }
  }
}

TEST(RoundingTest, RoundsToSignificantDigitsInsideTheBounds) {
  EXPECT_DOUBLE_EQ(RoundToSignificant(0.326866, 4, 0.05, 20), 0.3269);
  EXPECT_DOUBLE_EQ(RoundToSignificant(1.19117, 4, 0.05, 20), 1.191);
  EXPECT_DOUBLE_EQ(RoundToSignificant(19.99996, 4, 0.05, 20), 20.0);
  EXPECT_DOUBLE_EQ(RoundToSignificant(0.0500004, 4, 0.05, 20), 0.05);
  // Rounding to nearest would leave the box: it rounds inwards instead.
  EXPECT_DOUBLE_EQ(RoundToSignificant(0.123449, 4, 0.12345, 20), 0.1235);
  EXPECT_DOUBLE_EQ(RoundToSignificant(1.23449, 4, 0.05, 1.23449), 1.234);
}

TEST(DecaySearchTest, MovesThePapersUnstableGainsToTheDecayRate) {
  const GainLinearSystem system = ReducedGainLinearSystem(Pentagon());
  EXPECT_GT(SpectralAbscissa({system.A, system.DelayedMatrix({2, 2, 2.5, 4})}), 0.0);
  const DecaySearchResult r = SearchDecayRate(system, {2, 2, 2.5, 4}, 0.162, 0.05, 20);
  EXPECT_TRUE(r.reached);
  EXPECT_GE(-SpectralAbscissa({system.A, system.DelayedMatrix(r.k)}), 0.162);
  for (double k : r.k) {
    EXPECT_GE(k, 0.05);
    EXPECT_LE(k, 20.0);
  }
}

// Twin: a decay rate no gain in the box reaches is reported as not reached, within the
// evaluation budget.
TEST(DecaySearchTest, ReportsAnUnreachableDecayRate) {
  const GainLinearSystem system = ReducedGainLinearSystem(Pentagon());
  const DecaySearchResult r = SearchDecayRate(system, {1, 3, 4, 4}, 5.0, 0.05, 20, 2000);
  EXPECT_FALSE(r.reached);
  EXPECT_LT(r.decay_rate, 5.0);
  EXPECT_LE(r.evaluations, 2000 + 5);
}

GainDesignOptions SmallDesign() {
  GainDesignOptions o;
  o.d = 0.5;
  o.min_decay = 0.15;
  o.starts = 1;
  o.start_gains = Gains{1, 3, 4, 4};
  o.max_iterations = 150;
  o.max_run_seconds = 60;
  return o;
}

// The design certifies more than its start on a small fleet, and the reported T_max is the
// CSDP bisection's at the reported (rounded) gains, not Ipopt's T.
TEST(GainDesignTest, DesignBeatsItsStartAndReportsTheCertifiedNumber) {
  const Topology topology = Ring3();
  const GainDesignOptions o = SmallDesign();
  const GainCertificate start = CertifyGains(topology, o.start_gains, o.d, o.min_decay);
  ASSERT_TRUE(start.certified());
  const GainDesignResult r = DesignGains(topology, o);
  ASSERT_EQ(r.status, GainDesignStatus::kDesignedAndCertified) << r.message;
  EXPECT_GT(r.certificate.tmax.t_max_s, start.tmax.t_max_s);
  EXPECT_LE(r.certificate.spectral_abscissa, -o.min_decay);
  const TmaxResult again =
      FindTmax(ReducedConsensusSystem(topology, r.gains), DelayLmi::kTheorem1, o.d);
  EXPECT_NEAR(again.t_max_s, r.certificate.tmax.t_max_s, 2e-4);
  EXPECT_LE(r.certificate.tmax.t_max_s, r.certificate.exact_margin.tau_s);
  for (double k : r.gains.AsArray()) {
    EXPECT_EQ(RoundToSignificant(k, 4, o.bounds.lo, o.bounds.hi), k);  // reported as rounded
  }
  ASSERT_EQ(r.starts.size(), 1u);
  EXPECT_EQ(r.starts[0].outcome, DesignStartOutcome::kCertified);
  EXPECT_GT(r.iterations, 0);
}

// From an unstable start the decay search hands Ipopt a feasible start. (On the pentagon the
// paper's gains are such a start, see DecaySearchTest; on this ring they are stable.)
TEST(GainDesignTest, DesignFromAnUnstableStart) {
  const Topology topology = Ring3();
  GainDesignOptions o = SmallDesign();
  o.start_gains = Gains{10, 0.1, 0.5, 0.1};
  ASSERT_GT(SpectralAbscissa(ReducedConsensusSystem(topology, o.start_gains)), 0.0);
  const GainDesignResult r = DesignGains(topology, o);
  ASSERT_EQ(r.status, GainDesignStatus::kDesignedAndCertified) << r.message;
  EXPECT_TRUE(r.starts[0].phase1);
  EXPECT_GT(r.certificate.tmax.t_max_s, 0.0);
}

// Twin of the two above: a decay rate out of reach is a clear failure, not a design.
TEST(GainDesignTest, UnreachableDecayRateIsConstraintsInfeasible) {
  GainDesignOptions o = SmallDesign();
  o.min_decay = 5.0;
  o.starts = 2;
  const GainDesignResult r = DesignGains(Ring3(), o);
  EXPECT_EQ(r.status, GainDesignStatus::kConstraintsInfeasible) << r.message;
  EXPECT_LT(r.best_start, 0);
  for (const DesignStartReport& s : r.starts) {
    EXPECT_EQ(s.outcome, DesignStartOutcome::kDecayInfeasible);
  }
  const nlohmann::json j = ToJson(r, o);
  EXPECT_EQ(j["status"], "constraints_infeasible");
  EXPECT_TRUE(j["gains"].is_null());
  EXPECT_EQ(j["theorem1_tmax_s"], 0.0);
}

// Gains in [0.05, 0.1]: k2 k3 <= 0.01 < k1, no stable loop (the spectral abscissa stays above
// +0.2 over the box). Even a bare stability requirement is infeasible.
TEST(GainDesignTest, BoundsExcludingEveryStableGainAreConstraintsInfeasible) {
  GainDesignOptions o = SmallDesign();
  o.min_decay = 0.0;
  o.bounds = {0.05, 0.1};
  o.starts = 2;
  const GainDesignResult r = DesignGains(Pentagon(), o);
  EXPECT_EQ(r.status, GainDesignStatus::kConstraintsInfeasible) << r.message;
  EXPECT_EQ(r.total_iterations, 0);  // Ipopt never ran
}

TEST(GainDesignTest, JsonHasTheDocumentedKeys) {
  const GainDesignOptions o = SmallDesign();
  const GainDesignResult r = DesignGains(Ring3(), o);
  const nlohmann::json j = ToJson(r, o);
  for (const char* key : {"gains", "theorem1_tmax_s", "spectral_abscissa", "exact_margin_s",
                          "ipopt_status", "iterations", "wall_s", "status", "starts"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["gains"].size(), 4u);
  EXPECT_EQ(j["theorem1_tmax_s"], r.certificate.tmax.t_max_s);
}

// --bound smallgain on a small fleet: a certified design whose re-certified small-gain bound (the
// guaranteed test at the rounded gains, default options) is at least the start gains', never
// above the exact constant-delay margin, at the required decay rate.
TEST(GainDesignTest, SmallGainDesignCertifiesAtLeastItsStart) {
  const Topology topology = Ring3();
  GainDesignOptions o = SmallDesign();
  o.bound = DesignBound::kSmallGain;
  o.search_evaluations = 80;
  const GainCertificate start = CertifySmallGain(topology, o.start_gains, o.min_decay);
  ASSERT_TRUE(start.certified()) << start.small_gain.reason;
  const GainDesignResult r = DesignGains(topology, o);
  ASSERT_EQ(r.status, GainDesignStatus::kDesignedAndCertified) << r.message;
  EXPECT_EQ(r.certificate.bound, DesignBound::kSmallGain);
  EXPECT_GE(r.certificate.small_gain.t_max_s, start.small_gain.t_max_s);
  EXPECT_LE(r.certificate.spectral_abscissa, -o.min_decay);
  ASSERT_EQ(r.certificate.exact_margin.status, DelayMarginStatus::kFound);
  EXPECT_LE(r.certificate.small_gain.t_max_s, r.certificate.exact_margin.tau_s);
  const SmallGainResult again = SmallGainTmax(topology, r.gains);  // the reported gains
  EXPECT_EQ(again.status, SmallGainStatus::kCertified);
  // Exact: the same computation in the same process, hence on the same OpenBLAS kernel.
  EXPECT_EQ(again.t_max_s, r.certificate.small_gain.t_max_s);
  for (double k : r.gains.AsArray()) {
    EXPECT_EQ(RoundToSignificant(k, 4, o.bounds.lo, o.bounds.hi), k);
  }
  EXPECT_GT(r.starts[0].search_evaluations, 1);
  EXPECT_LE(r.starts[0].search_evaluations, o.search_evaluations);
  EXPECT_EQ(r.total_iterations, 0);  // no Ipopt
  const nlohmann::json j = ToJson(r, o);
  EXPECT_EQ(j["bound"], "smallgain");
  EXPECT_EQ(j["smallgain_tmax_s"], r.certificate.small_gain.t_max_s);
  EXPECT_FALSE(j.contains("theorem1_tmax_s"));
}

// The total time limit also ends phase 1 (a swarm's decay search costs one 3n-1 eigenvalue
// problem per point), and the message says that the limit, not the search, ended it. Twin: with
// time to spare the same unreachable rate spends the search's whole budget.
TEST(GainDesignTest, TimeLimitEndsTheDecaySearch) {
  Topology ring;  // 20 drones, each hearing both sides: 59 states per eigenvalue problem
  for (int i = 0; i < 20; ++i) {
    ring.neighbours.push_back({(i + 19) % 20, (i + 1) % 20});
    ring.informed.push_back(i % 5 == 0);
  }
  GainDesignOptions o = SmallDesign();
  o.bound = DesignBound::kSmallGain;
  o.min_decay = 5.0;
  o.max_total_seconds = 0.05;
  o.max_run_seconds = 0.05;
  const GainDesignResult cut = DesignGains(ring, o);
  EXPECT_EQ(cut.status, GainDesignStatus::kConstraintsInfeasible);
  EXPECT_TRUE(cut.starts[0].timed_out);
  EXPECT_LT(cut.starts[0].phase1_evaluations, 2000);  // the full search spends 4000
  EXPECT_NE(cut.message.find("before the time limit"), std::string::npos) << cut.message;

  o.max_total_seconds = 600;
  o.max_run_seconds = 600;
  const GainDesignResult full = DesignGains(ring, o);
  EXPECT_EQ(full.status, GainDesignStatus::kConstraintsInfeasible);
  EXPECT_FALSE(full.starts[0].timed_out);
  EXPECT_EQ(full.starts[0].phase1_evaluations, 4000);
  EXPECT_EQ(full.message.find("time limit"), std::string::npos) << full.message;
}

// Twin: the small-gain design refuses what it cannot meet (no start reaches the decay rate), and
// a certificate below the decay rate is not one.
TEST(GainDesignTest, SmallGainDesignRefusesAnUnreachableDecayRate) {
  GainDesignOptions o = SmallDesign();
  o.bound = DesignBound::kSmallGain;
  o.min_decay = 5.0;
  const GainDesignResult r = DesignGains(Ring3(), o);
  EXPECT_EQ(r.status, GainDesignStatus::kConstraintsInfeasible) << r.message;
  EXPECT_EQ(r.starts[0].search_evaluations, 0);
  EXPECT_FALSE(CertifySmallGain(Ring3(), o.start_gains, 5.0).certified());
}

TEST(GainDesignTest, ParsesTheBoundNamingTheFlag) {
  EXPECT_EQ(ParseDesignBound("theorem1", "--bound"), DesignBound::kTheorem1);
  EXPECT_EQ(ParseDesignBound("smallgain", "--bound"), DesignBound::kSmallGain);
  for (const char* bad : {"", "Theorem1", "small-gain", "theorem2"}) {
    try {
      ParseDesignBound(bad, "--bound");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--bound"), std::string::npos) << e.what();
    }
  }
}

TEST(GainDesignTest, RejectsInvalidOptions) {
  GainDesignOptions o = SmallDesign();
  o.starts = 0;
  EXPECT_THROW(DesignGains(Ring3(), o), std::invalid_argument);
  o = SmallDesign();
  o.d = 1.0;
  EXPECT_THROW(DesignGains(Ring3(), o), std::invalid_argument);
  o = SmallDesign();
  o.min_decay = std::nan("");
  EXPECT_THROW(DesignGains(Ring3(), o), std::invalid_argument);
}

TEST(RandomSearchTest, IsDeterministicAndStaysInTheBox) {
  RandomSearchOptions o;
  o.min_decay = 0.05;
  o.max_samples = 200;
  o.wall_s = 1e9;
  const RandomSearchResult a = RandomSearchGains(Ring3(), o);
  const RandomSearchResult b = RandomSearchGains(Ring3(), o);
  EXPECT_EQ(a.samples, 200);
  ASSERT_TRUE(a.found);
  EXPECT_EQ(a.best.tmax.t_max_s, b.best.tmax.t_max_s);
  EXPECT_EQ(a.best.gains.AsArray(), b.best.gains.AsArray());
  EXPECT_EQ(a.samples, a.decay_rejected + a.pruned + a.certified);
  for (double k : a.best.gains.AsArray()) {
    EXPECT_GE(k, o.bounds.lo);
    EXPECT_LE(k, o.bounds.hi);
  }
  EXPECT_TRUE(a.best.certified());
  EXPECT_GE(-a.best.spectral_abscissa, o.min_decay);
}

// ---- Model surgery.

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(ModelGainsTest, ReplacesOnlyTheGainsData) {
  const std::string original = ReadFile(FORMATION_SOURCE_DIR "/models/pentagon5.xml");
  const std::string edited =
      ReplaceGainsInMjcf(original, Gains{0.3269, 1.191, 2.325, 0.9025}, "pentagon5.xml");
  const std::string before = "name=\"formation/gains\" size=\"4\" data=\"";
  const size_t at = original.find(before);
  ASSERT_NE(at, std::string::npos);
  const size_t value = at + before.size();
  const size_t end = original.find('"', value);
  EXPECT_EQ(edited.substr(0, value), original.substr(0, value));
  EXPECT_EQ(edited.substr(value, 25), "0.3269 1.191 2.325 0.9025");
  EXPECT_EQ(edited.substr(value + 25), original.substr(end));
}

TEST(ModelGainsTest, WrittenModelLoadsWithTheDesignedGains) {
  const formation::testing::TempDir tmp("gain_design_test");
  const fs::path& dir = tmp.path();
  const std::string out = (dir / "designed.xml").string();
  WriteModelWithGains(FORMATION_SOURCE_DIR "/models/pentagon5.xml",
                      Gains{0.3269, 1.191, 2.325, 0.9025}, out, "--write-model");
  const Fleet fleet = LoadFleet(out);
  EXPECT_DOUBLE_EQ(fleet.gains.k1, 0.3269);
  EXPECT_DOUBLE_EQ(fleet.gains.k4, 0.9025);
  // pentagon5 includes the standard drone: the copy took it along.
  std::ifstream copied(dir / "drone.xml"), shipped(FORMATION_SOURCE_DIR "/models/drone.xml");
  std::ostringstream a, b;
  a << copied.rdbuf();
  b << shipped.rdbuf();
  EXPECT_EQ(a.str(), b.str());
}

// Twin: a different drone.xml where the copy goes is refused, and nothing is written.
TEST(ModelGainsTest, ADifferentIncludedFileBesideTheCopyIsRefused) {
  const formation::testing::TempDir tmp("gain_design_test");
  const fs::path& dir = tmp.path();
  std::ofstream(dir / "drone.xml") << "<mujoco/>\n";
  const std::string out = (dir / "designed.xml").string();
  try {
    WriteModelWithGains(FORMATION_SOURCE_DIR "/models/pentagon5.xml", Gains{1, 2, 3, 4}, out,
                        "--write-model");
    FAIL() << "accepted a foreign drone.xml";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--write-model"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("drone.xml exists and differs"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(out));
}

TEST(ModelGainsTest, IncludedFilesSkipComments) {
  const std::string text =
      "<mujoco><!-- <include file=\"old.xml\"/> --><include file=\"drone.xml\"/>"
      "<include file='b/c.xml'/></mujoco>";
  EXPECT_EQ(IncludedFiles(text, "t.xml"), (std::vector<std::string>{"drone.xml", "b/c.xml"}));
}

TEST(ModelGainsTest, IgnoresACommentedOutField) {
  const std::string text =
      "<mujoco><custom>\n"
      "    <!-- <numeric name=\"formation/gains\" size=\"4\" data=\"9 9 9 9\"/> -->\n"
      "    <numeric name='formation/gains' size='4' data='1 3 4 4'/>\n"
      "  </custom></mujoco>";
  const std::string edited = ReplaceGainsInMjcf(text, Gains{1, 2, 3, 4}, "t.xml");
  EXPECT_NE(edited.find("data=\"9 9 9 9\""), std::string::npos);
  EXPECT_NE(edited.find("data='1 2 3 4'"), std::string::npos);
  EXPECT_EQ(edited.size(), text.size());
}

TEST(ModelGainsTest, InsertsAMissingFieldIntoCustom) {
  const std::string text =
      "<mujoco>\n  <custom>\n    <text name=\"formation/drones\" data=\"a b\"/>\n  </custom>\n"
      "</mujoco>\n";
  const std::string edited = ReplaceGainsInMjcf(text, Gains{0.5, 1, 2, 3}, "t.xml");
  EXPECT_EQ(edited,
            "<mujoco>\n  <custom>\n    <text name=\"formation/drones\" data=\"a b\"/>\n"
            "    <numeric name=\"formation/gains\" size=\"4\" data=\"0.5 1 2 3\"/>\n"
            "  </custom>\n</mujoco>\n");
  // The fleet of tests/fleet_xml.h has no gains field: the edited copy compiles and loads.
  const std::string pair = testing::FleetXml();
  ASSERT_EQ(pair.find("formation/gains"), std::string::npos);
  const Fleet fleet = FleetFromModel(
      CompileMjcfString(ReplaceGainsInMjcf(pair, Gains{0.5, 1, 2, 3}, "pair"), "pair"), "pair");
  EXPECT_DOUBLE_EQ(fleet.gains.k3, 2.0);
}

// Twin: nothing to insert into, or a broken file, is an InputError naming the file.
TEST(ModelGainsTest, RejectsAModelWithoutCustomOrMalformed) {
  for (const char* bad : {"<mujoco><worldbody/></mujoco>", "<mujoco><custom><!-- open",
                          "<mujoco><custom><numeric name=\"formation/gains\" data=\"1 2"}) {
    try {
      ReplaceGainsInMjcf(bad, Gains{}, "bad.xml");
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("bad.xml"), std::string::npos) << e.what();
    }
  }
}

// ---- The command.

using testing::Formation;
using testing::Outcome;

TEST(DesignCommandTest, BadFlagsExitTwoNamingTheFlag) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--d 1", "--d"},
      {"--d -0.1", "--d"},
      {"--d x", "--d"},
      {"--min-decay -1", "--min-decay"},
      {"--min-decay nan", "--min-decay"},
      {"--gain-bounds 5:1", "--gain-bounds"},
      {"--gain-bounds 0:1", "--gain-bounds"},
      {"--gain-bounds 1", "--gain-bounds"},
      {"--starts 0", "--starts"},
      {"--starts 1.5", "--starts"},
      {"--bound theorem2", "--bound"},
      {"--bound", "--bound"},
  };
  for (const auto& [flags, name] : cases) {
    const Outcome o = Formation("design " + flags);
    EXPECT_EQ(o.status, 2) << flags << ": " << o.output;
    EXPECT_NE(o.output.find(name), std::string::npos) << flags << ": " << o.output;
  }
}

// End to end on the two-drone fleet of tests/fleet_xml.h: JSON keys, exit 0, and the written
// model differs from the input only in the inserted gains field.
TEST(DesignCommandTest, DesignsWritesJsonAndModel) {
  const formation::testing::TempDir tmp("design_cli");
  const fs::path& dir = tmp.path();
  const std::string model = (dir / "pair.xml").string();
  const std::string out = (dir / "designed.xml").string();
  std::ofstream(model) << testing::FleetXml();
  const Outcome o = Formation("design --model " + model +
                              " --starts 1 --max-iterations 100 --json --write-model " + out);
  ASSERT_EQ(o.status, 0) << o.output;
  const nlohmann::json j = nlohmann::json::parse(o.output);
  for (const char* key : {"gains", "theorem1_tmax_s", "spectral_abscissa", "exact_margin_s",
                          "ipopt_status", "iterations", "wall_s"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_GT(j["theorem1_tmax_s"].get<double>(), 0.0);
  const Fleet fleet = LoadFleet(out);
  EXPECT_DOUBLE_EQ(fleet.gains.k1, j["gains"][0].get<double>());
  const std::string original = ReadFile(model);
  const std::string written = ReadFile(out);
  const std::string inserted = "<numeric name=\"formation/gains\" size=\"4\" data=\"" +
                               FormatGainsField(fleet.gains) + "\"/>";
  const size_t at = written.find(inserted);
  ASSERT_NE(at, std::string::npos) << written;
  EXPECT_EQ(written.substr(0, at) + written.substr(at + inserted.size()), original);
}

// --bound smallgain end to end on the two-drone fleet: the small-gain keys, no Theorem 1 T_max,
// and the text report names the bound.
TEST(DesignCommandTest, SmallGainBound) {
  const fs::path dir = fs::temp_directory_path() / ("design_cli_sg_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string model = (dir / "pair.xml").string();
  std::ofstream(model) << testing::FleetXml();
  const Outcome o = Formation("design --model " + model + " --bound smallgain --starts 1 --json",
                              /*merge_stderr=*/false);
  ASSERT_EQ(o.status, 0) << o.output;
  const nlohmann::json j = nlohmann::json::parse(o.output);
  EXPECT_EQ(j["status"], "designed_and_certified");
  EXPECT_EQ(j["bound"], "smallgain");
  EXPECT_GT(j["smallgain_tmax_s"].get<double>(), 0.0);
  EXPECT_LE(j["smallgain_tmax_s"].get<double>(), j["exact_margin_s"].get<double>());
  EXPECT_FALSE(j.contains("theorem1_tmax_s"));
  const Outcome text = Formation("design --model " + model + " --bound smallgain --starts 1");
  ASSERT_EQ(text.status, 0) << text.output;
  EXPECT_NE(text.output.find("small-gain T_max"), std::string::npos) << text.output;
  fs::remove_all(dir);
}

// A bad --bound exits 2 listing every accepted value, auto (the default) among them.
TEST(DesignCommandTest, BadBoundListsEveryAcceptedValue) {
  const Outcome o = Formation("design --bound foo");
  EXPECT_EQ(o.status, 2) << o.output;
  for (const char* word : {"--bound", "'foo'", "auto", "theorem1", "smallgain"}) {
    EXPECT_NE(o.output.find(word), std::string::npos) << word << " in " << o.output;
  }
}

// Twin: an unreachable decay rate exits non-zero with the status, and writes no model.
TEST(DesignCommandTest, InfeasibleDesignWritesNothing) {
  const formation::testing::TempDir tmp("design_cli_bad");
  const fs::path& dir = tmp.path();
  const std::string out = (dir / "designed.xml").string();
  const Outcome o = Formation("design --min-decay 5 --starts 1 --json --write-model " + out);
  EXPECT_EQ(o.status, 4) << o.output;
  EXPECT_NE(o.output.find("constraints_infeasible"), std::string::npos) << o.output;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace formation
