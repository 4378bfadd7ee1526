<mujoco model="kitchen_004">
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
    <light name="sun" directional="true" pos="2.625 3.125 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.625 3.125 0" size="0 0 0.05" rgba="0.759 0.6361 0.6207 1"/>
    <geom name="wall_s" type="box" pos="2.625 -0.05 1.3" size="2.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.9107 0.8425 0.8403 1"/>
    <geom name="wall_n" type="box" pos="2.625 6.3 1.3" size="2.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.9107 0.8425 0.8403 1"/>
    <geom name="wall_w" type="box" pos="-0.05 3.125 1.3" size="0.05 3.125 1.3" contype="0" conaffinity="1" rgba="0.9107 0.8425 0.8403 1"/>
    <geom name="wall_e" type="box" pos="5.3 3.125 1.3" size="0.05 3.125 1.3" contype="0" conaffinity="1" rgba="0.9107 0.8425 0.8403 1"/>
    <geom name="ceiling" type="box" pos="2.625 3.125 2.65" size="2.725 3.225 0.05" group="1" rgba="0.9562 0.8846 0.8823 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.1 0.2835 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="0.5485 0.2835 0.44" rgba="0.817 0.6828 0.6579 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="0.5485 0.2835 0.02" rgba="0.6536 0.5462 0.5263 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="0.5485 0.2835 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="2.5 5.945 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.443 0.305 0.4" rgba="0.9028 0.8698 0.9156 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.245 0.46" size="0.443 0.06 0.46" rgba="0.7222 0.6958 0.7325 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.443 0.305 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="4.9565 5.05 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.3785 0.2935 0.45" rgba="0.2005 0.2225 0.2428 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.3485 0.2635 0.01" rgba="0.1604 0.178 0.1942 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.3785 0.2935 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.3085 4.4 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.287 0.3085 0.44" rgba="0.8337 0.8099 0.6711 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.287 0.3085 0.02" rgba="0.6669 0.6479 0.5369 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.287 0.3085 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.25 2.15 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.6165 0.3965 0.025" rgba="0.4788 0.3108 0.2262 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.3699 0.2379 0.355" rgba="0.3831 0.2486 0.1809 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.6165 0.3965 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.199 1.15 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.199 0.199 0.26" rgba="0.2858 0.3045 0.2956 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1791 0.1791 0.015" rgba="0.2286 0.2436 0.2364 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.199 0.199 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="4.7 0.154 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.396 0.154 0.58" rgba="0.6964 0.5373 0.4966 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.396 0.154 0.02" rgba="0.5571 0.4299 0.3973 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.396 0.154 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="4.8595 3.2 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.3755 0.9" size="0.434 0.015 0.9" rgba="0.9304 0.8949 0.9223 1"/>
      <geom name="ent10_left" type="box" pos="-0.419 0 0.9" size="0.015 0.3905 0.9" rgba="0.9304 0.8949 0.9223 1"/>
      <geom name="ent10_right" type="box" pos="0.419 0 0.9" size="0.015 0.3905 0.9" rgba="0.9304 0.8949 0.9223 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.404 0.3605 0.015" rgba="0.9304 0.8949 0.9223 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.404 0.3605 0.015" rgba="0.9304 0.8949 0.9223 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.434 0.3905 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.434 0.3905 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="44.74" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.434 0.015 0.9" size="0.434 0.015 0.9" rgba="0.7909 0.7606 0.784 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="0.1985 3.4055 0.92" euler="0 0 -1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.1835 0.16" size="0.2725 0.015 0.16" rgba="0.1215 0.2019 0.1725 1"/>
      <geom name="ent11_left" type="box" pos="-0.2575 0 0.16" size="0.015 0.1985 0.16" rgba="0.1215 0.2019 0.1725 1"/>
      <geom name="ent11_right" type="box" pos="0.2575 0 0.16" size="0.015 0.1985 0.16" rgba="0.1215 0.2019 0.1725 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.2425 0.1685 0.015" rgba="0.1215 0.2019 0.1725 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2425 0.1685 0.015" rgba="0.1215 0.2019 0.1725 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.2725 0.1985 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2725 0.1985 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.93" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2725 0.015 0.16" size="0.2725 0.015 0.16" rgba="0.1032 0.1717 0.1466 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="1.2 0.2145 0" euler="0 0 0">
      <geom name="ent12_back" type="box" pos="0 -0.1995 0.425" size="0.2575 0.015 0.425" rgba="0.6123 0.421 0.3319 1"/>
      <geom name="ent12_left" type="box" pos="-0.2425 0 0.425" size="0.015 0.2145 0.425" rgba="0.6123 0.421 0.3319 1"/>
      <geom name="ent12_right" type="box" pos="0.2425 0 0.425" size="0.015 0.2145 0.425" rgba="0.6123 0.421 0.3319 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.2275 0.1845 0.015" rgba="0.6123 0.421 0.3319 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.2275 0.1845 0.015" rgba="0.6123 0.421 0.3319 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.2575 0.2145 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.2575 0.2145 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="41.73" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.2575 0.015 0.425" size="0.2575 0.015 0.425" rgba="0.5205 0.3579 0.2821 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="5.0365 5.9 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.1985 0.35" size="0.235 0.015 0.35" rgba="0.5337 0.4913 0.2824 1"/>
      <geom name="ent13_left" type="box" pos="-0.22 0 0.35" size="0.015 0.2135 0.35" rgba="0.5337 0.4913 0.2824 1"/>
      <geom name="ent13_right" type="box" pos="0.22 0 0.35" size="0.015 0.2135 0.35" rgba="0.5337 0.4913 0.2824 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.205 0.1835 0.015" rgba="0.5337 0.4913 0.2824 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.205 0.1835 0.015" rgba="0.5337 0.4913 0.2824 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.235 0.2135 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2285 0.35" size="0.235 0.015 0.35" rgba="0.4536 0.4176 0.24 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.175 0.1835 0.015" rgba="0.3736 0.3439 0.1976 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="2.5 6.0075 0.9355" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.036 0.09 0.1355" rgba="0.7587 0.7391 0.8098 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.036 0.09 0.1355" rgba="0.7587 0.7391 0.8098 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.839 1.9518 0.8005" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.0405 0.0405 0.0405" rgba="0.7554 0.0258 0.082 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.0405 0.0405 0.0405" rgba="0.7554 0.0258 0.082 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.7343 0.4252 0.9555" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.091 0.091 0.0355" rgba="0.2667 0.4403 0.8666 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.091 0.091 0.0355" rgba="0.2667 0.4403 0.8666 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.0483 0.3067 0.084" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.049 0.049 0.054" rgba="0.9528 0.9049 0.9277 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.049 0.049 0.054" rgba="0.9528 0.9049 0.9277 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.3085 4.6145 0.931" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.1635 0.022 0.011" rgba="0.7515 0.6894 0.8246 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.1635 0.022 0.011" rgba="0.7515 0.6894 0.8246 1"/>
    </body>
    <body name="ent20" mocap="true" pos="4.7 0.077 1.236" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0515 0.036 0.036" rgba="0.5351 0.4993 0.3105 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0515 0.036 0.036" rgba="0.5351 0.4993 0.3105 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.1 0.4252 0.935" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.124 0.124 0.015" rgba="0.9384 0.8788 0.9561 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.124 0.124 0.015" rgba="0.9384 0.8788 0.9561 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.7343 0.1418 0.949" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.024 0.024 0.029" rgba="0.9495 0.912 0.8314 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.024 0.024 0.029" rgba="0.9495 0.912 0.8314 1"/>
    </body>
    <body name="ent23" mocap="true" pos="4.8247 5.2823 1.0315" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.1015 0.081 0.1115" rgba="0.5739 0.5818 0.7121 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.1015 0.081 0.1115" rgba="0.5739 0.5818 0.7121 1"/>
    </body>
    <body name="ent24" mocap="true" pos="3.4657 0.1418 0.93" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.1475 0.0395 0.01" rgba="0.1757 0.1981 0.1259 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.1475 0.0395 0.01" rgba="0.1757 0.1981 0.1259 1"/>
    </body>
    <body name="ent25" mocap="true" pos="3.25 2.3482 0.821" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.1275 0.061 0.061" rgba="0.8497 0.5832 0.367 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.1275 0.061 0.061" rgba="0.8497 0.5832 0.367 1"/>
    </body>
    <body name="ent26" mocap="true" pos="1.3517 0.1223 0.085" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0365 0.0365 0.055" rgba="0.6557 0.8278 0.8809 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0365 0.0365 0.055" rgba="0.6557 0.8278 0.8809 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.3085 4.1855 0.93" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.153 0.041 0.01" rgba="0.1485 0.2297 0.245 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.153 0.041 0.01" rgba="0.1485 0.2297 0.245 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.3085 5.0435 1.0095" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.1295 0.1295 0.0895" rgba="0.522 0.4881 0.4889 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.1295 0.1295 0.0895" rgba="0.522 0.4881 0.4889 1"/>
    </body>
    <body name="ent29" mocap="true" pos="4.964 0.077 1.2075" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0975 0.0145 0.0075" rgba="0.8286 0.8096 0.8809 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0975 0.0145 0.0075" rgba="0.8286 0.8096 0.8809 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.4657 0.4252 0.9385" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0465 0.0325 0.0185" rgba="0.921 0.7913 0.2695 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0465 0.0325 0.0185" rgba="0.921 0.7913 0.2695 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.3085 5.4725 0.949" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.144 0.144 0.029" rgba="0.1168 0.1641 0.219 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.144 0.144 0.029" rgba="0.1168 0.1641 0.219 1"/>
    </body>
    <body name="ent32" mocap="true" pos="4.964 0.231 1.236" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.0515 0.036 0.036" rgba="0.6105 0.5194 0.251 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.0515 0.036 0.036" rgba="0.6105 0.5194 0.251 1"/>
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
    <text name="lacma.seed" data="4"/>
    <text name="lacma.size" data="5.25 6.25"/>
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
    <text name="lacma.ent15" data="Faucet on=ent01 spot=3"/>
    <text name="lacma.ent16" data="Apple on=ent04 spot=4"/>
    <text name="lacma.ent17" data="Bowl on=ent00 spot=1"/>
    <text name="lacma.ent18" data="Mug on=ent12 spot=1"/>
    <text name="lacma.ent19" data="Knife on=ent03 spot=0"/>
    <text name="lacma.ent20" data="Potato on=ent06 spot=3"/>
    <text name="lacma.ent21" data="Plate on=ent00 spot=0"/>
    <text name="lacma.ent22" data="Egg on=ent00 spot=4"/>
    <text name="lacma.ent23" data="Kettle on=ent02 spot=2"/>
    <text name="lacma.ent24" data="Spatula on=ent00 spot=5"/>
    <text name="lacma.ent25" data="Bread on=ent04 spot=0"/>
    <text name="lacma.ent26" data="Cup on=ent12 spot=5"/>
    <text name="lacma.ent27" data="Spatula on=ent03 spot=1"/>
    <text name="lacma.ent28" data="Pot on=ent03 spot=2"/>
    <text name="lacma.ent29" data="ButterKnife on=ent06 spot=5"/>
    <text name="lacma.ent30" data="DishSponge on=ent00 spot=2"/>
    <text name="lacma.ent31" data="Pan on=ent03 spot=4"/>
    <text name="lacma.ent32" data="Potato on=ent06 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="3 1 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
