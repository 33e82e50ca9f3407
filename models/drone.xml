<!-- The standard drone (models/README.md, "A drone"): the default classes every drone body of
     pentagon5.xml, ring20.xml, hexagon6.xml and each generated fleet uses, and the materials
     they name. A fleet takes it with <include file="drone.xml"/> and repeats only each drone's
     named body, actuators and keyframe entries. `formation generate` writes this file beside
     its output; the binary carries a copy made from this file at build time. -->
<mujoco model="drone">
  <asset>
    <material name="frame" rgba="0.18 0.18 0.2 1"/>
    <material name="nose" rgba="0.95 0.95 0.95 1"/>
  </asset>

  <default>
    <!-- Mass 1.5 kg in all: hull 1.1 kg, four arms and four rotors 0.05 kg each. -->
    <default class="drone">
      <joint armature="0" damping="0" limited="false"/>
      <geom contype="0" conaffinity="0" group="1"/>
      <site group="3"/>
      <default class="slide_x"><joint type="slide" axis="1 0 0"/></default>
      <default class="slide_y"><joint type="slide" axis="0 1 0"/></default>
      <default class="yaw"><joint type="hinge" axis="0 0 1"/></default>
      <default class="hull"><geom type="box" size="0.45 0.45 0.15" mass="1.1"/></default>
      <default class="nose"><geom type="box" pos="0.6 0 0.05" size="0.3 0.12 0.08" mass="0" material="nose"/></default>
      <default class="arm"><geom type="capsule" size="0.08" mass="0.05" material="frame"/></default>
      <default class="rotor"><geom type="cylinder" size="0.65 0.03" mass="0.05"/></default>
      <!-- Thrust acts along the body x axis: the heading. -->
      <default class="thrust"><site type="sphere" size="0.1"/></default>
    </default>
    <!-- Yaw torque tau_i [N m] on the hinge. -->
    <default class="torque"><motor gear="1" ctrlrange="-2000 2000"/></default>
    <!-- Thrust rate alpha_i [N/s]: an integrator whose activation is the thrust F_i [N]. -->
    <default class="thrust_rate">
      <general dyntype="integrator" gaintype="fixed" gainprm="1" biastype="none"
               gear="1 0 0 0 0 0" ctrlrange="-5000 5000" actlimited="true" actrange="-1000 1000"/>
    </default>
  </default>
</mujoco>
