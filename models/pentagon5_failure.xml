<!-- pentagon5.xml with a failure: d3's controller stops at 20 s (it coasts, silent), the graph is
     repaired (d3's listeners d2 and d5 inherit its in-neighbour d4) and the four others re-form a
     square (polygon 30: one slot per active drone, assigned by least total squared distance).
     The safety filter keeps them apart from each other and from the coasting d3. The event
     fields are documented in models/README.md and docs/events.md. -->
<mujoco model="pentagon5_failure">
  <compiler angle="radian" autolimits="true"/>
  <!-- Planar flight at a fixed altitude: no gravity, no contacts. -->
  <option timestep="0.001" gravity="0 0 0" integrator="Euler">
    <flag contact="disable"/>
  </option>
  <size nkey="1"/>

  <visual>
    <!-- Offscreen buffer for the demo video: at least the largest --width x --height. -->
    <global offwidth="1920" offheight="1080" fovy="45"/>
    <!-- Coarse tessellation: llvmpipe pays per vertex, and drones are small on screen. -->
    <quality shadowsize="2048" numslices="12" numstacks="6" numquads="1"/>
    <!-- znear/zfar are fractions of the model extent (~2100 m, set by the ground plane):
         1 m to 6.3 km. The video renderer sets its own clipping planes in metres. -->
    <map znear="0.0005" zfar="3" haze="0.2"/>
    <headlight ambient="0.3 0.3 0.3" diffuse="0.35 0.35 0.35" specular="0.1 0.1 0.1"/>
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
  </asset>

  <!-- The standard drone's classes and materials (models/README.md). -->
  <include file="drone.xml"/>

  <custom>
    <text name="formation/drones" data="d1 d2 d3 d4 d5"/>
    <!-- N_i: whom each drone hears. -->
    <text name="formation/neighbours" data="d1: d2; d2: d3 d5; d3: d4; d4: d1; d5: d3"/>
    <text name="formation/informed" data="d2 d5"/>
    <numeric name="formation/offsets" size="10" data="0.000000 30.000000  -28.531695 9.270510  -17.633558 -24.270510  17.633558 -24.270510  28.531695 9.270510"/>
    <numeric name="formation/target_speed" size="1" data="50"/>
    <numeric name="formation/target_heading" size="1" data="45"/>
    <!-- k1..k4 designed for d = 0.5 and a decay rate of at least 0.15 /s (docs/gain_design.md):
           build/formation design --start-gains 1,3,4,4 --write-model models/pentagon5.xml
         -> designed_and_certified; Theorem 1 T_max 0.3901 s (CSDP bisection at these gains),
            exact constant-delay margin 0.4086 s, decay rate 0.1520 /s (the hand-picked
            1 3 4 4 had 0.2235 s, 0.2343 s, 0.19 /s). -->
    <numeric name="formation/gains" size="4" data="0.3269 1.191 2.325 0.9025"/>
    <text name="formation/delay" data="sin2:0.15"/>
    <numeric name="formation/delay_rate_bound" size="1" data="0.5"/>
    <numeric name="formation/sideslip_damping" size="1" data="400"/>
    <text name="formation/events" data="20 fail d3"/>
    <text name="formation/reform" data="polygon 30"/>
    <text name="formation/safety_filter" data="on"/>
  </custom>

  <worldbody>
    <light name="sun" directional="true" pos="0 0 100" dir="-0.3 -0.2 -1" castshadow="true"/>
    <!-- 6 km square under the whole flight; its 24 m checker shows the motion. Rendered as a
         60 x 60 grid (size[2] = 100 m): no finer grid is needed with directional lights. -->
    <geom name="ground" type="plane" pos="1200 1800 0" size="3000 3000 100" material="ground"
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
  </worldbody>

  <actuator>
    <!-- MuJoCo wants stateless actuators (torques) before stateful ones (thrust rates). -->
    <motor name="d1_torque" class="torque" joint="d1_yaw"/>
    <motor name="d2_torque" class="torque" joint="d2_yaw"/>
    <motor name="d3_torque" class="torque" joint="d3_yaw"/>
    <motor name="d4_torque" class="torque" joint="d4_yaw"/>
    <motor name="d5_torque" class="torque" joint="d5_yaw"/>
    <general name="d1_thrust_rate" class="thrust_rate" site="d1_thrust"/>
    <general name="d2_thrust_rate" class="thrust_rate" site="d2_thrust"/>
    <general name="d3_thrust_rate" class="thrust_rate" site="d3_thrust"/>
    <general name="d4_thrust_rate" class="thrust_rate" site="d4_thrust"/>
    <general name="d5_thrust_rate" class="thrust_rate" site="d5_thrust"/>
  </actuator>

  <keyframe>
    <!-- The paper's initial table: positions [m], speed along heading [m/s], heading; F = omega = 0. -->
    <key name="initial" qpos="10 590 1.291543646476 8 610 0.890117918517 6 700 0.680678408278 10 630 0.401425727959 9 550 0.209439510239"
         qvel="25.634274090981 89.397337722264 0 61.673398322884 76.160304222783 0 64.503114800929 52.233592457137 0 73.640388276195 31.258490279142 0 73.361070055035 15.593376811332 0"
         act="0 0 0 0 0"/>
  </keyframe>
</mujoco>
