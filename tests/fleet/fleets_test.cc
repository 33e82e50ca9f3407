// Swappable fleets: every shipped fleet file flies to convergence under its own gains and delay
// law, through the library and through `formation run --model`, with no C++ that knows it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Eigenvalues>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "analysis/delay_margin.h"
#include "analysis/delay_system.h"
#include "analysis/delay_verdict.h"
#include "analysis/lmi.h"
#include "analysis/small_gain.h"
#include "fleet/graph.h"
#include "fleet/model.h"
#include "flight/convergence.h"
#include "flight/simulation.h"
#include "network/network.h"
#include "support/subprocess.h"
#include "support/temp_dir.h"

namespace formation {
namespace {

namespace fs = std::filesystem;

struct ShippedFleet {
  std::string file;  // under models/
  int drones;
  double duration_s;  // the core regression's 60 s unless the fleet says why not
};

void PrintTo(const ShippedFleet& f, std::ostream* os) { *os << f.file; }

const ShippedFleet kFleets[] = {
    {"pentagon5.xml", 5, 60}, {"hexagon6.xml", 6, 60},   {"ring20.xml", 20, 60},
    {"line4.xml", 4, 60},     {"swarm100.xml", 100, 60}, {"pentagon5_lossy.xml", 5, 60},
};

// Past this many drones the LMIs take minutes (ring20: 10 to 30 CPU-minutes): the small-gain
// certificate (small_gain.h) certifies these fleets instead, in seconds.
constexpr int kLmiMaxDrones = 10;

std::string ModelPath(const std::string& file) {
  return std::string(FORMATION_SOURCE_DIR "/models/") + file;
}

// max Re eig(A + B) of the delay-free error dynamics restricted to disagreement: the full
// 3n system has one zero eigenvalue (a common translation), which is dropped.
double DelayFreeAbscissa(const Topology& topology, const Gains& k) {
  const int n = topology.size();
  const Eigen::MatrixXd l = InNeighbourLaplacian(topology);
  const Eigen::MatrixXd h = InformedMatrix(topology);
  const Eigen::MatrixXd eye = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(3 * n, 3 * n);
  m.block(0, n, n, n) = eye;
  m.block(n, 2 * n, n, n) = eye;
  m.block(2 * n, 0, n, n) = -k.k1 * l;
  m.block(2 * n, n, n, n) = -(k.k2 * l + k.k4 * h);
  m.block(2 * n, 2 * n, n, n) = -k.k3 * eye;
  const Eigen::VectorXcd eig = m.eigenvalues();
  double worst = -INFINITY;
  bool dropped_translation = false;
  for (int i = 0; i < eig.size(); ++i) {
    if (!dropped_translation && std::abs(eig[i]) < 1e-9) {
      dropped_translation = true;
      continue;
    }
    worst = std::max(worst, eig[i].real());
  }
  return worst;
}

class FleetsTest : public ::testing::TestWithParam<ShippedFleet> {};

TEST_P(FleetsTest, LoadsWithItsOwnDronesAndGraph) {
  const Fleet fleet = LoadFleet(ModelPath(GetParam().file));
  EXPECT_EQ(fleet.size(), GetParam().drones);
  EXPECT_TRUE(UnreachableFromInformed(fleet.topology).empty());
}

// The shipped gains keep a margin in the delay-free loop (the delay analysis starts here).
TEST_P(FleetsTest, ShippedGainsAreStableWithoutDelay) {
  const Fleet fleet = LoadFleet(ModelPath(GetParam().file));
  EXPECT_LT(DelayFreeAbscissa(fleet.topology, fleet.gains), -0.05);
}

// The shipped gains are certified for the fleet's own delay law: Theorem 1 at T = the law's peak
// and the model's d (the law's rate is within d), solved by CSDP and re-checked by Eigen; for
// large fleets the small-gain certificate (any variation of the delay) at T = the law's peak.
TEST_P(FleetsTest, ShippedGainsAreCertifiedForTheirOwnDelayLaw) {
  const Fleet fleet = LoadFleet(ModelPath(GetParam().file));
  const DelayLaw& law = fleet.delay;
  ASSERT_LE(law.rate_bound(), fleet.delay_rate_bound) << fleet.delay.spec();
  if (fleet.network.sampled()) {
    // Over packets the delay is each link's age of information (a slope-1 sawtooth): only the
    // per-channel rate-free certificate covers it, at the network's worst-case ages
    // (delay_verdict.h, network_certificate.h).
    const NetworkAge age = NetworkAgeBound(fleet.topology, fleet.gains, law, fleet.network);
    ASSERT_EQ(age.certificate.status, SmallGainStatus::kCertified) << age.certificate.reason;
    EXPECT_LE(age.worst_age_s, age.certified_t_s);
    EXPECT_EQ(Verdict(AnalysisReport{}, age), DelayVerdict::kCertifiedNetwork);
    return;
  }
  if (fleet.size() > kLmiMaxDrones) {
    const SmallGainResult bound = SmallGainTmax(fleet.topology, fleet.gains);
    ASSERT_EQ(bound.status, SmallGainStatus::kCertified) << bound.reason;
    EXPECT_LE(law.peak(), bound.t_max_s) << fleet.delay.spec();
    std::printf("%s: small-gain T_max %.4f s (unscaled %.4f s, scaling %s), %.2f s\n",
                GetParam().file.c_str(), bound.t_max_s, bound.unscaled_t_s,
                ToString(bound.scaling).c_str(), bound.seconds);
    return;
  }
  const DelaySystem system = ReducedConsensusSystem(fleet.topology, fleet.gains);
  const LmiSolution lmi =
      SolveDelayLmi(system, DelayLmi::kTheorem1, law.peak(), fleet.delay_rate_bound);
  EXPECT_TRUE(lmi.certified()) << fleet.delay.spec() << ": " << lmi.check.reason;
}

// No certificate may exceed the exact constant-delay margin (a constant delay is one of the
// delays it covers): the small-gain bound stays below it on every shipped fleet, and (twin) the
// guaranteed test refuses the bound's scaling at 1.1 x the margin.
TEST_P(FleetsTest, SmallGainBoundIsBelowTheExactMargin) {
  const Fleet fleet = LoadFleet(ModelPath(GetParam().file));
  const SmallGainResult bound = SmallGainTmax(fleet.topology, fleet.gains);
  ASSERT_EQ(bound.status, SmallGainStatus::kCertified) << bound.reason;
  const DelayMarginResult margin = ExactConsensusMargin(fleet.topology, fleet.gains);
  ASSERT_EQ(margin.status, DelayMarginStatus::kFound);
  EXPECT_LT(bound.t_max_s, margin.tau_s);
  const StateSpace loop = SmallGainLoop(ReducedConsensusSystem(fleet.topology, fleet.gains));
  EXPECT_FALSE(VerifySmallGain(loop, bound.x, 1.1 * margin.tau_s));
  std::printf("%s: small-gain %.4f s <= exact margin %.4f s\n", GetParam().file.c_str(),
              bound.t_max_s, margin.tau_s);
}

TEST_P(FleetsTest, FliesToConvergenceUnderItsOwnDelayLaw) {
  const Fleet fleet = LoadFleet(ModelPath(GetParam().file));
  SimulationOptions options;
  options.duration_s = GetParam().duration_s;
  options.telemetry_rate_hz = 10;
  const RunResult result = Simulate(fleet, options);
  const RunSummary& s = result.summary;
  EXPECT_EQ(s.delay, fleet.delay.spec());
  EXPECT_FALSE(s.diverged) << s.divergence_reason;
  EXPECT_DOUBLE_EQ(s.end_time_s, GetParam().duration_s);
  // Converged in the one sense of the docs (flight/convergence.h), and then within the core
  // regression's tighter tolerances.
  EXPECT_TRUE(Converged(s)) << "settle time " << s.settle_time_s.value_or(-1);
  EXPECT_LE(s.final.formation_error_m, 0.1);
  EXPECT_LE(s.final_velocity_error_mps, 0.05);
  EXPECT_LE(s.final.heading_error_deg, 0.1);
  EXPECT_LT(s.max_sideslip_ratio, 0.01);
  ASSERT_TRUE(s.settle_time_s.has_value());
  std::printf("%s: formation %.3g m, velocity %.3g m/s, heading %.3g deg, settled at %.1f s\n",
              GetParam().file.c_str(), s.final.formation_error_m, s.final_velocity_error_mps,
              s.final.heading_error_deg, *s.settle_time_s);
}

// Twin of the two above: absurd gains (k1 far above k2 k3) make the same fleet unstable, and
// the run stops cleanly as diverged, with finite telemetry.
TEST_P(FleetsTest, AbsurdGainsAreCaughtAsDivergence) {
  const Fleet fleet = LoadFleet(ModelPath(GetParam().file));
  const Gains absurd{50, 0.5, 0.5, 0.5};
  EXPECT_GT(DelayFreeAbscissa(fleet.topology, absurd), 0);
  SimulationOptions options;
  options.gains = absurd;
  options.telemetry_rate_hz = 10;
  const RunResult result = Simulate(fleet, options);
  EXPECT_TRUE(result.summary.diverged);
  EXPECT_LT(result.summary.end_time_s, 60.0);
  EXPECT_FALSE(result.summary.settle_time_s.has_value());
  for (const TelemetrySample& sample : result.telemetry.samples) {
    for (const DroneSample& d : sample.drones) {
      ASSERT_TRUE(std::isfinite(d.x) && std::isfinite(d.y) && std::isfinite(d.thrust_rate));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Shipped, FleetsTest, ::testing::ValuesIn(kFleets), [](const auto& info) {
  std::string name = info.param.file.substr(0, info.param.file.find('.'));
  return name;
});

// CSDP takes 90 s to refuse the ring's 57-state LMI; the three small fleets make the point.
class SmallFleetsTest : public ::testing::TestWithParam<ShippedFleet> {};

// Twin: the same check refuses a delay bound above the exact constant-delay margin, which no
// delay-dependent certificate can reach.
TEST_P(SmallFleetsTest, CertificateFailsAboveTheExactMargin) {
  const Fleet fleet = LoadFleet(ModelPath(GetParam().file));
  const DelaySystem system = ReducedConsensusSystem(fleet.topology, fleet.gains);
  const DelayMarginResult margin = ExactDelayMargin(system);
  ASSERT_EQ(margin.status, DelayMarginStatus::kFound);
  const LmiSolution lmi =
      SolveDelayLmi(system, DelayLmi::kTheorem1, 1.1 * margin.tau_s, fleet.delay_rate_bound);
  EXPECT_FALSE(lmi.certified());
}

INSTANTIATE_TEST_SUITE_P(Shipped, SmallFleetsTest,
                         ::testing::Values(kFleets[0], kFleets[1], kFleets[3]),
                         [](const auto& info) {
                           return info.param.file.substr(0, info.param.file.find('.'));
                         });

// Twin of ShippedGainsAreStableWithoutDelay: the check rejects the paper's printed gains.
TEST(FleetsStabilityTest, PapersGainsOnThePentagonAreUnstable) {
  const Fleet fleet = LoadFleet(ModelPath("pentagon5.xml"));
  EXPECT_GT(DelayFreeAbscissa(fleet.topology, Gains{2, 2, 2.5, 4}), 0.1);
}

// Twin of FliesToConvergence: the thresholds are not vacuous; too short a flight misses them.
TEST(FleetsConvergenceTest, TenSecondsAreNotEnoughForTheRing) {
  const Fleet fleet = LoadFleet(ModelPath("ring20.xml"));
  SimulationOptions options;
  options.duration_s = 10;
  options.telemetry_rate_hz = 10;
  const RunResult result = Simulate(fleet, options);
  EXPECT_GT(result.summary.final.formation_error_m, 0.1);
  EXPECT_FALSE(Converged(result.summary));
}

// The command line takes each file unchanged.
using testing::Formation;
using testing::Outcome;

class FleetsCliTest : public ::testing::TestWithParam<ShippedFleet> {
 protected:
  std::string Outputs() const {
    return " --telemetry " + (dir_ / "run.csv").string() + " --summary " +
           (dir_ / "summary.json").string();
  }
  nlohmann::json Summary() const {
    std::ifstream in(dir_ / "summary.json");
    return nlohmann::json::parse(in);
  }
  formation::testing::TempDir tmp_{"fleets_test"};  // removed after each test
  const fs::path& dir_ = tmp_.path();
};

TEST_P(FleetsCliTest, RunTakesTheFileUnchanged) {
  const std::string model = "models/" + GetParam().file;
  const Outcome outcome = Formation("run --model " + model + " --duration 2" + Outputs());
  ASSERT_EQ(outcome.status, 0) << outcome.output;
  const nlohmann::json summary = Summary();
  EXPECT_EQ(summary["model"], model);
  EXPECT_EQ(summary["drones"].size(), static_cast<size_t>(GetParam().drones));
  EXPECT_EQ(summary["offsets"].size(), static_cast<size_t>(GetParam().drones));
}

// Twin: the same file with absurd gains exits 3 with a summary that says so.
TEST_P(FleetsCliTest, AbsurdGainsExitThree) {
  const Outcome outcome =
      Formation("run --model models/" + GetParam().file + " --gains 50,0.5,0.5,0.5" + Outputs());
  EXPECT_EQ(outcome.status, 3) << outcome.output;
  EXPECT_NE(outcome.output.find("diverged"), std::string::npos) << outcome.output;
  EXPECT_TRUE(Summary()["diverged"].get<bool>());
}

TEST_P(FleetsCliTest, RenderTakesTheFileUnchanged) {
  const std::string video = (dir_ / "v.mp4").string();
  const Outcome outcome =
      Formation("render --model models/" + GetParam().file +
                " --duration 1 --fps 10 --width 160 --height 120 --out " + video);
  ASSERT_EQ(outcome.status, 0) << outcome.output;
  EXPECT_GT(fs::file_size(video), 0u);
  EXPECT_EQ(Summary()["drones"].size(), static_cast<size_t>(GetParam().drones));
}

// The default analysis: the LMIs for the small fleets, the small-gain certificate and the exact
// margin for the ring (seconds). The 100-drone fleet (its figures are checked above) takes the
// cheap path of an unstable gain set here.
TEST_P(FleetsCliTest, AnalyzeTakesTheFileUnchanged) {
  const bool big = GetParam().drones > 10;
  const bool huge = GetParam().drones > 20;
  const Outcome outcome = Formation(
      "analyze --json --model models/" + GetParam().file + (huge ? " --gains 50,0.5,0.5,0.5" : ""),
      /*merge_stderr=*/false);
  ASSERT_EQ(outcome.status, 0) << outcome.output;
  const nlohmann::json report = nlohmann::json::parse(outcome.output);
  const bool packets = GetParam().file.find("lossy") != std::string::npos;
  EXPECT_EQ(report["verdict"], huge      ? "unstable_without_delay"
                               : big     ? "certified_smallgain"
                               : packets ? "certified_network"
                                         : "certified_theorem1");
  EXPECT_EQ(report.contains("network"), packets);
  EXPECT_EQ(report.contains("note"), big);  // the LMIs are skipped by default, and it says so
  EXPECT_EQ(report["theorem1_tmax_s"].is_null(), big);
}

// A short design for the small fleets; for the ring, the decay search's quick refusal.
TEST_P(FleetsCliTest, DesignTakesTheFileUnchanged) {
  const bool big = GetParam().drones > 10;
  // A swarm's decay search (one 3n-1 eigenvalue problem per point) is cut by the time limit.
  const Outcome outcome =
      Formation("design --json --starts 1 --max-iterations 20 --model models/" + GetParam().file +
                    (big ? " --min-decay 5 --time-limit 10" : ""),
                /*merge_stderr=*/false);
  ASSERT_EQ(outcome.status, big ? 4 : 0) << outcome.output;
  const nlohmann::json result = nlohmann::json::parse(outcome.output);
  EXPECT_EQ(result["status"], big ? "constraints_infeasible" : "designed_and_certified");
}

INSTANTIATE_TEST_SUITE_P(Shipped, FleetsCliTest, ::testing::ValuesIn(kFleets),
                         [](const auto& info) {
                           return info.param.file.substr(0, info.param.file.find('.'));
                         });

// Every shipped fleet, flown 120 s as shipped (its own delay law, network and safety filter), has
// no collision, no pair ever inside its safety distance (the clearance r_i + r_j less the centre
// distance never below formation/safety_margin), no drone inside an obstacle's, and forms.
class ShippedSafetyTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedSafetyTest, KeepsItsSafetyDistanceAndForms) {
  const Fleet fleet = LoadFleet(ModelPath(GetParam()));
  SimulationOptions options;
  options.duration_s = 120;
  options.telemetry_rate_hz = 1;
  const RunSummary s = Simulate(fleet, options).summary;
  const SafetySummary& safety = s.safety;
  EXPECT_FALSE(s.diverged) << s.divergence_reason;
  EXPECT_EQ(safety.collisions, 0);
  EXPECT_GE(safety.closest_clearance_m, fleet.safety.margin)
      << "closest pass " << safety.closest_distance_m << " m at " << safety.closest_time_s
      << " s, safety distance " << safety.closest_safety_distance_m << " m";
  if (safety.has_obstacles) {
    EXPECT_EQ(safety.obstacle_collisions, 0);
    EXPECT_GE(safety.obstacle_clearance_m, fleet.safety.margin);
  }
  EXPECT_LE(s.final.formation_error_m, 0.1);
  EXPECT_TRUE(Converged(s));
  std::printf("%s: filter %s, closest pass %.3f m (safety distance %.3f m), %lld fallback steps\n",
              GetParam().c_str(), fleet.safety.filter ? "on" : "off", safety.closest_distance_m,
              safety.closest_safety_distance_m,
              static_cast<long long>(safety.filter_fallback_steps));
}

INSTANTIATE_TEST_SUITE_P(Shipped, ShippedSafetyTest,
                         ::testing::Values("pentagon5.xml", "pentagon5_lossy.xml",
                                           "pentagon5_failure.xml", "pentagon5_pillars.xml", "hexagon6.xml", "line4.xml",
                                           "ring20.xml", "swarm100.xml", "swarm500.xml"),
                         [](const auto& info) {
                           return info.param.substr(0, info.param.find('.'));
                         });

// Twin: the same check fails on a shipped fleet flown with its filter turned off.
TEST(ShippedSafetyTwinTest, Ring20WithoutItsFilterCollides) {
  const Fleet fleet = LoadFleet(ModelPath("ring20.xml"));
  ASSERT_TRUE(fleet.safety.filter);
  SimulationOptions options;
  options.duration_s = 120;
  options.telemetry_rate_hz = 1;
  options.safety_filter = false;
  const RunSummary s = Simulate(fleet, options).summary;
  EXPECT_GT(s.safety.collisions, 0);
  EXPECT_LT(s.safety.closest_clearance_m, fleet.safety.margin);
}

}  // namespace
}  // namespace formation
