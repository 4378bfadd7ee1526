<mujoco model="bathroom_008">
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
    <light name="sun" directional="true" pos="1.75 1.875 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.75 1.875 0" size="0 0 0.05" rgba="0.7762 0.7506 0.8113 1"/>
    <geom name="wall_s" type="box" pos="1.75 -0.05 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8396 0.8057 0.8126 1"/>
    <geom name="wall_n" type="box" pos="1.75 3.8 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8396 0.8057 0.8126 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.8396 0.8057 0.8126 1"/>
    <geom name="wall_e" type="box" pos="3.55 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.8396 0.8057 0.8126 1"/>
    <geom name="ceiling" type="box" pos="1.75 1.875 2.65" size="1.85 1.975 0.05" group="1" rgba="0.8816 0.846 0.8532 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="1.5 0.3825 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1476 0.2825 0.21" rgba="0.913 0.935 0.9746 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.2825 0.375" size="0.246 0.1 0.375" rgba="0.7304 0.748 0.7797 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.246 0.3825 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="1.15 3.3975 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.5115 0.3525 0.4" rgba="0.8827 0.835 0.9792 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2925 0.46" size="0.5115 0.06 0.46" rgba="0.7061 0.668 0.7834 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.5115 0.3525 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3.0965 1 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.807 0.4035 0.075" rgba="0.98 0.8843 0.9552 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.3535 0.275" size="0.807 0.05 0.275" rgba="0.784 0.7074 0.7641 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.807 0.4035 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="3.2045 2.5 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.6125 0.2955 0.44" rgba="0.794 0.8101 0.6692 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.6125 0.2955 0.02" rgba="0.6352 0.6481 0.5353 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.6125 0.2955 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3 3.5935 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1565 0.1565 0.26" rgba="0.3278 0.2886 0.3719 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1409 0.1409 0.015" rgba="0.2622 0.2308 0.2975 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1565 0.1565 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.052 2.65 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 -0.032 0.85" size="0.174 0.02 0.25" rgba="0.6362 0.7093 0.6946 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.174 0.052 0.02" rgba="0.509 0.5674 0.5557 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.174 0.052 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="2.15 3.581 0" euler="0 0 3.1416">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.4345 0.169 0.58" rgba="0.6189 0.6164 0.357 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.4345 0.169 0.02" rgba="0.4951 0.4931 0.2856 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.4345 0.169 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.2645 0.55 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.2495 0.425" size="0.3175 0.015 0.425" rgba="0.5858 0.5438 0.3912 1"/>
      <geom name="ent10_left" type="box" pos="-0.3025 0 0.425" size="0.015 0.2645 0.425" rgba="0.5858 0.5438 0.3912 1"/>
      <geom name="ent10_right" type="box" pos="0.3025 0 0.425" size="0.015 0.2645 0.425" rgba="0.5858 0.5438 0.3912 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2875 0.2345 0.015" rgba="0.5858 0.5438 0.3912 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2875 0.2345 0.015" rgba="0.5858 0.5438 0.3912 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.3175 0.2645 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3175 0.2645 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3175 0.015 0.425" size="0.3175 0.015 0.425" rgba="0.498 0.4622 0.3325 1"/>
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
    <body name="ent13" pos="0.226 1.4 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.211 0.35" size="0.2485 0.015 0.35" rgba="0.4851 0.4181 0.3651 1"/>
      <geom name="ent13_left" type="box" pos="-0.2335 0 0.35" size="0.015 0.226 0.35" rgba="0.4851 0.4181 0.3651 1"/>
      <geom name="ent13_right" type="box" pos="0.2335 0 0.35" size="0.015 0.226 0.35" rgba="0.4851 0.4181 0.3651 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2185 0.196 0.015" rgba="0.4851 0.4181 0.3651 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2185 0.196 0.015" rgba="0.4851 0.4181 0.3651 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2485 0.226 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.241 0.35" size="0.2485 0.015 0.35" rgba="0.4124 0.3554 0.3103 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.1885 0.196 0.015" rgba="0.3396 0.2927 0.2556 1"/>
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
    <body name="ent15" mocap="true" pos="0.7585 3.63 0.9455" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.039 0.097 0.1455" rgba="0.7573 0.6765 0.8285 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.039 0.097 0.1455" rgba="0.7573 0.6765 0.8285 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.15 3.165 0.815" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.045 0.03 0.015" rgba="0.9645 0.7468 0.8293 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.045 0.03 0.015" rgba="0.9645 0.7468 0.8293 1"/>
    </body>
    <body name="ent17" mocap="true" pos="3.38 1.687 0.1605" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.1315 0.1315 0.0105" rgba="0.6097 0.2493 0.6486 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.1315 0.1315 0.0105" rgba="0.6097 0.2493 0.6486 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.8355 3.532 1.2575" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.0575 0.0575 0.0575" rgba="0.98 0.98 0.8913 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.0575 0.0575 0.0575" rgba="0.98 0.98 0.8913 1"/>
    </body>
    <body name="ent19" mocap="true" pos="1.4024 0.615 0.5525" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.0425 0.0425 0.1325" rgba="0.205 0.5548 0.8418 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.0425 0.0425 0.1325" rgba="0.205 0.5548 0.8418 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.054 2.65 1.2645" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.146 0.0245 0.1945" rgba="0.246 0.601 0.7767 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.146 0.0245 0.1945" rgba="0.246 0.601 0.7767 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.4645 3.532 1.324" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0395 0.0395 0.124" rgba="0.2465 0.4203 0.857 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0395 0.0395 0.124" rgba="0.2465 0.4203 0.857 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.38 2.0075 0.9415" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0535 0.0375 0.0215" rgba="0.8962 0.804 0.1771 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0535 0.0375 0.0215" rgba="0.8962 0.804 0.1771 1"/>
    </body>
    <body name="ent23" mocap="true" pos="1.5976 0.15 0.477" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.057 0.057 0.057" rgba="0.98 0.98 0.98 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.057 0.057 0.057" rgba="0.98 0.98 0.98 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.4024 0.15 0.476" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.056 0.056 0.056" rgba="0.98 0.9624 0.98 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.056 0.056 0.056" rgba="0.98 0.9624 0.98 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.054 2.526 1.2775" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.1555 0.026 0.2075" rgba="0.2362 0.6173 0.7813 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.1555 0.026 0.2075" rgba="0.2362 0.6173 0.7813 1"/>
    </body>
    <body name="ent26" mocap="true" pos="1.8355 3.63 1.21" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.124 0.124 0.01" rgba="0.5942 0.365 0.6616 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.124 0.124 0.01" rgba="0.5942 0.365 0.6616 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.05 2.65 1.254" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.138 0.023 0.184" rgba="0.2218 0.5348 0.8123 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.138 0.023 0.184" rgba="0.2218 0.5348 0.8123 1"/>
    </body>
    <body name="ent28" mocap="true" pos="3.029 2.5 0.975" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.11 0.066 0.055" rgba="0.6439 0.7986 0.903 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.11 0.066 0.055" rgba="0.6439 0.7986 0.903 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2.4645 3.63 1.2545" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.109 0.0655 0.0545" rgba="0.6025 0.7453 0.8689 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.109 0.0655 0.0545" rgba="0.6025 0.7453 0.8689 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.38 2.5 0.9695" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0985 0.059 0.0495" rgba="0.6622 0.8145 0.8578 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0985 0.059 0.0495" rgba="0.6622 0.8145 0.8578 1"/>
    </body>
    <body name="ent31" mocap="true" pos="3.38 2.9925 0.9715" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.0515 0.0515 0.0515" rgba="0.98 0.9629 0.98 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.0515 0.0515 0.0515" rgba="0.98 0.9629 0.98 1"/>
    </body>
    <body name="ent32" mocap="true" pos="2.813 0.313 0.361" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.0705 0.0705 0.211" rgba="0.519 0.2546 0.1679 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.0705 0.0705 0.211" rgba="0.519 0.2546 0.1679 1"/>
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
    <text name="lacma.seed" data="8"/>
    <text name="lacma.size" data="3.5 3.75"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent06" data="Shelf"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=5"/>
    <text name="lacma.ent16" data="SoapBar on=ent01 spot=0"/>
    <text name="lacma.ent17" data="Cloth on=ent02 spot=5"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent06 spot=2"/>
    <text name="lacma.ent19" data="SprayBottle on=ent00 spot=1"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=0"/>
    <text name="lacma.ent21" data="SprayBottle on=ent06 spot=1"/>
    <text name="lacma.ent22" data="DishSponge on=ent03 spot=4"/>
    <text name="lacma.ent23" data="ToiletPaper on=ent00 spot=5"/>
    <text name="lacma.ent24" data="ToiletPaper on=ent00 spot=4"/>
    <text name="lacma.ent25" data="HandTowel on=ent05 spot=2"/>
    <text name="lacma.ent26" data="Cloth on=ent06 spot=5"/>
    <text name="lacma.ent27" data="HandTowel on=ent05 spot=3"/>
    <text name="lacma.ent28" data="TissueBox on=ent03 spot=0"/>
    <text name="lacma.ent29" data="TissueBox on=ent06 spot=4"/>
    <text name="lacma.ent30" data="TissueBox on=ent03 spot=3"/>
    <text name="lacma.ent31" data="ToiletPaper on=ent03 spot=5"/>
    <text name="lacma.ent32" data="Plunger on=ent02 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.5 2.25 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
