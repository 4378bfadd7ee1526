<mujoco model="kitchen_046">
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
    <light name="sun" directional="true" pos="2.5 2.5 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.5 2.5 0" size="0 0 0.05" rgba="0.6583 0.7199 0.6708 1"/>
    <geom name="wall_s" type="box" pos="2.5 -0.05 1.3" size="2.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8405 0.8024 0.768 1"/>
    <geom name="wall_n" type="box" pos="2.5 5.05 1.3" size="2.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8405 0.8024 0.768 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.5 1.3" size="0.05 2.5 1.3" contype="0" conaffinity="1" rgba="0.8405 0.8024 0.768 1"/>
    <geom name="wall_e" type="box" pos="5.05 2.5 1.3" size="0.05 2.5 1.3" contype="0" conaffinity="1" rgba="0.8405 0.8024 0.768 1"/>
    <geom name="ceiling" type="box" pos="2.5 2.5 2.65" size="2.6 2.6 0.05" group="1" rgba="0.8826 0.8426 0.8064 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.322 2.5 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="0.8595 0.322 0.44" rgba="0.8529 0.7621 0.7015 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="0.8595 0.322 0.02" rgba="0.6823 0.6097 0.5612 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="0.8595 0.322 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="4.6745 2.75 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.472 0.3255 0.4" rgba="0.8171 0.9432 0.8286 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2655 0.46" size="0.472 0.06 0.46" rgba="0.6537 0.7545 0.6629 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.472 0.3255 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3.4 4.697 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.391 0.303 0.45" rgba="0.1459 0.2362 0.1798 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.361 0.273 0.01" rgba="0.1167 0.1889 0.1438 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.391 0.303 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2.05 4.681 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.8645 0.319 0.44" rgba="0.7012 0.8318 0.7533 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.8645 0.319 0.02" rgba="0.561 0.6655 0.6026 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.8645 0.319 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.1 2.7 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.6005 0.386 0.025" rgba="0.5183 0.4256 0.1321 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.3603 0.2316 0.355" rgba="0.4147 0.3405 0.1056 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.6005 0.386 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="4.45 0.194 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.194 0.194 0.26" rgba="0.324 0.3962 0.3706 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1746 0.1746 0.015" rgba="0.2592 0.317 0.2965 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.194 0.194 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.1605 4 0" euler="0 0 -1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.413 0.1605 0.58" rgba="0.629 0.5608 0.3528 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.413 0.1605 0.02" rgba="0.5032 0.4486 0.2822 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.413 0.1605 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.3295 0.8 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.3145 0.9" size="0.366 0.015 0.9" rgba="0.87 0.9007 0.8696 1"/>
      <geom name="ent10_left" type="box" pos="-0.351 0 0.9" size="0.015 0.3295 0.9" rgba="0.87 0.9007 0.8696 1"/>
      <geom name="ent10_right" type="box" pos="0.351 0 0.9" size="0.015 0.3295 0.9" rgba="0.87 0.9007 0.8696 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.336 0.2995 0.015" rgba="0.87 0.9007 0.8696 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.336 0.2995 0.015" rgba="0.87 0.9007 0.8696 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.366 0.3295 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.366 0.3295 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="43.43" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.366 0.015 0.9" size="0.366 0.015 0.9" rgba="0.7395 0.7656 0.7392 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="0.192 1.925 0.92" euler="0 0 -1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.177 0.16" size="0.2645 0.015 0.16" rgba="0.1475 0.1264 0.1827 1"/>
      <geom name="ent11_left" type="box" pos="-0.2495 0 0.16" size="0.015 0.192 0.16" rgba="0.1475 0.1264 0.1827 1"/>
      <geom name="ent11_right" type="box" pos="0.2495 0 0.16" size="0.015 0.192 0.16" rgba="0.1475 0.1264 0.1827 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.2345 0.162 0.015" rgba="0.1475 0.1264 0.1827 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2345 0.162 0.015" rgba="0.1475 0.1264 0.1827 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.2645 0.192 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2645 0.192 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.82" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2645 0.015 0.16" size="0.2645 0.015 0.16" rgba="0.1254 0.1074 0.1553 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="4.3 4.7645 0" euler="0 0 3.1416">
      <geom name="ent12_back" type="box" pos="0 -0.2205 0.425" size="0.2825 0.015 0.425" rgba="0.6485 0.5618 0.3664 1"/>
      <geom name="ent12_left" type="box" pos="-0.2675 0 0.425" size="0.015 0.2355 0.425" rgba="0.6485 0.5618 0.3664 1"/>
      <geom name="ent12_right" type="box" pos="0.2675 0 0.425" size="0.015 0.2355 0.425" rgba="0.6485 0.5618 0.3664 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.2525 0.2055 0.015" rgba="0.6485 0.5618 0.3664 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.2525 0.2055 0.015" rgba="0.6485 0.5618 0.3664 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.2825 0.2355 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.2825 0.2355 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="42.07" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.2825 0.015 0.425" size="0.2825 0.015 0.425" rgba="0.5513 0.4775 0.3115 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="3.3 0.2405 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.2255 0.35" size="0.2645 0.015 0.35" rgba="0.5624 0.4903 0.3749 1"/>
      <geom name="ent13_left" type="box" pos="-0.2495 0 0.35" size="0.015 0.2405 0.35" rgba="0.5624 0.4903 0.3749 1"/>
      <geom name="ent13_right" type="box" pos="0.2495 0 0.35" size="0.015 0.2405 0.35" rgba="0.5624 0.4903 0.3749 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2345 0.2105 0.015" rgba="0.5624 0.4903 0.3749 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2345 0.2105 0.015" rgba="0.5624 0.4903 0.3749 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2645 0.2405 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2555 0.35" size="0.2645 0.015 0.35" rgba="0.478 0.4168 0.3187 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2045 0.2105 0.015" rgba="0.3937 0.3432 0.2624 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="4.7473 2.4353 0.941" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0375 0.094 0.141" rgba="0.6889 0.7507 0.7543 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0375 0.094 0.141" rgba="0.6889 0.7507 0.7543 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.2408 4.2753 1.238" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.038 0.038 0.038" rgba="0.8239 0.081 0.0435 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.038 0.038 0.038" rgba="0.8239 0.081 0.0435 1"/>
    </body>
    <body name="ent17" mocap="true" pos="3.293 2.7 0.7965" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.094 0.094 0.0365" rgba="0.265 0.5003 0.7947 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.094 0.094 0.0365" rgba="0.265 0.5003 0.7947 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.293 3.1003 0.818" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0525 0.0525 0.058" rgba="0.8321 0.8497 0.8571 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0525 0.0525 0.058" rgba="0.8321 0.8497 0.8571 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.907 2.7 0.77" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.149 0.02 0.01" rgba="0.699 0.6589 0.6737 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.149 0.02 0.01" rgba="0.699 0.6589 0.6737 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.161 2.5 0.952" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.046 0.032 0.032" rgba="0.6348 0.4921 0.2576 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.046 0.032 0.032" rgba="0.6348 0.4921 0.2576 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.6263 4.8405 0.935" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.125 0.125 0.015" rgba="0.9455 0.8896 0.9366 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.125 0.125 0.015" rgba="0.9455 0.8896 0.9366 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.05 4.5215 0.9495" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0245 0.0245 0.0295" rgba="0.8993 0.8945 0.7843 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0245 0.0245 0.0295" rgba="0.8993 0.8945 0.7843 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.2408 4 1.2095" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.142 0.019 0.0095" rgba="0.6709 0.7397 0.8235 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.142 0.019 0.0095" rgba="0.6709 0.7397 0.8235 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.2408 3.7247 1.2385" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0385 0.0385 0.0385" rgba="0.8357 0.0474 0.1682 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0385 0.0385 0.0385" rgba="0.8357 0.0474 0.1682 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.6263 4.5215 0.952" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.082 0.082 0.032" rgba="0.358 0.57 0.7754 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.082 0.082 0.032" rgba="0.358 0.57 0.7754 1"/>
    </body>
    <body name="ent26" mocap="true" pos="4.1317 4.8673 0.0925" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0415 0.0415 0.0625" rgba="0.6476 0.9171 0.98 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0415 0.0415 0.0625" rgba="0.6476 0.9171 0.98 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.0802 4.2753 1.2855" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.033 0.033 0.0855" rgba="0.4714 0.7168 0.4784 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.033 0.033 0.0855" rgba="0.4714 0.7168 0.4784 1"/>
    </body>
    <body name="ent28" mocap="true" pos="1.4737 4.8405 0.952" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0455 0.032 0.032" rgba="0.5683 0.4849 0.246 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0455 0.032 0.032" rgba="0.5683 0.4849 0.246 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0 0 -50" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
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
    <text name="lacma.room_type" data="kitchen"/>
    <text name="lacma.seed" data="46"/>
    <text name="lacma.size" data="5 5"/>
    <text name="lacma.ent00" data="CounterTop"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="StoveBurner"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="DiningTable"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="Shelf"/>
    <text name="lacma.ent10" data="Fridge"/>
    <text name="lacma.ent11" data="Microwave"/>
    <text name="lacma.ent12" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=4"/>
    <text name="lacma.ent16" data="Apple on=ent06 spot=1"/>
    <text name="lacma.ent17" data="Bowl on=ent04 spot=3"/>
    <text name="lacma.ent18" data="Mug on=ent04 spot=5"/>
    <text name="lacma.ent19" data="Knife on=ent04 spot=0"/>
    <text name="lacma.ent20" data="Potato on=ent00 spot=3"/>
    <text name="lacma.ent21" data="Plate on=ent03 spot=4"/>
    <text name="lacma.ent22" data="Egg on=ent03 spot=0"/>
    <text name="lacma.ent23" data="Knife on=ent06 spot=0"/>
    <text name="lacma.ent24" data="Apple on=ent06 spot=2"/>
    <text name="lacma.ent25" data="Bowl on=ent03 spot=1"/>
    <text name="lacma.ent26" data="Cup on=ent12 spot=5"/>
    <text name="lacma.ent27" data="SoapBottle on=ent06 spot=4"/>
    <text name="lacma.ent28" data="Potato on=ent03 spot=5"/>
  </custom>
  <keyframe>
    <key name="start" qpos="3.75 1.5 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
