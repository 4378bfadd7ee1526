<mujoco model="bathroom_012">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.05" iterations="6" ls_iterations="6" integrator="Euler" cone="pyramidal" jacobian="dense">
    <flag gravity="disable"/>
  </option>
  <visual>
    <global fovy="60" offwidth="640" offheight="480"/>
    <map znear="0.002" zfar="10"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.45 0.45 0.45" specular="0 0 0"/>
  </visual>
  <asset>
    <material name="lacma_default" specular="0" shininess="0"/>
  </asset>
  <default>
    <geom contype="0" conaffinity="0" condim="1" material="lacma_default"/>
  </default>
  <worldbody>
    <light name="sun" directional="true" pos="1.5 1.875 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.5 1.875 0" size="0 0 0.05" rgba="0.7661 0.7407 0.8673 1"/>
    <geom name="wall_s" type="box" pos="1.5 -0.05 1.3" size="1.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.9044 0.8589 0.8383 1"/>
    <geom name="wall_n" type="box" pos="1.5 3.8 1.3" size="1.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.9044 0.8589 0.8383 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.9044 0.8589 0.8383 1"/>
    <geom name="wall_e" type="box" pos="3.05 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.9044 0.8589 0.8383 1"/>
    <geom name="ceiling" type="box" pos="1.5 1.875 2.65" size="1.6 1.975 0.05" group="1" rgba="0.9496 0.9018 0.8803 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.75 3.3945 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1371 0.2555 0.21" rgba="0.98 0.9018 0.9431 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.2555 0.375" size="0.2285 0.1 0.375" rgba="0.784 0.7214 0.7545 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.2285 0.3555 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="2.6865 0.8 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.455 0.3135 0.4" rgba="0.8289 0.8379 0.94 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2535 0.46" size="0.455 0.06 0.46" rgba="0.6631 0.6703 0.752 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.455 0.3135 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.3825 2.05 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.7645 0.3825 0.075" rgba="0.9353 0.8651 0.9699 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.3325 0.275" size="0.7645 0.05 0.275" rgba="0.7482 0.692 0.776 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.7645 0.3825 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2.7095 2.55 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.9195 0.2905 0.44" rgba="0.8322 0.7755 0.7374 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.9195 0.2905 0.02" rgba="0.6657 0.6204 0.5899 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.9195 0.2905 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.65 0.161 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.161 0.161 0.26" rgba="0.3353 0.3378 0.27 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1449 0.1449 0.015" rgba="0.2682 0.2703 0.216 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.161 0.161 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="2.7 3.6985 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 -0.0315 0.85" size="0.1715 0.02 0.25" rgba="0.773 0.6474 0.66 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.1715 0.0515 0.02" rgba="0.6184 0.5179 0.528 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.1715 0.0515 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.1695 0.6 0" euler="0 0 -1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.4355 0.1695 0.58" rgba="0.6547 0.5767 0.3694 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.4355 0.1695 0.02" rgba="0.5238 0.4613 0.2955 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.4355 0.1695 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="0 0 -50" euler="0 0 0">
      <geom name="ent07_v0" type="box" pos="0 0 0.13" size="0.15 0.15 0.13" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.28" size="0.15 0.15 0.02" rgba="0.4 0.4 0.4 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.15" size="0.15 0.15 0.15" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent08" pos="0 0 -50" euler="0 0 0">
      <geom name="ent08_v0" type="box" pos="0 0 0.13" size="0.15 0.15 0.13" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent08_v1" type="box" pos="0 0 0.28" size="0.15 0.15 0.02" rgba="0.4 0.4 0.4 1"/>
      <geom name="ent08_col" type="box" pos="0 0 0.15" size="0.15 0.15 0.15" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent09" pos="0 0 -50" euler="0 0 0">
      <geom name="ent09_v0" type="box" pos="0 0 0.13" size="0.15 0.15 0.13" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent09_v1" type="box" pos="0 0 0.28" size="0.15 0.15 0.02" rgba="0.4 0.4 0.4 1"/>
      <geom name="ent09_col" type="box" pos="0 0 0.15" size="0.15 0.15 0.15" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent10" pos="1.2 0.2735 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.2585 0.425" size="0.328 0.015 0.425" rgba="0.6113 0.4552 0.3581 1"/>
      <geom name="ent10_left" type="box" pos="-0.313 0 0.425" size="0.015 0.2735 0.425" rgba="0.6113 0.4552 0.3581 1"/>
      <geom name="ent10_right" type="box" pos="0.313 0 0.425" size="0.015 0.2735 0.425" rgba="0.6113 0.4552 0.3581 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.298 0.2435 0.015" rgba="0.6113 0.4552 0.3581 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.298 0.2435 0.015" rgba="0.6113 0.4552 0.3581 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.328 0.2735 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.328 0.2735 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.328 0.015 0.425" size="0.328 0.015 0.425" rgba="0.5196 0.3869 0.3044 1"/>
      </body>
    </body>
    <body name="ent11" pos="0 0 -50" euler="0 0 0">
      <geom name="ent11_back" type="box" pos="0 -0.135 0.15" size="0.15 0.015 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent11_left" type="box" pos="-0.135 0 0.15" size="0.015 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent11_right" type="box" pos="0.135 0 0.15" size="0.015 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.285" size="0.12 0.12 0.015" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.12 0.12 0.015" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.15" size="0.15 0.15 0.15" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.15 0.15 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.15 0.015 0.15" size="0.15 0.015 0.15" rgba="0.425 0.425 0.425 1"/>
      </body>
    </body>
    <body name="ent12" pos="0 0 -50" euler="0 0 0">
      <geom name="ent12_back" type="box" pos="0 -0.135 0.15" size="0.15 0.015 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent12_left" type="box" pos="-0.135 0 0.15" size="0.015 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent12_right" type="box" pos="0.135 0 0.15" size="0.015 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.285" size="0.12 0.12 0.015" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.12 0.12 0.015" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.15" size="0.15 0.15 0.15" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.15 0.15 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.15 0.015 0.15" size="0.15 0.015 0.15" rgba="0.425 0.425 0.425 1"/>
      </body>
    </body>
    <body name="ent13" pos="1.9 3.5365 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.1985 0.35" size="0.2345 0.015 0.35" rgba="0.5316 0.3789 0.3112 1"/>
      <geom name="ent13_left" type="box" pos="-0.2195 0 0.35" size="0.015 0.2135 0.35" rgba="0.5316 0.3789 0.3112 1"/>
      <geom name="ent13_right" type="box" pos="0.2195 0 0.35" size="0.015 0.2135 0.35" rgba="0.5316 0.3789 0.3112 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2045 0.1835 0.015" rgba="0.5316 0.3789 0.3112 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2045 0.1835 0.015" rgba="0.5316 0.3789 0.3112 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2345 0.2135 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2285 0.35" size="0.2345 0.015 0.35" rgba="0.4519 0.3221 0.2645 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.1745 0.1835 0.015" rgba="0.3721 0.2652 0.2178 1"/>
      </body>
    </body>
    <body name="ent14" pos="0 0 -50" euler="0 0 0">
      <geom name="ent14_back" type="box" pos="0 -0.135 0.15" size="0.15 0.015 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent14_left" type="box" pos="-0.135 0 0.15" size="0.015 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent14_right" type="box" pos="0.135 0 0.15" size="0.015 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.285" size="0.12 0.12 0.015" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.12 0.12 0.015" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.15" size="0.15 0.15 0.15" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.165 0.15" size="0.15 0.015 0.15" rgba="0.425 0.425 0.425 1"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.09 0.12 0.015" rgba="0.35 0.35 0.35 1"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="2.88 0.465 0.949" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.04 0.0995 0.149" rgba="0.7507 0.6761 0.8501 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.04 0.0995 0.149" rgba="0.7507 0.6761 0.8501 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.88 2.55 0.935" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.045 0.03 0.015" rgba="0.98 0.6326 0.8093 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.045 0.03 0.015" rgba="0.98 0.6326 0.8093 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.645 1.4055 0.1595" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.1195 0.1195 0.0095" rgba="0.5908 0.2711 0.6014 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.1195 0.1195 0.0095" rgba="0.5908 0.2711 0.6014 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.8371 3.189 0.4715" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.0515 0.0515 0.0515" rgba="0.9395 0.98 0.916 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.0515 0.0515 0.0515" rgba="0.9395 0.98 0.916 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.219 0.2845 1.319" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.038 0.038 0.119" rgba="0.2063 0.5551 0.9645 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.038 0.038 0.119" rgba="0.2063 0.5551 0.9645 1"/>
    </body>
    <body name="ent20" mocap="true" pos="2.8215 3.7 1.2675" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.148 0.0245 0.1975" rgba="0.3409 0.6649 0.8486 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.148 0.0245 0.1975" rgba="0.3409 0.6649 0.8486 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.12 2.6945 0.1665" euler="0 0 -1.5708">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.049 0.0325 0.0165" rgba="0.98 0.7299 0.7504 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.049 0.0325 0.0165" rgba="0.98 0.7299 0.7504 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.8371 3.6 0.4305" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.1305 0.1305 0.0105" rgba="0.5767 0.2979 0.6793 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.1305 0.1305 0.0105" rgba="0.5767 0.2979 0.6793 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.6629 3.6 0.565" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.058 0.058 0.145" rgba="0.2401 0.6615 0.3191 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.058 0.058 0.145" rgba="0.2401 0.6615 0.3191 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.75 3.6 0.478" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.058 0.058 0.058" rgba="0.918 0.98 0.9669 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.058 0.058 0.058" rgba="0.918 0.98 0.9669 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.12 0.9155 1.25" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.05 0.05 0.05" rgba="0.98 0.98 0.9315 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.05 0.05 0.05" rgba="0.98 0.98 0.9315 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.12 1.4055 0.2235" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0365 0.0365 0.0735" rgba="0.873 0.8435 0.7687 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0365 0.0365 0.0735" rgba="0.873 0.8435 0.7687 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.88 1.7505 1.01" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.035 0.035 0.09" rgba="0.3221 0.6358 0.347 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.035 0.035 0.09" rgba="0.3221 0.6358 0.347 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.88 3.3495 0.94" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0495 0.0345 0.02" rgba="0.8887 0.8882 0.1449 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0495 0.0345 0.02" rgba="0.8887 0.8882 0.1449 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.12 0.2845 1.252" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.052 0.052 0.052" rgba="0.98 0.98 0.98 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.052 0.052 0.052" rgba="0.98 0.98 0.98 1"/>
    </body>
    <body name="ent30" mocap="true" pos="2.539 2.55 0.9385" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.047 0.0325 0.0185" rgba="0.9076 0.8418 0.2012 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.047 0.0325 0.0185" rgba="0.9076 0.8418 0.2012 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0 0 -50" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0 0 -50" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
    </body>
    <body name="ent33" mocap="true" pos="0 0 -50" euler="0 0 0">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
    </body>
    <body name="ent34" mocap="true" pos="0 0 -50" euler="0 0 0">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
    </body>
    <body name="ent35" mocap="true" pos="0 0 -50" euler="0 0 0">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
    </body>
    <body name="ent36" mocap="true" pos="0 0 -50" euler="0 0 0">
      <geom name="ent36_box" type="box" pos="0 0 0" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 -50" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
    </body>
    <body name="ent37" mocap="true" pos="0 0 -50" euler="0 0 0">
      <geom name="ent37_box" type="box" pos="0 0 0" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent37_ell" type="ellipsoid" pos="0 0 -50" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
    </body>
    <body name="ent38" mocap="true" pos="0 0 -50" euler="0 0 0">
      <geom name="ent38_box" type="box" pos="0 0 0" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent38_ell" type="ellipsoid" pos="0 0 -50" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
    </body>
  </worldbody>
  <actuator>
    <position name="ent10_act" joint="ent10_joint" kp="400.0"/>
    <position name="ent11_act" joint="ent11_joint" kp="400.0"/>
    <position name="ent12_act" joint="ent12_joint" kp="400.0"/>
    <position name="ent13_act" joint="ent13_joint" kp="400.0"/>
    <position name="ent14_act" joint="ent14_joint" kp="400.0"/>
  </actuator>
  <custom>
    <text name="lacma.room_type" data="bathroom"/>
    <text name="lacma.seed" data="12"/>
    <text name="lacma.size" data="3 3.75"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent06" data="Shelf"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=4"/>
    <text name="lacma.ent16" data="SoapBar on=ent03 spot=3"/>
    <text name="lacma.ent17" data="Cloth on=ent02 spot=2"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent00 spot=1"/>
    <text name="lacma.ent19" data="SprayBottle on=ent06 spot=2"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=4"/>
    <text name="lacma.ent21" data="SoapBar on=ent02 spot=4"/>
    <text name="lacma.ent22" data="Cloth on=ent00 spot=4"/>
    <text name="lacma.ent23" data="ScrubBrush on=ent00 spot=5"/>
    <text name="lacma.ent24" data="ToiletPaper on=ent00 spot=3"/>
    <text name="lacma.ent25" data="ToiletPaper on=ent06 spot=4"/>
    <text name="lacma.ent26" data="Candle on=ent02 spot=5"/>
    <text name="lacma.ent27" data="SoapBottle on=ent03 spot=4"/>
    <text name="lacma.ent28" data="DishSponge on=ent03 spot=5"/>
    <text name="lacma.ent29" data="ToiletPaper on=ent06 spot=5"/>
    <text name="lacma.ent30" data="DishSponge on=ent03 spot=0"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1 2.5 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
