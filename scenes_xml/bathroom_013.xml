<mujoco model="bathroom_013">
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
    <geom name="floor" type="plane" pos="1.5 1.875 0" size="0 0 0.05" rgba="0.7896 0.8483 0.8764 1"/>
    <geom name="wall_s" type="box" pos="1.5 -0.05 1.3" size="1.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8423 0.8208 0.8374 1"/>
    <geom name="wall_n" type="box" pos="1.5 3.8 1.3" size="1.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8423 0.8208 0.8374 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.8423 0.8208 0.8374 1"/>
    <geom name="wall_e" type="box" pos="3.05 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.8423 0.8208 0.8374 1"/>
    <geom name="ceiling" type="box" pos="1.5 1.875 2.65" size="1.6 1.975 0.05" group="1" rgba="0.8844 0.8618 0.8792 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.341 1.6 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1314 0.241 0.21" rgba="0.98 0.98 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.241 0.375" size="0.219 0.1 0.375" rgba="0.784 0.784 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.219 0.341 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="1.45 0.3045 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.442 0.3045 0.4" rgba="0.7911 0.8911 0.9655 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2445 0.46" size="0.442 0.06 0.46" rgba="0.6329 0.7129 0.7724 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.442 0.3045 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.6285 1.5 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.743 0.3715 0.075" rgba="0.9067 0.98 0.9744 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.3215 0.275" size="0.743 0.05 0.275" rgba="0.7254 0.784 0.7796 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.743 0.3715 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.8 3.4745 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.6485 0.2755 0.44" rgba="0.7632 0.6825 0.7979 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.6485 0.2755 0.02" rgba="0.6106 0.546 0.6383 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.6485 0.2755 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.1635 2.15 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1635 0.1635 0.26" rgba="0.3745 0.3668 0.3777 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1472 0.1472 0.015" rgba="0.2996 0.2934 0.3022 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1635 0.1635 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="2.5 0.0685 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 -0.0485 0.85" size="0.229 0.02 0.25" rgba="0.6441 0.638 0.7368 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.229 0.0685 0.02" rgba="0.5153 0.5104 0.5894 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.229 0.0685 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="2.8285 3.05 0" euler="0 0 1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.4405 0.1715 0.58" rgba="0.7074 0.5331 0.4743 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.4405 0.1715 0.02" rgba="0.5659 0.4265 0.3795 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.4405 0.1715 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="2.05 3.488 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.247 0.425" size="0.3145 0.015 0.425" rgba="0.5689 0.5137 0.4235 1"/>
      <geom name="ent10_left" type="box" pos="-0.2995 0 0.425" size="0.015 0.262 0.425" rgba="0.5689 0.5137 0.4235 1"/>
      <geom name="ent10_right" type="box" pos="0.2995 0 0.425" size="0.015 0.262 0.425" rgba="0.5689 0.5137 0.4235 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2845 0.232 0.015" rgba="0.5689 0.5137 0.4235 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2845 0.232 0.015" rgba="0.5689 0.5137 0.4235 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.3145 0.262 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3145 0.262 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.56" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3145 0.015 0.425" size="0.3145 0.015 0.425" rgba="0.4836 0.4366 0.36 1" mass="1"/>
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
    <body name="ent13" pos="0.2225 2.9 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2075 0.35" size="0.2445 0.015 0.35" rgba="0.6153 0.3673 0.2319 1"/>
      <geom name="ent13_left" type="box" pos="-0.2295 0 0.35" size="0.015 0.2225 0.35" rgba="0.6153 0.3673 0.2319 1"/>
      <geom name="ent13_right" type="box" pos="0.2295 0 0.35" size="0.015 0.2225 0.35" rgba="0.6153 0.3673 0.2319 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2145 0.1925 0.015" rgba="0.6153 0.3673 0.2319 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2145 0.1925 0.015" rgba="0.6153 0.3673 0.2319 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2445 0.2225 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2375 0.35" size="0.2445 0.015 0.35" rgba="0.523 0.3122 0.1971 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.1845 0.1925 0.015" rgba="0.4307 0.2571 0.1623 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="1.45 0.2423 0.961" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.043 0.107 0.161" rgba="0.7284 0.7383 0.7362 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.043 0.107 0.161" rgba="0.7284 0.7383 0.7362 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.4178 1.0047 0.165" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.045 0.03 0.015" rgba="0.9324 0.7678 0.7816 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.045 0.03 0.015" rgba="0.9324 0.7678 0.7816 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.4178 1.9953 0.16" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.124 0.124 0.01" rgba="0.6217 0.3074 0.6035 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.124 0.124 0.01" rgba="0.6217 0.3074 0.6035 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.2323 3.6122 0.9705" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.0505 0.0505 0.0505" rgba="0.98 0.921 0.98 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.0505 0.0505 0.0505" rgba="0.98 0.921 0.98 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.6017 1.6657 0.538" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.038 0.038 0.118" rgba="0.1637 0.5377 0.8408 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.038 0.038 0.118" rgba="0.1637 0.5377 0.8408 1"/>
    </body>
    <body name="ent20" mocap="true" pos="2.4618 0.0685 1.274" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.153 0.0255 0.204" rgba="0.3569 0.6049 0.9078 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.153 0.0255 0.204" rgba="0.3569 0.6049 0.9078 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.2803 1.5343 0.5825" euler="0 0 -1.5708">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.065 0.065 0.1625" rgba="0.1987 0.5528 0.3541 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.065 0.065 0.1625" rgba="0.1987 0.5528 0.3541 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.7428 2.7563 1.323" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0395 0.0395 0.123" rgba="0.1977 0.4958 0.9123 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0395 0.0395 0.123" rgba="0.1977 0.4958 0.9123 1"/>
    </body>
    <body name="ent23" mocap="true" pos="1.2323 3.3368 1.017" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0375 0.0375 0.097" rgba="0.3472 0.6326 0.3511 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0375 0.0375 0.097" rgba="0.3472 0.6326 0.3511 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.3677 3.3368 0.936" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.048 0.032 0.016" rgba="0.9701 0.7185 0.8539 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.048 0.032 0.016" rgba="0.9701 0.7185 0.8539 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.8 3.6122 0.967" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.094 0.0565 0.047" rgba="0.6151 0.8111 0.824 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.094 0.0565 0.047" rgba="0.6151 0.8111 0.824 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.2803 1.6657 0.5395" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.038 0.038 0.1195" rgba="0.2078 0.4318 0.8685 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.038 0.038 0.1195" rgba="0.2078 0.4318 0.8685 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.8 3.3368 0.931" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.136 0.136 0.011" rgba="0.4703 0.2845 0.5963 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.136 0.136 0.011" rgba="0.4703 0.2845 0.5963 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.9142 3.3437 1.254" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.1075 0.0645 0.054" rgba="0.6056 0.7528 0.7975 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.1075 0.0645 0.054" rgba="0.6056 0.7528 0.7975 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2.7428 3.3437 1.3255" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.04 0.04 0.1255" rgba="0.1412 0.516 0.8455 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.04 0.04 0.1255" rgba="0.1412 0.516 0.8455 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0 0 -50" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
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
    <text name="lacma.seed" data="13"/>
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
    <text name="lacma.ent15" data="Faucet on=ent01 spot=3"/>
    <text name="lacma.ent16" data="SoapBar on=ent02 spot=1"/>
    <text name="lacma.ent17" data="Cloth on=ent02 spot=2"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent03 spot=4"/>
    <text name="lacma.ent19" data="SprayBottle on=ent00 spot=0"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=0"/>
    <text name="lacma.ent21" data="ScrubBrush on=ent00 spot=5"/>
    <text name="lacma.ent22" data="SprayBottle on=ent06 spot=1"/>
    <text name="lacma.ent23" data="SoapBottle on=ent03 spot=1"/>
    <text name="lacma.ent24" data="SoapBar on=ent03 spot=2"/>
    <text name="lacma.ent25" data="TissueBox on=ent03 spot=3"/>
    <text name="lacma.ent26" data="SprayBottle on=ent00 spot=4"/>
    <text name="lacma.ent27" data="Cloth on=ent03 spot=0"/>
    <text name="lacma.ent28" data="TissueBox on=ent06 spot=5"/>
    <text name="lacma.ent29" data="SprayBottle on=ent06 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2 2.5 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
