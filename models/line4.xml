<!-- Four drones in a line abreast of the 45 degree course (20 m spacing), on a chain
     a -> b -> c -> e (b hears a, ...), written by hand
     from models/README.md alone (issue 5). Only the leader a is informed. -->
<mujoco model="line4">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.001" gravity="0 0 0" integrator="Euler">
    <flag contact="disable"/>
  </option>
  <!-- formation render draws offscreen: the buffer must hold the video (default 1280x720). -->
  <visual>
    <global offwidth="1920" offheight="1080"/>
  </visual>
  <!-- Cosmetic (models/README.md): a checkered ground to show the motion, one colour per drone. -->
  <asset>
    <texture name="grid" type="2d" builtin="checker" width="512" height="512"
             rgb1="0.52 0.58 0.52" rgb2="0.44 0.50 0.44"/>
    <material name="ground" texture="grid" texrepeat="250 250"/>
    <material name="a" rgba="0.90 0.20 0.20 1"/>
    <material name="b" rgba="0.95 0.60 0.10 1"/>
    <material name="c" rgba="0.20 0.75 0.25 1"/>
    <material name="e" rgba="0.20 0.45 0.95 1"/>
  </asset>

  <default>
    <default class="drone">
      <joint armature="0" damping="0" limited="false"/>
      <geom contype="0" conaffinity="0" rgba="0.3 0.5 0.9 1"/>
      <default class="slide_x"><joint type="slide" axis="1 0 0"/></default>
      <default class="slide_y"><joint type="slide" axis="0 1 0"/></default>
      <default class="yaw"><joint type="hinge" axis="0 0 1"/></default>
      <default class="hull"><geom type="box" size="0.5 0.3 0.1" mass="1.6"/></default>
      <default class="arm"><geom type="capsule" size="0.05" mass="0.1"/></default>
      <default class="rotor"><geom type="cylinder" size="0.5 0.02" mass="0.05"/></default>
      <default class="thrust"><site type="sphere" size="0.1"/></default>
    </default>
    <default class="torque"><motor gear="1" ctrlrange="-2000 2000"/></default>
    <default class="thrust_rate">
      <general dyntype="integrator" gaintype="fixed" gainprm="1" biastype="none"
               gear="1 0 0 0 0 0" ctrlrange="-5000 5000" actlimited="true" actrange="-1000 1000"/>
    </default>
  </default>

  <custom>
    <text name="formation/drones" data="a b c e"/>
    <text name="formation/neighbours" data="b: a; c: b; e: c"/>
    <text name="formation/informed" data="a"/>
    <numeric name="formation/offsets" size="8" data="21.213203 -21.213203  7.071068 -7.071068  -7.071068 7.071068  -21.213203 21.213203"/>
    <numeric name="formation/target_speed" size="1" data="50"/>
    <numeric name="formation/target_heading" size="1" data="45"/>
    <text name="formation/delay" data="const:0.1"/>
  </custom>

  <worldbody>
    <light name="sun" directional="true" pos="0 0 100" dir="-0.3 -0.2 -1"/>
    <geom name="ground" type="plane" pos="1200 1800 0" size="3000 3000 100" material="ground"
          contype="0" conaffinity="0"/>
    <body name="a" pos="0 0 10" childclass="drone">
      <joint name="a_x" class="slide_x"/>
      <joint name="a_y" class="slide_y"/>
      <joint name="a_yaw" class="yaw"/>
      <geom class="hull" material="a"/>
      <geom class="arm" fromto="-1 0 0 1 0 0"/>
      <geom class="rotor" pos="1 0 0.08"/>
      <geom class="rotor" pos="-1 0 0.08"/>
      <site name="a_thrust" class="thrust"/>
    </body>
    <body name="b" pos="0 0 10" childclass="drone">
      <joint name="b_x" class="slide_x"/>
      <joint name="b_y" class="slide_y"/>
      <joint name="b_yaw" class="yaw"/>
      <geom class="hull" material="b"/>
      <geom class="arm" fromto="-1 0 0 1 0 0"/>
      <geom class="rotor" pos="1 0 0.08"/>
      <geom class="rotor" pos="-1 0 0.08"/>
      <site name="b_thrust" class="thrust"/>
    </body>
    <body name="c" pos="0 0 10" childclass="drone">
      <joint name="c_x" class="slide_x"/>
      <joint name="c_y" class="slide_y"/>
      <joint name="c_yaw" class="yaw"/>
      <geom class="hull" material="c"/>
      <geom class="arm" fromto="-1 0 0 1 0 0"/>
      <geom class="rotor" pos="1 0 0.08"/>
      <geom class="rotor" pos="-1 0 0.08"/>
      <site name="c_thrust" class="thrust"/>
    </body>
    <body name="e" pos="0 0 10" childclass="drone">
      <joint name="e_x" class="slide_x"/>
      <joint name="e_y" class="slide_y"/>
      <joint name="e_yaw" class="yaw"/>
      <geom class="hull" material="e"/>
      <geom class="arm" fromto="-1 0 0 1 0 0"/>
      <geom class="rotor" pos="1 0 0.08"/>
      <geom class="rotor" pos="-1 0 0.08"/>
      <site name="e_thrust" class="thrust"/>
    </body>
  </worldbody>

  <actuator>
    <motor name="a_torque" class="torque" joint="a_yaw"/>
    <motor name="b_torque" class="torque" joint="b_yaw"/>
    <motor name="c_torque" class="torque" joint="c_yaw"/>
    <motor name="e_torque" class="torque" joint="e_yaw"/>
    <general name="a_thrust_rate" class="thrust_rate" site="a_thrust"/>
    <general name="b_thrust_rate" class="thrust_rate" site="b_thrust"/>
    <general name="c_thrust_rate" class="thrust_rate" site="c_thrust"/>
    <general name="e_thrust_rate" class="thrust_rate" site="e_thrust"/>
  </actuator>

  <keyframe>
    <key name="initial"
         qpos="0 600 0.523598776 12 620 0.959931089 -8 640 1.22173048 5 580 0.34906585"
         qvel="69.2820323 40 0 51.6218793 73.723684 0 29.0717122 79.8738728 0 89.270799 32.4919136 0"
         act="0 0 0 0"/>
  </keyframe>
</mujoco>
