<mujoco model="kitchen_020">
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
    <light name="sun" directional="true" pos="2.875 2.25 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.875 2.25 0" size="0 0 0.05" rgba="0.6998 0.6433 0.614 1"/>
    <geom name="wall_s" type="box" pos="2.875 -0.05 1.3" size="2.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8926 0.8949 0.8249 1"/>
    <geom name="wall_n" type="box" pos="2.875 4.55 1.3" size="2.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8926 0.8949 0.8249 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.25 1.3" size="0.05 2.25 1.3" contype="0" conaffinity="1" rgba="0.8926 0.8949 0.8249 1"/>
    <geom name="wall_e" type="box" pos="5.8 2.25 1.3" size="0.05 2.25 1.3" contype="0" conaffinity="1" rgba="0.8926 0.8949 0.8249 1"/>
    <geom name="ceiling" type="box" pos="2.875 2.25 2.65" size="2.975 2.35 0.05" group="1" rgba="0.9373 0.9397 0.8662 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.7 0.282 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="0.618 0.282 0.44" rgba="0.7245 0.6877 0.7343 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="0.618 0.282 0.02" rgba="0.5796 0.5502 0.5874 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="0.618 0.282 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="1.55 0.3265 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.474 0.3265 0.4" rgba="0.9108 0.8759 0.9555 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2665 0.46" size="0.474 0.06 0.46" rgba="0.7287 0.7007 0.7644 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.474 0.3265 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="4.5 4.2 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.3875 0.3 0.45" rgba="0.1782 0.1708 0.2516 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.3575 0.27 0.01" rgba="0.1425 0.1366 0.2013 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.3875 0.3 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.282 3.1 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.984 0.282 0.44" rgba="0.7266 0.707 0.7728 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.984 0.282 0.02" rgba="0.5813 0.5656 0.6183 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.984 0.282 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.1 2.6 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.7425 0.4775 0.025" rgba="0.6024 0.3025 0.2383 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.4455 0.2865 0.355" rgba="0.4819 0.242 0.1907 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.7425 0.4775 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="2.85 4.3415 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1585 0.1585 0.26" rgba="0.373 0.2899 0.3593 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1426 0.1426 0.015" rgba="0.2984 0.2319 0.2874 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1585 0.1585 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0 0 -50" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.13" size="0.15 0.15 0.13" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.28" size="0.15 0.15 0.02" rgba="0.4 0.4 0.4 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.15" size="0.15 0.15 0.15" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="5.427 0.75 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.308 0.9" size="0.359 0.015 0.9" rgba="0.9537 0.9193 0.98 1"/>
      <geom name="ent10_left" type="box" pos="-0.344 0 0.9" size="0.015 0.323 0.9" rgba="0.9537 0.9193 0.98 1"/>
      <geom name="ent10_right" type="box" pos="0.344 0 0.9" size="0.015 0.323 0.9" rgba="0.9537 0.9193 0.98 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.329 0.293 0.015" rgba="0.9537 0.9193 0.98 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.329 0.293 0.015" rgba="0.9537 0.9193 0.98 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.359 0.323 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.359 0.323 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="43.3" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.359 0.015 0.9" size="0.359 0.015 0.9" rgba="0.8106 0.7814 0.833 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="0.1735 2.3745 0.92" euler="0 0 -1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.1585 0.16" size="0.2385 0.015 0.16" rgba="0.1779 0.1299 0.1539 1"/>
      <geom name="ent11_left" type="box" pos="-0.2235 0 0.16" size="0.015 0.1735 0.16" rgba="0.1779 0.1299 0.1539 1"/>
      <geom name="ent11_right" type="box" pos="0.2235 0 0.16" size="0.015 0.1735 0.16" rgba="0.1779 0.1299 0.1539 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.2085 0.1435 0.015" rgba="0.1779 0.1299 0.1539 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2085 0.1435 0.015" rgba="0.1779 0.1299 0.1539 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.2385 0.1735 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2385 0.1735 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.49" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2385 0.015 0.16" size="0.2385 0.015 0.16" rgba="0.1513 0.1104 0.1308 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="0.2455 1.65 0" euler="0 0 -1.5708">
      <geom name="ent12_back" type="box" pos="0 -0.2305 0.425" size="0.295 0.015 0.425" rgba="0.5921 0.5602 0.3131 1"/>
      <geom name="ent12_left" type="box" pos="-0.28 0 0.425" size="0.015 0.2455 0.425" rgba="0.5921 0.5602 0.3131 1"/>
      <geom name="ent12_right" type="box" pos="0.28 0 0.425" size="0.015 0.2455 0.425" rgba="0.5921 0.5602 0.3131 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.265 0.2155 0.015" rgba="0.5921 0.5602 0.3131 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.265 0.2155 0.015" rgba="0.5921 0.5602 0.3131 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.295 0.2455 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.295 0.2455 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="42.26" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.295 0.015 0.425" size="0.295 0.015 0.425" rgba="0.5033 0.4762 0.2661 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="0.2245 0.7 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2095 0.35" size="0.247 0.015 0.35" rgba="0.5307 0.3549 0.2994 1"/>
      <geom name="ent13_left" type="box" pos="-0.232 0 0.35" size="0.015 0.2245 0.35" rgba="0.5307 0.3549 0.2994 1"/>
      <geom name="ent13_right" type="box" pos="0.232 0 0.35" size="0.015 0.2245 0.35" rgba="0.5307 0.3549 0.2994 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.217 0.1945 0.015" rgba="0.5307 0.3549 0.2994 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.217 0.1945 0.015" rgba="0.5307 0.3549 0.2994 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.247 0.2245 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2395 0.35" size="0.247 0.015 0.35" rgba="0.4511 0.3016 0.2545 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.187 0.1945 0.015" rgba="0.3715 0.2484 0.2096 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="1.866 0.2533 0.9585" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0425 0.106 0.1585" rgba="0.7126 0.7985 0.8755 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0425 0.106 0.1585" rgba="0.7126 0.7985 0.8755 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.3387 2.6 0.796" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.036 0.036 0.036" rgba="0.7892 0.0786 0.1088 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.036 0.036 0.036" rgba="0.7892 0.0786 0.1088 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.3532 1.65 0.064" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.087 0.087 0.034" rgba="0.353 0.4561 0.8706 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.087 0.087 0.034" rgba="0.353 0.4561 0.8706 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.112 0.141 0.9735" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0485 0.0485 0.0535" rgba="0.8324 0.8963 0.9176 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0485 0.0485 0.0535" rgba="0.8324 0.8963 0.9176 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.3387 2.105 0.77" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.1475 0.0195 0.01" rgba="0.7033 0.7782 0.7284 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.1475 0.0195 0.01" rgba="0.7033 0.7782 0.7284 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.282 2.936 0.956" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0515 0.036 0.036" rgba="0.5644 0.4238 0.1724 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0515 0.036 0.036" rgba="0.5644 0.4238 0.1724 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.288 0.141 0.9355" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.1305 0.1305 0.0155" rgba="0.9222 0.9712 0.98 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.1305 0.1305 0.0155" rgba="0.9222 0.9712 0.98 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.282 3.592 0.948" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0235 0.0235 0.028" rgba="0.98 0.8726 0.7763 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0235 0.0235 0.028" rgba="0.98 0.8726 0.7763 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.282 3.264 0.9515" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.157 0.157 0.0315" rgba="0.1167 0.1437 0.2102 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.157 0.157 0.0315" rgba="0.1167 0.1437 0.2102 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.282 3.92 0.9505" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.1525 0.1525 0.0305" rgba="0.2111 0.1471 0.2173 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.1525 0.1525 0.0305" rgba="0.2111 0.1471 0.2173 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.7 0.423 0.9275" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0975 0.0145 0.0075" rgba="0.8045 0.8436 0.7581 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0975 0.0145 0.0075" rgba="0.8045 0.8436 0.7581 1"/>
    </body>
    <body name="ent26" mocap="true" pos="1.8613 2.6 0.79" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.151 0.04 0.03" rgba="0.2421 0.3588 0.3546 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.151 0.04 0.03" rgba="0.2421 0.3588 0.3546 1"/>
    </body>
    <body name="ent27" mocap="true" pos="1.8613 3.095 0.7675" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.101 0.015 0.0075" rgba="0.8352 0.8203 0.7493 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.101 0.015 0.0075" rgba="0.8352 0.8203 0.7493 1"/>
    </body>
    <body name="ent28" mocap="true" pos="5.2805 0.5307 0.8835" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0385 0.0385 0.0335" rgba="0.8486 0.2783 0.1205 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0385 0.0385 0.0335" rgba="0.8486 0.2783 0.1205 1"/>
    </body>
    <body name="ent29" mocap="true" pos="5.5735 0.75 0.915" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.0745 0.0745 0.065" rgba="0.4096 0.7258 0.2236 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.0745 0.0745 0.065" rgba="0.4096 0.7258 0.2236 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.112 0.423 1.0335" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.103 0.0825 0.1135" rgba="0.6063 0.6659 0.5731 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.103 0.0825 0.1135" rgba="0.6063 0.6659 0.5731 1"/>
    </body>
    <body name="ent31" mocap="true" pos="2.3387 3.095 0.767" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.0965 0.0145 0.007" rgba="0.7306 0.7236 0.7531 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.0965 0.0145 0.007" rgba="0.7306 0.7236 0.7531 1"/>
    </body>
    <body name="ent32" mocap="true" pos="2.7 0.141 0.9655" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.023 0.023 0.0455" rgba="0.1195 0.178 0.1298 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.023 0.023 0.0455" rgba="0.1195 0.178 0.1298 1"/>
    </body>
    <body name="ent33" mocap="true" pos="2.288 0.423 0.9655" euler="0 0 0">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.0225 0.0225 0.0455" rgba="0.8765 0.98 0.8874 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.0225 0.0225 0.0455" rgba="0.8765 0.98 0.8874 1"/>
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
    <text name="lacma.seed" data="20"/>
    <text name="lacma.size" data="5.75 4.5"/>
    <text name="lacma.ent00" data="CounterTop"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="StoveBurner"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="DiningTable"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent10" data="Fridge"/>
    <text name="lacma.ent11" data="Microwave"/>
    <text name="lacma.ent12" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=5"/>
    <text name="lacma.ent16" data="Apple on=ent04 spot=3"/>
    <text name="lacma.ent17" data="Bowl on=ent12 spot=0"/>
    <text name="lacma.ent18" data="Mug on=ent00 spot=5"/>
    <text name="lacma.ent19" data="Knife on=ent04 spot=4"/>
    <text name="lacma.ent20" data="Potato on=ent03 spot=1"/>
    <text name="lacma.ent21" data="Plate on=ent00 spot=4"/>
    <text name="lacma.ent22" data="Egg on=ent03 spot=2"/>
    <text name="lacma.ent23" data="Pan on=ent03 spot=0"/>
    <text name="lacma.ent24" data="Pan on=ent03 spot=4"/>
    <text name="lacma.ent25" data="ButterKnife on=ent00 spot=0"/>
    <text name="lacma.ent26" data="Ladle on=ent04 spot=0"/>
    <text name="lacma.ent27" data="ButterKnife on=ent04 spot=2"/>
    <text name="lacma.ent28" data="Tomato on=ent10 spot=1"/>
    <text name="lacma.ent29" data="Lettuce on=ent10 spot=3"/>
    <text name="lacma.ent30" data="Kettle on=ent00 spot=2"/>
    <text name="lacma.ent31" data="ButterKnife on=ent04 spot=5"/>
    <text name="lacma.ent32" data="PepperShaker on=ent00 spot=3"/>
    <text name="lacma.ent33" data="SaltShaker on=ent00 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1 2 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
