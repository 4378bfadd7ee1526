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
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.14" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.287 0.015 0.425" size="0.287 0.015 0.425" rgba="0.5428 0.421 0.2413 1" mass="1"/>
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
    <body name="ent13" pos="0.265 5.45 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.25 0.35" size="0.2915 0.015 0.35" rgba="0.5542 0.346 0.2509 1"/>
      <geom name="ent13_left" type="box" pos="-0.2765 0 0.35" size="0.015 0.265 0.35" rgba="0.5542 0.346 0.2509 1"/>
      <geom name="ent13_right" type="box" pos="0.2765 0 0.35" size="0.015 0.265 0.35" rgba="0.5542 0.346 0.2509 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2615 0.235 0.015" rgba="0.5542 0.346 0.2509 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2615 0.235 0.015" rgba="0.5542 0.346 0.2509 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2915 0.265 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.28 0.35" size="0.2915 0.015 0.35" rgba="0.4711 0.2941 0.2133 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2315 0.235 0.015" rgba="0.3879 0.2422 0.1757 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.2305 0.2305 0.735" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1605 0.1605 0.735" rgba="0.7844 0.7228 0.5757 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1605 0.1605 0.735" rgba="0.7844 0.7228 0.5757 1"/>
    </body>
    <body name="ent16" mocap="true" pos="6.8862 5.2333 0.5825" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1855 0.159 0.1325" rgba="0.7958 0.5643 0.3465 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1855 0.159 0.1325" rgba="0.7958 0.5643 0.3465 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.193 4.501 0.462" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0245 0.088 0.012" rgba="0.1636 0.0642 0.1517 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0245 0.088 0.012" rgba="0.1636 0.0642 0.1517 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.3302 0.2125 0.56" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.035 0.02 0.01" rgba="0.875 0.7537 0.293 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.035 0.02 0.01" rgba="0.875 0.7537 0.293 1"/>
    </body>
    <body name="ent19" mocap="true" pos="7.175 6.1 1.205" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.042 0.027 0.005" rgba="0.1571 0.5698 0.7722 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.042 0.027 0.005" rgba="0.1571 0.5698 0.7722 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.4108 4.9233 0.75" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.075 0.075 0.15" rgba="0.3041 0.6482 0.5713 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.075 0.075 0.15" rgba="0.3041 0.6482 0.5713 1"/>
    </body>
    <body name="ent21" mocap="true" pos="1.6698 0.2125 0.6785" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.0615 0.0615 0.1285" rgba="0.7959 0.6942 0.573 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.0615 0.0615 0.1285" rgba="0.7959 0.6942 0.573 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.193 4.85 0.465" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.171 0.1205 0.015" rgba="0.2868 0.3647 0.4479 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.171 0.1205 0.015" rgba="0.2868 0.3647 0.4479 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.507 4.85 0.4645" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.163 0.115 0.0145" rgba="0.2914 0.2822 0.3807 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.163 0.115 0.0145" rgba="0.2914 0.2822 0.3807 1"/>
    </body>
    <body name="ent24" mocap="true" pos="7.025 6.1 1.2575" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0525 0.0525 0.0575" rgba="0.9643 0.8868 0.799 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0525 0.0525 0.0575" rgba="0.9643 0.8868 0.799 1"/>
    </body>
    <body name="ent25" mocap="true" pos="7.175 5.8433 1.2525" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.105 0.063 0.0525" rgba="0.5679 0.7137 0.776 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.105 0.063 0.0525" rgba="0.5679 0.7137 0.776 1"/>
    </body>
    <body name="ent26" mocap="true" pos="6.8862 4.6 0.4605" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.161 0.1075 0.0105" rgba="0.8305 0.9167 0.8626 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.161 0.1075 0.0105" rgba="0.8305 0.9167 0.8626 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.7033 6.3953 0.9345" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0885 0.0885 0.0345" rgba="0.3209 0.5229 0.8491 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0885 0.0885 0.0345" rgba="0.3209 0.5229 0.8491 1"/>
    </body>
    <body name="ent28" mocap="true" pos="7.175 6.3567 1.205" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.044 0.0285 0.005" rgba="0.2605 0.4716 0.7514 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.044 0.0285 0.005" rgba="0.2605 0.4716 0.7514 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.0822 4.6767 0.6075" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.025 0.025 0.0075" rgba="0.6841 0.6227 0.2168 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.025 0.025 0.0075" rgba="0.6841 0.6227 0.2168 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.05 6.6317 1.023" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.059 0.059 0.123" rgba="0.6948 0.676 0.6383 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.059 0.059 0.123" rgba="0.6948 0.676 0.6383 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.3442 3.7 0.065" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.0905 0.0905 0.035" rgba="0.309 0.4589 0.8696 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.0905 0.0905 0.035" rgba="0.309 0.4589 0.8696 1"/>
    </body>
    <body name="ent32" mocap="true" pos="7.025 5.8433 1.205" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.089 0.005 0.005" rgba="0.98 0.8355 0.0921 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.089 0.005 0.005" rgba="0.98 0.8355 0.0921 1"/>
    </body>
    <body name="ent33" mocap="true" pos="0.4108 4.6767 0.655" euler="0 0 -1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.11 0.066 0.055" rgba="0.5978 0.793 0.8073 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.11 0.066 0.055" rgba="0.5978 0.793 0.8073 1"/>
    </body>
    <body name="ent34" mocap="true" pos="2.507 5.199 0.465" euler="0 0 1.5708">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.1705 0.1205 0.015" rgba="0.3814 0.2923 0.3243 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.1705 0.1205 0.015" rgba="0.3814 0.2923 0.3243 1"/>
    </body>
    <body name="ent35" mocap="true" pos="0.2465 4.9233 0.6055" euler="0 0 -1.5708">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.0925 0.0055 0.0055" rgba="0.9148 0.7512 0.1198 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.0925 0.0055 0.0055" rgba="0.9148 0.7512 0.1198 1"/>
    </body>
    <body name="ent36" mocap="true" pos="5.5 6.064 0.5055" euler="0 0 3.1416">
      <geom name="ent36_box" type="box" pos="0 0 -50" size="0.207 0.161 0.0555" rgba="0.9419 0.7392 0.6559 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 0" size="0.207 0.161 0.0555" rgba="0.9419 0.7392 0.6559 1"/>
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
    <text name="lacma.ent16" data="Box on=ent00 spot=5"/>
    <text name="lacma.ent17" data="RemoteControl on=ent02 spot=1"/>
    <text name="lacma.ent18" data="KeyChain on=ent01 spot=3"/>
    <text name="lacma.ent19" data="CreditCard on=ent05 spot=3"/>
    <text name="lacma.ent20" data="Vase on=ent03 spot=0"/>
    <text name="lacma.ent21" data="Statue on=ent01 spot=2"/>
    <text name="lacma.ent22" data="Laptop on=ent02 spot=0"/>
    <text name="lacma.ent23" data="Laptop on=ent02 spot=3"/>
    <text name="lacma.ent24" data="Mug on=ent05 spot=0"/>
    <text name="lacma.ent25" data="TissueBox on=ent05 spot=4"/>
    <text name="lacma.ent26" data="Newspaper on=ent00 spot=3"/>
    <text name="lacma.ent27" data="Bowl on=ent06 spot=2"/>
    <text name="lacma.ent28" data="CreditCard on=ent05 spot=5"/>
    <text name="lacma.ent29" data="Watch on=ent03 spot=5"/>
    <text name="lacma.ent30" data="Statue on=ent06 spot=3"/>
    <text name="lacma.ent31" data="Bowl on=ent10 spot=0"/>
    <text name="lacma.ent32" data="Pencil on=ent05 spot=1"/>
    <text name="lacma.ent33" data="TissueBox on=ent03 spot=1"/>
    <text name="lacma.ent34" data="Laptop on=ent02 spot=5"/>
    <text name="lacma.ent35" data="Pencil on=ent03 spot=2"/>
    <text name="lacma.ent36" data="Pillow on=ent04 spot=0"/>
  </custom>
  <keyframe>
    <key name="start" qpos="5.25 4.5 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
