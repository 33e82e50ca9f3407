<!-- 20 drones in a polygon (60 m), topology ring with 5 chords, flown at 50 m/s, heading 45
    degrees. Made by formation generate (seed 20); the formation/* custom fields are documented in
    models/README.md. The exact command that wrote this file is the custom text generator/command
    below (an XML comment cannot hold its double dashes). -->
<mujoco model="ring20">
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
    <material name="d7" rgba="0.34 0.15 0.90 1" specular="0.3"/>
    <material name="d8" rgba="0.18 0.90 0.15 1" specular="0.3"/>
    <material name="d9" rgba="0.90 0.15 0.40 1" specular="0.3"/>
    <material name="d10" rgba="0.15 0.62 0.90 1" specular="0.3"/>
    <material name="d11" rgba="0.84 0.90 0.15 1" specular="0.3"/>
    <material name="d12" rgba="0.74 0.15 0.90 1" specular="0.3"/>
    <material name="d13" rgba="0.15 0.90 0.52 1" specular="0.3"/>
    <material name="d14" rgba="0.90 0.30 0.15 1" specular="0.3"/>
    <material name="d15" rgba="0.15 0.21 0.90 1" specular="0.3"/>
    <material name="d16" rgba="0.43 0.90 0.15 1" specular="0.3"/>
    <material name="d17" rgba="0.90 0.15 0.65 1" specular="0.3"/>
    <material name="d18" rgba="0.15 0.87 0.90 1" specular="0.3"/>
    <material name="d19" rgba="0.90 0.71 0.15 1" specular="0.3"/>
    <material name="d20" rgba="0.49 0.15 0.90 1" specular="0.3"/>
  </asset>

  <!-- The standard drone's classes and materials (models/README.md). -->
  <include file="drone.xml"/>

  <custom>
    <text name="formation/drones" data="d1 d2 d3 d4 d5 d6 d7 d8 d9 d10 d11 d12 d13 d14 d15 d16 d17 d18 d19 d20"/>
    <!-- N_i: whom each drone hears. -->
    <text name="formation/neighbours" data="d1: d20 d11; d2: d1; d3: d2; d4: d3; d5: d4 d15; d6: d5; d7: d6; d8: d7; d9: d8 d19; d10: d9; d11: d10; d12: d11; d13: d12 d3; d14: d13; d15: d14; d16: d15; d17: d16 d7; d18: d17; d19: d18; d20: d19"/>
    <text name="formation/informed" data="d1 d6 d11 d16"/>
    <numeric name="formation/offsets" size="40" data="0 60  -18.5410197 57.063391  -35.2671151 48.5410197  -48.5410197 35.2671151  -57.063391 18.5410197  -60 0  -57.063391 -18.5410197  -48.5410197 -35.2671151  -35.2671151 -48.5410197  -18.5410197 -57.063391  0 -60  18.5410197 -57.063391  35.2671151 -48.5410197  48.5410197 -35.2671151  57.063391 -18.5410197  60 0  57.063391 18.5410197  48.5410197 35.2671151  35.2671151 48.5410197  18.5410197 57.063391"/>
    <numeric name="formation/target_speed" size="1" data="50"/>
    <numeric name="formation/target_heading" size="1" data="45"/>
    <numeric name="formation/gains" size="4" data="2.5 10 5.9 10"/>
    <text name="formation/delay" data="sin2:0.05"/>
    <numeric name="formation/delay_rate_bound" size="1" data="0.2"/>
    <numeric name="formation/sideslip_damping" size="1" data="400"/>
    <!-- The barrier filter that keeps the drones apart (flight/safety.h). -->
    <text name="formation/safety_filter" data="on"/>
    <!-- The command that wrote this file. -->
    <text name="generator/command" data="build/formation generate --n 20 --shape polygon --radius 60 --topology ring --chords 5 --informed 1,6,11,16 --seed 20 --start 0,600 --spread 50 --assign index --target-speed 50 --target-heading 45 --gains 2.5,10,5.9,10 --delay sin2:0.05 --delay-rate-bound 0.2 --safety-filter on --name ring20 --out models/ring20.xml"/>
  </custom>

  <worldbody>
    <light name="sun" directional="true" pos="0 0 100" dir="-0.3 -0.2 -1" castshadow="true"/>
    <geom name="ground" type="plane" pos="1054 1658 0" size="3000 3000 1" material="ground"
          contype="0" conaffinity="0"/>
    <!-- Drones fly at 10 m; the slide joints carry x, y from the keyframe. -->
    <body name="d1" pos="0 0 10" childclass="drone">
      <joint name="d1_x" class="slide_x"/>
      <joint name="d1_y" class="slide_y"/>
      <joint name="d1_yaw" class="yaw"/>
      <geom class="hull" material="d1"/>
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
      <geom class="hull" material="d2"/>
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
      <geom class="hull" material="d3"/>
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
      <geom class="hull" material="d4"/>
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
      <geom class="hull" material="d5"/>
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
      <geom class="hull" material="d6"/>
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
    <body name="d7" pos="0 0 10" childclass="drone">
      <joint name="d7_x" class="slide_x"/>
      <joint name="d7_y" class="slide_y"/>
      <joint name="d7_yaw" class="yaw"/>
      <geom class="hull" material="d7"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d7"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d7"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d7"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d7"/>
      <site name="d7_thrust" class="thrust"/>
    </body>
    <body name="d8" pos="0 0 10" childclass="drone">
      <joint name="d8_x" class="slide_x"/>
      <joint name="d8_y" class="slide_y"/>
      <joint name="d8_yaw" class="yaw"/>
      <geom class="hull" material="d8"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d8"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d8"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d8"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d8"/>
      <site name="d8_thrust" class="thrust"/>
    </body>
    <body name="d9" pos="0 0 10" childclass="drone">
      <joint name="d9_x" class="slide_x"/>
      <joint name="d9_y" class="slide_y"/>
      <joint name="d9_yaw" class="yaw"/>
      <geom class="hull" material="d9"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d9"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d9"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d9"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d9"/>
      <site name="d9_thrust" class="thrust"/>
    </body>
    <body name="d10" pos="0 0 10" childclass="drone">
      <joint name="d10_x" class="slide_x"/>
      <joint name="d10_y" class="slide_y"/>
      <joint name="d10_yaw" class="yaw"/>
      <geom class="hull" material="d10"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d10"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d10"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d10"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d10"/>
      <site name="d10_thrust" class="thrust"/>
    </body>
    <body name="d11" pos="0 0 10" childclass="drone">
      <joint name="d11_x" class="slide_x"/>
      <joint name="d11_y" class="slide_y"/>
      <joint name="d11_yaw" class="yaw"/>
      <geom class="hull" material="d11"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d11"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d11"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d11"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d11"/>
      <site name="d11_thrust" class="thrust"/>
    </body>
    <body name="d12" pos="0 0 10" childclass="drone">
      <joint name="d12_x" class="slide_x"/>
      <joint name="d12_y" class="slide_y"/>
      <joint name="d12_yaw" class="yaw"/>
      <geom class="hull" material="d12"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d12"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d12"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d12"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d12"/>
      <site name="d12_thrust" class="thrust"/>
    </body>
    <body name="d13" pos="0 0 10" childclass="drone">
      <joint name="d13_x" class="slide_x"/>
      <joint name="d13_y" class="slide_y"/>
      <joint name="d13_yaw" class="yaw"/>
      <geom class="hull" material="d13"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d13"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d13"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d13"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d13"/>
      <site name="d13_thrust" class="thrust"/>
    </body>
    <body name="d14" pos="0 0 10" childclass="drone">
      <joint name="d14_x" class="slide_x"/>
      <joint name="d14_y" class="slide_y"/>
      <joint name="d14_yaw" class="yaw"/>
      <geom class="hull" material="d14"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d14"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d14"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d14"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d14"/>
      <site name="d14_thrust" class="thrust"/>
    </body>
    <body name="d15" pos="0 0 10" childclass="drone">
      <joint name="d15_x" class="slide_x"/>
      <joint name="d15_y" class="slide_y"/>
      <joint name="d15_yaw" class="yaw"/>
      <geom class="hull" material="d15"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d15"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d15"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d15"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d15"/>
      <site name="d15_thrust" class="thrust"/>
    </body>
    <body name="d16" pos="0 0 10" childclass="drone">
      <joint name="d16_x" class="slide_x"/>
      <joint name="d16_y" class="slide_y"/>
      <joint name="d16_yaw" class="yaw"/>
      <geom class="hull" material="d16"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d16"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d16"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d16"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d16"/>
      <site name="d16_thrust" class="thrust"/>
    </body>
    <body name="d17" pos="0 0 10" childclass="drone">
      <joint name="d17_x" class="slide_x"/>
      <joint name="d17_y" class="slide_y"/>
      <joint name="d17_yaw" class="yaw"/>
      <geom class="hull" material="d17"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d17"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d17"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d17"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d17"/>
      <site name="d17_thrust" class="thrust"/>
    </body>
    <body name="d18" pos="0 0 10" childclass="drone">
      <joint name="d18_x" class="slide_x"/>
      <joint name="d18_y" class="slide_y"/>
      <joint name="d18_yaw" class="yaw"/>
      <geom class="hull" material="d18"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d18"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d18"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d18"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d18"/>
      <site name="d18_thrust" class="thrust"/>
    </body>
    <body name="d19" pos="0 0 10" childclass="drone">
      <joint name="d19_x" class="slide_x"/>
      <joint name="d19_y" class="slide_y"/>
      <joint name="d19_yaw" class="yaw"/>
      <geom class="hull" material="d19"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d19"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d19"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d19"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d19"/>
      <site name="d19_thrust" class="thrust"/>
    </body>
    <body name="d20" pos="0 0 10" childclass="drone">
      <joint name="d20_x" class="slide_x"/>
      <joint name="d20_y" class="slide_y"/>
      <joint name="d20_yaw" class="yaw"/>
      <geom class="hull" material="d20"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d20"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d20"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d20"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d20"/>
      <site name="d20_thrust" class="thrust"/>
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
    <motor name="d7_torque" class="torque" joint="d7_yaw"/>
    <motor name="d8_torque" class="torque" joint="d8_yaw"/>
    <motor name="d9_torque" class="torque" joint="d9_yaw"/>
    <motor name="d10_torque" class="torque" joint="d10_yaw"/>
    <motor name="d11_torque" class="torque" joint="d11_yaw"/>
    <motor name="d12_torque" class="torque" joint="d12_yaw"/>
    <motor name="d13_torque" class="torque" joint="d13_yaw"/>
    <motor name="d14_torque" class="torque" joint="d14_yaw"/>
    <motor name="d15_torque" class="torque" joint="d15_yaw"/>
    <motor name="d16_torque" class="torque" joint="d16_yaw"/>
    <motor name="d17_torque" class="torque" joint="d17_yaw"/>
    <motor name="d18_torque" class="torque" joint="d18_yaw"/>
    <motor name="d19_torque" class="torque" joint="d19_yaw"/>
    <motor name="d20_torque" class="torque" joint="d20_yaw"/>
    <general name="d1_thrust_rate" class="thrust_rate" site="d1_thrust"/>
    <general name="d2_thrust_rate" class="thrust_rate" site="d2_thrust"/>
    <general name="d3_thrust_rate" class="thrust_rate" site="d3_thrust"/>
    <general name="d4_thrust_rate" class="thrust_rate" site="d4_thrust"/>
    <general name="d5_thrust_rate" class="thrust_rate" site="d5_thrust"/>
    <general name="d6_thrust_rate" class="thrust_rate" site="d6_thrust"/>
    <general name="d7_thrust_rate" class="thrust_rate" site="d7_thrust"/>
    <general name="d8_thrust_rate" class="thrust_rate" site="d8_thrust"/>
    <general name="d9_thrust_rate" class="thrust_rate" site="d9_thrust"/>
    <general name="d10_thrust_rate" class="thrust_rate" site="d10_thrust"/>
    <general name="d11_thrust_rate" class="thrust_rate" site="d11_thrust"/>
    <general name="d12_thrust_rate" class="thrust_rate" site="d12_thrust"/>
    <general name="d13_thrust_rate" class="thrust_rate" site="d13_thrust"/>
    <general name="d14_thrust_rate" class="thrust_rate" site="d14_thrust"/>
    <general name="d15_thrust_rate" class="thrust_rate" site="d15_thrust"/>
    <general name="d16_thrust_rate" class="thrust_rate" site="d16_thrust"/>
    <general name="d17_thrust_rate" class="thrust_rate" site="d17_thrust"/>
    <general name="d18_thrust_rate" class="thrust_rate" site="d18_thrust"/>
    <general name="d19_thrust_rate" class="thrust_rate" site="d19_thrust"/>
    <general name="d20_thrust_rate" class="thrust_rate" site="d20_thrust"/>
  </actuator>

  <keyframe>
    <!-- Positions [m], speed along heading [m/s], heading; F = omega = 0. -->
    <key name="initial"
         qpos="-28.85 551.94 0.584510766 -39.75 567.21 0.527962099 -42 584.93 1.05348074 -13.16 602.87 0.935147413 -47.02 594.05 1.08035881 -45.3 571.02 0.469493569 45.63 603.2 0.183259571 24.69 596.11 0.433539786 -11.26 578.02 0.638790506 10.19 646.82 0.682772803 4.23 579.87 1.10217542 -25.84 649.29 0.65275314 -41.5 635.58 0.304734487 2.71 630.48 0.840899634 38.15 577.71 0.351683844 29.82 604.29 0.788365223 42.88 629.66 1.28944925 25.58 551.69 0.634427183 -38.8 607.42 0.879122344 -19.38 585.29 0.908792942"
         qvel="67.802748 44.8606438 0 82.6517811 48.2010941 0 38.6242588 67.8806057 0 54.3532177 73.6690588 0 44.2374359 82.8493553 0 78.8794915 40.01785 0 91.2460554 16.9114568 0 73.9236812 34.2201834 0 77.2872383 57.3985687 0 62.8186484 51.0877511 0 44.4068471 87.7203188 0 75.8348197 57.9800977 0 93.7137542 29.4759204 0 58.2910134 65.1491685 0 73.789208 27.0760555 0 67.46199 67.8635101 0 21.8177379 75.4904147 0 69.8613802 51.4122083 0 51.8362281 62.5924784 0 59.0786516 75.8079483 0"
         act="0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
