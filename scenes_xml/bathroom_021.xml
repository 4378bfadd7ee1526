<mujoco model="bathroom_021">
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
    <geom name="floor" type="plane" pos="1.75 1.875 0" size="0 0 0.05" rgba="0.802 0.8574 0.8048 1"/>
    <geom name="wall_s" type="box" pos="1.75 -0.05 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8685 0.8537 0.7508 1"/>
    <geom name="wall_n" type="box" pos="1.75 3.8 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8685 0.8537 0.7508 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.8685 0.8537 0.7508 1"/>
    <geom name="wall_e" type="box" pos="3.55 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.8685 0.8537 0.7508 1"/>
    <geom name="ceiling" type="box" pos="1.75 1.875 2.65" size="1.85 1.975 0.05" group="1" rgba="0.912 0.8964 0.7883 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.141 0.65 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1386 0.259 0.21" rgba="0.9769 0.8856 0.8902 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.259 0.375" size="0.231 0.1 0.375" rgba="0.7816 0.7085 0.7121 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.231 0.359 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="1.85 3.4755 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.3985 0.2745 0.4" rgba="0.8189 0.8681 0.859 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2145 0.46" size="0.3985 0.06 0.46" rgba="0.6551 0.6945 0.6872 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.3985 0.2745 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.05 0.3785 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.757 0.3785 0.075" rgba="0.8956 0.8711 0.9164 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.3285 0.275" size="0.757 0.05 0.275" rgba="0.7165 0.6969 0.7332 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.757 0.3785 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.2955 1.85 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.032 0.2955 0.44" rgba="0.7973 0.7561 0.7069 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.032 0.2955 0.02" rgba="0.6378 0.6049 0.5655 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.032 0.2955 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.3425 3.3 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1575 0.1575 0.26" rgba="0.3269 0.3184 0.3585 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1418 0.1418 0.015" rgba="0.2615 0.2548 0.2868 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1575 0.1575 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="1.1 3.681 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 -0.049 0.85" size="0.2295 0.02 0.25" rgba="0.6694 0.6336 0.6437 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.2295 0.069 0.02" rgba="0.5355 0.5069 0.5149 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.2295 0.069 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="3.314 2.35 0" euler="0 0 1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.478 0.186 0.58" rgba="0.647 0.5915 0.4937 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.478 0.186 0.02" rgba="0.5176 0.4732 0.395 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.478 0.186 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3.241 1.4 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.244 0.425" size="0.311 0.015 0.425" rgba="0.5883 0.4474 0.363 1"/>
      <geom name="ent10_left" type="box" pos="-0.296 0 0.425" size="0.015 0.259 0.425" rgba="0.5883 0.4474 0.363 1"/>
      <geom name="ent10_right" type="box" pos="0.296 0 0.425" size="0.015 0.259 0.425" rgba="0.5883 0.4474 0.363 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.281 0.229 0.015" rgba="0.5883 0.4474 0.363 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.281 0.229 0.015" rgba="0.5883 0.4474 0.363 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.311 0.259 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.311 0.259 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.5" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.311 0.015 0.425" size="0.311 0.015 0.425" rgba="0.5001 0.3803 0.3086 1" mass="1"/>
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
    <body name="ent13" pos="0.4 3.5275 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.2075 0.35" size="0.2445 0.015 0.35" rgba="0.5115 0.4008 0.2256 1"/>
      <geom name="ent13_left" type="box" pos="-0.2295 0 0.35" size="0.015 0.2225 0.35" rgba="0.5115 0.4008 0.2256 1"/>
      <geom name="ent13_right" type="box" pos="0.2295 0 0.35" size="0.015 0.2225 0.35" rgba="0.5115 0.4008 0.2256 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2145 0.1925 0.015" rgba="0.5115 0.4008 0.2256 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2145 0.1925 0.015" rgba="0.5115 0.4008 0.2256 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2445 0.2225 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2375 0.35" size="0.2445 0.015 0.35" rgba="0.4348 0.3407 0.1918 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.1845 0.1925 0.015" rgba="0.358 0.2805 0.1579 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="2.1157 3.3083 0.9385" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.037 0.0925 0.1385" rgba="0.7189 0.6823 0.7777 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.037 0.0925 0.1385" rgba="0.7189 0.6823 0.7777 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.2955 2.366 0.936" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.048 0.032 0.016" rgba="0.9522 0.6712 0.7531 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.048 0.032 0.016" rgba="0.9522 0.6712 0.7531 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.05 0.2642 0.1595" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.117 0.117 0.0095" rgba="0.4871 0.3508 0.6614 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.117 0.117 0.0095" rgba="0.4871 0.3508 0.6614 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.8683 0.7193 0.4695" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.0495 0.0495 0.0495" rgba="0.9499 0.9034 0.9233 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.0495 0.0495 0.0495" rgba="0.9499 0.9034 0.9233 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.2955 2.022 1.051" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.042 0.042 0.131" rgba="0.2036 0.4499 0.9162 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.042 0.042 0.131" rgba="0.2036 0.4499 0.9162 1"/>
    </body>
    <body name="ent20" mocap="true" pos="1.1382 3.681 1.253" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.1375 0.023 0.183" rgba="0.3664 0.6102 0.7859 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.1375 0.023 0.183" rgba="0.3664 0.6102 0.7859 1"/>
    </body>
    <body name="ent21" mocap="true" pos="1.05 0.5927 0.385" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0785 0.0785 0.235" rgba="0.5632 0.1918 0.0696 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0785 0.0785 0.235" rgba="0.5632 0.1918 0.0696 1"/>
    </body>
    <body name="ent22" mocap="true" pos="1.5547 0.2642 0.3695" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.073 0.073 0.2195" rgba="0.4568 0.2127 0.1507 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.073 0.073 0.2195" rgba="0.4568 0.2127 0.1507 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.2137 0.5807 0.556" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.0545 0.0545 0.136" rgba="0.2583 0.6452 0.2445 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.0545 0.0545 0.136" rgba="0.2583 0.6452 0.2445 1"/>
    </body>
    <body name="ent24" mocap="true" pos="3.2137 0.7193 0.5565" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0545 0.0545 0.1365" rgba="0.2075 0.6709 0.3024 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0545 0.0545 0.1365" rgba="0.2075 0.6709 0.3024 1"/>
    </body>
    <body name="ent25" mocap="true" pos="1.85 3.3083 0.8145" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0435 0.029 0.0145" rgba="0.9223 0.6414 0.745 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0435 0.029 0.0145" rgba="0.9223 0.6414 0.745 1"/>
    </body>
    <body name="ent26" mocap="true" pos="1.5547 0.5927 0.164" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.042 0.028 0.014" rgba="0.8751 0.6812 0.8236 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.042 0.028 0.014" rgba="0.8751 0.6812 0.8236 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.2955 1.334 0.966" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.0925 0.0555 0.046" rgba="0.5615 0.6974 0.8896 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.0925 0.0555 0.046" rgba="0.5615 0.6974 0.8896 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.2955 2.71 0.979" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.059 0.059 0.059" rgba="0.98 0.98 0.9051 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.059 0.059 0.059" rgba="0.98 0.98 0.9051 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2.1157 3.5227 0.822" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0545 0.0385 0.022" rgba="0.98 0.8268 0.1624 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0545 0.0385 0.022" rgba="0.98 0.8268 0.1624 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.5453 0.5927 0.3615" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.0705 0.0705 0.2115" rgba="0.4724 0.2199 0.1515 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.0705 0.0705 0.2115" rgba="0.4724 0.2199 0.1515 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.2955 0.99 0.9295" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.1155 0.1155 0.0095" rgba="0.603 0.2481 0.5955 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.1155 0.1155 0.0095" rgba="0.603 0.2481 0.5955 1"/>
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
    <text name="lacma.seed" data="21"/>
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
    <text name="lacma.ent15" data="Faucet on=ent01 spot=1"/>
    <text name="lacma.ent16" data="SoapBar on=ent03 spot=2"/>
    <text name="lacma.ent17" data="Cloth on=ent02 spot=3"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent00 spot=1"/>
    <text name="lacma.ent19" data="SprayBottle on=ent03 spot=0"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=0"/>
    <text name="lacma.ent21" data="Plunger on=ent02 spot=0"/>
    <text name="lacma.ent22" data="Plunger on=ent02 spot=5"/>
    <text name="lacma.ent23" data="ScrubBrush on=ent00 spot=4"/>
    <text name="lacma.ent24" data="ScrubBrush on=ent00 spot=5"/>
    <text name="lacma.ent25" data="SoapBar on=ent01 spot=0"/>
    <text name="lacma.ent26" data="SoapBar on=ent02 spot=2"/>
    <text name="lacma.ent27" data="TissueBox on=ent03 spot=3"/>
    <text name="lacma.ent28" data="ToiletPaper on=ent03 spot=4"/>
    <text name="lacma.ent29" data="DishSponge on=ent01 spot=4"/>
    <text name="lacma.ent30" data="Plunger on=ent02 spot=1"/>
    <text name="lacma.ent31" data="Cloth on=ent03 spot=5"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.75 2 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
