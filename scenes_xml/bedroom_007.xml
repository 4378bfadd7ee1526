<mujoco model="bedroom_007">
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
    <light name="sun" directional="true" pos="2.875 2.5 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.875 2.5 0" size="0 0 0.05" rgba="0.5687 0.5077 0.4021 1"/>
    <geom name="wall_s" type="box" pos="2.875 -0.05 1.3" size="2.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8617 0.816 0.8548 1"/>
    <geom name="wall_n" type="box" pos="2.875 5.05 1.3" size="2.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8617 0.816 0.8548 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.5 1.3" size="0.05 2.5 1.3" contype="0" conaffinity="1" rgba="0.8617 0.816 0.8548 1"/>
    <geom name="wall_e" type="box" pos="5.8 2.5 1.3" size="0.05 2.5 1.3" contype="0" conaffinity="1" rgba="0.8617 0.816 0.8548 1"/>
    <geom name="ceiling" type="box" pos="2.875 2.5 2.65" size="2.975 2.6 0.05" group="1" rgba="0.9047 0.8568 0.8976 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="4.7185 4.05 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.8255 0.9815 0.3" rgba="0.8087 0.8818 0.9786 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.9815 0.5" size="0.8255 0.05 0.5" rgba="0.647 0.7054 0.7829 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.8255 1.0315 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.85 4.662 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.6765 0.338 0.025" rgba="0.4847 0.3226 0.2541 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.4059 0.2028 0.35" rgba="0.3877 0.2581 0.2033 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.6765 0.338 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.85 0.247 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.544 0.247 0.43" rgba="0.3728 0.3496 0.1288 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.544 0.247 0.02" rgba="0.2983 0.2797 0.103 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.544 0.247 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="4.25 0.247 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.247 0.247 0.025" rgba="0.6172 0.5096 0.3692 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1482 0.1482 0.275" rgba="0.4937 0.4077 0.2954 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.247 0.247 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.179 3.45 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.46 0.179 0.58" rgba="0.5997 0.5669 0.4115 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.46 0.179 0.02" rgba="0.4797 0.4536 0.3292 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.46 0.179 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="5.5625 1.25 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1875 0.1875 0.26" rgba="0.3382 0.4038 0.2641 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1688 0.1688 0.015" rgba="0.2705 0.3231 0.2113 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1875 0.1875 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="5.3815 2.1 0" euler="0 0 1.5708">
      <geom name="ent06_v0" type="box" pos="0 0.1 0.225" size="0.3685 0.2685 0.225" rgba="0.616 0.3421 0.3302 1"/>
      <geom name="ent06_v1" type="box" pos="0 -0.2685 0.4" size="0.3685 0.1 0.4" rgba="0.4928 0.2737 0.2642 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.4" size="0.3685 0.3685 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3.35 0.2875 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.2725 0.425" size="0.345 0.015 0.425" rgba="0.6693 0.548 0.3537 1"/>
      <geom name="ent10_left" type="box" pos="-0.33 0 0.425" size="0.015 0.2875 0.425" rgba="0.6693 0.548 0.3537 1"/>
      <geom name="ent10_right" type="box" pos="0.33 0 0.425" size="0.015 0.2875 0.425" rgba="0.6693 0.548 0.3537 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.315 0.2575 0.015" rgba="0.6693 0.548 0.3537 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.315 0.2575 0.015" rgba="0.6693 0.548 0.3537 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.345 0.2875 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.345 0.2875 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="43.06" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.345 0.015 0.425" size="0.345 0.015 0.425" rgba="0.5689 0.4658 0.3006 1" mass="1"/>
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
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="40.6" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.15 0.015 0.15" size="0.15 0.015 0.15" rgba="0.425 0.425 0.425 1" mass="1"/>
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
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="40.6" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.15 0.015 0.15" size="0.15 0.015 0.15" rgba="0.425 0.425 0.425 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="0.2345 0.7 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2195 0.35" size="0.258 0.015 0.35" rgba="0.5924 0.4469 0.2363 1"/>
      <geom name="ent13_left" type="box" pos="-0.243 0 0.35" size="0.015 0.2345 0.35" rgba="0.5924 0.4469 0.2363 1"/>
      <geom name="ent13_right" type="box" pos="0.243 0 0.35" size="0.015 0.2345 0.35" rgba="0.5924 0.4469 0.2363 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.228 0.2045 0.015" rgba="0.5924 0.4469 0.2363 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.228 0.2045 0.015" rgba="0.5924 0.4469 0.2363 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.258 0.2345 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2495 0.35" size="0.258 0.015 0.35" rgba="0.5035 0.3799 0.2009 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.198 0.2045 0.015" rgba="0.4147 0.3128 0.1654 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="5.3 0.218 0" euler="0 0 0">
      <geom name="ent14_back" type="box" pos="0 -0.203 0.35" size="0.24 0.015 0.35" rgba="0.5706 0.3683 0.2235 1"/>
      <geom name="ent14_left" type="box" pos="-0.225 0 0.35" size="0.015 0.218 0.35" rgba="0.5706 0.3683 0.2235 1"/>
      <geom name="ent14_right" type="box" pos="0.225 0 0.35" size="0.015 0.218 0.35" rgba="0.5706 0.3683 0.2235 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.21 0.188 0.015" rgba="0.5706 0.3683 0.2235 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.21 0.188 0.015" rgba="0.5706 0.3683 0.2235 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.24 0.218 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.233 0.35" size="0.24 0.015 0.35" rgba="0.485 0.3131 0.19 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.18 0.188 0.015" rgba="0.3994 0.2578 0.1565 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="2.2127 0.3705 1.131" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.113 0.113 0.231" rgba="0.9552 0.7764 0.623 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.113 0.113 0.231" rgba="0.9552 0.7764 0.623 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.4873 0.1235 0.9205" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.112 0.0815 0.0205" rgba="0.6006 0.1246 0.2246 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.112 0.0815 0.0205" rgba="0.6006 0.1246 0.2246 1"/>
    </body>
    <body name="ent17" mocap="true" pos="4.6685 3.6372 0.607" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0375 0.071 0.007" rgba="0.0349 0.1081 0.1075 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0375 0.071 0.007" rgba="0.0349 0.1081 0.1075 1"/>
    </body>
    <body name="ent18" mocap="true" pos="4.1265 0.247 0.658" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0525 0.0525 0.058" rgba="0.8523 0.9494 0.8212 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0525 0.0525 0.058" rgba="0.8523 0.9494 0.8212 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.85 4.493 0.798" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0575 0.0335 0.048" rgba="0.8487 0.3155 0.2247 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0575 0.0335 0.048" rgba="0.8487 0.3155 0.2247 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.85 4.831 0.755" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.0885 0.005 0.005" rgba="0.98 0.8265 0.1051 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.0885 0.005 0.005" rgba="0.98 0.8265 0.1051 1"/>
    </body>
    <body name="ent21" mocap="true" pos="5.21 0.218 0.095" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0595 0.0595 0.005" rgba="0.8205 0.9106 0.8611 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0595 0.0595 0.005" rgba="0.8205 0.9106 0.8611 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.2685 3.7567 1.2045" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.055 0.055 0.0045" rgba="0.7927 0.8565 0.821 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.055 0.055 0.0045" rgba="0.7927 0.8565 0.821 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.0895 3.45 1.206" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.0775 0.006 0.006" rgba="0.1289 0.1751 0.6976 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.0775 0.006 0.006" rgba="0.1289 0.1751 0.6976 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.2685 3.1433 1.2455" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0905 0.0545 0.0455" rgba="0.6341 0.7046 0.885 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0905 0.0545 0.0455" rgba="0.6341 0.7046 0.885 1"/>
    </body>
    <body name="ent25" mocap="true" pos="3.14 0.4162 0.0805" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.046 0.046 0.0505" rgba="0.8235 0.8295 0.7734 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.046 0.046 0.0505" rgba="0.8235 0.8295 0.7734 1"/>
    </body>
    <body name="ent26" mocap="true" pos="2.2127 0.1235 0.9075" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.041 0.077 0.0075" rgba="0.1553 0.1315 0.1928 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.041 0.077 0.0075" rgba="0.1553 0.1315 0.1928 1"/>
    </body>
    <body name="ent27" mocap="true" pos="1.301 4.493 0.8695" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.167 0.1435 0.1195" rgba="0.8193 0.5601 0.4495 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.167 0.1435 0.1195" rgba="0.8193 0.5601 0.4495 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.2345 0.799 0.0975" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.025 0.025 0.0075" rgba="0.6993 0.5882 0.2066 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.025 0.025 0.0075" rgba="0.6993 0.5882 0.2066 1"/>
    </body>
    <body name="ent29" mocap="true" pos="5.3228 3.6372 0.6575" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.2165 0.168 0.0575" rgba="0.8331 0.7881 0.5386 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.2165 0.168 0.0575" rgba="0.8331 0.7881 0.5386 1"/>
    </body>
    <body name="ent30" mocap="true" pos="5.21 0.0927 0.0955" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0465 0.03 0.0055" rgba="0.1379 0.4841 0.7296 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0465 0.03 0.0055" rgba="0.1379 0.4841 0.7296 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.2685 3.45 1.248" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.0965 0.058 0.048" rgba="0.6348 0.6989 0.8022 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.0965 0.058 0.048" rgba="0.6348 0.6989 0.8022 1"/>
    </body>
    <body name="ent32" mocap="true" pos="5.39 0.3433 0.101" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.038 0.0215 0.011" rgba="0.9142 0.8273 0.3791 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.038 0.0215 0.011" rgba="0.9142 0.8273 0.3791 1"/>
    </body>
    <body name="ent33" mocap="true" pos="1.4873 0.3705 1.0275" euler="0 0 0">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.0635 0.0635 0.1275" rgba="0.2962 0.55 0.6686 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.0635 0.0635 0.1275" rgba="0.2962 0.55 0.6686 1"/>
    </body>
    <body name="ent34" mocap="true" pos="1.85 0.1235 0.905" euler="0 0 0">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.0405 0.026 0.005" rgba="0.1758 0.5436 0.8236 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.0405 0.026 0.005" rgba="0.1758 0.5436 0.8236 1"/>
    </body>
    <body name="ent35" mocap="true" pos="5.21 0.3433 0.095" euler="0 0 0">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.0425 0.0275 0.005" rgba="0.1938 0.4854 0.8545 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.0425 0.0275 0.005" rgba="0.1938 0.4854 0.8545 1"/>
    </body>
    <body name="ent36" mocap="true" pos="4.1265 0.4117 0.6045" euler="0 0 0">
      <geom name="ent36_box" type="box" pos="0 0 0" size="0.0775 0.0045 0.0045" rgba="0.98 0.7934 0.1328 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 -50" size="0.0775 0.0045 0.0045" rgba="0.98 0.7934 0.1328 1"/>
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
    <text name="lacma.room_type" data="bedroom"/>
    <text name="lacma.seed" data="7"/>
    <text name="lacma.size" data="5.75 5"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="ArmChair"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent02 spot=2"/>
    <text name="lacma.ent16" data="Book on=ent02 spot=4"/>
    <text name="lacma.ent17" data="CellPhone on=ent00 spot=2"/>
    <text name="lacma.ent18" data="Mug on=ent03 spot=2"/>
    <text name="lacma.ent19" data="AlarmClock on=ent01 spot=0"/>
    <text name="lacma.ent20" data="Pencil on=ent01 spot=3"/>
    <text name="lacma.ent21" data="CD on=ent14 spot=2"/>
    <text name="lacma.ent22" data="CD on=ent04 spot=1"/>
    <text name="lacma.ent23" data="Pen on=ent04 spot=3"/>
    <text name="lacma.ent24" data="TissueBox on=ent04 spot=2"/>
    <text name="lacma.ent25" data="Mug on=ent10 spot=1"/>
    <text name="lacma.ent26" data="CellPhone on=ent02 spot=5"/>
    <text name="lacma.ent27" data="Box on=ent01 spot=1"/>
    <text name="lacma.ent28" data="Watch on=ent13 spot=2"/>
    <text name="lacma.ent29" data="Pillow on=ent00 spot=4"/>
    <text name="lacma.ent30" data="CreditCard on=ent14 spot=4"/>
    <text name="lacma.ent31" data="TissueBox on=ent04 spot=0"/>
    <text name="lacma.ent32" data="KeyChain on=ent14 spot=1"/>
    <text name="lacma.ent33" data="Vase on=ent02 spot=1"/>
    <text name="lacma.ent34" data="CreditCard on=ent02 spot=3"/>
    <text name="lacma.ent35" data="CreditCard on=ent14 spot=0"/>
    <text name="lacma.ent36" data="Pencil on=ent03 spot=0"/>
  </custom>
  <keyframe>
    <key name="start" qpos="5 1.5 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
