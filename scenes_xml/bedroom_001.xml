<mujoco model="bedroom_001">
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
    <light name="sun" directional="true" pos="2.25 2.375 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.25 2.375 0" size="0 0 0.05" rgba="0.6488 0.4594 0.3626 1"/>
    <geom name="wall_s" type="box" pos="2.25 -0.05 1.3" size="2.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.841 0.8313 0.8047 1"/>
    <geom name="wall_n" type="box" pos="2.25 4.8 1.3" size="2.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.841 0.8313 0.8047 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.375 1.3" size="0.05 2.375 1.3" contype="0" conaffinity="1" rgba="0.841 0.8313 0.8047 1"/>
    <geom name="wall_e" type="box" pos="4.55 2.375 1.3" size="0.05 2.375 1.3" contype="0" conaffinity="1" rgba="0.841 0.8313 0.8047 1"/>
    <geom name="ceiling" type="box" pos="2.25 2.375 2.65" size="2.35 2.475 0.05" group="1" rgba="0.883 0.8729 0.8449 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="1.6 3.7295 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.8165 0.9705 0.3" rgba="0.8021 0.8486 0.9333 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.9705 0.5" size="0.8165 0.05 0.5" rgba="0.6417 0.6789 0.7466 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.8165 1.0205 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="4.129 1 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.7415 0.371 0.025" rgba="0.4865 0.3965 0.2202 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.4449 0.2226 0.35" rgba="0.3892 0.3172 0.1762 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.7415 0.371 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.255 0.65 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.561 0.255 0.43" rgba="0.3928 0.2847 0.1961 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.561 0.255 0.02" rgba="0.3143 0.2278 0.1569 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.561 0.255 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.2345 2.85 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2345 0.2345 0.025" rgba="0.5764 0.4157 0.2489 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1407 0.1407 0.275" rgba="0.4611 0.3326 0.1991 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2345 0.2345 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="1.3 0.1755 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.452 0.1755 0.58" rgba="0.6499 0.517 0.4622 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.452 0.1755 0.02" rgba="0.5199 0.4136 0.3697 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.452 0.1755 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="2.75 0.156 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.156 0.156 0.26" rgba="0.2229 0.4196 0.2757 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1404 0.1404 0.015" rgba="0.1783 0.3357 0.2205 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.156 0.156 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="4.0155 3.35 0" euler="0 0 1.5708">
      <geom name="ent06_v0" type="box" pos="0 0.1 0.225" size="0.4845 0.3845 0.225" rgba="0.5267 0.3089 0.2343 1"/>
      <geom name="ent06_v1" type="box" pos="0 -0.3845 0.4" size="0.4845 0.1 0.4" rgba="0.4214 0.2471 0.1874 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.4" size="0.4845 0.4845 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="3.6 4.515 0" euler="0 0 3.1416">
      <geom name="ent07_v0" type="box" pos="0 0 0.575" size="0.235 0.235 0.025" rgba="0.5596 0.4462 0.3778 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.275" size="0.141 0.141 0.275" rgba="0.4476 0.357 0.3022 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.3" size="0.235 0.235 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0 0 -50" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.135 0.15" size="0.15 0.015 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent10_left" type="box" pos="-0.135 0 0.15" size="0.015 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent10_right" type="box" pos="0.135 0 0.15" size="0.015 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.285" size="0.12 0.12 0.015" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.12 0.12 0.015" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.15" size="0.15 0.15 0.15" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.15 0.15 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.6" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.15 0.015 0.15" size="0.15 0.015 0.15" rgba="0.425 0.425 0.425 1" mass="1"/>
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
    <body name="ent13" pos="0.2565 1.7 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2415 0.35" size="0.282 0.015 0.35" rgba="0.6203 0.3413 0.2639 1"/>
      <geom name="ent13_left" type="box" pos="-0.267 0 0.35" size="0.015 0.2565 0.35" rgba="0.6203 0.3413 0.2639 1"/>
      <geom name="ent13_right" type="box" pos="0.267 0 0.35" size="0.015 0.2565 0.35" rgba="0.6203 0.3413 0.2639 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.252 0.2265 0.015" rgba="0.6203 0.3413 0.2639 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.252 0.2265 0.015" rgba="0.6203 0.3413 0.2639 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.282 0.2565 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2715 0.35" size="0.282 0.015 0.35" rgba="0.5272 0.2901 0.2243 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.222 0.2265 0.015" rgba="0.4342 0.2389 0.1847 1" mass="0.5"/>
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
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.165 0.15" size="0.15 0.015 0.15" rgba="0.425 0.425 0.425 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.09 0.12 0.015" rgba="0.35 0.35 0.35 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="3.7175 4.515 0.8295" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1125 0.1125 0.2295" rgba="0.8374 0.8097 0.5775 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1125 0.1125 0.2295" rgba="0.8374 0.8097 0.5775 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.9435 1 0.7685" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.103 0.075 0.0185" rgba="0.6032 0.1579 0.3255 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.103 0.075 0.0185" rgba="0.6032 0.1579 0.3255 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.0782 2.7327 0.6075" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.039 0.073 0.0075" rgba="0.0524 0.0325 0.044 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.039 0.073 0.0075" rgba="0.0524 0.0325 0.044 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.9987 0.2633 1.2555" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0505 0.0505 0.0555" rgba="0.9505 0.9764 0.7831 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0505 0.0505 0.0555" rgba="0.9505 0.9764 0.7831 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.1275 0.65 0.945" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.054 0.0315 0.045" rgba="0.8787 0.2225 0.2775 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.054 0.0315 0.045" rgba="0.8787 0.2225 0.2775 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.9435 0.5057 0.7545" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.0805 0.0045 0.0045" rgba="0.979 0.7699 0.0405 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.0805 0.0045 0.0045" rgba="0.979 0.7699 0.0405 1"/>
    </body>
    <body name="ent21" mocap="true" pos="1.6013 0.0877 1.2055" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0655 0.0655 0.0055" rgba="0.771 0.8017 0.9654 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0655 0.0655 0.0055" rgba="0.771 0.8017 0.9654 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.3825 1.024 0.9075" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0245 0.0245 0.0075" rgba="0.7664 0.6148 0.2514 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0245 0.0245 0.0075" rgba="0.7664 0.6148 0.2514 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.3825 0.65 0.9355" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0915 0.0915 0.0355" rgba="0.2725 0.5182 0.8087 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0915 0.0915 0.0355" rgba="0.2725 0.5182 0.8087 1"/>
    </body>
    <body name="ent24" mocap="true" pos="4.1077 3.35 0.509" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.222 0.1725 0.059" rgba="0.9147 0.759 0.6197 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.222 0.1725 0.059" rgba="0.9147 0.759 0.6197 1"/>
    </body>
    <body name="ent25" mocap="true" pos="1.6013 0.2633 1.2075" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0385 0.0725 0.0075" rgba="0.0896 0.126 0.1124 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0385 0.0725 0.0075" rgba="0.0896 0.126 0.1124 1"/>
    </body>
    <body name="ent26" mocap="true" pos="4.3145 0.5057 0.782" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.082 0.082 0.032" rgba="0.294 0.5067 0.8198 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.082 0.082 0.032" rgba="0.294 0.5067 0.8198 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.3825 0.276 0.921" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.1145 0.083 0.021" rgba="0.5997 0.1465 0.3213 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.1145 0.083 0.021" rgba="0.5997 0.1465 0.3213 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.1275 1.024 0.946" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.055 0.032 0.046" rgba="0.7702 0.2411 0.1663 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.055 0.032 0.046" rgba="0.7702 0.2411 0.1663 1"/>
    </body>
    <body name="ent29" mocap="true" pos="1.1917 3.0325 0.6155" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.176 0.124 0.0155" rgba="0.3422 0.3853 0.4304 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.176 0.124 0.0155" rgba="0.3422 0.3853 0.4304 1"/>
    </body>
    <body name="ent30" mocap="true" pos="1.3 0.2633 1.205" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0835 0.005 0.005" rgba="0.98 0.8288 0.0817 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0835 0.005 0.005" rgba="0.98 0.8288 0.0817 1"/>
    </body>
    <body name="ent31" mocap="true" pos="3.9435 1.4943 0.872" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.1705 0.1465 0.122" rgba="0.6883 0.6047 0.4363 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.1705 0.1465 0.122" rgba="0.6883 0.6047 0.4363 1"/>
    </body>
    <body name="ent32" mocap="true" pos="2.0083 4.3265 0.615" euler="0 0 3.1416">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.1705 0.12 0.015" rgba="0.3842 0.4127 0.3641 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.1705 0.12 0.015" rgba="0.3842 0.4127 0.3641 1"/>
    </body>
    <body name="ent33" mocap="true" pos="0.2345 2.7327 0.605" euler="0 0 -1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.041 0.0265 0.005" rgba="0.2061 0.5686 0.7416 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.041 0.0265 0.005" rgba="0.2061 0.5686 0.7416 1"/>
    </body>
    <body name="ent34" mocap="true" pos="2.0083 3.6795 0.6155" euler="0 0 3.1416">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.1735 0.1225 0.0155" rgba="0.3616 0.3324 0.3106 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.1735 0.1225 0.0155" rgba="0.3616 0.3324 0.3106 1"/>
    </body>
    <body name="ent35" mocap="true" pos="0.1275 0.276 0.9515" euler="0 0 -1.5708">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.103 0.062 0.0515" rgba="0.6281 0.6767 0.832 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.103 0.062 0.0515" rgba="0.6281 0.6767 0.832 1"/>
    </body>
    <body name="ent36" mocap="true" pos="0.4075 1.589 0.098" euler="0 0 -1.5708">
      <geom name="ent36_box" type="box" pos="0 0 -50" size="0.0265 0.0265 0.008" rgba="0.6883 0.6021 0.1813 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 0" size="0.0265 0.0265 0.008" rgba="0.6883 0.6021 0.1813 1"/>
    </body>
    <body name="ent37" mocap="true" pos="4.3145 1 0.805" euler="0 0 1.5708">
      <geom name="ent37_box" type="box" pos="0 0 0" size="0.05 0.05 0.055" rgba="0.8447 0.8332 0.8048 1"/>
      <geom name="ent37_ell" type="ellipsoid" pos="0 0 -50" size="0.05 0.05 0.055" rgba="0.8447 0.8332 0.8048 1"/>
    </body>
    <body name="ent38" mocap="true" pos="4.3145 1.4943 0.7555" euler="0 0 1.5708">
      <geom name="ent38_box" type="box" pos="0 0 -50" size="0.065 0.065 0.0055" rgba="0.8001 0.899 0.8817 1"/>
      <geom name="ent38_ell" type="ellipsoid" pos="0 0 0" size="0.065 0.065 0.0055" rgba="0.8001 0.899 0.8817 1"/>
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
    <text name="lacma.seed" data="1"/>
    <text name="lacma.size" data="4.5 4.75"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="ArmChair"/>
    <text name="lacma.ent07" data="SideTable"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent07 spot=2"/>
    <text name="lacma.ent16" data="Book on=ent01 spot=0"/>
    <text name="lacma.ent17" data="CellPhone on=ent03 spot=5"/>
    <text name="lacma.ent18" data="Mug on=ent04 spot=1"/>
    <text name="lacma.ent19" data="AlarmClock on=ent02 spot=3"/>
    <text name="lacma.ent20" data="Pencil on=ent01 spot=1"/>
    <text name="lacma.ent21" data="CD on=ent04 spot=5"/>
    <text name="lacma.ent22" data="Watch on=ent02 spot=1"/>
    <text name="lacma.ent23" data="Bowl on=ent02 spot=0"/>
    <text name="lacma.ent24" data="Pillow on=ent06 spot=3"/>
    <text name="lacma.ent25" data="CellPhone on=ent04 spot=2"/>
    <text name="lacma.ent26" data="Bowl on=ent01 spot=4"/>
    <text name="lacma.ent27" data="Book on=ent02 spot=2"/>
    <text name="lacma.ent28" data="AlarmClock on=ent02 spot=4"/>
    <text name="lacma.ent29" data="Laptop on=ent00 spot=1"/>
    <text name="lacma.ent30" data="Pencil on=ent04 spot=0"/>
    <text name="lacma.ent31" data="Box on=ent01 spot=2"/>
    <text name="lacma.ent32" data="Laptop on=ent00 spot=4"/>
    <text name="lacma.ent33" data="CreditCard on=ent03 spot=3"/>
    <text name="lacma.ent34" data="Laptop on=ent00 spot=2"/>
    <text name="lacma.ent35" data="TissueBox on=ent02 spot=5"/>
    <text name="lacma.ent36" data="Watch on=ent13 spot=1"/>
    <text name="lacma.ent37" data="Mug on=ent01 spot=3"/>
    <text name="lacma.ent38" data="CD on=ent01 spot=5"/>
  </custom>
  <keyframe>
    <key name="start" qpos="3 3.75 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
