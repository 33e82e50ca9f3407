// The safety filter (flight/safety.h) and the separation monitor (flight/separation_monitor.h) in
// real flights of standard drones: a head-on pair, a delayed range sensor, an obstacle.
#include "flight/safety.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>
#include <vector>

#include "base/errors.h"
#include "fleet/fleet_generator.h"
#include "fleet/model.h"
#include "flight/simulation.h"
#include "support/mujoco_guard.h"

namespace formation {
namespace {

// Two standard drones 120 m apart flying straight at each other at 40 m/s, whose slots ask them
// to swap sides: both informed, target velocity 30 m/s north. By symmetry they stay on one line,
// so without a filter they fly through each other.
FleetSpec HeadOnSpec() {
  FleetSpec spec;
  spec.model_name = "head_on";
  DroneSpec a, b;
  a.name = "d1";
  a.position = {-60, 0};
  a.speed = 40;
  a.heading_deg = 0;
  a.offset = {10, 0};
  b.name = "d2";
  b.position = {60, 0};
  b.speed = 40;
  b.heading_deg = 180;
  b.offset = {-10, 0};
  spec.drones = {a, b};
  spec.topology.neighbours = {{1}, {0}};
  spec.topology.informed = {true, true};
  spec.target_speed = 30;
  spec.target_heading_deg = 90;
  spec.delay = "const:0.05";
  return spec;
}

// The fleet file with `custom` added to its <custom> and `world` to its <worldbody>.
Fleet Load(const FleetSpec& spec, const std::string& custom = "", const std::string& world = "") {
  std::string xml = FleetXml(spec);
  xml.insert(xml.find("</custom>"), custom);
  xml.insert(xml.find("<worldbody>") + std::string("<worldbody>").size(), world);
  return FleetFromModel(CompileMjcfString(xml, spec.model_name + ".xml"), spec.model_name + ".xml");
}

SimulationOptions Flight(double seconds, std::optional<bool> filter) {
  SimulationOptions options;
  options.duration_s = seconds;
  options.telemetry_rate_hz = 100;
  options.safety_filter = filter;
  return options;
}

TEST(SafetyTest, TheStandardDroneHasTheRadiusOfItsRotors) {
  // Rotor centres at (1.2, 1.2): 1.697 m out, plus the rotor's bounding sphere (0.65, 0.03).
  EXPECT_NEAR(StandardDroneRadius(), std::hypot(1.2, 1.2) + std::hypot(0.65, 0.03), 1e-9);
  const Fleet fleet = Load(HeadOnSpec());
  EXPECT_DOUBLE_EQ(fleet.safety.radius[0], StandardDroneRadius());
  EXPECT_DOUBLE_EQ(fleet.safety.Distance(0, 1), StandardSafetyDistance());
  EXPECT_FALSE(fleet.safety.filter);  // off unless the file says on
  EXPECT_NEAR(fleet.safety.max_jerk, 5000 / fleet.drones[0].mass, 1e-9);
}

TEST(SafetyTest, AHeadOnPairCollidesWithoutTheFilterAndPassesWithIt) {
  const Fleet fleet = Load(HeadOnSpec());
  const RunResult off = Simulate(fleet, Flight(20, false));
  EXPECT_GE(off.summary.safety.collisions, 1);
  ASSERT_TRUE(off.summary.safety.first_collision_time_s);
  EXPECT_LT(off.summary.safety.closest_clearance_m, 0.0);
  EXPECT_GT(off.summary.safety.collision_time_s, 0.0);
  const RunResult on = Simulate(fleet, Flight(40, true));
  EXPECT_EQ(on.summary.safety.collisions, 0);
  EXPECT_GE(on.summary.safety.closest_distance_m, fleet.safety.Distance(0, 1) - 1e-6);
  EXPECT_GT(on.summary.safety.filter_active_steps, 0);
  EXPECT_EQ(on.summary.safety.filter_fallback_steps, 0);
  EXPECT_LT(on.summary.final.formation_error_m, 0.1);  // and the pair still swaps into its slots
  // The telemetry's clearance column is the summary's closest pass at its smallest.
  double smallest = INFINITY;
  for (const TelemetrySample& s : on.telemetry.samples)
    smallest = std::min(smallest, s.min_clearance);
  EXPECT_GE(smallest, on.summary.safety.closest_clearance_m - 1e-12);
  EXPECT_NEAR(smallest, on.summary.safety.closest_clearance_m, 0.5);
}

TEST(SafetyTest, OnCollisionStopEndsTheFlightAtTheFirstCollision) {
  const Fleet fleet = Load(HeadOnSpec());
  SimulationOptions options = Flight(20, false);
  options.stop_on_collision = true;
  const RunResult r = Simulate(fleet, options);
  EXPECT_TRUE(r.summary.safety.stopped);
  ASSERT_TRUE(r.summary.safety.first_collision_time_s);
  EXPECT_DOUBLE_EQ(r.summary.end_time_s, *r.summary.safety.first_collision_time_s);
  EXPECT_FALSE(r.summary.diverged);
  // Safe, the same option flies to the end.
  options.safety_filter = true;
  const RunResult safe = Simulate(fleet, options);
  EXPECT_FALSE(safe.summary.safety.stopped);
  EXPECT_DOUBLE_EQ(safe.summary.end_time_s, 20.0);
}

// A range sensor 0.3 s late (the pair closes 24 m in that time), each drone's jerk at most
// 400 m/s^3: the filter that ignores the age steers from where the other drone was and collides;
// the one that predicts over the age and inflates the distance by its error bounds does not.
TEST(SafetyTest, TheAgeOfWhatTheSensorSaysDecidesSafety) {
  const std::string sensor = R"(<text name="formation/sensing_delay" data="const:0.3"/>
      <numeric name="formation/max_jerk" data="400"/>)";
  const Fleet accounted = Load(HeadOnSpec(), sensor);
  const Fleet ignored =
      Load(HeadOnSpec(), sensor + R"(<text name="formation/safety_age" data="ignored"/>)");
  EXPECT_FALSE(ignored.safety.age_accounted);
  const RunResult a = Simulate(accounted, Flight(20, true));
  const RunResult i = Simulate(ignored, Flight(20, true));
  EXPECT_EQ(a.summary.safety.collisions, 0);
  EXPECT_EQ(a.summary.safety.filter_fallback_steps, 0);
  EXPECT_GE(a.summary.safety.closest_distance_m, accounted.safety.Distance(0, 1) - 1e-6);
  EXPECT_GE(i.summary.safety.collisions, 1);
}

// A drone whose course crosses a pillar: the filter flies it round.
TEST(SafetyTest, AnObstacleInThePathIsCleared) {
  FleetSpec spec = HeadOnSpec();
  spec.drones[0].position = {-60, 0};
  spec.drones[0].heading_deg = 0;
  spec.drones[1].position = {-60, -30};
  spec.drones[1].heading_deg = 0;
  spec.drones[0].offset = {0, 15};
  spec.drones[1].offset = {0, -15};
  spec.target_heading_deg = 0;
  spec.target_speed = 40;
  const std::string pillar = R"(<geom name="pillar" type="cylinder" pos="0 0 10" size="4 10"/>)";
  const std::string obstacles = R"(<text name="formation/obstacles" data="pillar"/>)";
  const Fleet fleet = Load(spec, obstacles, pillar);
  ASSERT_EQ(fleet.safety.obstacles.size(), 1u);
  EXPECT_DOUBLE_EQ(fleet.safety.obstacles[0].radius, 4.0);
  const RunResult off = Simulate(fleet, Flight(6, false));
  EXPECT_LT(off.summary.safety.obstacle_clearance_m, 0.0);
  EXPECT_GE(off.summary.safety.obstacle_collisions, 1);
  const RunResult on = Simulate(fleet, Flight(6, true));
  EXPECT_EQ(on.summary.safety.obstacle_collisions, 0);
  EXPECT_GE(on.summary.safety.obstacle_clearance_m, fleet.safety.margin - 1e-6);
  EXPECT_EQ(on.summary.safety.collisions, 0);
}

// Off, the filter is not there: the telemetry is the protocol's, bit for bit (the golden test
// holds this for the shipped fleets).
TEST(SafetyTest, TheFilterOffChangesNothing) {
  const std::string on = R"(<text name="formation/safety_filter" data="on"/>)";
  const Fleet with_field = Load(HeadOnSpec(), on);
  EXPECT_TRUE(with_field.safety.filter);
  const RunResult a = Simulate(Load(HeadOnSpec()), Flight(3, std::nullopt));
  const RunResult b = Simulate(with_field, Flight(3, false));
  ASSERT_EQ(a.telemetry.samples.size(), b.telemetry.samples.size());
  for (size_t k = 0; k < a.telemetry.samples.size(); ++k) {
    for (size_t d = 0; d < 2; ++d) {
      ASSERT_EQ(a.telemetry.samples[k].drones[d].x, b.telemetry.samples[k].drones[d].x);
      ASSERT_EQ(a.telemetry.samples[k].drones[d].torque, b.telemetry.samples[k].drones[d].torque);
    }
  }
  EXPECT_FALSE(b.summary.safety.filter);
  EXPECT_EQ(b.summary.safety.filter_corrections, 0);
}

// The monitor's closest pass is the smallest over every pair, also past 32 drones (the grid).
TEST(SafetyTest, TheClosestPassIsExactOnAGeneratedSwarm) {
  GeneratorOptions o;
  o.n = 40;
  o.radius = 60;
  o.spread = 40;
  o.seed = 3;
  o.safety_filter = false;
  const Fleet fleet = FleetFromModel(CompileMjcfString(GenerateFleetXml(o), "g40.xml"), "g40.xml");
  SimulationOptions options = Flight(4, std::nullopt);
  options.telemetry_rate_hz = 1000;  // every step, to compare with the monitor
  const RunResult r = Simulate(fleet, options);
  double closest = INFINITY;
  for (const TelemetrySample& s : r.telemetry.samples) {
    double here = INFINITY;
    for (size_t i = 0; i < s.drones.size(); ++i) {
      for (size_t j = i + 1; j < s.drones.size(); ++j) {
        const double d = std::hypot(s.drones[i].x - s.drones[j].x, s.drones[i].y - s.drones[j].y);
        here = std::min(here, d - fleet.safety.radius[i] - fleet.safety.radius[j]);
      }
    }
    ASSERT_NEAR(s.min_clearance, here, 1e-9) << "t = " << s.t;
    closest = std::min(closest, here);
  }
  EXPECT_NEAR(r.summary.safety.closest_clearance_m, closest, 1e-9);
}

// Every start of a generated fleet keeps the safety distance; too small a spread is refused.
TEST(SafetyTest, GeneratedStartsKeepTheSafetyDistance) {
  GeneratorOptions o;
  o.n = 100;
  o.radius = 150;
  o.spread = 50;
  o.seed = 100;
  const FleetSpec spec = GenerateFleetSpec(o);
  for (size_t i = 0; i < spec.drones.size(); ++i) {
    for (size_t j = i + 1; j < spec.drones.size(); ++j) {
      ASSERT_GE((spec.drones[i].position - spec.drones[j].position).norm(),
                StandardSafetyDistance());
    }
  }
  o.n = 500;
  o.radius = 10;
  o.shape = FleetShape::kGrid;
  o.topology.kind = GeneratedTopology::Kind::kKnn;
  o.topology.k = 4;
  try {
    GenerateFleetSpec(o);
    FAIL() << "a spread of 50 m for 500 drones was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--spread"), std::string::npos) << e.what();
  }
  o.n = 5;
  o.radius = 3;  // slots 3.5 m apart
  o.shape = FleetShape::kPolygon;
  o.topology.kind = GeneratedTopology::Kind::kRing;
  EXPECT_THROW(
      {
        try {
          GenerateFleetSpec(o);
        } catch (const InputError& e) {
          EXPECT_NE(std::string(e.what()).find("--radius"), std::string::npos) << e.what();
          throw;
        }
      },
      InputError);
}

// --assign optimal hands the same drawn starts to the slots by least total squared distance: the
// same set of starts (so each still keeps the safety distance), a permutation of index's, and a
// smaller total distance to the slots than the draw order's.
TEST(SafetyTest, OptimalAssignmentPermutesTheDrawnStartsToTheSlots) {
  GeneratorOptions o;
  o.n = 40;
  o.radius = 60;
  o.spread = 100;
  o.seed = 4;
  const FleetSpec index = GenerateFleetSpec(o);
  o.assign = StartAssignment::kOptimal;
  const FleetSpec optimal = GenerateFleetSpec(o);
  auto key = [](const DroneSpec& d) {
    return std::make_tuple(d.position.x(), d.position.y(), d.speed, d.heading_deg);
  };
  std::vector<std::tuple<double, double, double, double>> a, b;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // the same for both: the same starts
  for (const DroneSpec& d : index.drones) centre += d.position / o.n;
  double index_cost = 0, optimal_cost = 0;  // from the scatter's centre
  for (int i = 0; i < o.n; ++i) {
    a.push_back(key(index.drones[i]));
    b.push_back(key(optimal.drones[i]));
    EXPECT_EQ(index.drones[i].offset, optimal.drones[i].offset);
    index_cost += (index.drones[i].position - centre - index.drones[i].offset).squaredNorm();
    optimal_cost += (optimal.drones[i].position - centre - optimal.drones[i].offset).squaredNorm();
  }
  EXPECT_NE(a, b);
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  EXPECT_EQ(a, b);
  EXPECT_LT(optimal_cost, 0.5 * index_cost);
}

// The filter only asks for what the actuators can give: with the thrust at the top of its range
// it asks for no more thrust (u.h <= -v w^2, alpha <= 0), where the protocol's u would push the
// saturated F and get nothing.
TEST(SafetyTest, TheFilterAsksNoMoreThanTheActuatorsCanGive) {
  FleetSpec spec = HeadOnSpec();
  spec.drones[1].position = {600, 0};  // far out of sensing range: no barrier, only the box
  const Fleet fleet = Load(spec);
  SafetyFilter filter(fleet, true);
  FlightFrame frame(2);
  const FleetMode mode = InitialMode(fleet.topology, fleet.offsets, fleet.policy);
  frame.mode = &mode;
  for (int i = 0; i < 2; ++i) {
    Measured& m = frame.measured[i];
    m.body = {0.0, 40.0, 0.5, 1000.0};  // th, v, w, F: F at the standard drone's actrange top
    m.heading = Heading(0.0);
    m.published.position = spec.drones[i].position;
    m.published.velocity = {40, 0};
    frame.published[i] = m.published;
    frame.u[i] = {300, 0};  // along h: more thrust
  }
  RunSummary summary;
  filter.Step(frame, summary);
  EXPECT_LE(frame.u[0].x(), -40.0 * 0.5 * 0.5 + 1e-9);
  EXPECT_EQ(summary.safety.filter_saturations, 2);
  // Twin: below the top of the range the same u passes unchanged.
  for (int i = 0; i < 2; ++i) {
    frame.measured[i].body.thrust = 0;
    frame.u[i] = {300, 0};
  }
  filter.Step(frame, summary);
  EXPECT_EQ(frame.u[0], Eigen::Vector2d(300, 0));
  EXPECT_EQ(summary.safety.filter_saturations, 2);
}

// A drone pressed from both sides (two drones 6 m off, closing on it at 20 m/s each) has no input
// that keeps both halves: the fallback brakes its acceleration and matches the mean velocity of
// the drones it senses, u = -3 lambda a - 3 lambda^2 (v - mean), and the step is counted.
TEST(SafetyTest, ASqueezedDroneFallsBackToBrakeAndAlign) {
  FleetSpec spec = HeadOnSpec();
  DroneSpec middle = spec.drones[0];
  middle.name = "d3";
  middle.offset = {0, 30};
  spec.drones.push_back(middle);
  spec.topology.neighbours = {{1}, {0}, {0}};
  spec.topology.informed = {true, true, true};
  const Fleet fleet = Load(spec);
  const double lambda = fleet.safety.rate;
  SafetyFilter filter(fleet, true);
  FlightFrame frame(3);
  const FleetMode mode = InitialMode(fleet.topology, fleet.offsets, fleet.policy);
  frame.mode = &mode;
  const std::vector<Eigen::Vector2d> at = {{-6, 0}, {6, 0}, {0, 0}};
  const std::vector<Eigen::Vector2d> v = {{20, 0}, {-20, 0}, {0, 3}};
  for (int i = 0; i < 3; ++i) {
    Measured& m = frame.measured[i];
    m.body = {M_PI / 2, 3.0, 0.0, 0.0};
    m.heading = Heading(M_PI / 2);
    m.published.position = at[i];
    m.published.velocity = v[i];
    m.published.acceleration = {0, 0.5};
    frame.published[i] = m.published;
    frame.u[i] = Eigen::Vector2d::Zero();
  }
  RunSummary summary;
  filter.Step(frame, summary);
  EXPECT_EQ(summary.safety.filter_fallback_steps, 1);
  const Eigen::Vector2d mean = (v[0] + v[1]) / 2;
  const Eigen::Vector2d expected =
      -3 * lambda * frame.published[2].acceleration - 3 * lambda * lambda * (v[2] - mean);
  EXPECT_NEAR((frame.u[2] - expected).norm(), 0.0, 1e-9) << frame.u[2].transpose();
}

// Bad safety fields exit 2 naming the field (InputError); slots too close name the two drones.
struct BadField {
  std::string custom, world, expected;
};

class SafetyFieldTest : public ::testing::TestWithParam<BadField> {};

TEST_P(SafetyFieldTest, NamesTheField) {
  try {
    Load(HeadOnSpec(), GetParam().custom, GetParam().world);
    FAIL() << "accepted " << GetParam().custom;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(GetParam().expected), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, SafetyFieldTest,
    ::testing::Values(
        BadField{R"(<numeric name="formation/safety_margin" data="-1"/>)", "",
                 "'formation/safety_margin': expected a distance >= 0 m, got -1"},
        BadField{R"(<numeric name="formation/safety_buffer" data="-0.1"/>)", "",
                 "'formation/safety_buffer': expected a distance >= 0 m, got -0.1"},
        BadField{R"(<numeric name="formation/collision_radius" data="0"/>)", "",
                 "'formation/collision_radius': expected radii > 0 m"},
        BadField{R"(<numeric name="formation/collision_radius" data="1 2 3"/>)", "",
                 "'formation/collision_radius': expected one radius"},
        BadField{R"(<text name="formation/obstacles" data="rock"/>)", "",
                 "'formation/obstacles': geom 'rock' not found"},
        BadField{R"(<text name="formation/obstacles" data="slab"/>)",
                 R"(<geom name="slab" type="box" size="1 1 1" euler="0.5 0 0"/>)",
                 "geom 'slab': expected it upright"},
        BadField{R"(<text name="formation/obstacles" data="plane"/>)",
                 R"(<geom name="plane" type="plane" size="1 1 1"/>)",
                 "geom 'plane': expected a sphere, box, cylinder, capsule or ellipsoid"},
        BadField{R"(<text name="formation/safety_filter" data="yes"/>)", "",
                 "'formation/safety_filter': expected 'on' or 'off', got 'yes'"},
        BadField{R"(<numeric name="formation/safety_rate" data="0"/>)", "",
                 "'formation/safety_rate': expected a rate > 0"},
        BadField{R"(<text name="formation/sensing_delay" data="soon"/>)", "",
                 "formation/sensing_delay"},
        BadField{R"(<numeric name="formation/collision_radius" data="10"/>)", "",
                 "drones 'd1' and 'd2' have slots 20 m apart, closer than their safety "
                 "distance 20.5 m"}));

}  // namespace
}  // namespace formation

namespace formation {
namespace {

// A sampled, lossy network with the filter on: no collision, and the safety distance kept.
TEST(SafetyTest, TheLossyPentagonFliesTheFilterWithoutCollision) {
  const Fleet fleet = LoadFleet(FORMATION_SOURCE_DIR "/models/pentagon5_lossy.xml");
  ASSERT_TRUE(fleet.network.sampled());
  const RunResult r = Simulate(fleet, Flight(60, true));
  EXPECT_EQ(r.summary.safety.collisions, 0);
  EXPECT_GE(r.summary.safety.closest_distance_m, fleet.safety.Distance(0, 1) - 1e-6);
  EXPECT_GT(r.summary.safety.filter_active_steps, 0);
  EXPECT_LT(r.summary.final.formation_error_m, 0.1);
}

}  // namespace
}  // namespace formation
