<!-- Six drones of different builds (1.0 to 2.5 kg, different yaw inertias) flown into a regular
    hexagon (circumradius 25 m) at 50 m/s, heading 45 degrees, on a directed graph with one
    informed drone (d1) and a time-varying random delay. Laid out with the generator's FleetXml()
    (src/fleet_generator.h): every drone is the standard drone of drone.xml, with its own mass
    and size on the hull geom. The formation/* custom fields are documented in models/README.md. -->
<mujoco model="hexagon6">
  <compiler angle="radian" autolimits="true"/>
  <!-- Planar flight at a fixed altitude: no gravity, no contacts. -->
  <option timestep="0.001" gravity="0 0 0" integrator="Euler">
    <flag contact="disable"/>
  </option>

  <visual>
    <global offwidth="1920" offheight="1080" fovy="45"/>
    <quality shadowsize="2048"/>
    <map znear="0.5" zfar="5000" haze="0.2"/>
    <headlight ambient="0.4 0.4 0.4" diffuse="0.6 0.6 0.6"/>
    <rgba haze="0.75 0.82 0.9 1"/>
  </visual>

  <asset>
    <texture name="grid" type="2d" builtin="checker" width="512" height="512"
             rgb1="0.52 0.58 0.52" rgb2="0.44 0.50 0.44" mark="edge" markrgb="0.35 0.4 0.35"/>
    <material name="ground" texture="grid" texrepeat="250 250" reflectance="0"/>
    <texture name="sky" type="skybox" builtin="gradient" width="256" height="256"
             rgb1="0.75 0.85 0.95" rgb2="0.35 0.5 0.75"/>
    <material name="d1" rgba="0.90 0.20 0.20 1" specular="0.3"/>
    <material name="d2" rgba="0.95 0.60 0.10 1" specular="0.3"/>
    <material name="d3" rgba="0.20 0.75 0.25 1" specular="0.3"/>
    <material name="d4" rgba="0.20 0.45 0.95 1" specular="0.3"/>
    <material name="d5" rgba="0.70 0.30 0.85 1" specular="0.3"/>
    <material name="d6" rgba="0.90 0.56 0.15 1" specular="0.3"/>
  </asset>

  <!-- The standard drone's classes and materials (models/README.md). -->
  <include file="drone.xml"/>

  <custom>
    <text name="formation/drones" data="d1 d2 d3 d4 d5 d6"/>
    <!-- N_i: whom each drone hears. -->
    <text name="formation/neighbours" data="d1: d4; d2: d1; d3: d2 d1; d4: d3; d5: d4 d2; d6: d5 d3"/>
    <text name="formation/informed" data="d1"/>
    <numeric name="formation/offsets" size="12" data="0 25  -21.6506351 12.5  -21.6506351 -12.5  0 -25  21.6506351 -12.5  21.6506351 12.5"/>
    <numeric name="formation/target_speed" size="1" data="50"/>
    <numeric name="formation/target_heading" size="1" data="45"/>
    <numeric name="formation/gains" size="4" data="1 2.5 3 3"/>
    <text name="formation/delay" data="random:0.2:0.4:6"/>
    <numeric name="formation/delay_rate_bound" size="1" data="0.5"/>
    <numeric name="formation/sideslip_damping" size="1" data="400"/>
    <!-- Two drones of this table pass 2.1 m apart unfiltered: the barrier filter keeps them apart
         (flight/safety.h; docs/safety.md). -->
    <text name="formation/safety_filter" data="on"/>
  </custom>

  <worldbody>
    <light name="sun" directional="true" pos="0 0 100" dir="-0.3 -0.2 -1" castshadow="true"/>
    <geom name="ground" type="plane" pos="1065 1685 0" size="3000 3000 1" material="ground"
          contype="0" conaffinity="0"/>
    <!-- Drones fly at 10 m; the slide joints carry x, y from the keyframe. -->
    <body name="d1" pos="0 0 10" childclass="drone">
      <joint name="d1_x" class="slide_x"/>
      <joint name="d1_y" class="slide_y"/>
      <joint name="d1_yaw" class="yaw"/>
      <geom class="hull" material="d1" mass="0.6" size="0.35 0.35 0.15"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d1"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d1"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d1"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d1"/>
      <site name="d1_thrust" class="thrust"/>
    </body>
    <body name="d2" pos="0 0 10" childclass="drone">
      <joint name="d2_x" class="slide_x"/>
      <joint name="d2_y" class="slide_y"/>
      <joint name="d2_yaw" class="yaw"/>
      <geom class="hull" material="d2" mass="0.9" size="0.6 0.6 0.15"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d2"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d2"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d2"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d2"/>
      <site name="d2_thrust" class="thrust"/>
    </body>
    <body name="d3" pos="0 0 10" childclass="drone">
      <joint name="d3_x" class="slide_x"/>
      <joint name="d3_y" class="slide_y"/>
      <joint name="d3_yaw" class="yaw"/>
      <geom class="hull" material="d3" mass="1.2" size="0.4 0.4 0.15"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d3"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d3"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d3"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d3"/>
      <site name="d3_thrust" class="thrust"/>
    </body>
    <body name="d4" pos="0 0 10" childclass="drone">
      <joint name="d4_x" class="slide_x"/>
      <joint name="d4_y" class="slide_y"/>
      <joint name="d4_yaw" class="yaw"/>
      <geom class="hull" material="d4" mass="1.5" size="0.55 0.55 0.15"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d4"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d4"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d4"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d4"/>
      <site name="d4_thrust" class="thrust"/>
    </body>
    <body name="d5" pos="0 0 10" childclass="drone">
      <joint name="d5_x" class="slide_x"/>
      <joint name="d5_y" class="slide_y"/>
      <joint name="d5_yaw" class="yaw"/>
      <geom class="hull" material="d5" mass="1.8"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d5"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d5"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d5"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d5"/>
      <site name="d5_thrust" class="thrust"/>
    </body>
    <body name="d6" pos="0 0 10" childclass="drone">
      <joint name="d6_x" class="slide_x"/>
      <joint name="d6_y" class="slide_y"/>
      <joint name="d6_yaw" class="yaw"/>
      <geom class="hull" material="d6" mass="2.1" size="0.5 0.5 0.15"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d6"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d6"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d6"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d6"/>
      <site name="d6_thrust" class="thrust"/>
    </body>
  </worldbody>

  <actuator>
    <!-- MuJoCo wants stateless actuators (torques) before stateful ones (thrust rates). -->
    <motor name="d1_torque" class="torque" joint="d1_yaw"/>
    <motor name="d2_torque" class="torque" joint="d2_yaw"/>
    <motor name="d3_torque" class="torque" joint="d3_yaw"/>
    <motor name="d4_torque" class="torque" joint="d4_yaw"/>
    <motor name="d5_torque" class="torque" joint="d5_yaw"/>
    <motor name="d6_torque" class="torque" joint="d6_yaw"/>
    <general name="d1_thrust_rate" class="thrust_rate" site="d1_thrust"/>
    <general name="d2_thrust_rate" class="thrust_rate" site="d2_thrust"/>
    <general name="d3_thrust_rate" class="thrust_rate" site="d3_thrust"/>
    <general name="d4_thrust_rate" class="thrust_rate" site="d4_thrust"/>
    <general name="d5_thrust_rate" class="thrust_rate" site="d5_thrust"/>
    <general name="d6_thrust_rate" class="thrust_rate" site="d6_thrust"/>
  </actuator>

  <keyframe>
    <!-- Positions [m], speed along heading [m/s], heading; F = omega = 0. -->
    <key name="initial"
         qpos="4 560 0.34906585 9 610 1.13446401 0 655 0.698131701 12 700 0.20943951 6 590 0.959931089 -3 630 1.25663706"
         qvel="75.1754097 27.3616115 0 40.1487349 86.0992398 0 58.2193777 48.8518583 0 86.0769889 18.2962288 0 56.7840672 81.0960524 0 25.9574275 79.8887474 0"
         act="0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
