<mujoco model="living_room_046">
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
    <light name="sun" directional="true" pos="3.75 2.875 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.75 2.875 0" size="0 0 0.05" rgba="0.509 0.3842 0.3015 1"/>
    <geom name="wall_s" type="box" pos="3.75 -0.05 1.3" size="3.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8693 0.7959 0.773 1"/>
    <geom name="wall_n" type="box" pos="3.75 5.8 1.3" size="3.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8693 0.7959 0.773 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.875 1.3" size="0.05 2.875 1.3" contype="0" conaffinity="1" rgba="0.8693 0.7959 0.773 1"/>
    <geom name="wall_e" type="box" pos="7.55 2.875 1.3" size="0.05 2.875 1.3" contype="0" conaffinity="1" rgba="0.8693 0.7959 0.773 1"/>
    <geom name="ceiling" type="box" pos="3.75 2.875 2.65" size="3.85 2.975 0.05" group="1" rgba="0.9127 0.8357 0.8116 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="7.041 3.3 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="1.02 0.359 0.225" rgba="0.3312 0.3372 0.5885 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.359 0.4" size="1.02 0.1 0.4" rgba="0.265 0.2697 0.4708 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="1.02 0.459 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="2.35 5.519 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.7185 0.231 0.255" rgba="0.2987 0.2996 0.3364 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.7185 0.231 0.02" rgba="0.2389 0.2397 0.2691 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.7185 0.231 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="4 1.6 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.446 0.2675 0.025" rgba="0.4132 0.3322 0.2447 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.2676 0.1605 0.2" rgba="0.3306 0.2657 0.1958 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.446 0.2675 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.2365 3.3 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2365 0.2365 0.025" rgba="0.6045 0.4305 0.3486 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1419 0.1419 0.275" rgba="0.4836 0.3444 0.2789 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2365 0.2365 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="5.35 5.3415 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0.1 0.225" size="0.4085 0.3085 0.225" rgba="0.5526 0.2517 0.2484 1"/>
      <geom name="ent04_v1" type="box" pos="0 -0.3085 0.4" size="0.4085 0.1 0.4" rgba="0.442 0.2014 0.1987 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.4" size="0.4085 0.4085 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="3.75 0.228 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 0 0.43" size="0.5015 0.228 0.43" rgba="0.4499 0.2561 0.1306 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.88" size="0.5015 0.228 0.02" rgba="0.36 0.2049 0.1044 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.45" size="0.5015 0.228 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="5.7 0.1645 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.26" size="0.1645 0.1645 0.26" rgba="0.2656 0.4047 0.3153 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.535" size="0.1481 0.1481 0.015" rgba="0.2125 0.3238 0.2523 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.275" size="0.1645 0.1645 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="7.213 4.9 0" euler="0 0 1.5708">
      <geom name="ent07_v0" type="box" pos="0 0 0.575" size="0.287 0.287 0.025" rgba="0.645 0.4054 0.2956 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.275" size="0.1722 0.1722 0.275" rgba="0.516 0.3243 0.2365 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.3" size="0.287 0.287 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent08" pos="1.55 3.2 0" euler="0 0 1.5708">
      <geom name="ent08_v0" type="box" pos="0 0 0.19" size="0.262 0.262 0.19" rgba="0.5212 0.451 0.4746 1"/>
      <geom name="ent08_v1" type="box" pos="0 0 0.4" size="0.262 0.262 0.02" rgba="0.417 0.3608 0.3796 1"/>
      <geom name="ent08_col" type="box" pos="0 0 0.21" size="0.262 0.262 0.21" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent09" pos="0 0 -50" euler="0 0 0">
      <geom name="ent09_v0" type="box" pos="0 0 0.13" size="0.15 0.15 0.13" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent09_v1" type="box" pos="0 0 0.28" size="0.15 0.15 0.02" rgba="0.4 0.4 0.4 1"/>
      <geom name="ent09_col" type="box" pos="0 0 0.15" size="0.15 0.15 0.15" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent10" pos="2.1 0.273 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.258 0.425" size="0.3275 0.015 0.425" rgba="0.6713 0.4845 0.4115 1"/>
      <geom name="ent10_left" type="box" pos="-0.3125 0 0.425" size="0.015 0.273 0.425" rgba="0.6713 0.4845 0.4115 1"/>
      <geom name="ent10_right" type="box" pos="0.3125 0 0.425" size="0.015 0.273 0.425" rgba="0.6713 0.4845 0.4115 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2975 0.243 0.015" rgba="0.6713 0.4845 0.4115 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2975 0.243 0.015" rgba="0.6713 0.4845 0.4115 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.3275 0.273 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3275 0.273 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.76" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3275 0.015 0.425" size="0.3275 0.015 0.425" rgba="0.5706 0.4118 0.3498 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="0.254 4.75 0" euler="0 0 -1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.239 0.275" size="0.254 0.015 0.275" rgba="0.3657 0.2883 0.4193 1"/>
      <geom name="ent11_left" type="box" pos="-0.239 0 0.275" size="0.015 0.254 0.275" rgba="0.3657 0.2883 0.4193 1"/>
      <geom name="ent11_right" type="box" pos="0.239 0 0.275" size="0.015 0.254 0.275" rgba="0.3657 0.2883 0.4193 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.535" size="0.224 0.224 0.015" rgba="0.3657 0.2883 0.4193 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.224 0.224 0.015" rgba="0.3657 0.2883 0.4193 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.275" size="0.254 0.254 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.254 0.254 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.68" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.254 0.015 0.275" size="0.254 0.015 0.275" rgba="0.3109 0.2451 0.3564 1" mass="1"/>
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
    <body name="ent13" pos="0.75 0.277 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.262 0.35" size="0.305 0.015 0.35" rgba="0.5711 0.4382 0.2657 1"/>
      <geom name="ent13_left" type="box" pos="-0.29 0 0.35" size="0.015 0.277 0.35" rgba="0.5711 0.4382 0.2657 1"/>
      <geom name="ent13_right" type="box" pos="0.29 0 0.35" size="0.015 0.277 0.35" rgba="0.5711 0.4382 0.2657 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.275 0.247 0.015" rgba="0.5711 0.4382 0.2657 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.275 0.247 0.015" rgba="0.5711 0.4382 0.2657 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.305 0.277 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.292 0.35" size="0.305 0.015 0.35" rgba="0.4855 0.3724 0.2259 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.245 0.247 0.015" rgba="0.3998 0.3067 0.186 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.233 5.517 0.7445" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.163 0.163 0.7445" rgba="0.804 0.8234 0.5929 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.163 0.163 0.7445" rgba="0.804 0.8234 0.5929 1"/>
    </body>
    <body name="ent16" mocap="true" pos="7.1205 3.3 0.5765" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1775 0.152 0.1265" rgba="0.7284 0.5589 0.345 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1775 0.152 0.1265" rgba="0.7284 0.5589 0.345 1"/>
    </body>
    <body name="ent17" mocap="true" pos="7.0695 4.9 0.612" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0245 0.0875 0.012" rgba="0.1466 0.1687 0.1949 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0245 0.0875 0.012" rgba="0.1466 0.1687 0.1949 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.8662 1.8973 0.461" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.038 0.0215 0.011" rgba="0.8706 0.7744 0.3581 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.038 0.0215 0.011" rgba="0.8706 0.7744 0.3581 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.2365 3.1818 0.605" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.044 0.0285 0.005" rgba="0.1383 0.5535 0.8016 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.044 0.0285 0.005" rgba="0.1383 0.5535 0.8016 1"/>
    </body>
    <body name="ent20" mocap="true" pos="4.1338 1.6 0.591" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0705 0.0705 0.141" rgba="0.2454 0.5759 0.6446 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0705 0.0705 0.141" rgba="0.2454 0.5759 0.6446 1"/>
    </body>
    <body name="ent21" mocap="true" pos="7.3565 4.7087 0.6055" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.091 0.0055 0.0055" rgba="0.9695 0.7763 0.1106 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.091 0.0055 0.0055" rgba="0.9695 0.7763 0.1106 1"/>
    </body>
    <body name="ent22" mocap="true" pos="6.7615 3.98 0.459" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.1375 0.0915 0.009" rgba="0.8604 0.866 0.8436 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.1375 0.0915 0.009" rgba="0.8604 0.866 0.8436 1"/>
    </body>
    <body name="ent23" mocap="true" pos="7.0695 4.7087 0.6075" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.024 0.024 0.0075" rgba="0.6537 0.6454 0.1536 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.024 0.024 0.0075" rgba="0.6537 0.6454 0.1536 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.2302 5.519 0.6775" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.061 0.061 0.1275" rgba="0.8016 0.6513 0.5362 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.061 0.061 0.1275" rgba="0.8016 0.6513 0.5362 1"/>
    </body>
    <body name="ent25" mocap="true" pos="4.0843 0.114 0.907" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0375 0.0705 0.007" rgba="0.0367 0.1001 0.17 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0375 0.0705 0.007" rgba="0.0367 0.1001 0.17 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.8662 1.6 0.4665" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.185 0.1305 0.0165" rgba="0.2886 0.3235 0.3561 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.185 0.1305 0.0165" rgba="0.2886 0.3235 0.3561 1"/>
    </body>
    <body name="ent27" mocap="true" pos="3.4157 0.342 0.9345" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0885 0.0885 0.0345" rgba="0.3611 0.5306 0.9201 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0885 0.0885 0.0345" rgba="0.3611 0.5306 0.9201 1"/>
    </body>
    <body name="ent28" mocap="true" pos="4.1338 1.3027 0.455" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0425 0.0275 0.005" rgba="0.2227 0.4797 0.7542 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0425 0.0275 0.005" rgba="0.2227 0.4797 0.7542 1"/>
    </body>
    <body name="ent29" mocap="true" pos="4.1338 1.8973 0.4575" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.0245 0.0245 0.0075" rgba="0.7136 0.6144 0.2484 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.0245 0.0245 0.0075" rgba="0.7136 0.6144 0.2484 1"/>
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
    <text name="lacma.room_type" data="living_room"/>
    <text name="lacma.seed" data="46"/>
    <text name="lacma.size" data="7.5 5.75"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="ArmChair"/>
    <text name="lacma.ent05" data="Dresser"/>
    <text name="lacma.ent06" data="GarbageCan"/>
    <text name="lacma.ent07" data="SideTable"/>
    <text name="lacma.ent08" data="Ottoman"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent11" data="Safe"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent00 spot=3"/>
    <text name="lacma.ent17" data="RemoteControl on=ent07 spot=0"/>
    <text name="lacma.ent18" data="KeyChain on=ent02 spot=2"/>
    <text name="lacma.ent19" data="CreditCard on=ent03 spot=3"/>
    <text name="lacma.ent20" data="Vase on=ent02 spot=3"/>
    <text name="lacma.ent21" data="Pencil on=ent07 spot=4"/>
    <text name="lacma.ent22" data="Newspaper on=ent00 spot=2"/>
    <text name="lacma.ent23" data="Watch on=ent07 spot=1"/>
    <text name="lacma.ent24" data="Statue on=ent01 spot=1"/>
    <text name="lacma.ent25" data="CellPhone on=ent05 spot=5"/>
    <text name="lacma.ent26" data="Laptop on=ent02 spot=0"/>
    <text name="lacma.ent27" data="Bowl on=ent05 spot=1"/>
    <text name="lacma.ent28" data="CreditCard on=ent02 spot=4"/>
    <text name="lacma.ent29" data="Watch on=ent02 spot=5"/>
  </custom>
  <keyframe>
    <key name="start" qpos="6.5 5.5 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
