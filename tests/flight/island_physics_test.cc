// Islands (flight/island_model.h, flight/island_physics.h): every shipped fleet flies the same
// through islands as through its single model, bit for bit; 1 and 2 threads give the same bits;
// a coupled fleet is refused by --physics islands and flies its single model under auto.
#include "flight/island_physics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "base/errors.h"
#include "fleet/fleet_generator.h"
#include "fleet/model.h"
#include "flight/island_model.h"
#include "flight/physics.h"
#include "flight/sense.h"
#include "flight/simulation.h"
#include "reports/run_report.h"
#include "support/fleet_xml.h"
#include "support/mujoco_guard.h"

namespace formation {
namespace {

using testing::FleetXml;
using testing::FleetXmlParts;

bool Same(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

// Where two flights' telemetry first differs in a bit ("" if nowhere), and the largest position
// difference over the flight [m].
struct Difference {
  std::string first;
  double max_position_m = 0;
};

Difference Compare(const RunResult& a, const RunResult& b) {
  Difference diff;
  auto note = [&](const std::string& what) {
    if (diff.first.empty()) diff.first = what;
  };
  if (a.telemetry.samples.size() != b.telemetry.samples.size()) {
    note("sample counts " + std::to_string(a.telemetry.samples.size()) + " and " +
         std::to_string(b.telemetry.samples.size()));
    return diff;
  }
  for (size_t k = 0; k < a.telemetry.samples.size(); ++k) {
    const TelemetrySample& s = a.telemetry.samples[k];
    const TelemetrySample& r = b.telemetry.samples[k];
    const std::string at = "sample " + std::to_string(k) + " (t = " + std::to_string(s.t) + ")";
    if (!Same(s.t, r.t) || !Same(s.tau, r.tau)) note(at + ": t or tau");
    if (!Same(s.min_clearance, r.min_clearance)) note(at + ": min_clearance");
    for (size_t i = 0; i < s.drones.size(); ++i) {
      const DroneSample& d = s.drones[i];
      const DroneSample& e = r.drones[i];
      const double values[] = {d.x, d.y, d.theta, d.v, d.omega, d.thrust, d.torque, d.thrust_rate};
      const double others[] = {e.x, e.y, e.theta, e.v, e.omega, e.thrust, e.torque, e.thrust_rate};
      for (int c = 0; c < 8; ++c) {
        if (!Same(values[c], others[c]))
          note(at + ": drone " + std::to_string(i) + " column " + std::to_string(c));
      }
      diff.max_position_m = std::max(diff.max_position_m, std::hypot(d.x - e.x, d.y - e.y));
    }
    for (size_t i = 0; i < s.network.size(); ++i) {
      if (!Same(s.network[i].aoi, r.network[i].aoi) || s.network[i].lost != r.network[i].lost) {
        note(at + ": network of drone " + std::to_string(i));
      }
    }
  }
  return diff;
}

SimulationOptions Options(double duration_s, PhysicsPath physics, int threads = 1) {
  SimulationOptions options;
  options.duration_s = duration_s;
  options.physics = physics;
  options.threads = threads;
  return options;
}

// Islands against the single model: every telemetry bit and the summary.
void ExpectIslandsEqualSingle(const Fleet& fleet, double duration_s, int threads = 1) {
  const RunResult single = Simulate(fleet, Options(duration_s, PhysicsPath::kSingle));
  const RunResult islands = Simulate(fleet, Options(duration_s, PhysicsPath::kIslands, threads));
  const Difference diff = Compare(single, islands);
  EXPECT_EQ(diff.first, "") << fleet.source << ": largest position difference "
                            << diff.max_position_m << " m";
  EXPECT_EQ(SummaryJson(fleet, Options(duration_s, PhysicsPath::kSingle), single).dump(),
            SummaryJson(fleet, Options(duration_s, PhysicsPath::kSingle), islands).dump());
}

std::vector<std::string> ShippedFleets() {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(FORMATION_SOURCE_DIR "/models")) {
    const std::string name = entry.path().stem().string();
    if (entry.path().extension() == ".xml" && name != "drone") names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

class ShippedFleetIslandsTest : public ::testing::TestWithParam<std::string> {};

// 60 s for every shipped fleet; swarm500's single model costs about 7 ms a step, so it flies 10 s
// (its islands and single model were compared over 60 s once: docs/islands.md).
TEST_P(ShippedFleetIslandsTest, EqualTheSingleModelBitForBit) {
  const Fleet fleet = LoadFleet(FORMATION_SOURCE_DIR "/models/" + GetParam() + ".xml");
  ASSERT_FALSE(IslandObstacle(fleet).has_value()) << *IslandObstacle(fleet);
  ExpectIslandsEqualSingle(fleet, fleet.size() > 100 ? 10 : 60);
}

INSTANTIATE_TEST_SUITE_P(Models, ShippedFleetIslandsTest, ::testing::ValuesIn(ShippedFleets()),
                         [](const auto& info) { return info.param; });

// Twin: a drone 1 % heavier in the islands' fleet moves the telemetry, so the comparison can fail.
TEST(IslandPhysicsTest, AHeavierDroneIsNotTheSameFlight) {
  const Fleet fleet = FleetFromModel(CompileMjcfString(FleetXml(), "pair.xml"), "pair.xml");
  std::string xml = FleetXml();
  xml.replace(xml.find("mass=\"2.5\""), 10, "mass=\"2.525\"");
  const Fleet heavier = FleetFromModel(CompileMjcfString(xml, "pair.xml"), "pair.xml");
  const RunResult single = Simulate(fleet, Options(5, PhysicsPath::kSingle));
  const RunResult islands = Simulate(heavier, Options(5, PhysicsPath::kIslands));
  const Difference diff = Compare(single, islands);
  EXPECT_NE(diff.first, "");
  EXPECT_GT(diff.max_position_m, 1e-6);
}

TEST(IslandPhysicsTest, ThePairEqualsItsSingleModel) {
  ExpectIslandsEqualSingle(FleetFromModel(CompileMjcfString(FleetXml(), "pair.xml"), "pair.xml"),
                           10);
}

Fleet Generated(int n) {
  GeneratorOptions o;
  o.n = n;
  o.topology.kind = GeneratedTopology::Kind::kKnn;
  o.topology.k = 4;
  o.radius = std::max(30.0, 6.0 * n / (2 * 3.14159265358979));
  return FleetFromModel(CompileMjcfString(GenerateFleetXml(o), "polygon.xml"), "polygon.xml");
}

// Determinism: 2 threads step the islands in chunks of kGrain on two threads; the bits are those
// of 1 thread (and of the single model).
TEST(IslandPhysicsTest, TwoThreadsGiveTheBitsOfOne) {
  const Fleet fleet = Generated(4 * IslandPhysics::kGrain);
  const RunResult one = Simulate(fleet, Options(3, PhysicsPath::kIslands, 1));
  const RunResult two = Simulate(fleet, Options(3, PhysicsPath::kIslands, 2));
  EXPECT_EQ(Compare(one, two).first, "");
  ExpectIslandsEqualSingle(fleet, 3, 2);
}

// Twin: two threads flying a different flight (another delay) do differ, so the comparison of
// the threads can fail.
TEST(IslandPhysicsTest, TwoThreadsOfAnotherFlightDiffer) {
  const Fleet fleet = Generated(4 * IslandPhysics::kGrain);
  const RunResult one = Simulate(fleet, Options(3, PhysicsPath::kIslands, 1));
  SimulationOptions other = Options(3, PhysicsPath::kIslands, 2);
  other.delay = ParseDelayLaw("const:0.1", "test");
  EXPECT_NE(Compare(one, Simulate(fleet, other)).first, "");
}

// Drones of one structure share one island model; a different mass is a different model.
TEST(IslandPhysicsTest, DronesOfOneStructureShareAModel) {
  const Fleet pentagon = LoadFleet(FORMATION_SOURCE_DIR "/models/pentagon5.xml");
  const IslandModels islands = DeriveIslandModels(pentagon);
  EXPECT_EQ(islands.models.size(), 1u);
  EXPECT_EQ(islands.model_of, std::vector<int>(5, 0));
  // The pair's drones weigh 1.5 and 2.5 kg.
  const Fleet pair = FleetFromModel(CompileMjcfString(FleetXml(), "pair.xml"), "pair.xml");
  EXPECT_EQ(DeriveIslandModels(pair).models.size(), 2u);
}

// An island holds the fleet's doubles: mass, inertia and the actuators' parameters.
TEST(IslandPhysicsTest, AnIslandHoldsTheFleetsNumbers) {
  const Fleet fleet = LoadFleet(FORMATION_SOURCE_DIR "/models/pentagon5.xml");
  const IslandModels islands = DeriveIslandModels(fleet);
  const mjModel* m = fleet.model.get();
  const mjModel* island = islands.models[0].get();
  const Drone& d = fleet.drones[2];
  EXPECT_EQ(island->nv, 3);
  EXPECT_EQ(island->nu, 2);
  EXPECT_EQ(island->body_mass[1], m->body_mass[d.body]);
  for (int k = 0; k < 3; ++k)
    EXPECT_EQ(island->body_inertia[3 + k], m->body_inertia[3 * d.body + k]);
  EXPECT_EQ(island->actuator_ctrlrange[2], m->actuator_ctrlrange[2 * d.thrust_actuator]);
  EXPECT_EQ(island->actuator_actrange[3], m->actuator_actrange[2 * d.thrust_actuator + 1]);
  EXPECT_EQ(island->opt.timestep, m->opt.timestep);
  EXPECT_EQ(islands.drones[2].mass, d.mass);
  EXPECT_NE(IslandMjcf(fleet, 2).find("<inertial"), std::string::npos);
}

// Sense reads an island as it reads the single model.
TEST(IslandPhysicsTest, SenseMeasuresTheKeyframeInIslands) {
  const Fleet fleet = FleetFromModel(CompileMjcfString(FleetXml(), "pair.xml"), "pair.xml");
  IslandPhysics islands(fleet, 1);
  islands.Reset();
  SingleModelPhysics single(fleet);
  single.Reset();
  FlightFrame a(fleet.size()), b(fleet.size());
  Sense(islands.slots(), a);
  Sense(single.slots(), b);
  EXPECT_EQ(a.published[0].position, Eigen::Vector2d(0, 1));
  EXPECT_EQ(a.published[1].velocity, Eigen::Vector2d(21, 0));
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(a.published[i].position, b.published[i].position);
    EXPECT_EQ(a.published[i].acceleration, b.published[i].acceleration);
  }
}

// Coupled fleets: each coupling is named; --physics islands refuses them, auto flies the single
// model.
struct Coupling {
  const char* name;
  std::string xml;
  const char* message;
};

std::string WithBefore(std::string xml, const std::string& before, const std::string& text) {
  return xml.insert(xml.find(before), text);
}

std::vector<Coupling> Couplings() {
  const std::string pair = FleetXml();
  FleetXmlParts with_ball;
  with_ball.keyframe = R"(<key name="initial" qpos="0 1 0 0 -1 0 0" qvel="20 0 0 21 0 0 0"/>)";
  std::string contacts = pair;
  contacts.replace(contacts.find("<flag contact=\"disable\"/>"), 25, "");
  return {
      {"equality",
       WithBefore(pair, "<keyframe>",
                  "<equality><joint joint1=\"a_yaw\" joint2=\"b_yaw\"/></equality>"),
       "the equality constraint #0 couples bodies"},
      {"tendon",
       WithBefore(pair, "<actuator>",
                  "<tendon><fixed name=\"t\"><joint joint=\"a_x\" coef=\"1\"/>"
                  "<joint joint=\"b_x\" coef=\"-1\"/></fixed></tendon>"),
       "the tendon 't' couples bodies"},
      {"contacts", contacts, "contacts are on and geom #0 of drone 'a' can collide"},
      {"payload",
       WithBefore(FleetXml(with_ball), "</worldbody>",
                  "<body name=\"ball\"><joint name=\"ball_x\" type=\"slide\" axis=\"1 0 0\"/>"
                  "<geom type=\"sphere\" size=\"1\" mass=\"1\" contype=\"0\" "
                  "conaffinity=\"0\"/></body>"),
       "the body 'ball' moves and is no drone"},
  };
}

class CoupledFleetTest : public ::testing::TestWithParam<Coupling> {};

TEST_P(CoupledFleetTest, IsRefusedByIslandsAndFliesSingleUnderAuto) {
  const Coupling& c = GetParam();
  const Fleet fleet = FleetFromModel(CompileMjcfString(c.xml, "coupled.xml"), "coupled.xml");
  ASSERT_TRUE(IslandObstacle(fleet).has_value());
  EXPECT_NE(IslandObstacle(fleet)->find(c.message), std::string::npos) << *IslandObstacle(fleet);
  try {
    Simulate(fleet, Options(0.1, PhysicsPath::kIslands));
    ADD_FAILURE() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--physics islands: coupled.xml cannot fly as islands"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(FliesIslands(fleet, Options(0.1, PhysicsPath::kAuto)));
  EXPECT_THROW(DeriveIslandModels(fleet), std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(Couplings, CoupledFleetTest, ::testing::ValuesIn(Couplings()),
                         [](const auto& info) { return std::string(info.param.name); });

// Twin: the pair as it is has no obstacle and auto flies it as islands.
TEST(IslandPhysicsTest, AnUncoupledPairFliesIslandsUnderAuto) {
  const Fleet fleet = FleetFromModel(CompileMjcfString(FleetXml(), "pair.xml"), "pair.xml");
  EXPECT_FALSE(IslandObstacle(fleet).has_value());
  EXPECT_TRUE(FliesIslands(fleet, Options(0.1, PhysicsPath::kAuto)));
  EXPECT_FALSE(FliesIslands(fleet, Options(0.1, PhysicsPath::kSingle)));
}

TEST(IslandPhysicsTest, BadPhysicsAndThreadsNameTheirFlags) {
  EXPECT_THROW(ParsePhysicsPath("many", "--physics"), InputError);
  try {
    ParsePhysicsPath("many", "--physics");
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--physics: expected auto, islands or single"),
              std::string::npos);
  }
  const Fleet fleet = FleetFromModel(CompileMjcfString(FleetXml(), "pair.xml"), "pair.xml");
  try {
    ValidateSimulationOptions(fleet, Options(1, PhysicsPath::kIslands, 0));
    ADD_FAILURE() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--threads"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(ValidateSimulationOptions(fleet, Options(1, PhysicsPath::kIslands, 2)));
}

}  // namespace
}  // namespace formation
