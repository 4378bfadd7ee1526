<mujoco model="living_room_021">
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
    <light name="sun" directional="true" pos="3.375 3.125 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.375 3.125 0" size="0 0 0.05" rgba="0.5988 0.4089 0.2633 1"/>
    <geom name="wall_s" type="box" pos="3.375 -0.05 1.3" size="3.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.906 0.8352 0.7683 1"/>
    <geom name="wall_n" type="box" pos="3.375 6.3 1.3" size="3.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.906 0.8352 0.7683 1"/>
    <geom name="wall_w" type="box" pos="-0.05 3.125 1.3" size="0.05 3.125 1.3" contype="0" conaffinity="1" rgba="0.906 0.8352 0.7683 1"/>
    <geom name="wall_e" type="box" pos="6.8 3.125 1.3" size="0.05 3.125 1.3" contype="0" conaffinity="1" rgba="0.906 0.8352 0.7683 1"/>
    <geom name="ceiling" type="box" pos="3.375 3.125 2.65" size="3.475 3.225 0.05" group="1" rgba="0.9513 0.877 0.8067 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="4.9 0.442 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="0.983 0.342 0.225" rgba="0.3625 0.3621 0.6642 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.342 0.4" size="0.983 0.1 0.4" rgba="0.29 0.2897 0.5314 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="0.983 0.442 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.1945 0.7 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.605 0.1945 0.255" rgba="0.1943 0.3097 0.2171 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.605 0.1945 0.02" rgba="0.1555 0.2477 0.1737 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.605 0.1945 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3.9 4.2 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.52 0.312 0.025" rgba="0.3867 0.2585 0.1747 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.312 0.1872 0.2" rgba="0.3094 0.2068 0.1398 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.52 0.312 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="6.506 4.55 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.244 0.244 0.025" rgba="0.5512 0.5097 0.2701 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1464 0.1464 0.275" rgba="0.4409 0.4078 0.2161 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.244 0.244 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.199 2.4 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.5115 0.199 0.58" rgba="0.5906 0.6094 0.4565 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.5115 0.199 0.02" rgba="0.4724 0.4875 0.3652 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.5115 0.199 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="4.2 6.008 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.43" size="0.533 0.242 0.43" rgba="0.3792 0.3064 0.1738 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.88" size="0.533 0.242 0.02" rgba="0.3033 0.2451 0.139 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.45" size="0.533 0.242 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="6.5825 2.45 0" euler="0 0 1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.26" size="0.1675 0.1675 0.26" rgba="0.2977 0.3785 0.2454 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.535" size="0.1508 0.1508 0.015" rgba="0.2382 0.3028 0.1964 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.275" size="0.1675 0.1675 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="1.7 1.3 0" euler="0 0 1.5708">
      <geom name="ent07_v0" type="box" pos="0 0 0.19" size="0.3255 0.3255 0.19" rgba="0.5044 0.3442 0.5736 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.4" size="0.3255 0.3255 0.02" rgba="0.4035 0.2753 0.4589 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.21" size="0.3255 0.3255 0.21" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.5 6.01 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.225 0.425" size="0.2875 0.015 0.425" rgba="0.6537 0.4361 0.3085 1"/>
      <geom name="ent10_left" type="box" pos="-0.2725 0 0.425" size="0.015 0.24 0.425" rgba="0.6537 0.4361 0.3085 1"/>
      <geom name="ent10_right" type="box" pos="0.2725 0 0.425" size="0.015 0.24 0.425" rgba="0.6537 0.4361 0.3085 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2575 0.21 0.015" rgba="0.6537 0.4361 0.3085 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2575 0.21 0.015" rgba="0.6537 0.4361 0.3085 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.2875 0.24 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2875 0.24 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.15" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2875 0.015 0.425" size="0.2875 0.015 0.425" rgba="0.5556 0.3707 0.2623 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="6.4885 5.9 0" euler="0 0 1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.2465 0.275" size="0.2615 0.015 0.275" rgba="0.4221 0.3691 0.3688 1"/>
      <geom name="ent11_left" type="box" pos="-0.2465 0 0.275" size="0.015 0.2615 0.275" rgba="0.4221 0.3691 0.3688 1"/>
      <geom name="ent11_right" type="box" pos="0.2465 0 0.275" size="0.015 0.2615 0.275" rgba="0.4221 0.3691 0.3688 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.535" size="0.2315 0.2315 0.015" rgba="0.4221 0.3691 0.3688 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2315 0.2315 0.015" rgba="0.4221 0.3691 0.3688 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.275" size="0.2615 0.2615 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2615 0.2615 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.78" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2615 0.015 0.275" size="0.2615 0.015 0.275" rgba="0.3587 0.3137 0.3135 1" mass="1"/>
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
    <body name="ent13" pos="0.225 3.6 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.21 0.35" size="0.2475 0.015 0.35" rgba="0.5916 0.4562 0.2969 1"/>
      <geom name="ent13_left" type="box" pos="-0.2325 0 0.35" size="0.015 0.225 0.35" rgba="0.5916 0.4562 0.2969 1"/>
      <geom name="ent13_right" type="box" pos="0.2325 0 0.35" size="0.015 0.225 0.35" rgba="0.5916 0.4562 0.2969 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2175 0.195 0.015" rgba="0.5916 0.4562 0.2969 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2175 0.195 0.015" rgba="0.5916 0.4562 0.2969 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2475 0.225 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.24 0.35" size="0.2475 0.015 0.35" rgba="0.5028 0.3878 0.2524 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.1875 0.195 0.015" rgba="0.4141 0.3194 0.2078 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="6.496 0.254 0.8415" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.184 0.184 0.8415" rgba="0.8784 0.7951 0.6195 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.184 0.184 0.8415" rgba="0.8784 0.7951 0.6195 1"/>
    </body>
    <body name="ent16" mocap="true" pos="5.5553 0.371 0.5705" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1685 0.1445 0.1205" rgba="0.8236 0.554 0.3428 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1685 0.1445 0.1205" rgba="0.8236 0.554 0.3428 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.1945 0.8008 0.5615" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.023 0.082 0.0115" rgba="0.0791 0.1093 0.2005 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.023 0.082 0.0115" rgba="0.0791 0.1093 0.2005 1"/>
    </body>
    <body name="ent18" mocap="true" pos="4.5553 6.129 0.9095" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0335 0.019 0.0095" rgba="0.7747 0.683 0.2787 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0335 0.019 0.0095" rgba="0.7747 0.683 0.2787 1"/>
    </body>
    <body name="ent19" mocap="true" pos="6.3433 4.428 0.605" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.043 0.0275 0.005" rgba="0.237 0.4885 0.7232 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.043 0.0275 0.005" rgba="0.237 0.4885 0.7232 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.2985 2.4 1.3275" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.064 0.064 0.1275" rgba="0.2442 0.6204 0.5282 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.064 0.064 0.1275" rgba="0.2442 0.6204 0.5282 1"/>
    </body>
    <body name="ent21" mocap="true" pos="4.056 3.8533 0.458" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.0425 0.08 0.008" rgba="0.0912 0.0323 0.1055 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.0425 0.08 0.008" rgba="0.0912 0.0323 0.1055 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.0995 2.741 1.2045" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0805 0.0045 0.0045" rgba="0.98 0.8494 0.0826 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0805 0.0045 0.0045" rgba="0.98 0.8494 0.0826 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.2985 2.059 1.254" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.1075 0.0645 0.054" rgba="0.5988 0.6798 0.7993 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.1075 0.0645 0.054" rgba="0.5988 0.6798 0.7993 1"/>
    </body>
    <body name="ent24" mocap="true" pos="6.6687 4.428 0.6545" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.109 0.0655 0.0545" rgba="0.6216 0.7656 0.8718 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.109 0.0655 0.0545" rgba="0.6216 0.7656 0.8718 1"/>
    </body>
    <body name="ent25" mocap="true" pos="4.5553 5.887 0.947" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.094 0.0565 0.047" rgba="0.6684 0.8291 0.7922 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.094 0.0565 0.047" rgba="0.6684 0.8291 0.7922 1"/>
    </body>
    <body name="ent26" mocap="true" pos="5.5553 0.713 0.582" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.1845 0.158 0.132" rgba="0.691 0.657 0.4252 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.1845 0.158 0.132" rgba="0.691 0.657 0.4252 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.0995 2.4 1.3365" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.068 0.068 0.1365" rgba="0.2977 0.5493 0.6488 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.068 0.068 0.1365" rgba="0.2977 0.5493 0.6488 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.0995 2.059 1.2545" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0495 0.0495 0.0545" rgba="0.9529 0.9689 0.8895 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0495 0.0495 0.0545" rgba="0.9529 0.9689 0.8895 1"/>
    </body>
    <body name="ent29" mocap="true" pos="4.9 0.713 0.5705" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.1685 0.1445 0.1205" rgba="0.7573 0.671 0.4514 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.1685 0.1445 0.1205" rgba="0.7573 0.671 0.4514 1"/>
    </body>
    <body name="ent30" mocap="true" pos="6.506 4.428 0.606" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0775 0.006 0.006" rgba="0.0316 0.1481 0.7604 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0775 0.006 0.006" rgba="0.0316 0.1481 0.7604 1"/>
    </body>
    <body name="ent31" mocap="true" pos="4.056 4.2 0.488" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.097 0.097 0.038" rgba="0.2226 0.5755 0.7747 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.097 0.097 0.038" rgba="0.2226 0.5755 0.7747 1"/>
    </body>
    <body name="ent32" mocap="true" pos="6.3433 4.672 0.655" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.05 0.05 0.055" rgba="0.9494 0.8303 0.8274 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.05 0.05 0.055" rgba="0.9494 0.8303 0.8274 1"/>
    </body>
    <body name="ent33" mocap="true" pos="3.744 4.5467 0.4635" euler="0 0 1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.0265 0.096 0.0135" rgba="0.1395 0.0562 0.2147 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.0265 0.096 0.0135" rgba="0.1395 0.0562 0.2147 1"/>
    </body>
    <body name="ent34" mocap="true" pos="6.506 4.672 0.741" euler="0 0 1.5708">
      <geom name="ent34_box" type="box" pos="0 0 -50" size="0.0705 0.0705 0.141" rgba="0.2584 0.6225 0.6038 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 0" size="0.0705 0.0705 0.141" rgba="0.2584 0.6225 0.6038 1"/>
    </body>
    <body name="ent35" mocap="true" pos="3.744 3.8533 0.572" euler="0 0 1.5708">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.0585 0.0585 0.122" rgba="0.8155 0.7112 0.5231 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.0585 0.0585 0.122" rgba="0.8155 0.7112 0.5231 1"/>
    </body>
    <body name="ent36" mocap="true" pos="4.056 4.5467 0.46" euler="0 0 1.5708">
      <geom name="ent36_box" type="box" pos="0 0 0" size="0.036 0.0205 0.01" rgba="0.8837 0.813 0.359 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 -50" size="0.036 0.0205 0.01" rgba="0.8837 0.813 0.359 1"/>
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
    <text name="lacma.seed" data="21"/>
    <text name="lacma.size" data="6.75 6.25"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="Dresser"/>
    <text name="lacma.ent06" data="GarbageCan"/>
    <text name="lacma.ent07" data="Ottoman"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent11" data="Safe"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent00 spot=5"/>
    <text name="lacma.ent17" data="RemoteControl on=ent01 spot=0"/>
    <text name="lacma.ent18" data="KeyChain on=ent05 spot=4"/>
    <text name="lacma.ent19" data="CreditCard on=ent03 spot=0"/>
    <text name="lacma.ent20" data="Vase on=ent04 spot=0"/>
    <text name="lacma.ent21" data="CellPhone on=ent02 spot=4"/>
    <text name="lacma.ent22" data="Pencil on=ent04 spot=4"/>
    <text name="lacma.ent23" data="TissueBox on=ent04 spot=2"/>
    <text name="lacma.ent24" data="TissueBox on=ent03 spot=4"/>
    <text name="lacma.ent25" data="TissueBox on=ent05 spot=1"/>
    <text name="lacma.ent26" data="Box on=ent00 spot=2"/>
    <text name="lacma.ent27" data="Vase on=ent04 spot=3"/>
    <text name="lacma.ent28" data="Mug on=ent04 spot=5"/>
    <text name="lacma.ent29" data="Box on=ent00 spot=0"/>
    <text name="lacma.ent30" data="Pen on=ent03 spot=2"/>
    <text name="lacma.ent31" data="Bowl on=ent02 spot=3"/>
    <text name="lacma.ent32" data="Mug on=ent03 spot=1"/>
    <text name="lacma.ent33" data="RemoteControl on=ent02 spot=2"/>
    <text name="lacma.ent34" data="Vase on=ent03 spot=3"/>
    <text name="lacma.ent35" data="Statue on=ent02 spot=1"/>
    <text name="lacma.ent36" data="KeyChain on=ent02 spot=5"/>
  </custom>
  <keyframe>
    <key name="start" qpos="6.5 3.75 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
