<mujoco model="living_room_015">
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
    <light name="sun" directional="true" pos="2.625 2.375 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.625 2.375 0" size="0 0 0.05" rgba="0.5529 0.3839 0.3116 1"/>
    <geom name="wall_s" type="box" pos="2.625 -0.05 1.3" size="2.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.871 0.8181 0.8153 1"/>
    <geom name="wall_n" type="box" pos="2.625 4.8 1.3" size="2.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.871 0.8181 0.8153 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.375 1.3" size="0.05 2.375 1.3" contype="0" conaffinity="1" rgba="0.871 0.8181 0.8153 1"/>
    <geom name="wall_e" type="box" pos="5.3 2.375 1.3" size="0.05 2.375 1.3" contype="0" conaffinity="1" rgba="0.871 0.8181 0.8153 1"/>
    <geom name="ceiling" type="box" pos="2.625 2.375 2.65" size="2.725 2.475 0.05" group="1" rgba="0.9145 0.859 0.8561 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.477 2.75 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="1.06 0.377 0.225" rgba="0.3152 0.3895 0.6225 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.377 0.4" size="1.06 0.1 0.4" rgba="0.2522 0.3116 0.498 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="1.06 0.477 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="5.055 3.8 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.6075 0.195 0.255" rgba="0.1968 0.2724 0.2358 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.6075 0.195 0.02" rgba="0.1574 0.218 0.1886 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.6075 0.195 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.7 1.3 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.525 0.315 0.025" rgba="0.5136 0.2466 0.162 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.315 0.189 0.2" rgba="0.4109 0.1973 0.1296 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.525 0.315 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="4.9635 2.05 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2865 0.2865 0.025" rgba="0.6478 0.3721 0.3343 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1719 0.1719 0.275" rgba="0.5182 0.2977 0.2674 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2865 0.2865 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.55 4.474 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.43" size="0.607 0.276 0.43" rgba="0.4235 0.2628 0.1018 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.88" size="0.607 0.276 0.02" rgba="0.3388 0.2102 0.0814 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.45" size="0.607 0.276 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.178 0.65 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.178 0.178 0.26" rgba="0.3606 0.4119 0.3569 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1602 0.1602 0.015" rgba="0.2884 0.3295 0.2855 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.178 0.178 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="5.027 2.65 0" euler="0 0 1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.575" size="0.223 0.223 0.025" rgba="0.6396 0.4545 0.3101 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.275" size="0.1338 0.1338 0.275" rgba="0.5117 0.3636 0.2481 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.3" size="0.223 0.223 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3.95 4.4855 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.2495 0.425" size="0.317 0.015 0.425" rgba="0.5958 0.503 0.3659 1"/>
      <geom name="ent10_left" type="box" pos="-0.302 0 0.425" size="0.015 0.2645 0.425" rgba="0.5958 0.503 0.3659 1"/>
      <geom name="ent10_right" type="box" pos="0.302 0 0.425" size="0.015 0.2645 0.425" rgba="0.5958 0.503 0.3659 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.287 0.2345 0.015" rgba="0.5958 0.503 0.3659 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.287 0.2345 0.015" rgba="0.5958 0.503 0.3659 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.317 0.2645 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.317 0.2645 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.6" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.317 0.015 0.425" size="0.317 0.015 0.425" rgba="0.5064 0.4275 0.311 1" mass="1"/>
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
    <body name="ent13" pos="4.9715 0.4 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2635 0.35" size="0.3065 0.015 0.35" rgba="0.5914 0.3757 0.3027 1"/>
      <geom name="ent13_left" type="box" pos="-0.2915 0 0.35" size="0.015 0.2785 0.35" rgba="0.5914 0.3757 0.3027 1"/>
      <geom name="ent13_right" type="box" pos="0.2915 0 0.35" size="0.015 0.2785 0.35" rgba="0.5914 0.3757 0.3027 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2765 0.2485 0.015" rgba="0.5914 0.3757 0.3027 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2765 0.2485 0.015" rgba="0.5914 0.3757 0.3027 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.3065 0.2785 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2935 0.35" size="0.3065 0.015 0.35" rgba="0.5027 0.3193 0.2573 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2465 0.2485 0.015" rgba="0.414 0.263 0.2119 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.243 4.507 0.79" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.173 0.173 0.79" rgba="0.8523 0.832 0.5836 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.173 0.173 0.79" rgba="0.8523 0.832 0.5836 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.7655 3.4567 0.5755" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1755 0.1505 0.1255" rgba="0.796 0.6087 0.3231 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1755 0.1505 0.1255" rgba="0.796 0.6087 0.3231 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.3885 2.75 0.4635" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0265 0.096 0.0135" rgba="0.0636 0.1257 0.2077 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0265 0.096 0.0135" rgba="0.0636 0.1257 0.2077 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.05 1.4575 0.461" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.038 0.0215 0.011" rgba="0.9222 0.7252 0.3328 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.038 0.0215 0.011" rgba="0.9222 0.7252 0.3328 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.7 1.1425 0.455" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0415 0.027 0.005" rgba="0.2458 0.4201 0.747 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0415 0.027 0.005" rgba="0.2458 0.4201 0.747 1"/>
    </body>
    <body name="ent20" mocap="true" pos="5.027 2.5385 0.7495" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.075 0.075 0.1495" rgba="0.3714 0.6305 0.6081 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.075 0.075 0.1495" rgba="0.3714 0.6305 0.6081 1"/>
    </body>
    <body name="ent21" mocap="true" pos="5.1545 2.1933 0.6125" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.025 0.09 0.0125" rgba="0.1241 0.0552 0.105 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.025 0.09 0.0125" rgba="0.1241 0.0552 0.105 1"/>
    </body>
    <body name="ent22" mocap="true" pos="4.9635 1.9067 0.6065" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0825 0.0065 0.0065" rgba="0.0393 0.1453 0.7097 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0825 0.0065 0.0065" rgba="0.0393 0.1453 0.7097 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.3885 3.4567 0.4625" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.025 0.0905 0.0125" rgba="0.1649 0.1945 0.1331 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.025 0.0905 0.0125" rgba="0.1649 0.1945 0.1331 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.7655 2.75 0.461" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.1625 0.108 0.011" rgba="0.881 0.839 0.844 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.1625 0.108 0.011" rgba="0.881 0.839 0.844 1"/>
    </body>
    <body name="ent25" mocap="true" pos="4.1413 4.6028 0.0905" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.055 0.055 0.0605" rgba="0.9775 0.9282 0.8122 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.055 0.055 0.0605" rgba="0.9775 0.9282 0.8122 1"/>
    </body>
    <body name="ent26" mocap="true" pos="4.7725 1.9067 0.607" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.0365 0.068 0.007" rgba="0.0484 0.0701 0.0734 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.0365 0.068 0.007" rgba="0.0484 0.0701 0.0734 1"/>
    </body>
    <body name="ent27" mocap="true" pos="5.055 3.4962 0.557" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.024 0.024 0.007" rgba="0.7494 0.6466 0.2406 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.024 0.024 0.007" rgba="0.7494 0.6466 0.2406 1"/>
    </body>
    <body name="ent28" mocap="true" pos="4.9715 0.5233 0.1" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0355 0.0205 0.01" rgba="0.8303 0.7735 0.2627 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0355 0.0205 0.01" rgba="0.8303 0.7735 0.2627 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2.7 1.4575 0.4845" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.0885 0.0885 0.0345" rgba="0.2597 0.5601 0.8096 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.0885 0.0885 0.0345" rgba="0.2597 0.5601 0.8096 1"/>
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
    <text name="lacma.seed" data="15"/>
    <text name="lacma.size" data="5.25 4.75"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Dresser"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="SideTable"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent00 spot=1"/>
    <text name="lacma.ent17" data="RemoteControl on=ent00 spot=3"/>
    <text name="lacma.ent18" data="KeyChain on=ent02 spot=2"/>
    <text name="lacma.ent19" data="CreditCard on=ent02 spot=3"/>
    <text name="lacma.ent20" data="Vase on=ent06 spot=2"/>
    <text name="lacma.ent21" data="RemoteControl on=ent03 spot=5"/>
    <text name="lacma.ent22" data="Pen on=ent03 spot=2"/>
    <text name="lacma.ent23" data="RemoteControl on=ent00 spot=4"/>
    <text name="lacma.ent24" data="Newspaper on=ent00 spot=0"/>
    <text name="lacma.ent25" data="Mug on=ent10 spot=4"/>
    <text name="lacma.ent26" data="CellPhone on=ent03 spot=0"/>
    <text name="lacma.ent27" data="Watch on=ent01 spot=2"/>
    <text name="lacma.ent28" data="KeyChain on=ent13 spot=3"/>
    <text name="lacma.ent29" data="Bowl on=ent02 spot=0"/>
  </custom>
  <keyframe>
    <key name="start" qpos="4 0.5 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
