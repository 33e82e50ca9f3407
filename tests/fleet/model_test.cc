#include "fleet/model.h"

#include <gtest/gtest.h>

#include <optional>
#include <regex>
#include <string>
#include <tuple>
#include <vector>

#include "base/errors.h"
#include "support/fleet_xml.h"
#include "support/mujoco_guard.h"

namespace formation {
namespace {

using testing::FleetXml;
using testing::FleetXmlParts;

Fleet Load(const FleetXmlParts& parts) {
  return FleetFromModel(CompileMjcfString(FleetXml(parts), "pair.xml"), "pair.xml");
}

TEST(ModelTest, ResolvesDronesAndFormation) {
  const Fleet fleet = Load({});
  ASSERT_EQ(fleet.size(), 2);
  EXPECT_EQ(fleet.name, "pair");
  EXPECT_EQ(fleet.drones[1].name, "b");
  EXPECT_EQ(fleet.topology.neighbours, (std::vector<std::vector<int>>{{1}, {0}}));
  EXPECT_EQ(fleet.topology.informed, (std::vector<bool>{true, false}));
  EXPECT_EQ(fleet.offsets[1], Eigen::Vector2d(-5, 0));
  EXPECT_NEAR((fleet.target_velocity - Eigen::Vector2d(20, 0)).norm(), 0, 1e-12);
  EXPECT_EQ(fleet.delay.spec(), kDefaultDelay);
  EXPECT_EQ(fleet.gains.k2, Gains{}.k2);
}

TEST(ModelTest, MassAndInertiaComeFromTheCompiledModel) {
  const Fleet fleet = Load({});
  EXPECT_NEAR(fleet.drones[0].mass, 1.5, 1e-12);
  EXPECT_NEAR(fleet.drones[1].mass, 2.5, 1e-12);
  // A box 0.6 x 0.6: J = m (a^2 + b^2) / 12.
  EXPECT_NEAR(fleet.drones[1].yaw_inertia, 2.5 * (0.36 + 0.36) / 12, 1e-9);
}

TEST(ModelTest, ActivationIndexIsTheThrust) {
  const Fleet fleet = Load({});
  EXPECT_EQ(fleet.drones[0].thrust_act, 0);
  EXPECT_EQ(fleet.drones[1].thrust_act, 1);
  EXPECT_EQ(fleet.model->actuator_dyntype[fleet.drones[1].thrust_actuator], mjDYN_INTEGRATOR);
}

TEST(ModelTest, ShippedPentagonLoads) {
  const Fleet fleet = LoadFleet(FORMATION_SOURCE_DIR "/models/pentagon5.xml");
  ASSERT_EQ(fleet.size(), 5);
  EXPECT_EQ(fleet.topology.neighbours, (std::vector<std::vector<int>>{{1}, {2, 4}, {3}, {0}, {2}}));
  EXPECT_EQ(fleet.topology.informed, (std::vector<bool>{false, true, false, false, true}));
  for (const Drone& drone : fleet.drones) EXPECT_NEAR(drone.mass, 1.5, 1e-9);
  for (const Eigen::Vector2d& offset : fleet.offsets) EXPECT_NEAR(offset.norm(), 30, 1e-5);
}

struct BadCase {
  std::string label;
  FleetXmlParts parts;
  std::string expected;       // a regex the message must match
  bool mujoco_warns = false;  // MuJoCo's parser warns too (tests/mujoco_guard.h)
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.label; }

FleetXmlParts With(std::string FleetXmlParts::*field, std::string value) {
  FleetXmlParts parts;
  parts.*field = std::move(value);
  return parts;
}
FleetXmlParts WithActuators(std::string motor, std::string thrust) {
  FleetXmlParts parts;
  parts.drone_b_motor = std::move(motor);
  parts.drone_b_thrust = std::move(thrust);
  return parts;
}
FleetXmlParts WithCustom(const std::string& from, const std::string& to) {
  FleetXmlParts parts;
  parts.custom.replace(parts.custom.find(from), from.size(), to);
  return parts;
}

// Drone b's hinge is called b_turn (and its motor drives that), so b_yaw is missing.
FleetXmlParts NoYawHinge() {
  FleetXmlParts parts;
  parts.drone_b_joints = R"(<joint name="b_x" type="slide" axis="1 0 0"/>
      <joint name="b_y" type="slide" axis="0 1 0"/>
      <joint name="b_turn" type="hinge" axis="0 0 1"/>)";
  parts.drone_b_motor = R"(<motor name="b_torque" joint="b_turn"/>)";
  return parts;
}

class ModelErrorTest : public ::testing::TestWithParam<BadCase> {};

TEST_P(ModelErrorTest, NamesFileAndField) {
  const BadCase& c = GetParam();
  std::optional<testing::ExpectMujocoWarnings> warnings;
  if (c.mujoco_warns) warnings.emplace();
  try {
    Load(c.parts);
    FAIL() << "accepted: " << c.label;
  } catch (const InputError& error) {
    EXPECT_TRUE(std::regex_search(error.what(), std::regex(c.expected))) << error.what();
    EXPECT_TRUE(std::string(error.what()).find("pair.xml") != std::string::npos) << error.what();
  }
  if (warnings) {
    EXPECT_GE(warnings->count(), 1) << "MuJoCo no longer warns: drop mujoco_warns";
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ModelErrorTest,
    ::testing::Values(
        BadCase{"no yaw hinge", NoYawHinge(), "joint 'b_yaw' not found"},
        BadCase{"slide on the wrong axis",
                With(&FleetXmlParts::drone_b_joints,
                     R"(<joint name="b_x" type="slide" axis="0 1 0"/>
                        <joint name="b_y" type="slide" axis="0 1 0"/>
                        <joint name="b_yaw" type="hinge" axis="0 0 1"/>)"),
                "joint 'b_x': expected a slide joint along world x"},
        BadCase{"no thrust actuator",
                WithActuators(R"(<motor name="b_torque" joint="b_yaw"/>)", ""),
                "actuator 'b_thrust_rate' not found"},
        BadCase{"thrust without integrator",
                WithActuators(R"(<motor name="b_torque" joint="b_yaw"/>)",
                              R"(<general name="b_thrust_rate" site="b_site" dyntype="filter"
                                 gear="1 0 0 0 0 0"/>)"),
                "actuator 'b_thrust_rate': expected a <general dyntype=\"integrator\">"},
        BadCase{"thrust sideways",
                WithActuators(R"(<motor name="b_torque" joint="b_yaw"/>)",
                              R"(<general name="b_thrust_rate" site="b_site" dyntype="integrator"
                                 gear="0 1 0 0 0 0"/>)"),
                "thrust along the heading"},
        BadCase{"torque on a slide",
                WithActuators(R"(<motor name="b_torque" joint="b_x"/>)",
                              R"(<general name="b_thrust_rate" site="b_site" dyntype="integrator"
                                 gear="1 0 0 0 0 0"/>)"),
                "actuator 'b_torque': expected a <motor> on joint 'b_yaw'"},
        BadCase{"no drones field", WithCustom(R"(<text name="formation/drones" data="a b"/>)", ""),
                "missing <custom><text name=\"formation/drones\">"},
        BadCase{"unknown drone body", WithCustom(R"(data="a b")", R"(data="a c")"),
                "body 'c' not found"},
        BadCase{"offsets of the wrong length",
                WithCustom(R"(size="4" data="5 0 -5 0")", R"(size="3" data="5 0 -5")"),
                "'formation/offsets': expected 4 numbers"},
        BadCase{"unknown neighbour", WithCustom("a: b; b: a", "a: b; b: z"),
                "'formation/neighbours': unknown drone 'z'"},
        BadCase{"self-loop", WithCustom("a: b; b: a", "a: b; b: b"), "self-loop"},
        BadCase{"duplicate neighbour", WithCustom("a: b; b: a", "a: b b; b: a"),
                "duplicate neighbour 'b'"},
        BadCase{"no informed drone",
                WithCustom(R"(name="formation/informed" data="a")",
                           R"(name="formation/informed" data=" ")"),
                "'formation/informed': expected at least one informed drone"},
        BadCase{"drone cut off from the informed one", WithCustom("a: b; b: a", "a: b; b:"),
                "drones b cannot be reached from any informed drone"},
        BadCase{"NaN gain",
                WithCustom(R"(<text name="formation/drones")",
                           R"(<numeric name="formation/gains" size="4" data="1 nan 4 4"/>
                              <text name="formation/drones")"),
                "formation/gains", /*mujoco_warns=*/true},
        BadCase{"negative gain",
                WithCustom(R"(<text name="formation/drones")",
                           R"(<numeric name="formation/gains" size="4" data="1 -3 4 4"/>
                              <text name="formation/drones")"),
                "'formation/gains': gain k2 must be a finite number > 0"},
        BadCase{"malformed delay",
                WithCustom(R"(<text name="formation/drones")",
                           R"(<text name="formation/delay" data="sin2:x"/>
                              <text name="formation/drones")"),
                "'formation/delay'"},
        BadCase{"d >= 1",
                WithCustom(R"(<text name="formation/drones")",
                           R"(<numeric name="formation/delay_rate_bound" size="1" data="1"/>
                              <text name="formation/drones")"),
                "'formation/delay_rate_bound': expected 0 <= d < 1"},
        BadCase{"no keyframe", With(&FleetXmlParts::keyframe, ""), "no <keyframe>"},
        // Issue 5 (swappable fleets): the rest of the schema in models/README.md.
        BadCase{"no torque actuator",
                WithActuators("",
                              R"(<general name="b_thrust_rate" site="b_site" dyntype="integrator"
                                 gear="1 0 0 0 0 0"/>)"),
                "actuator 'b_torque' not found"},
        BadCase{"torque is a thrust-like integrator",
                WithActuators("",
                              R"(<general name="b_thrust_rate" site="b_site" dyntype="integrator"
                                 gear="1 0 0 0 0 0"/>
                        <general name="b_torque" joint="b_yaw" dyntype="integrator"/>)"),
                "actuator 'b_torque': expected a <motor> on joint 'b_yaw'"},
        BadCase{"torque with gear 3",
                WithActuators(R"(<motor name="b_torque" joint="b_yaw" gear="3"/>)",
                              R"(<general name="b_thrust_rate" site="b_site" dyntype="integrator"
                                 gear="1 0 0 0 0 0"/>)"),
                "actuator 'b_torque': expected gear=\"1\""},
        BadCase{"thrust with gear 2",
                WithActuators(R"(<motor name="b_torque" joint="b_yaw"/>)",
                              R"(<general name="b_thrust_rate" site="b_site" dyntype="integrator"
                                 gear="2 0 0 0 0 0"/>)"),
                "actuator 'b_thrust_rate': expected gear=\"1 0 0 0 0 0\" and gainprm"},
        BadCase{
            "thrust on a joint, not a site",
            WithActuators(R"(<motor name="b_torque" joint="b_yaw"/>)",
                          R"(<general name="b_thrust_rate" joint="b_x" dyntype="integrator"/>)"),
            "actuator 'b_thrust_rate': expected a <general dyntype=\"integrator\"> on a site"},
        BadCase{
            "thrust site beside the yaw axis",
            FleetXmlParts{.drone_b_joints = FleetXmlParts{}.drone_b_joints +
                                            R"(<site name="b_wing" pos="0 0.4 0"/>)",
                          .drone_b_motor = R"(<motor name="b_torque" joint="b_yaw"/>)",
                          .drone_b_thrust =
                              R"(<general name="b_thrust_rate" site="b_wing" dyntype="integrator"
                                 gear="1 0 0 0 0 0"/>)"},
            "site 'b_wing': expected it on the body's x axis"},
        BadCase{
            "thrust site turned off the heading",
            FleetXmlParts{.drone_b_joints = FleetXmlParts{}.drone_b_joints +
                                            R"(<site name="b_skew" euler="0 0 0.3"/>)",
                          .drone_b_motor = R"(<motor name="b_torque" joint="b_yaw"/>)",
                          .drone_b_thrust =
                              R"(<general name="b_thrust_rate" site="b_skew" dyntype="integrator"
                                 gear="1 0 0 0 0 0"/>)"},
            "site 'b_skew': expected .*the body's x direction"},
        BadCase{"centre of mass off the yaw axis",
                With(&FleetXmlParts::drone_b_joints,
                     FleetXmlParts{}.drone_b_joints +
                         R"(<geom type="sphere" size="0.1" pos="0.5 0 0" mass="1"/>)"),
                "body 'b': expected the yaw hinge and the centre of mass at x = y = 0"},
        BadCase{"damped slide",
                With(&FleetXmlParts::drone_b_joints,
                     R"(<joint name="b_x" type="slide" axis="1 0 0" damping="2"/>
                        <joint name="b_y" type="slide" axis="0 1 0"/>
                        <joint name="b_yaw" type="hinge" axis="0 0 1"/>)"),
                "joint 'b_x': expected no limits, stiffness, damping"},
        BadCase{"limited hinge",
                With(&FleetXmlParts::drone_b_joints,
                     R"(<joint name="b_x" type="slide" axis="1 0 0"/>
                        <joint name="b_y" type="slide" axis="0 1 0"/>
                        <joint name="b_yaw" type="hinge" axis="0 0 1" limited="true"
                               range="-1 1"/>)"),
                "joint 'b_yaw': expected no limits"},
        BadCase{"a fourth joint",
                FleetXmlParts{.drone_b_joints = FleetXmlParts{}.drone_b_joints +
                                                R"(<joint name="b_z" type="slide" axis="0 0 1"/>)",
                              .keyframe = R"(<key name="initial" qpos="0 1 0 0 -1 0 0"
                                                  qvel="20 0 0 21 0 0 0"/>)"},
                "body 'b': expected exactly the joints b_x, b_y, b_yaw"},
        BadCase{"no neighbours field",
                WithCustom(R"(<text name="formation/neighbours" data="a: b; b: a"/>)", ""),
                "missing <custom><text name=\"formation/neighbours\">"},
        BadCase{"no informed field",
                WithCustom(R"(<text name="formation/informed" data="a"/>)", ""),
                "missing <custom><text name=\"formation/informed\">"},
        BadCase{"no offsets field",
                WithCustom(R"(<numeric name="formation/offsets" size="4" data="5 0 -5 0"/>)", ""),
                "missing <custom><numeric name=\"formation/offsets\">"},
        BadCase{"offsets too long",
                WithCustom(R"(size="4" data="5 0 -5 0")", R"(size="6" data="5 0 -5 0 1 1")"),
                "'formation/offsets': expected 4 numbers"},
        BadCase{"unknown informed drone",
                WithCustom(R"(name="formation/informed" data="a")",
                           R"(name="formation/informed" data="q")"),
                "'formation/informed': unknown drone 'q'"},
        BadCase{"informed drone listed twice",
                WithCustom(R"(name="formation/informed" data="a")",
                           R"(name="formation/informed" data="a a")"),
                "'formation/informed': drone 'a' listed twice"},
        BadCase{"unknown drone before the colon", WithCustom("a: b; b: a", "a: b; z: a"),
                "'formation/neighbours': unknown drone ' ?z' before ':'"},
        BadCase{"neighbour entry without a colon", WithCustom("a: b; b: a", "a: b; b a"),
                "'formation/neighbours': expected 'drone: neighbour"},
        BadCase{"infinite gain",
                WithCustom(R"(<text name="formation/drones")",
                           R"(<numeric name="formation/gains" size="4" data="1 3 inf 4"/>
                              <text name="formation/drones")"),
                "'formation/gains'"},
        BadCase{"three gains",
                WithCustom(R"(<text name="formation/drones")",
                           R"(<numeric name="formation/gains" size="3" data="1 3 4"/>
                              <text name="formation/drones")"),
                "'formation/gains': expected four gains"},
        BadCase{"negative delay bound",
                WithCustom(R"(<text name="formation/drones")",
                           R"(<text name="formation/delay" data="const:-0.1"/>
                              <text name="formation/drones")"),
                "'formation/delay': the delay must be >= 0"},
        BadCase{"infinite delay bound",
                WithCustom(R"(<text name="formation/drones")",
                           R"(<text name="formation/delay" data="sin2:inf"/>
                              <text name="formation/drones")"),
                "'formation/delay'.*expected a finite number"},
        BadCase{"negative d",
                WithCustom(R"(<text name="formation/drones")",
                           R"(<numeric name="formation/delay_rate_bound" size="1" data="-0.1"/>
                              <text name="formation/drones")"),
                "'formation/delay_rate_bound': expected 0 <= d < 1"},
        BadCase{"only the empty key that <size nkey> reserves",
                FleetXmlParts{.keyframe = "", .size = R"(<size nkey="1"/>)"},
                "no <keyframe>.*the first key is empty"},
        // Issue 12: the network fields.
        BadCase{"loss probability above 1",
                WithCustom(R"(<text name="formation/drones")",
                           R"(<numeric name="formation/broadcast_rate" data="20"/>
                              <text name="formation/loss" data="bernoulli:1.5"/>
                              <text name="formation/drones")"),
                "'formation/loss'.*P must be in \\[0, 1\\]"},
        BadCase{"negative broadcast rate",
                WithCustom(R"(<text name="formation/drones")",
                           R"(<numeric name="formation/broadcast_rate" data="-20"/>
                              <text name="formation/drones")"),
                "'formation/broadcast_rate': expected a rate >= 0 Hz"},
        BadCase{"broadcast period not a whole number of steps",
                WithCustom(R"(<text name="formation/drones")",
                           R"(<numeric name="formation/broadcast_rate" data="300"/>
                              <text name="formation/drones")"),
                "'formation/broadcast_rate': expected a rate whose period is a whole number"},
        BadCase{"loss without packets",
                WithCustom(R"(<text name="formation/drones")",
                           R"(<text name="formation/loss" data="bernoulli:0.1"/>
                              <text name="formation/drones")"),
                "'formation/loss': needs formation/broadcast_rate > 0"},
        BadCase{"negative jitter bound",
                WithCustom(R"(<text name="formation/drones")",
                           R"(<numeric name="formation/broadcast_rate" data="20"/>
                              <text name="formation/jitter" data="uniform:-0.01:0.02"/>
                              <text name="formation/drones")"),
                "'formation/jitter'.*LO must be >= 0"},
        BadCase{"unknown self terms",
                WithCustom(R"(<text name="formation/drones")",
                           R"(<numeric name="formation/broadcast_rate" data="20"/>
                              <text name="formation/self_terms" data="mine"/>
                              <text name="formation/drones")"),
                "'formation/self_terms': expected 'delayed' or 'local'"},
        BadCase{"per-link laws without packets",
                WithCustom(R"(<text name="formation/drones")",
                           R"(<text name="formation/links" data="b->a loss=none"/>
                              <text name="formation/drones")"),
                "'formation/links': needs formation/broadcast_rate > 0"},
        BadCase{"a link that is not in the graph",
                WithCustom(R"(<text name="formation/drones")",
                           R"(<numeric name="formation/broadcast_rate" data="20"/>
                              <text name="formation/links" data="a->a loss=none"/>
                              <text name="formation/drones")"),
                "'formation/links'.*entry 'a->a loss=none': a does not hear a"},
        BadCase{"a per-link law that does not parse",
                WithCustom(R"(<text name="formation/drones")",
                           R"(<numeric name="formation/broadcast_rate" data="20"/>
                              <text name="formation/links" data="b->a latency=const:-1"/>
                              <text name="formation/drones")"),
                "'formation/links' link b->a latency"},
        BadCase{"fractional network seed",
                WithCustom(R"(<text name="formation/drones")",
                           R"(<numeric name="formation/broadcast_rate" data="20"/>
                              <numeric name="formation/network_seed" data="1.5"/>
                              <text name="formation/drones")"),
                "'formation/network_seed': expected a whole number"},
        BadCase{"zero target speed",
                WithCustom(R"(name="formation/target_speed" size="1" data="20")",
                           R"(name="formation/target_speed" size="1" data="0")"),
                "'formation/target_speed': expected a speed > 0"}),
    [](const auto& info) {
      std::string name = info.param.label;
      for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
      return name;
    });

TEST(ModelTest, KeyframeOfTheWrongSizeIsMujocosError) {
  FleetXmlParts parts;
  parts.keyframe = R"(<key name="initial" qpos="0 1 0"/>)";
  try {
    Load(parts);
    FAIL();
  } catch (const InputError& error) {
    EXPECT_TRUE(std::regex_search(error.what(), std::regex("MuJoCo could not compile.*key")))
        << error.what();
  }
}

// MuJoCo 2.2 overflows a stack buffer on a <numeric> of more than 500 numbers: the loader refuses
// such a field, naming it, before MuJoCo reads it (without the check this test crashes).
TEST(ModelTest, ANumericBeyondMujocosLimitIsRefusedBeforeMujocoReadsIt) {
  std::string many;
  for (int i = 0; i < 700; ++i) many += "1 ";
  for (const std::string& field : {std::string(R"(<numeric name="big" size="600"/>)"),
                                   R"(<numeric data=")" + many + R"(" name="big"/>)"}) {
    FleetXmlParts parts;
    parts.custom += field;
    try {
      Load(parts);
      FAIL() << "accepted " << field.substr(0, 60);
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find("numeric name=\"big\""), std::string::npos)
          << error.what();
      EXPECT_NE(std::string(error.what()).find("at most 500"), std::string::npos) << error.what();
    }
  }
}

// Twin: a field of exactly 500 numbers passes the check (and MuJoCo takes it).
TEST(ModelTest, ANumericOfFiveHundredNumbersLoads) {
  FleetXmlParts parts;
  parts.custom += R"(<numeric name="big" size="500"/>)";
  EXPECT_EQ(Load(parts).size(), 2);
}

// A fleet too large for a <key> reserves one and gives each drone's part in a custom field.
TEST(ModelTest, InitialStateFieldsFillTheReservedKey) {
  FleetXmlParts parts;
  parts.keyframe = "<key/>";
  parts.custom += R"(<numeric name="formation/initial/a" size="7" data="3 1 0.5 20 1 0.1 2"/>
      <numeric name="formation/initial/b" size="7" data="4 -1 0 21 0 0 0"/>)";
  const Fleet fleet = Load(parts);
  const mjModel* m = fleet.model.get();
  ASSERT_EQ(fleet.keyframe, 0);
  const Drone& a = fleet.drones[0];
  EXPECT_EQ(m->key_qpos[a.qpos_x], 3);
  EXPECT_EQ(m->key_qpos[a.qpos_y], 1);
  EXPECT_EQ(m->key_qpos[a.qpos_yaw], 0.5);
  EXPECT_EQ(m->key_qvel[a.dof_x], 20);
  EXPECT_EQ(m->key_qvel[a.dof_y], 1);
  EXPECT_EQ(m->key_qvel[a.dof_yaw], 0.1);
  EXPECT_EQ(m->key_act[a.thrust_act], 2);
  EXPECT_EQ(m->key_qpos[fleet.drones[1].qpos_x], 4);
  EXPECT_EQ(m->key_qvel[fleet.drones[1].dof_x], 21);
}

// Issue 12: per-link laws, each link named FROM->TO; the others keep the fleet's.
TEST(ModelTest, PerLinkLawsOverrideTheirLinksOnly) {
  FleetXmlParts parts;
  parts.custom += R"(<numeric name="formation/broadcast_rate" data="20"/>
      <text name="formation/loss" data="bernoulli:0.1:1"/>
      <text name="formation/links" data="b->a latency=const:0.2 loss=none; a->b jitter=uniform:0:0.05"/>)";
  const Fleet fleet = Load(parts);
  const NetworkSpec& network = fleet.network;
  ASSERT_EQ(network.links.size(), 2u);
  const LinkOverride* ba = network.Override(1, 0);
  ASSERT_NE(ba, nullptr);
  EXPECT_EQ(ba->latency->spec(), "const:0.2");
  EXPECT_DOUBLE_EQ(ba->latency->peak(), 0.2);
  EXPECT_EQ(ba->loss->kind, LossSpec::Kind::kNone);
  EXPECT_FALSE(ba->jitter.has_value());
  // b -> a: 0.2 + 1 / 20; a -> b: the fleet's latency (peak 0.15 here) + 0.05 + (1 + 1) / 20.
  EXPECT_DOUBLE_EQ(network.WorstLinkAge(1, 0, 0.15), 0.25);
  EXPECT_DOUBLE_EQ(network.WorstLinkAge(0, 1, 0.15), 0.15 + 0.05 + 0.1);
  EXPECT_EQ(network.Override(0, 0), nullptr);
  // Resolved per law: b -> a its own latency and loss with the fleet's jitter, a -> b the reverse.
  const LinkLaws b_to_a = network.Laws(1, 0), a_to_b = network.Laws(0, 1);
  EXPECT_EQ(b_to_a.latency, &*ba->latency);
  EXPECT_EQ(b_to_a.loss->kind, LossSpec::Kind::kNone);
  EXPECT_EQ(b_to_a.jitter, &network.jitter);
  EXPECT_EQ(a_to_b.latency, nullptr);
  EXPECT_EQ(a_to_b.loss, &network.loss);
  EXPECT_DOUBLE_EQ(a_to_b.LatencyMax(0.15), 0.15 + 0.05);
}

// Twins: the fields without a reserved key, with a named key as well, or missing for one drone.
TEST(ModelTest, InitialStateFieldsNeedAReservedKeyAndEveryDrone) {
  const std::string both = R"(<numeric name="formation/initial/a" size="7" data="3 1 0 20 0 0 0"/>
      <numeric name="formation/initial/b" size="7" data="4 -1 0 21 0 0 0"/>)";
  const std::string only_a =
      R"(<numeric name="formation/initial/a" size="7" data="3 1 0 20 0 0 0"/>)";
  const std::vector<std::tuple<std::string, std::string, std::string>> cases = {
      {"", both, "formation/initial/a': expected <size nkey"},
      {R"(<key name="initial" qpos="0 1 0 0 -1 0"/>)", both, "also has a <key name=\"initial\">"},
      {"<key/>", only_a, "formation/initial/b"},
  };
  for (const auto& [keyframe, fields, message] : cases) {
    FleetXmlParts parts;
    parts.keyframe = keyframe;
    parts.custom += fields;
    try {
      Load(parts);
      FAIL() << message;
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find(message), std::string::npos) << error.what();
    }
  }
}

TEST(ModelTest, MissingFileIsNamed) {
  EXPECT_THROW(
      {
        try {
          LoadFleet("/no/such/fleet.xml");
        } catch (const InputError& e) {
          EXPECT_NE(std::string(e.what()).find("/no/such/fleet.xml"), std::string::npos);
          throw;
        }
      },
      InputError);
}

TEST(ModelTest, MujocoMessageCarriesTheLine) {
  try {
    CompileMjcfString(
        "<mujoco>\n<worldbody>\n<geom type='sphere' size='x'/>\n</worldbody>\n</mujoco>",
        "broken.xml");
    FAIL();
  } catch (const InputError& error) {
    EXPECT_TRUE(std::regex_search(error.what(), std::regex("broken.xml[\\s\\S]*line")))
        << error.what();
  }
}

}  // namespace
}  // namespace formation
