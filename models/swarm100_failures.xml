<!-- 100 drones in a polygon (150 m), topology knn:8, flown at 50 m/s, heading 45 degrees. Made by
    formation generate (seed 100); the formation/* custom fields are documented in
    models/README.md. The exact command that wrote this file is the custom text generator/command
    below (an XML comment cannot hold its double dashes). -->
<mujoco model="swarm100_failures">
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
  </asset>

  <!-- The standard drone's classes and materials (models/README.md). -->
  <include file="drone.xml"/>

  <custom>
    <text name="formation/drones" data="d1 d2 d3 d4 d5 d6 d7 d8 d9 d10 d11 d12 d13 d14 d15 d16 d17 d18 d19 d20 d21 d22 d23 d24 d25 d26 d27 d28 d29 d30 d31 d32 d33 d34 d35 d36 d37 d38 d39 d40 d41 d42 d43 d44 d45 d46 d47 d48 d49 d50 d51 d52 d53 d54 d55 d56 d57 d58 d59 d60 d61 d62 d63 d64 d65 d66 d67 d68 d69 d70 d71 d72 d73 d74 d75 d76 d77 d78 d79 d80 d81 d82 d83 d84 d85 d86 d87 d88 d89 d90 d91 d92 d93 d94 d95 d96 d97 d98 d99 d100"/>
    <!-- N_i: whom each drone hears. -->
    <text name="formation/neighbours" data="d1: d2 d3 d4 d5 d97 d98 d99 d100; d2: d1 d3 d4 d5 d6 d98 d99 d100; d3: d1 d2 d4 d5 d6 d7 d99 d100; d4: d1 d2 d3 d5 d6 d7 d8 d100; d5: d1 d2 d3 d4 d6 d7 d8 d9; d6: d2 d3 d4 d5 d7 d8 d9 d10; d7: d3 d4 d5 d6 d8 d9 d10 d11; d8: d4 d5 d6 d7 d9 d10 d11 d12; d9: d5 d6 d7 d8 d10 d11 d12 d13; d10: d6 d7 d8 d9 d11 d12 d13 d14; d11: d7 d8 d9 d10 d12 d13 d14 d15; d12: d8 d9 d10 d11 d13 d14 d15 d16; d13: d9 d10 d11 d12 d14 d15 d16 d17; d14: d10 d11 d12 d13 d15 d16 d17 d18; d15: d11 d12 d13 d14 d16 d17 d18 d19; d16: d12 d13 d14 d15 d17 d18 d19 d20; d17: d13 d14 d15 d16 d18 d19 d20 d21; d18: d14 d15 d16 d17 d19 d20 d21 d22; d19: d15 d16 d17 d18 d20 d21 d22 d23; d20: d16 d17 d18 d19 d21 d22 d23 d24; d21: d17 d18 d19 d20 d22 d23 d24 d25; d22: d18 d19 d20 d21 d23 d24 d25 d26; d23: d19 d20 d21 d22 d24 d25 d26 d27; d24: d20 d21 d22 d23 d25 d26 d27 d28; d25: d21 d22 d23 d24 d26 d27 d28 d29; d26: d22 d23 d24 d25 d27 d28 d29 d30; d27: d23 d24 d25 d26 d28 d29 d30 d31; d28: d24 d25 d26 d27 d29 d30 d31 d32; d29: d25 d26 d27 d28 d30 d31 d32 d33; d30: d26 d27 d28 d29 d31 d32 d33 d34; d31: d27 d28 d29 d30 d32 d33 d34 d35; d32: d28 d29 d30 d31 d33 d34 d35 d36; d33: d29 d30 d31 d32 d34 d35 d36 d37; d34: d30 d31 d32 d33 d35 d36 d37 d38; d35: d31 d32 d33 d34 d36 d37 d38 d39; d36: d32 d33 d34 d35 d37 d38 d39 d40; d37: d33 d34 d35 d36 d38 d39 d40 d41; d38: d34 d35 d36 d37 d39 d40 d41 d42; d39: d35 d36 d37 d38 d40 d41 d42 d43; d40: d36 d37 d38 d39 d41 d42 d43 d44; d41: d37 d38 d39 d40 d42 d43 d44 d45; d42: d38 d39 d40 d41 d43 d44 d45 d46; d43: d39 d40 d41 d42 d44 d45 d46 d47; d44: d40 d41 d42 d43 d45 d46 d47 d48; d45: d41 d42 d43 d44 d46 d47 d48 d49; d46: d42 d43 d44 d45 d47 d48 d49 d50; d47: d43 d44 d45 d46 d48 d49 d50 d51; d48: d44 d45 d46 d47 d49 d50 d51 d52; d49: d45 d46 d47 d48 d50 d51 d52 d53; d50: d46 d47 d48 d49 d51 d52 d53 d54; d51: d47 d48 d49 d50 d52 d53 d54 d55; d52: d48 d49 d50 d51 d53 d54 d55 d56; d53: d49 d50 d51 d52 d54 d55 d56 d57; d54: d50 d51 d52 d53 d55 d56 d57 d58; d55: d51 d52 d53 d54 d56 d57 d58 d59; d56: d52 d53 d54 d55 d57 d58 d59 d60; d57: d53 d54 d55 d56 d58 d59 d60 d61; d58: d54 d55 d56 d57 d59 d60 d61 d62; d59: d55 d56 d57 d58 d60 d61 d62 d63; d60: d56 d57 d58 d59 d61 d62 d63 d64; d61: d57 d58 d59 d60 d62 d63 d64 d65; d62: d58 d59 d60 d61 d63 d64 d65 d66; d63: d59 d60 d61 d62 d64 d65 d66 d67; d64: d60 d61 d62 d63 d65 d66 d67 d68; d65: d61 d62 d63 d64 d66 d67 d68 d69; d66: d62 d63 d64 d65 d67 d68 d69 d70; d67: d63 d64 d65 d66 d68 d69 d70 d71; d68: d64 d65 d66 d67 d69 d70 d71 d72; d69: d65 d66 d67 d68 d70 d71 d72 d73; d70: d66 d67 d68 d69 d71 d72 d73 d74; d71: d67 d68 d69 d70 d72 d73 d74 d75; d72: d68 d69 d70 d71 d73 d74 d75 d76; d73: d69 d70 d71 d72 d74 d75 d76 d77; d74: d70 d71 d72 d73 d75 d76 d77 d78; d75: d71 d72 d73 d74 d76 d77 d78 d79; d76: d72 d73 d74 d75 d77 d78 d79 d80; d77: d73 d74 d75 d76 d78 d79 d80 d81; d78: d74 d75 d76 d77 d79 d80 d81 d82; d79: d75 d76 d77 d78 d80 d81 d82 d83; d80: d76 d77 d78 d79 d81 d82 d83 d84; d81: d77 d78 d79 d80 d82 d83 d84 d85; d82: d78 d79 d80 d81 d83 d84 d85 d86; d83: d79 d80 d81 d82 d84 d85 d86 d87; d84: d80 d81 d82 d83 d85 d86 d87 d88; d85: d81 d82 d83 d84 d86 d87 d88 d89; d86: d82 d83 d84 d85 d87 d88 d89 d90; d87: d83 d84 d85 d86 d88 d89 d90 d91; d88: d84 d85 d86 d87 d89 d90 d91 d92; d89: d85 d86 d87 d88 d90 d91 d92 d93; d90: d86 d87 d88 d89 d91 d92 d93 d94; d91: d87 d88 d89 d90 d92 d93 d94 d95; d92: d88 d89 d90 d91 d93 d94 d95 d96; d93: d89 d90 d91 d92 d94 d95 d96 d97; d94: d90 d91 d92 d93 d95 d96 d97 d98; d95: d91 d92 d93 d94 d96 d97 d98 d99; d96: d92 d93 d94 d95 d97 d98 d99 d100; d97: d1 d93 d94 d95 d96 d98 d99 d100; d98: d1 d2 d94 d95 d96 d97 d99 d100; d99: d1 d2 d3 d95 d96 d97 d98 d100; d100: d1 d2 d3 d4 d96 d97 d98 d99"/>
    <text name="formation/informed" data="d1 d11 d21 d31 d41 d51 d61 d71 d81 d91"/>
    <numeric name="formation/offsets" size="200" data="0 150  -9.41857793 149.704009  -18.799985 148.817205  -28.1071972 147.343088  -37.3034831 145.287474  -46.3525492 142.658477  -55.2186829 139.466473  -63.8668937 135.724058  -72.2630511 131.446002  -80.3740192 126.649189  -88.1677878 121.352549  -95.6135985 115.576986  -102.682066 109.345294  -109.345294 102.682066  -115.576986 95.6135985  -121.352549 88.1677878  -126.649189 80.3740192  -131.446002 72.2630511  -135.724058 63.8668937  -139.466473 55.2186829  -142.658477 46.3525492  -145.287474 37.3034831  -147.343088 28.1071972  -148.817205 18.799985  -149.704009 9.41857793  -150 0  -149.704009 -9.41857793  -148.817205 -18.799985  -147.343088 -28.1071972  -145.287474 -37.3034831  -142.658477 -46.3525492  -139.466473 -55.2186829  -135.724058 -63.8668937  -131.446002 -72.2630511  -126.649189 -80.3740192  -121.352549 -88.1677878  -115.576986 -95.6135985  -109.345294 -102.682066  -102.682066 -109.345294  -95.6135985 -115.576986  -88.1677878 -121.352549  -80.3740192 -126.649189  -72.2630511 -131.446002  -63.8668937 -135.724058  -55.2186829 -139.466473  -46.3525492 -142.658477  -37.3034831 -145.287474  -28.1071972 -147.343088  -18.799985 -148.817205  -9.41857793 -149.704009  0 -150  9.41857793 -149.704009  18.799985 -148.817205  28.1071972 -147.343088  37.3034831 -145.287474  46.3525492 -142.658477  55.2186829 -139.466473  63.8668937 -135.724058  72.2630511 -131.446002  80.3740192 -126.649189  88.1677878 -121.352549  95.6135985 -115.576986  102.682066 -109.345294  109.345294 -102.682066  115.576986 -95.6135985  121.352549 -88.1677878  126.649189 -80.3740192  131.446002 -72.2630511  135.724058 -63.8668937  139.466473 -55.2186829  142.658477 -46.3525492  145.287474 -37.3034831  147.343088 -28.1071972  148.817205 -18.799985  149.704009 -9.41857793  150 0  149.704009 9.41857793  148.817205 18.799985  147.343088 28.1071972  145.287474 37.3034831  142.658477 46.3525492  139.466473 55.2186829  135.724058 63.8668937  131.446002 72.2630511  126.649189 80.3740192  121.352549 88.1677878  115.576986 95.6135985  109.345294 102.682066  102.682066 109.345294  95.6135985 115.576986  88.1677878 121.352549  80.3740192 126.649189  72.2630511 131.446002  63.8668937 135.724058  55.2186829 139.466473  46.3525492 142.658477  37.3034831 145.287474  28.1071972 147.343088  18.799985 148.817205  9.41857793 149.704009"/>
    <numeric name="formation/target_speed" size="1" data="50"/>
    <numeric name="formation/target_heading" size="1" data="45"/>
    <numeric name="formation/gains" size="4" data="1.5 6 5 6"/>
    <text name="formation/delay" data="random:0.05:0.5:1"/>
    <numeric name="formation/delay_rate_bound" size="1" data="0.5"/>
    <numeric name="formation/sideslip_damping" size="1" data="400"/>
    <!-- The barrier filter that keeps the drones apart (flight/safety.h). -->
    <text name="formation/safety_filter" data="on"/>
    <!-- The fleet in flight: docs/events.md. -->
    <text name="formation/reserve" data="d100"/>
    <text name="formation/events" data="10 join d100; 50 fail d5; 60 fail d11; 70 fail d17; 80 fail d28; 90 fail d33; 100 fail d46; 110 fail d52; 120 fail d69; 130 fail d74; 140 fail d88"/>
    <!-- The command that wrote this file. -->
    <text name="generator/command" data="build/formation generate --n 100 --shape polygon --radius 150 --topology knn:8 --chords 0 --informed 1,11,21,31,41,51,61,71,81,91 --seed 100 --start 0,600 --spread 100 --assign optimal --target-speed 50 --target-heading 45 --gains 1.5,6,5,6 --delay random:0.05:0.5:1 --delay-rate-bound 0.5 --safety-filter on --reserve d100 --events '10 join d100; 50 fail d5; 60 fail d11; 70 fail d17; 80 fail d28; 90 fail d33; 100 fail d46; 110 fail d52; 120 fail d69; 130 fail d74; 140 fail d88' --name swarm100_failures --out models/swarm100_failures.xml"/>
  </custom>

  <worldbody>
    <light name="sun" directional="true" pos="0 0 100" dir="-0.3 -0.2 -1" castshadow="true"/>
    <geom name="ground" type="plane" pos="1066 1667 0" size="3000 3000 1" material="ground"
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
  </actuator>

  <keyframe>
    <!-- Positions [m], speed along heading [m/s], heading; F = omega = 0. -->
    <key name="initial"
         qpos="16.6 631.06 0.365821011 -4.37 669.83 0.426383936 -8.21 674.63 0.396713339 -5.94 630.72 0.639837704 -17.36 670.89 0.683645468 -22.75 685.21 0.815941425 -22.6 676.53 0.624478806 -36.12 696.7 1.1116002 -25.88 659.22 0.696560904 -22.34 644.04 0.970926663 -43.34 664.55 0.997455668 -53.01 672.64 0.895353906 -84 697.65 1.15156824 -83.06 689.59 1.21754169 -29.9 634 1.2557644 -81.25 667.95 1.05871672 -91.67 666.78 1.01508349 -12.97 619.71 1.2674581 -62.39 639.99 0.726929633 -83.04 648.03 0.592539281 -93.47 645 0.897448301 -29.96 618.35 1.113171 -46.9 620.3 1.0252064 -86.65 613.52 0.737227076 -76.67 611.79 1.00705498 -57.23 609.88 0.840550568 -98.94 608.25 0.708952742 -64.62 607.21 0.700226096 -88.79 603.17 0.716981257 -90.46 597.71 0.382227106 -34.1 604.87 0.78696896 -41.71 596.52 0.438950307 -93.41 567.16 1.13271868 -91.77 561.19 1.01019657 -70.96 571.64 0.626398669 -44.58 580.15 0.598822466 0.23 599.82 1.19275801 -52.67 532.7 1.03969264 -82.08 500.19 0.34906585 -68.37 515.62 0.718202987 -72.54 502.92 0.461988653 -51.79 522.45 0.320791517 -39.65 538.82 1.07337749 -34 530.2 0.679107612 -22.94 546.61 0.566359342 -16.48 559.01 0.747524519 -10.92 529.91 0.703018623 3.03 565.46 1.03340945 4.24 549.9 0.243473431 9.86 558.21 0.286757596 9.83 507.31 0.873711824 17.98 539.18 0.538608607 24.69 511.02 1.06482538 33.6 502.76 1.11386913 26.91 549.19 0.29059732 24.21 558.81 0.199491134 38.24 522.39 0.282917872 57.56 507.23 0.598298868 51.21 532.79 0.801629725 56.77 525.13 0.749269848 34.3 559.93 0.704589419 31.58 568.36 0.997455668 81.83 518.2 0.350985713 99.04 505.53 0.799884396 61.92 543.22 0.412944901 65.54 548.78 1.0559242 91.23 536.19 0.382227106 78.17 552.97 0.318348056 50.94 577.86 0.986460093 86.43 564.12 0.52866023 14.83 601.09 0.346098791 97.08 579.02 1.16291288 66.44 590.61 1.2133529 41.01 598.78 0.636347045 76.41 602.33 0.981049573 99.58 606.36 1.27164689 10.73 610.43 0.631983722 99.1 620.1 0.912632666 52.98 629.96 0.822573676 96.6 641.25 1.12451564 89.11 642.2 0.994139542 27.61 625.15 0.265115513 60.47 646.86 0.282917872 88.68 662.48 0.95940749 86.61 677.61 0.87231556 66.84 665.31 0.364424748 98.28 697.27 0.425511272 88.02 689.36 1.10077916 76.32 678.22 1.29468524 62.6 670.53 0.645248224 56.35 668.06 0.403694656 68.95 690.25 0.985761962 35.73 641.12 0.573515192 44.33 664.17 1.04143796 51.64 692.16 1.01962135 40.44 682.23 1.03602744 34.86 699.21 0.899193631 23.3 650.46 0.445058959 23.32 679.26 0.838805239 21.41 695.98 1.02817346"
         qvel="78.6938867 30.1447358 0 89.198475 40.5185508 0 79.459238 33.2874149 0 79.4812497 59.1572256 0 64.9758239 52.9363619 0 63.687759 67.7020817 0 78.3035833 56.4327851 0 42.9398948 86.8441123 0 73.6371059 61.5920177 0 48.6403268 71.1172568 0 50.3114525 77.9186771 0 47.6747525 59.5078186 0 39.8588751 89.4404633 0 32.3985272 87.8672746 0 30.4300572 93.3767408 0 46.6863569 83.0581873 0 52.717972 84.8929934 0 27.5199387 87.9237731 0 67.1151586 59.6924442 0 68.7593475 46.2915136 0 49.3584748 61.8745785 0 33.9449559 68.9245157 0 43.1899164 71.146778 0 56.820747 51.5942362 0 52.7085157 83.3766272 0 61.2487833 68.4068632 0 69.2855453 59.4268594 0 58.5604589 49.347432 0 69.5675388 60.6448815 0 71.3969997 28.7014099 0 60.4684879 60.6587543 0 69.5101752 32.6349452 0 39.0008949 83.2579954 0 51.8933587 82.6609904 0 65.1112708 47.115383 0 77.6852932 53.0131844 0 30.2808008 76.2471947 0 40.4732408 68.902285 0 82.2982797 29.9541242 0 58.9138936 51.4844709 0 72.5891624 36.144178 0 91.0077705 30.2389768 0 46.3893747 85.4385997 0 60.8500425 49.1173322 0 65.2810101 41.5085451 0 61.7794265 57.268491 0 72.9326717 61.8076484 0 49.9709888 83.860388 0 90.2862172 22.4272129 0 84.627217 24.9553009 0 52.1484462 62.280434 0 80.2110653 47.9293084 0 40.8711217 73.7638144 0 40.8323773 83.0555204 0 86.5618865 25.8874933 0 89.5285038 18.100901 0 94.2672495 27.40501 0 80.6794391 54.9945243 0 55.4551404 57.2852538 0 58.7140253 54.6177566 0 75.0373207 63.7940484 0 49.4001507 76.50732 0 81.1607309 29.7166731 0 65.7142304 67.6462566 0 82.6913325 36.2301247 0 45.5688763 80.5427161 0 77.6320594 31.2078878 0 92.363554 30.4390602 0 51.4851091 77.8445402 0 66.6782031 38.9479862 0 84.1365011 30.3407775 0 36.1046577 83.5529418 0 30.7824776 82.4191693 0 64.5910786 47.7251366 0 52.7341973 78.8031524 0 24.3929417 79.0939776 0 79.3221333 58.0762884 0 46.1012005 59.6264724 0 51.331443 55.2972464 0 41.7456569 87.2471119 0 47.1291975 72.4617992 0 91.7967203 24.9234135 0 77.4245526 22.5085664 0 51.7465746 73.8194725 0 59.2189322 70.5243658 0 79.7543185 30.423318 0 78.4313824 35.5450469 0 41.4948438 81.6847742 0 21.7520392 76.7677855 0 74.3503345 55.965984 0 87.32673 37.3020619 0 46.9559496 70.8889251 0 73.3151011 47.3570939 0 43.7362855 74.7557986 0 42.9005673 69.7884498 0 45.6894235 77.1336443 0 57.9493432 72.9045302 0 82.1352609 39.1765098 0 60.0180114 66.7972927 0 42.4674098 70.4268181 0"
         act="0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
