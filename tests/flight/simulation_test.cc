#include "flight/simulation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <thread>

#include "base/errors.h"
#include "flight/actuation.h"
#include "flight/convergence.h"
#include "reports/run_report.h"
#include "support/fleet_xml.h"
#include "support/mujoco_guard.h"

namespace formation {
namespace {

const std::string kPentagon = FORMATION_SOURCE_DIR "/models/pentagon5.xml";
const std::string kHexagon = FORMATION_SOURCE_DIR "/models/hexagon6.xml";

// Bit for bit; `with_tau` false skips the delay column.
bool SameTelemetry(const Telemetry& a, const Telemetry& b, bool with_tau = true) {
  if (a.drone_names != b.drone_names || a.samples.size() != b.samples.size()) return false;
  for (size_t k = 0; k < a.samples.size(); ++k) {
    const TelemetrySample& sa = a.samples[k];
    const TelemetrySample& sb = b.samples[k];
    if (std::memcmp(&sa.t, &sb.t, sizeof sa.t) != 0 ||
        (with_tau && std::memcmp(&sa.tau, &sb.tau, sizeof sa.tau) != 0) ||
        sa.drones.size() != sb.drones.size() ||
        std::memcmp(sa.drones.data(), sb.drones.data(), sa.drones.size() * sizeof(DroneSample)) !=
            0) {
      return false;
    }
  }
  return true;
}

std::string FileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The core regression: pentagon5, 60 s, the paper's delay law sin2:0.15, default gains.
TEST(SimulationTest, PentagonFormsUnderThePapersDelay) {
  const Fleet fleet = LoadFleet(kPentagon);
  SimulationOptions options;
  options.delay = ParseDelayLaw("sin2:0.15", "test");
  const RunResult result = Simulate(fleet, options);
  const RunSummary& s = result.summary;
  EXPECT_FALSE(s.diverged) << s.divergence_reason;
  EXPECT_DOUBLE_EQ(s.end_time_s, 60.0);
  EXPECT_LE(s.final.formation_error_m, 0.1);
  EXPECT_LE(s.final_velocity_error_mps, 0.05);
  EXPECT_LE(s.final.heading_error_deg, 0.1);
  // The nonholonomic grip: side slip under 1 % of the forward speed after the first 5 s.
  EXPECT_LT(s.max_sideslip_ratio, 0.01);
  ASSERT_TRUE(s.settle_time_s.has_value());
  EXPECT_LT(*s.settle_time_s, 60.0);
  EXPECT_TRUE(Converged(s));
  EXPECT_TRUE(SummaryJson(fleet, options, result)["converged"].get<bool>());
  EXPECT_EQ(result.telemetry.samples.size(), 6001u);
}

// The one convergence criterion (flight/convergence.h) on the flights it must refuse, each one
// seen in the stability map: 25 m off at the end, an error that dips under 1 m only in the last
// instant, the right shape at the wrong velocity; and a diverged run. Twin of the line above.
TEST(SimulationTest, ConvergedRefusesWhatOnlyLooksClose) {
  RunSummary good;
  good.end_time_s = 60;
  good.settle_time_s = 36.76;
  good.final.formation_error_m = 0.04;
  good.final_velocity_error_mps = 0.02;
  ASSERT_TRUE(Converged(good));
  RunSummary far = good;  // settle_time_s is null whenever the final error is >= 1 m
  far.final.formation_error_m = 25.7;
  far.settle_time_s.reset();
  EXPECT_FALSE(Converged(far));
  RunSummary late = good;
  late.settle_time_s = 59.998;
  EXPECT_FALSE(Converged(late));
  late.settle_time_s = 50.0;  // exactly the last 10 s below 1 m
  EXPECT_TRUE(Converged(late));
  RunSummary drifting = good;
  drifting.final_velocity_error_mps = 19.7;
  EXPECT_FALSE(Converged(drifting));
  RunSummary diverged = good;
  diverged.diverged = true;
  EXPECT_FALSE(Converged(diverged));
}

// Twin on a real flight: 30 s are too short for the pentagon, which settles at 36.8 s.
TEST(SimulationTest, ThirtySecondsAreNotConvergedForThePentagon) {
  const Fleet fleet = LoadFleet(kPentagon);
  SimulationOptions options;
  options.duration_s = 30;
  const RunResult result = Simulate(fleet, options);
  EXPECT_FALSE(result.summary.diverged);
  EXPECT_FALSE(Converged(result.summary));
  EXPECT_FALSE(SummaryJson(fleet, options, result)["converged"].get<bool>());
}

// Twin: the paper's printed gains are unstable on its graph even without delay.
TEST(SimulationTest, PapersGainsAreReportedDiverged) {
  const Fleet fleet = LoadFleet(kPentagon);
  SimulationOptions options;
  options.gains = Gains{2, 2, 2.5, 4};
  const RunResult result = Simulate(fleet, options);
  EXPECT_TRUE(result.summary.diverged);
  EXPECT_LT(result.summary.end_time_s, 60.0);
  for (const TelemetrySample& sample : result.telemetry.samples) {
    for (const DroneSample& d : sample.drones) {
      ASSERT_TRUE(std::isfinite(d.x) && std::isfinite(d.torque) && std::isfinite(d.thrust_rate));
    }
  }
  const nlohmann::json summary = SummaryJson(fleet, options, result);
  EXPECT_TRUE(summary["diverged"].get<bool>());
  EXPECT_TRUE(summary["settle_time_s"].is_null());
}

TEST(SimulationTest, SameInputsSameTelemetryBitForBit) {
  const Fleet fleet = LoadFleet(kPentagon);
  SimulationOptions options;
  options.duration_s = 5;
  options.delay = ParseDelayLaw("random:0.15:0.5:9", "test");
  const RunResult a = Simulate(fleet, options);
  const RunResult b = Simulate(fleet, options);
  ASSERT_EQ(a.telemetry.samples.size(), b.telemetry.samples.size());
  for (size_t k = 0; k < a.telemetry.samples.size(); ++k) {
    const auto& sa = a.telemetry.samples[k];
    const auto& sb = b.telemetry.samples[k];
    ASSERT_EQ(sa.tau, sb.tau);
    for (size_t i = 0; i < sa.drones.size(); ++i) {
      ASSERT_EQ(std::memcmp(&sa.drones[i], &sb.drones[i], sizeof(DroneSample)), 0) << k;
    }
  }
}

// Issue 12: the pentagon under packets (link.h), every link on the same latency law.
Fleet PentagonWithPackets(double rate_hz, const std::string& loss, const std::string& jitter,
                          std::uint64_t seed) {
  Fleet fleet = LoadFleet(kPentagon);
  fleet.network.broadcast_rate_hz = rate_hz;
  fleet.network.loss = ParseLossSpec(loss, "test");
  fleet.network.jitter = ParseJitterSpec(jitter, "test");
  fleet.network.seed = seed;
  return fleet;
}

TEST(SimulationTest, PacketsAt20HzReproduceTheContinuousConvergence) {
  SimulationOptions options;
  options.delay = ParseDelayLaw("const:0.1", "test");
  const RunSummary continuous = Simulate(LoadFleet(kPentagon), options).summary;
  const RunSummary packets = Simulate(PentagonWithPackets(20, "none", "none", 0), options).summary;
  ASSERT_FALSE(packets.diverged) << packets.divergence_reason;
  ASSERT_TRUE(continuous.settle_time_s && packets.settle_time_s);
  EXPECT_NEAR(*packets.settle_time_s, *continuous.settle_time_s, 0.05 * *continuous.settle_time_s);
  EXPECT_NEAR(packets.final.formation_error_m, continuous.final.formation_error_m, 0.01);
  // Every link sent a packet every 50 ms from t = 50 ms and lost none; the age peaks at
  // latency + 1/f.
  ASSERT_EQ(packets.links.size(), 6u);
  for (const LinkSummary& link : packets.links) {
    EXPECT_EQ(link.sent, 1200);
    EXPECT_EQ(link.lost, 0);
    EXPECT_NEAR(link.max_age_s, 0.15, 1e-9);
  }
  EXPECT_TRUE(continuous.links.empty());
}

TEST(SimulationTest, AgeOfInformationIsRecordedPerDroneOnlyUnderPackets) {
  SimulationOptions options;
  options.duration_s = 2;
  options.telemetry_rate_hz = 50;
  const Fleet fleet = PentagonWithPackets(20, "bernoulli:0.2:2", "uniform:0:0.02", 3);
  const RunResult packets = Simulate(fleet, options);
  ASSERT_TRUE(packets.telemetry.packets);
  const std::optional<double> bound = RunWorstCaseAge(fleet, options);
  ASSERT_TRUE(bound);
  EXPECT_NEAR(*bound, 0.15 + 0.02 + 3 / 20.0, 1e-12);  // sin2:0.15 + jitter + (K + 1) / f
  for (const TelemetrySample& s : packets.telemetry.samples) {
    ASSERT_EQ(s.network.size(), 5u);
    double largest = 0;
    for (const DroneNetworkSample& n : s.network) {
      EXPECT_GE(n.aoi, 0);
      EXPECT_LE(n.aoi, *bound + 1e-9);
      largest = std::max(largest, n.aoi);
    }
    EXPECT_EQ(s.tau, largest);  // tau is the largest age over every link
  }
  // The running loss counts end at the links' totals, receiver by receiver.
  std::vector<std::int64_t> lost(5, 0);
  for (const LinkSummary& link : packets.summary.links) lost[link.to] += link.lost;
  for (int i = 0; i < 5; ++i) EXPECT_EQ(packets.telemetry.samples.back().network[i].lost, lost[i]);
  EXPECT_GT(packets.telemetry.samples.back().network[1].lost, 0);
  // The twin: continuous reading records no network samples and has no bound.
  const RunResult continuous = Simulate(LoadFleet(kPentagon), options);
  EXPECT_FALSE(continuous.telemetry.packets);
  for (const TelemetrySample& s : continuous.telemetry.samples) EXPECT_TRUE(s.network.empty());
  EXPECT_FALSE(RunWorstCaseAge(LoadFleet(kPentagon), options));
}

// Per-link laws (formation/links, --links): one slow link d5 -> d2 ages by its own latency, the
// others keep the fleet's.
TEST(SimulationTest, PerLinkLatencyDelaysOnlyItsLink) {
  const Fleet fleet = PentagonWithPackets(20, "none", "none", 0);
  SimulationOptions options;
  options.duration_s = 5;
  options.delay = ParseDelayLaw("const:0.01", "test");
  const RunResult shared = Simulate(fleet, options);
  options.links = "d5->d2 latency=const:0.2";
  const RunResult own = Simulate(fleet, options);
  EXPECT_DOUBLE_EQ(*RunWorstCaseAge(fleet, options), 0.2 + 0.05);  // the slow link's bound
  ASSERT_EQ(own.summary.links.size(), 6u);
  for (const LinkSummary& link : own.summary.links) {
    const bool slow = link.from == 4 && link.to == 1;
    EXPECT_NEAR(link.max_age_s, slow ? 0.2 + 0.05 : 0.01 + 0.05, 1e-9) << link.from << link.to;
  }
  EXPECT_FALSE(SameTelemetry(shared.telemetry, own.telemetry));
  // Twin: the fleet's own law named for that link is the same flight, bit for bit.
  options.links = "d5->d2 latency=const:0.01";
  EXPECT_TRUE(SameTelemetry(shared.telemetry, Simulate(fleet, options).telemetry));
  options.links = "d4->d2 latency=const:0.01";  // d2 does not hear d4
  EXPECT_THROW(Simulate(fleet, options), InputError);
}

TEST(SimulationTest, PacketsAreNotContinuousReading) {
  // The twin: the sampled run is a different flight, not the continuous one renamed.
  SimulationOptions options;
  options.duration_s = 5;
  options.delay = ParseDelayLaw("const:0.1", "test");
  const RunResult continuous = Simulate(LoadFleet(kPentagon), options);
  const RunResult packets = Simulate(PentagonWithPackets(20, "none", "none", 0), options);
  EXPECT_FALSE(SameTelemetry(continuous.telemetry, packets.telemetry, /*with_tau=*/false));
}

TEST(SimulationTest, LossyNetworkSameSeedSameTelemetryOtherSeedOther) {
  SimulationOptions options;
  options.duration_s = 5;
  options.delay = ParseDelayLaw("const:0.02", "test");
  const Fleet a = PentagonWithPackets(20, "bernoulli:0.3", "uniform:0:0.04", 5);
  const Fleet other = PentagonWithPackets(20, "bernoulli:0.3", "uniform:0:0.04", 6);
  const RunResult first = Simulate(a, options), second = Simulate(a, options);
  EXPECT_TRUE(SameTelemetry(first.telemetry, second.telemetry));
  EXPECT_FALSE(SameTelemetry(first.telemetry, Simulate(other, options).telemetry));
  std::int64_t sent = 0, lost = 0;
  for (const LinkSummary& link : first.summary.links) {
    sent += link.sent;
    lost += link.lost;
    EXPECT_LE(link.mean_age_s, link.max_age_s);
  }
  EXPECT_EQ(sent, 6 * 100);
  EXPECT_NEAR(lost, 0.3 * sent, 3 * std::sqrt(sent * 0.3 * 0.7));
}

// On MuJoCo, the acceleration the protocol sees, xi'' = (F/m) h + v w n, changes at the rate
// u asks for. Residuals come from (a) the side slip: the grip force is a damper, so the true
// velocity is v h + v_lat n and v' = F/m + w v_lat instead of F/m, an error ~ w |v_lat'| +
// w^2 |v_lat| that is well below 1 m/s^3 here; (b) the forward difference over one 1 ms step
// of a jerk that itself changes at |u'| ~ 1e3 m/s^4 in the first second, ~ 1 m/s^3. We allow
// 2 % of |u| plus 2 m/s^3 and check the bound is not vacuous by breaking the map (twin below).
double WorstJerkResidual(double mass_scale) {
  Fleet fleet = LoadFleet(kPentagon);
  const mjModel* m = fleet.model.get();
  SimulationOptions options;
  options.duration_s = 1.0;
  options.telemetry_rate_hz = 1000;
  options.delay = ParseDelayLaw("none", "test");
  for (Drone& drone : fleet.drones) drone.mass *= mass_scale;  // the controller's belief
  const RunResult result = Simulate(fleet, options);
  const auto& samples = result.telemetry.samples;
  const double dt = m->opt.timestep;
  double worst = 0;
  for (size_t k = 100; k + 1 < samples.size(); ++k) {
    for (size_t i = 0; i < fleet.drones.size(); ++i) {
      const double true_mass = fleet.drones[i].mass / mass_scale;
      auto accel = [&](const DroneSample& d) {
        return ModelAcceleration({d.theta, d.v, d.omega, d.thrust}, true_mass);
      };
      const Eigen::Vector2d jerk =
          (accel(samples[k + 1].drones[i]) - accel(samples[k].drones[i])) / dt;
      // u from the commands: invert the map with the controller's own mass and inertia.
      const DroneSample& d = samples[k].drones[i];
      const double mc = fleet.drones[i].mass, j = fleet.drones[i].yaw_inertia;
      const Eigen::Vector2d h(std::cos(d.theta), std::sin(d.theta)), n(-h.y(), h.x());
      const double u_h = d.thrust_rate / mc - d.v * d.omega * d.omega;
      const double u_n = d.torque * d.v / j + 2 * d.thrust * d.omega / mc;
      const Eigen::Vector2d u = u_h * h + u_n * n;
      worst = std::max(worst, (jerk - u).norm() / (0.02 * u.norm() + 2.0));
    }
  }
  return worst;
}

TEST(SimulationTest, MeasuredJerkMatchesTheVirtualInput) { EXPECT_LT(WorstJerkResidual(1.0), 1.0); }

TEST(SimulationTest, JerkCheckFailsWhenTheMapIsToldTheWrongMass) {
  EXPECT_GT(WorstJerkResidual(1.3), 1.0);
}

TEST(SimulationTest, BadOptionsNameTheFlag) {
  const Fleet fleet = LoadFleet(kPentagon);
  SimulationOptions options;
  options.duration_s = -1;
  EXPECT_THROW(Simulate(fleet, options), InputError);
  options.duration_s = NAN;
  EXPECT_THROW(Simulate(fleet, options), InputError);
  options.duration_s = 1;
  options.telemetry_rate_hz = 333;
  EXPECT_THROW(Simulate(fleet, options), InputError);
  options.telemetry_rate_hz = 0;
  EXPECT_THROW(Simulate(fleet, options), InputError);
}

TEST(SimulationTest, PairFromInlineModelConverges) {
  const Fleet fleet =
      FleetFromModel(CompileMjcfString(testing::FleetXml(), "pair.xml"), "pair.xml");
  SimulationOptions options;
  options.duration_s = 40;
  options.delay = ParseDelayLaw("const:0.05", "test");
  const RunResult result = Simulate(fleet, options);
  EXPECT_FALSE(result.summary.diverged);
  EXPECT_LT(result.summary.final.formation_error_m, 0.1);
}

// Several flights at once (python's sweeps) give what they give alone: two different fleets and
// the same fleet twice, on four threads. The passive-force callback is one process-wide
// pointer, so a flight that lost its grip or got another's would differ (twin below).
TEST(SimulationTest, ConcurrentFlightsMatchSerialOnes) {
  const Fleet pentagon = LoadFleet(kPentagon);
  const Fleet hexagon = LoadFleet(kHexagon);
  SimulationOptions options;
  options.duration_s = 3;
  const Telemetry pentagon_alone = Simulate(pentagon, options).telemetry;
  const Telemetry hexagon_alone = Simulate(hexagon, options).telemetry;
  std::vector<Telemetry> concurrent(4);
  std::vector<std::thread> threads;
  for (int i = 0; i < 4; ++i) {
    threads.emplace_back(
        [&, i] { concurrent[i] = Simulate(i % 2 ? hexagon : pentagon, options).telemetry; });
  }
  for (std::thread& thread : threads) thread.join();
  for (int i = 0; i < 4; ++i) {
    EXPECT_TRUE(SameTelemetry(concurrent[i], i % 2 ? hexagon_alone : pentagon_alone)) << i;
  }
}

// Twin: the grip shows in the telemetry, so a flight stepped without it would be caught.
TEST(SimulationTest, FlightWithoutTheGripDiffers) {
  Fleet pentagon = LoadFleet(kPentagon);
  SimulationOptions options;
  options.duration_s = 3;
  const Telemetry with_grip = Simulate(pentagon, options).telemetry;
  pentagon.sideslip_damping = 0;
  EXPECT_FALSE(SameTelemetry(Simulate(pentagon, options).telemetry, with_grip));
}

// The streamed CSV is the in-memory telemetry's CSV, byte for byte.
TEST(SimulationTest, StreamedCsvEqualsTheRecordedOne) {
  const Fleet fleet = LoadFleet(kPentagon);
  SimulationOptions options;
  options.duration_s = 2;
  options.telemetry_rate_hz = 1000;
  const std::string dir = ::testing::TempDir() + "/simulation_test_stream";
  std::filesystem::create_directories(dir);
  const RunResult recorded = Simulate(fleet, options);
  WriteTelemetryCsv(recorded.telemetry, dir + "/recorded.csv");
  TelemetryCsvWriter writer(dir + "/streamed.csv", "--telemetry");
  const RunSummary streamed = Simulate(fleet, options, writer);
  EXPECT_FALSE(std::filesystem::exists(dir + "/streamed.csv"));  // not before Commit
  writer.Commit();
  EXPECT_EQ(FileText(dir + "/streamed.csv"), FileText(dir + "/recorded.csv"));
  EXPECT_EQ(SummaryJson(fleet, options, streamed), SummaryJson(fleet, options, recorded));
  std::filesystem::remove_all(dir);
}

// Under packets too, and only there the header ends with the drones' age columns.
TEST(SimulationTest, StreamedCsvOverPacketsHasTheAgeColumns) {
  SimulationOptions options;
  options.duration_s = 1;
  const std::string dir = ::testing::TempDir() + "/simulation_test_aoi";
  std::filesystem::create_directories(dir);
  const Fleet fleet = PentagonWithPackets(20, "bernoulli:0.2:2", "none", 1);
  WriteTelemetryCsv(Simulate(fleet, options).telemetry, dir + "/recorded.csv");
  TelemetryCsvWriter writer(dir + "/streamed.csv", "--telemetry");
  Simulate(fleet, options, writer);
  writer.Commit();
  const std::string packets = FileText(dir + "/streamed.csv");
  EXPECT_EQ(packets, FileText(dir + "/recorded.csv"));
  const std::string header = packets.substr(0, packets.find('\n'));
  EXPECT_TRUE(
      header.ends_with(",d4_thrust_rate,d5_x,d5_y,d5_theta,d5_v,d5_omega,d5_F,d5_torque,"
                       "d5_thrust_rate,d1_aoi,d1_lost,d2_aoi,d2_lost,d3_aoi,d3_lost,d4_aoi,"
                       "d4_lost,d5_aoi,d5_lost,min_clearance"))
      << header;
  // The twin: the continuous flight's header stops at the last drone's thrust rate.
  WriteTelemetryCsv(Simulate(LoadFleet(kPentagon), options).telemetry, dir + "/continuous.csv");
  const std::string continuous = FileText(dir + "/continuous.csv");
  EXPECT_TRUE(continuous.substr(0, continuous.find('\n')).ends_with(",d5_torque,d5_thrust_rate,min_clearance"));
  std::filesystem::remove_all(dir);
}

// The delay history holds what the flight can read, min(peak, duration): a delay far longer
// than the flight reads only the initial state, and allocates almost nothing.
TEST(SimulationTest, DelayLongerThanTheFlightReadsTheInitialState) {
  const Fleet fleet = LoadFleet(kPentagon);
  SimulationOptions options;
  options.duration_s = 1;
  options.delay = ParseDelayLaw("const:1e9", "test");
  const RunResult long_delay = Simulate(fleet, options);
  options.delay = ParseDelayLaw("const:2", "test");  // also longer than the flight: the same reads
  EXPECT_TRUE(SameTelemetry(Simulate(fleet, options).telemetry, long_delay.telemetry, false));
  // Twin: a delay shorter than the flight reads the past, and flies otherwise.
  options.delay = ParseDelayLaw("const:0.5", "test");
  EXPECT_FALSE(SameTelemetry(Simulate(fleet, options).telemetry, long_delay.telemetry, false));
}

TEST(SimulationTest, DelayHistoryThatCannotFitNamesTheFlag) {
  const Fleet fleet = LoadFleet(kPentagon);
  SimulationOptions options;
  options.duration_s = 86400;
  options.delay = ParseDelayLaw("const:1e9", "test");
  try {
    Simulate(fleet, options);
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("--delay"), std::string::npos) << error.what();
  }
}

// A pair whose grip is so stiff that MuJoCo's explicit passive force blows up at once (bad
// qacc): MuJoCo resets mjData to a finite state, which the other checks would take for the
// flight.
Fleet GripFleet(double damping) {
  testing::FleetXmlParts parts;
  parts.custom += R"(<numeric name="formation/sideslip_damping" size="1" data=")" +
                  std::to_string(damping) + R"("/>)";
  parts.keyframe = R"(<key name="initial" qpos="0 1 0 0 -1 0" qvel="20 3 0 21 0 0"/>)";
  return FleetFromModel(CompileMjcfString(testing::FleetXml(parts), "grip.xml"), "grip.xml");
}

TEST(SimulationTest, MujocoWarningStopsTheRun) {
  const Fleet fleet = GripFleet(1e12);
  SimulationOptions options;
  options.duration_s = 5;
  testing::ExpectMujocoWarnings expected;
  const RunResult result = Simulate(fleet, options);
  EXPECT_GE(expected.count(), 1);
  EXPECT_TRUE(result.summary.diverged);
  EXPECT_NE(result.summary.divergence_reason.find("MuJoCo"), std::string::npos)
      << result.summary.divergence_reason;
  EXPECT_NE(result.summary.divergence_reason.find("QACC"), std::string::npos)
      << result.summary.divergence_reason;
  EXPECT_LT(result.summary.end_time_s, 5.0);
  // The telemetry ends at the last state MuJoCo computed before it reset.
  ASSERT_FALSE(result.telemetry.samples.empty());
  EXPECT_EQ(result.telemetry.samples.back().t, result.summary.end_time_s);
  EXPECT_TRUE(SummaryJson(fleet, options, result)["diverged"].get<bool>());
}

// Twin: the same pair with the default grip raises no warning and flies on.
TEST(SimulationTest, OrdinaryGripRaisesNoWarning) {
  const Fleet fleet = GripFleet(kDefaultSideslipDamping);
  SimulationOptions options;
  options.duration_s = 5;
  testing::ExpectMujocoWarnings expected;
  const RunResult result = Simulate(fleet, options);
  EXPECT_EQ(expected.count(), 0);
  EXPECT_FALSE(result.summary.diverged) << result.summary.divergence_reason;
  EXPECT_EQ(result.summary.end_time_s, 5.0);
}

}  // namespace
}  // namespace formation
