<mujoco model="living_room_039">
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
    <light name="sun" directional="true" pos="3.625 3.375 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.625 3.375 0" size="0 0 0.05" rgba="0.5081 0.4649 0.3027 1"/>
    <geom name="wall_s" type="box" pos="3.625 -0.05 1.3" size="3.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8882 0.7896 0.8426 1"/>
    <geom name="wall_n" type="box" pos="3.625 6.8 1.3" size="3.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8882 0.7896 0.8426 1"/>
    <geom name="wall_w" type="box" pos="-0.05 3.375 1.3" size="0.05 3.375 1.3" contype="0" conaffinity="1" rgba="0.8882 0.7896 0.8426 1"/>
    <geom name="wall_e" type="box" pos="7.3 3.375 1.3" size="0.05 3.375 1.3" contype="0" conaffinity="1" rgba="0.8882 0.7896 0.8426 1"/>
    <geom name="ceiling" type="box" pos="3.625 3.375 2.65" size="3.725 3.475 0.05" group="1" rgba="0.9326 0.8291 0.8847 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="6.8225 4.6 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="0.95 0.3275 0.225" rgba="0.315 0.4346 0.6368 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.3275 0.4" size="0.95 0.1 0.4" rgba="0.252 0.3477 0.5095 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="0.95 0.4275 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="2 0.2125 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.6605 0.2125 0.255" rgba="0.2621 0.2899 0.2363 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.6605 0.2125 0.02" rgba="0.2097 0.2319 0.189 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.6605 0.2125 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.35 4.85 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.5235 0.314 0.025" rgba="0.5135 0.2649 0.2086 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.3141 0.1884 0.2" rgba="0.4108 0.2119 0.1669 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.5235 0.314 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.2465 4.8 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2465 0.2465 0.025" rgba="0.6047 0.4088 0.2768 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1479 0.1479 0.275" rgba="0.4838 0.327 0.2214 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2465 0.2465 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="5.5 6.326 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0.1 0.225" size="0.424 0.324 0.225" rgba="0.6191 0.3685 0.3535 1"/>
      <geom name="ent04_v1" type="box" pos="0 -0.324 0.4" size="0.424 0.1 0.4" rgba="0.4953 0.2948 0.2828 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.4" size="0.424 0.424 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="7.1 6.1 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.58" size="0.385 0.15 0.58" rgba="0.6961 0.6269 0.3941 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.18" size="0.385 0.15 0.02" rgba="0.5569 0.5015 0.3153 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.6" size="0.385 0.15 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="3.05 6.5135 0" euler="0 0 3.1416">
      <geom name="ent06_v0" type="box" pos="0 0 0.43" size="0.52 0.2365 0.43" rgba="0.4338 0.3171 0.2272 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.88" size="0.52 0.2365 0.02" rgba="0.347 0.2537 0.1818 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.45" size="0.52 0.2365 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="1.95 6.5715 0" euler="0 0 3.1416">
      <geom name="ent07_v0" type="box" pos="0 0 0.26" size="0.1785 0.1785 0.26" rgba="0.3044 0.3709 0.3336 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.535" size="0.1606 0.1606 0.015" rgba="0.2435 0.2967 0.2669 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.275" size="0.1785 0.1785 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent08" pos="5 2.45 0" euler="0 0 1.5708">
      <geom name="ent08_v0" type="box" pos="0 0 0.19" size="0.306 0.306 0.19" rgba="0.5537 0.3228 0.5989 1"/>
      <geom name="ent08_v1" type="box" pos="0 0 0.4" size="0.306 0.306 0.02" rgba="0.443 0.2582 0.4791 1"/>
      <geom name="ent08_col" type="box" pos="0 0 0.21" size="0.306 0.306 0.21" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent09" pos="0 0 -50" euler="0 0 0">
      <geom name="ent09_v0" type="box" pos="0 0 0.13" size="0.15 0.15 0.13" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent09_v1" type="box" pos="0 0 0.28" size="0.15 0.15 0.02" rgba="0.4 0.4 0.4 1"/>
      <geom name="ent09_col" type="box" pos="0 0 0.15" size="0.15 0.15 0.15" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent10" pos="0.2395 3.7 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.2245 0.425" size="0.287 0.015 0.425" rgba="0.6385 0.4953 0.2839 1"/>
      <geom name="ent10_left" type="box" pos="-0.272 0 0.425" size="0.015 0.2395 0.425" rgba="0.6385 0.4953 0.2839 1"/>
      <geom name="ent10_right" type="box" pos="0.272 0 0.425" size="0.015 0.2395 0.425" rgba="0.6385 0.4953 0.2839 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.257 0.2095 0.015" rgba="0.6385 0.4953 0.2839 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.257 0.2095 0.015" rgba="0.6385 0.4953 0.2839 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.287 0.2395 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.287 0.2395 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.287 0.015 0.425" size="0.287 0.015 0.425" rgba="0.5428 0.421 0.2413 1"/>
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
    <body name="ent13" pos="0.265 5.45 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.25 0.35" size="0.2915 0.015 0.35" rgba="0.5542 0.346 0.2509 1"/>
      <geom name="ent13_left" type="box" pos="-0.2765 0 0.35" size="0.015 0.265 0.35" rgba="0.5542 0.346 0.2509 1"/>
      <geom name="ent13_right" type="box" pos="0.2765 0 0.35" size="0.015 0.265 0.35" rgba="0.5542 0.346 0.2509 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2615 0.235 0.015" rgba="0.5542 0.346 0.2509 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2615 0.235 0.015" rgba="0.5542 0.346 0.2509 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2915 0.265 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.28 0.35" size="0.2915 0.015 0.35" rgba="0.4711 0.2941 0.2133 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2315 0.235 0.015" rgba="0.3879 0.2422 0.1757 1"/>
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
    <body name="ent15" mocap="true" pos="7.0195 0.2305 0.735" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1605 0.1605 0.735" rgba="0.7877 0.7344 0.5728 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1605 0.1605 0.735" rgba="0.7877 0.7344 0.5728 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.544 5.2535 0.5635" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.159 0.136 0.1135" rgba="0.7492 0.6458 0.3643 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.159 0.136 0.1135" rgba="0.7492 0.6458 0.3643 1"/>
    </body>
    <body name="ent17" mocap="true" pos="5.5 6.122 0.4615" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0235 0.084 0.0115" rgba="0.1021 0.1636 0.0842 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0235 0.084 0.0115" rgba="0.1021 0.1636 0.0842 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2 0.12 0.56" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0355 0.0205 0.01" rgba="0.8876 0.775 0.3037 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0355 0.0205 0.01" rgba="0.8876 0.775 0.3037 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.544 4.4465 0.455" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.042 0.0275 0.005" rgba="0.1886 0.4571 0.8698 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.042 0.0275 0.005" rgba="0.1886 0.4571 0.8698 1"/>
    </body>
    <body name="ent20" mocap="true" pos="2.544 4.85 0.585" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0675 0.0675 0.135" rgba="0.2349 0.6041 0.6482 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0675 0.0675 0.135" rgba="0.2349 0.6041 0.6482 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.65 6.397 1.0205" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.058 0.058 0.1205" rgba="0.773 0.7459 0.5942 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.058 0.058 0.1205" rgba="0.773 0.7459 0.5942 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.156 4.85 0.4645" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.1645 0.116 0.0145" rgba="0.3186 0.2868 0.3947 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.1645 0.116 0.0145" rgba="0.3186 0.2868 0.3947 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.156 5.2535 0.4665" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.1845 0.13 0.0165" rgba="0.3179 0.2914 0.3122 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.1845 0.13 0.0165" rgba="0.3179 0.2914 0.3122 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.12 4.9265 0.655" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.05 0.05 0.055" rgba="0.8992 0.9643 0.8368 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.05 0.05 0.055" rgba="0.8992 0.9643 0.8368 1"/>
    </body>
    <body name="ent25" mocap="true" pos="3.05 6.397 0.947" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0935 0.056 0.047" rgba="0.6399 0.7179 0.8137 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0935 0.056 0.047" rgba="0.6399 0.7179 0.8137 1"/>
    </body>
    <body name="ent26" mocap="true" pos="7.03 4.6 0.459" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.136 0.0905 0.009" rgba="0.8852 0.8305 0.8867 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.136 0.0905 0.009" rgba="0.8852 0.8305 0.8867 1"/>
    </body>
    <body name="ent27" mocap="true" pos="3.05 6.63 0.937" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.095 0.095 0.037" rgba="0.2878 0.5209 0.8729 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.095 0.095 0.037" rgba="0.2878 0.5209 0.8729 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.373 4.8 0.605" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0425 0.0275 0.005" rgba="0.2265 0.5605 0.7716 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0425 0.0275 0.005" rgba="0.2265 0.5605 0.7716 1"/>
    </body>
    <body name="ent29" mocap="true" pos="7 5.765 1.207" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.0235 0.0235 0.007" rgba="0.6987 0.5841 0.2227 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.0235 0.0235 0.007" rgba="0.6987 0.5841 0.2227 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.45 6.63 1.0275" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0615 0.0615 0.1275" rgba="0.6821 0.6448 0.576 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0615 0.0615 0.1275" rgba="0.6821 0.6448 0.576 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.15 3.563 0.0665" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.0945 0.0945 0.0365" rgba="0.3047 0.509 0.8089 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.0945 0.0945 0.0365" rgba="0.3047 0.509 0.8089 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.12 4.8 0.605" euler="0 0 -1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.087 0.005 0.005" rgba="0.8784 0.871 0.1355 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.087 0.005 0.005" rgba="0.8784 0.871 0.1355 1"/>
    </body>
    <body name="ent33" mocap="true" pos="7.2 6.435 1.2495" euler="0 0 1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.099 0.0595 0.0495" rgba="0.6789 0.7478 0.893 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.099 0.0595 0.0495" rgba="0.6789 0.7478 0.893 1"/>
    </body>
    <body name="ent34" mocap="true" pos="2.156 4.4465 0.464" euler="0 0 1.5708">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.161 0.1135 0.014" rgba="0.3525 0.2786 0.4114 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.161 0.1135 0.014" rgba="0.3525 0.2786 0.4114 1"/>
    </body>
    <body name="ent35" mocap="true" pos="7 6.1 1.2045" euler="0 0 1.5708">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.079 0.0045 0.0045" rgba="0.98 0.7648 0.0512 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.079 0.0045 0.0045" rgba="0.98 0.7648 0.0512 1"/>
    </body>
    <body name="ent36" mocap="true" pos="5.5 6.53 0.5115" euler="0 0 3.1416">
      <geom name="ent36_box" type="box" pos="0 0 -50" size="0.2305 0.1795 0.0615" rgba="0.8368 0.8456 0.6419 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 0" size="0.2305 0.1795 0.0615" rgba="0.8368 0.8456 0.6419 1"/>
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
    <text name="lacma.seed" data="39"/>
    <text name="lacma.size" data="7.25 6.75"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="ArmChair"/>
    <text name="lacma.ent05" data="Shelf"/>
    <text name="lacma.ent06" data="Dresser"/>
    <text name="lacma.ent07" data="GarbageCan"/>
    <text name="lacma.ent08" data="Ottoman"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent02 spot=5"/>
    <text name="lacma.ent17" data="RemoteControl on=ent04 spot=0"/>
    <text name="lacma.ent18" data="KeyChain on=ent01 spot=3"/>
    <text name="lacma.ent19" data="CreditCard on=ent02 spot=4"/>
    <text name="lacma.ent20" data="Vase on=ent02 spot=3"/>
    <text name="lacma.ent21" data="Statue on=ent06 spot=2"/>
    <text name="lacma.ent22" data="Laptop on=ent02 spot=0"/>
    <text name="lacma.ent23" data="Laptop on=ent02 spot=2"/>
    <text name="lacma.ent24" data="Mug on=ent03 spot=4"/>
    <text name="lacma.ent25" data="TissueBox on=ent06 spot=0"/>
    <text name="lacma.ent26" data="Newspaper on=ent00 spot=3"/>
    <text name="lacma.ent27" data="Bowl on=ent06 spot=3"/>
    <text name="lacma.ent28" data="CreditCard on=ent03 spot=0"/>
    <text name="lacma.ent29" data="Watch on=ent05 spot=1"/>
    <text name="lacma.ent30" data="Statue on=ent06 spot=4"/>
    <text name="lacma.ent31" data="Bowl on=ent10 spot=5"/>
    <text name="lacma.ent32" data="Pencil on=ent03 spot=3"/>
    <text name="lacma.ent33" data="TissueBox on=ent05 spot=5"/>
    <text name="lacma.ent34" data="Laptop on=ent02 spot=1"/>
    <text name="lacma.ent35" data="Pencil on=ent05 spot=0"/>
    <text name="lacma.ent36" data="Pillow on=ent04 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="4 1.75 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
