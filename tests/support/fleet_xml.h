// A tiny two-drone fleet as inline MJCF, with hooks to break one part of it at a time.
#ifndef FORMATION_TESTS_SUPPORT_FLEET_XML_H_
#define FORMATION_TESTS_SUPPORT_FLEET_XML_H_

#include <string>

namespace formation::testing {

struct FleetXmlParts {
  std::string custom =
      R"(<text name="formation/drones" data="a b"/>
      <text name="formation/neighbours" data="a: b; b: a"/>
      <text name="formation/informed" data="a"/>
      <numeric name="formation/offsets" size="4" data="5 0 -5 0"/>
      <numeric name="formation/target_speed" size="1" data="20"/>
      <numeric name="formation/target_heading" size="1" data="0"/>)";
  std::string drone_b_joints = R"(<joint name="b_x" type="slide" axis="1 0 0"/>
      <joint name="b_y" type="slide" axis="0 1 0"/>
      <joint name="b_yaw" type="hinge" axis="0 0 1"/>)";
  // MuJoCo 2.2 wants stateless actuators (motors) before stateful ones (integrators), so drone
  // b's come in two parts, each placed after drone a's of the same kind.
  std::string drone_b_motor = R"(<motor name="b_torque" joint="b_yaw"/>)";
  std::string drone_b_thrust =
      R"(<general name="b_thrust_rate" site="b_site" dyntype="integrator" gear="1 0 0 0 0 0"/>)";
  std::string keyframe = R"(<key name="initial" qpos="0 1 0 0 -1 0" qvel="20 0 0 21 0 0"/>)";
  std::string size = "";  // a <size .../> element, e.g. the fuzzer's small buffers
};

inline std::string FleetXml(const FleetXmlParts& p = {}) {
  return R"(<mujoco model="pair">
  <option timestep="0.001" gravity="0 0 0"><flag contact="disable"/></option>
  )" + p.size +
         R"(
  <custom>)" +
         p.custom + R"(</custom>
  <worldbody>
    <body name="a" pos="0 0 1">
      <joint name="a_x" type="slide" axis="1 0 0"/>
      <joint name="a_y" type="slide" axis="0 1 0"/>
      <joint name="a_yaw" type="hinge" axis="0 0 1"/>
      <geom type="box" size="0.3 0.3 0.05" mass="1.5"/>
      <site name="a_site"/>
    </body>
    <body name="b" pos="0 0 1">
      )" +
         p.drone_b_joints + R"(
      <geom type="box" size="0.3 0.3 0.05" mass="2.5"/>
      <site name="b_site"/>
    </body>
  </worldbody>
  <actuator>
    <motor name="a_torque" joint="a_yaw"/>
    )" + p.drone_b_motor +
         R"(
    <general name="a_thrust_rate" site="a_site" dyntype="integrator" gear="1 0 0 0 0 0"/>
    )" + p.drone_b_thrust +
         R"(
  </actuator>
  <keyframe>)" +
         p.keyframe + R"(</keyframe>
</mujoco>)";
}

}  // namespace formation::testing

#endif  // FORMATION_TESTS_SUPPORT_FLEET_XML_H_
