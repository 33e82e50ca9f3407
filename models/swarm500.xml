<!-- 500 drones in a grid (20 m), topology knn:4, flown at 50 m/s, heading 45 degrees. Made by
    formation generate (seed 500); the formation/* custom fields are documented in
    models/README.md. The exact command that wrote this file is the custom text generator/command
    below (an XML comment cannot hold its double dashes). -->
<mujoco model="swarm500">
  <compiler angle="radian" autolimits="true"/>
  <!-- The initial key, filled from formation/initial/* by the loader. -->
  <size nkey="1"/>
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
    <material name="d21" rgba="0.15 0.90 0.27 1" specular="0.3"/>
    <material name="d22" rgba="0.90 0.15 0.25 1" specular="0.3"/>
    <material name="d23" rgba="0.15 0.46 0.90 1" specular="0.3"/>
    <material name="d24" rgba="0.68 0.90 0.15 1" specular="0.3"/>
    <material name="d25" rgba="0.90 0.15 0.90 1" specular="0.3"/>
    <material name="d26" rgba="0.15 0.90 0.68 1" specular="0.3"/>
    <material name="d27" rgba="0.90 0.46 0.15 1" specular="0.3"/>
    <material name="d28" rgba="0.24 0.15 0.90 1" specular="0.3"/>
    <material name="d29" rgba="0.28 0.90 0.15 1" specular="0.3"/>
    <material name="d30" rgba="0.90 0.15 0.50 1" specular="0.3"/>
    <material name="d31" rgba="0.15 0.72 0.90 1" specular="0.3"/>
    <material name="d32" rgba="0.90 0.87 0.15 1" specular="0.3"/>
    <material name="d33" rgba="0.65 0.15 0.90 1" specular="0.3"/>
    <material name="d34" rgba="0.15 0.90 0.43 1" specular="0.3"/>
    <material name="d35" rgba="0.90 0.21 0.15 1" specular="0.3"/>
    <material name="d36" rgba="0.15 0.31 0.90 1" specular="0.3"/>
    <material name="d37" rgba="0.53 0.90 0.15 1" specular="0.3"/>
    <material name="d38" rgba="0.90 0.15 0.75 1" specular="0.3"/>
    <material name="d39" rgba="0.15 0.90 0.83 1" specular="0.3"/>
    <material name="d40" rgba="0.90 0.61 0.15 1" specular="0.3"/>
    <material name="d41" rgba="0.40 0.15 0.90 1" specular="0.3"/>
    <material name="d42" rgba="0.15 0.90 0.18 1" specular="0.3"/>
    <material name="d43" rgba="0.90 0.15 0.34 1" specular="0.3"/>
    <material name="d44" rgba="0.15 0.56 0.90 1" specular="0.3"/>
    <material name="d45" rgba="0.78 0.90 0.15 1" specular="0.3"/>
    <material name="d46" rgba="0.80 0.15 0.90 1" specular="0.3"/>
    <material name="d47" rgba="0.15 0.90 0.58 1" specular="0.3"/>
    <material name="d48" rgba="0.90 0.36 0.15 1" specular="0.3"/>
    <material name="d49" rgba="0.15 0.15 0.90 1" specular="0.3"/>
    <material name="d50" rgba="0.37 0.90 0.15 1" specular="0.3"/>
    <material name="d51" rgba="0.90 0.15 0.59 1" specular="0.3"/>
    <material name="d52" rgba="0.15 0.81 0.90 1" specular="0.3"/>
    <material name="d53" rgba="0.90 0.77 0.15 1" specular="0.3"/>
    <material name="d54" rgba="0.55 0.15 0.90 1" specular="0.3"/>
    <material name="d55" rgba="0.15 0.90 0.33 1" specular="0.3"/>
    <material name="d56" rgba="0.90 0.15 0.19 1" specular="0.3"/>
    <material name="d57" rgba="0.15 0.41 0.90 1" specular="0.3"/>
    <material name="d58" rgba="0.62 0.90 0.15 1" specular="0.3"/>
    <material name="d59" rgba="0.90 0.15 0.84 1" specular="0.3"/>
    <material name="d60" rgba="0.15 0.90 0.74 1" specular="0.3"/>
    <material name="d61" rgba="0.90 0.52 0.15 1" specular="0.3"/>
    <material name="d62" rgba="0.30 0.15 0.90 1" specular="0.3"/>
    <material name="d63" rgba="0.22 0.90 0.15 1" specular="0.3"/>
    <material name="d64" rgba="0.90 0.15 0.44 1" specular="0.3"/>
    <material name="d65" rgba="0.15 0.66 0.90 1" specular="0.3"/>
    <material name="d66" rgba="0.88 0.90 0.15 1" specular="0.3"/>
    <material name="d67" rgba="0.71 0.15 0.90 1" specular="0.3"/>
    <material name="d68" rgba="0.15 0.90 0.49 1" specular="0.3"/>
    <material name="d69" rgba="0.90 0.27 0.15 1" specular="0.3"/>
    <material name="d70" rgba="0.15 0.25 0.90 1" specular="0.3"/>
    <material name="d71" rgba="0.47 0.90 0.15 1" specular="0.3"/>
    <material name="d72" rgba="0.90 0.15 0.69 1" specular="0.3"/>
    <material name="d73" rgba="0.15 0.90 0.89 1" specular="0.3"/>
    <material name="d74" rgba="0.90 0.67 0.15 1" specular="0.3"/>
    <material name="d75" rgba="0.46 0.15 0.90 1" specular="0.3"/>
    <material name="d76" rgba="0.15 0.90 0.24 1" specular="0.3"/>
    <material name="d77" rgba="0.90 0.15 0.28 1" specular="0.3"/>
    <material name="d78" rgba="0.15 0.50 0.90 1" specular="0.3"/>
    <material name="d79" rgba="0.72 0.90 0.15 1" specular="0.3"/>
    <material name="d80" rgba="0.86 0.15 0.90 1" specular="0.3"/>
    <material name="d81" rgba="0.15 0.90 0.64 1" specular="0.3"/>
    <material name="d82" rgba="0.90 0.42 0.15 1" specular="0.3"/>
    <material name="d83" rgba="0.20 0.15 0.90 1" specular="0.3"/>
    <material name="d84" rgba="0.31 0.90 0.15 1" specular="0.3"/>
    <material name="d85" rgba="0.90 0.15 0.53 1" specular="0.3"/>
    <material name="d86" rgba="0.15 0.75 0.90 1" specular="0.3"/>
    <material name="d87" rgba="0.90 0.83 0.15 1" specular="0.3"/>
    <material name="d88" rgba="0.61 0.15 0.90 1" specular="0.3"/>
    <material name="d89" rgba="0.15 0.90 0.39 1" specular="0.3"/>
    <material name="d90" rgba="0.90 0.17 0.15 1" specular="0.3"/>
    <material name="d91" rgba="0.15 0.35 0.90 1" specular="0.3"/>
    <material name="d92" rgba="0.57 0.90 0.15 1" specular="0.3"/>
    <material name="d93" rgba="0.90 0.15 0.78 1" specular="0.3"/>
    <material name="d94" rgba="0.15 0.90 0.80 1" specular="0.3"/>
    <material name="d95" rgba="0.90 0.58 0.15 1" specular="0.3"/>
    <material name="d96" rgba="0.36 0.15 0.90 1" specular="0.3"/>
    <material name="d97" rgba="0.16 0.90 0.15 1" specular="0.3"/>
    <material name="d98" rgba="0.90 0.15 0.38 1" specular="0.3"/>
    <material name="d99" rgba="0.15 0.60 0.90 1" specular="0.3"/>
    <material name="d100" rgba="0.82 0.90 0.15 1" specular="0.3"/>
    <material name="d101" rgba="0.77 0.15 0.90 1" specular="0.3"/>
    <material name="d102" rgba="0.15 0.90 0.55 1" specular="0.3"/>
    <material name="d103" rgba="0.90 0.33 0.15 1" specular="0.3"/>
    <material name="d104" rgba="0.15 0.19 0.90 1" specular="0.3"/>
    <material name="d105" rgba="0.41 0.90 0.15 1" specular="0.3"/>
    <material name="d106" rgba="0.90 0.15 0.63 1" specular="0.3"/>
    <material name="d107" rgba="0.15 0.85 0.90 1" specular="0.3"/>
    <material name="d108" rgba="0.90 0.73 0.15 1" specular="0.3"/>
    <material name="d109" rgba="0.51 0.15 0.90 1" specular="0.3"/>
    <material name="d110" rgba="0.15 0.90 0.30 1" specular="0.3"/>
    <material name="d111" rgba="0.90 0.15 0.22 1" specular="0.3"/>
    <material name="d112" rgba="0.15 0.44 0.90 1" specular="0.3"/>
    <material name="d113" rgba="0.66 0.90 0.15 1" specular="0.3"/>
    <material name="d114" rgba="0.90 0.15 0.88 1" specular="0.3"/>
    <material name="d115" rgba="0.15 0.90 0.70 1" specular="0.3"/>
    <material name="d116" rgba="0.90 0.48 0.15 1" specular="0.3"/>
    <material name="d117" rgba="0.26 0.15 0.90 1" specular="0.3"/>
    <material name="d118" rgba="0.26 0.90 0.15 1" specular="0.3"/>
    <material name="d119" rgba="0.90 0.15 0.47 1" specular="0.3"/>
    <material name="d120" rgba="0.15 0.69 0.90 1" specular="0.3"/>
    <material name="d121" rgba="0.90 0.89 0.15 1" specular="0.3"/>
    <material name="d122" rgba="0.67 0.15 0.90 1" specular="0.3"/>
    <material name="d123" rgba="0.15 0.90 0.45 1" specular="0.3"/>
    <material name="d124" rgba="0.90 0.23 0.15 1" specular="0.3"/>
    <material name="d125" rgba="0.15 0.29 0.90 1" specular="0.3"/>
    <material name="d126" rgba="0.51 0.90 0.15 1" specular="0.3"/>
    <material name="d127" rgba="0.90 0.15 0.72 1" specular="0.3"/>
    <material name="d128" rgba="0.15 0.90 0.86 1" specular="0.3"/>
    <material name="d129" rgba="0.90 0.64 0.15 1" specular="0.3"/>
    <material name="d130" rgba="0.42 0.15 0.90 1" specular="0.3"/>
    <material name="d131" rgba="0.15 0.90 0.20 1" specular="0.3"/>
    <material name="d132" rgba="0.90 0.15 0.32 1" specular="0.3"/>
    <material name="d133" rgba="0.15 0.54 0.90 1" specular="0.3"/>
    <material name="d134" rgba="0.76 0.90 0.15 1" specular="0.3"/>
    <material name="d135" rgba="0.82 0.15 0.90 1" specular="0.3"/>
    <material name="d136" rgba="0.15 0.90 0.61 1" specular="0.3"/>
    <material name="d137" rgba="0.90 0.39 0.15 1" specular="0.3"/>
    <material name="d138" rgba="0.17 0.15 0.90 1" specular="0.3"/>
    <material name="d139" rgba="0.35 0.90 0.15 1" specular="0.3"/>
    <material name="d140" rgba="0.90 0.15 0.57 1" specular="0.3"/>
    <material name="d141" rgba="0.15 0.79 0.90 1" specular="0.3"/>
    <material name="d142" rgba="0.90 0.79 0.15 1" specular="0.3"/>
    <material name="d143" rgba="0.57 0.15 0.90 1" specular="0.3"/>
    <material name="d144" rgba="0.15 0.90 0.35 1" specular="0.3"/>
    <material name="d145" rgba="0.90 0.15 0.16 1" specular="0.3"/>
    <material name="d146" rgba="0.15 0.38 0.90 1" specular="0.3"/>
    <material name="d147" rgba="0.60 0.90 0.15 1" specular="0.3"/>
    <material name="d148" rgba="0.90 0.15 0.82 1" specular="0.3"/>
    <material name="d149" rgba="0.15 0.90 0.76 1" specular="0.3"/>
    <material name="d150" rgba="0.90 0.54 0.15 1" specular="0.3"/>
    <material name="d151" rgba="0.32 0.15 0.90 1" specular="0.3"/>
    <material name="d152" rgba="0.20 0.90 0.15 1" specular="0.3"/>
    <material name="d153" rgba="0.90 0.15 0.41 1" specular="0.3"/>
    <material name="d154" rgba="0.15 0.63 0.90 1" specular="0.3"/>
    <material name="d155" rgba="0.85 0.90 0.15 1" specular="0.3"/>
    <material name="d156" rgba="0.73 0.15 0.90 1" specular="0.3"/>
    <material name="d157" rgba="0.15 0.90 0.51 1" specular="0.3"/>
    <material name="d158" rgba="0.90 0.29 0.15 1" specular="0.3"/>
    <material name="d159" rgba="0.15 0.23 0.90 1" specular="0.3"/>
    <material name="d160" rgba="0.45 0.90 0.15 1" specular="0.3"/>
    <material name="d161" rgba="0.90 0.15 0.67 1" specular="0.3"/>
    <material name="d162" rgba="0.15 0.88 0.90 1" specular="0.3"/>
    <material name="d163" rgba="0.90 0.70 0.15 1" specular="0.3"/>
    <material name="d164" rgba="0.48 0.15 0.90 1" specular="0.3"/>
    <material name="d165" rgba="0.15 0.90 0.26 1" specular="0.3"/>
    <material name="d166" rgba="0.90 0.15 0.26 1" specular="0.3"/>
    <material name="d167" rgba="0.15 0.48 0.90 1" specular="0.3"/>
    <material name="d168" rgba="0.70 0.90 0.15 1" specular="0.3"/>
    <material name="d169" rgba="0.88 0.15 0.90 1" specular="0.3"/>
    <material name="d170" rgba="0.15 0.90 0.66 1" specular="0.3"/>
    <material name="d171" rgba="0.90 0.45 0.15 1" specular="0.3"/>
    <material name="d172" rgba="0.23 0.15 0.90 1" specular="0.3"/>
    <material name="d173" rgba="0.29 0.90 0.15 1" specular="0.3"/>
    <material name="d174" rgba="0.90 0.15 0.51 1" specular="0.3"/>
    <material name="d175" rgba="0.15 0.73 0.90 1" specular="0.3"/>
    <material name="d176" rgba="0.90 0.85 0.15 1" specular="0.3"/>
    <material name="d177" rgba="0.63 0.15 0.90 1" specular="0.3"/>
    <material name="d178" rgba="0.15 0.90 0.41 1" specular="0.3"/>
    <material name="d179" rgba="0.90 0.20 0.15 1" specular="0.3"/>
    <material name="d180" rgba="0.15 0.32 0.90 1" specular="0.3"/>
    <material name="d181" rgba="0.54 0.90 0.15 1" specular="0.3"/>
    <material name="d182" rgba="0.90 0.15 0.76 1" specular="0.3"/>
    <material name="d183" rgba="0.15 0.90 0.82 1" specular="0.3"/>
    <material name="d184" rgba="0.90 0.60 0.15 1" specular="0.3"/>
    <material name="d185" rgba="0.38 0.15 0.90 1" specular="0.3"/>
    <material name="d186" rgba="0.15 0.90 0.16 1" specular="0.3"/>
    <material name="d187" rgba="0.90 0.15 0.36 1" specular="0.3"/>
    <material name="d188" rgba="0.15 0.57 0.90 1" specular="0.3"/>
    <material name="d189" rgba="0.79 0.90 0.15 1" specular="0.3"/>
    <material name="d190" rgba="0.79 0.15 0.90 1" specular="0.3"/>
    <material name="d191" rgba="0.15 0.90 0.57 1" specular="0.3"/>
    <material name="d192" rgba="0.90 0.35 0.15 1" specular="0.3"/>
    <material name="d193" rgba="0.15 0.17 0.90 1" specular="0.3"/>
    <material name="d194" rgba="0.39 0.90 0.15 1" specular="0.3"/>
    <material name="d195" rgba="0.90 0.15 0.61 1" specular="0.3"/>
    <material name="d196" rgba="0.15 0.83 0.90 1" specular="0.3"/>
    <material name="d197" rgba="0.90 0.76 0.15 1" specular="0.3"/>
    <material name="d198" rgba="0.54 0.15 0.90 1" specular="0.3"/>
    <material name="d199" rgba="0.15 0.90 0.32 1" specular="0.3"/>
    <material name="d200" rgba="0.90 0.15 0.20 1" specular="0.3"/>
    <material name="d201" rgba="0.15 0.42 0.90 1" specular="0.3"/>
    <material name="d202" rgba="0.64 0.90 0.15 1" specular="0.3"/>
    <material name="d203" rgba="0.90 0.15 0.86 1" specular="0.3"/>
    <material name="d204" rgba="0.15 0.90 0.72 1" specular="0.3"/>
    <material name="d205" rgba="0.90 0.51 0.15 1" specular="0.3"/>
    <material name="d206" rgba="0.29 0.15 0.90 1" specular="0.3"/>
    <material name="d207" rgba="0.23 0.90 0.15 1" specular="0.3"/>
    <material name="d208" rgba="0.90 0.15 0.45 1" specular="0.3"/>
    <material name="d209" rgba="0.15 0.67 0.90 1" specular="0.3"/>
    <material name="d210" rgba="0.89 0.90 0.15 1" specular="0.3"/>
    <material name="d211" rgba="0.69 0.15 0.90 1" specular="0.3"/>
    <material name="d212" rgba="0.15 0.90 0.47 1" specular="0.3"/>
    <material name="d213" rgba="0.90 0.25 0.15 1" specular="0.3"/>
    <material name="d214" rgba="0.15 0.26 0.90 1" specular="0.3"/>
    <material name="d215" rgba="0.48 0.90 0.15 1" specular="0.3"/>
    <material name="d216" rgba="0.90 0.15 0.70 1" specular="0.3"/>
    <material name="d217" rgba="0.15 0.90 0.88 1" specular="0.3"/>
    <material name="d218" rgba="0.90 0.66 0.15 1" specular="0.3"/>
    <material name="d219" rgba="0.44 0.15 0.90 1" specular="0.3"/>
    <material name="d220" rgba="0.15 0.90 0.22 1" specular="0.3"/>
    <material name="d221" rgba="0.90 0.15 0.30 1" specular="0.3"/>
    <material name="d222" rgba="0.15 0.52 0.90 1" specular="0.3"/>
    <material name="d223" rgba="0.73 0.90 0.15 1" specular="0.3"/>
    <material name="d224" rgba="0.85 0.15 0.90 1" specular="0.3"/>
    <material name="d225" rgba="0.15 0.90 0.63 1" specular="0.3"/>
    <material name="d226" rgba="0.90 0.41 0.15 1" specular="0.3"/>
    <material name="d227" rgba="0.19 0.15 0.90 1" specular="0.3"/>
    <material name="d228" rgba="0.33 0.90 0.15 1" specular="0.3"/>
    <material name="d229" rgba="0.90 0.15 0.55 1" specular="0.3"/>
    <material name="d230" rgba="0.15 0.77 0.90 1" specular="0.3"/>
    <material name="d231" rgba="0.90 0.82 0.15 1" specular="0.3"/>
    <material name="d232" rgba="0.60 0.15 0.90 1" specular="0.3"/>
    <material name="d233" rgba="0.15 0.90 0.38 1" specular="0.3"/>
    <material name="d234" rgba="0.90 0.16 0.15 1" specular="0.3"/>
    <material name="d235" rgba="0.15 0.36 0.90 1" specular="0.3"/>
    <material name="d236" rgba="0.58 0.90 0.15 1" specular="0.3"/>
    <material name="d237" rgba="0.90 0.15 0.80 1" specular="0.3"/>
    <material name="d238" rgba="0.15 0.90 0.78 1" specular="0.3"/>
    <material name="d239" rgba="0.90 0.56 0.15 1" specular="0.3"/>
    <material name="d240" rgba="0.35 0.15 0.90 1" specular="0.3"/>
    <material name="d241" rgba="0.17 0.90 0.15 1" specular="0.3"/>
    <material name="d242" rgba="0.90 0.15 0.39 1" specular="0.3"/>
    <material name="d243" rgba="0.15 0.61 0.90 1" specular="0.3"/>
    <material name="d244" rgba="0.83 0.90 0.15 1" specular="0.3"/>
    <material name="d245" rgba="0.75 0.15 0.90 1" specular="0.3"/>
    <material name="d246" rgba="0.15 0.90 0.53 1" specular="0.3"/>
    <material name="d247" rgba="0.90 0.31 0.15 1" specular="0.3"/>
    <material name="d248" rgba="0.15 0.21 0.90 1" specular="0.3"/>
    <material name="d249" rgba="0.42 0.90 0.15 1" specular="0.3"/>
    <material name="d250" rgba="0.90 0.15 0.64 1" specular="0.3"/>
    <material name="d251" rgba="0.15 0.86 0.90 1" specular="0.3"/>
    <material name="d252" rgba="0.90 0.72 0.15 1" specular="0.3"/>
    <material name="d253" rgba="0.50 0.15 0.90 1" specular="0.3"/>
    <material name="d254" rgba="0.15 0.90 0.28 1" specular="0.3"/>
    <material name="d255" rgba="0.90 0.15 0.24 1" specular="0.3"/>
    <material name="d256" rgba="0.15 0.46 0.90 1" specular="0.3"/>
    <material name="d257" rgba="0.67 0.90 0.15 1" specular="0.3"/>
    <material name="d258" rgba="0.90 0.15 0.89 1" specular="0.3"/>
    <material name="d259" rgba="0.15 0.90 0.69 1" specular="0.3"/>
    <material name="d260" rgba="0.90 0.47 0.15 1" specular="0.3"/>
    <material name="d261" rgba="0.25 0.15 0.90 1" specular="0.3"/>
    <material name="d262" rgba="0.27 0.90 0.15 1" specular="0.3"/>
    <material name="d263" rgba="0.90 0.15 0.49 1" specular="0.3"/>
    <material name="d264" rgba="0.15 0.71 0.90 1" specular="0.3"/>
    <material name="d265" rgba="0.90 0.87 0.15 1" specular="0.3"/>
    <material name="d266" rgba="0.66 0.15 0.90 1" specular="0.3"/>
    <material name="d267" rgba="0.15 0.90 0.44 1" specular="0.3"/>
    <material name="d268" rgba="0.90 0.22 0.15 1" specular="0.3"/>
    <material name="d269" rgba="0.15 0.30 0.90 1" specular="0.3"/>
    <material name="d270" rgba="0.52 0.90 0.15 1" specular="0.3"/>
    <material name="d271" rgba="0.90 0.15 0.74 1" specular="0.3"/>
    <material name="d272" rgba="0.15 0.90 0.84 1" specular="0.3"/>
    <material name="d273" rgba="0.90 0.62 0.15 1" specular="0.3"/>
    <material name="d274" rgba="0.40 0.15 0.90 1" specular="0.3"/>
    <material name="d275" rgba="0.15 0.90 0.19 1" specular="0.3"/>
    <material name="d276" rgba="0.90 0.15 0.33 1" specular="0.3"/>
    <material name="d277" rgba="0.15 0.55 0.90 1" specular="0.3"/>
    <material name="d278" rgba="0.77 0.90 0.15 1" specular="0.3"/>
    <material name="d279" rgba="0.81 0.15 0.90 1" specular="0.3"/>
    <material name="d280" rgba="0.15 0.90 0.59 1" specular="0.3"/>
    <material name="d281" rgba="0.90 0.37 0.15 1" specular="0.3"/>
    <material name="d282" rgba="0.15 0.15 0.90 1" specular="0.3"/>
    <material name="d283" rgba="0.36 0.90 0.15 1" specular="0.3"/>
    <material name="d284" rgba="0.90 0.15 0.58 1" specular="0.3"/>
    <material name="d285" rgba="0.15 0.80 0.90 1" specular="0.3"/>
    <material name="d286" rgba="0.90 0.78 0.15 1" specular="0.3"/>
    <material name="d287" rgba="0.56 0.15 0.90 1" specular="0.3"/>
    <material name="d288" rgba="0.15 0.90 0.34 1" specular="0.3"/>
    <material name="d289" rgba="0.90 0.15 0.18 1" specular="0.3"/>
    <material name="d290" rgba="0.15 0.40 0.90 1" specular="0.3"/>
    <material name="d291" rgba="0.62 0.90 0.15 1" specular="0.3"/>
    <material name="d292" rgba="0.90 0.15 0.83 1" specular="0.3"/>
    <material name="d293" rgba="0.15 0.90 0.75 1" specular="0.3"/>
    <material name="d294" rgba="0.90 0.53 0.15 1" specular="0.3"/>
    <material name="d295" rgba="0.31 0.15 0.90 1" specular="0.3"/>
    <material name="d296" rgba="0.21 0.90 0.15 1" specular="0.3"/>
    <material name="d297" rgba="0.90 0.15 0.43 1" specular="0.3"/>
    <material name="d298" rgba="0.15 0.65 0.90 1" specular="0.3"/>
    <material name="d299" rgba="0.87 0.90 0.15 1" specular="0.3"/>
    <material name="d300" rgba="0.71 0.15 0.90 1" specular="0.3"/>
    <material name="d301" rgba="0.15 0.90 0.50 1" specular="0.3"/>
    <material name="d302" rgba="0.90 0.28 0.15 1" specular="0.3"/>
    <material name="d303" rgba="0.15 0.24 0.90 1" specular="0.3"/>
    <material name="d304" rgba="0.46 0.90 0.15 1" specular="0.3"/>
    <material name="d305" rgba="0.90 0.15 0.68 1" specular="0.3"/>
    <material name="d306" rgba="0.15 0.90 0.90 1" specular="0.3"/>
    <material name="d307" rgba="0.90 0.68 0.15 1" specular="0.3"/>
    <material name="d308" rgba="0.46 0.15 0.90 1" specular="0.3"/>
    <material name="d309" rgba="0.15 0.90 0.25 1" specular="0.3"/>
    <material name="d310" rgba="0.90 0.15 0.27 1" specular="0.3"/>
    <material name="d311" rgba="0.15 0.49 0.90 1" specular="0.3"/>
    <material name="d312" rgba="0.71 0.90 0.15 1" specular="0.3"/>
    <material name="d313" rgba="0.87 0.15 0.90 1" specular="0.3"/>
    <material name="d314" rgba="0.15 0.90 0.65 1" specular="0.3"/>
    <material name="d315" rgba="0.90 0.43 0.15 1" specular="0.3"/>
    <material name="d316" rgba="0.21 0.15 0.90 1" specular="0.3"/>
    <material name="d317" rgba="0.31 0.90 0.15 1" specular="0.3"/>
    <material name="d318" rgba="0.90 0.15 0.52 1" specular="0.3"/>
    <material name="d319" rgba="0.15 0.74 0.90 1" specular="0.3"/>
    <material name="d320" rgba="0.90 0.84 0.15 1" specular="0.3"/>
    <material name="d321" rgba="0.62 0.15 0.90 1" specular="0.3"/>
    <material name="d322" rgba="0.15 0.90 0.40 1" specular="0.3"/>
    <material name="d323" rgba="0.90 0.18 0.15 1" specular="0.3"/>
    <material name="d324" rgba="0.15 0.34 0.90 1" specular="0.3"/>
    <material name="d325" rgba="0.56 0.90 0.15 1" specular="0.3"/>
    <material name="d326" rgba="0.90 0.15 0.78 1" specular="0.3"/>
    <material name="d327" rgba="0.15 0.90 0.81 1" specular="0.3"/>
    <material name="d328" rgba="0.90 0.59 0.15 1" specular="0.3"/>
    <material name="d329" rgba="0.37 0.15 0.90 1" specular="0.3"/>
    <material name="d330" rgba="0.15 0.90 0.15 1" specular="0.3"/>
    <material name="d331" rgba="0.90 0.15 0.37 1" specular="0.3"/>
    <material name="d332" rgba="0.15 0.59 0.90 1" specular="0.3"/>
    <material name="d333" rgba="0.81 0.90 0.15 1" specular="0.3"/>
    <material name="d334" rgba="0.77 0.15 0.90 1" specular="0.3"/>
    <material name="d335" rgba="0.15 0.90 0.56 1" specular="0.3"/>
    <material name="d336" rgba="0.90 0.34 0.15 1" specular="0.3"/>
    <material name="d337" rgba="0.15 0.18 0.90 1" specular="0.3"/>
    <material name="d338" rgba="0.40 0.90 0.15 1" specular="0.3"/>
    <material name="d339" rgba="0.90 0.15 0.62 1" specular="0.3"/>
    <material name="d340" rgba="0.15 0.84 0.90 1" specular="0.3"/>
    <material name="d341" rgba="0.90 0.74 0.15 1" specular="0.3"/>
    <material name="d342" rgba="0.52 0.15 0.90 1" specular="0.3"/>
    <material name="d343" rgba="0.15 0.90 0.30 1" specular="0.3"/>
    <material name="d344" rgba="0.90 0.15 0.21 1" specular="0.3"/>
    <material name="d345" rgba="0.15 0.43 0.90 1" specular="0.3"/>
    <material name="d346" rgba="0.65 0.90 0.15 1" specular="0.3"/>
    <material name="d347" rgba="0.90 0.15 0.87 1" specular="0.3"/>
    <material name="d348" rgba="0.15 0.90 0.71 1" specular="0.3"/>
    <material name="d349" rgba="0.90 0.49 0.15 1" specular="0.3"/>
    <material name="d350" rgba="0.27 0.15 0.90 1" specular="0.3"/>
    <material name="d351" rgba="0.25 0.90 0.15 1" specular="0.3"/>
    <material name="d352" rgba="0.90 0.15 0.47 1" specular="0.3"/>
    <material name="d353" rgba="0.15 0.68 0.90 1" specular="0.3"/>
    <material name="d354" rgba="0.90 0.90 0.15 1" specular="0.3"/>
    <material name="d355" rgba="0.68 0.15 0.90 1" specular="0.3"/>
    <material name="d356" rgba="0.15 0.90 0.46 1" specular="0.3"/>
    <material name="d357" rgba="0.90 0.24 0.15 1" specular="0.3"/>
    <material name="d358" rgba="0.15 0.28 0.90 1" specular="0.3"/>
    <material name="d359" rgba="0.50 0.90 0.15 1" specular="0.3"/>
    <material name="d360" rgba="0.90 0.15 0.72 1" specular="0.3"/>
    <material name="d361" rgba="0.15 0.90 0.87 1" specular="0.3"/>
    <material name="d362" rgba="0.90 0.65 0.15 1" specular="0.3"/>
    <material name="d363" rgba="0.43 0.15 0.90 1" specular="0.3"/>
    <material name="d364" rgba="0.15 0.90 0.21 1" specular="0.3"/>
    <material name="d365" rgba="0.90 0.15 0.31 1" specular="0.3"/>
    <material name="d366" rgba="0.15 0.53 0.90 1" specular="0.3"/>
    <material name="d367" rgba="0.75 0.90 0.15 1" specular="0.3"/>
    <material name="d368" rgba="0.83 0.15 0.90 1" specular="0.3"/>
    <material name="d369" rgba="0.15 0.90 0.61 1" specular="0.3"/>
    <material name="d370" rgba="0.90 0.40 0.15 1" specular="0.3"/>
    <material name="d371" rgba="0.18 0.15 0.90 1" specular="0.3"/>
    <material name="d372" rgba="0.34 0.90 0.15 1" specular="0.3"/>
    <material name="d373" rgba="0.90 0.15 0.56 1" specular="0.3"/>
    <material name="d374" rgba="0.15 0.78 0.90 1" specular="0.3"/>
    <material name="d375" rgba="0.90 0.80 0.15 1" specular="0.3"/>
    <material name="d376" rgba="0.58 0.15 0.90 1" specular="0.3"/>
    <material name="d377" rgba="0.15 0.90 0.36 1" specular="0.3"/>
    <material name="d378" rgba="0.90 0.15 0.16 1" specular="0.3"/>
    <material name="d379" rgba="0.15 0.37 0.90 1" specular="0.3"/>
    <material name="d380" rgba="0.59 0.90 0.15 1" specular="0.3"/>
    <material name="d381" rgba="0.90 0.15 0.81 1" specular="0.3"/>
    <material name="d382" rgba="0.15 0.90 0.77 1" specular="0.3"/>
    <material name="d383" rgba="0.90 0.55 0.15 1" specular="0.3"/>
    <material name="d384" rgba="0.33 0.15 0.90 1" specular="0.3"/>
    <material name="d385" rgba="0.19 0.90 0.15 1" specular="0.3"/>
    <material name="d386" rgba="0.90 0.15 0.41 1" specular="0.3"/>
    <material name="d387" rgba="0.15 0.62 0.90 1" specular="0.3"/>
    <material name="d388" rgba="0.84 0.90 0.15 1" specular="0.3"/>
    <material name="d389" rgba="0.74 0.15 0.90 1" specular="0.3"/>
    <material name="d390" rgba="0.15 0.90 0.52 1" specular="0.3"/>
    <material name="d391" rgba="0.90 0.30 0.15 1" specular="0.3"/>
    <material name="d392" rgba="0.15 0.22 0.90 1" specular="0.3"/>
    <material name="d393" rgba="0.44 0.90 0.15 1" specular="0.3"/>
    <material name="d394" rgba="0.90 0.15 0.66 1" specular="0.3"/>
    <material name="d395" rgba="0.15 0.88 0.90 1" specular="0.3"/>
    <material name="d396" rgba="0.90 0.71 0.15 1" specular="0.3"/>
    <material name="d397" rgba="0.49 0.15 0.90 1" specular="0.3"/>
    <material name="d398" rgba="0.15 0.90 0.27 1" specular="0.3"/>
    <material name="d399" rgba="0.90 0.15 0.25 1" specular="0.3"/>
    <material name="d400" rgba="0.15 0.47 0.90 1" specular="0.3"/>
    <material name="d401" rgba="0.69 0.90 0.15 1" specular="0.3"/>
    <material name="d402" rgba="0.89 0.15 0.90 1" specular="0.3"/>
    <material name="d403" rgba="0.15 0.90 0.67 1" specular="0.3"/>
    <material name="d404" rgba="0.90 0.45 0.15 1" specular="0.3"/>
    <material name="d405" rgba="0.24 0.15 0.90 1" specular="0.3"/>
    <material name="d406" rgba="0.28 0.90 0.15 1" specular="0.3"/>
    <material name="d407" rgba="0.90 0.15 0.50 1" specular="0.3"/>
    <material name="d408" rgba="0.15 0.72 0.90 1" specular="0.3"/>
    <material name="d409" rgba="0.90 0.86 0.15 1" specular="0.3"/>
    <material name="d410" rgba="0.64 0.15 0.90 1" specular="0.3"/>
    <material name="d411" rgba="0.15 0.90 0.42 1" specular="0.3"/>
    <material name="d412" rgba="0.90 0.20 0.15 1" specular="0.3"/>
    <material name="d413" rgba="0.15 0.31 0.90 1" specular="0.3"/>
    <material name="d414" rgba="0.53 0.90 0.15 1" specular="0.3"/>
    <material name="d415" rgba="0.90 0.15 0.75 1" specular="0.3"/>
    <material name="d416" rgba="0.15 0.90 0.83 1" specular="0.3"/>
    <material name="d417" rgba="0.90 0.61 0.15 1" specular="0.3"/>
    <material name="d418" rgba="0.39 0.15 0.90 1" specular="0.3"/>
    <material name="d419" rgba="0.15 0.90 0.17 1" specular="0.3"/>
    <material name="d420" rgba="0.90 0.15 0.35 1" specular="0.3"/>
    <material name="d421" rgba="0.15 0.57 0.90 1" specular="0.3"/>
    <material name="d422" rgba="0.78 0.90 0.15 1" specular="0.3"/>
    <material name="d423" rgba="0.80 0.15 0.90 1" specular="0.3"/>
    <material name="d424" rgba="0.15 0.90 0.58 1" specular="0.3"/>
    <material name="d425" rgba="0.90 0.36 0.15 1" specular="0.3"/>
    <material name="d426" rgba="0.15 0.16 0.90 1" specular="0.3"/>
    <material name="d427" rgba="0.38 0.90 0.15 1" specular="0.3"/>
    <material name="d428" rgba="0.90 0.15 0.60 1" specular="0.3"/>
    <material name="d429" rgba="0.15 0.82 0.90 1" specular="0.3"/>
    <material name="d430" rgba="0.90 0.76 0.15 1" specular="0.3"/>
    <material name="d431" rgba="0.55 0.15 0.90 1" specular="0.3"/>
    <material name="d432" rgba="0.15 0.90 0.33 1" specular="0.3"/>
    <material name="d433" rgba="0.90 0.15 0.19 1" specular="0.3"/>
    <material name="d434" rgba="0.15 0.41 0.90 1" specular="0.3"/>
    <material name="d435" rgba="0.63 0.90 0.15 1" specular="0.3"/>
    <material name="d436" rgba="0.90 0.15 0.85 1" specular="0.3"/>
    <material name="d437" rgba="0.15 0.90 0.73 1" specular="0.3"/>
    <material name="d438" rgba="0.90 0.51 0.15 1" specular="0.3"/>
    <material name="d439" rgba="0.29 0.15 0.90 1" specular="0.3"/>
    <material name="d440" rgba="0.22 0.90 0.15 1" specular="0.3"/>
    <material name="d441" rgba="0.90 0.15 0.44 1" specular="0.3"/>
    <material name="d442" rgba="0.15 0.66 0.90 1" specular="0.3"/>
    <material name="d443" rgba="0.88 0.90 0.15 1" specular="0.3"/>
    <material name="d444" rgba="0.70 0.15 0.90 1" specular="0.3"/>
    <material name="d445" rgba="0.15 0.90 0.48 1" specular="0.3"/>
    <material name="d446" rgba="0.90 0.26 0.15 1" specular="0.3"/>
    <material name="d447" rgba="0.15 0.26 0.90 1" specular="0.3"/>
    <material name="d448" rgba="0.47 0.90 0.15 1" specular="0.3"/>
    <material name="d449" rgba="0.90 0.15 0.69 1" specular="0.3"/>
    <material name="d450" rgba="0.15 0.90 0.89 1" specular="0.3"/>
    <material name="d451" rgba="0.90 0.67 0.15 1" specular="0.3"/>
    <material name="d452" rgba="0.45 0.15 0.90 1" specular="0.3"/>
    <material name="d453" rgba="0.15 0.90 0.23 1" specular="0.3"/>
    <material name="d454" rgba="0.90 0.15 0.29 1" specular="0.3"/>
    <material name="d455" rgba="0.15 0.51 0.90 1" specular="0.3"/>
    <material name="d456" rgba="0.73 0.90 0.15 1" specular="0.3"/>
    <material name="d457" rgba="0.86 0.15 0.90 1" specular="0.3"/>
    <material name="d458" rgba="0.15 0.90 0.64 1" specular="0.3"/>
    <material name="d459" rgba="0.90 0.42 0.15 1" specular="0.3"/>
    <material name="d460" rgba="0.20 0.15 0.90 1" specular="0.3"/>
    <material name="d461" rgba="0.32 0.90 0.15 1" specular="0.3"/>
    <material name="d462" rgba="0.90 0.15 0.54 1" specular="0.3"/>
    <material name="d463" rgba="0.15 0.76 0.90 1" specular="0.3"/>
    <material name="d464" rgba="0.90 0.82 0.15 1" specular="0.3"/>
    <material name="d465" rgba="0.60 0.15 0.90 1" specular="0.3"/>
    <material name="d466" rgba="0.15 0.90 0.39 1" specular="0.3"/>
    <material name="d467" rgba="0.90 0.17 0.15 1" specular="0.3"/>
    <material name="d468" rgba="0.15 0.35 0.90 1" specular="0.3"/>
    <material name="d469" rgba="0.57 0.90 0.15 1" specular="0.3"/>
    <material name="d470" rgba="0.90 0.15 0.79 1" specular="0.3"/>
    <material name="d471" rgba="0.15 0.90 0.79 1" specular="0.3"/>
    <material name="d472" rgba="0.90 0.57 0.15 1" specular="0.3"/>
    <material name="d473" rgba="0.35 0.15 0.90 1" specular="0.3"/>
    <material name="d474" rgba="0.16 0.90 0.15 1" specular="0.3"/>
    <material name="d475" rgba="0.90 0.15 0.38 1" specular="0.3"/>
    <material name="d476" rgba="0.15 0.60 0.90 1" specular="0.3"/>
    <material name="d477" rgba="0.82 0.90 0.15 1" specular="0.3"/>
    <material name="d478" rgba="0.76 0.15 0.90 1" specular="0.3"/>
    <material name="d479" rgba="0.15 0.90 0.54 1" specular="0.3"/>
    <material name="d480" rgba="0.90 0.32 0.15 1" specular="0.3"/>
    <material name="d481" rgba="0.15 0.20 0.90 1" specular="0.3"/>
    <material name="d482" rgba="0.42 0.90 0.15 1" specular="0.3"/>
    <material name="d483" rgba="0.90 0.15 0.63 1" specular="0.3"/>
    <material name="d484" rgba="0.15 0.85 0.90 1" specular="0.3"/>
    <material name="d485" rgba="0.90 0.73 0.15 1" specular="0.3"/>
    <material name="d486" rgba="0.51 0.15 0.90 1" specular="0.3"/>
    <material name="d487" rgba="0.15 0.90 0.29 1" specular="0.3"/>
    <material name="d488" rgba="0.90 0.15 0.23 1" specular="0.3"/>
    <material name="d489" rgba="0.15 0.45 0.90 1" specular="0.3"/>
    <material name="d490" rgba="0.67 0.90 0.15 1" specular="0.3"/>
    <material name="d491" rgba="0.90 0.15 0.89 1" specular="0.3"/>
    <material name="d492" rgba="0.15 0.90 0.70 1" specular="0.3"/>
    <material name="d493" rgba="0.90 0.48 0.15 1" specular="0.3"/>
    <material name="d494" rgba="0.26 0.15 0.90 1" specular="0.3"/>
    <material name="d495" rgba="0.26 0.90 0.15 1" specular="0.3"/>
    <material name="d496" rgba="0.90 0.15 0.48 1" specular="0.3"/>
    <material name="d497" rgba="0.15 0.70 0.90 1" specular="0.3"/>
    <material name="d498" rgba="0.90 0.88 0.15 1" specular="0.3"/>
    <material name="d499" rgba="0.66 0.15 0.90 1" specular="0.3"/>
    <material name="d500" rgba="0.15 0.90 0.45 1" specular="0.3"/>
  </asset>

  <!-- The standard drone's classes and materials (models/README.md). -->
  <include file="drone.xml"/>

  <custom>
    <text name="formation/drones" data="d1 d2 d3 d4 d5 d6 d7 d8 d9 d10 d11 d12 d13 d14 d15 d16 d17 d18 d19 d20 d21 d22 d23 d24 d25 d26 d27 d28 d29 d30 d31 d32 d33 d34 d35 d36 d37 d38 d39 d40 d41 d42 d43 d44 d45 d46 d47 d48 d49 d50 d51 d52 d53 d54 d55 d56 d57 d58 d59 d60 d61 d62 d63 d64 d65 d66 d67 d68 d69 d70 d71 d72 d73 d74 d75 d76 d77 d78 d79 d80 d81 d82 d83 d84 d85 d86 d87 d88 d89 d90 d91 d92 d93 d94 d95 d96 d97 d98 d99 d100 d101 d102 d103 d104 d105 d106 d107 d108 d109 d110 d111 d112 d113 d114 d115 d116 d117 d118 d119 d120 d121 d122 d123 d124 d125 d126 d127 d128 d129 d130 d131 d132 d133 d134 d135 d136 d137 d138 d139 d140 d141 d142 d143 d144 d145 d146 d147 d148 d149 d150 d151 d152 d153 d154 d155 d156 d157 d158 d159 d160 d161 d162 d163 d164 d165 d166 d167 d168 d169 d170 d171 d172 d173 d174 d175 d176 d177 d178 d179 d180 d181 d182 d183 d184 d185 d186 d187 d188 d189 d190 d191 d192 d193 d194 d195 d196 d197 d198 d199 d200 d201 d202 d203 d204 d205 d206 d207 d208 d209 d210 d211 d212 d213 d214 d215 d216 d217 d218 d219 d220 d221 d222 d223 d224 d225 d226 d227 d228 d229 d230 d231 d232 d233 d234 d235 d236 d237 d238 d239 d240 d241 d242 d243 d244 d245 d246 d247 d248 d249 d250 d251 d252 d253 d254 d255 d256 d257 d258 d259 d260 d261 d262 d263 d264 d265 d266 d267 d268 d269 d270 d271 d272 d273 d274 d275 d276 d277 d278 d279 d280 d281 d282 d283 d284 d285 d286 d287 d288 d289 d290 d291 d292 d293 d294 d295 d296 d297 d298 d299 d300 d301 d302 d303 d304 d305 d306 d307 d308 d309 d310 d311 d312 d313 d314 d315 d316 d317 d318 d319 d320 d321 d322 d323 d324 d325 d326 d327 d328 d329 d330 d331 d332 d333 d334 d335 d336 d337 d338 d339 d340 d341 d342 d343 d344 d345 d346 d347 d348 d349 d350 d351 d352 d353 d354 d355 d356 d357 d358 d359 d360 d361 d362 d363 d364 d365 d366 d367 d368 d369 d370 d371 d372 d373 d374 d375 d376 d377 d378 d379 d380 d381 d382 d383 d384 d385 d386 d387 d388 d389 d390 d391 d392 d393 d394 d395 d396 d397 d398 d399 d400 d401 d402 d403 d404 d405 d406 d407 d408 d409 d410 d411 d412 d413 d414 d415 d416 d417 d418 d419 d420 d421 d422 d423 d424 d425 d426 d427 d428 d429 d430 d431 d432 d433 d434 d435 d436 d437 d438 d439 d440 d441 d442 d443 d444 d445 d446 d447 d448 d449 d450 d451 d452 d453 d454 d455 d456 d457 d458 d459 d460 d461 d462 d463 d464 d465 d466 d467 d468 d469 d470 d471 d472 d473 d474 d475 d476 d477 d478 d479 d480 d481 d482 d483 d484 d485 d486 d487 d488 d489 d490 d491 d492 d493 d494 d495 d496 d497 d498 d499 d500"/>
    <!-- N_i: whom each drone hears. -->
    <text name="formation/neighbours" data="d1: d2 d3 d24 d25; d2: d1 d3 d24 d25; d3: d2 d4 d25 d26; d4: d3 d5 d27 d28; d5: d4 d6 d27 d28; d6: d5 d7 d28 d29; d7: d6 d8 d29 d30; d8: d7 d9 d30 d31; d9: d8 d10 d31 d32; d10: d9 d11 d32 d33; d11: d10 d12 d33 d34; d12: d11 d13 d34 d35; d13: d12 d14 d35 d36; d14: d13 d15 d36 d37; d15: d14 d16 d37 d38; d16: d15 d17 d38 d39; d17: d16 d18 d39 d40; d18: d17 d19 d40 d41; d19: d18 d20 d41 d42; d20: d19 d21 d42 d43; d21: d20 d22 d43 d44; d22: d21 d23 d44 d45; d23: d21 d22 d45 d46; d24: d1 d2 d25 d47; d25: d2 d24 d26 d48; d26: d3 d25 d27 d49; d27: d4 d26 d28 d50; d28: d5 d27 d29 d51; d29: d6 d28 d30 d52; d30: d7 d29 d31 d53; d31: d8 d30 d32 d54; d32: d9 d31 d33 d55; d33: d10 d32 d34 d56; d34: d11 d33 d35 d57; d35: d12 d34 d36 d58; d36: d13 d35 d37 d59; d37: d14 d36 d38 d60; d38: d15 d37 d39 d61; d39: d16 d38 d40 d62; d40: d17 d39 d41 d63; d41: d18 d40 d42 d64; d42: d19 d41 d43 d65; d43: d20 d42 d44 d66; d44: d21 d43 d45 d67; d45: d22 d44 d46 d68; d46: d22 d23 d45 d69; d47: d24 d25 d48 d70; d48: d25 d47 d49 d71; d49: d26 d48 d50 d72; d50: d27 d49 d51 d73; d51: d28 d50 d52 d74; d52: d29 d51 d53 d75; d53: d30 d52 d54 d76; d54: d31 d53 d55 d77; d55: d32 d54 d56 d78; d56: d33 d55 d57 d79; d57: d34 d56 d58 d80; d58: d35 d57 d59 d81; d59: d36 d58 d60 d82; d60: d37 d59 d61 d83; d61: d38 d60 d62 d84; d62: d39 d61 d63 d85; d63: d40 d62 d64 d86; d64: d41 d63 d65 d87; d65: d42 d64 d66 d88; d66: d43 d65 d67 d89; d67: d44 d66 d68 d90; d68: d45 d67 d69 d91; d69: d45 d46 d68 d92; d70: d47 d48 d71 d93; d71: d48 d70 d72 d94; d72: d49 d71 d73 d95; d73: d50 d72 d74 d96; d74: d51 d73 d75 d97; d75: d52 d74 d76 d98; d76: d53 d75 d77 d99; d77: d54 d76 d78 d100; d78: d55 d77 d79 d101; d79: d56 d78 d80 d102; d80: d57 d79 d81 d103; d81: d58 d80 d82 d104; d82: d59 d81 d83 d105; d83: d60 d82 d84 d106; d84: d61 d83 d85 d107; d85: d62 d84 d86 d108; d86: d63 d85 d87 d109; d87: d64 d86 d88 d110; d88: d65 d87 d89 d111; d89: d66 d88 d90 d112; d90: d67 d89 d91 d113; d91: d68 d90 d92 d114; d92: d68 d69 d91 d115; d93: d70 d71 d94 d116; d94: d71 d93 d95 d117; d95: d72 d94 d96 d118; d96: d73 d95 d97 d119; d97: d74 d96 d98 d120; d98: d75 d97 d99 d121; d99: d76 d98 d100 d122; d100: d77 d99 d101 d123; d101: d78 d100 d102 d124; d102: d79 d101 d103 d125; d103: d80 d102 d104 d126; d104: d81 d103 d105 d127; d105: d82 d104 d106 d128; d106: d83 d105 d107 d129; d107: d84 d106 d108 d130; d108: d85 d107 d109 d131; d109: d86 d108 d110 d132; d110: d87 d109 d111 d133; d111: d88 d110 d112 d134; d112: d89 d111 d113 d135; d113: d90 d112 d114 d136; d114: d91 d113 d115 d137; d115: d91 d92 d114 d138; d116: d93 d94 d117 d139; d117: d94 d116 d118 d140; d118: d95 d117 d119 d141; d119: d96 d118 d120 d142; d120: d97 d119 d121 d143; d121: d98 d120 d122 d144; d122: d99 d121 d123 d145; d123: d100 d122 d124 d146; d124: d101 d123 d125 d147; d125: d102 d124 d126 d148; d126: d103 d125 d127 d149; d127: d104 d126 d128 d150; d128: d105 d127 d129 d151; d129: d106 d128 d130 d152; d130: d107 d129 d131 d153; d131: d108 d130 d132 d154; d132: d109 d131 d133 d155; d133: d110 d132 d134 d156; d134: d111 d133 d135 d157; d135: d112 d134 d136 d158; d136: d113 d135 d137 d159; d137: d114 d136 d138 d160; d138: d114 d115 d137 d161; d139: d116 d117 d140 d162; d140: d117 d139 d141 d163; d141: d118 d140 d142 d164; d142: d119 d141 d143 d165; d143: d120 d142 d144 d166; d144: d121 d143 d145 d167; d145: d122 d144 d146 d168; d146: d123 d145 d147 d169; d147: d124 d146 d148 d170; d148: d125 d147 d149 d171; d149: d126 d148 d150 d172; d150: d127 d149 d151 d173; d151: d128 d150 d152 d174; d152: d129 d151 d153 d175; d153: d130 d152 d154 d176; d154: d131 d153 d155 d177; d155: d132 d154 d156 d178; d156: d133 d155 d157 d179; d157: d134 d156 d158 d180; d158: d135 d157 d159 d181; d159: d136 d158 d160 d182; d160: d137 d159 d161 d183; d161: d137 d138 d160 d184; d162: d139 d140 d163 d185; d163: d140 d162 d164 d186; d164: d141 d163 d165 d187; d165: d142 d164 d166 d188; d166: d143 d165 d167 d189; d167: d144 d166 d168 d190; d168: d145 d167 d169 d191; d169: d146 d168 d170 d192; d170: d147 d169 d171 d193; d171: d148 d170 d172 d194; d172: d149 d171 d173 d195; d173: d150 d172 d174 d196; d174: d151 d173 d175 d197; d175: d152 d174 d176 d198; d176: d153 d175 d177 d199; d177: d154 d176 d178 d200; d178: d155 d177 d179 d201; d179: d156 d178 d180 d202; d180: d157 d179 d181 d203; d181: d158 d180 d182 d204; d182: d159 d181 d183 d205; d183: d160 d182 d184 d206; d184: d160 d161 d183 d207; d185: d162 d186 d208 d209; d186: d163 d185 d187 d209; d187: d164 d186 d188 d210; d188: d165 d187 d189 d211; d189: d166 d188 d190 d212; d190: d167 d189 d191 d213; d191: d168 d190 d192 d214; d192: d169 d191 d193 d215; d193: d170 d192 d194 d216; d194: d171 d193 d195 d217; d195: d172 d194 d196 d218; d196: d173 d195 d197 d219; d197: d174 d196 d198 d220; d198: d175 d197 d199 d221; d199: d176 d198 d200 d222; d200: d177 d199 d201 d223; d201: d178 d200 d202 d224; d202: d179 d201 d203 d225; d203: d180 d202 d204 d226; d204: d181 d203 d205 d227; d205: d182 d204 d206 d228; d206: d183 d205 d207 d229; d207: d183 d184 d206 d230; d208: d185 d209 d231 d232; d209: d186 d208 d210 d232; d210: d187 d209 d211 d233; d211: d188 d210 d212 d234; d212: d189 d211 d213 d235; d213: d190 d212 d214 d236; d214: d191 d213 d215 d237; d215: d192 d214 d216 d238; d216: d193 d215 d217 d239; d217: d194 d216 d218 d240; d218: d195 d217 d219 d241; d219: d196 d218 d220 d242; d220: d197 d219 d221 d243; d221: d198 d220 d222 d244; d222: d199 d221 d223 d245; d223: d200 d222 d224 d246; d224: d201 d223 d225 d247; d225: d202 d224 d226 d248; d226: d203 d225 d227 d249; d227: d204 d226 d228 d250; d228: d205 d227 d229 d251; d229: d206 d228 d230 d252; d230: d206 d207 d229 d253; d231: d208 d209 d232 d254; d232: d209 d231 d233 d255; d233: d210 d232 d234 d256; d234: d211 d233 d235 d257; d235: d212 d234 d236 d258; d236: d213 d235 d237 d259; d237: d214 d236 d238 d260; d238: d215 d237 d239 d261; d239: d216 d238 d240 d262; d240: d217 d239 d241 d263; d241: d218 d240 d242 d264; d242: d219 d241 d243 d265; d243: d220 d242 d244 d266; d244: d221 d243 d245 d267; d245: d222 d244 d246 d268; d246: d223 d245 d247 d269; d247: d224 d246 d248 d270; d248: d225 d247 d249 d271; d249: d226 d248 d250 d272; d250: d227 d249 d251 d273; d251: d228 d250 d252 d274; d252: d229 d251 d253 d275; d253: d229 d230 d252 d276; d254: d231 d232 d255 d277; d255: d232 d254 d256 d278; d256: d233 d255 d257 d279; d257: d234 d256 d258 d280; d258: d235 d257 d259 d281; d259: d236 d258 d260 d282; d260: d237 d259 d261 d283; d261: d238 d260 d262 d284; d262: d239 d261 d263 d285; d263: d240 d262 d264 d286; d264: d241 d263 d265 d287; d265: d242 d264 d266 d288; d266: d243 d265 d267 d289; d267: d244 d266 d268 d290; d268: d245 d267 d269 d291; d269: d246 d268 d270 d292; d270: d247 d269 d271 d293; d271: d248 d270 d272 d294; d272: d249 d271 d273 d295; d273: d250 d272 d274 d296; d274: d251 d273 d275 d297; d275: d252 d274 d276 d298; d276: d252 d253 d275 d299; d277: d254 d255 d278 d300; d278: d255 d277 d279 d301; d279: d256 d278 d280 d302; d280: d257 d279 d281 d303; d281: d258 d280 d282 d304; d282: d259 d281 d283 d305; d283: d260 d282 d284 d306; d284: d261 d283 d285 d307; d285: d262 d284 d286 d308; d286: d263 d285 d287 d309; d287: d264 d286 d288 d310; d288: d265 d287 d289 d311; d289: d266 d288 d290 d312; d290: d267 d289 d291 d313; d291: d268 d290 d292 d314; d292: d269 d291 d293 d315; d293: d270 d292 d294 d316; d294: d271 d293 d295 d317; d295: d272 d294 d296 d318; d296: d273 d295 d297 d319; d297: d274 d296 d298 d320; d298: d275 d297 d299 d321; d299: d275 d276 d298 d322; d300: d277 d278 d301 d323; d301: d278 d300 d302 d324; d302: d279 d301 d303 d325; d303: d280 d302 d304 d326; d304: d281 d303 d305 d327; d305: d282 d304 d306 d328; d306: d283 d305 d307 d329; d307: d284 d306 d308 d330; d308: d285 d307 d309 d331; d309: d286 d308 d310 d332; d310: d287 d309 d311 d333; d311: d288 d310 d312 d334; d312: d289 d311 d313 d335; d313: d290 d312 d314 d336; d314: d291 d313 d315 d337; d315: d292 d314 d316 d338; d316: d293 d315 d317 d339; d317: d294 d316 d318 d340; d318: d295 d317 d319 d341; d319: d296 d318 d320 d342; d320: d297 d319 d321 d343; d321: d298 d320 d322 d344; d322: d298 d299 d321 d345; d323: d300 d301 d324 d346; d324: d301 d323 d325 d347; d325: d302 d324 d326 d348; d326: d303 d325 d327 d349; d327: d304 d326 d328 d350; d328: d305 d327 d329 d351; d329: d306 d328 d330 d352; d330: d307 d329 d331 d353; d331: d308 d330 d332 d354; d332: d309 d331 d333 d355; d333: d310 d332 d334 d356; d334: d311 d333 d335 d357; d335: d312 d334 d336 d358; d336: d313 d335 d337 d359; d337: d314 d336 d338 d360; d338: d315 d337 d339 d361; d339: d316 d338 d340 d362; d340: d317 d339 d341 d363; d341: d318 d340 d342 d364; d342: d319 d341 d343 d365; d343: d320 d342 d344 d366; d344: d321 d343 d345 d367; d345: d321 d322 d344 d368; d346: d323 d324 d347 d369; d347: d324 d346 d348 d370; d348: d325 d347 d349 d371; d349: d326 d348 d350 d372; d350: d327 d349 d351 d373; d351: d328 d350 d352 d374; d352: d329 d351 d353 d375; d353: d330 d352 d354 d376; d354: d331 d353 d355 d377; d355: d332 d354 d356 d378; d356: d333 d355 d357 d379; d357: d334 d356 d358 d380; d358: d335 d357 d359 d381; d359: d336 d358 d360 d382; d360: d337 d359 d361 d383; d361: d338 d360 d362 d384; d362: d339 d361 d363 d385; d363: d340 d362 d364 d386; d364: d341 d363 d365 d387; d365: d342 d364 d366 d388; d366: d343 d365 d367 d389; d367: d344 d366 d368 d390; d368: d344 d345 d367 d391; d369: d346 d347 d370 d392; d370: d347 d369 d371 d393; d371: d348 d370 d372 d394; d372: d349 d371 d373 d395; d373: d350 d372 d374 d396; d374: d351 d373 d375 d397; d375: d352 d374 d376 d398; d376: d353 d375 d377 d399; d377: d354 d376 d378 d400; d378: d355 d377 d379 d401; d379: d356 d378 d380 d402; d380: d357 d379 d381 d403; d381: d358 d380 d382 d404; d382: d359 d381 d383 d405; d383: d360 d382 d384 d406; d384: d361 d383 d385 d407; d385: d362 d384 d386 d408; d386: d363 d385 d387 d409; d387: d364 d386 d388 d410; d388: d365 d387 d389 d411; d389: d366 d388 d390 d412; d390: d367 d389 d391 d413; d391: d367 d368 d390 d414; d392: d369 d370 d393 d415; d393: d370 d392 d394 d416; d394: d371 d393 d395 d417; d395: d372 d394 d396 d418; d396: d373 d395 d397 d419; d397: d374 d396 d398 d420; d398: d375 d397 d399 d421; d399: d376 d398 d400 d422; d400: d377 d399 d401 d423; d401: d378 d400 d402 d424; d402: d379 d401 d403 d425; d403: d380 d402 d404 d426; d404: d381 d403 d405 d427; d405: d382 d404 d406 d428; d406: d383 d405 d407 d429; d407: d384 d406 d408 d430; d408: d385 d407 d409 d431; d409: d386 d408 d410 d432; d410: d387 d409 d411 d433; d411: d388 d410 d412 d434; d412: d389 d411 d413 d435; d413: d390 d412 d414 d436; d414: d390 d391 d413 d437; d415: d392 d416 d438 d439; d416: d393 d415 d417 d439; d417: d394 d416 d418 d440; d418: d395 d417 d419 d441; d419: d396 d418 d420 d442; d420: d397 d419 d421 d443; d421: d398 d420 d422 d444; d422: d399 d421 d423 d445; d423: d400 d422 d424 d446; d424: d401 d423 d425 d447; d425: d402 d424 d426 d448; d426: d403 d425 d427 d449; d427: d404 d426 d428 d450; d428: d405 d427 d429 d451; d429: d406 d428 d430 d452; d430: d407 d429 d431 d453; d431: d408 d430 d432 d454; d432: d409 d431 d433 d455; d433: d410 d432 d434 d456; d434: d411 d433 d435 d457; d435: d412 d434 d436 d458; d436: d413 d435 d437 d459; d437: d413 d414 d436 d460; d438: d415 d439 d461 d462; d439: d416 d438 d440 d462; d440: d417 d439 d441 d463; d441: d418 d440 d442 d464; d442: d419 d441 d443 d465; d443: d420 d442 d444 d466; d444: d421 d443 d445 d467; d445: d422 d444 d446 d468; d446: d423 d445 d447 d469; d447: d424 d446 d448 d470; d448: d425 d447 d449 d471; d449: d426 d448 d450 d472; d450: d427 d449 d451 d473; d451: d428 d450 d452 d474; d452: d429 d451 d453 d475; d453: d430 d452 d454 d476; d454: d431 d453 d455 d477; d455: d432 d454 d456 d478; d456: d433 d455 d457 d479; d457: d434 d456 d458 d480; d458: d435 d457 d459 d481; d459: d436 d458 d460 d482; d460: d436 d437 d459 d483; d461: d438 d439 d462 d484; d462: d439 d461 d463 d485; d463: d440 d462 d464 d486; d464: d441 d463 d465 d487; d465: d442 d464 d466 d488; d466: d443 d465 d467 d489; d467: d444 d466 d468 d490; d468: d445 d467 d469 d491; d469: d446 d468 d470 d492; d470: d447 d469 d471 d493; d471: d448 d470 d472 d494; d472: d449 d471 d473 d495; d473: d450 d472 d474 d496; d474: d451 d473 d475 d497; d475: d452 d474 d476 d498; d476: d453 d475 d477 d499; d477: d454 d476 d478 d500; d478: d454 d455 d477 d479; d479: d455 d456 d478 d480; d480: d456 d457 d479 d481; d481: d458 d459 d480 d482; d482: d458 d459 d481 d483; d483: d437 d459 d460 d482; d484: d438 d461 d462 d485; d485: d461 d462 d484 d486; d486: d462 d463 d485 d487; d487: d463 d464 d486 d488; d488: d464 d465 d487 d489; d489: d465 d466 d488 d490; d490: d466 d467 d489 d491; d491: d467 d468 d490 d492; d492: d468 d469 d491 d493; d493: d469 d470 d492 d494; d494: d470 d471 d493 d495; d495: d471 d472 d494 d496; d496: d472 d473 d495 d497; d497: d473 d474 d496 d498; d498: d474 d475 d497 d499; d499: d475 d476 d498 d500; d500: d476 d477 d478 d499"/>
    <text name="formation/informed" data="d1 d21 d41 d61 d81 d101 d121 d141 d161 d181 d201 d221 d241 d261 d281 d301 d321 d341 d361 d381 d401 d421 d441 d461 d481"/>
    <!-- Delta_i per drone: MuJoCo 2.2 holds at most 500 numbers in one field. -->
    <numeric name="formation/offset/d1" size="2" data="-7.41047907 300.831509"/>
    <numeric name="formation/offset/d2" size="2" data="6.73165656 286.689373"/>
    <numeric name="formation/offset/d3" size="2" data="20.8737922 272.547238"/>
    <numeric name="formation/offset/d4" size="2" data="35.0159278 258.405102"/>
    <numeric name="formation/offset/d5" size="2" data="49.1580634 244.262966"/>
    <numeric name="formation/offset/d6" size="2" data="63.3001991 230.120831"/>
    <numeric name="formation/offset/d7" size="2" data="77.4423347 215.978695"/>
    <numeric name="formation/offset/d8" size="2" data="91.5844703 201.83656"/>
    <numeric name="formation/offset/d9" size="2" data="105.726606 187.694424"/>
    <numeric name="formation/offset/d10" size="2" data="119.868742 173.552288"/>
    <numeric name="formation/offset/d11" size="2" data="134.010877 159.410153"/>
    <numeric name="formation/offset/d12" size="2" data="148.153013 145.268017"/>
    <numeric name="formation/offset/d13" size="2" data="162.295148 131.125882"/>
    <numeric name="formation/offset/d14" size="2" data="176.437284 116.983746"/>
    <numeric name="formation/offset/d15" size="2" data="190.57942 102.84161"/>
    <numeric name="formation/offset/d16" size="2" data="204.721555 88.6994746"/>
    <numeric name="formation/offset/d17" size="2" data="218.863691 74.557339"/>
    <numeric name="formation/offset/d18" size="2" data="233.005827 60.4152034"/>
    <numeric name="formation/offset/d19" size="2" data="247.147962 46.2730678"/>
    <numeric name="formation/offset/d20" size="2" data="261.290098 32.1309321"/>
    <numeric name="formation/offset/d21" size="2" data="275.432233 17.9887965"/>
    <numeric name="formation/offset/d22" size="2" data="289.574369 3.84666089"/>
    <numeric name="formation/offset/d23" size="2" data="303.716505 -10.2954747"/>
    <numeric name="formation/offset/d24" size="2" data="-21.5526147 286.689373"/>
    <numeric name="formation/offset/d25" size="2" data="-7.41047907 272.547238"/>
    <numeric name="formation/offset/d26" size="2" data="6.73165656 258.405102"/>
    <numeric name="formation/offset/d27" size="2" data="20.8737922 244.262966"/>
    <numeric name="formation/offset/d28" size="2" data="35.0159278 230.120831"/>
    <numeric name="formation/offset/d29" size="2" data="49.1580634 215.978695"/>
    <numeric name="formation/offset/d30" size="2" data="63.3001991 201.83656"/>
    <numeric name="formation/offset/d31" size="2" data="77.4423347 187.694424"/>
    <numeric name="formation/offset/d32" size="2" data="91.5844703 173.552288"/>
    <numeric name="formation/offset/d33" size="2" data="105.726606 159.410153"/>
    <numeric name="formation/offset/d34" size="2" data="119.868742 145.268017"/>
    <numeric name="formation/offset/d35" size="2" data="134.010877 131.125882"/>
    <numeric name="formation/offset/d36" size="2" data="148.153013 116.983746"/>
    <numeric name="formation/offset/d37" size="2" data="162.295148 102.84161"/>
    <numeric name="formation/offset/d38" size="2" data="176.437284 88.6994746"/>
    <numeric name="formation/offset/d39" size="2" data="190.57942 74.557339"/>
    <numeric name="formation/offset/d40" size="2" data="204.721555 60.4152034"/>
    <numeric name="formation/offset/d41" size="2" data="218.863691 46.2730678"/>
    <numeric name="formation/offset/d42" size="2" data="233.005827 32.1309321"/>
    <numeric name="formation/offset/d43" size="2" data="247.147962 17.9887965"/>
    <numeric name="formation/offset/d44" size="2" data="261.290098 3.84666089"/>
    <numeric name="formation/offset/d45" size="2" data="275.432233 -10.2954747"/>
    <numeric name="formation/offset/d46" size="2" data="289.574369 -24.4376104"/>
    <numeric name="formation/offset/d47" size="2" data="-35.6947503 272.547238"/>
    <numeric name="formation/offset/d48" size="2" data="-21.5526147 258.405102"/>
    <numeric name="formation/offset/d49" size="2" data="-7.41047907 244.262966"/>
    <numeric name="formation/offset/d50" size="2" data="6.73165656 230.120831"/>
    <numeric name="formation/offset/d51" size="2" data="20.8737922 215.978695"/>
    <numeric name="formation/offset/d52" size="2" data="35.0159278 201.83656"/>
    <numeric name="formation/offset/d53" size="2" data="49.1580634 187.694424"/>
    <numeric name="formation/offset/d54" size="2" data="63.3001991 173.552288"/>
    <numeric name="formation/offset/d55" size="2" data="77.4423347 159.410153"/>
    <numeric name="formation/offset/d56" size="2" data="91.5844703 145.268017"/>
    <numeric name="formation/offset/d57" size="2" data="105.726606 131.125882"/>
    <numeric name="formation/offset/d58" size="2" data="119.868742 116.983746"/>
    <numeric name="formation/offset/d59" size="2" data="134.010877 102.84161"/>
    <numeric name="formation/offset/d60" size="2" data="148.153013 88.6994746"/>
    <numeric name="formation/offset/d61" size="2" data="162.295148 74.557339"/>
    <numeric name="formation/offset/d62" size="2" data="176.437284 60.4152034"/>
    <numeric name="formation/offset/d63" size="2" data="190.57942 46.2730678"/>
    <numeric name="formation/offset/d64" size="2" data="204.721555 32.1309321"/>
    <numeric name="formation/offset/d65" size="2" data="218.863691 17.9887965"/>
    <numeric name="formation/offset/d66" size="2" data="233.005827 3.84666089"/>
    <numeric name="formation/offset/d67" size="2" data="247.147962 -10.2954747"/>
    <numeric name="formation/offset/d68" size="2" data="261.290098 -24.4376104"/>
    <numeric name="formation/offset/d69" size="2" data="275.432233 -38.579746"/>
    <numeric name="formation/offset/d70" size="2" data="-49.8368859 258.405102"/>
    <numeric name="formation/offset/d71" size="2" data="-35.6947503 244.262966"/>
    <numeric name="formation/offset/d72" size="2" data="-21.5526147 230.120831"/>
    <numeric name="formation/offset/d73" size="2" data="-7.41047907 215.978695"/>
    <numeric name="formation/offset/d74" size="2" data="6.73165656 201.83656"/>
    <numeric name="formation/offset/d75" size="2" data="20.8737922 187.694424"/>
    <numeric name="formation/offset/d76" size="2" data="35.0159278 173.552288"/>
    <numeric name="formation/offset/d77" size="2" data="49.1580634 159.410153"/>
    <numeric name="formation/offset/d78" size="2" data="63.3001991 145.268017"/>
    <numeric name="formation/offset/d79" size="2" data="77.4423347 131.125882"/>
    <numeric name="formation/offset/d80" size="2" data="91.5844703 116.983746"/>
    <numeric name="formation/offset/d81" size="2" data="105.726606 102.84161"/>
    <numeric name="formation/offset/d82" size="2" data="119.868742 88.6994746"/>
    <numeric name="formation/offset/d83" size="2" data="134.010877 74.557339"/>
    <numeric name="formation/offset/d84" size="2" data="148.153013 60.4152034"/>
    <numeric name="formation/offset/d85" size="2" data="162.295148 46.2730678"/>
    <numeric name="formation/offset/d86" size="2" data="176.437284 32.1309321"/>
    <numeric name="formation/offset/d87" size="2" data="190.57942 17.9887965"/>
    <numeric name="formation/offset/d88" size="2" data="204.721555 3.84666089"/>
    <numeric name="formation/offset/d89" size="2" data="218.863691 -10.2954747"/>
    <numeric name="formation/offset/d90" size="2" data="233.005827 -24.4376104"/>
    <numeric name="formation/offset/d91" size="2" data="247.147962 -38.579746"/>
    <numeric name="formation/offset/d92" size="2" data="261.290098 -52.7218816"/>
    <numeric name="formation/offset/d93" size="2" data="-63.9790216 244.262966"/>
    <numeric name="formation/offset/d94" size="2" data="-49.8368859 230.120831"/>
    <numeric name="formation/offset/d95" size="2" data="-35.6947503 215.978695"/>
    <numeric name="formation/offset/d96" size="2" data="-21.5526147 201.83656"/>
    <numeric name="formation/offset/d97" size="2" data="-7.41047907 187.694424"/>
    <numeric name="formation/offset/d98" size="2" data="6.73165656 173.552288"/>
    <numeric name="formation/offset/d99" size="2" data="20.8737922 159.410153"/>
    <numeric name="formation/offset/d100" size="2" data="35.0159278 145.268017"/>
    <numeric name="formation/offset/d101" size="2" data="49.1580634 131.125882"/>
    <numeric name="formation/offset/d102" size="2" data="63.3001991 116.983746"/>
    <numeric name="formation/offset/d103" size="2" data="77.4423347 102.84161"/>
    <numeric name="formation/offset/d104" size="2" data="91.5844703 88.6994746"/>
    <numeric name="formation/offset/d105" size="2" data="105.726606 74.557339"/>
    <numeric name="formation/offset/d106" size="2" data="119.868742 60.4152034"/>
    <numeric name="formation/offset/d107" size="2" data="134.010877 46.2730678"/>
    <numeric name="formation/offset/d108" size="2" data="148.153013 32.1309321"/>
    <numeric name="formation/offset/d109" size="2" data="162.295148 17.9887965"/>
    <numeric name="formation/offset/d110" size="2" data="176.437284 3.84666089"/>
    <numeric name="formation/offset/d111" size="2" data="190.57942 -10.2954747"/>
    <numeric name="formation/offset/d112" size="2" data="204.721555 -24.4376104"/>
    <numeric name="formation/offset/d113" size="2" data="218.863691 -38.579746"/>
    <numeric name="formation/offset/d114" size="2" data="233.005827 -52.7218816"/>
    <numeric name="formation/offset/d115" size="2" data="247.147962 -66.8640172"/>
    <numeric name="formation/offset/d116" size="2" data="-78.1211572 230.120831"/>
    <numeric name="formation/offset/d117" size="2" data="-63.9790216 215.978695"/>
    <numeric name="formation/offset/d118" size="2" data="-49.8368859 201.83656"/>
    <numeric name="formation/offset/d119" size="2" data="-35.6947503 187.694424"/>
    <numeric name="formation/offset/d120" size="2" data="-21.5526147 173.552288"/>
    <numeric name="formation/offset/d121" size="2" data="-7.41047907 159.410153"/>
    <numeric name="formation/offset/d122" size="2" data="6.73165656 145.268017"/>
    <numeric name="formation/offset/d123" size="2" data="20.8737922 131.125882"/>
    <numeric name="formation/offset/d124" size="2" data="35.0159278 116.983746"/>
    <numeric name="formation/offset/d125" size="2" data="49.1580634 102.84161"/>
    <numeric name="formation/offset/d126" size="2" data="63.3001991 88.6994746"/>
    <numeric name="formation/offset/d127" size="2" data="77.4423347 74.557339"/>
    <numeric name="formation/offset/d128" size="2" data="91.5844703 60.4152034"/>
    <numeric name="formation/offset/d129" size="2" data="105.726606 46.2730678"/>
    <numeric name="formation/offset/d130" size="2" data="119.868742 32.1309321"/>
    <numeric name="formation/offset/d131" size="2" data="134.010877 17.9887965"/>
    <numeric name="formation/offset/d132" size="2" data="148.153013 3.84666089"/>
    <numeric name="formation/offset/d133" size="2" data="162.295148 -10.2954747"/>
    <numeric name="formation/offset/d134" size="2" data="176.437284 -24.4376104"/>
    <numeric name="formation/offset/d135" size="2" data="190.57942 -38.579746"/>
    <numeric name="formation/offset/d136" size="2" data="204.721555 -52.7218816"/>
    <numeric name="formation/offset/d137" size="2" data="218.863691 -66.8640172"/>
    <numeric name="formation/offset/d138" size="2" data="233.005827 -81.0061529"/>
    <numeric name="formation/offset/d139" size="2" data="-92.2632928 215.978695"/>
    <numeric name="formation/offset/d140" size="2" data="-78.1211572 201.83656"/>
    <numeric name="formation/offset/d141" size="2" data="-63.9790216 187.694424"/>
    <numeric name="formation/offset/d142" size="2" data="-49.8368859 173.552288"/>
    <numeric name="formation/offset/d143" size="2" data="-35.6947503 159.410153"/>
    <numeric name="formation/offset/d144" size="2" data="-21.5526147 145.268017"/>
    <numeric name="formation/offset/d145" size="2" data="-7.41047907 131.125882"/>
    <numeric name="formation/offset/d146" size="2" data="6.73165656 116.983746"/>
    <numeric name="formation/offset/d147" size="2" data="20.8737922 102.84161"/>
    <numeric name="formation/offset/d148" size="2" data="35.0159278 88.6994746"/>
    <numeric name="formation/offset/d149" size="2" data="49.1580634 74.557339"/>
    <numeric name="formation/offset/d150" size="2" data="63.3001991 60.4152034"/>
    <numeric name="formation/offset/d151" size="2" data="77.4423347 46.2730678"/>
    <numeric name="formation/offset/d152" size="2" data="91.5844703 32.1309321"/>
    <numeric name="formation/offset/d153" size="2" data="105.726606 17.9887965"/>
    <numeric name="formation/offset/d154" size="2" data="119.868742 3.84666089"/>
    <numeric name="formation/offset/d155" size="2" data="134.010877 -10.2954747"/>
    <numeric name="formation/offset/d156" size="2" data="148.153013 -24.4376104"/>
    <numeric name="formation/offset/d157" size="2" data="162.295148 -38.579746"/>
    <numeric name="formation/offset/d158" size="2" data="176.437284 -52.7218816"/>
    <numeric name="formation/offset/d159" size="2" data="190.57942 -66.8640172"/>
    <numeric name="formation/offset/d160" size="2" data="204.721555 -81.0061529"/>
    <numeric name="formation/offset/d161" size="2" data="218.863691 -95.1482885"/>
    <numeric name="formation/offset/d162" size="2" data="-106.405428 201.83656"/>
    <numeric name="formation/offset/d163" size="2" data="-92.2632928 187.694424"/>
    <numeric name="formation/offset/d164" size="2" data="-78.1211572 173.552288"/>
    <numeric name="formation/offset/d165" size="2" data="-63.9790216 159.410153"/>
    <numeric name="formation/offset/d166" size="2" data="-49.8368859 145.268017"/>
    <numeric name="formation/offset/d167" size="2" data="-35.6947503 131.125882"/>
    <numeric name="formation/offset/d168" size="2" data="-21.5526147 116.983746"/>
    <numeric name="formation/offset/d169" size="2" data="-7.41047907 102.84161"/>
    <numeric name="formation/offset/d170" size="2" data="6.73165656 88.6994746"/>
    <numeric name="formation/offset/d171" size="2" data="20.8737922 74.557339"/>
    <numeric name="formation/offset/d172" size="2" data="35.0159278 60.4152034"/>
    <numeric name="formation/offset/d173" size="2" data="49.1580634 46.2730678"/>
    <numeric name="formation/offset/d174" size="2" data="63.3001991 32.1309321"/>
    <numeric name="formation/offset/d175" size="2" data="77.4423347 17.9887965"/>
    <numeric name="formation/offset/d176" size="2" data="91.5844703 3.84666089"/>
    <numeric name="formation/offset/d177" size="2" data="105.726606 -10.2954747"/>
    <numeric name="formation/offset/d178" size="2" data="119.868742 -24.4376104"/>
    <numeric name="formation/offset/d179" size="2" data="134.010877 -38.579746"/>
    <numeric name="formation/offset/d180" size="2" data="148.153013 -52.7218816"/>
    <numeric name="formation/offset/d181" size="2" data="162.295148 -66.8640172"/>
    <numeric name="formation/offset/d182" size="2" data="176.437284 -81.0061529"/>
    <numeric name="formation/offset/d183" size="2" data="190.57942 -95.1482885"/>
    <numeric name="formation/offset/d184" size="2" data="204.721555 -109.290424"/>
    <numeric name="formation/offset/d185" size="2" data="-120.547564 187.694424"/>
    <numeric name="formation/offset/d186" size="2" data="-106.405428 173.552288"/>
    <numeric name="formation/offset/d187" size="2" data="-92.2632928 159.410153"/>
    <numeric name="formation/offset/d188" size="2" data="-78.1211572 145.268017"/>
    <numeric name="formation/offset/d189" size="2" data="-63.9790216 131.125882"/>
    <numeric name="formation/offset/d190" size="2" data="-49.8368859 116.983746"/>
    <numeric name="formation/offset/d191" size="2" data="-35.6947503 102.84161"/>
    <numeric name="formation/offset/d192" size="2" data="-21.5526147 88.6994746"/>
    <numeric name="formation/offset/d193" size="2" data="-7.41047907 74.557339"/>
    <numeric name="formation/offset/d194" size="2" data="6.73165656 60.4152034"/>
    <numeric name="formation/offset/d195" size="2" data="20.8737922 46.2730678"/>
    <numeric name="formation/offset/d196" size="2" data="35.0159278 32.1309321"/>
    <numeric name="formation/offset/d197" size="2" data="49.1580634 17.9887965"/>
    <numeric name="formation/offset/d198" size="2" data="63.3001991 3.84666089"/>
    <numeric name="formation/offset/d199" size="2" data="77.4423347 -10.2954747"/>
    <numeric name="formation/offset/d200" size="2" data="91.5844703 -24.4376104"/>
    <numeric name="formation/offset/d201" size="2" data="105.726606 -38.579746"/>
    <numeric name="formation/offset/d202" size="2" data="119.868742 -52.7218816"/>
    <numeric name="formation/offset/d203" size="2" data="134.010877 -66.8640172"/>
    <numeric name="formation/offset/d204" size="2" data="148.153013 -81.0061529"/>
    <numeric name="formation/offset/d205" size="2" data="162.295148 -95.1482885"/>
    <numeric name="formation/offset/d206" size="2" data="176.437284 -109.290424"/>
    <numeric name="formation/offset/d207" size="2" data="190.57942 -123.43256"/>
    <numeric name="formation/offset/d208" size="2" data="-134.6897 173.552288"/>
    <numeric name="formation/offset/d209" size="2" data="-120.547564 159.410153"/>
    <numeric name="formation/offset/d210" size="2" data="-106.405428 145.268017"/>
    <numeric name="formation/offset/d211" size="2" data="-92.2632928 131.125882"/>
    <numeric name="formation/offset/d212" size="2" data="-78.1211572 116.983746"/>
    <numeric name="formation/offset/d213" size="2" data="-63.9790216 102.84161"/>
    <numeric name="formation/offset/d214" size="2" data="-49.8368859 88.6994746"/>
    <numeric name="formation/offset/d215" size="2" data="-35.6947503 74.557339"/>
    <numeric name="formation/offset/d216" size="2" data="-21.5526147 60.4152034"/>
    <numeric name="formation/offset/d217" size="2" data="-7.41047907 46.2730678"/>
    <numeric name="formation/offset/d218" size="2" data="6.73165656 32.1309321"/>
    <numeric name="formation/offset/d219" size="2" data="20.8737922 17.9887965"/>
    <numeric name="formation/offset/d220" size="2" data="35.0159278 3.84666089"/>
    <numeric name="formation/offset/d221" size="2" data="49.1580634 -10.2954747"/>
    <numeric name="formation/offset/d222" size="2" data="63.3001991 -24.4376104"/>
    <numeric name="formation/offset/d223" size="2" data="77.4423347 -38.579746"/>
    <numeric name="formation/offset/d224" size="2" data="91.5844703 -52.7218816"/>
    <numeric name="formation/offset/d225" size="2" data="105.726606 -66.8640172"/>
    <numeric name="formation/offset/d226" size="2" data="119.868742 -81.0061529"/>
    <numeric name="formation/offset/d227" size="2" data="134.010877 -95.1482885"/>
    <numeric name="formation/offset/d228" size="2" data="148.153013 -109.290424"/>
    <numeric name="formation/offset/d229" size="2" data="162.295148 -123.43256"/>
    <numeric name="formation/offset/d230" size="2" data="176.437284 -137.574695"/>
    <numeric name="formation/offset/d231" size="2" data="-148.831835 159.410153"/>
    <numeric name="formation/offset/d232" size="2" data="-134.6897 145.268017"/>
    <numeric name="formation/offset/d233" size="2" data="-120.547564 131.125882"/>
    <numeric name="formation/offset/d234" size="2" data="-106.405428 116.983746"/>
    <numeric name="formation/offset/d235" size="2" data="-92.2632928 102.84161"/>
    <numeric name="formation/offset/d236" size="2" data="-78.1211572 88.6994746"/>
    <numeric name="formation/offset/d237" size="2" data="-63.9790216 74.557339"/>
    <numeric name="formation/offset/d238" size="2" data="-49.8368859 60.4152034"/>
    <numeric name="formation/offset/d239" size="2" data="-35.6947503 46.2730678"/>
    <numeric name="formation/offset/d240" size="2" data="-21.5526147 32.1309321"/>
    <numeric name="formation/offset/d241" size="2" data="-7.41047907 17.9887965"/>
    <numeric name="formation/offset/d242" size="2" data="6.73165656 3.84666089"/>
    <numeric name="formation/offset/d243" size="2" data="20.8737922 -10.2954747"/>
    <numeric name="formation/offset/d244" size="2" data="35.0159278 -24.4376104"/>
    <numeric name="formation/offset/d245" size="2" data="49.1580634 -38.579746"/>
    <numeric name="formation/offset/d246" size="2" data="63.3001991 -52.7218816"/>
    <numeric name="formation/offset/d247" size="2" data="77.4423347 -66.8640172"/>
    <numeric name="formation/offset/d248" size="2" data="91.5844703 -81.0061529"/>
    <numeric name="formation/offset/d249" size="2" data="105.726606 -95.1482885"/>
    <numeric name="formation/offset/d250" size="2" data="119.868742 -109.290424"/>
    <numeric name="formation/offset/d251" size="2" data="134.010877 -123.43256"/>
    <numeric name="formation/offset/d252" size="2" data="148.153013 -137.574695"/>
    <numeric name="formation/offset/d253" size="2" data="162.295148 -151.716831"/>
    <numeric name="formation/offset/d254" size="2" data="-162.973971 145.268017"/>
    <numeric name="formation/offset/d255" size="2" data="-148.831835 131.125882"/>
    <numeric name="formation/offset/d256" size="2" data="-134.6897 116.983746"/>
    <numeric name="formation/offset/d257" size="2" data="-120.547564 102.84161"/>
    <numeric name="formation/offset/d258" size="2" data="-106.405428 88.6994746"/>
    <numeric name="formation/offset/d259" size="2" data="-92.2632928 74.557339"/>
    <numeric name="formation/offset/d260" size="2" data="-78.1211572 60.4152034"/>
    <numeric name="formation/offset/d261" size="2" data="-63.9790216 46.2730678"/>
    <numeric name="formation/offset/d262" size="2" data="-49.8368859 32.1309321"/>
    <numeric name="formation/offset/d263" size="2" data="-35.6947503 17.9887965"/>
    <numeric name="formation/offset/d264" size="2" data="-21.5526147 3.84666089"/>
    <numeric name="formation/offset/d265" size="2" data="-7.41047907 -10.2954747"/>
    <numeric name="formation/offset/d266" size="2" data="6.73165656 -24.4376104"/>
    <numeric name="formation/offset/d267" size="2" data="20.8737922 -38.579746"/>
    <numeric name="formation/offset/d268" size="2" data="35.0159278 -52.7218816"/>
    <numeric name="formation/offset/d269" size="2" data="49.1580634 -66.8640172"/>
    <numeric name="formation/offset/d270" size="2" data="63.3001991 -81.0061529"/>
    <numeric name="formation/offset/d271" size="2" data="77.4423347 -95.1482885"/>
    <numeric name="formation/offset/d272" size="2" data="91.5844703 -109.290424"/>
    <numeric name="formation/offset/d273" size="2" data="105.726606 -123.43256"/>
    <numeric name="formation/offset/d274" size="2" data="119.868742 -137.574695"/>
    <numeric name="formation/offset/d275" size="2" data="134.010877 -151.716831"/>
    <numeric name="formation/offset/d276" size="2" data="148.153013 -165.858967"/>
    <numeric name="formation/offset/d277" size="2" data="-177.116107 131.125882"/>
    <numeric name="formation/offset/d278" size="2" data="-162.973971 116.983746"/>
    <numeric name="formation/offset/d279" size="2" data="-148.831835 102.84161"/>
    <numeric name="formation/offset/d280" size="2" data="-134.6897 88.6994746"/>
    <numeric name="formation/offset/d281" size="2" data="-120.547564 74.557339"/>
    <numeric name="formation/offset/d282" size="2" data="-106.405428 60.4152034"/>
    <numeric name="formation/offset/d283" size="2" data="-92.2632928 46.2730678"/>
    <numeric name="formation/offset/d284" size="2" data="-78.1211572 32.1309321"/>
    <numeric name="formation/offset/d285" size="2" data="-63.9790216 17.9887965"/>
    <numeric name="formation/offset/d286" size="2" data="-49.8368859 3.84666089"/>
    <numeric name="formation/offset/d287" size="2" data="-35.6947503 -10.2954747"/>
    <numeric name="formation/offset/d288" size="2" data="-21.5526147 -24.4376104"/>
    <numeric name="formation/offset/d289" size="2" data="-7.41047907 -38.579746"/>
    <numeric name="formation/offset/d290" size="2" data="6.73165656 -52.7218816"/>
    <numeric name="formation/offset/d291" size="2" data="20.8737922 -66.8640172"/>
    <numeric name="formation/offset/d292" size="2" data="35.0159278 -81.0061529"/>
    <numeric name="formation/offset/d293" size="2" data="49.1580634 -95.1482885"/>
    <numeric name="formation/offset/d294" size="2" data="63.3001991 -109.290424"/>
    <numeric name="formation/offset/d295" size="2" data="77.4423347 -123.43256"/>
    <numeric name="formation/offset/d296" size="2" data="91.5844703 -137.574695"/>
    <numeric name="formation/offset/d297" size="2" data="105.726606 -151.716831"/>
    <numeric name="formation/offset/d298" size="2" data="119.868742 -165.858967"/>
    <numeric name="formation/offset/d299" size="2" data="134.010877 -180.001102"/>
    <numeric name="formation/offset/d300" size="2" data="-191.258242 116.983746"/>
    <numeric name="formation/offset/d301" size="2" data="-177.116107 102.84161"/>
    <numeric name="formation/offset/d302" size="2" data="-162.973971 88.6994746"/>
    <numeric name="formation/offset/d303" size="2" data="-148.831835 74.557339"/>
    <numeric name="formation/offset/d304" size="2" data="-134.6897 60.4152034"/>
    <numeric name="formation/offset/d305" size="2" data="-120.547564 46.2730678"/>
    <numeric name="formation/offset/d306" size="2" data="-106.405428 32.1309321"/>
    <numeric name="formation/offset/d307" size="2" data="-92.2632928 17.9887965"/>
    <numeric name="formation/offset/d308" size="2" data="-78.1211572 3.84666089"/>
    <numeric name="formation/offset/d309" size="2" data="-63.9790216 -10.2954747"/>
    <numeric name="formation/offset/d310" size="2" data="-49.8368859 -24.4376104"/>
    <numeric name="formation/offset/d311" size="2" data="-35.6947503 -38.579746"/>
    <numeric name="formation/offset/d312" size="2" data="-21.5526147 -52.7218816"/>
    <numeric name="formation/offset/d313" size="2" data="-7.41047907 -66.8640172"/>
    <numeric name="formation/offset/d314" size="2" data="6.73165656 -81.0061529"/>
    <numeric name="formation/offset/d315" size="2" data="20.8737922 -95.1482885"/>
    <numeric name="formation/offset/d316" size="2" data="35.0159278 -109.290424"/>
    <numeric name="formation/offset/d317" size="2" data="49.1580634 -123.43256"/>
    <numeric name="formation/offset/d318" size="2" data="63.3001991 -137.574695"/>
    <numeric name="formation/offset/d319" size="2" data="77.4423347 -151.716831"/>
    <numeric name="formation/offset/d320" size="2" data="91.5844703 -165.858967"/>
    <numeric name="formation/offset/d321" size="2" data="105.726606 -180.001102"/>
    <numeric name="formation/offset/d322" size="2" data="119.868742 -194.143238"/>
    <numeric name="formation/offset/d323" size="2" data="-205.400378 102.84161"/>
    <numeric name="formation/offset/d324" size="2" data="-191.258242 88.6994746"/>
    <numeric name="formation/offset/d325" size="2" data="-177.116107 74.557339"/>
    <numeric name="formation/offset/d326" size="2" data="-162.973971 60.4152034"/>
    <numeric name="formation/offset/d327" size="2" data="-148.831835 46.2730678"/>
    <numeric name="formation/offset/d328" size="2" data="-134.6897 32.1309321"/>
    <numeric name="formation/offset/d329" size="2" data="-120.547564 17.9887965"/>
    <numeric name="formation/offset/d330" size="2" data="-106.405428 3.84666089"/>
    <numeric name="formation/offset/d331" size="2" data="-92.2632928 -10.2954747"/>
    <numeric name="formation/offset/d332" size="2" data="-78.1211572 -24.4376104"/>
    <numeric name="formation/offset/d333" size="2" data="-63.9790216 -38.579746"/>
    <numeric name="formation/offset/d334" size="2" data="-49.8368859 -52.7218816"/>
    <numeric name="formation/offset/d335" size="2" data="-35.6947503 -66.8640172"/>
    <numeric name="formation/offset/d336" size="2" data="-21.5526147 -81.0061529"/>
    <numeric name="formation/offset/d337" size="2" data="-7.41047907 -95.1482885"/>
    <numeric name="formation/offset/d338" size="2" data="6.73165656 -109.290424"/>
    <numeric name="formation/offset/d339" size="2" data="20.8737922 -123.43256"/>
    <numeric name="formation/offset/d340" size="2" data="35.0159278 -137.574695"/>
    <numeric name="formation/offset/d341" size="2" data="49.1580634 -151.716831"/>
    <numeric name="formation/offset/d342" size="2" data="63.3001991 -165.858967"/>
    <numeric name="formation/offset/d343" size="2" data="77.4423347 -180.001102"/>
    <numeric name="formation/offset/d344" size="2" data="91.5844703 -194.143238"/>
    <numeric name="formation/offset/d345" size="2" data="105.726606 -208.285373"/>
    <numeric name="formation/offset/d346" size="2" data="-219.542513 88.6994746"/>
    <numeric name="formation/offset/d347" size="2" data="-205.400378 74.557339"/>
    <numeric name="formation/offset/d348" size="2" data="-191.258242 60.4152034"/>
    <numeric name="formation/offset/d349" size="2" data="-177.116107 46.2730678"/>
    <numeric name="formation/offset/d350" size="2" data="-162.973971 32.1309321"/>
    <numeric name="formation/offset/d351" size="2" data="-148.831835 17.9887965"/>
    <numeric name="formation/offset/d352" size="2" data="-134.6897 3.84666089"/>
    <numeric name="formation/offset/d353" size="2" data="-120.547564 -10.2954747"/>
    <numeric name="formation/offset/d354" size="2" data="-106.405428 -24.4376104"/>
    <numeric name="formation/offset/d355" size="2" data="-92.2632928 -38.579746"/>
    <numeric name="formation/offset/d356" size="2" data="-78.1211572 -52.7218816"/>
    <numeric name="formation/offset/d357" size="2" data="-63.9790216 -66.8640172"/>
    <numeric name="formation/offset/d358" size="2" data="-49.8368859 -81.0061529"/>
    <numeric name="formation/offset/d359" size="2" data="-35.6947503 -95.1482885"/>
    <numeric name="formation/offset/d360" size="2" data="-21.5526147 -109.290424"/>
    <numeric name="formation/offset/d361" size="2" data="-7.41047907 -123.43256"/>
    <numeric name="formation/offset/d362" size="2" data="6.73165656 -137.574695"/>
    <numeric name="formation/offset/d363" size="2" data="20.8737922 -151.716831"/>
    <numeric name="formation/offset/d364" size="2" data="35.0159278 -165.858967"/>
    <numeric name="formation/offset/d365" size="2" data="49.1580634 -180.001102"/>
    <numeric name="formation/offset/d366" size="2" data="63.3001991 -194.143238"/>
    <numeric name="formation/offset/d367" size="2" data="77.4423347 -208.285373"/>
    <numeric name="formation/offset/d368" size="2" data="91.5844703 -222.427509"/>
    <numeric name="formation/offset/d369" size="2" data="-233.684649 74.557339"/>
    <numeric name="formation/offset/d370" size="2" data="-219.542513 60.4152034"/>
    <numeric name="formation/offset/d371" size="2" data="-205.400378 46.2730678"/>
    <numeric name="formation/offset/d372" size="2" data="-191.258242 32.1309321"/>
    <numeric name="formation/offset/d373" size="2" data="-177.116107 17.9887965"/>
    <numeric name="formation/offset/d374" size="2" data="-162.973971 3.84666089"/>
    <numeric name="formation/offset/d375" size="2" data="-148.831835 -10.2954747"/>
    <numeric name="formation/offset/d376" size="2" data="-134.6897 -24.4376104"/>
    <numeric name="formation/offset/d377" size="2" data="-120.547564 -38.579746"/>
    <numeric name="formation/offset/d378" size="2" data="-106.405428 -52.7218816"/>
    <numeric name="formation/offset/d379" size="2" data="-92.2632928 -66.8640172"/>
    <numeric name="formation/offset/d380" size="2" data="-78.1211572 -81.0061529"/>
    <numeric name="formation/offset/d381" size="2" data="-63.9790216 -95.1482885"/>
    <numeric name="formation/offset/d382" size="2" data="-49.8368859 -109.290424"/>
    <numeric name="formation/offset/d383" size="2" data="-35.6947503 -123.43256"/>
    <numeric name="formation/offset/d384" size="2" data="-21.5526147 -137.574695"/>
    <numeric name="formation/offset/d385" size="2" data="-7.41047907 -151.716831"/>
    <numeric name="formation/offset/d386" size="2" data="6.73165656 -165.858967"/>
    <numeric name="formation/offset/d387" size="2" data="20.8737922 -180.001102"/>
    <numeric name="formation/offset/d388" size="2" data="35.0159278 -194.143238"/>
    <numeric name="formation/offset/d389" size="2" data="49.1580634 -208.285373"/>
    <numeric name="formation/offset/d390" size="2" data="63.3001991 -222.427509"/>
    <numeric name="formation/offset/d391" size="2" data="77.4423347 -236.569645"/>
    <numeric name="formation/offset/d392" size="2" data="-247.826785 60.4152034"/>
    <numeric name="formation/offset/d393" size="2" data="-233.684649 46.2730678"/>
    <numeric name="formation/offset/d394" size="2" data="-219.542513 32.1309321"/>
    <numeric name="formation/offset/d395" size="2" data="-205.400378 17.9887965"/>
    <numeric name="formation/offset/d396" size="2" data="-191.258242 3.84666089"/>
    <numeric name="formation/offset/d397" size="2" data="-177.116107 -10.2954747"/>
    <numeric name="formation/offset/d398" size="2" data="-162.973971 -24.4376104"/>
    <numeric name="formation/offset/d399" size="2" data="-148.831835 -38.579746"/>
    <numeric name="formation/offset/d400" size="2" data="-134.6897 -52.7218816"/>
    <numeric name="formation/offset/d401" size="2" data="-120.547564 -66.8640172"/>
    <numeric name="formation/offset/d402" size="2" data="-106.405428 -81.0061529"/>
    <numeric name="formation/offset/d403" size="2" data="-92.2632928 -95.1482885"/>
    <numeric name="formation/offset/d404" size="2" data="-78.1211572 -109.290424"/>
    <numeric name="formation/offset/d405" size="2" data="-63.9790216 -123.43256"/>
    <numeric name="formation/offset/d406" size="2" data="-49.8368859 -137.574695"/>
    <numeric name="formation/offset/d407" size="2" data="-35.6947503 -151.716831"/>
    <numeric name="formation/offset/d408" size="2" data="-21.5526147 -165.858967"/>
    <numeric name="formation/offset/d409" size="2" data="-7.41047907 -180.001102"/>
    <numeric name="formation/offset/d410" size="2" data="6.73165656 -194.143238"/>
    <numeric name="formation/offset/d411" size="2" data="20.8737922 -208.285373"/>
    <numeric name="formation/offset/d412" size="2" data="35.0159278 -222.427509"/>
    <numeric name="formation/offset/d413" size="2" data="49.1580634 -236.569645"/>
    <numeric name="formation/offset/d414" size="2" data="63.3001991 -250.71178"/>
    <numeric name="formation/offset/d415" size="2" data="-261.96892 46.2730678"/>
    <numeric name="formation/offset/d416" size="2" data="-247.826785 32.1309321"/>
    <numeric name="formation/offset/d417" size="2" data="-233.684649 17.9887965"/>
    <numeric name="formation/offset/d418" size="2" data="-219.542513 3.84666089"/>
    <numeric name="formation/offset/d419" size="2" data="-205.400378 -10.2954747"/>
    <numeric name="formation/offset/d420" size="2" data="-191.258242 -24.4376104"/>
    <numeric name="formation/offset/d421" size="2" data="-177.116107 -38.579746"/>
    <numeric name="formation/offset/d422" size="2" data="-162.973971 -52.7218816"/>
    <numeric name="formation/offset/d423" size="2" data="-148.831835 -66.8640172"/>
    <numeric name="formation/offset/d424" size="2" data="-134.6897 -81.0061529"/>
    <numeric name="formation/offset/d425" size="2" data="-120.547564 -95.1482885"/>
    <numeric name="formation/offset/d426" size="2" data="-106.405428 -109.290424"/>
    <numeric name="formation/offset/d427" size="2" data="-92.2632928 -123.43256"/>
    <numeric name="formation/offset/d428" size="2" data="-78.1211572 -137.574695"/>
    <numeric name="formation/offset/d429" size="2" data="-63.9790216 -151.716831"/>
    <numeric name="formation/offset/d430" size="2" data="-49.8368859 -165.858967"/>
    <numeric name="formation/offset/d431" size="2" data="-35.6947503 -180.001102"/>
    <numeric name="formation/offset/d432" size="2" data="-21.5526147 -194.143238"/>
    <numeric name="formation/offset/d433" size="2" data="-7.41047907 -208.285373"/>
    <numeric name="formation/offset/d434" size="2" data="6.73165656 -222.427509"/>
    <numeric name="formation/offset/d435" size="2" data="20.8737922 -236.569645"/>
    <numeric name="formation/offset/d436" size="2" data="35.0159278 -250.71178"/>
    <numeric name="formation/offset/d437" size="2" data="49.1580634 -264.853916"/>
    <numeric name="formation/offset/d438" size="2" data="-276.111056 32.1309321"/>
    <numeric name="formation/offset/d439" size="2" data="-261.96892 17.9887965"/>
    <numeric name="formation/offset/d440" size="2" data="-247.826785 3.84666089"/>
    <numeric name="formation/offset/d441" size="2" data="-233.684649 -10.2954747"/>
    <numeric name="formation/offset/d442" size="2" data="-219.542513 -24.4376104"/>
    <numeric name="formation/offset/d443" size="2" data="-205.400378 -38.579746"/>
    <numeric name="formation/offset/d444" size="2" data="-191.258242 -52.7218816"/>
    <numeric name="formation/offset/d445" size="2" data="-177.116107 -66.8640172"/>
    <numeric name="formation/offset/d446" size="2" data="-162.973971 -81.0061529"/>
    <numeric name="formation/offset/d447" size="2" data="-148.831835 -95.1482885"/>
    <numeric name="formation/offset/d448" size="2" data="-134.6897 -109.290424"/>
    <numeric name="formation/offset/d449" size="2" data="-120.547564 -123.43256"/>
    <numeric name="formation/offset/d450" size="2" data="-106.405428 -137.574695"/>
    <numeric name="formation/offset/d451" size="2" data="-92.2632928 -151.716831"/>
    <numeric name="formation/offset/d452" size="2" data="-78.1211572 -165.858967"/>
    <numeric name="formation/offset/d453" size="2" data="-63.9790216 -180.001102"/>
    <numeric name="formation/offset/d454" size="2" data="-49.8368859 -194.143238"/>
    <numeric name="formation/offset/d455" size="2" data="-35.6947503 -208.285373"/>
    <numeric name="formation/offset/d456" size="2" data="-21.5526147 -222.427509"/>
    <numeric name="formation/offset/d457" size="2" data="-7.41047907 -236.569645"/>
    <numeric name="formation/offset/d458" size="2" data="6.73165656 -250.71178"/>
    <numeric name="formation/offset/d459" size="2" data="20.8737922 -264.853916"/>
    <numeric name="formation/offset/d460" size="2" data="35.0159278 -278.996052"/>
    <numeric name="formation/offset/d461" size="2" data="-290.253192 17.9887965"/>
    <numeric name="formation/offset/d462" size="2" data="-276.111056 3.84666089"/>
    <numeric name="formation/offset/d463" size="2" data="-261.96892 -10.2954747"/>
    <numeric name="formation/offset/d464" size="2" data="-247.826785 -24.4376104"/>
    <numeric name="formation/offset/d465" size="2" data="-233.684649 -38.579746"/>
    <numeric name="formation/offset/d466" size="2" data="-219.542513 -52.7218816"/>
    <numeric name="formation/offset/d467" size="2" data="-205.400378 -66.8640172"/>
    <numeric name="formation/offset/d468" size="2" data="-191.258242 -81.0061529"/>
    <numeric name="formation/offset/d469" size="2" data="-177.116107 -95.1482885"/>
    <numeric name="formation/offset/d470" size="2" data="-162.973971 -109.290424"/>
    <numeric name="formation/offset/d471" size="2" data="-148.831835 -123.43256"/>
    <numeric name="formation/offset/d472" size="2" data="-134.6897 -137.574695"/>
    <numeric name="formation/offset/d473" size="2" data="-120.547564 -151.716831"/>
    <numeric name="formation/offset/d474" size="2" data="-106.405428 -165.858967"/>
    <numeric name="formation/offset/d475" size="2" data="-92.2632928 -180.001102"/>
    <numeric name="formation/offset/d476" size="2" data="-78.1211572 -194.143238"/>
    <numeric name="formation/offset/d477" size="2" data="-63.9790216 -208.285373"/>
    <numeric name="formation/offset/d478" size="2" data="-49.8368859 -222.427509"/>
    <numeric name="formation/offset/d479" size="2" data="-35.6947503 -236.569645"/>
    <numeric name="formation/offset/d480" size="2" data="-21.5526147 -250.71178"/>
    <numeric name="formation/offset/d481" size="2" data="-7.41047907 -264.853916"/>
    <numeric name="formation/offset/d482" size="2" data="6.73165656 -278.996052"/>
    <numeric name="formation/offset/d483" size="2" data="20.8737922 -293.138187"/>
    <numeric name="formation/offset/d484" size="2" data="-304.395327 3.84666089"/>
    <numeric name="formation/offset/d485" size="2" data="-290.253192 -10.2954747"/>
    <numeric name="formation/offset/d486" size="2" data="-276.111056 -24.4376104"/>
    <numeric name="formation/offset/d487" size="2" data="-261.96892 -38.579746"/>
    <numeric name="formation/offset/d488" size="2" data="-247.826785 -52.7218816"/>
    <numeric name="formation/offset/d489" size="2" data="-233.684649 -66.8640172"/>
    <numeric name="formation/offset/d490" size="2" data="-219.542513 -81.0061529"/>
    <numeric name="formation/offset/d491" size="2" data="-205.400378 -95.1482885"/>
    <numeric name="formation/offset/d492" size="2" data="-191.258242 -109.290424"/>
    <numeric name="formation/offset/d493" size="2" data="-177.116107 -123.43256"/>
    <numeric name="formation/offset/d494" size="2" data="-162.973971 -137.574695"/>
    <numeric name="formation/offset/d495" size="2" data="-148.831835 -151.716831"/>
    <numeric name="formation/offset/d496" size="2" data="-134.6897 -165.858967"/>
    <numeric name="formation/offset/d497" size="2" data="-120.547564 -180.001102"/>
    <numeric name="formation/offset/d498" size="2" data="-106.405428 -194.143238"/>
    <numeric name="formation/offset/d499" size="2" data="-92.2632928 -208.285373"/>
    <numeric name="formation/offset/d500" size="2" data="-78.1211572 -222.427509"/>
    <numeric name="formation/target_speed" size="1" data="50"/>
    <numeric name="formation/target_heading" size="1" data="45"/>
    <numeric name="formation/gains" size="4" data="1.5 6 5 10"/>
    <text name="formation/delay" data="random:0.05:0.5:1"/>
    <numeric name="formation/delay_rate_bound" size="1" data="0.5"/>
    <numeric name="formation/sideslip_damping" size="1" data="400"/>
    <!-- Initial state per drone: x y heading, vx vy omega, thrust (the key). -->
    <numeric name="formation/initial/d1" size="7" data="-1.93 848.8 0.258308729 87.0237732 22.9926727 0 0"/>
    <numeric name="formation/initial/d2" size="7" data="44.42 842.83 1.09851023 44.1548565 86.4349018 0 0"/>
    <numeric name="formation/initial/d3" size="7" data="84.52 849.82 0.571246264 83.735815 53.8193728 0 0"/>
    <numeric name="formation/initial/d4" size="7" data="112.79 846.05 0.65275314 73.7772858 56.4069942 0 0"/>
    <numeric name="formation/initial/d5" size="7" data="139.2 840.51 0.753458638 56.603065 53.0980709 0 0"/>
    <numeric name="formation/initial/d6" size="7" data="151.94 833.76 0.378910981 90.4169001 35.9995357 0 0"/>
    <numeric name="formation/initial/d7" size="7" data="167.05 843.76 0.737576142 66.0687954 60.033717 0 0"/>
    <numeric name="formation/initial/d8" size="7" data="192.08 849.38 0.655545667 66.6277304 51.2361986 0 0"/>
    <numeric name="formation/initial/d9" size="7" data="203.27 847.64 0.798837199 64.8503292 66.6172328 0 0"/>
    <numeric name="formation/initial/d10" size="7" data="190.53 824.95 1.14528506 37.2993896 82.3024005 0 0"/>
    <numeric name="formation/initial/d11" size="7" data="221.35 835.28 0.438601241 75.5964381 35.4602389 0 0"/>
    <numeric name="formation/initial/d12" size="7" data="209.74 819.33 1.1397 34.4782123 74.9610097 0 0"/>
    <numeric name="formation/initial/d13" size="7" data="210.38 813.73 0.537212344 78.8861045 46.9882423 0 0"/>
    <numeric name="formation/initial/d14" size="7" data="246.87 832.03 0.743161195 62.3968852 57.3366925 0 0"/>
    <numeric name="formation/initial/d15" size="7" data="221.6 801.52 0.730071226 65.5786186 58.6958676 0 0"/>
    <numeric name="formation/initial/d16" size="7" data="232.28 793.63 0.657989128 75.482725 58.3396796 0 0"/>
    <numeric name="formation/initial/d17" size="7" data="243.31 796.63 0.175580123 82.4229896 14.6224101 0 0"/>
    <numeric name="formation/initial/d18" size="7" data="237.64 743.62 0.276634686 93.5236973 26.5527105 0 0"/>
    <numeric name="formation/initial/d19" size="7" data="239.85 721.96 1.09100532 35.5150265 68.2528131 0 0"/>
    <numeric name="formation/initial/d20" size="7" data="239.21 700.66 0.940907 58.0337309 79.6132934 0 0"/>
    <numeric name="formation/initial/d21" size="7" data="235.4 680.74 0.240157305 94.6143886 23.1694965 0 0"/>
    <numeric name="formation/initial/d22" size="7" data="229.13 640.58 0.451167612 75.0008844 36.3376243 0 0"/>
    <numeric name="formation/initial/d23" size="7" data="246.6 539.05 0.47734755 79.4598612 41.1001466 0 0"/>
    <numeric name="formation/initial/d24" size="7" data="-62.97 836.29 0.816465024 61.193864 65.1192798 0 0"/>
    <numeric name="formation/initial/d25" size="7" data="13.75 825.24 0.72431164 57.6621009 51.0151175 0 0"/>
    <numeric name="formation/initial/d26" size="7" data="23.57 831.83 0.513301333 72.7653318 41.0178911 0 0"/>
    <numeric name="formation/initial/d27" size="7" data="65.37 829.08 1.19380521 31.470968 79.4865918 0 0"/>
    <numeric name="formation/initial/d28" size="7" data="81.14 824.7 0.865334243 58.0694223 68.1831049 0 0"/>
    <numeric name="formation/initial/d29" size="7" data="110.98 826.71 0.985412896 46.8867634 70.730835 0 0"/>
    <numeric name="formation/initial/d30" size="7" data="127.83 820.56 0.347669587 85.2451463 30.8919719 0 0"/>
    <numeric name="formation/initial/d31" size="7" data="145.96 821.54 0.46774824 86.0006436 43.442051 0 0"/>
    <numeric name="formation/initial/d32" size="7" data="169.26 822.73 0.589223155 79.1882434 52.9318865 0 0"/>
    <numeric name="formation/initial/d33" size="7" data="164.2 817.53 0.626398669 62.2838684 45.0694369 0 0"/>
    <numeric name="formation/initial/d34" size="7" data="168.75 799.25 0.643677428 65.1433833 48.8754868 0 0"/>
    <numeric name="formation/initial/d35" size="7" data="172.23 789.74 0.614181364 62.2168993 43.872934 0 0"/>
    <numeric name="formation/initial/d36" size="7" data="201.33 792.63 0.910538271 51.954396 66.906837 0 0"/>
    <numeric name="formation/initial/d37" size="7" data="215.52 794.28 0.522900644 65.9050898 37.9889988 0 0"/>
    <numeric name="formation/initial/d38" size="7" data="206.5 775.02 0.927642497 56.0560285 74.7954716 0 0"/>
    <numeric name="formation/initial/d39" size="7" data="231.02 776.83 0.37472219 76.924168 30.2547181 0 0"/>
    <numeric name="formation/initial/d40" size="7" data="204.29 734.84 0.695862773 71.9225102 60.0725947 0 0"/>
    <numeric name="formation/initial/d41" size="7" data="220.36 743.86 1.19485241 32.4597926 82.235576 0 0"/>
    <numeric name="formation/initial/d42" size="7" data="206.8 664.16 0.6843436 58.3372644 47.5956687 0 0"/>
    <numeric name="formation/initial/d43" size="7" data="216.13 636.65 1.18298417 28.524907 69.8284654 0 0"/>
    <numeric name="formation/initial/d44" size="7" data="216.22 611.02 1.30411002 20.9089732 76.5352889 0 0"/>
    <numeric name="formation/initial/d45" size="7" data="234.89 590.87 1.28019901 23.1082052 77.2685793 0 0"/>
    <numeric name="formation/initial/d46" size="7" data="245.26 526.2 0.63844144 62.8447794 46.6386246 0 0"/>
    <numeric name="formation/initial/d47" size="7" data="-87.31 840.53 0.454309204 85.75 41.8786629 0 0"/>
    <numeric name="formation/initial/d48" size="7" data="-29.98 830.62 0.629016662 62.6265692 45.5677005 0 0"/>
    <numeric name="formation/initial/d49" size="7" data="-7.63 818.46 1.07058496 46.2009293 84.5277649 0 0"/>
    <numeric name="formation/initial/d50" size="7" data="2.47 815.33 0.407010782 75.8155294 32.6827033 0 0"/>
    <numeric name="formation/initial/d51" size="7" data="55.96 814.97 1.05662233 41.3715465 73.2432218 0 0"/>
    <numeric name="formation/initial/d52" size="7" data="93.63 809.7 0.987332758 54.3590583 82.3459876 0 0"/>
    <numeric name="formation/initial/d53" size="7" data="102.6 815.41 0.291469985 90.7057903 27.2130412 0 0"/>
    <numeric name="formation/initial/d54" size="7" data="102.28 781.89 0.464083048 68.9632005 34.519145 0 0"/>
    <numeric name="formation/initial/d55" size="7" data="128.03 788.37 0.675267888 76.8206996 61.5229754 0 0"/>
    <numeric name="formation/initial/d56" size="7" data="146.6 792.23 0.861145453 57.5986967 67.0593031 0 0"/>
    <numeric name="formation/initial/d57" size="7" data="131.97 768.39 1.04073983 38.1360566 65.079383 0 0"/>
    <numeric name="formation/initial/d58" size="7" data="163.16 779.96 0.860447321 57.8280865 67.2313529 0 0"/>
    <numeric name="formation/initial/d59" size="7" data="166.56 745.36 0.400029465 83.3549815 35.244816 0 0"/>
    <numeric name="formation/initial/d60" size="7" data="175.11 751.27 0.817512222 67.3298626 71.7994046 0 0"/>
    <numeric name="formation/initial/d61" size="7" data="197.01 768.81 0.944397658 50.6913919 70.053149 0 0"/>
    <numeric name="formation/initial/d62" size="7" data="197.32 726.82 0.444011762 88.2446407 41.9771578 0 0"/>
    <numeric name="formation/initial/d63" size="7" data="192.04 689.43 0.226369204 81.0968677 18.6779671 0 0"/>
    <numeric name="formation/initial/d64" size="7" data="185.78 661.6 1.08856185 37.5506461 71.7362522 0 0"/>
    <numeric name="formation/initial/d65" size="7" data="191.28 627.56 0.760614488 60.0175789 57.1140326 0 0"/>
    <numeric name="formation/initial/d66" size="7" data="202.47 612.56 1.12852989 33.2846989 70.2872799 0 0"/>
    <numeric name="formation/initial/d67" size="7" data="209.54 571.85 0.812974366 55.2690972 58.4045803 0 0"/>
    <numeric name="formation/initial/d68" size="7" data="239.43 511.7 0.793950277 66.0724299 67.212324 0 0"/>
    <numeric name="formation/initial/d69" size="7" data="247.71 512.01 0.285012267 92.8661244 27.2087457 0 0"/>
    <numeric name="formation/initial/d70" size="7" data="-92.94 843.87 0.642979296 75.4294982 56.5106477 0 0"/>
    <numeric name="formation/initial/d71" size="7" data="-74.18 821.52 0.475602221 71.2813944 36.7123305 0 0"/>
    <numeric name="formation/initial/d72" size="7" data="-46.96 823.47 0.287979327 92.9959261 27.5466483 0 0"/>
    <numeric name="formation/initial/d73" size="7" data="-19.2 809.74 0.835140047 64.1009751 70.8176206 0 0"/>
    <numeric name="formation/initial/d74" size="7" data="36.8 807.23 0.648738883 78.5451473 59.5542168 0 0"/>
    <numeric name="formation/initial/d75" size="7" data="35.74 778.5 0.799360797 63.8533518 65.6618426 0 0"/>
    <numeric name="formation/initial/d76" size="7" data="52.31 765.04 0.933576617 44.6460293 60.3136275 0 0"/>
    <numeric name="formation/initial/d77" size="7" data="81.09 783.46 0.357268898 75.416862 28.1522099 0 0"/>
    <numeric name="formation/initial/d78" size="7" data="99.62 767.44 0.476823952 70.0814944 36.2027421 0 0"/>
    <numeric name="formation/initial/d79" size="7" data="117.71 753.57 0.467922772 70.27601 35.5143636 0 0"/>
    <numeric name="formation/initial/d80" size="7" data="133.95 758.02 0.861843585 56.5036933 65.8774373 0 0"/>
    <numeric name="formation/initial/d81" size="7" data="134.07 738.17 0.230034395 85.7890551 20.0900504 0 0"/>
    <numeric name="formation/initial/d82" size="7" data="129.26 716.56 0.695513707 65.8170325 54.9340616 0 0"/>
    <numeric name="formation/initial/d83" size="7" data="152.86 694.34 0.706334748 71.3427516 60.8678913 0 0"/>
    <numeric name="formation/initial/d84" size="7" data="175.24 706.56 1.08734012 44.2576112 84.2983271 0 0"/>
    <numeric name="formation/initial/d85" size="7" data="177.78 699.26 0.475078622 73.0079801 37.5532267 0 0"/>
    <numeric name="formation/initial/d86" size="7" data="182.04 654.63 0.530231027 74.7866183 43.8419642 0 0"/>
    <numeric name="formation/initial/d87" size="7" data="181.9 643.32 0.559028959 74.2986079 46.4810333 0 0"/>
    <numeric name="formation/initial/d88" size="7" data="191.73 587.64 0.840550568 60.5150253 67.5873517 0 0"/>
    <numeric name="formation/initial/d89" size="7" data="189.43 566.62 1.21160757 26.4409493 70.4196322 0 0"/>
    <numeric name="formation/initial/d90" size="7" data="197.28 554.74 0.736528944 73.7545056 66.8765019 0 0"/>
    <numeric name="formation/initial/d91" size="7" data="195.68 544.13 0.852418807 64.3552774 73.6160762 0 0"/>
    <numeric name="formation/initial/d92" size="7" data="219.16 486.96 0.270176968 89.9828798 24.9206387 0 0"/>
    <numeric name="formation/initial/d93" size="7" data="-109.81 843.32 1.13132242 41.2529333 87.7464363 0 0"/>
    <numeric name="formation/initial/d94" size="7" data="-98.75 827.33 0.954346035 50.7551279 71.6310065 0 0"/>
    <numeric name="formation/initial/d95" size="7" data="-53.42 805.21 0.815941425 53.9170495 57.3155116 0 0"/>
    <numeric name="formation/initial/d96" size="7" data="-39.34 803.5 0.478918347 72.5348755 37.6627765 0 0"/>
    <numeric name="formation/initial/d97" size="7" data="-6.47 786.45 0.686612528 58.8942454 48.2730812 0 0"/>
    <numeric name="formation/initial/d98" size="7" data="18.43 770.66 1.27740648 24.6426363 81.5688947 0 0"/>
    <numeric name="formation/initial/d99" size="7" data="30.56 774.19 1.16483274 34.6094049 80.5168224 0 0"/>
    <numeric name="formation/initial/d100" size="7" data="40.85 764.86 0.830776724 54.2543701 59.4161167 0 0"/>
    <numeric name="formation/initial/d101" size="7" data="47.76 753.85 0.818384886 55.2939911 59.0677801 0 0"/>
    <numeric name="formation/initial/d102" size="7" data="94.42 755.55 1.03463118 39.0437329 65.7048843 0 0"/>
    <numeric name="formation/initial/d103" size="7" data="91.06 736.38 0.760439955 60.9114764 57.9444298 0 0"/>
    <numeric name="formation/initial/d104" size="7" data="127.16 733.09 0.71418873 58.7120528 50.8938587 0 0"/>
    <numeric name="formation/initial/d105" size="7" data="118.11 699.42 0.793950277 60.3099326 61.350411 0 0"/>
    <numeric name="formation/initial/d106" size="7" data="133.45 691.62 0.581020108 80.6061428 52.9282027 0 0"/>
    <numeric name="formation/initial/d107" size="7" data="150.85 667.5 0.505098286 72.6792906 40.1873514 0 0"/>
    <numeric name="formation/initial/d108" size="7" data="156.36 665.19 0.612610567 79.7695974 56.0630121 0 0"/>
    <numeric name="formation/initial/d109" size="7" data="145.78 625.55 1.28857659 25.4092688 87.6305122 0 0"/>
    <numeric name="formation/initial/d110" size="7" data="160.63 599.18 0.946492053 46.482058 64.5201417 0 0"/>
    <numeric name="formation/initial/d111" size="7" data="186.38 587.04 0.910538271 48.4768676 62.4284783 0 0"/>
    <numeric name="formation/initial/d112" size="7" data="178.9 546.92 1.15645516 38.8496389 88.3343396 0 0"/>
    <numeric name="formation/initial/d113" size="7" data="191.19 534.41 1.10863314 40.7405485 81.7843787 0 0"/>
    <numeric name="formation/initial/d114" size="7" data="204.41 498 0.221831348 91.9795328 20.7453524 0 0"/>
    <numeric name="formation/initial/d115" size="7" data="234.79 440.62 0.997281135 50.0320535 77.4562955 0 0"/>
    <numeric name="formation/initial/d116" size="7" data="-137.18 841.67 0.282743339 83.3534919 24.216428 0 0"/>
    <numeric name="formation/initial/d117" size="7" data="-125.75 819.74 0.655022068 65.9963298 50.6956887 0 0"/>
    <numeric name="formation/initial/d118" size="7" data="-84.74 818.19 0.74996798 61.097843 56.9148801 0 0"/>
    <numeric name="formation/initial/d119" size="7" data="-54.85 779.67 0.622558944 79.2160472 56.8596339 0 0"/>
    <numeric name="formation/initial/d120" size="7" data="-28.69 783.72 0.842994029 60.9284482 68.3845911 0 0"/>
    <numeric name="formation/initial/d121" size="7" data="6.54 748.71 0.867254105 55.4671678 65.3815027 0 0"/>
    <numeric name="formation/initial/d122" size="7" data="23.67 759.25 0.566708408 83.6838911 53.2509387 0 0"/>
    <numeric name="formation/initial/d123" size="7" data="23.67 750.6 0.385019633 72.7809019 29.4940879 0 0"/>
    <numeric name="formation/initial/d124" size="7" data="51.08 733.01 1.09467051 36.9054837 71.5643464 0 0"/>
    <numeric name="formation/initial/d125" size="7" data="74.46 727.69 1.28107167 27.4489383 92.075633 0 0"/>
    <numeric name="formation/initial/d126" size="7" data="90.55 721.89 1.29538337 21.067529 74.5503865 0 0"/>
    <numeric name="formation/initial/d127" size="7" data="84.8 689.04 1.1709414 31.4035985 74.3065468 0 0"/>
    <numeric name="formation/initial/d128" size="7" data="102.74 681.88 1.2822934 27.8713189 93.9114007 0 0"/>
    <numeric name="formation/initial/d129" size="7" data="123.1 672.35 0.76846847 55.8284848 53.9694616 0 0"/>
    <numeric name="formation/initial/d130" size="7" data="131.08 646.32 1.14458692 38.6508502 85.1263289 0 0"/>
    <numeric name="formation/initial/d131" size="7" data="131.38 614.81 0.926769833 57.1540012 76.1219826 0 0"/>
    <numeric name="formation/initial/d132" size="7" data="127.46 606.42 1.19659774 35.6059554 90.6693115 0 0"/>
    <numeric name="formation/initial/d133" size="7" data="158.72 557.72 0.953996969 46.7253537 65.8949901 0 0"/>
    <numeric name="formation/initial/d134" size="7" data="164.23 553.84 0.958360292 51.6858828 73.5688631 0 0"/>
    <numeric name="formation/initial/d135" size="7" data="180.5 534.17 1.22626833 28.9453847 80.6638377 0 0"/>
    <numeric name="formation/initial/d136" size="7" data="196.12 504.96 0.467922772 69.9993328 35.3745432 0 0"/>
    <numeric name="formation/initial/d137" size="7" data="207.05 482.63 0.184655835 75.8875614 14.1745554 0 0"/>
    <numeric name="formation/initial/d138" size="7" data="233.09 433.03 1.2393583 25.2317583 73.3199152 0 0"/>
    <numeric name="formation/initial/d139" size="7" data="-164.58 840.59 0.444011762 74.1572851 35.2759333 0 0"/>
    <numeric name="formation/initial/d140" size="7" data="-148.91 814.19 0.313112068 91.2087619 29.5299619 0 0"/>
    <numeric name="formation/initial/d141" size="7" data="-87.06 784.08 1.15785143 30.623846 69.895609 0 0"/>
    <numeric name="formation/initial/d142" size="7" data="-65.2 766.35 1.10514248 44.6402884 88.8345712 0 0"/>
    <numeric name="formation/initial/d143" size="7" data="-28.75 763.24 0.756600231 58.7992889 55.5066052 0 0"/>
    <numeric name="formation/initial/d144" size="7" data="-36.4 751.89 1.20881504 33.6740145 88.9278857 0 0"/>
    <numeric name="formation/initial/d145" size="7" data="-5.9 746.26 0.905825882 50.0909723 63.8833851 0 0"/>
    <numeric name="formation/initial/d146" size="7" data="-0.33 744.65 0.986460093 51.9926233 78.6118924 0 0"/>
    <numeric name="formation/initial/d147" size="7" data="20.99 720.83 1.02241388 45.5518533 74.5673726 0 0"/>
    <numeric name="formation/initial/d148" size="7" data="44.08 726.2 0.614181364 66.6218525 46.9791354 0 0"/>
    <numeric name="formation/initial/d149" size="7" data="51.95 678.57 0.3138102 81.8191553 26.5530832 0 0"/>
    <numeric name="formation/initial/d150" size="7" data="82.98 673.42 1.16971966 37.2099569 87.7463117 0 0"/>
    <numeric name="formation/initial/d151" size="7" data="76.46 651.41 0.456752665 70.5785679 34.6830702 0 0"/>
    <numeric name="formation/initial/d152" size="7" data="90.89 650.36 1.01490896 50.753923 81.6984192 0 0"/>
    <numeric name="formation/initial/d153" size="7" data="100.69 627.63 1.00984751 43.9742812 69.9924152 0 0"/>
    <numeric name="formation/initial/d154" size="7" data="91.86 596.51 0.296356907 78.9035573 24.0931246 0 0"/>
    <numeric name="formation/initial/d155" size="7" data="133.5 561.87 0.63128559 66.2848939 48.4599313 0 0"/>
    <numeric name="formation/initial/d156" size="7" data="142.95 537.59 1.04789568 48.4563239 84.0642943 0 0"/>
    <numeric name="formation/initial/d157" size="7" data="159.66 520.98 0.528311165 72.6855921 42.4229926 0 0"/>
    <numeric name="formation/initial/d158" size="7" data="186.12 510.39 0.786096295 67.8701744 67.9650052 0 0"/>
    <numeric name="formation/initial/d159" size="7" data="186.41 500.35 0.351334778 74.5967319 27.3428252 0 0"/>
    <numeric name="formation/initial/d160" size="7" data="188.91 485.67 0.349414916 88.1225682 32.1088318 0 0"/>
    <numeric name="formation/initial/d161" size="7" data="218.28 428.35 1.22993352 29.1643651 82.2207845 0 0"/>
    <numeric name="formation/initial/d162" size="7" data="-189.55 835.35 0.396538806 88.2555503 36.9542994 0 0"/>
    <numeric name="formation/initial/d163" size="7" data="-154.94 818.91 0.363901149 81.2467716 30.9439123 0 0"/>
    <numeric name="formation/initial/d164" size="7" data="-119.87 809.86 0.296705973 74.7734689 22.8605436 0 0"/>
    <numeric name="formation/initial/d165" size="7" data="-83.77 764.25 1.08751466 40.5207507 77.2133975 0 0"/>
    <numeric name="formation/initial/d166" size="7" data="-56.77 751.56 0.788714289 53.5404685 53.8967451 0 0"/>
    <numeric name="formation/initial/d167" size="7" data="-43 737.77 0.486423263 81.7798129 43.2453732 0 0"/>
    <numeric name="formation/initial/d168" size="7" data="-24.74 744.26 0.581369174 63.1714343 41.5116609 0 0"/>
    <numeric name="formation/initial/d169" size="7" data="-1.81 736.29 0.808087444 65.9239997 68.9855251 0 0"/>
    <numeric name="formation/initial/d170" size="7" data="4.71 680.38 0.907222145 50.9071522 65.1113228 0 0"/>
    <numeric name="formation/initial/d171" size="7" data="36.12 694.72 1.23604218 27.284996 78.4399866 0 0"/>
    <numeric name="formation/initial/d172" size="7" data="31.96 666.76 0.188146493 91.7517328 17.4693885 0 0"/>
    <numeric name="formation/initial/d173" size="7" data="53.62 656.46 0.519409985 84.5020411 48.3164636 0 0"/>
    <numeric name="formation/initial/d174" size="7" data="83.59 626.59 0.814370629 57.0680291 60.4744785 0 0"/>
    <numeric name="formation/initial/d175" size="7" data="77.82 612.14 1.24825948 29.7321246 88.9631427 0 0"/>
    <numeric name="formation/initial/d176" size="7" data="80.61 594.24 1.25227374 28.6012504 86.7360212 0 0"/>
    <numeric name="formation/initial/d177" size="7" data="93.94 567.38 0.647517152 61.788827 46.7305228 0 0"/>
    <numeric name="formation/initial/d178" size="7" data="132.95 550.13 0.961152819 46.2068207 66.1620716 0 0"/>
    <numeric name="formation/initial/d179" size="7" data="130.62 534.62 0.374373125 73.7795257 28.9881785 0 0"/>
    <numeric name="formation/initial/d180" size="7" data="153.32 510.93 0.804247719 59.0853886 61.3559227 0 0"/>
    <numeric name="formation/initial/d181" size="7" data="165.77 499.42 0.894481242 56.3644087 70.2285977 0 0"/>
    <numeric name="formation/initial/d182" size="7" data="183.23 481.66 0.688706923 64.8537508 53.3853071 0 0"/>
    <numeric name="formation/initial/d183" size="7" data="212.26 452.57 0.705462084 69.5534666 59.2365165 0 0"/>
    <numeric name="formation/initial/d184" size="7" data="236.54 400.31 0.97075213 49.1609494 71.8515459 0 0"/>
    <numeric name="formation/initial/d185" size="7" data="-210.68 841.68 0.815417827 64.6967002 68.7025027 0 0"/>
    <numeric name="formation/initial/d186" size="7" data="-178.37 815.01 0.776147918 55.6407445 54.6207694 0 0"/>
    <numeric name="formation/initial/d187" size="7" data="-119.01 772.69 1.16186568 32.0886096 74.0460069 0 0"/>
    <numeric name="formation/initial/d188" size="7" data="-114.22 757.33 0.48031461 81.2088177 42.3106703 0 0"/>
    <numeric name="formation/initial/d189" size="7" data="-73.1 744.71 1.13690747 38.6686196 83.4569246 0 0"/>
    <numeric name="formation/initial/d190" size="7" data="-57.61 723.95 1.14528506 34.0259925 75.079536 0 0"/>
    <numeric name="formation/initial/d191" size="7" data="-46.94 704.16 1.17076686 37.1141543 87.7760192 0 0"/>
    <numeric name="formation/initial/d192" size="7" data="-34.13 707.73 0.22252948 86.4543433 19.5626206 0 0"/>
    <numeric name="formation/initial/d193" size="7" data="-12.89 679.47 0.701796892 58.8188926 49.7234177 0 0"/>
    <numeric name="formation/initial/d194" size="7" data="9.02 662.19 0.386590429 83.4598784 33.9744138 0 0"/>
    <numeric name="formation/initial/d195" size="7" data="11.19 650.03 0.438426708 83.0995091 38.9620326 0 0"/>
    <numeric name="formation/initial/d196" size="7" data="51.29 638.26 0.686612528 58.298729 47.784962 0 0"/>
    <numeric name="formation/initial/d197" size="7" data="48.26 605.91 0.830253125 63.3667861 69.3225563 0 0"/>
    <numeric name="formation/initial/d198" size="7" data="51.93 586.89 0.848928148 59.2066073 67.2513022 0 0"/>
    <numeric name="formation/initial/d199" size="7" data="76.21 581.24 0.874235422 59.6480196 71.3129347 0 0"/>
    <numeric name="formation/initial/d200" size="7" data="78.56 558.66 0.345924258 80.0306633 28.8443726 0 0"/>
    <numeric name="formation/initial/d201" size="7" data="109.25 553.51 0.600567796 69.8457598 47.8422976 0 0"/>
    <numeric name="formation/initial/d202" size="7" data="121.83 530.62 0.399505866 75.7546594 31.9844412 0 0"/>
    <numeric name="formation/initial/d203" size="7" data="131.57 497.1 1.12503924 38.1301202 79.7980422 0 0"/>
    <numeric name="formation/initial/d204" size="7" data="161.17 489.83 0.881914871 57.8209172 70.2172567 0 0"/>
    <numeric name="formation/initial/d205" size="7" data="167 459.02 0.867603171 54.9334832 64.7982633 0 0"/>
    <numeric name="formation/initial/d206" size="7" data="190.21 446.68 1.17443205 32.7269038 78.1978431 0 0"/>
    <numeric name="formation/initial/d207" size="7" data="207.12 421.27 0.734609082 57.8312951 52.2362537 0 0"/>
    <numeric name="formation/initial/d208" size="7" data="-217.2 841.99 0.814894228 57.9418048 61.464853 0 0"/>
    <numeric name="formation/initial/d209" size="7" data="-186.44 808.15 0.420100751 77.7003723 34.7082431 0 0"/>
    <numeric name="formation/initial/d210" size="7" data="-133.96 771.89 1.03794731 49.9709213 84.7323074 0 0"/>
    <numeric name="formation/initial/d211" size="7" data="-133.8 761.37 0.807912911 56.5521424 59.1577619 0 0"/>
    <numeric name="formation/initial/d212" size="7" data="-76.82 739.53 0.844041226 51.5744625 58.0080962 0 0"/>
    <numeric name="formation/initial/d213" size="7" data="-72.5 715.22 1.02241388 45.8907032 75.1220624 0 0"/>
    <numeric name="formation/initial/d214" size="7" data="-44.5 699.28 0.971450262 54.7348789 80.1181249 0 0"/>
    <numeric name="formation/initial/d215" size="7" data="-30.13 678.19 0.722740843 73.064575 64.4377551 0 0"/>
    <numeric name="formation/initial/d216" size="7" data="-17.52 659.16 0.190764487 82.8002174 15.989775 0 0"/>
    <numeric name="formation/initial/d217" size="7" data="-8.96 666.93 0.74822265 64.8176073 60.1690235 0 0"/>
    <numeric name="formation/initial/d218" size="7" data="2.91 634.22 0.315555529 87.4384066 28.545498 0 0"/>
    <numeric name="formation/initial/d219" size="7" data="20.25 619.16 0.383274304 74.3625524 29.9840491 0 0"/>
    <numeric name="formation/initial/d220" size="7" data="28.67 597.42 0.279776279 73.7176924 21.1799866 0 0"/>
    <numeric name="formation/initial/d221" size="7" data="45.27 591.97 0.728674963 56.446701 50.3806068 0 0"/>
    <numeric name="formation/initial/d222" size="7" data="78.12 564.8 1.03498025 39.1024821 65.8560855 0 0"/>
    <numeric name="formation/initial/d223" size="7" data="77.65 540.58 0.28815386 72.9048822 21.6092514 0 0"/>
    <numeric name="formation/initial/d224" size="7" data="106.07 535.39 1.04335783 43.6983817 75.0210893 0 0"/>
    <numeric name="formation/initial/d225" size="7" data="110.05 528.23 0.613483232 81.4785853 57.3703987 0 0"/>
    <numeric name="formation/initial/d226" size="7" data="126.29 493.7 1.30079389 20.8825879 75.4535726 0 0"/>
    <numeric name="formation/initial/d227" size="7" data="157.34 469.74 1.24616509 30.8720715 91.7345044 0 0"/>
    <numeric name="formation/initial/d228" size="7" data="156.26 460.1 1.04789568 47.2377994 81.9503411 0 0"/>
    <numeric name="formation/initial/d229" size="7" data="201.41 426.34 0.950157245 46.3150543 64.7876944 0 0"/>
    <numeric name="formation/initial/d230" size="7" data="214.59 399.4 0.716457658 64.2977013 55.9917245 0 0"/>
    <numeric name="formation/initial/d231" size="7" data="-242.75 849.68 1.18193697 34.3835878 83.9192766 0 0"/>
    <numeric name="formation/initial/d232" size="7" data="-191.5 806.81 1.23028259 29.6266008 83.6165571 0 0"/>
    <numeric name="formation/initial/d233" size="7" data="-169.16 786.96 0.701971425 62.620431 52.9558469 0 0"/>
    <numeric name="formation/initial/d234" size="7" data="-122.11 744.21 0.991347015 42.6989802 65.2508812 0 0"/>
    <numeric name="formation/initial/d235" size="7" data="-100.03 707.82 0.985412896 43.8755348 66.1882584 0 0"/>
    <numeric name="formation/initial/d236" size="7" data="-66.29 698.05 0.458148929 75.4090601 37.1876331 0 0"/>
    <numeric name="formation/initial/d237" size="7" data="-64.29 683.75 0.475602221 75.8331622 39.056645 0 0"/>
    <numeric name="formation/initial/d238" size="7" data="-44.56 674.26 0.47612582 87.8822972 45.320594 0 0"/>
    <numeric name="formation/initial/d239" size="7" data="-49.35 663.36 0.741415866 71.7084004 65.6626089 0 0"/>
    <numeric name="formation/initial/d240" size="7" data="-33.95 643.51 1.16465821 29.7365088 69.1470386 0 0"/>
    <numeric name="formation/initial/d241" size="7" data="-7.11 617.19 1.17670098 32.5993109 78.3919315 0 0"/>
    <numeric name="formation/initial/d242" size="7" data="12.81 588.76 1.1831587 31.3137168 76.6936551 0 0"/>
    <numeric name="formation/initial/d243" size="7" data="24.6 575.43 1.24319803 27.1734754 79.958769 0 0"/>
    <numeric name="formation/initial/d244" size="7" data="45.99 583.88 0.70999994 59.857506 51.4492359 0 0"/>
    <numeric name="formation/initial/d245" size="7" data="68.07 551.76 0.601789526 64.3467198 44.1912123 0 0"/>
    <numeric name="formation/initial/d246" size="7" data="70.13 540.98 0.335801348 78.4113708 27.3671231 0 0"/>
    <numeric name="formation/initial/d247" size="7" data="87.74 511.73 0.590793952 74.6036976 50.0371582 0 0"/>
    <numeric name="formation/initial/d248" size="7" data="117.2 508.21 1.23167885 28.7314086 81.4511084 0 0"/>
    <numeric name="formation/initial/d249" size="7" data="116.16 472.74 0.969181334 47.0721115 68.5672314 0 0"/>
    <numeric name="formation/initial/d250" size="7" data="141.93 450.78 0.746128255 71.8314279 66.4002889 0 0"/>
    <numeric name="formation/initial/d251" size="7" data="171.84 439.08 0.592713814 62.8374472 42.3205959 0 0"/>
    <numeric name="formation/initial/d252" size="7" data="205.1 397.09 1.01979588 45.1762555 73.5191815 0 0"/>
    <numeric name="formation/initial/d253" size="7" data="234.93 366.72 1.16361101 36.5215496 84.6800143 0 0"/>
    <numeric name="formation/initial/d254" size="7" data="-223.73 830.49 1.04196156 48.3892444 82.8082673 0 0"/>
    <numeric name="formation/initial/d255" size="7" data="-171.97 782.13 0.258657795 89.8676077 23.7776088 0 0"/>
    <numeric name="formation/initial/d256" size="7" data="-171.77 764.55 0.411199572 87.9884658 38.3680855 0 0"/>
    <numeric name="formation/initial/d257" size="7" data="-150.47 741.08 0.561821486 68.9723219 43.4173792 0 0"/>
    <numeric name="formation/initial/d258" size="7" data="-118.24 713.51 1.16029489 31.8656723 73.2161282 0 0"/>
    <numeric name="formation/initial/d259" size="7" data="-98.39 692.99 0.973544657 56.1922152 82.6222812 0 0"/>
    <numeric name="formation/initial/d260" size="7" data="-82.74 673.59 1.1397 41.0011173 89.1428224 0 0"/>
    <numeric name="formation/initial/d261" size="7" data="-66.93 672.47 0.691848515 65.6020971 54.3479618 0 0"/>
    <numeric name="formation/initial/d262" size="7" data="-57.14 652.73 0.689055989 60.3661202 49.7266089 0 0"/>
    <numeric name="formation/initial/d263" size="7" data="-35.01 612.1 0.360410491 92.5833167 34.8920202 0 0"/>
    <numeric name="formation/initial/d264" size="7" data="-22.82 619.74 0.959756556 44.870594 64.058051 0 0"/>
    <numeric name="formation/initial/d265" size="7" data="-11 580.44 0.684169067 59.19026 48.2743981 0 0"/>
    <numeric name="formation/initial/d266" size="7" data="11.46 562.96 0.656243799 70.7831567 54.5103689 0 0"/>
    <numeric name="formation/initial/d267" size="7" data="29 568.43 0.224798408 74.8383949 17.1127889 0 0"/>
    <numeric name="formation/initial/d268" size="7" data="37.92 567.4 0.375071256 82.7105023 32.5638588 0 0"/>
    <numeric name="formation/initial/d269" size="7" data="59.88 519.6 0.607200047 78.7659729 54.7233919 0 0"/>
    <numeric name="formation/initial/d270" size="7" data="72.61 498.94 0.908618409 50.4657335 64.7328057 0 0"/>
    <numeric name="formation/initial/d271" size="7" data="89.73 487.6 0.692895713 65.9606239 54.761565 0 0"/>
    <numeric name="formation/initial/d272" size="7" data="119.12 460.55 0.696735437 65.21301 54.5652291 0 0"/>
    <numeric name="formation/initial/d273" size="7" data="131.32 452.79 0.786096295 66.2308323 66.3233726 0 0"/>
    <numeric name="formation/initial/d274" size="7" data="147.27 423.55 0.929213294 46.9196118 62.8101109 0 0"/>
    <numeric name="formation/initial/d275" size="7" data="186.28 391 0.492706448 67.074786 36.0104149 0 0"/>
    <numeric name="formation/initial/d276" size="7" data="247.39 353.96 0.585383431 80.1827283 53.152329 0 0"/>
    <numeric name="formation/initial/d277" size="7" data="-222.18 805.74 0.97371919 53.5297014 78.737 0 0"/>
    <numeric name="formation/initial/d278" size="7" data="-177.74 773.24 0.366170077 71.260401 27.325769 0 0"/>
    <numeric name="formation/initial/d279" size="7" data="-174.63 756.94 0.66287605 61.1741897 47.7601362 0 0"/>
    <numeric name="formation/initial/d280" size="7" data="-160.25 737.99 0.783129235 64.6342913 64.3416536 0 0"/>
    <numeric name="formation/initial/d281" size="7" data="-139.89 712.17 1.29311444 21.5820242 75.7141277 0 0"/>
    <numeric name="formation/initial/d282" size="7" data="-95.01 663.5 1.23726391 31.24869 90.1899211 0 0"/>
    <numeric name="formation/initial/d283" size="7" data="-86.39 664.18 0.89081605 56.1184086 69.399472 0 0"/>
    <numeric name="formation/initial/d284" size="7" data="-79.74 639.3 0.258657795 94.0825687 24.8928237 0 0"/>
    <numeric name="formation/initial/d285" size="7" data="-58.54 628.58 0.529358362 74.7212734 43.7160864 0 0"/>
    <numeric name="formation/initial/d286" size="7" data="-54.61 624.28 0.532499955 77.116496 45.4432189 0 0"/>
    <numeric name="formation/initial/d287" size="7" data="-42.81 605.96 0.660258056 60.9593871 47.3360911 0 0"/>
    <numeric name="formation/initial/d288" size="7" data="-14.94 560.15 1.12905349 38.1514965 80.6736693 0 0"/>
    <numeric name="formation/initial/d289" size="7" data="6.49 567.62 0.991347015 45.5517846 69.6104232 0 0"/>
    <numeric name="formation/initial/d290" size="7" data="4.96 552.43 0.801804258 68.5049652 70.7904643 0 0"/>
    <numeric name="formation/initial/d291" size="7" data="15.69 537.34 0.750317045 64.0916399 59.7455111 0 0"/>
    <numeric name="formation/initial/d292" size="7" data="53.32 517.89 0.840899634 65.1256381 72.7879122 0 0"/>
    <numeric name="formation/initial/d293" size="7" data="63.61 497.21 0.959582023 53.1396526 75.8349347 0 0"/>
    <numeric name="formation/initial/d294" size="7" data="98.38 468.58 0.355349036 83.7303676 31.0725223 0 0"/>
    <numeric name="formation/initial/d295" size="7" data="111.44 467.16 0.587826892 69.7339813 46.4716241 0 0"/>
    <numeric name="formation/initial/d296" size="7" data="139.42 428.78 0.835838179 58.5194315 64.7420191 0 0"/>
    <numeric name="formation/initial/d297" size="7" data="142.21 412.72 0.41643556 73.4464323 32.4856535 0 0"/>
    <numeric name="formation/initial/d298" size="7" data="160.26 392.67 0.505272818 85.3166389 47.1945031 0 0"/>
    <numeric name="formation/initial/d299" size="7" data="217.35 362.04 0.332834288 84.9757494 29.3756721 0 0"/>
    <numeric name="formation/initial/d300" size="7" data="-249.1 828.54 1.0416125 39.5382053 67.6073422 0 0"/>
    <numeric name="formation/initial/d301" size="7" data="-189.21 766.38 0.635648914 60.9711041 44.9846347 0 0"/>
    <numeric name="formation/initial/d302" size="7" data="-160.56 725.89 1.10880767 34.8471062 69.9842239 0 0"/>
    <numeric name="formation/initial/d303" size="7" data="-159.23 702.12 0.41765729 81.5416599 36.185381 0 0"/>
    <numeric name="formation/initial/d304" size="7" data="-135.85 676.88 0.376816586 92.4819582 36.5975274 0 0"/>
    <numeric name="formation/initial/d305" size="7" data="-130.48 670.23 0.327772834 85.8239476 29.1834288 0 0"/>
    <numeric name="formation/initial/d306" size="7" data="-103.36 654.62 0.636696111 63.4889285 46.9450483 0 0"/>
    <numeric name="formation/initial/d307" size="7" data="-91.03 625.93 0.671428163 67.7785962 53.8556107 0 0"/>
    <numeric name="formation/initial/d308" size="7" data="-68.72 627.98 0.438601241 76.3297689 35.8042244 0 0"/>
    <numeric name="formation/initial/d309" size="7" data="-70.25 590.35 0.183259571 91.3837111 16.9369697 0 0"/>
    <numeric name="formation/initial/d310" size="7" data="-59.54 535.9 1.21387649 33.9502115 91.0460984 0 0"/>
    <numeric name="formation/initial/d311" size="7" data="-46.3 544.99 1.15942222 30.5060191 69.9252951 0 0"/>
    <numeric name="formation/initial/d312" size="7" data="-21.02 540.92 1.28752939 24.2656583 83.3600037 0 0"/>
    <numeric name="formation/initial/d313" size="7" data="-15.04 525.11 0.694466509 60.9030061 50.724466 0 0"/>
    <numeric name="formation/initial/d314" size="7" data="-19.64 518.85 1.11421819 35.7905849 72.8644387 0 0"/>
    <numeric name="formation/initial/d315" size="7" data="38.46 471.97 0.986809159 44.5494588 67.4090922 0 0"/>
    <numeric name="formation/initial/d316" size="7" data="49.61 481.75 1.30044483 21.3762977 77.1327135 0 0"/>
    <numeric name="formation/initial/d317" size="7" data="54.25 452.98 0.266162711 94.8385939 25.8559684 0 0"/>
    <numeric name="formation/initial/d318" size="7" data="78.89 449.35 0.382052573 80.8480436 32.4843153 0 0"/>
    <numeric name="formation/initial/d319" size="7" data="85.83 423.43 0.325329373 94.4323849 31.8534188 0 0"/>
    <numeric name="formation/initial/d320" size="7" data="140.67 398.81 0.424464074 89.7317304 40.5531436 0 0"/>
    <numeric name="formation/initial/d321" size="7" data="151.22 390.36 0.287979327 85.4308384 25.3057672 0 0"/>
    <numeric name="formation/initial/d322" size="7" data="198.54 351.86 0.337372144 81.7181645 28.6653379 0 0"/>
    <numeric name="formation/initial/d323" size="7" data="-234.22 810.08 0.950855376 55.5946556 77.8833125 0 0"/>
    <numeric name="formation/initial/d324" size="7" data="-225.45 784.61 0.194255146 78.7406359 15.4911184 0 0"/>
    <numeric name="formation/initial/d325" size="7" data="-188.19 751.88 0.335975881 80.8706655 28.2413007 0 0"/>
    <numeric name="formation/initial/d326" size="7" data="-176.37 687.96 0.226194671 85.3977899 19.6528468 0 0"/>
    <numeric name="formation/initial/d327" size="7" data="-157.65 680.62 0.534943416 70.8541002 41.9864988 0 0"/>
    <numeric name="formation/initial/d328" size="7" data="-145 665.12 0.269478837 93.5088874 25.8268868 0 0"/>
    <numeric name="formation/initial/d329" size="7" data="-118.37 645.73 0.466526509 70.4952247 35.5016646 0 0"/>
    <numeric name="formation/initial/d330" size="7" data="-122.6 628.32 0.483107137 67.1694099 35.2348248 0 0"/>
    <numeric name="formation/initial/d331" size="7" data="-86.46 597.21 0.586779695 81.1576728 53.961873 0 0"/>
    <numeric name="formation/initial/d332" size="7" data="-87.44 542.65 1.10950581 35.2655988 70.9487875 0 0"/>
    <numeric name="formation/initial/d333" size="7" data="-73.69 538.2 1.02381014 46.5087289 76.373258 0 0"/>
    <numeric name="formation/initial/d334" size="7" data="-61.31 520.11 0.319046187 77.1782067 25.4943681 0 0"/>
    <numeric name="formation/initial/d335" size="7" data="-40.4 527.17 1.26937796 26.9503054 86.6873084 0 0"/>
    <numeric name="formation/initial/d336" size="7" data="-32.85 509.17 1.00897484 47.4661164 75.4040967 0 0"/>
    <numeric name="formation/initial/d337" size="7" data="-18.18 494.53 1.142318 40.6845042 89.0679376 0 0"/>
    <numeric name="formation/initial/d338" size="7" data="-15.18 477.72 1.14476146 35.705955 78.6768376 0 0"/>
    <numeric name="formation/initial/d339" size="7" data="26.58 443.67 0.902335223 56.5362433 71.5873005 0 0"/>
    <numeric name="formation/initial/d340" size="7" data="45.57 455.35 1.04388143 38.3085676 65.8471415 0 0"/>
    <numeric name="formation/initial/d341" size="7" data="75.54 427.48 0.416784625 72.1275029 31.9323931 0 0"/>
    <numeric name="formation/initial/d342" size="7" data="78.28 412.75 0.671428163 62.2510821 49.463551 0 0"/>
    <numeric name="formation/initial/d343" size="7" data="111.37 414.18 0.223576677 83.6254912 19.0145948 0 0"/>
    <numeric name="formation/initial/d344" size="7" data="145.06 387.25 0.17959438 76.7553051 13.9349647 0 0"/>
    <numeric name="formation/initial/d345" size="7" data="189.96 359.65 0.558330828 71.5915456 44.7179907 0 0"/>
    <numeric name="formation/initial/d346" size="7" data="-231.07 782.99 0.891165116 52.838518 65.3900292 0 0"/>
    <numeric name="formation/initial/d347" size="7" data="-206.48 757.8 0.492357382 79.071957 42.4157814 0 0"/>
    <numeric name="formation/initial/d348" size="7" data="-185.96 685.62 0.456403599 79.6568677 39.1097305 0 0"/>
    <numeric name="formation/initial/d349" size="7" data="-167.54 672.62 0.426907535 78.4089832 35.6669448 0 0"/>
    <numeric name="formation/initial/d350" size="7" data="-173.81 640.57 0.946666586 43.9754456 61.0632679 0 0"/>
    <numeric name="formation/initial/d351" size="7" data="-160.16 622.54 0.439299373 86.4775147 40.6379374 0 0"/>
    <numeric name="formation/initial/d352" size="7" data="-155.39 586.13 0.683121869 61.3892088 49.9608601 0 0"/>
    <numeric name="formation/initial/d353" size="7" data="-126.6 568 0.930260491 52.8659205 70.9250735 0 0"/>
    <numeric name="formation/initial/d354" size="7" data="-132.1 562.42 0.377514717 83.6160456 33.1565893 0 0"/>
    <numeric name="formation/initial/d355" size="7" data="-92.65 540.6 1.17321032 31.8428158 75.8251454 0 0"/>
    <numeric name="formation/initial/d356" size="7" data="-96.32 527.94 0.601789526 63.2833421 43.4609194 0 0"/>
    <numeric name="formation/initial/d357" size="7" data="-74.77 529.58 0.873013692 57.6212089 68.7189834 0 0"/>
    <numeric name="formation/initial/d358" size="7" data="-58.74 509.42 0.23806291 75.5960578 18.3444854 0 0"/>
    <numeric name="formation/initial/d359" size="7" data="-58.59 480.05 0.989427153 43.790711 66.6396371 0 0"/>
    <numeric name="formation/initial/d360" size="7" data="-38.46 469.68 0.770039266 60.4027038 58.5751908 0 0"/>
    <numeric name="formation/initial/d361" size="7" data="-20.73 455.86 0.81681409 59.8704899 63.7555962 0 0"/>
    <numeric name="formation/initial/d362" size="7" data="2.85 460.86 1.11875605 39.2815848 80.8972311 0 0"/>
    <numeric name="formation/initial/d363" size="7" data="13.27 429.37 0.523075177 70.7669919 40.8079521 0 0"/>
    <numeric name="formation/initial/d364" size="7" data="40.87 430.29 0.596553538 74.3142685 50.4660123 0 0"/>
    <numeric name="formation/initial/d365" size="7" data="55.3 416.17 0.906000415 51.6344061 65.8754742 0 0"/>
    <numeric name="formation/initial/d366" size="7" data="99.66 400 0.407010782 77.2572734 33.304213 0 0"/>
    <numeric name="formation/initial/d367" size="7" data="102.45 386.49 0.366868209 92.0573593 35.3743834 0 0"/>
    <numeric name="formation/initial/d368" size="7" data="158.36 377.96 0.212755636 84.9895177 18.3598579 0 0"/>
    <numeric name="formation/initial/d369" size="7" data="-227.94 741.56 1.09397238 36.5607307 70.774491 0 0"/>
    <numeric name="formation/initial/d370" size="7" data="-201.99 695.31 0.354127305 91.3750376 33.7825237 0 0"/>
    <numeric name="formation/initial/d371" size="7" data="-198.58 670.36 0.626224136 74.0646119 53.574447 0 0"/>
    <numeric name="formation/initial/d372" size="7" data="-194.38 649.21 0.983493033 41.619818 62.5244181 0 0"/>
    <numeric name="formation/initial/d373" size="7" data="-190.1 631.08 0.719424718 73.5411213 64.4257431 0 0"/>
    <numeric name="formation/initial/d374" size="7" data="-174.14 591.16 0.647517152 71.3438824 53.9569545 0 0"/>
    <numeric name="formation/initial/d375" size="7" data="-152.2 559.27 1.02607907 46.2057798 76.2647678 0 0"/>
    <numeric name="formation/initial/d376" size="7" data="-137.76 544.49 1.01909775 46.8681117 76.1532436 0 0"/>
    <numeric name="formation/initial/d377" size="7" data="-133.76 520.9 1.04283423 46.5033758 79.7406555 0 0"/>
    <numeric name="formation/initial/d378" size="7" data="-121.65 521.01 0.935671012 56.6758853 76.9013974 0 0"/>
    <numeric name="formation/initial/d379" size="7" data="-106.28 516.28 0.371231532 90.737282 35.3222672 0 0"/>
    <numeric name="formation/initial/d380" size="7" data="-89.35 523.86 0.773355392 65.6035334 64.0421643 0 0"/>
    <numeric name="formation/initial/d381" size="7" data="-84.77 483.35 0.947713784 57.8581111 80.5180817 0 0"/>
    <numeric name="formation/initial/d382" size="7" data="-74.27 465.25 0.63425265 76.2097536 56.0635849 0 0"/>
    <numeric name="formation/initial/d383" size="7" data="-37.31 440.8 0.91647239 52.950197 69.0309832 0 0"/>
    <numeric name="formation/initial/d384" size="7" data="-38.26 427.19 0.690626785 77.0769807 63.6956761 0 0"/>
    <numeric name="formation/initial/d385" size="7" data="-13.09 422.41 1.09501957 40.192051 78.0042405 0 0"/>
    <numeric name="formation/initial/d386" size="7" data="-8.5 415.08 0.179943446 82.8798455 15.0767641 0 0"/>
    <numeric name="formation/initial/d387" size="7" data="22.61 427.99 0.429700062 74.445441 34.1152225 0 0"/>
    <numeric name="formation/initial/d388" size="7" data="47.67 412.62 0.345226126 79.5520515 28.6091366 0 0"/>
    <numeric name="formation/initial/d389" size="7" data="42.98 401.73 0.206996049 93.7549291 19.6889125 0 0"/>
    <numeric name="formation/initial/d390" size="7" data="82.08 386.35 0.654673002 67.9971396 52.1948982 0 0"/>
    <numeric name="formation/initial/d391" size="7" data="122.53 358.32 0.944746724 51.2704622 70.9054984 0 0"/>
    <numeric name="formation/initial/d392" size="7" data="-224.06 729.91 0.220260552 95.7104417 21.4288997 0 0"/>
    <numeric name="formation/initial/d393" size="7" data="-209.22 680.94 1.12661003 35.3490369 74.2775416 0 0"/>
    <numeric name="formation/initial/d394" size="7" data="-208.53 646.92 0.844041226 56.0860652 63.0824967 0 0"/>
    <numeric name="formation/initial/d395" size="7" data="-200.11 631.25 0.531452757 75.5174847 44.3944761 0 0"/>
    <numeric name="formation/initial/d396" size="7" data="-182.02 584.58 0.480663676 75.9891835 39.6249163 0 0"/>
    <numeric name="formation/initial/d397" size="7" data="-183.59 559.99 1.1126474 39.6290666 80.3597976 0 0"/>
    <numeric name="formation/initial/d398" size="7" data="-173.85 545.79 1.20305545 35.4079691 91.9051458 0 0"/>
    <numeric name="formation/initial/d399" size="7" data="-159.54 533.73 1.19991386 28.0672017 72.1746894 0 0"/>
    <numeric name="formation/initial/d400" size="7" data="-148.64 524.04 1.23359872 33.0049796 94.1420678 0 0"/>
    <numeric name="formation/initial/d401" size="7" data="-135.43 510.04 1.02450827 43.6032391 71.7147296 0 0"/>
    <numeric name="formation/initial/d402" size="7" data="-119.86 504.43 0.915425193 59.8178638 77.8154591 0 0"/>
    <numeric name="formation/initial/d403" size="7" data="-112.44 469.24 0.184306769 98.1588937 18.299019 0 0"/>
    <numeric name="formation/initial/d404" size="7" data="-90.99 471.27 0.88959432 49.420992 60.9645466 0 0"/>
    <numeric name="formation/initial/d405" size="7" data="-75.68 440.58 1.00845124 47.2390056 74.9562296 0 0"/>
    <numeric name="formation/initial/d406" size="7" data="-59.34 438.29 0.428827397 88.4807747 40.4536354 0 0"/>
    <numeric name="formation/initial/d407" size="7" data="-56.73 419.65 0.927293432 49.542118 66.0559115 0 0"/>
    <numeric name="formation/initial/d408" size="7" data="-43.86 418.01 0.67422069 60.3628374 48.238789 0 0"/>
    <numeric name="formation/initial/d409" size="7" data="-38.31 403.3 0.757996494 71.6991885 67.8737009 0 0"/>
    <numeric name="formation/initial/d410" size="7" data="3.46 408.55 0.564264947 83.7208097 52.9874742 0 0"/>
    <numeric name="formation/initial/d411" size="7" data="22.56 393.66 0.615054028 66.4991559 46.9795558 0 0"/>
    <numeric name="formation/initial/d412" size="7" data="34.39 381.89 0.815243294 58.4963267 62.0965044 0 0"/>
    <numeric name="formation/initial/d413" size="7" data="60.83 365.37 0.991521548 43.6291486 66.6977315 0 0"/>
    <numeric name="formation/initial/d414" size="7" data="89.29 366.05 1.03829637 43.0012361 72.9724859 0 0"/>
    <numeric name="formation/initial/d415" size="7" data="-242.27 716.69 0.518711854 78.3523271 44.7276339 0 0"/>
    <numeric name="formation/initial/d416" size="7" data="-222.45 660.61 0.706509281 74.7245485 63.7756964 0 0"/>
    <numeric name="formation/initial/d417" size="7" data="-220.71 621.26 1.26274571 30.2746789 95.1497048 0 0"/>
    <numeric name="formation/initial/d418" size="7" data="-203.12 617.64 0.979304243 42.52817 63.3124605 0 0"/>
    <numeric name="formation/initial/d419" size="7" data="-201.61 555.39 1.25855692 25.3094276 78.4062815 0 0"/>
    <numeric name="formation/initial/d420" size="7" data="-187.78 539.98 0.99937553 43.0228415 66.9121634 0 0"/>
    <numeric name="formation/initial/d421" size="7" data="-184.26 504.14 0.758171027 64.0851285 60.6870983 0 0"/>
    <numeric name="formation/initial/d422" size="7" data="-175.66 510.96 0.363726616 90.8876655 34.5976121 0 0"/>
    <numeric name="formation/initial/d423" size="7" data="-175.36 464.29 1.26396744 28.2434935 89.1427236 0 0"/>
    <numeric name="formation/initial/d424" size="7" data="-164.07 469.48 0.41643556 85.5274605 37.829141 0 0"/>
    <numeric name="formation/initial/d425" size="7" data="-147.15 472.27 1.1990412 33.2229575 85.2124797 0 0"/>
    <numeric name="formation/initial/d426" size="7" data="-161.54 446.02 0.746477321 71.8669723 66.4796833 0 0"/>
    <numeric name="formation/initial/d427" size="7" data="-128.35 436.86 1.12311937 40.6770365 84.7097374 0 0"/>
    <numeric name="formation/initial/d428" size="7" data="-114.97 419.02 1.10147729 41.7905846 82.4093868 0 0"/>
    <numeric name="formation/initial/d429" size="7" data="-90.75 425.85 1.11491633 40.2170763 82.0207856 0 0"/>
    <numeric name="formation/initial/d430" size="7" data="-98.56 400.85 1.05801859 45.3166862 80.4898431 0 0"/>
    <numeric name="formation/initial/d431" size="7" data="-68.57 394.39 1.28857659 24.2953157 83.7887536 0 0"/>
    <numeric name="formation/initial/d432" size="7" data="-61.68 389.72 0.970228531 50.2609727 73.3768235 0 0"/>
    <numeric name="formation/initial/d433" size="7" data="-22.39 396.26 0.656592865 77.8215274 59.9739308 0 0"/>
    <numeric name="formation/initial/d434" size="7" data="10.74 391.92 0.507890812 66.4940662 37.0101225 0 0"/>
    <numeric name="formation/initial/d435" size="7" data="18.47 386.59 0.191288086 76.3613048 14.787817 0 0"/>
    <numeric name="formation/initial/d436" size="7" data="27.75 366.59 0.523075177 74.6566209 43.0509158 0 0"/>
    <numeric name="formation/initial/d437" size="7" data="83.29 358.67 0.267209908 75.5791093 20.6902836 0 0"/>
    <numeric name="formation/initial/d438" size="7" data="-224.46 674.42 0.78819069 53.0962447 53.3936213 0 0"/>
    <numeric name="formation/initial/d439" size="7" data="-231.33 629.82 1.11596352 34.8506306 71.2648753 0 0"/>
    <numeric name="formation/initial/d440" size="7" data="-217.41 594.72 1.25541533 28.2417705 86.5592566 0 0"/>
    <numeric name="formation/initial/d441" size="7" data="-213.52 574.1 1.26518917 26.7355081 84.7426233 0 0"/>
    <numeric name="formation/initial/d442" size="7" data="-217.5 538.55 0.258832328 87.5820692 23.1892467 0 0"/>
    <numeric name="formation/initial/d443" size="7" data="-198.25 526.04 0.4134685 73.3501919 32.1832154 0 0"/>
    <numeric name="formation/initial/d444" size="7" data="-206.84 493.48 0.978780645 55.5802665 82.6498275 0 0"/>
    <numeric name="formation/initial/d445" size="7" data="-188.81 484.3 1.20096106 27.9301566 72.0455359 0 0"/>
    <numeric name="formation/initial/d446" size="7" data="-185.83 452.84 0.45343654 72.7158238 35.4344616 0 0"/>
    <numeric name="formation/initial/d447" size="7" data="-171.02 454.3 0.77562432 62.3450871 61.1381429 0 0"/>
    <numeric name="formation/initial/d448" size="7" data="-177.43 436.1 0.521853446 76.1395415 43.7821782 0 0"/>
    <numeric name="formation/initial/d449" size="7" data="-158.06 440.67 0.833220185 50.5044488 55.5815675 0 0"/>
    <numeric name="formation/initial/d450" size="7" data="-155.99 402.55 1.06953777 36.8037659 67.1677818 0 0"/>
    <numeric name="formation/initial/d451" size="7" data="-140 413.12 0.662701517 68.7741714 53.6743044 0 0"/>
    <numeric name="formation/initial/d452" size="7" data="-121.24 413.33 0.543320996 64.5506969 38.9855823 0 0"/>
    <numeric name="formation/initial/d453" size="7" data="-119.29 397.35 0.752062375 62.0739291 58.0674377 0 0"/>
    <numeric name="formation/initial/d454" size="7" data="-88.87 377.43 0.834790981 64.6627573 71.3881658 0 0"/>
    <numeric name="formation/initial/d455" size="7" data="-65.76 381.09 0.254469005 84.6145005 22.0088893 0 0"/>
    <numeric name="formation/initial/d456" size="7" data="-80.59 365.91 0.881216739 60.834676 73.7721261 0 0"/>
    <numeric name="formation/initial/d457" size="7" data="-44.58 379.85 0.900240828 49.3594941 62.2315454 0 0"/>
    <numeric name="formation/initial/d458" size="7" data="-17.34 361.17 0.418006356 81.2731318 36.1001792 0 0"/>
    <numeric name="formation/initial/d459" size="7" data="-8.11 366.38 1.26100038 28.3737203 88.6394771 0 0"/>
    <numeric name="formation/initial/d460" size="7" data="57.81 354.42 0.760265422 57.6461565 54.8190035 0 0"/>
    <numeric name="formation/initial/d461" size="7" data="-244.54 646.64 0.915948791 54.015609 70.343657 0 0"/>
    <numeric name="formation/initial/d462" size="7" data="-229.36 585.1 1.01438536 43.3604545 69.7157155 0 0"/>
    <numeric name="formation/initial/d463" size="7" data="-235.23 553.71 0.994837674 49.6547408 76.4615957 0 0"/>
    <numeric name="formation/initial/d464" size="7" data="-230.2 528.73 1.08367493 45.0998985 85.1429483 0 0"/>
    <numeric name="formation/initial/d465" size="7" data="-226.3 487.78 0.643502895 66.7199106 50.0401192 0 0"/>
    <numeric name="formation/initial/d466" size="7" data="-221.94 463.03 1.21387649 29.0412841 77.8815653 0 0"/>
    <numeric name="formation/initial/d467" size="7" data="-233.8 436.3 0.226543737 89.7954319 20.6978964 0 0"/>
    <numeric name="formation/initial/d468" size="7" data="-200.34 463.37 1.25977865 25.3482696 78.8560342 0 0"/>
    <numeric name="formation/initial/d469" size="7" data="-197.59 455.65 0.670380966 65.1080805 51.6225334 0 0"/>
    <numeric name="formation/initial/d470" size="7" data="-191.53 439.24 0.831649389 53.535578 58.7317869 0 0"/>
    <numeric name="formation/initial/d471" size="7" data="-210.65 416.72 0.424987673 83.9709085 38.0025713 0 0"/>
    <numeric name="formation/initial/d472" size="7" data="-173.19 423.23 0.618893753 62.4248685 44.4615046 0 0"/>
    <numeric name="formation/initial/d473" size="7" data="-194.33 391.25 0.922231977 55.8981286 73.7499208 0 0"/>
    <numeric name="formation/initial/d474" size="7" data="-171.09 391.84 1.14004907 31.4916149 68.5306836 0 0"/>
    <numeric name="formation/initial/d475" size="7" data="-138.54 390.24 0.740892267 60.7116655 55.5346025 0 0"/>
    <numeric name="formation/initial/d476" size="7" data="-115.19 382.29 0.883136602 62.8065843 76.4619871 0 0"/>
    <numeric name="formation/initial/d477" size="7" data="-106.86 369.41 1.00426245 46.5972212 73.2557942 0 0"/>
    <numeric name="formation/initial/d478" size="7" data="-114.59 353.99 0.685739863 61.1730668 50.0517482 0 0"/>
    <numeric name="formation/initial/d479" size="7" data="-87.03 354.16 1.20305545 29.1597154 75.6871396 0 0"/>
    <numeric name="formation/initial/d480" size="7" data="-78.49 355.89 0.441742834 82.8252082 39.1689838 0 0"/>
    <numeric name="formation/initial/d481" size="7" data="-38.93 362.41 0.667413906 74.827437 58.9680216 0 0"/>
    <numeric name="formation/initial/d482" size="7" data="-42.18 350.9 0.370707933 73.8013907 28.6849635 0 0"/>
    <numeric name="formation/initial/d483" size="7" data="33.21 352.87 0.443837229 82.5443069 39.2478967 0 0"/>
    <numeric name="formation/initial/d484" size="7" data="-249.66 536.85 0.863588914 59.6826766 69.8300631 0 0"/>
    <numeric name="formation/initial/d485" size="7" data="-249.11 517.64 0.215897228 81.2391735 17.8170029 0 0"/>
    <numeric name="formation/initial/d486" size="7" data="-249.58 480.73 0.960803753 48.4640722 69.3425822 0 0"/>
    <numeric name="formation/initial/d487" size="7" data="-247.59 469.7 1.09816117 40.7343505 79.6704656 0 0"/>
    <numeric name="formation/initial/d488" size="7" data="-234.48 453.11 1.2276646 31.6520782 88.5956678 0 0"/>
    <numeric name="formation/initial/d489" size="7" data="-236.52 440.85 1.08925999 41.5854624 79.5794786 0 0"/>
    <numeric name="formation/initial/d490" size="7" data="-245.01 416.66 1.21614542 29.8229478 80.5354964 0 0"/>
    <numeric name="formation/initial/d491" size="7" data="-234.11 418.87 0.765152344 55.8268278 53.6108692 0 0"/>
    <numeric name="formation/initial/d492" size="7" data="-234.29 412.15 0.351160246 73.0615852 26.7656658 0 0"/>
    <numeric name="formation/initial/d493" size="7" data="-241.68 390.75 0.495673508 71.2339414 38.5160485 0 0"/>
    <numeric name="formation/initial/d494" size="7" data="-245.65 369.99 0.671777229 59.6351926 47.4189826 0 0"/>
    <numeric name="formation/initial/d495" size="7" data="-228.78 358.29 0.214675498 93.7572933 20.4423959 0 0"/>
    <numeric name="formation/initial/d496" size="7" data="-199.49 379.14 0.984191165 52.9015228 79.5930511 0 0"/>
    <numeric name="formation/initial/d497" size="7" data="-187.86 382.76 0.902858822 50.2245543 63.6638221 0 0"/>
    <numeric name="formation/initial/d498" size="7" data="-176.5 368 1.03498025 46.9546322 79.0806134 0 0"/>
    <numeric name="formation/initial/d499" size="7" data="-160.85 370.35 0.308050613 77.2728048 24.586617 0 0"/>
    <numeric name="formation/initial/d500" size="7" data="-127.36 360.43 0.967436004 43.2879129 62.8197477 0 0"/>
    <!-- The barrier filter that keeps the drones apart (flight/safety.h). -->
    <text name="formation/safety_filter" data="on"/>
    <!-- The command that wrote this file. -->
    <text name="generator/command" data="build/formation generate --n 500 --shape grid --radius 20 --topology knn:4 --chords 0 --informed 1,21,41,61,81,101,121,141,161,181,201,221,241,261,281,301,321,341,361,381,401,421,441,461,481 --seed 500 --start 0,600 --spread 250 --assign optimal --target-speed 50 --target-heading 45 --gains 1.5,6,5,10 --delay random:0.05:0.5:1 --delay-rate-bound 0.5 --safety-filter on --name swarm500 --out models/swarm500.xml"/>
  </custom>

  <worldbody>
    <light name="sun" directional="true" pos="0 0 100" dir="-0.3 -0.2 -1" castshadow="true"/>
    <geom name="ground" type="plane" pos="1059 1659 0" size="3000 3000 1" material="ground"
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
    <body name="d21" pos="0 0 10" childclass="drone">
      <joint name="d21_x" class="slide_x"/>
      <joint name="d21_y" class="slide_y"/>
      <joint name="d21_yaw" class="yaw"/>
      <geom class="hull" material="d21"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d21"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d21"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d21"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d21"/>
      <site name="d21_thrust" class="thrust"/>
    </body>
    <body name="d22" pos="0 0 10" childclass="drone">
      <joint name="d22_x" class="slide_x"/>
      <joint name="d22_y" class="slide_y"/>
      <joint name="d22_yaw" class="yaw"/>
      <geom class="hull" material="d22"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d22"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d22"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d22"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d22"/>
      <site name="d22_thrust" class="thrust"/>
    </body>
    <body name="d23" pos="0 0 10" childclass="drone">
      <joint name="d23_x" class="slide_x"/>
      <joint name="d23_y" class="slide_y"/>
      <joint name="d23_yaw" class="yaw"/>
      <geom class="hull" material="d23"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d23"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d23"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d23"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d23"/>
      <site name="d23_thrust" class="thrust"/>
    </body>
    <body name="d24" pos="0 0 10" childclass="drone">
      <joint name="d24_x" class="slide_x"/>
      <joint name="d24_y" class="slide_y"/>
      <joint name="d24_yaw" class="yaw"/>
      <geom class="hull" material="d24"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d24"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d24"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d24"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d24"/>
      <site name="d24_thrust" class="thrust"/>
    </body>
    <body name="d25" pos="0 0 10" childclass="drone">
      <joint name="d25_x" class="slide_x"/>
      <joint name="d25_y" class="slide_y"/>
      <joint name="d25_yaw" class="yaw"/>
      <geom class="hull" material="d25"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d25"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d25"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d25"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d25"/>
      <site name="d25_thrust" class="thrust"/>
    </body>
    <body name="d26" pos="0 0 10" childclass="drone">
      <joint name="d26_x" class="slide_x"/>
      <joint name="d26_y" class="slide_y"/>
      <joint name="d26_yaw" class="yaw"/>
      <geom class="hull" material="d26"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d26"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d26"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d26"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d26"/>
      <site name="d26_thrust" class="thrust"/>
    </body>
    <body name="d27" pos="0 0 10" childclass="drone">
      <joint name="d27_x" class="slide_x"/>
      <joint name="d27_y" class="slide_y"/>
      <joint name="d27_yaw" class="yaw"/>
      <geom class="hull" material="d27"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d27"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d27"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d27"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d27"/>
      <site name="d27_thrust" class="thrust"/>
    </body>
    <body name="d28" pos="0 0 10" childclass="drone">
      <joint name="d28_x" class="slide_x"/>
      <joint name="d28_y" class="slide_y"/>
      <joint name="d28_yaw" class="yaw"/>
      <geom class="hull" material="d28"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d28"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d28"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d28"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d28"/>
      <site name="d28_thrust" class="thrust"/>
    </body>
    <body name="d29" pos="0 0 10" childclass="drone">
      <joint name="d29_x" class="slide_x"/>
      <joint name="d29_y" class="slide_y"/>
      <joint name="d29_yaw" class="yaw"/>
      <geom class="hull" material="d29"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d29"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d29"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d29"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d29"/>
      <site name="d29_thrust" class="thrust"/>
    </body>
    <body name="d30" pos="0 0 10" childclass="drone">
      <joint name="d30_x" class="slide_x"/>
      <joint name="d30_y" class="slide_y"/>
      <joint name="d30_yaw" class="yaw"/>
      <geom class="hull" material="d30"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d30"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d30"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d30"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d30"/>
      <site name="d30_thrust" class="thrust"/>
    </body>
    <body name="d31" pos="0 0 10" childclass="drone">
      <joint name="d31_x" class="slide_x"/>
      <joint name="d31_y" class="slide_y"/>
      <joint name="d31_yaw" class="yaw"/>
      <geom class="hull" material="d31"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d31"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d31"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d31"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d31"/>
      <site name="d31_thrust" class="thrust"/>
    </body>
    <body name="d32" pos="0 0 10" childclass="drone">
      <joint name="d32_x" class="slide_x"/>
      <joint name="d32_y" class="slide_y"/>
      <joint name="d32_yaw" class="yaw"/>
      <geom class="hull" material="d32"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d32"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d32"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d32"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d32"/>
      <site name="d32_thrust" class="thrust"/>
    </body>
    <body name="d33" pos="0 0 10" childclass="drone">
      <joint name="d33_x" class="slide_x"/>
      <joint name="d33_y" class="slide_y"/>
      <joint name="d33_yaw" class="yaw"/>
      <geom class="hull" material="d33"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d33"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d33"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d33"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d33"/>
      <site name="d33_thrust" class="thrust"/>
    </body>
    <body name="d34" pos="0 0 10" childclass="drone">
      <joint name="d34_x" class="slide_x"/>
      <joint name="d34_y" class="slide_y"/>
      <joint name="d34_yaw" class="yaw"/>
      <geom class="hull" material="d34"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d34"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d34"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d34"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d34"/>
      <site name="d34_thrust" class="thrust"/>
    </body>
    <body name="d35" pos="0 0 10" childclass="drone">
      <joint name="d35_x" class="slide_x"/>
      <joint name="d35_y" class="slide_y"/>
      <joint name="d35_yaw" class="yaw"/>
      <geom class="hull" material="d35"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d35"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d35"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d35"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d35"/>
      <site name="d35_thrust" class="thrust"/>
    </body>
    <body name="d36" pos="0 0 10" childclass="drone">
      <joint name="d36_x" class="slide_x"/>
      <joint name="d36_y" class="slide_y"/>
      <joint name="d36_yaw" class="yaw"/>
      <geom class="hull" material="d36"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d36"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d36"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d36"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d36"/>
      <site name="d36_thrust" class="thrust"/>
    </body>
    <body name="d37" pos="0 0 10" childclass="drone">
      <joint name="d37_x" class="slide_x"/>
      <joint name="d37_y" class="slide_y"/>
      <joint name="d37_yaw" class="yaw"/>
      <geom class="hull" material="d37"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d37"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d37"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d37"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d37"/>
      <site name="d37_thrust" class="thrust"/>
    </body>
    <body name="d38" pos="0 0 10" childclass="drone">
      <joint name="d38_x" class="slide_x"/>
      <joint name="d38_y" class="slide_y"/>
      <joint name="d38_yaw" class="yaw"/>
      <geom class="hull" material="d38"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d38"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d38"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d38"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d38"/>
      <site name="d38_thrust" class="thrust"/>
    </body>
    <body name="d39" pos="0 0 10" childclass="drone">
      <joint name="d39_x" class="slide_x"/>
      <joint name="d39_y" class="slide_y"/>
      <joint name="d39_yaw" class="yaw"/>
      <geom class="hull" material="d39"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d39"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d39"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d39"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d39"/>
      <site name="d39_thrust" class="thrust"/>
    </body>
    <body name="d40" pos="0 0 10" childclass="drone">
      <joint name="d40_x" class="slide_x"/>
      <joint name="d40_y" class="slide_y"/>
      <joint name="d40_yaw" class="yaw"/>
      <geom class="hull" material="d40"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d40"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d40"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d40"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d40"/>
      <site name="d40_thrust" class="thrust"/>
    </body>
    <body name="d41" pos="0 0 10" childclass="drone">
      <joint name="d41_x" class="slide_x"/>
      <joint name="d41_y" class="slide_y"/>
      <joint name="d41_yaw" class="yaw"/>
      <geom class="hull" material="d41"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d41"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d41"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d41"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d41"/>
      <site name="d41_thrust" class="thrust"/>
    </body>
    <body name="d42" pos="0 0 10" childclass="drone">
      <joint name="d42_x" class="slide_x"/>
      <joint name="d42_y" class="slide_y"/>
      <joint name="d42_yaw" class="yaw"/>
      <geom class="hull" material="d42"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d42"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d42"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d42"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d42"/>
      <site name="d42_thrust" class="thrust"/>
    </body>
    <body name="d43" pos="0 0 10" childclass="drone">
      <joint name="d43_x" class="slide_x"/>
      <joint name="d43_y" class="slide_y"/>
      <joint name="d43_yaw" class="yaw"/>
      <geom class="hull" material="d43"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d43"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d43"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d43"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d43"/>
      <site name="d43_thrust" class="thrust"/>
    </body>
    <body name="d44" pos="0 0 10" childclass="drone">
      <joint name="d44_x" class="slide_x"/>
      <joint name="d44_y" class="slide_y"/>
      <joint name="d44_yaw" class="yaw"/>
      <geom class="hull" material="d44"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d44"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d44"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d44"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d44"/>
      <site name="d44_thrust" class="thrust"/>
    </body>
    <body name="d45" pos="0 0 10" childclass="drone">
      <joint name="d45_x" class="slide_x"/>
      <joint name="d45_y" class="slide_y"/>
      <joint name="d45_yaw" class="yaw"/>
      <geom class="hull" material="d45"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d45"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d45"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d45"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d45"/>
      <site name="d45_thrust" class="thrust"/>
    </body>
    <body name="d46" pos="0 0 10" childclass="drone">
      <joint name="d46_x" class="slide_x"/>
      <joint name="d46_y" class="slide_y"/>
      <joint name="d46_yaw" class="yaw"/>
      <geom class="hull" material="d46"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d46"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d46"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d46"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d46"/>
      <site name="d46_thrust" class="thrust"/>
    </body>
    <body name="d47" pos="0 0 10" childclass="drone">
      <joint name="d47_x" class="slide_x"/>
      <joint name="d47_y" class="slide_y"/>
      <joint name="d47_yaw" class="yaw"/>
      <geom class="hull" material="d47"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d47"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d47"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d47"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d47"/>
      <site name="d47_thrust" class="thrust"/>
    </body>
    <body name="d48" pos="0 0 10" childclass="drone">
      <joint name="d48_x" class="slide_x"/>
      <joint name="d48_y" class="slide_y"/>
      <joint name="d48_yaw" class="yaw"/>
      <geom class="hull" material="d48"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d48"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d48"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d48"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d48"/>
      <site name="d48_thrust" class="thrust"/>
    </body>
    <body name="d49" pos="0 0 10" childclass="drone">
      <joint name="d49_x" class="slide_x"/>
      <joint name="d49_y" class="slide_y"/>
      <joint name="d49_yaw" class="yaw"/>
      <geom class="hull" material="d49"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d49"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d49"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d49"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d49"/>
      <site name="d49_thrust" class="thrust"/>
    </body>
    <body name="d50" pos="0 0 10" childclass="drone">
      <joint name="d50_x" class="slide_x"/>
      <joint name="d50_y" class="slide_y"/>
      <joint name="d50_yaw" class="yaw"/>
      <geom class="hull" material="d50"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d50"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d50"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d50"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d50"/>
      <site name="d50_thrust" class="thrust"/>
    </body>
    <body name="d51" pos="0 0 10" childclass="drone">
      <joint name="d51_x" class="slide_x"/>
      <joint name="d51_y" class="slide_y"/>
      <joint name="d51_yaw" class="yaw"/>
      <geom class="hull" material="d51"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d51"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d51"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d51"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d51"/>
      <site name="d51_thrust" class="thrust"/>
    </body>
    <body name="d52" pos="0 0 10" childclass="drone">
      <joint name="d52_x" class="slide_x"/>
      <joint name="d52_y" class="slide_y"/>
      <joint name="d52_yaw" class="yaw"/>
      <geom class="hull" material="d52"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d52"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d52"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d52"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d52"/>
      <site name="d52_thrust" class="thrust"/>
    </body>
    <body name="d53" pos="0 0 10" childclass="drone">
      <joint name="d53_x" class="slide_x"/>
      <joint name="d53_y" class="slide_y"/>
      <joint name="d53_yaw" class="yaw"/>
      <geom class="hull" material="d53"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d53"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d53"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d53"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d53"/>
      <site name="d53_thrust" class="thrust"/>
    </body>
    <body name="d54" pos="0 0 10" childclass="drone">
      <joint name="d54_x" class="slide_x"/>
      <joint name="d54_y" class="slide_y"/>
      <joint name="d54_yaw" class="yaw"/>
      <geom class="hull" material="d54"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d54"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d54"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d54"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d54"/>
      <site name="d54_thrust" class="thrust"/>
    </body>
    <body name="d55" pos="0 0 10" childclass="drone">
      <joint name="d55_x" class="slide_x"/>
      <joint name="d55_y" class="slide_y"/>
      <joint name="d55_yaw" class="yaw"/>
      <geom class="hull" material="d55"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d55"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d55"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d55"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d55"/>
      <site name="d55_thrust" class="thrust"/>
    </body>
    <body name="d56" pos="0 0 10" childclass="drone">
      <joint name="d56_x" class="slide_x"/>
      <joint name="d56_y" class="slide_y"/>
      <joint name="d56_yaw" class="yaw"/>
      <geom class="hull" material="d56"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d56"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d56"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d56"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d56"/>
      <site name="d56_thrust" class="thrust"/>
    </body>
    <body name="d57" pos="0 0 10" childclass="drone">
      <joint name="d57_x" class="slide_x"/>
      <joint name="d57_y" class="slide_y"/>
      <joint name="d57_yaw" class="yaw"/>
      <geom class="hull" material="d57"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d57"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d57"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d57"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d57"/>
      <site name="d57_thrust" class="thrust"/>
    </body>
    <body name="d58" pos="0 0 10" childclass="drone">
      <joint name="d58_x" class="slide_x"/>
      <joint name="d58_y" class="slide_y"/>
      <joint name="d58_yaw" class="yaw"/>
      <geom class="hull" material="d58"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d58"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d58"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d58"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d58"/>
      <site name="d58_thrust" class="thrust"/>
    </body>
    <body name="d59" pos="0 0 10" childclass="drone">
      <joint name="d59_x" class="slide_x"/>
      <joint name="d59_y" class="slide_y"/>
      <joint name="d59_yaw" class="yaw"/>
      <geom class="hull" material="d59"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d59"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d59"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d59"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d59"/>
      <site name="d59_thrust" class="thrust"/>
    </body>
    <body name="d60" pos="0 0 10" childclass="drone">
      <joint name="d60_x" class="slide_x"/>
      <joint name="d60_y" class="slide_y"/>
      <joint name="d60_yaw" class="yaw"/>
      <geom class="hull" material="d60"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d60"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d60"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d60"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d60"/>
      <site name="d60_thrust" class="thrust"/>
    </body>
    <body name="d61" pos="0 0 10" childclass="drone">
      <joint name="d61_x" class="slide_x"/>
      <joint name="d61_y" class="slide_y"/>
      <joint name="d61_yaw" class="yaw"/>
      <geom class="hull" material="d61"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d61"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d61"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d61"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d61"/>
      <site name="d61_thrust" class="thrust"/>
    </body>
    <body name="d62" pos="0 0 10" childclass="drone">
      <joint name="d62_x" class="slide_x"/>
      <joint name="d62_y" class="slide_y"/>
      <joint name="d62_yaw" class="yaw"/>
      <geom class="hull" material="d62"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d62"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d62"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d62"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d62"/>
      <site name="d62_thrust" class="thrust"/>
    </body>
    <body name="d63" pos="0 0 10" childclass="drone">
      <joint name="d63_x" class="slide_x"/>
      <joint name="d63_y" class="slide_y"/>
      <joint name="d63_yaw" class="yaw"/>
      <geom class="hull" material="d63"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d63"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d63"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d63"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d63"/>
      <site name="d63_thrust" class="thrust"/>
    </body>
    <body name="d64" pos="0 0 10" childclass="drone">
      <joint name="d64_x" class="slide_x"/>
      <joint name="d64_y" class="slide_y"/>
      <joint name="d64_yaw" class="yaw"/>
      <geom class="hull" material="d64"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d64"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d64"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d64"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d64"/>
      <site name="d64_thrust" class="thrust"/>
    </body>
    <body name="d65" pos="0 0 10" childclass="drone">
      <joint name="d65_x" class="slide_x"/>
      <joint name="d65_y" class="slide_y"/>
      <joint name="d65_yaw" class="yaw"/>
      <geom class="hull" material="d65"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d65"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d65"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d65"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d65"/>
      <site name="d65_thrust" class="thrust"/>
    </body>
    <body name="d66" pos="0 0 10" childclass="drone">
      <joint name="d66_x" class="slide_x"/>
      <joint name="d66_y" class="slide_y"/>
      <joint name="d66_yaw" class="yaw"/>
      <geom class="hull" material="d66"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d66"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d66"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d66"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d66"/>
      <site name="d66_thrust" class="thrust"/>
    </body>
    <body name="d67" pos="0 0 10" childclass="drone">
      <joint name="d67_x" class="slide_x"/>
      <joint name="d67_y" class="slide_y"/>
      <joint name="d67_yaw" class="yaw"/>
      <geom class="hull" material="d67"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d67"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d67"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d67"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d67"/>
      <site name="d67_thrust" class="thrust"/>
    </body>
    <body name="d68" pos="0 0 10" childclass="drone">
      <joint name="d68_x" class="slide_x"/>
      <joint name="d68_y" class="slide_y"/>
      <joint name="d68_yaw" class="yaw"/>
      <geom class="hull" material="d68"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d68"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d68"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d68"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d68"/>
      <site name="d68_thrust" class="thrust"/>
    </body>
    <body name="d69" pos="0 0 10" childclass="drone">
      <joint name="d69_x" class="slide_x"/>
      <joint name="d69_y" class="slide_y"/>
      <joint name="d69_yaw" class="yaw"/>
      <geom class="hull" material="d69"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d69"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d69"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d69"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d69"/>
      <site name="d69_thrust" class="thrust"/>
    </body>
    <body name="d70" pos="0 0 10" childclass="drone">
      <joint name="d70_x" class="slide_x"/>
      <joint name="d70_y" class="slide_y"/>
      <joint name="d70_yaw" class="yaw"/>
      <geom class="hull" material="d70"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d70"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d70"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d70"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d70"/>
      <site name="d70_thrust" class="thrust"/>
    </body>
    <body name="d71" pos="0 0 10" childclass="drone">
      <joint name="d71_x" class="slide_x"/>
      <joint name="d71_y" class="slide_y"/>
      <joint name="d71_yaw" class="yaw"/>
      <geom class="hull" material="d71"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d71"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d71"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d71"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d71"/>
      <site name="d71_thrust" class="thrust"/>
    </body>
    <body name="d72" pos="0 0 10" childclass="drone">
      <joint name="d72_x" class="slide_x"/>
      <joint name="d72_y" class="slide_y"/>
      <joint name="d72_yaw" class="yaw"/>
      <geom class="hull" material="d72"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d72"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d72"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d72"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d72"/>
      <site name="d72_thrust" class="thrust"/>
    </body>
    <body name="d73" pos="0 0 10" childclass="drone">
      <joint name="d73_x" class="slide_x"/>
      <joint name="d73_y" class="slide_y"/>
      <joint name="d73_yaw" class="yaw"/>
      <geom class="hull" material="d73"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d73"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d73"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d73"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d73"/>
      <site name="d73_thrust" class="thrust"/>
    </body>
    <body name="d74" pos="0 0 10" childclass="drone">
      <joint name="d74_x" class="slide_x"/>
      <joint name="d74_y" class="slide_y"/>
      <joint name="d74_yaw" class="yaw"/>
      <geom class="hull" material="d74"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d74"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d74"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d74"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d74"/>
      <site name="d74_thrust" class="thrust"/>
    </body>
    <body name="d75" pos="0 0 10" childclass="drone">
      <joint name="d75_x" class="slide_x"/>
      <joint name="d75_y" class="slide_y"/>
      <joint name="d75_yaw" class="yaw"/>
      <geom class="hull" material="d75"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d75"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d75"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d75"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d75"/>
      <site name="d75_thrust" class="thrust"/>
    </body>
    <body name="d76" pos="0 0 10" childclass="drone">
      <joint name="d76_x" class="slide_x"/>
      <joint name="d76_y" class="slide_y"/>
      <joint name="d76_yaw" class="yaw"/>
      <geom class="hull" material="d76"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d76"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d76"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d76"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d76"/>
      <site name="d76_thrust" class="thrust"/>
    </body>
    <body name="d77" pos="0 0 10" childclass="drone">
      <joint name="d77_x" class="slide_x"/>
      <joint name="d77_y" class="slide_y"/>
      <joint name="d77_yaw" class="yaw"/>
      <geom class="hull" material="d77"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d77"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d77"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d77"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d77"/>
      <site name="d77_thrust" class="thrust"/>
    </body>
    <body name="d78" pos="0 0 10" childclass="drone">
      <joint name="d78_x" class="slide_x"/>
      <joint name="d78_y" class="slide_y"/>
      <joint name="d78_yaw" class="yaw"/>
      <geom class="hull" material="d78"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d78"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d78"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d78"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d78"/>
      <site name="d78_thrust" class="thrust"/>
    </body>
    <body name="d79" pos="0 0 10" childclass="drone">
      <joint name="d79_x" class="slide_x"/>
      <joint name="d79_y" class="slide_y"/>
      <joint name="d79_yaw" class="yaw"/>
      <geom class="hull" material="d79"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d79"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d79"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d79"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d79"/>
      <site name="d79_thrust" class="thrust"/>
    </body>
    <body name="d80" pos="0 0 10" childclass="drone">
      <joint name="d80_x" class="slide_x"/>
      <joint name="d80_y" class="slide_y"/>
      <joint name="d80_yaw" class="yaw"/>
      <geom class="hull" material="d80"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d80"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d80"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d80"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d80"/>
      <site name="d80_thrust" class="thrust"/>
    </body>
    <body name="d81" pos="0 0 10" childclass="drone">
      <joint name="d81_x" class="slide_x"/>
      <joint name="d81_y" class="slide_y"/>
      <joint name="d81_yaw" class="yaw"/>
      <geom class="hull" material="d81"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d81"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d81"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d81"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d81"/>
      <site name="d81_thrust" class="thrust"/>
    </body>
    <body name="d82" pos="0 0 10" childclass="drone">
      <joint name="d82_x" class="slide_x"/>
      <joint name="d82_y" class="slide_y"/>
      <joint name="d82_yaw" class="yaw"/>
      <geom class="hull" material="d82"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d82"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d82"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d82"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d82"/>
      <site name="d82_thrust" class="thrust"/>
    </body>
    <body name="d83" pos="0 0 10" childclass="drone">
      <joint name="d83_x" class="slide_x"/>
      <joint name="d83_y" class="slide_y"/>
      <joint name="d83_yaw" class="yaw"/>
      <geom class="hull" material="d83"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d83"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d83"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d83"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d83"/>
      <site name="d83_thrust" class="thrust"/>
    </body>
    <body name="d84" pos="0 0 10" childclass="drone">
      <joint name="d84_x" class="slide_x"/>
      <joint name="d84_y" class="slide_y"/>
      <joint name="d84_yaw" class="yaw"/>
      <geom class="hull" material="d84"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d84"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d84"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d84"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d84"/>
      <site name="d84_thrust" class="thrust"/>
    </body>
    <body name="d85" pos="0 0 10" childclass="drone">
      <joint name="d85_x" class="slide_x"/>
      <joint name="d85_y" class="slide_y"/>
      <joint name="d85_yaw" class="yaw"/>
      <geom class="hull" material="d85"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d85"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d85"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d85"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d85"/>
      <site name="d85_thrust" class="thrust"/>
    </body>
    <body name="d86" pos="0 0 10" childclass="drone">
      <joint name="d86_x" class="slide_x"/>
      <joint name="d86_y" class="slide_y"/>
      <joint name="d86_yaw" class="yaw"/>
      <geom class="hull" material="d86"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d86"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d86"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d86"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d86"/>
      <site name="d86_thrust" class="thrust"/>
    </body>
    <body name="d87" pos="0 0 10" childclass="drone">
      <joint name="d87_x" class="slide_x"/>
      <joint name="d87_y" class="slide_y"/>
      <joint name="d87_yaw" class="yaw"/>
      <geom class="hull" material="d87"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d87"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d87"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d87"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d87"/>
      <site name="d87_thrust" class="thrust"/>
    </body>
    <body name="d88" pos="0 0 10" childclass="drone">
      <joint name="d88_x" class="slide_x"/>
      <joint name="d88_y" class="slide_y"/>
      <joint name="d88_yaw" class="yaw"/>
      <geom class="hull" material="d88"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d88"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d88"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d88"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d88"/>
      <site name="d88_thrust" class="thrust"/>
    </body>
    <body name="d89" pos="0 0 10" childclass="drone">
      <joint name="d89_x" class="slide_x"/>
      <joint name="d89_y" class="slide_y"/>
      <joint name="d89_yaw" class="yaw"/>
      <geom class="hull" material="d89"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d89"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d89"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d89"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d89"/>
      <site name="d89_thrust" class="thrust"/>
    </body>
    <body name="d90" pos="0 0 10" childclass="drone">
      <joint name="d90_x" class="slide_x"/>
      <joint name="d90_y" class="slide_y"/>
      <joint name="d90_yaw" class="yaw"/>
      <geom class="hull" material="d90"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d90"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d90"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d90"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d90"/>
      <site name="d90_thrust" class="thrust"/>
    </body>
    <body name="d91" pos="0 0 10" childclass="drone">
      <joint name="d91_x" class="slide_x"/>
      <joint name="d91_y" class="slide_y"/>
      <joint name="d91_yaw" class="yaw"/>
      <geom class="hull" material="d91"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d91"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d91"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d91"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d91"/>
      <site name="d91_thrust" class="thrust"/>
    </body>
    <body name="d92" pos="0 0 10" childclass="drone">
      <joint name="d92_x" class="slide_x"/>
      <joint name="d92_y" class="slide_y"/>
      <joint name="d92_yaw" class="yaw"/>
      <geom class="hull" material="d92"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d92"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d92"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d92"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d92"/>
      <site name="d92_thrust" class="thrust"/>
    </body>
    <body name="d93" pos="0 0 10" childclass="drone">
      <joint name="d93_x" class="slide_x"/>
      <joint name="d93_y" class="slide_y"/>
      <joint name="d93_yaw" class="yaw"/>
      <geom class="hull" material="d93"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d93"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d93"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d93"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d93"/>
      <site name="d93_thrust" class="thrust"/>
    </body>
    <body name="d94" pos="0 0 10" childclass="drone">
      <joint name="d94_x" class="slide_x"/>
      <joint name="d94_y" class="slide_y"/>
      <joint name="d94_yaw" class="yaw"/>
      <geom class="hull" material="d94"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d94"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d94"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d94"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d94"/>
      <site name="d94_thrust" class="thrust"/>
    </body>
    <body name="d95" pos="0 0 10" childclass="drone">
      <joint name="d95_x" class="slide_x"/>
      <joint name="d95_y" class="slide_y"/>
      <joint name="d95_yaw" class="yaw"/>
      <geom class="hull" material="d95"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d95"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d95"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d95"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d95"/>
      <site name="d95_thrust" class="thrust"/>
    </body>
    <body name="d96" pos="0 0 10" childclass="drone">
      <joint name="d96_x" class="slide_x"/>
      <joint name="d96_y" class="slide_y"/>
      <joint name="d96_yaw" class="yaw"/>
      <geom class="hull" material="d96"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d96"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d96"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d96"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d96"/>
      <site name="d96_thrust" class="thrust"/>
    </body>
    <body name="d97" pos="0 0 10" childclass="drone">
      <joint name="d97_x" class="slide_x"/>
      <joint name="d97_y" class="slide_y"/>
      <joint name="d97_yaw" class="yaw"/>
      <geom class="hull" material="d97"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d97"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d97"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d97"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d97"/>
      <site name="d97_thrust" class="thrust"/>
    </body>
    <body name="d98" pos="0 0 10" childclass="drone">
      <joint name="d98_x" class="slide_x"/>
      <joint name="d98_y" class="slide_y"/>
      <joint name="d98_yaw" class="yaw"/>
      <geom class="hull" material="d98"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d98"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d98"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d98"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d98"/>
      <site name="d98_thrust" class="thrust"/>
    </body>
    <body name="d99" pos="0 0 10" childclass="drone">
      <joint name="d99_x" class="slide_x"/>
      <joint name="d99_y" class="slide_y"/>
      <joint name="d99_yaw" class="yaw"/>
      <geom class="hull" material="d99"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d99"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d99"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d99"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d99"/>
      <site name="d99_thrust" class="thrust"/>
    </body>
    <body name="d100" pos="0 0 10" childclass="drone">
      <joint name="d100_x" class="slide_x"/>
      <joint name="d100_y" class="slide_y"/>
      <joint name="d100_yaw" class="yaw"/>
      <geom class="hull" material="d100"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d100"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d100"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d100"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d100"/>
      <site name="d100_thrust" class="thrust"/>
    </body>
    <body name="d101" pos="0 0 10" childclass="drone">
      <joint name="d101_x" class="slide_x"/>
      <joint name="d101_y" class="slide_y"/>
      <joint name="d101_yaw" class="yaw"/>
      <geom class="hull" material="d101"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d101"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d101"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d101"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d101"/>
      <site name="d101_thrust" class="thrust"/>
    </body>
    <body name="d102" pos="0 0 10" childclass="drone">
      <joint name="d102_x" class="slide_x"/>
      <joint name="d102_y" class="slide_y"/>
      <joint name="d102_yaw" class="yaw"/>
      <geom class="hull" material="d102"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d102"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d102"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d102"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d102"/>
      <site name="d102_thrust" class="thrust"/>
    </body>
    <body name="d103" pos="0 0 10" childclass="drone">
      <joint name="d103_x" class="slide_x"/>
      <joint name="d103_y" class="slide_y"/>
      <joint name="d103_yaw" class="yaw"/>
      <geom class="hull" material="d103"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d103"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d103"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d103"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d103"/>
      <site name="d103_thrust" class="thrust"/>
    </body>
    <body name="d104" pos="0 0 10" childclass="drone">
      <joint name="d104_x" class="slide_x"/>
      <joint name="d104_y" class="slide_y"/>
      <joint name="d104_yaw" class="yaw"/>
      <geom class="hull" material="d104"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d104"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d104"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d104"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d104"/>
      <site name="d104_thrust" class="thrust"/>
    </body>
    <body name="d105" pos="0 0 10" childclass="drone">
      <joint name="d105_x" class="slide_x"/>
      <joint name="d105_y" class="slide_y"/>
      <joint name="d105_yaw" class="yaw"/>
      <geom class="hull" material="d105"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d105"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d105"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d105"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d105"/>
      <site name="d105_thrust" class="thrust"/>
    </body>
    <body name="d106" pos="0 0 10" childclass="drone">
      <joint name="d106_x" class="slide_x"/>
      <joint name="d106_y" class="slide_y"/>
      <joint name="d106_yaw" class="yaw"/>
      <geom class="hull" material="d106"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d106"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d106"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d106"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d106"/>
      <site name="d106_thrust" class="thrust"/>
    </body>
    <body name="d107" pos="0 0 10" childclass="drone">
      <joint name="d107_x" class="slide_x"/>
      <joint name="d107_y" class="slide_y"/>
      <joint name="d107_yaw" class="yaw"/>
      <geom class="hull" material="d107"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d107"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d107"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d107"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d107"/>
      <site name="d107_thrust" class="thrust"/>
    </body>
    <body name="d108" pos="0 0 10" childclass="drone">
      <joint name="d108_x" class="slide_x"/>
      <joint name="d108_y" class="slide_y"/>
      <joint name="d108_yaw" class="yaw"/>
      <geom class="hull" material="d108"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d108"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d108"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d108"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d108"/>
      <site name="d108_thrust" class="thrust"/>
    </body>
    <body name="d109" pos="0 0 10" childclass="drone">
      <joint name="d109_x" class="slide_x"/>
      <joint name="d109_y" class="slide_y"/>
      <joint name="d109_yaw" class="yaw"/>
      <geom class="hull" material="d109"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d109"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d109"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d109"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d109"/>
      <site name="d109_thrust" class="thrust"/>
    </body>
    <body name="d110" pos="0 0 10" childclass="drone">
      <joint name="d110_x" class="slide_x"/>
      <joint name="d110_y" class="slide_y"/>
      <joint name="d110_yaw" class="yaw"/>
      <geom class="hull" material="d110"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d110"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d110"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d110"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d110"/>
      <site name="d110_thrust" class="thrust"/>
    </body>
    <body name="d111" pos="0 0 10" childclass="drone">
      <joint name="d111_x" class="slide_x"/>
      <joint name="d111_y" class="slide_y"/>
      <joint name="d111_yaw" class="yaw"/>
      <geom class="hull" material="d111"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d111"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d111"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d111"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d111"/>
      <site name="d111_thrust" class="thrust"/>
    </body>
    <body name="d112" pos="0 0 10" childclass="drone">
      <joint name="d112_x" class="slide_x"/>
      <joint name="d112_y" class="slide_y"/>
      <joint name="d112_yaw" class="yaw"/>
      <geom class="hull" material="d112"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d112"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d112"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d112"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d112"/>
      <site name="d112_thrust" class="thrust"/>
    </body>
    <body name="d113" pos="0 0 10" childclass="drone">
      <joint name="d113_x" class="slide_x"/>
      <joint name="d113_y" class="slide_y"/>
      <joint name="d113_yaw" class="yaw"/>
      <geom class="hull" material="d113"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d113"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d113"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d113"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d113"/>
      <site name="d113_thrust" class="thrust"/>
    </body>
    <body name="d114" pos="0 0 10" childclass="drone">
      <joint name="d114_x" class="slide_x"/>
      <joint name="d114_y" class="slide_y"/>
      <joint name="d114_yaw" class="yaw"/>
      <geom class="hull" material="d114"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d114"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d114"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d114"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d114"/>
      <site name="d114_thrust" class="thrust"/>
    </body>
    <body name="d115" pos="0 0 10" childclass="drone">
      <joint name="d115_x" class="slide_x"/>
      <joint name="d115_y" class="slide_y"/>
      <joint name="d115_yaw" class="yaw"/>
      <geom class="hull" material="d115"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d115"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d115"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d115"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d115"/>
      <site name="d115_thrust" class="thrust"/>
    </body>
    <body name="d116" pos="0 0 10" childclass="drone">
      <joint name="d116_x" class="slide_x"/>
      <joint name="d116_y" class="slide_y"/>
      <joint name="d116_yaw" class="yaw"/>
      <geom class="hull" material="d116"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d116"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d116"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d116"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d116"/>
      <site name="d116_thrust" class="thrust"/>
    </body>
    <body name="d117" pos="0 0 10" childclass="drone">
      <joint name="d117_x" class="slide_x"/>
      <joint name="d117_y" class="slide_y"/>
      <joint name="d117_yaw" class="yaw"/>
      <geom class="hull" material="d117"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d117"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d117"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d117"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d117"/>
      <site name="d117_thrust" class="thrust"/>
    </body>
    <body name="d118" pos="0 0 10" childclass="drone">
      <joint name="d118_x" class="slide_x"/>
      <joint name="d118_y" class="slide_y"/>
      <joint name="d118_yaw" class="yaw"/>
      <geom class="hull" material="d118"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d118"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d118"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d118"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d118"/>
      <site name="d118_thrust" class="thrust"/>
    </body>
    <body name="d119" pos="0 0 10" childclass="drone">
      <joint name="d119_x" class="slide_x"/>
      <joint name="d119_y" class="slide_y"/>
      <joint name="d119_yaw" class="yaw"/>
      <geom class="hull" material="d119"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d119"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d119"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d119"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d119"/>
      <site name="d119_thrust" class="thrust"/>
    </body>
    <body name="d120" pos="0 0 10" childclass="drone">
      <joint name="d120_x" class="slide_x"/>
      <joint name="d120_y" class="slide_y"/>
      <joint name="d120_yaw" class="yaw"/>
      <geom class="hull" material="d120"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d120"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d120"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d120"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d120"/>
      <site name="d120_thrust" class="thrust"/>
    </body>
    <body name="d121" pos="0 0 10" childclass="drone">
      <joint name="d121_x" class="slide_x"/>
      <joint name="d121_y" class="slide_y"/>
      <joint name="d121_yaw" class="yaw"/>
      <geom class="hull" material="d121"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d121"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d121"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d121"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d121"/>
      <site name="d121_thrust" class="thrust"/>
    </body>
    <body name="d122" pos="0 0 10" childclass="drone">
      <joint name="d122_x" class="slide_x"/>
      <joint name="d122_y" class="slide_y"/>
      <joint name="d122_yaw" class="yaw"/>
      <geom class="hull" material="d122"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d122"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d122"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d122"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d122"/>
      <site name="d122_thrust" class="thrust"/>
    </body>
    <body name="d123" pos="0 0 10" childclass="drone">
      <joint name="d123_x" class="slide_x"/>
      <joint name="d123_y" class="slide_y"/>
      <joint name="d123_yaw" class="yaw"/>
      <geom class="hull" material="d123"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d123"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d123"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d123"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d123"/>
      <site name="d123_thrust" class="thrust"/>
    </body>
    <body name="d124" pos="0 0 10" childclass="drone">
      <joint name="d124_x" class="slide_x"/>
      <joint name="d124_y" class="slide_y"/>
      <joint name="d124_yaw" class="yaw"/>
      <geom class="hull" material="d124"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d124"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d124"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d124"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d124"/>
      <site name="d124_thrust" class="thrust"/>
    </body>
    <body name="d125" pos="0 0 10" childclass="drone">
      <joint name="d125_x" class="slide_x"/>
      <joint name="d125_y" class="slide_y"/>
      <joint name="d125_yaw" class="yaw"/>
      <geom class="hull" material="d125"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d125"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d125"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d125"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d125"/>
      <site name="d125_thrust" class="thrust"/>
    </body>
    <body name="d126" pos="0 0 10" childclass="drone">
      <joint name="d126_x" class="slide_x"/>
      <joint name="d126_y" class="slide_y"/>
      <joint name="d126_yaw" class="yaw"/>
      <geom class="hull" material="d126"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d126"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d126"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d126"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d126"/>
      <site name="d126_thrust" class="thrust"/>
    </body>
    <body name="d127" pos="0 0 10" childclass="drone">
      <joint name="d127_x" class="slide_x"/>
      <joint name="d127_y" class="slide_y"/>
      <joint name="d127_yaw" class="yaw"/>
      <geom class="hull" material="d127"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d127"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d127"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d127"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d127"/>
      <site name="d127_thrust" class="thrust"/>
    </body>
    <body name="d128" pos="0 0 10" childclass="drone">
      <joint name="d128_x" class="slide_x"/>
      <joint name="d128_y" class="slide_y"/>
      <joint name="d128_yaw" class="yaw"/>
      <geom class="hull" material="d128"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d128"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d128"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d128"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d128"/>
      <site name="d128_thrust" class="thrust"/>
    </body>
    <body name="d129" pos="0 0 10" childclass="drone">
      <joint name="d129_x" class="slide_x"/>
      <joint name="d129_y" class="slide_y"/>
      <joint name="d129_yaw" class="yaw"/>
      <geom class="hull" material="d129"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d129"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d129"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d129"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d129"/>
      <site name="d129_thrust" class="thrust"/>
    </body>
    <body name="d130" pos="0 0 10" childclass="drone">
      <joint name="d130_x" class="slide_x"/>
      <joint name="d130_y" class="slide_y"/>
      <joint name="d130_yaw" class="yaw"/>
      <geom class="hull" material="d130"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d130"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d130"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d130"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d130"/>
      <site name="d130_thrust" class="thrust"/>
    </body>
    <body name="d131" pos="0 0 10" childclass="drone">
      <joint name="d131_x" class="slide_x"/>
      <joint name="d131_y" class="slide_y"/>
      <joint name="d131_yaw" class="yaw"/>
      <geom class="hull" material="d131"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d131"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d131"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d131"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d131"/>
      <site name="d131_thrust" class="thrust"/>
    </body>
    <body name="d132" pos="0 0 10" childclass="drone">
      <joint name="d132_x" class="slide_x"/>
      <joint name="d132_y" class="slide_y"/>
      <joint name="d132_yaw" class="yaw"/>
      <geom class="hull" material="d132"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d132"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d132"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d132"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d132"/>
      <site name="d132_thrust" class="thrust"/>
    </body>
    <body name="d133" pos="0 0 10" childclass="drone">
      <joint name="d133_x" class="slide_x"/>
      <joint name="d133_y" class="slide_y"/>
      <joint name="d133_yaw" class="yaw"/>
      <geom class="hull" material="d133"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d133"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d133"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d133"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d133"/>
      <site name="d133_thrust" class="thrust"/>
    </body>
    <body name="d134" pos="0 0 10" childclass="drone">
      <joint name="d134_x" class="slide_x"/>
      <joint name="d134_y" class="slide_y"/>
      <joint name="d134_yaw" class="yaw"/>
      <geom class="hull" material="d134"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d134"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d134"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d134"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d134"/>
      <site name="d134_thrust" class="thrust"/>
    </body>
    <body name="d135" pos="0 0 10" childclass="drone">
      <joint name="d135_x" class="slide_x"/>
      <joint name="d135_y" class="slide_y"/>
      <joint name="d135_yaw" class="yaw"/>
      <geom class="hull" material="d135"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d135"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d135"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d135"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d135"/>
      <site name="d135_thrust" class="thrust"/>
    </body>
    <body name="d136" pos="0 0 10" childclass="drone">
      <joint name="d136_x" class="slide_x"/>
      <joint name="d136_y" class="slide_y"/>
      <joint name="d136_yaw" class="yaw"/>
      <geom class="hull" material="d136"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d136"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d136"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d136"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d136"/>
      <site name="d136_thrust" class="thrust"/>
    </body>
    <body name="d137" pos="0 0 10" childclass="drone">
      <joint name="d137_x" class="slide_x"/>
      <joint name="d137_y" class="slide_y"/>
      <joint name="d137_yaw" class="yaw"/>
      <geom class="hull" material="d137"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d137"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d137"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d137"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d137"/>
      <site name="d137_thrust" class="thrust"/>
    </body>
    <body name="d138" pos="0 0 10" childclass="drone">
      <joint name="d138_x" class="slide_x"/>
      <joint name="d138_y" class="slide_y"/>
      <joint name="d138_yaw" class="yaw"/>
      <geom class="hull" material="d138"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d138"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d138"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d138"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d138"/>
      <site name="d138_thrust" class="thrust"/>
    </body>
    <body name="d139" pos="0 0 10" childclass="drone">
      <joint name="d139_x" class="slide_x"/>
      <joint name="d139_y" class="slide_y"/>
      <joint name="d139_yaw" class="yaw"/>
      <geom class="hull" material="d139"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d139"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d139"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d139"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d139"/>
      <site name="d139_thrust" class="thrust"/>
    </body>
    <body name="d140" pos="0 0 10" childclass="drone">
      <joint name="d140_x" class="slide_x"/>
      <joint name="d140_y" class="slide_y"/>
      <joint name="d140_yaw" class="yaw"/>
      <geom class="hull" material="d140"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d140"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d140"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d140"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d140"/>
      <site name="d140_thrust" class="thrust"/>
    </body>
    <body name="d141" pos="0 0 10" childclass="drone">
      <joint name="d141_x" class="slide_x"/>
      <joint name="d141_y" class="slide_y"/>
      <joint name="d141_yaw" class="yaw"/>
      <geom class="hull" material="d141"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d141"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d141"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d141"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d141"/>
      <site name="d141_thrust" class="thrust"/>
    </body>
    <body name="d142" pos="0 0 10" childclass="drone">
      <joint name="d142_x" class="slide_x"/>
      <joint name="d142_y" class="slide_y"/>
      <joint name="d142_yaw" class="yaw"/>
      <geom class="hull" material="d142"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d142"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d142"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d142"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d142"/>
      <site name="d142_thrust" class="thrust"/>
    </body>
    <body name="d143" pos="0 0 10" childclass="drone">
      <joint name="d143_x" class="slide_x"/>
      <joint name="d143_y" class="slide_y"/>
      <joint name="d143_yaw" class="yaw"/>
      <geom class="hull" material="d143"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d143"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d143"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d143"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d143"/>
      <site name="d143_thrust" class="thrust"/>
    </body>
    <body name="d144" pos="0 0 10" childclass="drone">
      <joint name="d144_x" class="slide_x"/>
      <joint name="d144_y" class="slide_y"/>
      <joint name="d144_yaw" class="yaw"/>
      <geom class="hull" material="d144"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d144"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d144"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d144"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d144"/>
      <site name="d144_thrust" class="thrust"/>
    </body>
    <body name="d145" pos="0 0 10" childclass="drone">
      <joint name="d145_x" class="slide_x"/>
      <joint name="d145_y" class="slide_y"/>
      <joint name="d145_yaw" class="yaw"/>
      <geom class="hull" material="d145"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d145"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d145"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d145"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d145"/>
      <site name="d145_thrust" class="thrust"/>
    </body>
    <body name="d146" pos="0 0 10" childclass="drone">
      <joint name="d146_x" class="slide_x"/>
      <joint name="d146_y" class="slide_y"/>
      <joint name="d146_yaw" class="yaw"/>
      <geom class="hull" material="d146"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d146"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d146"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d146"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d146"/>
      <site name="d146_thrust" class="thrust"/>
    </body>
    <body name="d147" pos="0 0 10" childclass="drone">
      <joint name="d147_x" class="slide_x"/>
      <joint name="d147_y" class="slide_y"/>
      <joint name="d147_yaw" class="yaw"/>
      <geom class="hull" material="d147"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d147"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d147"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d147"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d147"/>
      <site name="d147_thrust" class="thrust"/>
    </body>
    <body name="d148" pos="0 0 10" childclass="drone">
      <joint name="d148_x" class="slide_x"/>
      <joint name="d148_y" class="slide_y"/>
      <joint name="d148_yaw" class="yaw"/>
      <geom class="hull" material="d148"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d148"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d148"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d148"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d148"/>
      <site name="d148_thrust" class="thrust"/>
    </body>
    <body name="d149" pos="0 0 10" childclass="drone">
      <joint name="d149_x" class="slide_x"/>
      <joint name="d149_y" class="slide_y"/>
      <joint name="d149_yaw" class="yaw"/>
      <geom class="hull" material="d149"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d149"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d149"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d149"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d149"/>
      <site name="d149_thrust" class="thrust"/>
    </body>
    <body name="d150" pos="0 0 10" childclass="drone">
      <joint name="d150_x" class="slide_x"/>
      <joint name="d150_y" class="slide_y"/>
      <joint name="d150_yaw" class="yaw"/>
      <geom class="hull" material="d150"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d150"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d150"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d150"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d150"/>
      <site name="d150_thrust" class="thrust"/>
    </body>
    <body name="d151" pos="0 0 10" childclass="drone">
      <joint name="d151_x" class="slide_x"/>
      <joint name="d151_y" class="slide_y"/>
      <joint name="d151_yaw" class="yaw"/>
      <geom class="hull" material="d151"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d151"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d151"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d151"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d151"/>
      <site name="d151_thrust" class="thrust"/>
    </body>
    <body name="d152" pos="0 0 10" childclass="drone">
      <joint name="d152_x" class="slide_x"/>
      <joint name="d152_y" class="slide_y"/>
      <joint name="d152_yaw" class="yaw"/>
      <geom class="hull" material="d152"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d152"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d152"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d152"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d152"/>
      <site name="d152_thrust" class="thrust"/>
    </body>
    <body name="d153" pos="0 0 10" childclass="drone">
      <joint name="d153_x" class="slide_x"/>
      <joint name="d153_y" class="slide_y"/>
      <joint name="d153_yaw" class="yaw"/>
      <geom class="hull" material="d153"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d153"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d153"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d153"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d153"/>
      <site name="d153_thrust" class="thrust"/>
    </body>
    <body name="d154" pos="0 0 10" childclass="drone">
      <joint name="d154_x" class="slide_x"/>
      <joint name="d154_y" class="slide_y"/>
      <joint name="d154_yaw" class="yaw"/>
      <geom class="hull" material="d154"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d154"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d154"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d154"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d154"/>
      <site name="d154_thrust" class="thrust"/>
    </body>
    <body name="d155" pos="0 0 10" childclass="drone">
      <joint name="d155_x" class="slide_x"/>
      <joint name="d155_y" class="slide_y"/>
      <joint name="d155_yaw" class="yaw"/>
      <geom class="hull" material="d155"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d155"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d155"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d155"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d155"/>
      <site name="d155_thrust" class="thrust"/>
    </body>
    <body name="d156" pos="0 0 10" childclass="drone">
      <joint name="d156_x" class="slide_x"/>
      <joint name="d156_y" class="slide_y"/>
      <joint name="d156_yaw" class="yaw"/>
      <geom class="hull" material="d156"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d156"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d156"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d156"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d156"/>
      <site name="d156_thrust" class="thrust"/>
    </body>
    <body name="d157" pos="0 0 10" childclass="drone">
      <joint name="d157_x" class="slide_x"/>
      <joint name="d157_y" class="slide_y"/>
      <joint name="d157_yaw" class="yaw"/>
      <geom class="hull" material="d157"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d157"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d157"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d157"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d157"/>
      <site name="d157_thrust" class="thrust"/>
    </body>
    <body name="d158" pos="0 0 10" childclass="drone">
      <joint name="d158_x" class="slide_x"/>
      <joint name="d158_y" class="slide_y"/>
      <joint name="d158_yaw" class="yaw"/>
      <geom class="hull" material="d158"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d158"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d158"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d158"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d158"/>
      <site name="d158_thrust" class="thrust"/>
    </body>
    <body name="d159" pos="0 0 10" childclass="drone">
      <joint name="d159_x" class="slide_x"/>
      <joint name="d159_y" class="slide_y"/>
      <joint name="d159_yaw" class="yaw"/>
      <geom class="hull" material="d159"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d159"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d159"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d159"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d159"/>
      <site name="d159_thrust" class="thrust"/>
    </body>
    <body name="d160" pos="0 0 10" childclass="drone">
      <joint name="d160_x" class="slide_x"/>
      <joint name="d160_y" class="slide_y"/>
      <joint name="d160_yaw" class="yaw"/>
      <geom class="hull" material="d160"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d160"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d160"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d160"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d160"/>
      <site name="d160_thrust" class="thrust"/>
    </body>
    <body name="d161" pos="0 0 10" childclass="drone">
      <joint name="d161_x" class="slide_x"/>
      <joint name="d161_y" class="slide_y"/>
      <joint name="d161_yaw" class="yaw"/>
      <geom class="hull" material="d161"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d161"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d161"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d161"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d161"/>
      <site name="d161_thrust" class="thrust"/>
    </body>
    <body name="d162" pos="0 0 10" childclass="drone">
      <joint name="d162_x" class="slide_x"/>
      <joint name="d162_y" class="slide_y"/>
      <joint name="d162_yaw" class="yaw"/>
      <geom class="hull" material="d162"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d162"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d162"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d162"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d162"/>
      <site name="d162_thrust" class="thrust"/>
    </body>
    <body name="d163" pos="0 0 10" childclass="drone">
      <joint name="d163_x" class="slide_x"/>
      <joint name="d163_y" class="slide_y"/>
      <joint name="d163_yaw" class="yaw"/>
      <geom class="hull" material="d163"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d163"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d163"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d163"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d163"/>
      <site name="d163_thrust" class="thrust"/>
    </body>
    <body name="d164" pos="0 0 10" childclass="drone">
      <joint name="d164_x" class="slide_x"/>
      <joint name="d164_y" class="slide_y"/>
      <joint name="d164_yaw" class="yaw"/>
      <geom class="hull" material="d164"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d164"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d164"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d164"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d164"/>
      <site name="d164_thrust" class="thrust"/>
    </body>
    <body name="d165" pos="0 0 10" childclass="drone">
      <joint name="d165_x" class="slide_x"/>
      <joint name="d165_y" class="slide_y"/>
      <joint name="d165_yaw" class="yaw"/>
      <geom class="hull" material="d165"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d165"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d165"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d165"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d165"/>
      <site name="d165_thrust" class="thrust"/>
    </body>
    <body name="d166" pos="0 0 10" childclass="drone">
      <joint name="d166_x" class="slide_x"/>
      <joint name="d166_y" class="slide_y"/>
      <joint name="d166_yaw" class="yaw"/>
      <geom class="hull" material="d166"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d166"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d166"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d166"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d166"/>
      <site name="d166_thrust" class="thrust"/>
    </body>
    <body name="d167" pos="0 0 10" childclass="drone">
      <joint name="d167_x" class="slide_x"/>
      <joint name="d167_y" class="slide_y"/>
      <joint name="d167_yaw" class="yaw"/>
      <geom class="hull" material="d167"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d167"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d167"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d167"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d167"/>
      <site name="d167_thrust" class="thrust"/>
    </body>
    <body name="d168" pos="0 0 10" childclass="drone">
      <joint name="d168_x" class="slide_x"/>
      <joint name="d168_y" class="slide_y"/>
      <joint name="d168_yaw" class="yaw"/>
      <geom class="hull" material="d168"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d168"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d168"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d168"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d168"/>
      <site name="d168_thrust" class="thrust"/>
    </body>
    <body name="d169" pos="0 0 10" childclass="drone">
      <joint name="d169_x" class="slide_x"/>
      <joint name="d169_y" class="slide_y"/>
      <joint name="d169_yaw" class="yaw"/>
      <geom class="hull" material="d169"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d169"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d169"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d169"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d169"/>
      <site name="d169_thrust" class="thrust"/>
    </body>
    <body name="d170" pos="0 0 10" childclass="drone">
      <joint name="d170_x" class="slide_x"/>
      <joint name="d170_y" class="slide_y"/>
      <joint name="d170_yaw" class="yaw"/>
      <geom class="hull" material="d170"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d170"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d170"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d170"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d170"/>
      <site name="d170_thrust" class="thrust"/>
    </body>
    <body name="d171" pos="0 0 10" childclass="drone">
      <joint name="d171_x" class="slide_x"/>
      <joint name="d171_y" class="slide_y"/>
      <joint name="d171_yaw" class="yaw"/>
      <geom class="hull" material="d171"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d171"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d171"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d171"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d171"/>
      <site name="d171_thrust" class="thrust"/>
    </body>
    <body name="d172" pos="0 0 10" childclass="drone">
      <joint name="d172_x" class="slide_x"/>
      <joint name="d172_y" class="slide_y"/>
      <joint name="d172_yaw" class="yaw"/>
      <geom class="hull" material="d172"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d172"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d172"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d172"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d172"/>
      <site name="d172_thrust" class="thrust"/>
    </body>
    <body name="d173" pos="0 0 10" childclass="drone">
      <joint name="d173_x" class="slide_x"/>
      <joint name="d173_y" class="slide_y"/>
      <joint name="d173_yaw" class="yaw"/>
      <geom class="hull" material="d173"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d173"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d173"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d173"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d173"/>
      <site name="d173_thrust" class="thrust"/>
    </body>
    <body name="d174" pos="0 0 10" childclass="drone">
      <joint name="d174_x" class="slide_x"/>
      <joint name="d174_y" class="slide_y"/>
      <joint name="d174_yaw" class="yaw"/>
      <geom class="hull" material="d174"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d174"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d174"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d174"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d174"/>
      <site name="d174_thrust" class="thrust"/>
    </body>
    <body name="d175" pos="0 0 10" childclass="drone">
      <joint name="d175_x" class="slide_x"/>
      <joint name="d175_y" class="slide_y"/>
      <joint name="d175_yaw" class="yaw"/>
      <geom class="hull" material="d175"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d175"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d175"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d175"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d175"/>
      <site name="d175_thrust" class="thrust"/>
    </body>
    <body name="d176" pos="0 0 10" childclass="drone">
      <joint name="d176_x" class="slide_x"/>
      <joint name="d176_y" class="slide_y"/>
      <joint name="d176_yaw" class="yaw"/>
      <geom class="hull" material="d176"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d176"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d176"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d176"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d176"/>
      <site name="d176_thrust" class="thrust"/>
    </body>
    <body name="d177" pos="0 0 10" childclass="drone">
      <joint name="d177_x" class="slide_x"/>
      <joint name="d177_y" class="slide_y"/>
      <joint name="d177_yaw" class="yaw"/>
      <geom class="hull" material="d177"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d177"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d177"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d177"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d177"/>
      <site name="d177_thrust" class="thrust"/>
    </body>
    <body name="d178" pos="0 0 10" childclass="drone">
      <joint name="d178_x" class="slide_x"/>
      <joint name="d178_y" class="slide_y"/>
      <joint name="d178_yaw" class="yaw"/>
      <geom class="hull" material="d178"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d178"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d178"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d178"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d178"/>
      <site name="d178_thrust" class="thrust"/>
    </body>
    <body name="d179" pos="0 0 10" childclass="drone">
      <joint name="d179_x" class="slide_x"/>
      <joint name="d179_y" class="slide_y"/>
      <joint name="d179_yaw" class="yaw"/>
      <geom class="hull" material="d179"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d179"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d179"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d179"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d179"/>
      <site name="d179_thrust" class="thrust"/>
    </body>
    <body name="d180" pos="0 0 10" childclass="drone">
      <joint name="d180_x" class="slide_x"/>
      <joint name="d180_y" class="slide_y"/>
      <joint name="d180_yaw" class="yaw"/>
      <geom class="hull" material="d180"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d180"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d180"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d180"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d180"/>
      <site name="d180_thrust" class="thrust"/>
    </body>
    <body name="d181" pos="0 0 10" childclass="drone">
      <joint name="d181_x" class="slide_x"/>
      <joint name="d181_y" class="slide_y"/>
      <joint name="d181_yaw" class="yaw"/>
      <geom class="hull" material="d181"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d181"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d181"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d181"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d181"/>
      <site name="d181_thrust" class="thrust"/>
    </body>
    <body name="d182" pos="0 0 10" childclass="drone">
      <joint name="d182_x" class="slide_x"/>
      <joint name="d182_y" class="slide_y"/>
      <joint name="d182_yaw" class="yaw"/>
      <geom class="hull" material="d182"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d182"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d182"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d182"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d182"/>
      <site name="d182_thrust" class="thrust"/>
    </body>
    <body name="d183" pos="0 0 10" childclass="drone">
      <joint name="d183_x" class="slide_x"/>
      <joint name="d183_y" class="slide_y"/>
      <joint name="d183_yaw" class="yaw"/>
      <geom class="hull" material="d183"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d183"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d183"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d183"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d183"/>
      <site name="d183_thrust" class="thrust"/>
    </body>
    <body name="d184" pos="0 0 10" childclass="drone">
      <joint name="d184_x" class="slide_x"/>
      <joint name="d184_y" class="slide_y"/>
      <joint name="d184_yaw" class="yaw"/>
      <geom class="hull" material="d184"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d184"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d184"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d184"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d184"/>
      <site name="d184_thrust" class="thrust"/>
    </body>
    <body name="d185" pos="0 0 10" childclass="drone">
      <joint name="d185_x" class="slide_x"/>
      <joint name="d185_y" class="slide_y"/>
      <joint name="d185_yaw" class="yaw"/>
      <geom class="hull" material="d185"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d185"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d185"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d185"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d185"/>
      <site name="d185_thrust" class="thrust"/>
    </body>
    <body name="d186" pos="0 0 10" childclass="drone">
      <joint name="d186_x" class="slide_x"/>
      <joint name="d186_y" class="slide_y"/>
      <joint name="d186_yaw" class="yaw"/>
      <geom class="hull" material="d186"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d186"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d186"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d186"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d186"/>
      <site name="d186_thrust" class="thrust"/>
    </body>
    <body name="d187" pos="0 0 10" childclass="drone">
      <joint name="d187_x" class="slide_x"/>
      <joint name="d187_y" class="slide_y"/>
      <joint name="d187_yaw" class="yaw"/>
      <geom class="hull" material="d187"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d187"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d187"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d187"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d187"/>
      <site name="d187_thrust" class="thrust"/>
    </body>
    <body name="d188" pos="0 0 10" childclass="drone">
      <joint name="d188_x" class="slide_x"/>
      <joint name="d188_y" class="slide_y"/>
      <joint name="d188_yaw" class="yaw"/>
      <geom class="hull" material="d188"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d188"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d188"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d188"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d188"/>
      <site name="d188_thrust" class="thrust"/>
    </body>
    <body name="d189" pos="0 0 10" childclass="drone">
      <joint name="d189_x" class="slide_x"/>
      <joint name="d189_y" class="slide_y"/>
      <joint name="d189_yaw" class="yaw"/>
      <geom class="hull" material="d189"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d189"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d189"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d189"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d189"/>
      <site name="d189_thrust" class="thrust"/>
    </body>
    <body name="d190" pos="0 0 10" childclass="drone">
      <joint name="d190_x" class="slide_x"/>
      <joint name="d190_y" class="slide_y"/>
      <joint name="d190_yaw" class="yaw"/>
      <geom class="hull" material="d190"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d190"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d190"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d190"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d190"/>
      <site name="d190_thrust" class="thrust"/>
    </body>
    <body name="d191" pos="0 0 10" childclass="drone">
      <joint name="d191_x" class="slide_x"/>
      <joint name="d191_y" class="slide_y"/>
      <joint name="d191_yaw" class="yaw"/>
      <geom class="hull" material="d191"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d191"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d191"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d191"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d191"/>
      <site name="d191_thrust" class="thrust"/>
    </body>
    <body name="d192" pos="0 0 10" childclass="drone">
      <joint name="d192_x" class="slide_x"/>
      <joint name="d192_y" class="slide_y"/>
      <joint name="d192_yaw" class="yaw"/>
      <geom class="hull" material="d192"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d192"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d192"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d192"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d192"/>
      <site name="d192_thrust" class="thrust"/>
    </body>
    <body name="d193" pos="0 0 10" childclass="drone">
      <joint name="d193_x" class="slide_x"/>
      <joint name="d193_y" class="slide_y"/>
      <joint name="d193_yaw" class="yaw"/>
      <geom class="hull" material="d193"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d193"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d193"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d193"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d193"/>
      <site name="d193_thrust" class="thrust"/>
    </body>
    <body name="d194" pos="0 0 10" childclass="drone">
      <joint name="d194_x" class="slide_x"/>
      <joint name="d194_y" class="slide_y"/>
      <joint name="d194_yaw" class="yaw"/>
      <geom class="hull" material="d194"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d194"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d194"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d194"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d194"/>
      <site name="d194_thrust" class="thrust"/>
    </body>
    <body name="d195" pos="0 0 10" childclass="drone">
      <joint name="d195_x" class="slide_x"/>
      <joint name="d195_y" class="slide_y"/>
      <joint name="d195_yaw" class="yaw"/>
      <geom class="hull" material="d195"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d195"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d195"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d195"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d195"/>
      <site name="d195_thrust" class="thrust"/>
    </body>
    <body name="d196" pos="0 0 10" childclass="drone">
      <joint name="d196_x" class="slide_x"/>
      <joint name="d196_y" class="slide_y"/>
      <joint name="d196_yaw" class="yaw"/>
      <geom class="hull" material="d196"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d196"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d196"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d196"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d196"/>
      <site name="d196_thrust" class="thrust"/>
    </body>
    <body name="d197" pos="0 0 10" childclass="drone">
      <joint name="d197_x" class="slide_x"/>
      <joint name="d197_y" class="slide_y"/>
      <joint name="d197_yaw" class="yaw"/>
      <geom class="hull" material="d197"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d197"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d197"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d197"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d197"/>
      <site name="d197_thrust" class="thrust"/>
    </body>
    <body name="d198" pos="0 0 10" childclass="drone">
      <joint name="d198_x" class="slide_x"/>
      <joint name="d198_y" class="slide_y"/>
      <joint name="d198_yaw" class="yaw"/>
      <geom class="hull" material="d198"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d198"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d198"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d198"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d198"/>
      <site name="d198_thrust" class="thrust"/>
    </body>
    <body name="d199" pos="0 0 10" childclass="drone">
      <joint name="d199_x" class="slide_x"/>
      <joint name="d199_y" class="slide_y"/>
      <joint name="d199_yaw" class="yaw"/>
      <geom class="hull" material="d199"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d199"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d199"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d199"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d199"/>
      <site name="d199_thrust" class="thrust"/>
    </body>
    <body name="d200" pos="0 0 10" childclass="drone">
      <joint name="d200_x" class="slide_x"/>
      <joint name="d200_y" class="slide_y"/>
      <joint name="d200_yaw" class="yaw"/>
      <geom class="hull" material="d200"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d200"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d200"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d200"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d200"/>
      <site name="d200_thrust" class="thrust"/>
    </body>
    <body name="d201" pos="0 0 10" childclass="drone">
      <joint name="d201_x" class="slide_x"/>
      <joint name="d201_y" class="slide_y"/>
      <joint name="d201_yaw" class="yaw"/>
      <geom class="hull" material="d201"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d201"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d201"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d201"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d201"/>
      <site name="d201_thrust" class="thrust"/>
    </body>
    <body name="d202" pos="0 0 10" childclass="drone">
      <joint name="d202_x" class="slide_x"/>
      <joint name="d202_y" class="slide_y"/>
      <joint name="d202_yaw" class="yaw"/>
      <geom class="hull" material="d202"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d202"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d202"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d202"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d202"/>
      <site name="d202_thrust" class="thrust"/>
    </body>
    <body name="d203" pos="0 0 10" childclass="drone">
      <joint name="d203_x" class="slide_x"/>
      <joint name="d203_y" class="slide_y"/>
      <joint name="d203_yaw" class="yaw"/>
      <geom class="hull" material="d203"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d203"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d203"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d203"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d203"/>
      <site name="d203_thrust" class="thrust"/>
    </body>
    <body name="d204" pos="0 0 10" childclass="drone">
      <joint name="d204_x" class="slide_x"/>
      <joint name="d204_y" class="slide_y"/>
      <joint name="d204_yaw" class="yaw"/>
      <geom class="hull" material="d204"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d204"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d204"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d204"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d204"/>
      <site name="d204_thrust" class="thrust"/>
    </body>
    <body name="d205" pos="0 0 10" childclass="drone">
      <joint name="d205_x" class="slide_x"/>
      <joint name="d205_y" class="slide_y"/>
      <joint name="d205_yaw" class="yaw"/>
      <geom class="hull" material="d205"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d205"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d205"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d205"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d205"/>
      <site name="d205_thrust" class="thrust"/>
    </body>
    <body name="d206" pos="0 0 10" childclass="drone">
      <joint name="d206_x" class="slide_x"/>
      <joint name="d206_y" class="slide_y"/>
      <joint name="d206_yaw" class="yaw"/>
      <geom class="hull" material="d206"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d206"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d206"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d206"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d206"/>
      <site name="d206_thrust" class="thrust"/>
    </body>
    <body name="d207" pos="0 0 10" childclass="drone">
      <joint name="d207_x" class="slide_x"/>
      <joint name="d207_y" class="slide_y"/>
      <joint name="d207_yaw" class="yaw"/>
      <geom class="hull" material="d207"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d207"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d207"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d207"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d207"/>
      <site name="d207_thrust" class="thrust"/>
    </body>
    <body name="d208" pos="0 0 10" childclass="drone">
      <joint name="d208_x" class="slide_x"/>
      <joint name="d208_y" class="slide_y"/>
      <joint name="d208_yaw" class="yaw"/>
      <geom class="hull" material="d208"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d208"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d208"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d208"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d208"/>
      <site name="d208_thrust" class="thrust"/>
    </body>
    <body name="d209" pos="0 0 10" childclass="drone">
      <joint name="d209_x" class="slide_x"/>
      <joint name="d209_y" class="slide_y"/>
      <joint name="d209_yaw" class="yaw"/>
      <geom class="hull" material="d209"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d209"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d209"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d209"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d209"/>
      <site name="d209_thrust" class="thrust"/>
    </body>
    <body name="d210" pos="0 0 10" childclass="drone">
      <joint name="d210_x" class="slide_x"/>
      <joint name="d210_y" class="slide_y"/>
      <joint name="d210_yaw" class="yaw"/>
      <geom class="hull" material="d210"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d210"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d210"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d210"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d210"/>
      <site name="d210_thrust" class="thrust"/>
    </body>
    <body name="d211" pos="0 0 10" childclass="drone">
      <joint name="d211_x" class="slide_x"/>
      <joint name="d211_y" class="slide_y"/>
      <joint name="d211_yaw" class="yaw"/>
      <geom class="hull" material="d211"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d211"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d211"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d211"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d211"/>
      <site name="d211_thrust" class="thrust"/>
    </body>
    <body name="d212" pos="0 0 10" childclass="drone">
      <joint name="d212_x" class="slide_x"/>
      <joint name="d212_y" class="slide_y"/>
      <joint name="d212_yaw" class="yaw"/>
      <geom class="hull" material="d212"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d212"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d212"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d212"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d212"/>
      <site name="d212_thrust" class="thrust"/>
    </body>
    <body name="d213" pos="0 0 10" childclass="drone">
      <joint name="d213_x" class="slide_x"/>
      <joint name="d213_y" class="slide_y"/>
      <joint name="d213_yaw" class="yaw"/>
      <geom class="hull" material="d213"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d213"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d213"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d213"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d213"/>
      <site name="d213_thrust" class="thrust"/>
    </body>
    <body name="d214" pos="0 0 10" childclass="drone">
      <joint name="d214_x" class="slide_x"/>
      <joint name="d214_y" class="slide_y"/>
      <joint name="d214_yaw" class="yaw"/>
      <geom class="hull" material="d214"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d214"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d214"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d214"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d214"/>
      <site name="d214_thrust" class="thrust"/>
    </body>
    <body name="d215" pos="0 0 10" childclass="drone">
      <joint name="d215_x" class="slide_x"/>
      <joint name="d215_y" class="slide_y"/>
      <joint name="d215_yaw" class="yaw"/>
      <geom class="hull" material="d215"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d215"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d215"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d215"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d215"/>
      <site name="d215_thrust" class="thrust"/>
    </body>
    <body name="d216" pos="0 0 10" childclass="drone">
      <joint name="d216_x" class="slide_x"/>
      <joint name="d216_y" class="slide_y"/>
      <joint name="d216_yaw" class="yaw"/>
      <geom class="hull" material="d216"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d216"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d216"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d216"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d216"/>
      <site name="d216_thrust" class="thrust"/>
    </body>
    <body name="d217" pos="0 0 10" childclass="drone">
      <joint name="d217_x" class="slide_x"/>
      <joint name="d217_y" class="slide_y"/>
      <joint name="d217_yaw" class="yaw"/>
      <geom class="hull" material="d217"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d217"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d217"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d217"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d217"/>
      <site name="d217_thrust" class="thrust"/>
    </body>
    <body name="d218" pos="0 0 10" childclass="drone">
      <joint name="d218_x" class="slide_x"/>
      <joint name="d218_y" class="slide_y"/>
      <joint name="d218_yaw" class="yaw"/>
      <geom class="hull" material="d218"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d218"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d218"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d218"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d218"/>
      <site name="d218_thrust" class="thrust"/>
    </body>
    <body name="d219" pos="0 0 10" childclass="drone">
      <joint name="d219_x" class="slide_x"/>
      <joint name="d219_y" class="slide_y"/>
      <joint name="d219_yaw" class="yaw"/>
      <geom class="hull" material="d219"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d219"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d219"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d219"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d219"/>
      <site name="d219_thrust" class="thrust"/>
    </body>
    <body name="d220" pos="0 0 10" childclass="drone">
      <joint name="d220_x" class="slide_x"/>
      <joint name="d220_y" class="slide_y"/>
      <joint name="d220_yaw" class="yaw"/>
      <geom class="hull" material="d220"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d220"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d220"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d220"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d220"/>
      <site name="d220_thrust" class="thrust"/>
    </body>
    <body name="d221" pos="0 0 10" childclass="drone">
      <joint name="d221_x" class="slide_x"/>
      <joint name="d221_y" class="slide_y"/>
      <joint name="d221_yaw" class="yaw"/>
      <geom class="hull" material="d221"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d221"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d221"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d221"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d221"/>
      <site name="d221_thrust" class="thrust"/>
    </body>
    <body name="d222" pos="0 0 10" childclass="drone">
      <joint name="d222_x" class="slide_x"/>
      <joint name="d222_y" class="slide_y"/>
      <joint name="d222_yaw" class="yaw"/>
      <geom class="hull" material="d222"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d222"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d222"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d222"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d222"/>
      <site name="d222_thrust" class="thrust"/>
    </body>
    <body name="d223" pos="0 0 10" childclass="drone">
      <joint name="d223_x" class="slide_x"/>
      <joint name="d223_y" class="slide_y"/>
      <joint name="d223_yaw" class="yaw"/>
      <geom class="hull" material="d223"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d223"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d223"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d223"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d223"/>
      <site name="d223_thrust" class="thrust"/>
    </body>
    <body name="d224" pos="0 0 10" childclass="drone">
      <joint name="d224_x" class="slide_x"/>
      <joint name="d224_y" class="slide_y"/>
      <joint name="d224_yaw" class="yaw"/>
      <geom class="hull" material="d224"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d224"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d224"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d224"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d224"/>
      <site name="d224_thrust" class="thrust"/>
    </body>
    <body name="d225" pos="0 0 10" childclass="drone">
      <joint name="d225_x" class="slide_x"/>
      <joint name="d225_y" class="slide_y"/>
      <joint name="d225_yaw" class="yaw"/>
      <geom class="hull" material="d225"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d225"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d225"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d225"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d225"/>
      <site name="d225_thrust" class="thrust"/>
    </body>
    <body name="d226" pos="0 0 10" childclass="drone">
      <joint name="d226_x" class="slide_x"/>
      <joint name="d226_y" class="slide_y"/>
      <joint name="d226_yaw" class="yaw"/>
      <geom class="hull" material="d226"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d226"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d226"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d226"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d226"/>
      <site name="d226_thrust" class="thrust"/>
    </body>
    <body name="d227" pos="0 0 10" childclass="drone">
      <joint name="d227_x" class="slide_x"/>
      <joint name="d227_y" class="slide_y"/>
      <joint name="d227_yaw" class="yaw"/>
      <geom class="hull" material="d227"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d227"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d227"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d227"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d227"/>
      <site name="d227_thrust" class="thrust"/>
    </body>
    <body name="d228" pos="0 0 10" childclass="drone">
      <joint name="d228_x" class="slide_x"/>
      <joint name="d228_y" class="slide_y"/>
      <joint name="d228_yaw" class="yaw"/>
      <geom class="hull" material="d228"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d228"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d228"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d228"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d228"/>
      <site name="d228_thrust" class="thrust"/>
    </body>
    <body name="d229" pos="0 0 10" childclass="drone">
      <joint name="d229_x" class="slide_x"/>
      <joint name="d229_y" class="slide_y"/>
      <joint name="d229_yaw" class="yaw"/>
      <geom class="hull" material="d229"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d229"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d229"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d229"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d229"/>
      <site name="d229_thrust" class="thrust"/>
    </body>
    <body name="d230" pos="0 0 10" childclass="drone">
      <joint name="d230_x" class="slide_x"/>
      <joint name="d230_y" class="slide_y"/>
      <joint name="d230_yaw" class="yaw"/>
      <geom class="hull" material="d230"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d230"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d230"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d230"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d230"/>
      <site name="d230_thrust" class="thrust"/>
    </body>
    <body name="d231" pos="0 0 10" childclass="drone">
      <joint name="d231_x" class="slide_x"/>
      <joint name="d231_y" class="slide_y"/>
      <joint name="d231_yaw" class="yaw"/>
      <geom class="hull" material="d231"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d231"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d231"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d231"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d231"/>
      <site name="d231_thrust" class="thrust"/>
    </body>
    <body name="d232" pos="0 0 10" childclass="drone">
      <joint name="d232_x" class="slide_x"/>
      <joint name="d232_y" class="slide_y"/>
      <joint name="d232_yaw" class="yaw"/>
      <geom class="hull" material="d232"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d232"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d232"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d232"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d232"/>
      <site name="d232_thrust" class="thrust"/>
    </body>
    <body name="d233" pos="0 0 10" childclass="drone">
      <joint name="d233_x" class="slide_x"/>
      <joint name="d233_y" class="slide_y"/>
      <joint name="d233_yaw" class="yaw"/>
      <geom class="hull" material="d233"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d233"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d233"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d233"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d233"/>
      <site name="d233_thrust" class="thrust"/>
    </body>
    <body name="d234" pos="0 0 10" childclass="drone">
      <joint name="d234_x" class="slide_x"/>
      <joint name="d234_y" class="slide_y"/>
      <joint name="d234_yaw" class="yaw"/>
      <geom class="hull" material="d234"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d234"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d234"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d234"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d234"/>
      <site name="d234_thrust" class="thrust"/>
    </body>
    <body name="d235" pos="0 0 10" childclass="drone">
      <joint name="d235_x" class="slide_x"/>
      <joint name="d235_y" class="slide_y"/>
      <joint name="d235_yaw" class="yaw"/>
      <geom class="hull" material="d235"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d235"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d235"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d235"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d235"/>
      <site name="d235_thrust" class="thrust"/>
    </body>
    <body name="d236" pos="0 0 10" childclass="drone">
      <joint name="d236_x" class="slide_x"/>
      <joint name="d236_y" class="slide_y"/>
      <joint name="d236_yaw" class="yaw"/>
      <geom class="hull" material="d236"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d236"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d236"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d236"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d236"/>
      <site name="d236_thrust" class="thrust"/>
    </body>
    <body name="d237" pos="0 0 10" childclass="drone">
      <joint name="d237_x" class="slide_x"/>
      <joint name="d237_y" class="slide_y"/>
      <joint name="d237_yaw" class="yaw"/>
      <geom class="hull" material="d237"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d237"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d237"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d237"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d237"/>
      <site name="d237_thrust" class="thrust"/>
    </body>
    <body name="d238" pos="0 0 10" childclass="drone">
      <joint name="d238_x" class="slide_x"/>
      <joint name="d238_y" class="slide_y"/>
      <joint name="d238_yaw" class="yaw"/>
      <geom class="hull" material="d238"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d238"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d238"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d238"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d238"/>
      <site name="d238_thrust" class="thrust"/>
    </body>
    <body name="d239" pos="0 0 10" childclass="drone">
      <joint name="d239_x" class="slide_x"/>
      <joint name="d239_y" class="slide_y"/>
      <joint name="d239_yaw" class="yaw"/>
      <geom class="hull" material="d239"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d239"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d239"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d239"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d239"/>
      <site name="d239_thrust" class="thrust"/>
    </body>
    <body name="d240" pos="0 0 10" childclass="drone">
      <joint name="d240_x" class="slide_x"/>
      <joint name="d240_y" class="slide_y"/>
      <joint name="d240_yaw" class="yaw"/>
      <geom class="hull" material="d240"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d240"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d240"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d240"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d240"/>
      <site name="d240_thrust" class="thrust"/>
    </body>
    <body name="d241" pos="0 0 10" childclass="drone">
      <joint name="d241_x" class="slide_x"/>
      <joint name="d241_y" class="slide_y"/>
      <joint name="d241_yaw" class="yaw"/>
      <geom class="hull" material="d241"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d241"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d241"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d241"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d241"/>
      <site name="d241_thrust" class="thrust"/>
    </body>
    <body name="d242" pos="0 0 10" childclass="drone">
      <joint name="d242_x" class="slide_x"/>
      <joint name="d242_y" class="slide_y"/>
      <joint name="d242_yaw" class="yaw"/>
      <geom class="hull" material="d242"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d242"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d242"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d242"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d242"/>
      <site name="d242_thrust" class="thrust"/>
    </body>
    <body name="d243" pos="0 0 10" childclass="drone">
      <joint name="d243_x" class="slide_x"/>
      <joint name="d243_y" class="slide_y"/>
      <joint name="d243_yaw" class="yaw"/>
      <geom class="hull" material="d243"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d243"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d243"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d243"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d243"/>
      <site name="d243_thrust" class="thrust"/>
    </body>
    <body name="d244" pos="0 0 10" childclass="drone">
      <joint name="d244_x" class="slide_x"/>
      <joint name="d244_y" class="slide_y"/>
      <joint name="d244_yaw" class="yaw"/>
      <geom class="hull" material="d244"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d244"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d244"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d244"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d244"/>
      <site name="d244_thrust" class="thrust"/>
    </body>
    <body name="d245" pos="0 0 10" childclass="drone">
      <joint name="d245_x" class="slide_x"/>
      <joint name="d245_y" class="slide_y"/>
      <joint name="d245_yaw" class="yaw"/>
      <geom class="hull" material="d245"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d245"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d245"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d245"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d245"/>
      <site name="d245_thrust" class="thrust"/>
    </body>
    <body name="d246" pos="0 0 10" childclass="drone">
      <joint name="d246_x" class="slide_x"/>
      <joint name="d246_y" class="slide_y"/>
      <joint name="d246_yaw" class="yaw"/>
      <geom class="hull" material="d246"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d246"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d246"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d246"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d246"/>
      <site name="d246_thrust" class="thrust"/>
    </body>
    <body name="d247" pos="0 0 10" childclass="drone">
      <joint name="d247_x" class="slide_x"/>
      <joint name="d247_y" class="slide_y"/>
      <joint name="d247_yaw" class="yaw"/>
      <geom class="hull" material="d247"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d247"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d247"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d247"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d247"/>
      <site name="d247_thrust" class="thrust"/>
    </body>
    <body name="d248" pos="0 0 10" childclass="drone">
      <joint name="d248_x" class="slide_x"/>
      <joint name="d248_y" class="slide_y"/>
      <joint name="d248_yaw" class="yaw"/>
      <geom class="hull" material="d248"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d248"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d248"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d248"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d248"/>
      <site name="d248_thrust" class="thrust"/>
    </body>
    <body name="d249" pos="0 0 10" childclass="drone">
      <joint name="d249_x" class="slide_x"/>
      <joint name="d249_y" class="slide_y"/>
      <joint name="d249_yaw" class="yaw"/>
      <geom class="hull" material="d249"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d249"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d249"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d249"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d249"/>
      <site name="d249_thrust" class="thrust"/>
    </body>
    <body name="d250" pos="0 0 10" childclass="drone">
      <joint name="d250_x" class="slide_x"/>
      <joint name="d250_y" class="slide_y"/>
      <joint name="d250_yaw" class="yaw"/>
      <geom class="hull" material="d250"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d250"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d250"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d250"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d250"/>
      <site name="d250_thrust" class="thrust"/>
    </body>
    <body name="d251" pos="0 0 10" childclass="drone">
      <joint name="d251_x" class="slide_x"/>
      <joint name="d251_y" class="slide_y"/>
      <joint name="d251_yaw" class="yaw"/>
      <geom class="hull" material="d251"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d251"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d251"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d251"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d251"/>
      <site name="d251_thrust" class="thrust"/>
    </body>
    <body name="d252" pos="0 0 10" childclass="drone">
      <joint name="d252_x" class="slide_x"/>
      <joint name="d252_y" class="slide_y"/>
      <joint name="d252_yaw" class="yaw"/>
      <geom class="hull" material="d252"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d252"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d252"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d252"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d252"/>
      <site name="d252_thrust" class="thrust"/>
    </body>
    <body name="d253" pos="0 0 10" childclass="drone">
      <joint name="d253_x" class="slide_x"/>
      <joint name="d253_y" class="slide_y"/>
      <joint name="d253_yaw" class="yaw"/>
      <geom class="hull" material="d253"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d253"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d253"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d253"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d253"/>
      <site name="d253_thrust" class="thrust"/>
    </body>
    <body name="d254" pos="0 0 10" childclass="drone">
      <joint name="d254_x" class="slide_x"/>
      <joint name="d254_y" class="slide_y"/>
      <joint name="d254_yaw" class="yaw"/>
      <geom class="hull" material="d254"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d254"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d254"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d254"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d254"/>
      <site name="d254_thrust" class="thrust"/>
    </body>
    <body name="d255" pos="0 0 10" childclass="drone">
      <joint name="d255_x" class="slide_x"/>
      <joint name="d255_y" class="slide_y"/>
      <joint name="d255_yaw" class="yaw"/>
      <geom class="hull" material="d255"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d255"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d255"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d255"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d255"/>
      <site name="d255_thrust" class="thrust"/>
    </body>
    <body name="d256" pos="0 0 10" childclass="drone">
      <joint name="d256_x" class="slide_x"/>
      <joint name="d256_y" class="slide_y"/>
      <joint name="d256_yaw" class="yaw"/>
      <geom class="hull" material="d256"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d256"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d256"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d256"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d256"/>
      <site name="d256_thrust" class="thrust"/>
    </body>
    <body name="d257" pos="0 0 10" childclass="drone">
      <joint name="d257_x" class="slide_x"/>
      <joint name="d257_y" class="slide_y"/>
      <joint name="d257_yaw" class="yaw"/>
      <geom class="hull" material="d257"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d257"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d257"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d257"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d257"/>
      <site name="d257_thrust" class="thrust"/>
    </body>
    <body name="d258" pos="0 0 10" childclass="drone">
      <joint name="d258_x" class="slide_x"/>
      <joint name="d258_y" class="slide_y"/>
      <joint name="d258_yaw" class="yaw"/>
      <geom class="hull" material="d258"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d258"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d258"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d258"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d258"/>
      <site name="d258_thrust" class="thrust"/>
    </body>
    <body name="d259" pos="0 0 10" childclass="drone">
      <joint name="d259_x" class="slide_x"/>
      <joint name="d259_y" class="slide_y"/>
      <joint name="d259_yaw" class="yaw"/>
      <geom class="hull" material="d259"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d259"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d259"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d259"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d259"/>
      <site name="d259_thrust" class="thrust"/>
    </body>
    <body name="d260" pos="0 0 10" childclass="drone">
      <joint name="d260_x" class="slide_x"/>
      <joint name="d260_y" class="slide_y"/>
      <joint name="d260_yaw" class="yaw"/>
      <geom class="hull" material="d260"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d260"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d260"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d260"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d260"/>
      <site name="d260_thrust" class="thrust"/>
    </body>
    <body name="d261" pos="0 0 10" childclass="drone">
      <joint name="d261_x" class="slide_x"/>
      <joint name="d261_y" class="slide_y"/>
      <joint name="d261_yaw" class="yaw"/>
      <geom class="hull" material="d261"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d261"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d261"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d261"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d261"/>
      <site name="d261_thrust" class="thrust"/>
    </body>
    <body name="d262" pos="0 0 10" childclass="drone">
      <joint name="d262_x" class="slide_x"/>
      <joint name="d262_y" class="slide_y"/>
      <joint name="d262_yaw" class="yaw"/>
      <geom class="hull" material="d262"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d262"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d262"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d262"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d262"/>
      <site name="d262_thrust" class="thrust"/>
    </body>
    <body name="d263" pos="0 0 10" childclass="drone">
      <joint name="d263_x" class="slide_x"/>
      <joint name="d263_y" class="slide_y"/>
      <joint name="d263_yaw" class="yaw"/>
      <geom class="hull" material="d263"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d263"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d263"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d263"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d263"/>
      <site name="d263_thrust" class="thrust"/>
    </body>
    <body name="d264" pos="0 0 10" childclass="drone">
      <joint name="d264_x" class="slide_x"/>
      <joint name="d264_y" class="slide_y"/>
      <joint name="d264_yaw" class="yaw"/>
      <geom class="hull" material="d264"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d264"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d264"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d264"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d264"/>
      <site name="d264_thrust" class="thrust"/>
    </body>
    <body name="d265" pos="0 0 10" childclass="drone">
      <joint name="d265_x" class="slide_x"/>
      <joint name="d265_y" class="slide_y"/>
      <joint name="d265_yaw" class="yaw"/>
      <geom class="hull" material="d265"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d265"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d265"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d265"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d265"/>
      <site name="d265_thrust" class="thrust"/>
    </body>
    <body name="d266" pos="0 0 10" childclass="drone">
      <joint name="d266_x" class="slide_x"/>
      <joint name="d266_y" class="slide_y"/>
      <joint name="d266_yaw" class="yaw"/>
      <geom class="hull" material="d266"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d266"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d266"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d266"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d266"/>
      <site name="d266_thrust" class="thrust"/>
    </body>
    <body name="d267" pos="0 0 10" childclass="drone">
      <joint name="d267_x" class="slide_x"/>
      <joint name="d267_y" class="slide_y"/>
      <joint name="d267_yaw" class="yaw"/>
      <geom class="hull" material="d267"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d267"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d267"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d267"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d267"/>
      <site name="d267_thrust" class="thrust"/>
    </body>
    <body name="d268" pos="0 0 10" childclass="drone">
      <joint name="d268_x" class="slide_x"/>
      <joint name="d268_y" class="slide_y"/>
      <joint name="d268_yaw" class="yaw"/>
      <geom class="hull" material="d268"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d268"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d268"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d268"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d268"/>
      <site name="d268_thrust" class="thrust"/>
    </body>
    <body name="d269" pos="0 0 10" childclass="drone">
      <joint name="d269_x" class="slide_x"/>
      <joint name="d269_y" class="slide_y"/>
      <joint name="d269_yaw" class="yaw"/>
      <geom class="hull" material="d269"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d269"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d269"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d269"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d269"/>
      <site name="d269_thrust" class="thrust"/>
    </body>
    <body name="d270" pos="0 0 10" childclass="drone">
      <joint name="d270_x" class="slide_x"/>
      <joint name="d270_y" class="slide_y"/>
      <joint name="d270_yaw" class="yaw"/>
      <geom class="hull" material="d270"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d270"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d270"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d270"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d270"/>
      <site name="d270_thrust" class="thrust"/>
    </body>
    <body name="d271" pos="0 0 10" childclass="drone">
      <joint name="d271_x" class="slide_x"/>
      <joint name="d271_y" class="slide_y"/>
      <joint name="d271_yaw" class="yaw"/>
      <geom class="hull" material="d271"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d271"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d271"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d271"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d271"/>
      <site name="d271_thrust" class="thrust"/>
    </body>
    <body name="d272" pos="0 0 10" childclass="drone">
      <joint name="d272_x" class="slide_x"/>
      <joint name="d272_y" class="slide_y"/>
      <joint name="d272_yaw" class="yaw"/>
      <geom class="hull" material="d272"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d272"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d272"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d272"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d272"/>
      <site name="d272_thrust" class="thrust"/>
    </body>
    <body name="d273" pos="0 0 10" childclass="drone">
      <joint name="d273_x" class="slide_x"/>
      <joint name="d273_y" class="slide_y"/>
      <joint name="d273_yaw" class="yaw"/>
      <geom class="hull" material="d273"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d273"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d273"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d273"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d273"/>
      <site name="d273_thrust" class="thrust"/>
    </body>
    <body name="d274" pos="0 0 10" childclass="drone">
      <joint name="d274_x" class="slide_x"/>
      <joint name="d274_y" class="slide_y"/>
      <joint name="d274_yaw" class="yaw"/>
      <geom class="hull" material="d274"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d274"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d274"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d274"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d274"/>
      <site name="d274_thrust" class="thrust"/>
    </body>
    <body name="d275" pos="0 0 10" childclass="drone">
      <joint name="d275_x" class="slide_x"/>
      <joint name="d275_y" class="slide_y"/>
      <joint name="d275_yaw" class="yaw"/>
      <geom class="hull" material="d275"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d275"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d275"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d275"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d275"/>
      <site name="d275_thrust" class="thrust"/>
    </body>
    <body name="d276" pos="0 0 10" childclass="drone">
      <joint name="d276_x" class="slide_x"/>
      <joint name="d276_y" class="slide_y"/>
      <joint name="d276_yaw" class="yaw"/>
      <geom class="hull" material="d276"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d276"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d276"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d276"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d276"/>
      <site name="d276_thrust" class="thrust"/>
    </body>
    <body name="d277" pos="0 0 10" childclass="drone">
      <joint name="d277_x" class="slide_x"/>
      <joint name="d277_y" class="slide_y"/>
      <joint name="d277_yaw" class="yaw"/>
      <geom class="hull" material="d277"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d277"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d277"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d277"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d277"/>
      <site name="d277_thrust" class="thrust"/>
    </body>
    <body name="d278" pos="0 0 10" childclass="drone">
      <joint name="d278_x" class="slide_x"/>
      <joint name="d278_y" class="slide_y"/>
      <joint name="d278_yaw" class="yaw"/>
      <geom class="hull" material="d278"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d278"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d278"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d278"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d278"/>
      <site name="d278_thrust" class="thrust"/>
    </body>
    <body name="d279" pos="0 0 10" childclass="drone">
      <joint name="d279_x" class="slide_x"/>
      <joint name="d279_y" class="slide_y"/>
      <joint name="d279_yaw" class="yaw"/>
      <geom class="hull" material="d279"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d279"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d279"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d279"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d279"/>
      <site name="d279_thrust" class="thrust"/>
    </body>
    <body name="d280" pos="0 0 10" childclass="drone">
      <joint name="d280_x" class="slide_x"/>
      <joint name="d280_y" class="slide_y"/>
      <joint name="d280_yaw" class="yaw"/>
      <geom class="hull" material="d280"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d280"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d280"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d280"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d280"/>
      <site name="d280_thrust" class="thrust"/>
    </body>
    <body name="d281" pos="0 0 10" childclass="drone">
      <joint name="d281_x" class="slide_x"/>
      <joint name="d281_y" class="slide_y"/>
      <joint name="d281_yaw" class="yaw"/>
      <geom class="hull" material="d281"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d281"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d281"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d281"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d281"/>
      <site name="d281_thrust" class="thrust"/>
    </body>
    <body name="d282" pos="0 0 10" childclass="drone">
      <joint name="d282_x" class="slide_x"/>
      <joint name="d282_y" class="slide_y"/>
      <joint name="d282_yaw" class="yaw"/>
      <geom class="hull" material="d282"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d282"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d282"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d282"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d282"/>
      <site name="d282_thrust" class="thrust"/>
    </body>
    <body name="d283" pos="0 0 10" childclass="drone">
      <joint name="d283_x" class="slide_x"/>
      <joint name="d283_y" class="slide_y"/>
      <joint name="d283_yaw" class="yaw"/>
      <geom class="hull" material="d283"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d283"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d283"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d283"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d283"/>
      <site name="d283_thrust" class="thrust"/>
    </body>
    <body name="d284" pos="0 0 10" childclass="drone">
      <joint name="d284_x" class="slide_x"/>
      <joint name="d284_y" class="slide_y"/>
      <joint name="d284_yaw" class="yaw"/>
      <geom class="hull" material="d284"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d284"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d284"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d284"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d284"/>
      <site name="d284_thrust" class="thrust"/>
    </body>
    <body name="d285" pos="0 0 10" childclass="drone">
      <joint name="d285_x" class="slide_x"/>
      <joint name="d285_y" class="slide_y"/>
      <joint name="d285_yaw" class="yaw"/>
      <geom class="hull" material="d285"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d285"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d285"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d285"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d285"/>
      <site name="d285_thrust" class="thrust"/>
    </body>
    <body name="d286" pos="0 0 10" childclass="drone">
      <joint name="d286_x" class="slide_x"/>
      <joint name="d286_y" class="slide_y"/>
      <joint name="d286_yaw" class="yaw"/>
      <geom class="hull" material="d286"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d286"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d286"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d286"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d286"/>
      <site name="d286_thrust" class="thrust"/>
    </body>
    <body name="d287" pos="0 0 10" childclass="drone">
      <joint name="d287_x" class="slide_x"/>
      <joint name="d287_y" class="slide_y"/>
      <joint name="d287_yaw" class="yaw"/>
      <geom class="hull" material="d287"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d287"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d287"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d287"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d287"/>
      <site name="d287_thrust" class="thrust"/>
    </body>
    <body name="d288" pos="0 0 10" childclass="drone">
      <joint name="d288_x" class="slide_x"/>
      <joint name="d288_y" class="slide_y"/>
      <joint name="d288_yaw" class="yaw"/>
      <geom class="hull" material="d288"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d288"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d288"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d288"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d288"/>
      <site name="d288_thrust" class="thrust"/>
    </body>
    <body name="d289" pos="0 0 10" childclass="drone">
      <joint name="d289_x" class="slide_x"/>
      <joint name="d289_y" class="slide_y"/>
      <joint name="d289_yaw" class="yaw"/>
      <geom class="hull" material="d289"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d289"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d289"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d289"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d289"/>
      <site name="d289_thrust" class="thrust"/>
    </body>
    <body name="d290" pos="0 0 10" childclass="drone">
      <joint name="d290_x" class="slide_x"/>
      <joint name="d290_y" class="slide_y"/>
      <joint name="d290_yaw" class="yaw"/>
      <geom class="hull" material="d290"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d290"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d290"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d290"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d290"/>
      <site name="d290_thrust" class="thrust"/>
    </body>
    <body name="d291" pos="0 0 10" childclass="drone">
      <joint name="d291_x" class="slide_x"/>
      <joint name="d291_y" class="slide_y"/>
      <joint name="d291_yaw" class="yaw"/>
      <geom class="hull" material="d291"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d291"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d291"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d291"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d291"/>
      <site name="d291_thrust" class="thrust"/>
    </body>
    <body name="d292" pos="0 0 10" childclass="drone">
      <joint name="d292_x" class="slide_x"/>
      <joint name="d292_y" class="slide_y"/>
      <joint name="d292_yaw" class="yaw"/>
      <geom class="hull" material="d292"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d292"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d292"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d292"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d292"/>
      <site name="d292_thrust" class="thrust"/>
    </body>
    <body name="d293" pos="0 0 10" childclass="drone">
      <joint name="d293_x" class="slide_x"/>
      <joint name="d293_y" class="slide_y"/>
      <joint name="d293_yaw" class="yaw"/>
      <geom class="hull" material="d293"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d293"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d293"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d293"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d293"/>
      <site name="d293_thrust" class="thrust"/>
    </body>
    <body name="d294" pos="0 0 10" childclass="drone">
      <joint name="d294_x" class="slide_x"/>
      <joint name="d294_y" class="slide_y"/>
      <joint name="d294_yaw" class="yaw"/>
      <geom class="hull" material="d294"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d294"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d294"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d294"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d294"/>
      <site name="d294_thrust" class="thrust"/>
    </body>
    <body name="d295" pos="0 0 10" childclass="drone">
      <joint name="d295_x" class="slide_x"/>
      <joint name="d295_y" class="slide_y"/>
      <joint name="d295_yaw" class="yaw"/>
      <geom class="hull" material="d295"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d295"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d295"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d295"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d295"/>
      <site name="d295_thrust" class="thrust"/>
    </body>
    <body name="d296" pos="0 0 10" childclass="drone">
      <joint name="d296_x" class="slide_x"/>
      <joint name="d296_y" class="slide_y"/>
      <joint name="d296_yaw" class="yaw"/>
      <geom class="hull" material="d296"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d296"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d296"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d296"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d296"/>
      <site name="d296_thrust" class="thrust"/>
    </body>
    <body name="d297" pos="0 0 10" childclass="drone">
      <joint name="d297_x" class="slide_x"/>
      <joint name="d297_y" class="slide_y"/>
      <joint name="d297_yaw" class="yaw"/>
      <geom class="hull" material="d297"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d297"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d297"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d297"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d297"/>
      <site name="d297_thrust" class="thrust"/>
    </body>
    <body name="d298" pos="0 0 10" childclass="drone">
      <joint name="d298_x" class="slide_x"/>
      <joint name="d298_y" class="slide_y"/>
      <joint name="d298_yaw" class="yaw"/>
      <geom class="hull" material="d298"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d298"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d298"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d298"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d298"/>
      <site name="d298_thrust" class="thrust"/>
    </body>
    <body name="d299" pos="0 0 10" childclass="drone">
      <joint name="d299_x" class="slide_x"/>
      <joint name="d299_y" class="slide_y"/>
      <joint name="d299_yaw" class="yaw"/>
      <geom class="hull" material="d299"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d299"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d299"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d299"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d299"/>
      <site name="d299_thrust" class="thrust"/>
    </body>
    <body name="d300" pos="0 0 10" childclass="drone">
      <joint name="d300_x" class="slide_x"/>
      <joint name="d300_y" class="slide_y"/>
      <joint name="d300_yaw" class="yaw"/>
      <geom class="hull" material="d300"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d300"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d300"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d300"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d300"/>
      <site name="d300_thrust" class="thrust"/>
    </body>
    <body name="d301" pos="0 0 10" childclass="drone">
      <joint name="d301_x" class="slide_x"/>
      <joint name="d301_y" class="slide_y"/>
      <joint name="d301_yaw" class="yaw"/>
      <geom class="hull" material="d301"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d301"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d301"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d301"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d301"/>
      <site name="d301_thrust" class="thrust"/>
    </body>
    <body name="d302" pos="0 0 10" childclass="drone">
      <joint name="d302_x" class="slide_x"/>
      <joint name="d302_y" class="slide_y"/>
      <joint name="d302_yaw" class="yaw"/>
      <geom class="hull" material="d302"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d302"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d302"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d302"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d302"/>
      <site name="d302_thrust" class="thrust"/>
    </body>
    <body name="d303" pos="0 0 10" childclass="drone">
      <joint name="d303_x" class="slide_x"/>
      <joint name="d303_y" class="slide_y"/>
      <joint name="d303_yaw" class="yaw"/>
      <geom class="hull" material="d303"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d303"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d303"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d303"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d303"/>
      <site name="d303_thrust" class="thrust"/>
    </body>
    <body name="d304" pos="0 0 10" childclass="drone">
      <joint name="d304_x" class="slide_x"/>
      <joint name="d304_y" class="slide_y"/>
      <joint name="d304_yaw" class="yaw"/>
      <geom class="hull" material="d304"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d304"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d304"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d304"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d304"/>
      <site name="d304_thrust" class="thrust"/>
    </body>
    <body name="d305" pos="0 0 10" childclass="drone">
      <joint name="d305_x" class="slide_x"/>
      <joint name="d305_y" class="slide_y"/>
      <joint name="d305_yaw" class="yaw"/>
      <geom class="hull" material="d305"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d305"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d305"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d305"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d305"/>
      <site name="d305_thrust" class="thrust"/>
    </body>
    <body name="d306" pos="0 0 10" childclass="drone">
      <joint name="d306_x" class="slide_x"/>
      <joint name="d306_y" class="slide_y"/>
      <joint name="d306_yaw" class="yaw"/>
      <geom class="hull" material="d306"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d306"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d306"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d306"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d306"/>
      <site name="d306_thrust" class="thrust"/>
    </body>
    <body name="d307" pos="0 0 10" childclass="drone">
      <joint name="d307_x" class="slide_x"/>
      <joint name="d307_y" class="slide_y"/>
      <joint name="d307_yaw" class="yaw"/>
      <geom class="hull" material="d307"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d307"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d307"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d307"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d307"/>
      <site name="d307_thrust" class="thrust"/>
    </body>
    <body name="d308" pos="0 0 10" childclass="drone">
      <joint name="d308_x" class="slide_x"/>
      <joint name="d308_y" class="slide_y"/>
      <joint name="d308_yaw" class="yaw"/>
      <geom class="hull" material="d308"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d308"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d308"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d308"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d308"/>
      <site name="d308_thrust" class="thrust"/>
    </body>
    <body name="d309" pos="0 0 10" childclass="drone">
      <joint name="d309_x" class="slide_x"/>
      <joint name="d309_y" class="slide_y"/>
      <joint name="d309_yaw" class="yaw"/>
      <geom class="hull" material="d309"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d309"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d309"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d309"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d309"/>
      <site name="d309_thrust" class="thrust"/>
    </body>
    <body name="d310" pos="0 0 10" childclass="drone">
      <joint name="d310_x" class="slide_x"/>
      <joint name="d310_y" class="slide_y"/>
      <joint name="d310_yaw" class="yaw"/>
      <geom class="hull" material="d310"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d310"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d310"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d310"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d310"/>
      <site name="d310_thrust" class="thrust"/>
    </body>
    <body name="d311" pos="0 0 10" childclass="drone">
      <joint name="d311_x" class="slide_x"/>
      <joint name="d311_y" class="slide_y"/>
      <joint name="d311_yaw" class="yaw"/>
      <geom class="hull" material="d311"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d311"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d311"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d311"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d311"/>
      <site name="d311_thrust" class="thrust"/>
    </body>
    <body name="d312" pos="0 0 10" childclass="drone">
      <joint name="d312_x" class="slide_x"/>
      <joint name="d312_y" class="slide_y"/>
      <joint name="d312_yaw" class="yaw"/>
      <geom class="hull" material="d312"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d312"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d312"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d312"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d312"/>
      <site name="d312_thrust" class="thrust"/>
    </body>
    <body name="d313" pos="0 0 10" childclass="drone">
      <joint name="d313_x" class="slide_x"/>
      <joint name="d313_y" class="slide_y"/>
      <joint name="d313_yaw" class="yaw"/>
      <geom class="hull" material="d313"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d313"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d313"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d313"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d313"/>
      <site name="d313_thrust" class="thrust"/>
    </body>
    <body name="d314" pos="0 0 10" childclass="drone">
      <joint name="d314_x" class="slide_x"/>
      <joint name="d314_y" class="slide_y"/>
      <joint name="d314_yaw" class="yaw"/>
      <geom class="hull" material="d314"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d314"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d314"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d314"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d314"/>
      <site name="d314_thrust" class="thrust"/>
    </body>
    <body name="d315" pos="0 0 10" childclass="drone">
      <joint name="d315_x" class="slide_x"/>
      <joint name="d315_y" class="slide_y"/>
      <joint name="d315_yaw" class="yaw"/>
      <geom class="hull" material="d315"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d315"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d315"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d315"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d315"/>
      <site name="d315_thrust" class="thrust"/>
    </body>
    <body name="d316" pos="0 0 10" childclass="drone">
      <joint name="d316_x" class="slide_x"/>
      <joint name="d316_y" class="slide_y"/>
      <joint name="d316_yaw" class="yaw"/>
      <geom class="hull" material="d316"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d316"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d316"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d316"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d316"/>
      <site name="d316_thrust" class="thrust"/>
    </body>
    <body name="d317" pos="0 0 10" childclass="drone">
      <joint name="d317_x" class="slide_x"/>
      <joint name="d317_y" class="slide_y"/>
      <joint name="d317_yaw" class="yaw"/>
      <geom class="hull" material="d317"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d317"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d317"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d317"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d317"/>
      <site name="d317_thrust" class="thrust"/>
    </body>
    <body name="d318" pos="0 0 10" childclass="drone">
      <joint name="d318_x" class="slide_x"/>
      <joint name="d318_y" class="slide_y"/>
      <joint name="d318_yaw" class="yaw"/>
      <geom class="hull" material="d318"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d318"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d318"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d318"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d318"/>
      <site name="d318_thrust" class="thrust"/>
    </body>
    <body name="d319" pos="0 0 10" childclass="drone">
      <joint name="d319_x" class="slide_x"/>
      <joint name="d319_y" class="slide_y"/>
      <joint name="d319_yaw" class="yaw"/>
      <geom class="hull" material="d319"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d319"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d319"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d319"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d319"/>
      <site name="d319_thrust" class="thrust"/>
    </body>
    <body name="d320" pos="0 0 10" childclass="drone">
      <joint name="d320_x" class="slide_x"/>
      <joint name="d320_y" class="slide_y"/>
      <joint name="d320_yaw" class="yaw"/>
      <geom class="hull" material="d320"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d320"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d320"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d320"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d320"/>
      <site name="d320_thrust" class="thrust"/>
    </body>
    <body name="d321" pos="0 0 10" childclass="drone">
      <joint name="d321_x" class="slide_x"/>
      <joint name="d321_y" class="slide_y"/>
      <joint name="d321_yaw" class="yaw"/>
      <geom class="hull" material="d321"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d321"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d321"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d321"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d321"/>
      <site name="d321_thrust" class="thrust"/>
    </body>
    <body name="d322" pos="0 0 10" childclass="drone">
      <joint name="d322_x" class="slide_x"/>
      <joint name="d322_y" class="slide_y"/>
      <joint name="d322_yaw" class="yaw"/>
      <geom class="hull" material="d322"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d322"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d322"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d322"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d322"/>
      <site name="d322_thrust" class="thrust"/>
    </body>
    <body name="d323" pos="0 0 10" childclass="drone">
      <joint name="d323_x" class="slide_x"/>
      <joint name="d323_y" class="slide_y"/>
      <joint name="d323_yaw" class="yaw"/>
      <geom class="hull" material="d323"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d323"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d323"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d323"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d323"/>
      <site name="d323_thrust" class="thrust"/>
    </body>
    <body name="d324" pos="0 0 10" childclass="drone">
      <joint name="d324_x" class="slide_x"/>
      <joint name="d324_y" class="slide_y"/>
      <joint name="d324_yaw" class="yaw"/>
      <geom class="hull" material="d324"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d324"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d324"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d324"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d324"/>
      <site name="d324_thrust" class="thrust"/>
    </body>
    <body name="d325" pos="0 0 10" childclass="drone">
      <joint name="d325_x" class="slide_x"/>
      <joint name="d325_y" class="slide_y"/>
      <joint name="d325_yaw" class="yaw"/>
      <geom class="hull" material="d325"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d325"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d325"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d325"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d325"/>
      <site name="d325_thrust" class="thrust"/>
    </body>
    <body name="d326" pos="0 0 10" childclass="drone">
      <joint name="d326_x" class="slide_x"/>
      <joint name="d326_y" class="slide_y"/>
      <joint name="d326_yaw" class="yaw"/>
      <geom class="hull" material="d326"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d326"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d326"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d326"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d326"/>
      <site name="d326_thrust" class="thrust"/>
    </body>
    <body name="d327" pos="0 0 10" childclass="drone">
      <joint name="d327_x" class="slide_x"/>
      <joint name="d327_y" class="slide_y"/>
      <joint name="d327_yaw" class="yaw"/>
      <geom class="hull" material="d327"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d327"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d327"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d327"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d327"/>
      <site name="d327_thrust" class="thrust"/>
    </body>
    <body name="d328" pos="0 0 10" childclass="drone">
      <joint name="d328_x" class="slide_x"/>
      <joint name="d328_y" class="slide_y"/>
      <joint name="d328_yaw" class="yaw"/>
      <geom class="hull" material="d328"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d328"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d328"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d328"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d328"/>
      <site name="d328_thrust" class="thrust"/>
    </body>
    <body name="d329" pos="0 0 10" childclass="drone">
      <joint name="d329_x" class="slide_x"/>
      <joint name="d329_y" class="slide_y"/>
      <joint name="d329_yaw" class="yaw"/>
      <geom class="hull" material="d329"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d329"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d329"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d329"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d329"/>
      <site name="d329_thrust" class="thrust"/>
    </body>
    <body name="d330" pos="0 0 10" childclass="drone">
      <joint name="d330_x" class="slide_x"/>
      <joint name="d330_y" class="slide_y"/>
      <joint name="d330_yaw" class="yaw"/>
      <geom class="hull" material="d330"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d330"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d330"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d330"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d330"/>
      <site name="d330_thrust" class="thrust"/>
    </body>
    <body name="d331" pos="0 0 10" childclass="drone">
      <joint name="d331_x" class="slide_x"/>
      <joint name="d331_y" class="slide_y"/>
      <joint name="d331_yaw" class="yaw"/>
      <geom class="hull" material="d331"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d331"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d331"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d331"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d331"/>
      <site name="d331_thrust" class="thrust"/>
    </body>
    <body name="d332" pos="0 0 10" childclass="drone">
      <joint name="d332_x" class="slide_x"/>
      <joint name="d332_y" class="slide_y"/>
      <joint name="d332_yaw" class="yaw"/>
      <geom class="hull" material="d332"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d332"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d332"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d332"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d332"/>
      <site name="d332_thrust" class="thrust"/>
    </body>
    <body name="d333" pos="0 0 10" childclass="drone">
      <joint name="d333_x" class="slide_x"/>
      <joint name="d333_y" class="slide_y"/>
      <joint name="d333_yaw" class="yaw"/>
      <geom class="hull" material="d333"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d333"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d333"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d333"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d333"/>
      <site name="d333_thrust" class="thrust"/>
    </body>
    <body name="d334" pos="0 0 10" childclass="drone">
      <joint name="d334_x" class="slide_x"/>
      <joint name="d334_y" class="slide_y"/>
      <joint name="d334_yaw" class="yaw"/>
      <geom class="hull" material="d334"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d334"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d334"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d334"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d334"/>
      <site name="d334_thrust" class="thrust"/>
    </body>
    <body name="d335" pos="0 0 10" childclass="drone">
      <joint name="d335_x" class="slide_x"/>
      <joint name="d335_y" class="slide_y"/>
      <joint name="d335_yaw" class="yaw"/>
      <geom class="hull" material="d335"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d335"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d335"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d335"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d335"/>
      <site name="d335_thrust" class="thrust"/>
    </body>
    <body name="d336" pos="0 0 10" childclass="drone">
      <joint name="d336_x" class="slide_x"/>
      <joint name="d336_y" class="slide_y"/>
      <joint name="d336_yaw" class="yaw"/>
      <geom class="hull" material="d336"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d336"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d336"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d336"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d336"/>
      <site name="d336_thrust" class="thrust"/>
    </body>
    <body name="d337" pos="0 0 10" childclass="drone">
      <joint name="d337_x" class="slide_x"/>
      <joint name="d337_y" class="slide_y"/>
      <joint name="d337_yaw" class="yaw"/>
      <geom class="hull" material="d337"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d337"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d337"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d337"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d337"/>
      <site name="d337_thrust" class="thrust"/>
    </body>
    <body name="d338" pos="0 0 10" childclass="drone">
      <joint name="d338_x" class="slide_x"/>
      <joint name="d338_y" class="slide_y"/>
      <joint name="d338_yaw" class="yaw"/>
      <geom class="hull" material="d338"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d338"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d338"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d338"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d338"/>
      <site name="d338_thrust" class="thrust"/>
    </body>
    <body name="d339" pos="0 0 10" childclass="drone">
      <joint name="d339_x" class="slide_x"/>
      <joint name="d339_y" class="slide_y"/>
      <joint name="d339_yaw" class="yaw"/>
      <geom class="hull" material="d339"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d339"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d339"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d339"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d339"/>
      <site name="d339_thrust" class="thrust"/>
    </body>
    <body name="d340" pos="0 0 10" childclass="drone">
      <joint name="d340_x" class="slide_x"/>
      <joint name="d340_y" class="slide_y"/>
      <joint name="d340_yaw" class="yaw"/>
      <geom class="hull" material="d340"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d340"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d340"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d340"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d340"/>
      <site name="d340_thrust" class="thrust"/>
    </body>
    <body name="d341" pos="0 0 10" childclass="drone">
      <joint name="d341_x" class="slide_x"/>
      <joint name="d341_y" class="slide_y"/>
      <joint name="d341_yaw" class="yaw"/>
      <geom class="hull" material="d341"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d341"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d341"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d341"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d341"/>
      <site name="d341_thrust" class="thrust"/>
    </body>
    <body name="d342" pos="0 0 10" childclass="drone">
      <joint name="d342_x" class="slide_x"/>
      <joint name="d342_y" class="slide_y"/>
      <joint name="d342_yaw" class="yaw"/>
      <geom class="hull" material="d342"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d342"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d342"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d342"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d342"/>
      <site name="d342_thrust" class="thrust"/>
    </body>
    <body name="d343" pos="0 0 10" childclass="drone">
      <joint name="d343_x" class="slide_x"/>
      <joint name="d343_y" class="slide_y"/>
      <joint name="d343_yaw" class="yaw"/>
      <geom class="hull" material="d343"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d343"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d343"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d343"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d343"/>
      <site name="d343_thrust" class="thrust"/>
    </body>
    <body name="d344" pos="0 0 10" childclass="drone">
      <joint name="d344_x" class="slide_x"/>
      <joint name="d344_y" class="slide_y"/>
      <joint name="d344_yaw" class="yaw"/>
      <geom class="hull" material="d344"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d344"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d344"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d344"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d344"/>
      <site name="d344_thrust" class="thrust"/>
    </body>
    <body name="d345" pos="0 0 10" childclass="drone">
      <joint name="d345_x" class="slide_x"/>
      <joint name="d345_y" class="slide_y"/>
      <joint name="d345_yaw" class="yaw"/>
      <geom class="hull" material="d345"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d345"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d345"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d345"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d345"/>
      <site name="d345_thrust" class="thrust"/>
    </body>
    <body name="d346" pos="0 0 10" childclass="drone">
      <joint name="d346_x" class="slide_x"/>
      <joint name="d346_y" class="slide_y"/>
      <joint name="d346_yaw" class="yaw"/>
      <geom class="hull" material="d346"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d346"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d346"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d346"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d346"/>
      <site name="d346_thrust" class="thrust"/>
    </body>
    <body name="d347" pos="0 0 10" childclass="drone">
      <joint name="d347_x" class="slide_x"/>
      <joint name="d347_y" class="slide_y"/>
      <joint name="d347_yaw" class="yaw"/>
      <geom class="hull" material="d347"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d347"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d347"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d347"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d347"/>
      <site name="d347_thrust" class="thrust"/>
    </body>
    <body name="d348" pos="0 0 10" childclass="drone">
      <joint name="d348_x" class="slide_x"/>
      <joint name="d348_y" class="slide_y"/>
      <joint name="d348_yaw" class="yaw"/>
      <geom class="hull" material="d348"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d348"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d348"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d348"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d348"/>
      <site name="d348_thrust" class="thrust"/>
    </body>
    <body name="d349" pos="0 0 10" childclass="drone">
      <joint name="d349_x" class="slide_x"/>
      <joint name="d349_y" class="slide_y"/>
      <joint name="d349_yaw" class="yaw"/>
      <geom class="hull" material="d349"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d349"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d349"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d349"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d349"/>
      <site name="d349_thrust" class="thrust"/>
    </body>
    <body name="d350" pos="0 0 10" childclass="drone">
      <joint name="d350_x" class="slide_x"/>
      <joint name="d350_y" class="slide_y"/>
      <joint name="d350_yaw" class="yaw"/>
      <geom class="hull" material="d350"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d350"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d350"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d350"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d350"/>
      <site name="d350_thrust" class="thrust"/>
    </body>
    <body name="d351" pos="0 0 10" childclass="drone">
      <joint name="d351_x" class="slide_x"/>
      <joint name="d351_y" class="slide_y"/>
      <joint name="d351_yaw" class="yaw"/>
      <geom class="hull" material="d351"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d351"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d351"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d351"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d351"/>
      <site name="d351_thrust" class="thrust"/>
    </body>
    <body name="d352" pos="0 0 10" childclass="drone">
      <joint name="d352_x" class="slide_x"/>
      <joint name="d352_y" class="slide_y"/>
      <joint name="d352_yaw" class="yaw"/>
      <geom class="hull" material="d352"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d352"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d352"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d352"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d352"/>
      <site name="d352_thrust" class="thrust"/>
    </body>
    <body name="d353" pos="0 0 10" childclass="drone">
      <joint name="d353_x" class="slide_x"/>
      <joint name="d353_y" class="slide_y"/>
      <joint name="d353_yaw" class="yaw"/>
      <geom class="hull" material="d353"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d353"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d353"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d353"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d353"/>
      <site name="d353_thrust" class="thrust"/>
    </body>
    <body name="d354" pos="0 0 10" childclass="drone">
      <joint name="d354_x" class="slide_x"/>
      <joint name="d354_y" class="slide_y"/>
      <joint name="d354_yaw" class="yaw"/>
      <geom class="hull" material="d354"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d354"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d354"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d354"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d354"/>
      <site name="d354_thrust" class="thrust"/>
    </body>
    <body name="d355" pos="0 0 10" childclass="drone">
      <joint name="d355_x" class="slide_x"/>
      <joint name="d355_y" class="slide_y"/>
      <joint name="d355_yaw" class="yaw"/>
      <geom class="hull" material="d355"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d355"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d355"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d355"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d355"/>
      <site name="d355_thrust" class="thrust"/>
    </body>
    <body name="d356" pos="0 0 10" childclass="drone">
      <joint name="d356_x" class="slide_x"/>
      <joint name="d356_y" class="slide_y"/>
      <joint name="d356_yaw" class="yaw"/>
      <geom class="hull" material="d356"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d356"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d356"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d356"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d356"/>
      <site name="d356_thrust" class="thrust"/>
    </body>
    <body name="d357" pos="0 0 10" childclass="drone">
      <joint name="d357_x" class="slide_x"/>
      <joint name="d357_y" class="slide_y"/>
      <joint name="d357_yaw" class="yaw"/>
      <geom class="hull" material="d357"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d357"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d357"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d357"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d357"/>
      <site name="d357_thrust" class="thrust"/>
    </body>
    <body name="d358" pos="0 0 10" childclass="drone">
      <joint name="d358_x" class="slide_x"/>
      <joint name="d358_y" class="slide_y"/>
      <joint name="d358_yaw" class="yaw"/>
      <geom class="hull" material="d358"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d358"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d358"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d358"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d358"/>
      <site name="d358_thrust" class="thrust"/>
    </body>
    <body name="d359" pos="0 0 10" childclass="drone">
      <joint name="d359_x" class="slide_x"/>
      <joint name="d359_y" class="slide_y"/>
      <joint name="d359_yaw" class="yaw"/>
      <geom class="hull" material="d359"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d359"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d359"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d359"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d359"/>
      <site name="d359_thrust" class="thrust"/>
    </body>
    <body name="d360" pos="0 0 10" childclass="drone">
      <joint name="d360_x" class="slide_x"/>
      <joint name="d360_y" class="slide_y"/>
      <joint name="d360_yaw" class="yaw"/>
      <geom class="hull" material="d360"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d360"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d360"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d360"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d360"/>
      <site name="d360_thrust" class="thrust"/>
    </body>
    <body name="d361" pos="0 0 10" childclass="drone">
      <joint name="d361_x" class="slide_x"/>
      <joint name="d361_y" class="slide_y"/>
      <joint name="d361_yaw" class="yaw"/>
      <geom class="hull" material="d361"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d361"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d361"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d361"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d361"/>
      <site name="d361_thrust" class="thrust"/>
    </body>
    <body name="d362" pos="0 0 10" childclass="drone">
      <joint name="d362_x" class="slide_x"/>
      <joint name="d362_y" class="slide_y"/>
      <joint name="d362_yaw" class="yaw"/>
      <geom class="hull" material="d362"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d362"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d362"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d362"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d362"/>
      <site name="d362_thrust" class="thrust"/>
    </body>
    <body name="d363" pos="0 0 10" childclass="drone">
      <joint name="d363_x" class="slide_x"/>
      <joint name="d363_y" class="slide_y"/>
      <joint name="d363_yaw" class="yaw"/>
      <geom class="hull" material="d363"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d363"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d363"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d363"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d363"/>
      <site name="d363_thrust" class="thrust"/>
    </body>
    <body name="d364" pos="0 0 10" childclass="drone">
      <joint name="d364_x" class="slide_x"/>
      <joint name="d364_y" class="slide_y"/>
      <joint name="d364_yaw" class="yaw"/>
      <geom class="hull" material="d364"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d364"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d364"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d364"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d364"/>
      <site name="d364_thrust" class="thrust"/>
    </body>
    <body name="d365" pos="0 0 10" childclass="drone">
      <joint name="d365_x" class="slide_x"/>
      <joint name="d365_y" class="slide_y"/>
      <joint name="d365_yaw" class="yaw"/>
      <geom class="hull" material="d365"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d365"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d365"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d365"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d365"/>
      <site name="d365_thrust" class="thrust"/>
    </body>
    <body name="d366" pos="0 0 10" childclass="drone">
      <joint name="d366_x" class="slide_x"/>
      <joint name="d366_y" class="slide_y"/>
      <joint name="d366_yaw" class="yaw"/>
      <geom class="hull" material="d366"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d366"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d366"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d366"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d366"/>
      <site name="d366_thrust" class="thrust"/>
    </body>
    <body name="d367" pos="0 0 10" childclass="drone">
      <joint name="d367_x" class="slide_x"/>
      <joint name="d367_y" class="slide_y"/>
      <joint name="d367_yaw" class="yaw"/>
      <geom class="hull" material="d367"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d367"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d367"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d367"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d367"/>
      <site name="d367_thrust" class="thrust"/>
    </body>
    <body name="d368" pos="0 0 10" childclass="drone">
      <joint name="d368_x" class="slide_x"/>
      <joint name="d368_y" class="slide_y"/>
      <joint name="d368_yaw" class="yaw"/>
      <geom class="hull" material="d368"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d368"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d368"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d368"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d368"/>
      <site name="d368_thrust" class="thrust"/>
    </body>
    <body name="d369" pos="0 0 10" childclass="drone">
      <joint name="d369_x" class="slide_x"/>
      <joint name="d369_y" class="slide_y"/>
      <joint name="d369_yaw" class="yaw"/>
      <geom class="hull" material="d369"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d369"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d369"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d369"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d369"/>
      <site name="d369_thrust" class="thrust"/>
    </body>
    <body name="d370" pos="0 0 10" childclass="drone">
      <joint name="d370_x" class="slide_x"/>
      <joint name="d370_y" class="slide_y"/>
      <joint name="d370_yaw" class="yaw"/>
      <geom class="hull" material="d370"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d370"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d370"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d370"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d370"/>
      <site name="d370_thrust" class="thrust"/>
    </body>
    <body name="d371" pos="0 0 10" childclass="drone">
      <joint name="d371_x" class="slide_x"/>
      <joint name="d371_y" class="slide_y"/>
      <joint name="d371_yaw" class="yaw"/>
      <geom class="hull" material="d371"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d371"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d371"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d371"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d371"/>
      <site name="d371_thrust" class="thrust"/>
    </body>
    <body name="d372" pos="0 0 10" childclass="drone">
      <joint name="d372_x" class="slide_x"/>
      <joint name="d372_y" class="slide_y"/>
      <joint name="d372_yaw" class="yaw"/>
      <geom class="hull" material="d372"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d372"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d372"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d372"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d372"/>
      <site name="d372_thrust" class="thrust"/>
    </body>
    <body name="d373" pos="0 0 10" childclass="drone">
      <joint name="d373_x" class="slide_x"/>
      <joint name="d373_y" class="slide_y"/>
      <joint name="d373_yaw" class="yaw"/>
      <geom class="hull" material="d373"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d373"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d373"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d373"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d373"/>
      <site name="d373_thrust" class="thrust"/>
    </body>
    <body name="d374" pos="0 0 10" childclass="drone">
      <joint name="d374_x" class="slide_x"/>
      <joint name="d374_y" class="slide_y"/>
      <joint name="d374_yaw" class="yaw"/>
      <geom class="hull" material="d374"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d374"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d374"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d374"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d374"/>
      <site name="d374_thrust" class="thrust"/>
    </body>
    <body name="d375" pos="0 0 10" childclass="drone">
      <joint name="d375_x" class="slide_x"/>
      <joint name="d375_y" class="slide_y"/>
      <joint name="d375_yaw" class="yaw"/>
      <geom class="hull" material="d375"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d375"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d375"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d375"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d375"/>
      <site name="d375_thrust" class="thrust"/>
    </body>
    <body name="d376" pos="0 0 10" childclass="drone">
      <joint name="d376_x" class="slide_x"/>
      <joint name="d376_y" class="slide_y"/>
      <joint name="d376_yaw" class="yaw"/>
      <geom class="hull" material="d376"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d376"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d376"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d376"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d376"/>
      <site name="d376_thrust" class="thrust"/>
    </body>
    <body name="d377" pos="0 0 10" childclass="drone">
      <joint name="d377_x" class="slide_x"/>
      <joint name="d377_y" class="slide_y"/>
      <joint name="d377_yaw" class="yaw"/>
      <geom class="hull" material="d377"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d377"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d377"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d377"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d377"/>
      <site name="d377_thrust" class="thrust"/>
    </body>
    <body name="d378" pos="0 0 10" childclass="drone">
      <joint name="d378_x" class="slide_x"/>
      <joint name="d378_y" class="slide_y"/>
      <joint name="d378_yaw" class="yaw"/>
      <geom class="hull" material="d378"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d378"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d378"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d378"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d378"/>
      <site name="d378_thrust" class="thrust"/>
    </body>
    <body name="d379" pos="0 0 10" childclass="drone">
      <joint name="d379_x" class="slide_x"/>
      <joint name="d379_y" class="slide_y"/>
      <joint name="d379_yaw" class="yaw"/>
      <geom class="hull" material="d379"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d379"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d379"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d379"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d379"/>
      <site name="d379_thrust" class="thrust"/>
    </body>
    <body name="d380" pos="0 0 10" childclass="drone">
      <joint name="d380_x" class="slide_x"/>
      <joint name="d380_y" class="slide_y"/>
      <joint name="d380_yaw" class="yaw"/>
      <geom class="hull" material="d380"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d380"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d380"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d380"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d380"/>
      <site name="d380_thrust" class="thrust"/>
    </body>
    <body name="d381" pos="0 0 10" childclass="drone">
      <joint name="d381_x" class="slide_x"/>
      <joint name="d381_y" class="slide_y"/>
      <joint name="d381_yaw" class="yaw"/>
      <geom class="hull" material="d381"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d381"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d381"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d381"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d381"/>
      <site name="d381_thrust" class="thrust"/>
    </body>
    <body name="d382" pos="0 0 10" childclass="drone">
      <joint name="d382_x" class="slide_x"/>
      <joint name="d382_y" class="slide_y"/>
      <joint name="d382_yaw" class="yaw"/>
      <geom class="hull" material="d382"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d382"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d382"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d382"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d382"/>
      <site name="d382_thrust" class="thrust"/>
    </body>
    <body name="d383" pos="0 0 10" childclass="drone">
      <joint name="d383_x" class="slide_x"/>
      <joint name="d383_y" class="slide_y"/>
      <joint name="d383_yaw" class="yaw"/>
      <geom class="hull" material="d383"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d383"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d383"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d383"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d383"/>
      <site name="d383_thrust" class="thrust"/>
    </body>
    <body name="d384" pos="0 0 10" childclass="drone">
      <joint name="d384_x" class="slide_x"/>
      <joint name="d384_y" class="slide_y"/>
      <joint name="d384_yaw" class="yaw"/>
      <geom class="hull" material="d384"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d384"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d384"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d384"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d384"/>
      <site name="d384_thrust" class="thrust"/>
    </body>
    <body name="d385" pos="0 0 10" childclass="drone">
      <joint name="d385_x" class="slide_x"/>
      <joint name="d385_y" class="slide_y"/>
      <joint name="d385_yaw" class="yaw"/>
      <geom class="hull" material="d385"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d385"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d385"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d385"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d385"/>
      <site name="d385_thrust" class="thrust"/>
    </body>
    <body name="d386" pos="0 0 10" childclass="drone">
      <joint name="d386_x" class="slide_x"/>
      <joint name="d386_y" class="slide_y"/>
      <joint name="d386_yaw" class="yaw"/>
      <geom class="hull" material="d386"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d386"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d386"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d386"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d386"/>
      <site name="d386_thrust" class="thrust"/>
    </body>
    <body name="d387" pos="0 0 10" childclass="drone">
      <joint name="d387_x" class="slide_x"/>
      <joint name="d387_y" class="slide_y"/>
      <joint name="d387_yaw" class="yaw"/>
      <geom class="hull" material="d387"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d387"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d387"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d387"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d387"/>
      <site name="d387_thrust" class="thrust"/>
    </body>
    <body name="d388" pos="0 0 10" childclass="drone">
      <joint name="d388_x" class="slide_x"/>
      <joint name="d388_y" class="slide_y"/>
      <joint name="d388_yaw" class="yaw"/>
      <geom class="hull" material="d388"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d388"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d388"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d388"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d388"/>
      <site name="d388_thrust" class="thrust"/>
    </body>
    <body name="d389" pos="0 0 10" childclass="drone">
      <joint name="d389_x" class="slide_x"/>
      <joint name="d389_y" class="slide_y"/>
      <joint name="d389_yaw" class="yaw"/>
      <geom class="hull" material="d389"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d389"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d389"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d389"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d389"/>
      <site name="d389_thrust" class="thrust"/>
    </body>
    <body name="d390" pos="0 0 10" childclass="drone">
      <joint name="d390_x" class="slide_x"/>
      <joint name="d390_y" class="slide_y"/>
      <joint name="d390_yaw" class="yaw"/>
      <geom class="hull" material="d390"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d390"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d390"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d390"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d390"/>
      <site name="d390_thrust" class="thrust"/>
    </body>
    <body name="d391" pos="0 0 10" childclass="drone">
      <joint name="d391_x" class="slide_x"/>
      <joint name="d391_y" class="slide_y"/>
      <joint name="d391_yaw" class="yaw"/>
      <geom class="hull" material="d391"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d391"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d391"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d391"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d391"/>
      <site name="d391_thrust" class="thrust"/>
    </body>
    <body name="d392" pos="0 0 10" childclass="drone">
      <joint name="d392_x" class="slide_x"/>
      <joint name="d392_y" class="slide_y"/>
      <joint name="d392_yaw" class="yaw"/>
      <geom class="hull" material="d392"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d392"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d392"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d392"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d392"/>
      <site name="d392_thrust" class="thrust"/>
    </body>
    <body name="d393" pos="0 0 10" childclass="drone">
      <joint name="d393_x" class="slide_x"/>
      <joint name="d393_y" class="slide_y"/>
      <joint name="d393_yaw" class="yaw"/>
      <geom class="hull" material="d393"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d393"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d393"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d393"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d393"/>
      <site name="d393_thrust" class="thrust"/>
    </body>
    <body name="d394" pos="0 0 10" childclass="drone">
      <joint name="d394_x" class="slide_x"/>
      <joint name="d394_y" class="slide_y"/>
      <joint name="d394_yaw" class="yaw"/>
      <geom class="hull" material="d394"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d394"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d394"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d394"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d394"/>
      <site name="d394_thrust" class="thrust"/>
    </body>
    <body name="d395" pos="0 0 10" childclass="drone">
      <joint name="d395_x" class="slide_x"/>
      <joint name="d395_y" class="slide_y"/>
      <joint name="d395_yaw" class="yaw"/>
      <geom class="hull" material="d395"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d395"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d395"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d395"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d395"/>
      <site name="d395_thrust" class="thrust"/>
    </body>
    <body name="d396" pos="0 0 10" childclass="drone">
      <joint name="d396_x" class="slide_x"/>
      <joint name="d396_y" class="slide_y"/>
      <joint name="d396_yaw" class="yaw"/>
      <geom class="hull" material="d396"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d396"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d396"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d396"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d396"/>
      <site name="d396_thrust" class="thrust"/>
    </body>
    <body name="d397" pos="0 0 10" childclass="drone">
      <joint name="d397_x" class="slide_x"/>
      <joint name="d397_y" class="slide_y"/>
      <joint name="d397_yaw" class="yaw"/>
      <geom class="hull" material="d397"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d397"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d397"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d397"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d397"/>
      <site name="d397_thrust" class="thrust"/>
    </body>
    <body name="d398" pos="0 0 10" childclass="drone">
      <joint name="d398_x" class="slide_x"/>
      <joint name="d398_y" class="slide_y"/>
      <joint name="d398_yaw" class="yaw"/>
      <geom class="hull" material="d398"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d398"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d398"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d398"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d398"/>
      <site name="d398_thrust" class="thrust"/>
    </body>
    <body name="d399" pos="0 0 10" childclass="drone">
      <joint name="d399_x" class="slide_x"/>
      <joint name="d399_y" class="slide_y"/>
      <joint name="d399_yaw" class="yaw"/>
      <geom class="hull" material="d399"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d399"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d399"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d399"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d399"/>
      <site name="d399_thrust" class="thrust"/>
    </body>
    <body name="d400" pos="0 0 10" childclass="drone">
      <joint name="d400_x" class="slide_x"/>
      <joint name="d400_y" class="slide_y"/>
      <joint name="d400_yaw" class="yaw"/>
      <geom class="hull" material="d400"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d400"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d400"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d400"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d400"/>
      <site name="d400_thrust" class="thrust"/>
    </body>
    <body name="d401" pos="0 0 10" childclass="drone">
      <joint name="d401_x" class="slide_x"/>
      <joint name="d401_y" class="slide_y"/>
      <joint name="d401_yaw" class="yaw"/>
      <geom class="hull" material="d401"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d401"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d401"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d401"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d401"/>
      <site name="d401_thrust" class="thrust"/>
    </body>
    <body name="d402" pos="0 0 10" childclass="drone">
      <joint name="d402_x" class="slide_x"/>
      <joint name="d402_y" class="slide_y"/>
      <joint name="d402_yaw" class="yaw"/>
      <geom class="hull" material="d402"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d402"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d402"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d402"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d402"/>
      <site name="d402_thrust" class="thrust"/>
    </body>
    <body name="d403" pos="0 0 10" childclass="drone">
      <joint name="d403_x" class="slide_x"/>
      <joint name="d403_y" class="slide_y"/>
      <joint name="d403_yaw" class="yaw"/>
      <geom class="hull" material="d403"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d403"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d403"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d403"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d403"/>
      <site name="d403_thrust" class="thrust"/>
    </body>
    <body name="d404" pos="0 0 10" childclass="drone">
      <joint name="d404_x" class="slide_x"/>
      <joint name="d404_y" class="slide_y"/>
      <joint name="d404_yaw" class="yaw"/>
      <geom class="hull" material="d404"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d404"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d404"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d404"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d404"/>
      <site name="d404_thrust" class="thrust"/>
    </body>
    <body name="d405" pos="0 0 10" childclass="drone">
      <joint name="d405_x" class="slide_x"/>
      <joint name="d405_y" class="slide_y"/>
      <joint name="d405_yaw" class="yaw"/>
      <geom class="hull" material="d405"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d405"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d405"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d405"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d405"/>
      <site name="d405_thrust" class="thrust"/>
    </body>
    <body name="d406" pos="0 0 10" childclass="drone">
      <joint name="d406_x" class="slide_x"/>
      <joint name="d406_y" class="slide_y"/>
      <joint name="d406_yaw" class="yaw"/>
      <geom class="hull" material="d406"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d406"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d406"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d406"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d406"/>
      <site name="d406_thrust" class="thrust"/>
    </body>
    <body name="d407" pos="0 0 10" childclass="drone">
      <joint name="d407_x" class="slide_x"/>
      <joint name="d407_y" class="slide_y"/>
      <joint name="d407_yaw" class="yaw"/>
      <geom class="hull" material="d407"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d407"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d407"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d407"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d407"/>
      <site name="d407_thrust" class="thrust"/>
    </body>
    <body name="d408" pos="0 0 10" childclass="drone">
      <joint name="d408_x" class="slide_x"/>
      <joint name="d408_y" class="slide_y"/>
      <joint name="d408_yaw" class="yaw"/>
      <geom class="hull" material="d408"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d408"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d408"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d408"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d408"/>
      <site name="d408_thrust" class="thrust"/>
    </body>
    <body name="d409" pos="0 0 10" childclass="drone">
      <joint name="d409_x" class="slide_x"/>
      <joint name="d409_y" class="slide_y"/>
      <joint name="d409_yaw" class="yaw"/>
      <geom class="hull" material="d409"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d409"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d409"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d409"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d409"/>
      <site name="d409_thrust" class="thrust"/>
    </body>
    <body name="d410" pos="0 0 10" childclass="drone">
      <joint name="d410_x" class="slide_x"/>
      <joint name="d410_y" class="slide_y"/>
      <joint name="d410_yaw" class="yaw"/>
      <geom class="hull" material="d410"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d410"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d410"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d410"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d410"/>
      <site name="d410_thrust" class="thrust"/>
    </body>
    <body name="d411" pos="0 0 10" childclass="drone">
      <joint name="d411_x" class="slide_x"/>
      <joint name="d411_y" class="slide_y"/>
      <joint name="d411_yaw" class="yaw"/>
      <geom class="hull" material="d411"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d411"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d411"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d411"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d411"/>
      <site name="d411_thrust" class="thrust"/>
    </body>
    <body name="d412" pos="0 0 10" childclass="drone">
      <joint name="d412_x" class="slide_x"/>
      <joint name="d412_y" class="slide_y"/>
      <joint name="d412_yaw" class="yaw"/>
      <geom class="hull" material="d412"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d412"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d412"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d412"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d412"/>
      <site name="d412_thrust" class="thrust"/>
    </body>
    <body name="d413" pos="0 0 10" childclass="drone">
      <joint name="d413_x" class="slide_x"/>
      <joint name="d413_y" class="slide_y"/>
      <joint name="d413_yaw" class="yaw"/>
      <geom class="hull" material="d413"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d413"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d413"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d413"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d413"/>
      <site name="d413_thrust" class="thrust"/>
    </body>
    <body name="d414" pos="0 0 10" childclass="drone">
      <joint name="d414_x" class="slide_x"/>
      <joint name="d414_y" class="slide_y"/>
      <joint name="d414_yaw" class="yaw"/>
      <geom class="hull" material="d414"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d414"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d414"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d414"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d414"/>
      <site name="d414_thrust" class="thrust"/>
    </body>
    <body name="d415" pos="0 0 10" childclass="drone">
      <joint name="d415_x" class="slide_x"/>
      <joint name="d415_y" class="slide_y"/>
      <joint name="d415_yaw" class="yaw"/>
      <geom class="hull" material="d415"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d415"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d415"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d415"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d415"/>
      <site name="d415_thrust" class="thrust"/>
    </body>
    <body name="d416" pos="0 0 10" childclass="drone">
      <joint name="d416_x" class="slide_x"/>
      <joint name="d416_y" class="slide_y"/>
      <joint name="d416_yaw" class="yaw"/>
      <geom class="hull" material="d416"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d416"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d416"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d416"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d416"/>
      <site name="d416_thrust" class="thrust"/>
    </body>
    <body name="d417" pos="0 0 10" childclass="drone">
      <joint name="d417_x" class="slide_x"/>
      <joint name="d417_y" class="slide_y"/>
      <joint name="d417_yaw" class="yaw"/>
      <geom class="hull" material="d417"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d417"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d417"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d417"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d417"/>
      <site name="d417_thrust" class="thrust"/>
    </body>
    <body name="d418" pos="0 0 10" childclass="drone">
      <joint name="d418_x" class="slide_x"/>
      <joint name="d418_y" class="slide_y"/>
      <joint name="d418_yaw" class="yaw"/>
      <geom class="hull" material="d418"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d418"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d418"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d418"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d418"/>
      <site name="d418_thrust" class="thrust"/>
    </body>
    <body name="d419" pos="0 0 10" childclass="drone">
      <joint name="d419_x" class="slide_x"/>
      <joint name="d419_y" class="slide_y"/>
      <joint name="d419_yaw" class="yaw"/>
      <geom class="hull" material="d419"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d419"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d419"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d419"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d419"/>
      <site name="d419_thrust" class="thrust"/>
    </body>
    <body name="d420" pos="0 0 10" childclass="drone">
      <joint name="d420_x" class="slide_x"/>
      <joint name="d420_y" class="slide_y"/>
      <joint name="d420_yaw" class="yaw"/>
      <geom class="hull" material="d420"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d420"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d420"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d420"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d420"/>
      <site name="d420_thrust" class="thrust"/>
    </body>
    <body name="d421" pos="0 0 10" childclass="drone">
      <joint name="d421_x" class="slide_x"/>
      <joint name="d421_y" class="slide_y"/>
      <joint name="d421_yaw" class="yaw"/>
      <geom class="hull" material="d421"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d421"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d421"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d421"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d421"/>
      <site name="d421_thrust" class="thrust"/>
    </body>
    <body name="d422" pos="0 0 10" childclass="drone">
      <joint name="d422_x" class="slide_x"/>
      <joint name="d422_y" class="slide_y"/>
      <joint name="d422_yaw" class="yaw"/>
      <geom class="hull" material="d422"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d422"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d422"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d422"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d422"/>
      <site name="d422_thrust" class="thrust"/>
    </body>
    <body name="d423" pos="0 0 10" childclass="drone">
      <joint name="d423_x" class="slide_x"/>
      <joint name="d423_y" class="slide_y"/>
      <joint name="d423_yaw" class="yaw"/>
      <geom class="hull" material="d423"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d423"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d423"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d423"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d423"/>
      <site name="d423_thrust" class="thrust"/>
    </body>
    <body name="d424" pos="0 0 10" childclass="drone">
      <joint name="d424_x" class="slide_x"/>
      <joint name="d424_y" class="slide_y"/>
      <joint name="d424_yaw" class="yaw"/>
      <geom class="hull" material="d424"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d424"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d424"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d424"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d424"/>
      <site name="d424_thrust" class="thrust"/>
    </body>
    <body name="d425" pos="0 0 10" childclass="drone">
      <joint name="d425_x" class="slide_x"/>
      <joint name="d425_y" class="slide_y"/>
      <joint name="d425_yaw" class="yaw"/>
      <geom class="hull" material="d425"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d425"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d425"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d425"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d425"/>
      <site name="d425_thrust" class="thrust"/>
    </body>
    <body name="d426" pos="0 0 10" childclass="drone">
      <joint name="d426_x" class="slide_x"/>
      <joint name="d426_y" class="slide_y"/>
      <joint name="d426_yaw" class="yaw"/>
      <geom class="hull" material="d426"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d426"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d426"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d426"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d426"/>
      <site name="d426_thrust" class="thrust"/>
    </body>
    <body name="d427" pos="0 0 10" childclass="drone">
      <joint name="d427_x" class="slide_x"/>
      <joint name="d427_y" class="slide_y"/>
      <joint name="d427_yaw" class="yaw"/>
      <geom class="hull" material="d427"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d427"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d427"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d427"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d427"/>
      <site name="d427_thrust" class="thrust"/>
    </body>
    <body name="d428" pos="0 0 10" childclass="drone">
      <joint name="d428_x" class="slide_x"/>
      <joint name="d428_y" class="slide_y"/>
      <joint name="d428_yaw" class="yaw"/>
      <geom class="hull" material="d428"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d428"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d428"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d428"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d428"/>
      <site name="d428_thrust" class="thrust"/>
    </body>
    <body name="d429" pos="0 0 10" childclass="drone">
      <joint name="d429_x" class="slide_x"/>
      <joint name="d429_y" class="slide_y"/>
      <joint name="d429_yaw" class="yaw"/>
      <geom class="hull" material="d429"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d429"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d429"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d429"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d429"/>
      <site name="d429_thrust" class="thrust"/>
    </body>
    <body name="d430" pos="0 0 10" childclass="drone">
      <joint name="d430_x" class="slide_x"/>
      <joint name="d430_y" class="slide_y"/>
      <joint name="d430_yaw" class="yaw"/>
      <geom class="hull" material="d430"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d430"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d430"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d430"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d430"/>
      <site name="d430_thrust" class="thrust"/>
    </body>
    <body name="d431" pos="0 0 10" childclass="drone">
      <joint name="d431_x" class="slide_x"/>
      <joint name="d431_y" class="slide_y"/>
      <joint name="d431_yaw" class="yaw"/>
      <geom class="hull" material="d431"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d431"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d431"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d431"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d431"/>
      <site name="d431_thrust" class="thrust"/>
    </body>
    <body name="d432" pos="0 0 10" childclass="drone">
      <joint name="d432_x" class="slide_x"/>
      <joint name="d432_y" class="slide_y"/>
      <joint name="d432_yaw" class="yaw"/>
      <geom class="hull" material="d432"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d432"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d432"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d432"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d432"/>
      <site name="d432_thrust" class="thrust"/>
    </body>
    <body name="d433" pos="0 0 10" childclass="drone">
      <joint name="d433_x" class="slide_x"/>
      <joint name="d433_y" class="slide_y"/>
      <joint name="d433_yaw" class="yaw"/>
      <geom class="hull" material="d433"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d433"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d433"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d433"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d433"/>
      <site name="d433_thrust" class="thrust"/>
    </body>
    <body name="d434" pos="0 0 10" childclass="drone">
      <joint name="d434_x" class="slide_x"/>
      <joint name="d434_y" class="slide_y"/>
      <joint name="d434_yaw" class="yaw"/>
      <geom class="hull" material="d434"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d434"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d434"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d434"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d434"/>
      <site name="d434_thrust" class="thrust"/>
    </body>
    <body name="d435" pos="0 0 10" childclass="drone">
      <joint name="d435_x" class="slide_x"/>
      <joint name="d435_y" class="slide_y"/>
      <joint name="d435_yaw" class="yaw"/>
      <geom class="hull" material="d435"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d435"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d435"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d435"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d435"/>
      <site name="d435_thrust" class="thrust"/>
    </body>
    <body name="d436" pos="0 0 10" childclass="drone">
      <joint name="d436_x" class="slide_x"/>
      <joint name="d436_y" class="slide_y"/>
      <joint name="d436_yaw" class="yaw"/>
      <geom class="hull" material="d436"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d436"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d436"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d436"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d436"/>
      <site name="d436_thrust" class="thrust"/>
    </body>
    <body name="d437" pos="0 0 10" childclass="drone">
      <joint name="d437_x" class="slide_x"/>
      <joint name="d437_y" class="slide_y"/>
      <joint name="d437_yaw" class="yaw"/>
      <geom class="hull" material="d437"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d437"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d437"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d437"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d437"/>
      <site name="d437_thrust" class="thrust"/>
    </body>
    <body name="d438" pos="0 0 10" childclass="drone">
      <joint name="d438_x" class="slide_x"/>
      <joint name="d438_y" class="slide_y"/>
      <joint name="d438_yaw" class="yaw"/>
      <geom class="hull" material="d438"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d438"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d438"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d438"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d438"/>
      <site name="d438_thrust" class="thrust"/>
    </body>
    <body name="d439" pos="0 0 10" childclass="drone">
      <joint name="d439_x" class="slide_x"/>
      <joint name="d439_y" class="slide_y"/>
      <joint name="d439_yaw" class="yaw"/>
      <geom class="hull" material="d439"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d439"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d439"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d439"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d439"/>
      <site name="d439_thrust" class="thrust"/>
    </body>
    <body name="d440" pos="0 0 10" childclass="drone">
      <joint name="d440_x" class="slide_x"/>
      <joint name="d440_y" class="slide_y"/>
      <joint name="d440_yaw" class="yaw"/>
      <geom class="hull" material="d440"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d440"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d440"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d440"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d440"/>
      <site name="d440_thrust" class="thrust"/>
    </body>
    <body name="d441" pos="0 0 10" childclass="drone">
      <joint name="d441_x" class="slide_x"/>
      <joint name="d441_y" class="slide_y"/>
      <joint name="d441_yaw" class="yaw"/>
      <geom class="hull" material="d441"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d441"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d441"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d441"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d441"/>
      <site name="d441_thrust" class="thrust"/>
    </body>
    <body name="d442" pos="0 0 10" childclass="drone">
      <joint name="d442_x" class="slide_x"/>
      <joint name="d442_y" class="slide_y"/>
      <joint name="d442_yaw" class="yaw"/>
      <geom class="hull" material="d442"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d442"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d442"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d442"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d442"/>
      <site name="d442_thrust" class="thrust"/>
    </body>
    <body name="d443" pos="0 0 10" childclass="drone">
      <joint name="d443_x" class="slide_x"/>
      <joint name="d443_y" class="slide_y"/>
      <joint name="d443_yaw" class="yaw"/>
      <geom class="hull" material="d443"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d443"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d443"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d443"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d443"/>
      <site name="d443_thrust" class="thrust"/>
    </body>
    <body name="d444" pos="0 0 10" childclass="drone">
      <joint name="d444_x" class="slide_x"/>
      <joint name="d444_y" class="slide_y"/>
      <joint name="d444_yaw" class="yaw"/>
      <geom class="hull" material="d444"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d444"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d444"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d444"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d444"/>
      <site name="d444_thrust" class="thrust"/>
    </body>
    <body name="d445" pos="0 0 10" childclass="drone">
      <joint name="d445_x" class="slide_x"/>
      <joint name="d445_y" class="slide_y"/>
      <joint name="d445_yaw" class="yaw"/>
      <geom class="hull" material="d445"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d445"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d445"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d445"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d445"/>
      <site name="d445_thrust" class="thrust"/>
    </body>
    <body name="d446" pos="0 0 10" childclass="drone">
      <joint name="d446_x" class="slide_x"/>
      <joint name="d446_y" class="slide_y"/>
      <joint name="d446_yaw" class="yaw"/>
      <geom class="hull" material="d446"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d446"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d446"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d446"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d446"/>
      <site name="d446_thrust" class="thrust"/>
    </body>
    <body name="d447" pos="0 0 10" childclass="drone">
      <joint name="d447_x" class="slide_x"/>
      <joint name="d447_y" class="slide_y"/>
      <joint name="d447_yaw" class="yaw"/>
      <geom class="hull" material="d447"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d447"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d447"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d447"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d447"/>
      <site name="d447_thrust" class="thrust"/>
    </body>
    <body name="d448" pos="0 0 10" childclass="drone">
      <joint name="d448_x" class="slide_x"/>
      <joint name="d448_y" class="slide_y"/>
      <joint name="d448_yaw" class="yaw"/>
      <geom class="hull" material="d448"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d448"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d448"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d448"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d448"/>
      <site name="d448_thrust" class="thrust"/>
    </body>
    <body name="d449" pos="0 0 10" childclass="drone">
      <joint name="d449_x" class="slide_x"/>
      <joint name="d449_y" class="slide_y"/>
      <joint name="d449_yaw" class="yaw"/>
      <geom class="hull" material="d449"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d449"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d449"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d449"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d449"/>
      <site name="d449_thrust" class="thrust"/>
    </body>
    <body name="d450" pos="0 0 10" childclass="drone">
      <joint name="d450_x" class="slide_x"/>
      <joint name="d450_y" class="slide_y"/>
      <joint name="d450_yaw" class="yaw"/>
      <geom class="hull" material="d450"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d450"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d450"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d450"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d450"/>
      <site name="d450_thrust" class="thrust"/>
    </body>
    <body name="d451" pos="0 0 10" childclass="drone">
      <joint name="d451_x" class="slide_x"/>
      <joint name="d451_y" class="slide_y"/>
      <joint name="d451_yaw" class="yaw"/>
      <geom class="hull" material="d451"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d451"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d451"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d451"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d451"/>
      <site name="d451_thrust" class="thrust"/>
    </body>
    <body name="d452" pos="0 0 10" childclass="drone">
      <joint name="d452_x" class="slide_x"/>
      <joint name="d452_y" class="slide_y"/>
      <joint name="d452_yaw" class="yaw"/>
      <geom class="hull" material="d452"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d452"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d452"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d452"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d452"/>
      <site name="d452_thrust" class="thrust"/>
    </body>
    <body name="d453" pos="0 0 10" childclass="drone">
      <joint name="d453_x" class="slide_x"/>
      <joint name="d453_y" class="slide_y"/>
      <joint name="d453_yaw" class="yaw"/>
      <geom class="hull" material="d453"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d453"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d453"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d453"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d453"/>
      <site name="d453_thrust" class="thrust"/>
    </body>
    <body name="d454" pos="0 0 10" childclass="drone">
      <joint name="d454_x" class="slide_x"/>
      <joint name="d454_y" class="slide_y"/>
      <joint name="d454_yaw" class="yaw"/>
      <geom class="hull" material="d454"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d454"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d454"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d454"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d454"/>
      <site name="d454_thrust" class="thrust"/>
    </body>
    <body name="d455" pos="0 0 10" childclass="drone">
      <joint name="d455_x" class="slide_x"/>
      <joint name="d455_y" class="slide_y"/>
      <joint name="d455_yaw" class="yaw"/>
      <geom class="hull" material="d455"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d455"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d455"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d455"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d455"/>
      <site name="d455_thrust" class="thrust"/>
    </body>
    <body name="d456" pos="0 0 10" childclass="drone">
      <joint name="d456_x" class="slide_x"/>
      <joint name="d456_y" class="slide_y"/>
      <joint name="d456_yaw" class="yaw"/>
      <geom class="hull" material="d456"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d456"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d456"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d456"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d456"/>
      <site name="d456_thrust" class="thrust"/>
    </body>
    <body name="d457" pos="0 0 10" childclass="drone">
      <joint name="d457_x" class="slide_x"/>
      <joint name="d457_y" class="slide_y"/>
      <joint name="d457_yaw" class="yaw"/>
      <geom class="hull" material="d457"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d457"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d457"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d457"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d457"/>
      <site name="d457_thrust" class="thrust"/>
    </body>
    <body name="d458" pos="0 0 10" childclass="drone">
      <joint name="d458_x" class="slide_x"/>
      <joint name="d458_y" class="slide_y"/>
      <joint name="d458_yaw" class="yaw"/>
      <geom class="hull" material="d458"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d458"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d458"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d458"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d458"/>
      <site name="d458_thrust" class="thrust"/>
    </body>
    <body name="d459" pos="0 0 10" childclass="drone">
      <joint name="d459_x" class="slide_x"/>
      <joint name="d459_y" class="slide_y"/>
      <joint name="d459_yaw" class="yaw"/>
      <geom class="hull" material="d459"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d459"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d459"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d459"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d459"/>
      <site name="d459_thrust" class="thrust"/>
    </body>
    <body name="d460" pos="0 0 10" childclass="drone">
      <joint name="d460_x" class="slide_x"/>
      <joint name="d460_y" class="slide_y"/>
      <joint name="d460_yaw" class="yaw"/>
      <geom class="hull" material="d460"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d460"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d460"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d460"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d460"/>
      <site name="d460_thrust" class="thrust"/>
    </body>
    <body name="d461" pos="0 0 10" childclass="drone">
      <joint name="d461_x" class="slide_x"/>
      <joint name="d461_y" class="slide_y"/>
      <joint name="d461_yaw" class="yaw"/>
      <geom class="hull" material="d461"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d461"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d461"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d461"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d461"/>
      <site name="d461_thrust" class="thrust"/>
    </body>
    <body name="d462" pos="0 0 10" childclass="drone">
      <joint name="d462_x" class="slide_x"/>
      <joint name="d462_y" class="slide_y"/>
      <joint name="d462_yaw" class="yaw"/>
      <geom class="hull" material="d462"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d462"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d462"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d462"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d462"/>
      <site name="d462_thrust" class="thrust"/>
    </body>
    <body name="d463" pos="0 0 10" childclass="drone">
      <joint name="d463_x" class="slide_x"/>
      <joint name="d463_y" class="slide_y"/>
      <joint name="d463_yaw" class="yaw"/>
      <geom class="hull" material="d463"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d463"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d463"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d463"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d463"/>
      <site name="d463_thrust" class="thrust"/>
    </body>
    <body name="d464" pos="0 0 10" childclass="drone">
      <joint name="d464_x" class="slide_x"/>
      <joint name="d464_y" class="slide_y"/>
      <joint name="d464_yaw" class="yaw"/>
      <geom class="hull" material="d464"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d464"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d464"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d464"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d464"/>
      <site name="d464_thrust" class="thrust"/>
    </body>
    <body name="d465" pos="0 0 10" childclass="drone">
      <joint name="d465_x" class="slide_x"/>
      <joint name="d465_y" class="slide_y"/>
      <joint name="d465_yaw" class="yaw"/>
      <geom class="hull" material="d465"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d465"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d465"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d465"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d465"/>
      <site name="d465_thrust" class="thrust"/>
    </body>
    <body name="d466" pos="0 0 10" childclass="drone">
      <joint name="d466_x" class="slide_x"/>
      <joint name="d466_y" class="slide_y"/>
      <joint name="d466_yaw" class="yaw"/>
      <geom class="hull" material="d466"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d466"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d466"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d466"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d466"/>
      <site name="d466_thrust" class="thrust"/>
    </body>
    <body name="d467" pos="0 0 10" childclass="drone">
      <joint name="d467_x" class="slide_x"/>
      <joint name="d467_y" class="slide_y"/>
      <joint name="d467_yaw" class="yaw"/>
      <geom class="hull" material="d467"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d467"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d467"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d467"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d467"/>
      <site name="d467_thrust" class="thrust"/>
    </body>
    <body name="d468" pos="0 0 10" childclass="drone">
      <joint name="d468_x" class="slide_x"/>
      <joint name="d468_y" class="slide_y"/>
      <joint name="d468_yaw" class="yaw"/>
      <geom class="hull" material="d468"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d468"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d468"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d468"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d468"/>
      <site name="d468_thrust" class="thrust"/>
    </body>
    <body name="d469" pos="0 0 10" childclass="drone">
      <joint name="d469_x" class="slide_x"/>
      <joint name="d469_y" class="slide_y"/>
      <joint name="d469_yaw" class="yaw"/>
      <geom class="hull" material="d469"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d469"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d469"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d469"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d469"/>
      <site name="d469_thrust" class="thrust"/>
    </body>
    <body name="d470" pos="0 0 10" childclass="drone">
      <joint name="d470_x" class="slide_x"/>
      <joint name="d470_y" class="slide_y"/>
      <joint name="d470_yaw" class="yaw"/>
      <geom class="hull" material="d470"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d470"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d470"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d470"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d470"/>
      <site name="d470_thrust" class="thrust"/>
    </body>
    <body name="d471" pos="0 0 10" childclass="drone">
      <joint name="d471_x" class="slide_x"/>
      <joint name="d471_y" class="slide_y"/>
      <joint name="d471_yaw" class="yaw"/>
      <geom class="hull" material="d471"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d471"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d471"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d471"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d471"/>
      <site name="d471_thrust" class="thrust"/>
    </body>
    <body name="d472" pos="0 0 10" childclass="drone">
      <joint name="d472_x" class="slide_x"/>
      <joint name="d472_y" class="slide_y"/>
      <joint name="d472_yaw" class="yaw"/>
      <geom class="hull" material="d472"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d472"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d472"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d472"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d472"/>
      <site name="d472_thrust" class="thrust"/>
    </body>
    <body name="d473" pos="0 0 10" childclass="drone">
      <joint name="d473_x" class="slide_x"/>
      <joint name="d473_y" class="slide_y"/>
      <joint name="d473_yaw" class="yaw"/>
      <geom class="hull" material="d473"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d473"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d473"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d473"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d473"/>
      <site name="d473_thrust" class="thrust"/>
    </body>
    <body name="d474" pos="0 0 10" childclass="drone">
      <joint name="d474_x" class="slide_x"/>
      <joint name="d474_y" class="slide_y"/>
      <joint name="d474_yaw" class="yaw"/>
      <geom class="hull" material="d474"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d474"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d474"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d474"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d474"/>
      <site name="d474_thrust" class="thrust"/>
    </body>
    <body name="d475" pos="0 0 10" childclass="drone">
      <joint name="d475_x" class="slide_x"/>
      <joint name="d475_y" class="slide_y"/>
      <joint name="d475_yaw" class="yaw"/>
      <geom class="hull" material="d475"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d475"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d475"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d475"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d475"/>
      <site name="d475_thrust" class="thrust"/>
    </body>
    <body name="d476" pos="0 0 10" childclass="drone">
      <joint name="d476_x" class="slide_x"/>
      <joint name="d476_y" class="slide_y"/>
      <joint name="d476_yaw" class="yaw"/>
      <geom class="hull" material="d476"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d476"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d476"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d476"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d476"/>
      <site name="d476_thrust" class="thrust"/>
    </body>
    <body name="d477" pos="0 0 10" childclass="drone">
      <joint name="d477_x" class="slide_x"/>
      <joint name="d477_y" class="slide_y"/>
      <joint name="d477_yaw" class="yaw"/>
      <geom class="hull" material="d477"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d477"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d477"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d477"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d477"/>
      <site name="d477_thrust" class="thrust"/>
    </body>
    <body name="d478" pos="0 0 10" childclass="drone">
      <joint name="d478_x" class="slide_x"/>
      <joint name="d478_y" class="slide_y"/>
      <joint name="d478_yaw" class="yaw"/>
      <geom class="hull" material="d478"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d478"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d478"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d478"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d478"/>
      <site name="d478_thrust" class="thrust"/>
    </body>
    <body name="d479" pos="0 0 10" childclass="drone">
      <joint name="d479_x" class="slide_x"/>
      <joint name="d479_y" class="slide_y"/>
      <joint name="d479_yaw" class="yaw"/>
      <geom class="hull" material="d479"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d479"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d479"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d479"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d479"/>
      <site name="d479_thrust" class="thrust"/>
    </body>
    <body name="d480" pos="0 0 10" childclass="drone">
      <joint name="d480_x" class="slide_x"/>
      <joint name="d480_y" class="slide_y"/>
      <joint name="d480_yaw" class="yaw"/>
      <geom class="hull" material="d480"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d480"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d480"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d480"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d480"/>
      <site name="d480_thrust" class="thrust"/>
    </body>
    <body name="d481" pos="0 0 10" childclass="drone">
      <joint name="d481_x" class="slide_x"/>
      <joint name="d481_y" class="slide_y"/>
      <joint name="d481_yaw" class="yaw"/>
      <geom class="hull" material="d481"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d481"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d481"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d481"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d481"/>
      <site name="d481_thrust" class="thrust"/>
    </body>
    <body name="d482" pos="0 0 10" childclass="drone">
      <joint name="d482_x" class="slide_x"/>
      <joint name="d482_y" class="slide_y"/>
      <joint name="d482_yaw" class="yaw"/>
      <geom class="hull" material="d482"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d482"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d482"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d482"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d482"/>
      <site name="d482_thrust" class="thrust"/>
    </body>
    <body name="d483" pos="0 0 10" childclass="drone">
      <joint name="d483_x" class="slide_x"/>
      <joint name="d483_y" class="slide_y"/>
      <joint name="d483_yaw" class="yaw"/>
      <geom class="hull" material="d483"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d483"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d483"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d483"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d483"/>
      <site name="d483_thrust" class="thrust"/>
    </body>
    <body name="d484" pos="0 0 10" childclass="drone">
      <joint name="d484_x" class="slide_x"/>
      <joint name="d484_y" class="slide_y"/>
      <joint name="d484_yaw" class="yaw"/>
      <geom class="hull" material="d484"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d484"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d484"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d484"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d484"/>
      <site name="d484_thrust" class="thrust"/>
    </body>
    <body name="d485" pos="0 0 10" childclass="drone">
      <joint name="d485_x" class="slide_x"/>
      <joint name="d485_y" class="slide_y"/>
      <joint name="d485_yaw" class="yaw"/>
      <geom class="hull" material="d485"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d485"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d485"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d485"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d485"/>
      <site name="d485_thrust" class="thrust"/>
    </body>
    <body name="d486" pos="0 0 10" childclass="drone">
      <joint name="d486_x" class="slide_x"/>
      <joint name="d486_y" class="slide_y"/>
      <joint name="d486_yaw" class="yaw"/>
      <geom class="hull" material="d486"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d486"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d486"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d486"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d486"/>
      <site name="d486_thrust" class="thrust"/>
    </body>
    <body name="d487" pos="0 0 10" childclass="drone">
      <joint name="d487_x" class="slide_x"/>
      <joint name="d487_y" class="slide_y"/>
      <joint name="d487_yaw" class="yaw"/>
      <geom class="hull" material="d487"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d487"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d487"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d487"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d487"/>
      <site name="d487_thrust" class="thrust"/>
    </body>
    <body name="d488" pos="0 0 10" childclass="drone">
      <joint name="d488_x" class="slide_x"/>
      <joint name="d488_y" class="slide_y"/>
      <joint name="d488_yaw" class="yaw"/>
      <geom class="hull" material="d488"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d488"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d488"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d488"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d488"/>
      <site name="d488_thrust" class="thrust"/>
    </body>
    <body name="d489" pos="0 0 10" childclass="drone">
      <joint name="d489_x" class="slide_x"/>
      <joint name="d489_y" class="slide_y"/>
      <joint name="d489_yaw" class="yaw"/>
      <geom class="hull" material="d489"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d489"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d489"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d489"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d489"/>
      <site name="d489_thrust" class="thrust"/>
    </body>
    <body name="d490" pos="0 0 10" childclass="drone">
      <joint name="d490_x" class="slide_x"/>
      <joint name="d490_y" class="slide_y"/>
      <joint name="d490_yaw" class="yaw"/>
      <geom class="hull" material="d490"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d490"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d490"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d490"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d490"/>
      <site name="d490_thrust" class="thrust"/>
    </body>
    <body name="d491" pos="0 0 10" childclass="drone">
      <joint name="d491_x" class="slide_x"/>
      <joint name="d491_y" class="slide_y"/>
      <joint name="d491_yaw" class="yaw"/>
      <geom class="hull" material="d491"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d491"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d491"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d491"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d491"/>
      <site name="d491_thrust" class="thrust"/>
    </body>
    <body name="d492" pos="0 0 10" childclass="drone">
      <joint name="d492_x" class="slide_x"/>
      <joint name="d492_y" class="slide_y"/>
      <joint name="d492_yaw" class="yaw"/>
      <geom class="hull" material="d492"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d492"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d492"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d492"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d492"/>
      <site name="d492_thrust" class="thrust"/>
    </body>
    <body name="d493" pos="0 0 10" childclass="drone">
      <joint name="d493_x" class="slide_x"/>
      <joint name="d493_y" class="slide_y"/>
      <joint name="d493_yaw" class="yaw"/>
      <geom class="hull" material="d493"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d493"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d493"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d493"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d493"/>
      <site name="d493_thrust" class="thrust"/>
    </body>
    <body name="d494" pos="0 0 10" childclass="drone">
      <joint name="d494_x" class="slide_x"/>
      <joint name="d494_y" class="slide_y"/>
      <joint name="d494_yaw" class="yaw"/>
      <geom class="hull" material="d494"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d494"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d494"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d494"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d494"/>
      <site name="d494_thrust" class="thrust"/>
    </body>
    <body name="d495" pos="0 0 10" childclass="drone">
      <joint name="d495_x" class="slide_x"/>
      <joint name="d495_y" class="slide_y"/>
      <joint name="d495_yaw" class="yaw"/>
      <geom class="hull" material="d495"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d495"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d495"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d495"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d495"/>
      <site name="d495_thrust" class="thrust"/>
    </body>
    <body name="d496" pos="0 0 10" childclass="drone">
      <joint name="d496_x" class="slide_x"/>
      <joint name="d496_y" class="slide_y"/>
      <joint name="d496_yaw" class="yaw"/>
      <geom class="hull" material="d496"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d496"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d496"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d496"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d496"/>
      <site name="d496_thrust" class="thrust"/>
    </body>
    <body name="d497" pos="0 0 10" childclass="drone">
      <joint name="d497_x" class="slide_x"/>
      <joint name="d497_y" class="slide_y"/>
      <joint name="d497_yaw" class="yaw"/>
      <geom class="hull" material="d497"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d497"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d497"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d497"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d497"/>
      <site name="d497_thrust" class="thrust"/>
    </body>
    <body name="d498" pos="0 0 10" childclass="drone">
      <joint name="d498_x" class="slide_x"/>
      <joint name="d498_y" class="slide_y"/>
      <joint name="d498_yaw" class="yaw"/>
      <geom class="hull" material="d498"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d498"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d498"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d498"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d498"/>
      <site name="d498_thrust" class="thrust"/>
    </body>
    <body name="d499" pos="0 0 10" childclass="drone">
      <joint name="d499_x" class="slide_x"/>
      <joint name="d499_y" class="slide_y"/>
      <joint name="d499_yaw" class="yaw"/>
      <geom class="hull" material="d499"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d499"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d499"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d499"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d499"/>
      <site name="d499_thrust" class="thrust"/>
    </body>
    <body name="d500" pos="0 0 10" childclass="drone">
      <joint name="d500_x" class="slide_x"/>
      <joint name="d500_y" class="slide_y"/>
      <joint name="d500_yaw" class="yaw"/>
      <geom class="hull" material="d500"/>
      <geom class="nose"/>
      <geom class="arm" fromto="0 0 0 1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 1.2 0"/>
      <geom class="arm" fromto="0 0 0 -1.2 -1.2 0"/>
      <geom class="arm" fromto="0 0 0 1.2 -1.2 0"/>
      <geom class="rotor" pos="1.2 1.2 0.08" material="d500"/>
      <geom class="rotor" pos="-1.2 1.2 0.08" material="d500"/>
      <geom class="rotor" pos="-1.2 -1.2 0.08" material="d500"/>
      <geom class="rotor" pos="1.2 -1.2 0.08" material="d500"/>
      <site name="d500_thrust" class="thrust"/>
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
    <motor name="d21_torque" class="torque" joint="d21_yaw"/>
    <motor name="d22_torque" class="torque" joint="d22_yaw"/>
    <motor name="d23_torque" class="torque" joint="d23_yaw"/>
    <motor name="d24_torque" class="torque" joint="d24_yaw"/>
    <motor name="d25_torque" class="torque" joint="d25_yaw"/>
    <motor name="d26_torque" class="torque" joint="d26_yaw"/>
    <motor name="d27_torque" class="torque" joint="d27_yaw"/>
    <motor name="d28_torque" class="torque" joint="d28_yaw"/>
    <motor name="d29_torque" class="torque" joint="d29_yaw"/>
    <motor name="d30_torque" class="torque" joint="d30_yaw"/>
    <motor name="d31_torque" class="torque" joint="d31_yaw"/>
    <motor name="d32_torque" class="torque" joint="d32_yaw"/>
    <motor name="d33_torque" class="torque" joint="d33_yaw"/>
    <motor name="d34_torque" class="torque" joint="d34_yaw"/>
    <motor name="d35_torque" class="torque" joint="d35_yaw"/>
    <motor name="d36_torque" class="torque" joint="d36_yaw"/>
    <motor name="d37_torque" class="torque" joint="d37_yaw"/>
    <motor name="d38_torque" class="torque" joint="d38_yaw"/>
    <motor name="d39_torque" class="torque" joint="d39_yaw"/>
    <motor name="d40_torque" class="torque" joint="d40_yaw"/>
    <motor name="d41_torque" class="torque" joint="d41_yaw"/>
    <motor name="d42_torque" class="torque" joint="d42_yaw"/>
    <motor name="d43_torque" class="torque" joint="d43_yaw"/>
    <motor name="d44_torque" class="torque" joint="d44_yaw"/>
    <motor name="d45_torque" class="torque" joint="d45_yaw"/>
    <motor name="d46_torque" class="torque" joint="d46_yaw"/>
    <motor name="d47_torque" class="torque" joint="d47_yaw"/>
    <motor name="d48_torque" class="torque" joint="d48_yaw"/>
    <motor name="d49_torque" class="torque" joint="d49_yaw"/>
    <motor name="d50_torque" class="torque" joint="d50_yaw"/>
    <motor name="d51_torque" class="torque" joint="d51_yaw"/>
    <motor name="d52_torque" class="torque" joint="d52_yaw"/>
    <motor name="d53_torque" class="torque" joint="d53_yaw"/>
    <motor name="d54_torque" class="torque" joint="d54_yaw"/>
    <motor name="d55_torque" class="torque" joint="d55_yaw"/>
    <motor name="d56_torque" class="torque" joint="d56_yaw"/>
    <motor name="d57_torque" class="torque" joint="d57_yaw"/>
    <motor name="d58_torque" class="torque" joint="d58_yaw"/>
    <motor name="d59_torque" class="torque" joint="d59_yaw"/>
    <motor name="d60_torque" class="torque" joint="d60_yaw"/>
    <motor name="d61_torque" class="torque" joint="d61_yaw"/>
    <motor name="d62_torque" class="torque" joint="d62_yaw"/>
    <motor name="d63_torque" class="torque" joint="d63_yaw"/>
    <motor name="d64_torque" class="torque" joint="d64_yaw"/>
    <motor name="d65_torque" class="torque" joint="d65_yaw"/>
    <motor name="d66_torque" class="torque" joint="d66_yaw"/>
    <motor name="d67_torque" class="torque" joint="d67_yaw"/>
    <motor name="d68_torque" class="torque" joint="d68_yaw"/>
    <motor name="d69_torque" class="torque" joint="d69_yaw"/>
    <motor name="d70_torque" class="torque" joint="d70_yaw"/>
    <motor name="d71_torque" class="torque" joint="d71_yaw"/>
    <motor name="d72_torque" class="torque" joint="d72_yaw"/>
    <motor name="d73_torque" class="torque" joint="d73_yaw"/>
    <motor name="d74_torque" class="torque" joint="d74_yaw"/>
    <motor name="d75_torque" class="torque" joint="d75_yaw"/>
    <motor name="d76_torque" class="torque" joint="d76_yaw"/>
    <motor name="d77_torque" class="torque" joint="d77_yaw"/>
    <motor name="d78_torque" class="torque" joint="d78_yaw"/>
    <motor name="d79_torque" class="torque" joint="d79_yaw"/>
    <motor name="d80_torque" class="torque" joint="d80_yaw"/>
    <motor name="d81_torque" class="torque" joint="d81_yaw"/>
    <motor name="d82_torque" class="torque" joint="d82_yaw"/>
    <motor name="d83_torque" class="torque" joint="d83_yaw"/>
    <motor name="d84_torque" class="torque" joint="d84_yaw"/>
    <motor name="d85_torque" class="torque" joint="d85_yaw"/>
    <motor name="d86_torque" class="torque" joint="d86_yaw"/>
    <motor name="d87_torque" class="torque" joint="d87_yaw"/>
    <motor name="d88_torque" class="torque" joint="d88_yaw"/>
    <motor name="d89_torque" class="torque" joint="d89_yaw"/>
    <motor name="d90_torque" class="torque" joint="d90_yaw"/>
    <motor name="d91_torque" class="torque" joint="d91_yaw"/>
    <motor name="d92_torque" class="torque" joint="d92_yaw"/>
    <motor name="d93_torque" class="torque" joint="d93_yaw"/>
    <motor name="d94_torque" class="torque" joint="d94_yaw"/>
    <motor name="d95_torque" class="torque" joint="d95_yaw"/>
    <motor name="d96_torque" class="torque" joint="d96_yaw"/>
    <motor name="d97_torque" class="torque" joint="d97_yaw"/>
    <motor name="d98_torque" class="torque" joint="d98_yaw"/>
    <motor name="d99_torque" class="torque" joint="d99_yaw"/>
    <motor name="d100_torque" class="torque" joint="d100_yaw"/>
    <motor name="d101_torque" class="torque" joint="d101_yaw"/>
    <motor name="d102_torque" class="torque" joint="d102_yaw"/>
    <motor name="d103_torque" class="torque" joint="d103_yaw"/>
    <motor name="d104_torque" class="torque" joint="d104_yaw"/>
    <motor name="d105_torque" class="torque" joint="d105_yaw"/>
    <motor name="d106_torque" class="torque" joint="d106_yaw"/>
    <motor name="d107_torque" class="torque" joint="d107_yaw"/>
    <motor name="d108_torque" class="torque" joint="d108_yaw"/>
    <motor name="d109_torque" class="torque" joint="d109_yaw"/>
    <motor name="d110_torque" class="torque" joint="d110_yaw"/>
    <motor name="d111_torque" class="torque" joint="d111_yaw"/>
    <motor name="d112_torque" class="torque" joint="d112_yaw"/>
    <motor name="d113_torque" class="torque" joint="d113_yaw"/>
    <motor name="d114_torque" class="torque" joint="d114_yaw"/>
    <motor name="d115_torque" class="torque" joint="d115_yaw"/>
    <motor name="d116_torque" class="torque" joint="d116_yaw"/>
    <motor name="d117_torque" class="torque" joint="d117_yaw"/>
    <motor name="d118_torque" class="torque" joint="d118_yaw"/>
    <motor name="d119_torque" class="torque" joint="d119_yaw"/>
    <motor name="d120_torque" class="torque" joint="d120_yaw"/>
    <motor name="d121_torque" class="torque" joint="d121_yaw"/>
    <motor name="d122_torque" class="torque" joint="d122_yaw"/>
    <motor name="d123_torque" class="torque" joint="d123_yaw"/>
    <motor name="d124_torque" class="torque" joint="d124_yaw"/>
    <motor name="d125_torque" class="torque" joint="d125_yaw"/>
    <motor name="d126_torque" class="torque" joint="d126_yaw"/>
    <motor name="d127_torque" class="torque" joint="d127_yaw"/>
    <motor name="d128_torque" class="torque" joint="d128_yaw"/>
    <motor name="d129_torque" class="torque" joint="d129_yaw"/>
    <motor name="d130_torque" class="torque" joint="d130_yaw"/>
    <motor name="d131_torque" class="torque" joint="d131_yaw"/>
    <motor name="d132_torque" class="torque" joint="d132_yaw"/>
    <motor name="d133_torque" class="torque" joint="d133_yaw"/>
    <motor name="d134_torque" class="torque" joint="d134_yaw"/>
    <motor name="d135_torque" class="torque" joint="d135_yaw"/>
    <motor name="d136_torque" class="torque" joint="d136_yaw"/>
    <motor name="d137_torque" class="torque" joint="d137_yaw"/>
    <motor name="d138_torque" class="torque" joint="d138_yaw"/>
    <motor name="d139_torque" class="torque" joint="d139_yaw"/>
    <motor name="d140_torque" class="torque" joint="d140_yaw"/>
    <motor name="d141_torque" class="torque" joint="d141_yaw"/>
    <motor name="d142_torque" class="torque" joint="d142_yaw"/>
    <motor name="d143_torque" class="torque" joint="d143_yaw"/>
    <motor name="d144_torque" class="torque" joint="d144_yaw"/>
    <motor name="d145_torque" class="torque" joint="d145_yaw"/>
    <motor name="d146_torque" class="torque" joint="d146_yaw"/>
    <motor name="d147_torque" class="torque" joint="d147_yaw"/>
    <motor name="d148_torque" class="torque" joint="d148_yaw"/>
    <motor name="d149_torque" class="torque" joint="d149_yaw"/>
    <motor name="d150_torque" class="torque" joint="d150_yaw"/>
    <motor name="d151_torque" class="torque" joint="d151_yaw"/>
    <motor name="d152_torque" class="torque" joint="d152_yaw"/>
    <motor name="d153_torque" class="torque" joint="d153_yaw"/>
    <motor name="d154_torque" class="torque" joint="d154_yaw"/>
    <motor name="d155_torque" class="torque" joint="d155_yaw"/>
    <motor name="d156_torque" class="torque" joint="d156_yaw"/>
    <motor name="d157_torque" class="torque" joint="d157_yaw"/>
    <motor name="d158_torque" class="torque" joint="d158_yaw"/>
    <motor name="d159_torque" class="torque" joint="d159_yaw"/>
    <motor name="d160_torque" class="torque" joint="d160_yaw"/>
    <motor name="d161_torque" class="torque" joint="d161_yaw"/>
    <motor name="d162_torque" class="torque" joint="d162_yaw"/>
    <motor name="d163_torque" class="torque" joint="d163_yaw"/>
    <motor name="d164_torque" class="torque" joint="d164_yaw"/>
    <motor name="d165_torque" class="torque" joint="d165_yaw"/>
    <motor name="d166_torque" class="torque" joint="d166_yaw"/>
    <motor name="d167_torque" class="torque" joint="d167_yaw"/>
    <motor name="d168_torque" class="torque" joint="d168_yaw"/>
    <motor name="d169_torque" class="torque" joint="d169_yaw"/>
    <motor name="d170_torque" class="torque" joint="d170_yaw"/>
    <motor name="d171_torque" class="torque" joint="d171_yaw"/>
    <motor name="d172_torque" class="torque" joint="d172_yaw"/>
    <motor name="d173_torque" class="torque" joint="d173_yaw"/>
    <motor name="d174_torque" class="torque" joint="d174_yaw"/>
    <motor name="d175_torque" class="torque" joint="d175_yaw"/>
    <motor name="d176_torque" class="torque" joint="d176_yaw"/>
    <motor name="d177_torque" class="torque" joint="d177_yaw"/>
    <motor name="d178_torque" class="torque" joint="d178_yaw"/>
    <motor name="d179_torque" class="torque" joint="d179_yaw"/>
    <motor name="d180_torque" class="torque" joint="d180_yaw"/>
    <motor name="d181_torque" class="torque" joint="d181_yaw"/>
    <motor name="d182_torque" class="torque" joint="d182_yaw"/>
    <motor name="d183_torque" class="torque" joint="d183_yaw"/>
    <motor name="d184_torque" class="torque" joint="d184_yaw"/>
    <motor name="d185_torque" class="torque" joint="d185_yaw"/>
    <motor name="d186_torque" class="torque" joint="d186_yaw"/>
    <motor name="d187_torque" class="torque" joint="d187_yaw"/>
    <motor name="d188_torque" class="torque" joint="d188_yaw"/>
    <motor name="d189_torque" class="torque" joint="d189_yaw"/>
    <motor name="d190_torque" class="torque" joint="d190_yaw"/>
    <motor name="d191_torque" class="torque" joint="d191_yaw"/>
    <motor name="d192_torque" class="torque" joint="d192_yaw"/>
    <motor name="d193_torque" class="torque" joint="d193_yaw"/>
    <motor name="d194_torque" class="torque" joint="d194_yaw"/>
    <motor name="d195_torque" class="torque" joint="d195_yaw"/>
    <motor name="d196_torque" class="torque" joint="d196_yaw"/>
    <motor name="d197_torque" class="torque" joint="d197_yaw"/>
    <motor name="d198_torque" class="torque" joint="d198_yaw"/>
    <motor name="d199_torque" class="torque" joint="d199_yaw"/>
    <motor name="d200_torque" class="torque" joint="d200_yaw"/>
    <motor name="d201_torque" class="torque" joint="d201_yaw"/>
    <motor name="d202_torque" class="torque" joint="d202_yaw"/>
    <motor name="d203_torque" class="torque" joint="d203_yaw"/>
    <motor name="d204_torque" class="torque" joint="d204_yaw"/>
    <motor name="d205_torque" class="torque" joint="d205_yaw"/>
    <motor name="d206_torque" class="torque" joint="d206_yaw"/>
    <motor name="d207_torque" class="torque" joint="d207_yaw"/>
    <motor name="d208_torque" class="torque" joint="d208_yaw"/>
    <motor name="d209_torque" class="torque" joint="d209_yaw"/>
    <motor name="d210_torque" class="torque" joint="d210_yaw"/>
    <motor name="d211_torque" class="torque" joint="d211_yaw"/>
    <motor name="d212_torque" class="torque" joint="d212_yaw"/>
    <motor name="d213_torque" class="torque" joint="d213_yaw"/>
    <motor name="d214_torque" class="torque" joint="d214_yaw"/>
    <motor name="d215_torque" class="torque" joint="d215_yaw"/>
    <motor name="d216_torque" class="torque" joint="d216_yaw"/>
    <motor name="d217_torque" class="torque" joint="d217_yaw"/>
    <motor name="d218_torque" class="torque" joint="d218_yaw"/>
    <motor name="d219_torque" class="torque" joint="d219_yaw"/>
    <motor name="d220_torque" class="torque" joint="d220_yaw"/>
    <motor name="d221_torque" class="torque" joint="d221_yaw"/>
    <motor name="d222_torque" class="torque" joint="d222_yaw"/>
    <motor name="d223_torque" class="torque" joint="d223_yaw"/>
    <motor name="d224_torque" class="torque" joint="d224_yaw"/>
    <motor name="d225_torque" class="torque" joint="d225_yaw"/>
    <motor name="d226_torque" class="torque" joint="d226_yaw"/>
    <motor name="d227_torque" class="torque" joint="d227_yaw"/>
    <motor name="d228_torque" class="torque" joint="d228_yaw"/>
    <motor name="d229_torque" class="torque" joint="d229_yaw"/>
    <motor name="d230_torque" class="torque" joint="d230_yaw"/>
    <motor name="d231_torque" class="torque" joint="d231_yaw"/>
    <motor name="d232_torque" class="torque" joint="d232_yaw"/>
    <motor name="d233_torque" class="torque" joint="d233_yaw"/>
    <motor name="d234_torque" class="torque" joint="d234_yaw"/>
    <motor name="d235_torque" class="torque" joint="d235_yaw"/>
    <motor name="d236_torque" class="torque" joint="d236_yaw"/>
    <motor name="d237_torque" class="torque" joint="d237_yaw"/>
    <motor name="d238_torque" class="torque" joint="d238_yaw"/>
    <motor name="d239_torque" class="torque" joint="d239_yaw"/>
    <motor name="d240_torque" class="torque" joint="d240_yaw"/>
    <motor name="d241_torque" class="torque" joint="d241_yaw"/>
    <motor name="d242_torque" class="torque" joint="d242_yaw"/>
    <motor name="d243_torque" class="torque" joint="d243_yaw"/>
    <motor name="d244_torque" class="torque" joint="d244_yaw"/>
    <motor name="d245_torque" class="torque" joint="d245_yaw"/>
    <motor name="d246_torque" class="torque" joint="d246_yaw"/>
    <motor name="d247_torque" class="torque" joint="d247_yaw"/>
    <motor name="d248_torque" class="torque" joint="d248_yaw"/>
    <motor name="d249_torque" class="torque" joint="d249_yaw"/>
    <motor name="d250_torque" class="torque" joint="d250_yaw"/>
    <motor name="d251_torque" class="torque" joint="d251_yaw"/>
    <motor name="d252_torque" class="torque" joint="d252_yaw"/>
    <motor name="d253_torque" class="torque" joint="d253_yaw"/>
    <motor name="d254_torque" class="torque" joint="d254_yaw"/>
    <motor name="d255_torque" class="torque" joint="d255_yaw"/>
    <motor name="d256_torque" class="torque" joint="d256_yaw"/>
    <motor name="d257_torque" class="torque" joint="d257_yaw"/>
    <motor name="d258_torque" class="torque" joint="d258_yaw"/>
    <motor name="d259_torque" class="torque" joint="d259_yaw"/>
    <motor name="d260_torque" class="torque" joint="d260_yaw"/>
    <motor name="d261_torque" class="torque" joint="d261_yaw"/>
    <motor name="d262_torque" class="torque" joint="d262_yaw"/>
    <motor name="d263_torque" class="torque" joint="d263_yaw"/>
    <motor name="d264_torque" class="torque" joint="d264_yaw"/>
    <motor name="d265_torque" class="torque" joint="d265_yaw"/>
    <motor name="d266_torque" class="torque" joint="d266_yaw"/>
    <motor name="d267_torque" class="torque" joint="d267_yaw"/>
    <motor name="d268_torque" class="torque" joint="d268_yaw"/>
    <motor name="d269_torque" class="torque" joint="d269_yaw"/>
    <motor name="d270_torque" class="torque" joint="d270_yaw"/>
    <motor name="d271_torque" class="torque" joint="d271_yaw"/>
    <motor name="d272_torque" class="torque" joint="d272_yaw"/>
    <motor name="d273_torque" class="torque" joint="d273_yaw"/>
    <motor name="d274_torque" class="torque" joint="d274_yaw"/>
    <motor name="d275_torque" class="torque" joint="d275_yaw"/>
    <motor name="d276_torque" class="torque" joint="d276_yaw"/>
    <motor name="d277_torque" class="torque" joint="d277_yaw"/>
    <motor name="d278_torque" class="torque" joint="d278_yaw"/>
    <motor name="d279_torque" class="torque" joint="d279_yaw"/>
    <motor name="d280_torque" class="torque" joint="d280_yaw"/>
    <motor name="d281_torque" class="torque" joint="d281_yaw"/>
    <motor name="d282_torque" class="torque" joint="d282_yaw"/>
    <motor name="d283_torque" class="torque" joint="d283_yaw"/>
    <motor name="d284_torque" class="torque" joint="d284_yaw"/>
    <motor name="d285_torque" class="torque" joint="d285_yaw"/>
    <motor name="d286_torque" class="torque" joint="d286_yaw"/>
    <motor name="d287_torque" class="torque" joint="d287_yaw"/>
    <motor name="d288_torque" class="torque" joint="d288_yaw"/>
    <motor name="d289_torque" class="torque" joint="d289_yaw"/>
    <motor name="d290_torque" class="torque" joint="d290_yaw"/>
    <motor name="d291_torque" class="torque" joint="d291_yaw"/>
    <motor name="d292_torque" class="torque" joint="d292_yaw"/>
    <motor name="d293_torque" class="torque" joint="d293_yaw"/>
    <motor name="d294_torque" class="torque" joint="d294_yaw"/>
    <motor name="d295_torque" class="torque" joint="d295_yaw"/>
    <motor name="d296_torque" class="torque" joint="d296_yaw"/>
    <motor name="d297_torque" class="torque" joint="d297_yaw"/>
    <motor name="d298_torque" class="torque" joint="d298_yaw"/>
    <motor name="d299_torque" class="torque" joint="d299_yaw"/>
    <motor name="d300_torque" class="torque" joint="d300_yaw"/>
    <motor name="d301_torque" class="torque" joint="d301_yaw"/>
    <motor name="d302_torque" class="torque" joint="d302_yaw"/>
    <motor name="d303_torque" class="torque" joint="d303_yaw"/>
    <motor name="d304_torque" class="torque" joint="d304_yaw"/>
    <motor name="d305_torque" class="torque" joint="d305_yaw"/>
    <motor name="d306_torque" class="torque" joint="d306_yaw"/>
    <motor name="d307_torque" class="torque" joint="d307_yaw"/>
    <motor name="d308_torque" class="torque" joint="d308_yaw"/>
    <motor name="d309_torque" class="torque" joint="d309_yaw"/>
    <motor name="d310_torque" class="torque" joint="d310_yaw"/>
    <motor name="d311_torque" class="torque" joint="d311_yaw"/>
    <motor name="d312_torque" class="torque" joint="d312_yaw"/>
    <motor name="d313_torque" class="torque" joint="d313_yaw"/>
    <motor name="d314_torque" class="torque" joint="d314_yaw"/>
    <motor name="d315_torque" class="torque" joint="d315_yaw"/>
    <motor name="d316_torque" class="torque" joint="d316_yaw"/>
    <motor name="d317_torque" class="torque" joint="d317_yaw"/>
    <motor name="d318_torque" class="torque" joint="d318_yaw"/>
    <motor name="d319_torque" class="torque" joint="d319_yaw"/>
    <motor name="d320_torque" class="torque" joint="d320_yaw"/>
    <motor name="d321_torque" class="torque" joint="d321_yaw"/>
    <motor name="d322_torque" class="torque" joint="d322_yaw"/>
    <motor name="d323_torque" class="torque" joint="d323_yaw"/>
    <motor name="d324_torque" class="torque" joint="d324_yaw"/>
    <motor name="d325_torque" class="torque" joint="d325_yaw"/>
    <motor name="d326_torque" class="torque" joint="d326_yaw"/>
    <motor name="d327_torque" class="torque" joint="d327_yaw"/>
    <motor name="d328_torque" class="torque" joint="d328_yaw"/>
    <motor name="d329_torque" class="torque" joint="d329_yaw"/>
    <motor name="d330_torque" class="torque" joint="d330_yaw"/>
    <motor name="d331_torque" class="torque" joint="d331_yaw"/>
    <motor name="d332_torque" class="torque" joint="d332_yaw"/>
    <motor name="d333_torque" class="torque" joint="d333_yaw"/>
    <motor name="d334_torque" class="torque" joint="d334_yaw"/>
    <motor name="d335_torque" class="torque" joint="d335_yaw"/>
    <motor name="d336_torque" class="torque" joint="d336_yaw"/>
    <motor name="d337_torque" class="torque" joint="d337_yaw"/>
    <motor name="d338_torque" class="torque" joint="d338_yaw"/>
    <motor name="d339_torque" class="torque" joint="d339_yaw"/>
    <motor name="d340_torque" class="torque" joint="d340_yaw"/>
    <motor name="d341_torque" class="torque" joint="d341_yaw"/>
    <motor name="d342_torque" class="torque" joint="d342_yaw"/>
    <motor name="d343_torque" class="torque" joint="d343_yaw"/>
    <motor name="d344_torque" class="torque" joint="d344_yaw"/>
    <motor name="d345_torque" class="torque" joint="d345_yaw"/>
    <motor name="d346_torque" class="torque" joint="d346_yaw"/>
    <motor name="d347_torque" class="torque" joint="d347_yaw"/>
    <motor name="d348_torque" class="torque" joint="d348_yaw"/>
    <motor name="d349_torque" class="torque" joint="d349_yaw"/>
    <motor name="d350_torque" class="torque" joint="d350_yaw"/>
    <motor name="d351_torque" class="torque" joint="d351_yaw"/>
    <motor name="d352_torque" class="torque" joint="d352_yaw"/>
    <motor name="d353_torque" class="torque" joint="d353_yaw"/>
    <motor name="d354_torque" class="torque" joint="d354_yaw"/>
    <motor name="d355_torque" class="torque" joint="d355_yaw"/>
    <motor name="d356_torque" class="torque" joint="d356_yaw"/>
    <motor name="d357_torque" class="torque" joint="d357_yaw"/>
    <motor name="d358_torque" class="torque" joint="d358_yaw"/>
    <motor name="d359_torque" class="torque" joint="d359_yaw"/>
    <motor name="d360_torque" class="torque" joint="d360_yaw"/>
    <motor name="d361_torque" class="torque" joint="d361_yaw"/>
    <motor name="d362_torque" class="torque" joint="d362_yaw"/>
    <motor name="d363_torque" class="torque" joint="d363_yaw"/>
    <motor name="d364_torque" class="torque" joint="d364_yaw"/>
    <motor name="d365_torque" class="torque" joint="d365_yaw"/>
    <motor name="d366_torque" class="torque" joint="d366_yaw"/>
    <motor name="d367_torque" class="torque" joint="d367_yaw"/>
    <motor name="d368_torque" class="torque" joint="d368_yaw"/>
    <motor name="d369_torque" class="torque" joint="d369_yaw"/>
    <motor name="d370_torque" class="torque" joint="d370_yaw"/>
    <motor name="d371_torque" class="torque" joint="d371_yaw"/>
    <motor name="d372_torque" class="torque" joint="d372_yaw"/>
    <motor name="d373_torque" class="torque" joint="d373_yaw"/>
    <motor name="d374_torque" class="torque" joint="d374_yaw"/>
    <motor name="d375_torque" class="torque" joint="d375_yaw"/>
    <motor name="d376_torque" class="torque" joint="d376_yaw"/>
    <motor name="d377_torque" class="torque" joint="d377_yaw"/>
    <motor name="d378_torque" class="torque" joint="d378_yaw"/>
    <motor name="d379_torque" class="torque" joint="d379_yaw"/>
    <motor name="d380_torque" class="torque" joint="d380_yaw"/>
    <motor name="d381_torque" class="torque" joint="d381_yaw"/>
    <motor name="d382_torque" class="torque" joint="d382_yaw"/>
    <motor name="d383_torque" class="torque" joint="d383_yaw"/>
    <motor name="d384_torque" class="torque" joint="d384_yaw"/>
    <motor name="d385_torque" class="torque" joint="d385_yaw"/>
    <motor name="d386_torque" class="torque" joint="d386_yaw"/>
    <motor name="d387_torque" class="torque" joint="d387_yaw"/>
    <motor name="d388_torque" class="torque" joint="d388_yaw"/>
    <motor name="d389_torque" class="torque" joint="d389_yaw"/>
    <motor name="d390_torque" class="torque" joint="d390_yaw"/>
    <motor name="d391_torque" class="torque" joint="d391_yaw"/>
    <motor name="d392_torque" class="torque" joint="d392_yaw"/>
    <motor name="d393_torque" class="torque" joint="d393_yaw"/>
    <motor name="d394_torque" class="torque" joint="d394_yaw"/>
    <motor name="d395_torque" class="torque" joint="d395_yaw"/>
    <motor name="d396_torque" class="torque" joint="d396_yaw"/>
    <motor name="d397_torque" class="torque" joint="d397_yaw"/>
    <motor name="d398_torque" class="torque" joint="d398_yaw"/>
    <motor name="d399_torque" class="torque" joint="d399_yaw"/>
    <motor name="d400_torque" class="torque" joint="d400_yaw"/>
    <motor name="d401_torque" class="torque" joint="d401_yaw"/>
    <motor name="d402_torque" class="torque" joint="d402_yaw"/>
    <motor name="d403_torque" class="torque" joint="d403_yaw"/>
    <motor name="d404_torque" class="torque" joint="d404_yaw"/>
    <motor name="d405_torque" class="torque" joint="d405_yaw"/>
    <motor name="d406_torque" class="torque" joint="d406_yaw"/>
    <motor name="d407_torque" class="torque" joint="d407_yaw"/>
    <motor name="d408_torque" class="torque" joint="d408_yaw"/>
    <motor name="d409_torque" class="torque" joint="d409_yaw"/>
    <motor name="d410_torque" class="torque" joint="d410_yaw"/>
    <motor name="d411_torque" class="torque" joint="d411_yaw"/>
    <motor name="d412_torque" class="torque" joint="d412_yaw"/>
    <motor name="d413_torque" class="torque" joint="d413_yaw"/>
    <motor name="d414_torque" class="torque" joint="d414_yaw"/>
    <motor name="d415_torque" class="torque" joint="d415_yaw"/>
    <motor name="d416_torque" class="torque" joint="d416_yaw"/>
    <motor name="d417_torque" class="torque" joint="d417_yaw"/>
    <motor name="d418_torque" class="torque" joint="d418_yaw"/>
    <motor name="d419_torque" class="torque" joint="d419_yaw"/>
    <motor name="d420_torque" class="torque" joint="d420_yaw"/>
    <motor name="d421_torque" class="torque" joint="d421_yaw"/>
    <motor name="d422_torque" class="torque" joint="d422_yaw"/>
    <motor name="d423_torque" class="torque" joint="d423_yaw"/>
    <motor name="d424_torque" class="torque" joint="d424_yaw"/>
    <motor name="d425_torque" class="torque" joint="d425_yaw"/>
    <motor name="d426_torque" class="torque" joint="d426_yaw"/>
    <motor name="d427_torque" class="torque" joint="d427_yaw"/>
    <motor name="d428_torque" class="torque" joint="d428_yaw"/>
    <motor name="d429_torque" class="torque" joint="d429_yaw"/>
    <motor name="d430_torque" class="torque" joint="d430_yaw"/>
    <motor name="d431_torque" class="torque" joint="d431_yaw"/>
    <motor name="d432_torque" class="torque" joint="d432_yaw"/>
    <motor name="d433_torque" class="torque" joint="d433_yaw"/>
    <motor name="d434_torque" class="torque" joint="d434_yaw"/>
    <motor name="d435_torque" class="torque" joint="d435_yaw"/>
    <motor name="d436_torque" class="torque" joint="d436_yaw"/>
    <motor name="d437_torque" class="torque" joint="d437_yaw"/>
    <motor name="d438_torque" class="torque" joint="d438_yaw"/>
    <motor name="d439_torque" class="torque" joint="d439_yaw"/>
    <motor name="d440_torque" class="torque" joint="d440_yaw"/>
    <motor name="d441_torque" class="torque" joint="d441_yaw"/>
    <motor name="d442_torque" class="torque" joint="d442_yaw"/>
    <motor name="d443_torque" class="torque" joint="d443_yaw"/>
    <motor name="d444_torque" class="torque" joint="d444_yaw"/>
    <motor name="d445_torque" class="torque" joint="d445_yaw"/>
    <motor name="d446_torque" class="torque" joint="d446_yaw"/>
    <motor name="d447_torque" class="torque" joint="d447_yaw"/>
    <motor name="d448_torque" class="torque" joint="d448_yaw"/>
    <motor name="d449_torque" class="torque" joint="d449_yaw"/>
    <motor name="d450_torque" class="torque" joint="d450_yaw"/>
    <motor name="d451_torque" class="torque" joint="d451_yaw"/>
    <motor name="d452_torque" class="torque" joint="d452_yaw"/>
    <motor name="d453_torque" class="torque" joint="d453_yaw"/>
    <motor name="d454_torque" class="torque" joint="d454_yaw"/>
    <motor name="d455_torque" class="torque" joint="d455_yaw"/>
    <motor name="d456_torque" class="torque" joint="d456_yaw"/>
    <motor name="d457_torque" class="torque" joint="d457_yaw"/>
    <motor name="d458_torque" class="torque" joint="d458_yaw"/>
    <motor name="d459_torque" class="torque" joint="d459_yaw"/>
    <motor name="d460_torque" class="torque" joint="d460_yaw"/>
    <motor name="d461_torque" class="torque" joint="d461_yaw"/>
    <motor name="d462_torque" class="torque" joint="d462_yaw"/>
    <motor name="d463_torque" class="torque" joint="d463_yaw"/>
    <motor name="d464_torque" class="torque" joint="d464_yaw"/>
    <motor name="d465_torque" class="torque" joint="d465_yaw"/>
    <motor name="d466_torque" class="torque" joint="d466_yaw"/>
    <motor name="d467_torque" class="torque" joint="d467_yaw"/>
    <motor name="d468_torque" class="torque" joint="d468_yaw"/>
    <motor name="d469_torque" class="torque" joint="d469_yaw"/>
    <motor name="d470_torque" class="torque" joint="d470_yaw"/>
    <motor name="d471_torque" class="torque" joint="d471_yaw"/>
    <motor name="d472_torque" class="torque" joint="d472_yaw"/>
    <motor name="d473_torque" class="torque" joint="d473_yaw"/>
    <motor name="d474_torque" class="torque" joint="d474_yaw"/>
    <motor name="d475_torque" class="torque" joint="d475_yaw"/>
    <motor name="d476_torque" class="torque" joint="d476_yaw"/>
    <motor name="d477_torque" class="torque" joint="d477_yaw"/>
    <motor name="d478_torque" class="torque" joint="d478_yaw"/>
    <motor name="d479_torque" class="torque" joint="d479_yaw"/>
    <motor name="d480_torque" class="torque" joint="d480_yaw"/>
    <motor name="d481_torque" class="torque" joint="d481_yaw"/>
    <motor name="d482_torque" class="torque" joint="d482_yaw"/>
    <motor name="d483_torque" class="torque" joint="d483_yaw"/>
    <motor name="d484_torque" class="torque" joint="d484_yaw"/>
    <motor name="d485_torque" class="torque" joint="d485_yaw"/>
    <motor name="d486_torque" class="torque" joint="d486_yaw"/>
    <motor name="d487_torque" class="torque" joint="d487_yaw"/>
    <motor name="d488_torque" class="torque" joint="d488_yaw"/>
    <motor name="d489_torque" class="torque" joint="d489_yaw"/>
    <motor name="d490_torque" class="torque" joint="d490_yaw"/>
    <motor name="d491_torque" class="torque" joint="d491_yaw"/>
    <motor name="d492_torque" class="torque" joint="d492_yaw"/>
    <motor name="d493_torque" class="torque" joint="d493_yaw"/>
    <motor name="d494_torque" class="torque" joint="d494_yaw"/>
    <motor name="d495_torque" class="torque" joint="d495_yaw"/>
    <motor name="d496_torque" class="torque" joint="d496_yaw"/>
    <motor name="d497_torque" class="torque" joint="d497_yaw"/>
    <motor name="d498_torque" class="torque" joint="d498_yaw"/>
    <motor name="d499_torque" class="torque" joint="d499_yaw"/>
    <motor name="d500_torque" class="torque" joint="d500_yaw"/>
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
    <general name="d21_thrust_rate" class="thrust_rate" site="d21_thrust"/>
    <general name="d22_thrust_rate" class="thrust_rate" site="d22_thrust"/>
    <general name="d23_thrust_rate" class="thrust_rate" site="d23_thrust"/>
    <general name="d24_thrust_rate" class="thrust_rate" site="d24_thrust"/>
    <general name="d25_thrust_rate" class="thrust_rate" site="d25_thrust"/>
    <general name="d26_thrust_rate" class="thrust_rate" site="d26_thrust"/>
    <general name="d27_thrust_rate" class="thrust_rate" site="d27_thrust"/>
    <general name="d28_thrust_rate" class="thrust_rate" site="d28_thrust"/>
    <general name="d29_thrust_rate" class="thrust_rate" site="d29_thrust"/>
    <general name="d30_thrust_rate" class="thrust_rate" site="d30_thrust"/>
    <general name="d31_thrust_rate" class="thrust_rate" site="d31_thrust"/>
    <general name="d32_thrust_rate" class="thrust_rate" site="d32_thrust"/>
    <general name="d33_thrust_rate" class="thrust_rate" site="d33_thrust"/>
    <general name="d34_thrust_rate" class="thrust_rate" site="d34_thrust"/>
    <general name="d35_thrust_rate" class="thrust_rate" site="d35_thrust"/>
    <general name="d36_thrust_rate" class="thrust_rate" site="d36_thrust"/>
    <general name="d37_thrust_rate" class="thrust_rate" site="d37_thrust"/>
    <general name="d38_thrust_rate" class="thrust_rate" site="d38_thrust"/>
    <general name="d39_thrust_rate" class="thrust_rate" site="d39_thrust"/>
    <general name="d40_thrust_rate" class="thrust_rate" site="d40_thrust"/>
    <general name="d41_thrust_rate" class="thrust_rate" site="d41_thrust"/>
    <general name="d42_thrust_rate" class="thrust_rate" site="d42_thrust"/>
    <general name="d43_thrust_rate" class="thrust_rate" site="d43_thrust"/>
    <general name="d44_thrust_rate" class="thrust_rate" site="d44_thrust"/>
    <general name="d45_thrust_rate" class="thrust_rate" site="d45_thrust"/>
    <general name="d46_thrust_rate" class="thrust_rate" site="d46_thrust"/>
    <general name="d47_thrust_rate" class="thrust_rate" site="d47_thrust"/>
    <general name="d48_thrust_rate" class="thrust_rate" site="d48_thrust"/>
    <general name="d49_thrust_rate" class="thrust_rate" site="d49_thrust"/>
    <general name="d50_thrust_rate" class="thrust_rate" site="d50_thrust"/>
    <general name="d51_thrust_rate" class="thrust_rate" site="d51_thrust"/>
    <general name="d52_thrust_rate" class="thrust_rate" site="d52_thrust"/>
    <general name="d53_thrust_rate" class="thrust_rate" site="d53_thrust"/>
    <general name="d54_thrust_rate" class="thrust_rate" site="d54_thrust"/>
    <general name="d55_thrust_rate" class="thrust_rate" site="d55_thrust"/>
    <general name="d56_thrust_rate" class="thrust_rate" site="d56_thrust"/>
    <general name="d57_thrust_rate" class="thrust_rate" site="d57_thrust"/>
    <general name="d58_thrust_rate" class="thrust_rate" site="d58_thrust"/>
    <general name="d59_thrust_rate" class="thrust_rate" site="d59_thrust"/>
    <general name="d60_thrust_rate" class="thrust_rate" site="d60_thrust"/>
    <general name="d61_thrust_rate" class="thrust_rate" site="d61_thrust"/>
    <general name="d62_thrust_rate" class="thrust_rate" site="d62_thrust"/>
    <general name="d63_thrust_rate" class="thrust_rate" site="d63_thrust"/>
    <general name="d64_thrust_rate" class="thrust_rate" site="d64_thrust"/>
    <general name="d65_thrust_rate" class="thrust_rate" site="d65_thrust"/>
    <general name="d66_thrust_rate" class="thrust_rate" site="d66_thrust"/>
    <general name="d67_thrust_rate" class="thrust_rate" site="d67_thrust"/>
    <general name="d68_thrust_rate" class="thrust_rate" site="d68_thrust"/>
    <general name="d69_thrust_rate" class="thrust_rate" site="d69_thrust"/>
    <general name="d70_thrust_rate" class="thrust_rate" site="d70_thrust"/>
    <general name="d71_thrust_rate" class="thrust_rate" site="d71_thrust"/>
    <general name="d72_thrust_rate" class="thrust_rate" site="d72_thrust"/>
    <general name="d73_thrust_rate" class="thrust_rate" site="d73_thrust"/>
    <general name="d74_thrust_rate" class="thrust_rate" site="d74_thrust"/>
    <general name="d75_thrust_rate" class="thrust_rate" site="d75_thrust"/>
    <general name="d76_thrust_rate" class="thrust_rate" site="d76_thrust"/>
    <general name="d77_thrust_rate" class="thrust_rate" site="d77_thrust"/>
    <general name="d78_thrust_rate" class="thrust_rate" site="d78_thrust"/>
    <general name="d79_thrust_rate" class="thrust_rate" site="d79_thrust"/>
    <general name="d80_thrust_rate" class="thrust_rate" site="d80_thrust"/>
    <general name="d81_thrust_rate" class="thrust_rate" site="d81_thrust"/>
    <general name="d82_thrust_rate" class="thrust_rate" site="d82_thrust"/>
    <general name="d83_thrust_rate" class="thrust_rate" site="d83_thrust"/>
    <general name="d84_thrust_rate" class="thrust_rate" site="d84_thrust"/>
    <general name="d85_thrust_rate" class="thrust_rate" site="d85_thrust"/>
    <general name="d86_thrust_rate" class="thrust_rate" site="d86_thrust"/>
    <general name="d87_thrust_rate" class="thrust_rate" site="d87_thrust"/>
    <general name="d88_thrust_rate" class="thrust_rate" site="d88_thrust"/>
    <general name="d89_thrust_rate" class="thrust_rate" site="d89_thrust"/>
    <general name="d90_thrust_rate" class="thrust_rate" site="d90_thrust"/>
    <general name="d91_thrust_rate" class="thrust_rate" site="d91_thrust"/>
    <general name="d92_thrust_rate" class="thrust_rate" site="d92_thrust"/>
    <general name="d93_thrust_rate" class="thrust_rate" site="d93_thrust"/>
    <general name="d94_thrust_rate" class="thrust_rate" site="d94_thrust"/>
    <general name="d95_thrust_rate" class="thrust_rate" site="d95_thrust"/>
    <general name="d96_thrust_rate" class="thrust_rate" site="d96_thrust"/>
    <general name="d97_thrust_rate" class="thrust_rate" site="d97_thrust"/>
    <general name="d98_thrust_rate" class="thrust_rate" site="d98_thrust"/>
    <general name="d99_thrust_rate" class="thrust_rate" site="d99_thrust"/>
    <general name="d100_thrust_rate" class="thrust_rate" site="d100_thrust"/>
    <general name="d101_thrust_rate" class="thrust_rate" site="d101_thrust"/>
    <general name="d102_thrust_rate" class="thrust_rate" site="d102_thrust"/>
    <general name="d103_thrust_rate" class="thrust_rate" site="d103_thrust"/>
    <general name="d104_thrust_rate" class="thrust_rate" site="d104_thrust"/>
    <general name="d105_thrust_rate" class="thrust_rate" site="d105_thrust"/>
    <general name="d106_thrust_rate" class="thrust_rate" site="d106_thrust"/>
    <general name="d107_thrust_rate" class="thrust_rate" site="d107_thrust"/>
    <general name="d108_thrust_rate" class="thrust_rate" site="d108_thrust"/>
    <general name="d109_thrust_rate" class="thrust_rate" site="d109_thrust"/>
    <general name="d110_thrust_rate" class="thrust_rate" site="d110_thrust"/>
    <general name="d111_thrust_rate" class="thrust_rate" site="d111_thrust"/>
    <general name="d112_thrust_rate" class="thrust_rate" site="d112_thrust"/>
    <general name="d113_thrust_rate" class="thrust_rate" site="d113_thrust"/>
    <general name="d114_thrust_rate" class="thrust_rate" site="d114_thrust"/>
    <general name="d115_thrust_rate" class="thrust_rate" site="d115_thrust"/>
    <general name="d116_thrust_rate" class="thrust_rate" site="d116_thrust"/>
    <general name="d117_thrust_rate" class="thrust_rate" site="d117_thrust"/>
    <general name="d118_thrust_rate" class="thrust_rate" site="d118_thrust"/>
    <general name="d119_thrust_rate" class="thrust_rate" site="d119_thrust"/>
    <general name="d120_thrust_rate" class="thrust_rate" site="d120_thrust"/>
    <general name="d121_thrust_rate" class="thrust_rate" site="d121_thrust"/>
    <general name="d122_thrust_rate" class="thrust_rate" site="d122_thrust"/>
    <general name="d123_thrust_rate" class="thrust_rate" site="d123_thrust"/>
    <general name="d124_thrust_rate" class="thrust_rate" site="d124_thrust"/>
    <general name="d125_thrust_rate" class="thrust_rate" site="d125_thrust"/>
    <general name="d126_thrust_rate" class="thrust_rate" site="d126_thrust"/>
    <general name="d127_thrust_rate" class="thrust_rate" site="d127_thrust"/>
    <general name="d128_thrust_rate" class="thrust_rate" site="d128_thrust"/>
    <general name="d129_thrust_rate" class="thrust_rate" site="d129_thrust"/>
    <general name="d130_thrust_rate" class="thrust_rate" site="d130_thrust"/>
    <general name="d131_thrust_rate" class="thrust_rate" site="d131_thrust"/>
    <general name="d132_thrust_rate" class="thrust_rate" site="d132_thrust"/>
    <general name="d133_thrust_rate" class="thrust_rate" site="d133_thrust"/>
    <general name="d134_thrust_rate" class="thrust_rate" site="d134_thrust"/>
    <general name="d135_thrust_rate" class="thrust_rate" site="d135_thrust"/>
    <general name="d136_thrust_rate" class="thrust_rate" site="d136_thrust"/>
    <general name="d137_thrust_rate" class="thrust_rate" site="d137_thrust"/>
    <general name="d138_thrust_rate" class="thrust_rate" site="d138_thrust"/>
    <general name="d139_thrust_rate" class="thrust_rate" site="d139_thrust"/>
    <general name="d140_thrust_rate" class="thrust_rate" site="d140_thrust"/>
    <general name="d141_thrust_rate" class="thrust_rate" site="d141_thrust"/>
    <general name="d142_thrust_rate" class="thrust_rate" site="d142_thrust"/>
    <general name="d143_thrust_rate" class="thrust_rate" site="d143_thrust"/>
    <general name="d144_thrust_rate" class="thrust_rate" site="d144_thrust"/>
    <general name="d145_thrust_rate" class="thrust_rate" site="d145_thrust"/>
    <general name="d146_thrust_rate" class="thrust_rate" site="d146_thrust"/>
    <general name="d147_thrust_rate" class="thrust_rate" site="d147_thrust"/>
    <general name="d148_thrust_rate" class="thrust_rate" site="d148_thrust"/>
    <general name="d149_thrust_rate" class="thrust_rate" site="d149_thrust"/>
    <general name="d150_thrust_rate" class="thrust_rate" site="d150_thrust"/>
    <general name="d151_thrust_rate" class="thrust_rate" site="d151_thrust"/>
    <general name="d152_thrust_rate" class="thrust_rate" site="d152_thrust"/>
    <general name="d153_thrust_rate" class="thrust_rate" site="d153_thrust"/>
    <general name="d154_thrust_rate" class="thrust_rate" site="d154_thrust"/>
    <general name="d155_thrust_rate" class="thrust_rate" site="d155_thrust"/>
    <general name="d156_thrust_rate" class="thrust_rate" site="d156_thrust"/>
    <general name="d157_thrust_rate" class="thrust_rate" site="d157_thrust"/>
    <general name="d158_thrust_rate" class="thrust_rate" site="d158_thrust"/>
    <general name="d159_thrust_rate" class="thrust_rate" site="d159_thrust"/>
    <general name="d160_thrust_rate" class="thrust_rate" site="d160_thrust"/>
    <general name="d161_thrust_rate" class="thrust_rate" site="d161_thrust"/>
    <general name="d162_thrust_rate" class="thrust_rate" site="d162_thrust"/>
    <general name="d163_thrust_rate" class="thrust_rate" site="d163_thrust"/>
    <general name="d164_thrust_rate" class="thrust_rate" site="d164_thrust"/>
    <general name="d165_thrust_rate" class="thrust_rate" site="d165_thrust"/>
    <general name="d166_thrust_rate" class="thrust_rate" site="d166_thrust"/>
    <general name="d167_thrust_rate" class="thrust_rate" site="d167_thrust"/>
    <general name="d168_thrust_rate" class="thrust_rate" site="d168_thrust"/>
    <general name="d169_thrust_rate" class="thrust_rate" site="d169_thrust"/>
    <general name="d170_thrust_rate" class="thrust_rate" site="d170_thrust"/>
    <general name="d171_thrust_rate" class="thrust_rate" site="d171_thrust"/>
    <general name="d172_thrust_rate" class="thrust_rate" site="d172_thrust"/>
    <general name="d173_thrust_rate" class="thrust_rate" site="d173_thrust"/>
    <general name="d174_thrust_rate" class="thrust_rate" site="d174_thrust"/>
    <general name="d175_thrust_rate" class="thrust_rate" site="d175_thrust"/>
    <general name="d176_thrust_rate" class="thrust_rate" site="d176_thrust"/>
    <general name="d177_thrust_rate" class="thrust_rate" site="d177_thrust"/>
    <general name="d178_thrust_rate" class="thrust_rate" site="d178_thrust"/>
    <general name="d179_thrust_rate" class="thrust_rate" site="d179_thrust"/>
    <general name="d180_thrust_rate" class="thrust_rate" site="d180_thrust"/>
    <general name="d181_thrust_rate" class="thrust_rate" site="d181_thrust"/>
    <general name="d182_thrust_rate" class="thrust_rate" site="d182_thrust"/>
    <general name="d183_thrust_rate" class="thrust_rate" site="d183_thrust"/>
    <general name="d184_thrust_rate" class="thrust_rate" site="d184_thrust"/>
    <general name="d185_thrust_rate" class="thrust_rate" site="d185_thrust"/>
    <general name="d186_thrust_rate" class="thrust_rate" site="d186_thrust"/>
    <general name="d187_thrust_rate" class="thrust_rate" site="d187_thrust"/>
    <general name="d188_thrust_rate" class="thrust_rate" site="d188_thrust"/>
    <general name="d189_thrust_rate" class="thrust_rate" site="d189_thrust"/>
    <general name="d190_thrust_rate" class="thrust_rate" site="d190_thrust"/>
    <general name="d191_thrust_rate" class="thrust_rate" site="d191_thrust"/>
    <general name="d192_thrust_rate" class="thrust_rate" site="d192_thrust"/>
    <general name="d193_thrust_rate" class="thrust_rate" site="d193_thrust"/>
    <general name="d194_thrust_rate" class="thrust_rate" site="d194_thrust"/>
    <general name="d195_thrust_rate" class="thrust_rate" site="d195_thrust"/>
    <general name="d196_thrust_rate" class="thrust_rate" site="d196_thrust"/>
    <general name="d197_thrust_rate" class="thrust_rate" site="d197_thrust"/>
    <general name="d198_thrust_rate" class="thrust_rate" site="d198_thrust"/>
    <general name="d199_thrust_rate" class="thrust_rate" site="d199_thrust"/>
    <general name="d200_thrust_rate" class="thrust_rate" site="d200_thrust"/>
    <general name="d201_thrust_rate" class="thrust_rate" site="d201_thrust"/>
    <general name="d202_thrust_rate" class="thrust_rate" site="d202_thrust"/>
    <general name="d203_thrust_rate" class="thrust_rate" site="d203_thrust"/>
    <general name="d204_thrust_rate" class="thrust_rate" site="d204_thrust"/>
    <general name="d205_thrust_rate" class="thrust_rate" site="d205_thrust"/>
    <general name="d206_thrust_rate" class="thrust_rate" site="d206_thrust"/>
    <general name="d207_thrust_rate" class="thrust_rate" site="d207_thrust"/>
    <general name="d208_thrust_rate" class="thrust_rate" site="d208_thrust"/>
    <general name="d209_thrust_rate" class="thrust_rate" site="d209_thrust"/>
    <general name="d210_thrust_rate" class="thrust_rate" site="d210_thrust"/>
    <general name="d211_thrust_rate" class="thrust_rate" site="d211_thrust"/>
    <general name="d212_thrust_rate" class="thrust_rate" site="d212_thrust"/>
    <general name="d213_thrust_rate" class="thrust_rate" site="d213_thrust"/>
    <general name="d214_thrust_rate" class="thrust_rate" site="d214_thrust"/>
    <general name="d215_thrust_rate" class="thrust_rate" site="d215_thrust"/>
    <general name="d216_thrust_rate" class="thrust_rate" site="d216_thrust"/>
    <general name="d217_thrust_rate" class="thrust_rate" site="d217_thrust"/>
    <general name="d218_thrust_rate" class="thrust_rate" site="d218_thrust"/>
    <general name="d219_thrust_rate" class="thrust_rate" site="d219_thrust"/>
    <general name="d220_thrust_rate" class="thrust_rate" site="d220_thrust"/>
    <general name="d221_thrust_rate" class="thrust_rate" site="d221_thrust"/>
    <general name="d222_thrust_rate" class="thrust_rate" site="d222_thrust"/>
    <general name="d223_thrust_rate" class="thrust_rate" site="d223_thrust"/>
    <general name="d224_thrust_rate" class="thrust_rate" site="d224_thrust"/>
    <general name="d225_thrust_rate" class="thrust_rate" site="d225_thrust"/>
    <general name="d226_thrust_rate" class="thrust_rate" site="d226_thrust"/>
    <general name="d227_thrust_rate" class="thrust_rate" site="d227_thrust"/>
    <general name="d228_thrust_rate" class="thrust_rate" site="d228_thrust"/>
    <general name="d229_thrust_rate" class="thrust_rate" site="d229_thrust"/>
    <general name="d230_thrust_rate" class="thrust_rate" site="d230_thrust"/>
    <general name="d231_thrust_rate" class="thrust_rate" site="d231_thrust"/>
    <general name="d232_thrust_rate" class="thrust_rate" site="d232_thrust"/>
    <general name="d233_thrust_rate" class="thrust_rate" site="d233_thrust"/>
    <general name="d234_thrust_rate" class="thrust_rate" site="d234_thrust"/>
    <general name="d235_thrust_rate" class="thrust_rate" site="d235_thrust"/>
    <general name="d236_thrust_rate" class="thrust_rate" site="d236_thrust"/>
    <general name="d237_thrust_rate" class="thrust_rate" site="d237_thrust"/>
    <general name="d238_thrust_rate" class="thrust_rate" site="d238_thrust"/>
    <general name="d239_thrust_rate" class="thrust_rate" site="d239_thrust"/>
    <general name="d240_thrust_rate" class="thrust_rate" site="d240_thrust"/>
    <general name="d241_thrust_rate" class="thrust_rate" site="d241_thrust"/>
    <general name="d242_thrust_rate" class="thrust_rate" site="d242_thrust"/>
    <general name="d243_thrust_rate" class="thrust_rate" site="d243_thrust"/>
    <general name="d244_thrust_rate" class="thrust_rate" site="d244_thrust"/>
    <general name="d245_thrust_rate" class="thrust_rate" site="d245_thrust"/>
    <general name="d246_thrust_rate" class="thrust_rate" site="d246_thrust"/>
    <general name="d247_thrust_rate" class="thrust_rate" site="d247_thrust"/>
    <general name="d248_thrust_rate" class="thrust_rate" site="d248_thrust"/>
    <general name="d249_thrust_rate" class="thrust_rate" site="d249_thrust"/>
    <general name="d250_thrust_rate" class="thrust_rate" site="d250_thrust"/>
    <general name="d251_thrust_rate" class="thrust_rate" site="d251_thrust"/>
    <general name="d252_thrust_rate" class="thrust_rate" site="d252_thrust"/>
    <general name="d253_thrust_rate" class="thrust_rate" site="d253_thrust"/>
    <general name="d254_thrust_rate" class="thrust_rate" site="d254_thrust"/>
    <general name="d255_thrust_rate" class="thrust_rate" site="d255_thrust"/>
    <general name="d256_thrust_rate" class="thrust_rate" site="d256_thrust"/>
    <general name="d257_thrust_rate" class="thrust_rate" site="d257_thrust"/>
    <general name="d258_thrust_rate" class="thrust_rate" site="d258_thrust"/>
    <general name="d259_thrust_rate" class="thrust_rate" site="d259_thrust"/>
    <general name="d260_thrust_rate" class="thrust_rate" site="d260_thrust"/>
    <general name="d261_thrust_rate" class="thrust_rate" site="d261_thrust"/>
    <general name="d262_thrust_rate" class="thrust_rate" site="d262_thrust"/>
    <general name="d263_thrust_rate" class="thrust_rate" site="d263_thrust"/>
    <general name="d264_thrust_rate" class="thrust_rate" site="d264_thrust"/>
    <general name="d265_thrust_rate" class="thrust_rate" site="d265_thrust"/>
    <general name="d266_thrust_rate" class="thrust_rate" site="d266_thrust"/>
    <general name="d267_thrust_rate" class="thrust_rate" site="d267_thrust"/>
    <general name="d268_thrust_rate" class="thrust_rate" site="d268_thrust"/>
    <general name="d269_thrust_rate" class="thrust_rate" site="d269_thrust"/>
    <general name="d270_thrust_rate" class="thrust_rate" site="d270_thrust"/>
    <general name="d271_thrust_rate" class="thrust_rate" site="d271_thrust"/>
    <general name="d272_thrust_rate" class="thrust_rate" site="d272_thrust"/>
    <general name="d273_thrust_rate" class="thrust_rate" site="d273_thrust"/>
    <general name="d274_thrust_rate" class="thrust_rate" site="d274_thrust"/>
    <general name="d275_thrust_rate" class="thrust_rate" site="d275_thrust"/>
    <general name="d276_thrust_rate" class="thrust_rate" site="d276_thrust"/>
    <general name="d277_thrust_rate" class="thrust_rate" site="d277_thrust"/>
    <general name="d278_thrust_rate" class="thrust_rate" site="d278_thrust"/>
    <general name="d279_thrust_rate" class="thrust_rate" site="d279_thrust"/>
    <general name="d280_thrust_rate" class="thrust_rate" site="d280_thrust"/>
    <general name="d281_thrust_rate" class="thrust_rate" site="d281_thrust"/>
    <general name="d282_thrust_rate" class="thrust_rate" site="d282_thrust"/>
    <general name="d283_thrust_rate" class="thrust_rate" site="d283_thrust"/>
    <general name="d284_thrust_rate" class="thrust_rate" site="d284_thrust"/>
    <general name="d285_thrust_rate" class="thrust_rate" site="d285_thrust"/>
    <general name="d286_thrust_rate" class="thrust_rate" site="d286_thrust"/>
    <general name="d287_thrust_rate" class="thrust_rate" site="d287_thrust"/>
    <general name="d288_thrust_rate" class="thrust_rate" site="d288_thrust"/>
    <general name="d289_thrust_rate" class="thrust_rate" site="d289_thrust"/>
    <general name="d290_thrust_rate" class="thrust_rate" site="d290_thrust"/>
    <general name="d291_thrust_rate" class="thrust_rate" site="d291_thrust"/>
    <general name="d292_thrust_rate" class="thrust_rate" site="d292_thrust"/>
    <general name="d293_thrust_rate" class="thrust_rate" site="d293_thrust"/>
    <general name="d294_thrust_rate" class="thrust_rate" site="d294_thrust"/>
    <general name="d295_thrust_rate" class="thrust_rate" site="d295_thrust"/>
    <general name="d296_thrust_rate" class="thrust_rate" site="d296_thrust"/>
    <general name="d297_thrust_rate" class="thrust_rate" site="d297_thrust"/>
    <general name="d298_thrust_rate" class="thrust_rate" site="d298_thrust"/>
    <general name="d299_thrust_rate" class="thrust_rate" site="d299_thrust"/>
    <general name="d300_thrust_rate" class="thrust_rate" site="d300_thrust"/>
    <general name="d301_thrust_rate" class="thrust_rate" site="d301_thrust"/>
    <general name="d302_thrust_rate" class="thrust_rate" site="d302_thrust"/>
    <general name="d303_thrust_rate" class="thrust_rate" site="d303_thrust"/>
    <general name="d304_thrust_rate" class="thrust_rate" site="d304_thrust"/>
    <general name="d305_thrust_rate" class="thrust_rate" site="d305_thrust"/>
    <general name="d306_thrust_rate" class="thrust_rate" site="d306_thrust"/>
    <general name="d307_thrust_rate" class="thrust_rate" site="d307_thrust"/>
    <general name="d308_thrust_rate" class="thrust_rate" site="d308_thrust"/>
    <general name="d309_thrust_rate" class="thrust_rate" site="d309_thrust"/>
    <general name="d310_thrust_rate" class="thrust_rate" site="d310_thrust"/>
    <general name="d311_thrust_rate" class="thrust_rate" site="d311_thrust"/>
    <general name="d312_thrust_rate" class="thrust_rate" site="d312_thrust"/>
    <general name="d313_thrust_rate" class="thrust_rate" site="d313_thrust"/>
    <general name="d314_thrust_rate" class="thrust_rate" site="d314_thrust"/>
    <general name="d315_thrust_rate" class="thrust_rate" site="d315_thrust"/>
    <general name="d316_thrust_rate" class="thrust_rate" site="d316_thrust"/>
    <general name="d317_thrust_rate" class="thrust_rate" site="d317_thrust"/>
    <general name="d318_thrust_rate" class="thrust_rate" site="d318_thrust"/>
    <general name="d319_thrust_rate" class="thrust_rate" site="d319_thrust"/>
    <general name="d320_thrust_rate" class="thrust_rate" site="d320_thrust"/>
    <general name="d321_thrust_rate" class="thrust_rate" site="d321_thrust"/>
    <general name="d322_thrust_rate" class="thrust_rate" site="d322_thrust"/>
    <general name="d323_thrust_rate" class="thrust_rate" site="d323_thrust"/>
    <general name="d324_thrust_rate" class="thrust_rate" site="d324_thrust"/>
    <general name="d325_thrust_rate" class="thrust_rate" site="d325_thrust"/>
    <general name="d326_thrust_rate" class="thrust_rate" site="d326_thrust"/>
    <general name="d327_thrust_rate" class="thrust_rate" site="d327_thrust"/>
    <general name="d328_thrust_rate" class="thrust_rate" site="d328_thrust"/>
    <general name="d329_thrust_rate" class="thrust_rate" site="d329_thrust"/>
    <general name="d330_thrust_rate" class="thrust_rate" site="d330_thrust"/>
    <general name="d331_thrust_rate" class="thrust_rate" site="d331_thrust"/>
    <general name="d332_thrust_rate" class="thrust_rate" site="d332_thrust"/>
    <general name="d333_thrust_rate" class="thrust_rate" site="d333_thrust"/>
    <general name="d334_thrust_rate" class="thrust_rate" site="d334_thrust"/>
    <general name="d335_thrust_rate" class="thrust_rate" site="d335_thrust"/>
    <general name="d336_thrust_rate" class="thrust_rate" site="d336_thrust"/>
    <general name="d337_thrust_rate" class="thrust_rate" site="d337_thrust"/>
    <general name="d338_thrust_rate" class="thrust_rate" site="d338_thrust"/>
    <general name="d339_thrust_rate" class="thrust_rate" site="d339_thrust"/>
    <general name="d340_thrust_rate" class="thrust_rate" site="d340_thrust"/>
    <general name="d341_thrust_rate" class="thrust_rate" site="d341_thrust"/>
    <general name="d342_thrust_rate" class="thrust_rate" site="d342_thrust"/>
    <general name="d343_thrust_rate" class="thrust_rate" site="d343_thrust"/>
    <general name="d344_thrust_rate" class="thrust_rate" site="d344_thrust"/>
    <general name="d345_thrust_rate" class="thrust_rate" site="d345_thrust"/>
    <general name="d346_thrust_rate" class="thrust_rate" site="d346_thrust"/>
    <general name="d347_thrust_rate" class="thrust_rate" site="d347_thrust"/>
    <general name="d348_thrust_rate" class="thrust_rate" site="d348_thrust"/>
    <general name="d349_thrust_rate" class="thrust_rate" site="d349_thrust"/>
    <general name="d350_thrust_rate" class="thrust_rate" site="d350_thrust"/>
    <general name="d351_thrust_rate" class="thrust_rate" site="d351_thrust"/>
    <general name="d352_thrust_rate" class="thrust_rate" site="d352_thrust"/>
    <general name="d353_thrust_rate" class="thrust_rate" site="d353_thrust"/>
    <general name="d354_thrust_rate" class="thrust_rate" site="d354_thrust"/>
    <general name="d355_thrust_rate" class="thrust_rate" site="d355_thrust"/>
    <general name="d356_thrust_rate" class="thrust_rate" site="d356_thrust"/>
    <general name="d357_thrust_rate" class="thrust_rate" site="d357_thrust"/>
    <general name="d358_thrust_rate" class="thrust_rate" site="d358_thrust"/>
    <general name="d359_thrust_rate" class="thrust_rate" site="d359_thrust"/>
    <general name="d360_thrust_rate" class="thrust_rate" site="d360_thrust"/>
    <general name="d361_thrust_rate" class="thrust_rate" site="d361_thrust"/>
    <general name="d362_thrust_rate" class="thrust_rate" site="d362_thrust"/>
    <general name="d363_thrust_rate" class="thrust_rate" site="d363_thrust"/>
    <general name="d364_thrust_rate" class="thrust_rate" site="d364_thrust"/>
    <general name="d365_thrust_rate" class="thrust_rate" site="d365_thrust"/>
    <general name="d366_thrust_rate" class="thrust_rate" site="d366_thrust"/>
    <general name="d367_thrust_rate" class="thrust_rate" site="d367_thrust"/>
    <general name="d368_thrust_rate" class="thrust_rate" site="d368_thrust"/>
    <general name="d369_thrust_rate" class="thrust_rate" site="d369_thrust"/>
    <general name="d370_thrust_rate" class="thrust_rate" site="d370_thrust"/>
    <general name="d371_thrust_rate" class="thrust_rate" site="d371_thrust"/>
    <general name="d372_thrust_rate" class="thrust_rate" site="d372_thrust"/>
    <general name="d373_thrust_rate" class="thrust_rate" site="d373_thrust"/>
    <general name="d374_thrust_rate" class="thrust_rate" site="d374_thrust"/>
    <general name="d375_thrust_rate" class="thrust_rate" site="d375_thrust"/>
    <general name="d376_thrust_rate" class="thrust_rate" site="d376_thrust"/>
    <general name="d377_thrust_rate" class="thrust_rate" site="d377_thrust"/>
    <general name="d378_thrust_rate" class="thrust_rate" site="d378_thrust"/>
    <general name="d379_thrust_rate" class="thrust_rate" site="d379_thrust"/>
    <general name="d380_thrust_rate" class="thrust_rate" site="d380_thrust"/>
    <general name="d381_thrust_rate" class="thrust_rate" site="d381_thrust"/>
    <general name="d382_thrust_rate" class="thrust_rate" site="d382_thrust"/>
    <general name="d383_thrust_rate" class="thrust_rate" site="d383_thrust"/>
    <general name="d384_thrust_rate" class="thrust_rate" site="d384_thrust"/>
    <general name="d385_thrust_rate" class="thrust_rate" site="d385_thrust"/>
    <general name="d386_thrust_rate" class="thrust_rate" site="d386_thrust"/>
    <general name="d387_thrust_rate" class="thrust_rate" site="d387_thrust"/>
    <general name="d388_thrust_rate" class="thrust_rate" site="d388_thrust"/>
    <general name="d389_thrust_rate" class="thrust_rate" site="d389_thrust"/>
    <general name="d390_thrust_rate" class="thrust_rate" site="d390_thrust"/>
    <general name="d391_thrust_rate" class="thrust_rate" site="d391_thrust"/>
    <general name="d392_thrust_rate" class="thrust_rate" site="d392_thrust"/>
    <general name="d393_thrust_rate" class="thrust_rate" site="d393_thrust"/>
    <general name="d394_thrust_rate" class="thrust_rate" site="d394_thrust"/>
    <general name="d395_thrust_rate" class="thrust_rate" site="d395_thrust"/>
    <general name="d396_thrust_rate" class="thrust_rate" site="d396_thrust"/>
    <general name="d397_thrust_rate" class="thrust_rate" site="d397_thrust"/>
    <general name="d398_thrust_rate" class="thrust_rate" site="d398_thrust"/>
    <general name="d399_thrust_rate" class="thrust_rate" site="d399_thrust"/>
    <general name="d400_thrust_rate" class="thrust_rate" site="d400_thrust"/>
    <general name="d401_thrust_rate" class="thrust_rate" site="d401_thrust"/>
    <general name="d402_thrust_rate" class="thrust_rate" site="d402_thrust"/>
    <general name="d403_thrust_rate" class="thrust_rate" site="d403_thrust"/>
    <general name="d404_thrust_rate" class="thrust_rate" site="d404_thrust"/>
    <general name="d405_thrust_rate" class="thrust_rate" site="d405_thrust"/>
    <general name="d406_thrust_rate" class="thrust_rate" site="d406_thrust"/>
    <general name="d407_thrust_rate" class="thrust_rate" site="d407_thrust"/>
    <general name="d408_thrust_rate" class="thrust_rate" site="d408_thrust"/>
    <general name="d409_thrust_rate" class="thrust_rate" site="d409_thrust"/>
    <general name="d410_thrust_rate" class="thrust_rate" site="d410_thrust"/>
    <general name="d411_thrust_rate" class="thrust_rate" site="d411_thrust"/>
    <general name="d412_thrust_rate" class="thrust_rate" site="d412_thrust"/>
    <general name="d413_thrust_rate" class="thrust_rate" site="d413_thrust"/>
    <general name="d414_thrust_rate" class="thrust_rate" site="d414_thrust"/>
    <general name="d415_thrust_rate" class="thrust_rate" site="d415_thrust"/>
    <general name="d416_thrust_rate" class="thrust_rate" site="d416_thrust"/>
    <general name="d417_thrust_rate" class="thrust_rate" site="d417_thrust"/>
    <general name="d418_thrust_rate" class="thrust_rate" site="d418_thrust"/>
    <general name="d419_thrust_rate" class="thrust_rate" site="d419_thrust"/>
    <general name="d420_thrust_rate" class="thrust_rate" site="d420_thrust"/>
    <general name="d421_thrust_rate" class="thrust_rate" site="d421_thrust"/>
    <general name="d422_thrust_rate" class="thrust_rate" site="d422_thrust"/>
    <general name="d423_thrust_rate" class="thrust_rate" site="d423_thrust"/>
    <general name="d424_thrust_rate" class="thrust_rate" site="d424_thrust"/>
    <general name="d425_thrust_rate" class="thrust_rate" site="d425_thrust"/>
    <general name="d426_thrust_rate" class="thrust_rate" site="d426_thrust"/>
    <general name="d427_thrust_rate" class="thrust_rate" site="d427_thrust"/>
    <general name="d428_thrust_rate" class="thrust_rate" site="d428_thrust"/>
    <general name="d429_thrust_rate" class="thrust_rate" site="d429_thrust"/>
    <general name="d430_thrust_rate" class="thrust_rate" site="d430_thrust"/>
    <general name="d431_thrust_rate" class="thrust_rate" site="d431_thrust"/>
    <general name="d432_thrust_rate" class="thrust_rate" site="d432_thrust"/>
    <general name="d433_thrust_rate" class="thrust_rate" site="d433_thrust"/>
    <general name="d434_thrust_rate" class="thrust_rate" site="d434_thrust"/>
    <general name="d435_thrust_rate" class="thrust_rate" site="d435_thrust"/>
    <general name="d436_thrust_rate" class="thrust_rate" site="d436_thrust"/>
    <general name="d437_thrust_rate" class="thrust_rate" site="d437_thrust"/>
    <general name="d438_thrust_rate" class="thrust_rate" site="d438_thrust"/>
    <general name="d439_thrust_rate" class="thrust_rate" site="d439_thrust"/>
    <general name="d440_thrust_rate" class="thrust_rate" site="d440_thrust"/>
    <general name="d441_thrust_rate" class="thrust_rate" site="d441_thrust"/>
    <general name="d442_thrust_rate" class="thrust_rate" site="d442_thrust"/>
    <general name="d443_thrust_rate" class="thrust_rate" site="d443_thrust"/>
    <general name="d444_thrust_rate" class="thrust_rate" site="d444_thrust"/>
    <general name="d445_thrust_rate" class="thrust_rate" site="d445_thrust"/>
    <general name="d446_thrust_rate" class="thrust_rate" site="d446_thrust"/>
    <general name="d447_thrust_rate" class="thrust_rate" site="d447_thrust"/>
    <general name="d448_thrust_rate" class="thrust_rate" site="d448_thrust"/>
    <general name="d449_thrust_rate" class="thrust_rate" site="d449_thrust"/>
    <general name="d450_thrust_rate" class="thrust_rate" site="d450_thrust"/>
    <general name="d451_thrust_rate" class="thrust_rate" site="d451_thrust"/>
    <general name="d452_thrust_rate" class="thrust_rate" site="d452_thrust"/>
    <general name="d453_thrust_rate" class="thrust_rate" site="d453_thrust"/>
    <general name="d454_thrust_rate" class="thrust_rate" site="d454_thrust"/>
    <general name="d455_thrust_rate" class="thrust_rate" site="d455_thrust"/>
    <general name="d456_thrust_rate" class="thrust_rate" site="d456_thrust"/>
    <general name="d457_thrust_rate" class="thrust_rate" site="d457_thrust"/>
    <general name="d458_thrust_rate" class="thrust_rate" site="d458_thrust"/>
    <general name="d459_thrust_rate" class="thrust_rate" site="d459_thrust"/>
    <general name="d460_thrust_rate" class="thrust_rate" site="d460_thrust"/>
    <general name="d461_thrust_rate" class="thrust_rate" site="d461_thrust"/>
    <general name="d462_thrust_rate" class="thrust_rate" site="d462_thrust"/>
    <general name="d463_thrust_rate" class="thrust_rate" site="d463_thrust"/>
    <general name="d464_thrust_rate" class="thrust_rate" site="d464_thrust"/>
    <general name="d465_thrust_rate" class="thrust_rate" site="d465_thrust"/>
    <general name="d466_thrust_rate" class="thrust_rate" site="d466_thrust"/>
    <general name="d467_thrust_rate" class="thrust_rate" site="d467_thrust"/>
    <general name="d468_thrust_rate" class="thrust_rate" site="d468_thrust"/>
    <general name="d469_thrust_rate" class="thrust_rate" site="d469_thrust"/>
    <general name="d470_thrust_rate" class="thrust_rate" site="d470_thrust"/>
    <general name="d471_thrust_rate" class="thrust_rate" site="d471_thrust"/>
    <general name="d472_thrust_rate" class="thrust_rate" site="d472_thrust"/>
    <general name="d473_thrust_rate" class="thrust_rate" site="d473_thrust"/>
    <general name="d474_thrust_rate" class="thrust_rate" site="d474_thrust"/>
    <general name="d475_thrust_rate" class="thrust_rate" site="d475_thrust"/>
    <general name="d476_thrust_rate" class="thrust_rate" site="d476_thrust"/>
    <general name="d477_thrust_rate" class="thrust_rate" site="d477_thrust"/>
    <general name="d478_thrust_rate" class="thrust_rate" site="d478_thrust"/>
    <general name="d479_thrust_rate" class="thrust_rate" site="d479_thrust"/>
    <general name="d480_thrust_rate" class="thrust_rate" site="d480_thrust"/>
    <general name="d481_thrust_rate" class="thrust_rate" site="d481_thrust"/>
    <general name="d482_thrust_rate" class="thrust_rate" site="d482_thrust"/>
    <general name="d483_thrust_rate" class="thrust_rate" site="d483_thrust"/>
    <general name="d484_thrust_rate" class="thrust_rate" site="d484_thrust"/>
    <general name="d485_thrust_rate" class="thrust_rate" site="d485_thrust"/>
    <general name="d486_thrust_rate" class="thrust_rate" site="d486_thrust"/>
    <general name="d487_thrust_rate" class="thrust_rate" site="d487_thrust"/>
    <general name="d488_thrust_rate" class="thrust_rate" site="d488_thrust"/>
    <general name="d489_thrust_rate" class="thrust_rate" site="d489_thrust"/>
    <general name="d490_thrust_rate" class="thrust_rate" site="d490_thrust"/>
    <general name="d491_thrust_rate" class="thrust_rate" site="d491_thrust"/>
    <general name="d492_thrust_rate" class="thrust_rate" site="d492_thrust"/>
    <general name="d493_thrust_rate" class="thrust_rate" site="d493_thrust"/>
    <general name="d494_thrust_rate" class="thrust_rate" site="d494_thrust"/>
    <general name="d495_thrust_rate" class="thrust_rate" site="d495_thrust"/>
    <general name="d496_thrust_rate" class="thrust_rate" site="d496_thrust"/>
    <general name="d497_thrust_rate" class="thrust_rate" site="d497_thrust"/>
    <general name="d498_thrust_rate" class="thrust_rate" site="d498_thrust"/>
    <general name="d499_thrust_rate" class="thrust_rate" site="d499_thrust"/>
    <general name="d500_thrust_rate" class="thrust_rate" site="d500_thrust"/>
  </actuator>
</mujoco>
