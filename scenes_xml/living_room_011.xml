<mujoco model="living_room_011">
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
    <geom name="floor" type="plane" pos="2.625 2.375 0" size="0 0 0.05" rgba="0.4925 0.4399 0.2663 1"/>
    <geom name="wall_s" type="box" pos="2.625 -0.05 1.3" size="2.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8381 0.7868 0.7928 1"/>
    <geom name="wall_n" type="box" pos="2.625 4.8 1.3" size="2.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8381 0.7868 0.7928 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.375 1.3" size="0.05 2.375 1.3" contype="0" conaffinity="1" rgba="0.8381 0.7868 0.7928 1"/>
    <geom name="wall_e" type="box" pos="5.3 2.375 1.3" size="0.05 2.375 1.3" contype="0" conaffinity="1" rgba="0.8381 0.7868 0.7928 1"/>
    <geom name="ceiling" type="box" pos="2.625 2.375 2.65" size="2.725 2.475 0.05" group="1" rgba="0.88 0.8261 0.8324 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2 4.25 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="1.111 0.4 0.225" rgba="0.2474 0.4742 0.5562 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.4 0.4" size="1.111 0.1 0.4" rgba="0.1979 0.3794 0.4449 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="1.111 0.5 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="4.997 1.7 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.7875 0.253 0.255" rgba="0.1865 0.3213 0.2965 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.7875 0.253 0.02" rgba="0.1492 0.2571 0.2372 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.7875 0.253 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.95 2.4 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.543 0.326 0.025" rgba="0.4328 0.3553 0.2051 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.3258 0.1956 0.2" rgba="0.3462 0.2843 0.1641 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.543 0.326 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="3.35 0.2355 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2355 0.2355 0.025" rgba="0.6783 0.4378 0.2995 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1413 0.1413 0.275" rgba="0.5426 0.3503 0.2396 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2355 0.2355 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.1 0.3955 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0.1 0.225" size="0.3955 0.2955 0.225" rgba="0.6556 0.342 0.2607 1"/>
      <geom name="ent04_v1" type="box" pos="0 -0.2955 0.4" size="0.3955 0.1 0.4" rgba="0.5245 0.2736 0.2085 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.4" size="0.3955 0.3955 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="3.75 4.516 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.43" size="0.515 0.234 0.43" rgba="0.4201 0.2001 0.2104 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.88" size="0.515 0.234 0.02" rgba="0.3361 0.1601 0.1683 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.45" size="0.515 0.234 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="5.063 4.15 0" euler="0 0 1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.26" size="0.187 0.187 0.26" rgba="0.2596 0.4206 0.2618 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.535" size="0.1683 0.1683 0.015" rgba="0.2077 0.3365 0.2095 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.275" size="0.187 0.187 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="3.55 2.4 0" euler="0 0 1.5708">
      <geom name="ent07_v0" type="box" pos="0 0 0.19" size="0.307 0.307 0.19" rgba="0.4654 0.4217 0.4967 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.4" size="0.307 0.307 0.02" rgba="0.3723 0.3373 0.3974 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.21" size="0.307 0.307 0.21" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.222 2.75 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.207 0.425" size="0.2665 0.015 0.425" rgba="0.6022 0.5386 0.2972 1"/>
      <geom name="ent10_left" type="box" pos="-0.2515 0 0.425" size="0.015 0.222 0.425" rgba="0.6022 0.5386 0.2972 1"/>
      <geom name="ent10_right" type="box" pos="0.2515 0 0.425" size="0.015 0.222 0.425" rgba="0.6022 0.5386 0.2972 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2365 0.192 0.015" rgba="0.6022 0.5386 0.2972 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2365 0.192 0.015" rgba="0.6022 0.5386 0.2972 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.2665 0.222 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2665 0.222 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.85" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2665 0.015 0.425" size="0.2665 0.015 0.425" rgba="0.5119 0.4578 0.2526 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="4.9845 0.45 0" euler="0 0 1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.2505 0.275" size="0.2655 0.015 0.275" rgba="0.3554 0.425 0.4735 1"/>
      <geom name="ent11_left" type="box" pos="-0.2505 0 0.275" size="0.015 0.2655 0.275" rgba="0.3554 0.425 0.4735 1"/>
      <geom name="ent11_right" type="box" pos="0.2505 0 0.275" size="0.015 0.2655 0.275" rgba="0.3554 0.425 0.4735 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.535" size="0.2355 0.2355 0.015" rgba="0.3554 0.425 0.4735 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2355 0.2355 0.015" rgba="0.3554 0.425 0.4735 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.275" size="0.2655 0.2655 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2655 0.2655 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.84" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2655 0.015 0.275" size="0.2655 0.015 0.275" rgba="0.3021 0.3612 0.4025 1" mass="1"/>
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
    <body name="ent13" pos="0.262 1.15 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.247 0.35" size="0.2885 0.015 0.35" rgba="0.6037 0.4375 0.2615 1"/>
      <geom name="ent13_left" type="box" pos="-0.2735 0 0.35" size="0.015 0.262 0.35" rgba="0.6037 0.4375 0.2615 1"/>
      <geom name="ent13_right" type="box" pos="0.2735 0 0.35" size="0.015 0.262 0.35" rgba="0.6037 0.4375 0.2615 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2585 0.232 0.015" rgba="0.6037 0.4375 0.2615 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2585 0.232 0.015" rgba="0.6037 0.4375 0.2615 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2885 0.262 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.277 0.35" size="0.2885 0.015 0.35" rgba="0.5131 0.3719 0.2223 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2285 0.232 0.015" rgba="0.4226 0.3063 0.183 1" mass="0.5"/>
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
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.173 0.173 0.79" rgba="0.8807 0.7562 0.6635 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.173 0.173 0.79" rgba="0.8807 0.7562 0.6635 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.113 2.4 0.5785" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.18 0.1545 0.1285" rgba="0.7486 0.612 0.4102 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.18 0.1545 0.1285" rgba="0.7486 0.612 0.4102 1"/>
    </body>
    <body name="ent17" mocap="true" pos="3.35 0.1178 0.613" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0265 0.095 0.013" rgba="0.1525 0.1828 0.2148 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0265 0.095 0.013" rgba="0.1525 0.1828 0.2148 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.262 1.2642 0.1005" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0375 0.0215 0.0105" rgba="0.7784 0.7417 0.3586 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0375 0.0215 0.0105" rgba="0.7784 0.7417 0.3586 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.75 4.399 0.9045" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0385 0.025 0.0045" rgba="0.2003 0.4558 0.7847 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0385 0.025 0.0045" rgba="0.2003 0.4558 0.7847 1"/>
    </body>
    <body name="ent20" mocap="true" pos="4.997 2.0938 0.6915" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.071 0.071 0.1415" rgba="0.2706 0.5237 0.6217 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.071 0.071 0.1415" rgba="0.2706 0.5237 0.6217 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.35 0.3532 0.605" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.0885 0.005 0.005" rgba="0.924 0.7576 0.0551 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.0885 0.005 0.005" rgba="0.924 0.7576 0.0551 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.4067 4.399 0.9455" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0915 0.055 0.0455" rgba="0.6029 0.7501 0.9014 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0915 0.055 0.0455" rgba="0.6029 0.7501 0.9014 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.75 4.633 1.036" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.065 0.065 0.136" rgba="0.713 0.7424 0.6657 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.065 0.065 0.136" rgba="0.713 0.7424 0.6657 1"/>
    </body>
    <body name="ent24" mocap="true" pos="3.193 0.1178 0.6055" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.07 0.0055 0.0055" rgba="0.0749 0.2364 0.7132 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.07 0.0055 0.0055" rgba="0.0749 0.2364 0.7132 1"/>
    </body>
    <body name="ent25" mocap="true" pos="1.2593 3.95 0.5755" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.1755 0.1505 0.1255" rgba="0.7113 0.6434 0.4362 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.1755 0.1505 0.1255" rgba="0.7113 0.6434 0.4362 1"/>
    </body>
    <body name="ent26" mocap="true" pos="1.787 2.4 0.5655" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.1615 0.1385 0.1155" rgba="0.7574 0.6061 0.4503 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.1615 0.1385 0.1155" rgba="0.7574 0.6061 0.4503 1"/>
    </body>
    <body name="ent27" mocap="true" pos="1.787 2.038 0.5825" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.0635 0.0635 0.1325" rgba="0.6805 0.6871 0.6574 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.0635 0.0635 0.1325" rgba="0.6805 0.6871 0.6574 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.318 2.75 0.062" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.083 0.083 0.032" rgba="0.2825 0.5571 0.8259 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.083 0.083 0.032" rgba="0.2825 0.5571 0.8259 1"/>
    </body>
    <body name="ent29" mocap="true" pos="4.997 1.0438 0.558" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0435 0.0815 0.008" rgba="0.1285 0.0553 0.1732 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0435 0.0815 0.008" rgba="0.1285 0.0553 0.1732 1"/>
    </body>
    <body name="ent30" mocap="true" pos="2.113 2.762 0.457" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.023 0.023 0.007" rgba="0.622 0.5963 0.2376 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.023 0.023 0.007" rgba="0.622 0.5963 0.2376 1"/>
    </body>
    <body name="ent31" mocap="true" pos="1.2593 4.35 0.458" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.043 0.0805 0.008" rgba="0.093 0.1419 0.1576 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.043 0.0805 0.008" rgba="0.093 0.1419 0.1576 1"/>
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
    <text name="lacma.seed" data="11"/>
    <text name="lacma.size" data="5.25 4.75"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="ArmChair"/>
    <text name="lacma.ent05" data="Dresser"/>
    <text name="lacma.ent06" data="GarbageCan"/>
    <text name="lacma.ent07" data="Ottoman"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent11" data="Safe"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent02 spot=3"/>
    <text name="lacma.ent17" data="RemoteControl on=ent03 spot=3"/>
    <text name="lacma.ent18" data="KeyChain on=ent13 spot=2"/>
    <text name="lacma.ent19" data="CreditCard on=ent05 spot=0"/>
    <text name="lacma.ent20" data="Vase on=ent01 spot=3"/>
    <text name="lacma.ent21" data="Pencil on=ent03 spot=0"/>
    <text name="lacma.ent22" data="TissueBox on=ent05 spot=2"/>
    <text name="lacma.ent23" data="Statue on=ent05 spot=3"/>
    <text name="lacma.ent24" data="Pen on=ent03 spot=4"/>
    <text name="lacma.ent25" data="Box on=ent00 spot=2"/>
    <text name="lacma.ent26" data="Box on=ent02 spot=0"/>
    <text name="lacma.ent27" data="Statue on=ent02 spot=1"/>
    <text name="lacma.ent28" data="Bowl on=ent10 spot=0"/>
    <text name="lacma.ent29" data="CellPhone on=ent01 spot=4"/>
    <text name="lacma.ent30" data="Watch on=ent02 spot=5"/>
    <text name="lacma.ent31" data="CellPhone on=ent00 spot=5"/>
  </custom>
  <keyframe>
    <key name="start" qpos="4.75 3 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
