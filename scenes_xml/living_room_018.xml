<mujoco model="living_room_018">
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
    <light name="sun" directional="true" pos="2.25 2.5 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.25 2.5 0" size="0 0 0.05" rgba="0.5628 0.4755 0.2797 1"/>
    <geom name="wall_s" type="box" pos="2.25 -0.05 1.3" size="2.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.8925 0.8325 0.7444 1"/>
    <geom name="wall_n" type="box" pos="2.25 5.05 1.3" size="2.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.8925 0.8325 0.7444 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.5 1.3" size="0.05 2.5 1.3" contype="0" conaffinity="1" rgba="0.8925 0.8325 0.7444 1"/>
    <geom name="wall_e" type="box" pos="4.55 2.5 1.3" size="0.05 2.5 1.3" contype="0" conaffinity="1" rgba="0.8925 0.8325 0.7444 1"/>
    <geom name="ceiling" type="box" pos="2.25 2.5 2.65" size="2.35 2.6 0.05" group="1" rgba="0.9371 0.8741 0.7817 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="4.064 2.6 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="0.969 0.336 0.225" rgba="0.3253 0.4365 0.662 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.336 0.4" size="0.969 0.1 0.4" rgba="0.2603 0.3492 0.5296 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="0.969 0.436 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.2155 3 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.6705 0.2155 0.255" rgba="0.3119 0.2395 0.3285 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.6705 0.2155 0.02" rgba="0.2495 0.1916 0.2628 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.6705 0.2155 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.85 1.6 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.428 0.257 0.025" rgba="0.4078 0.2258 0.1041 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.2568 0.1542 0.2" rgba="0.3263 0.1807 0.0833 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.428 0.257 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.2505 1.9 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2505 0.2505 0.025" rgba="0.6292 0.4869 0.3778 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1503 0.1503 0.275" rgba="0.5034 0.3895 0.3022 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2505 0.2505 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.6 4.822 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.458 0.178 0.58" rgba="0.5915 0.5283 0.4679 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.458 0.178 0.02" rgba="0.4732 0.4226 0.3743 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.458 0.178 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="1.35 4.822 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.178 0.178 0.26" rgba="0.242 0.2795 0.2975 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1602 0.1602 0.015" rgba="0.1936 0.2236 0.238 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.178 0.178 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="2.2 3 0" euler="0 0 1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.19" size="0.3015 0.3015 0.19" rgba="0.4367 0.3633 0.5006 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.4" size="0.3015 0.3015 0.02" rgba="0.3494 0.2906 0.4005 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.21" size="0.3015 0.3015 0.21" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.2585 4.65 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.2435 0.425" size="0.3105 0.015 0.425" rgba="0.6315 0.5637 0.3325 1"/>
      <geom name="ent10_left" type="box" pos="-0.2955 0 0.425" size="0.015 0.2585 0.425" rgba="0.6315 0.5637 0.3325 1"/>
      <geom name="ent10_right" type="box" pos="0.2955 0 0.425" size="0.015 0.2585 0.425" rgba="0.6315 0.5637 0.3325 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2805 0.2285 0.015" rgba="0.6315 0.5637 0.3325 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2805 0.2285 0.015" rgba="0.6315 0.5637 0.3325 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.3105 0.2585 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3105 0.2585 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.49" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3105 0.015 0.425" size="0.3105 0.015 0.425" rgba="0.5367 0.4791 0.2826 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="0.247 0.55 0" euler="0 0 -1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.232 0.275" size="0.247 0.015 0.275" rgba="0.3523 0.3009 0.4368 1"/>
      <geom name="ent11_left" type="box" pos="-0.232 0 0.275" size="0.015 0.247 0.275" rgba="0.3523 0.3009 0.4368 1"/>
      <geom name="ent11_right" type="box" pos="0.232 0 0.275" size="0.015 0.247 0.275" rgba="0.3523 0.3009 0.4368 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.535" size="0.217 0.217 0.015" rgba="0.3523 0.3009 0.4368 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.217 0.217 0.015" rgba="0.3523 0.3009 0.4368 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.275" size="0.247 0.247 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.247 0.247 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.6" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.247 0.015 0.275" size="0.247 0.015 0.275" rgba="0.2995 0.2557 0.3713 1" mass="1"/>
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
    <body name="ent13" pos="2.2 0.246 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.231 0.35" size="0.2705 0.015 0.35" rgba="0.6069 0.4755 0.3091 1"/>
      <geom name="ent13_left" type="box" pos="-0.2555 0 0.35" size="0.015 0.246 0.35" rgba="0.6069 0.4755 0.3091 1"/>
      <geom name="ent13_right" type="box" pos="0.2555 0 0.35" size="0.015 0.246 0.35" rgba="0.6069 0.4755 0.3091 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2405 0.216 0.015" rgba="0.6069 0.4755 0.3091 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2405 0.216 0.015" rgba="0.6069 0.4755 0.3091 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2705 0.246 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.261 0.35" size="0.2705 0.015 0.35" rgba="0.5159 0.4042 0.2628 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2105 0.216 0.015" rgba="0.4248 0.3328 0.2164 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="4.265 0.235 0.753" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.165 0.165 0.753" rgba="0.8997 0.7579 0.6568 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.165 0.165 0.753" rgba="0.8997 0.7579 0.6568 1"/>
    </body>
    <body name="ent16" mocap="true" pos="4.132 1.954 0.5765" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.177 0.1515 0.1265" rgba="0.7102 0.5943 0.3824 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.177 0.1515 0.1265" rgba="0.7102 0.5943 0.3824 1"/>
    </body>
    <body name="ent17" mocap="true" pos="4.132 2.6 0.4615" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.023 0.0835 0.0115" rgba="0.1059 0.0647 0.2098 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.023 0.0835 0.0115" rgba="0.1059 0.0647 0.2098 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.6 4.733 1.2105" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0365 0.021 0.0105" rgba="0.8584 0.7341 0.3679 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0365 0.021 0.0105" rgba="0.8584 0.7341 0.3679 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.0947 0.39 0.0945" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.039 0.0255 0.0045" rgba="0.2394 0.4763 0.7785 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.039 0.0255 0.0045" rgba="0.2394 0.4763 0.7785 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.1253 1.9 0.7345" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0675 0.0675 0.1345" rgba="0.3786 0.6123 0.6623 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0675 0.0675 0.1345" rgba="0.3786 0.6123 0.6623 1"/>
    </body>
    <body name="ent21" mocap="true" pos="1.5647 1.4715 0.589" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0695 0.0695 0.139" rgba="0.2474 0.5321 0.5939 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0695 0.0695 0.139" rgba="0.2474 0.5321 0.5939 1"/>
    </body>
    <body name="ent22" mocap="true" pos="4.132 3.246 0.5875" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.1925 0.165 0.1375" rgba="0.7416 0.5272 0.4634 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.1925 0.165 0.1375" rgba="0.7416 0.5272 0.4634 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.2947 4.733 1.205" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.083 0.005 0.005" rgba="0.9121 0.8366 0.0445 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.083 0.005 0.005" rgba="0.9121 0.8366 0.0445 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.1253 2.067 0.7385" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.069 0.069 0.1385" rgba="0.2472 0.679 0.5737 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.069 0.069 0.1385" rgba="0.2472 0.679 0.5737 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.3727 4.65 0.0675" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0965 0.0965 0.0375" rgba="0.3515 0.4691 0.914 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0965 0.0965 0.0375" rgba="0.3515 0.4691 0.914 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.9053 4.733 1.205" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.044 0.0285 0.005" rgba="0.2304 0.5454 0.7694 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.044 0.0285 0.005" rgba="0.2304 0.5454 0.7694 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.1443 4.837 0.0855" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.0505 0.0505 0.0555" rgba="0.9468 0.9707 0.8346 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.0505 0.0505 0.0555" rgba="0.9468 0.9707 0.8346 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.3757 1.9 0.6045" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.08 0.0045 0.0045" rgba="0.9738 0.806 0.143 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.08 0.0045 0.0045" rgba="0.9738 0.806 0.143 1"/>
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
    <text name="lacma.room_type" data="living_room"/>
    <text name="lacma.seed" data="18"/>
    <text name="lacma.size" data="4.5 5"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="Ottoman"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent11" data="Safe"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent00 spot=4"/>
    <text name="lacma.ent17" data="RemoteControl on=ent00 spot=3"/>
    <text name="lacma.ent18" data="KeyChain on=ent04 spot=0"/>
    <text name="lacma.ent19" data="CreditCard on=ent13 spot=0"/>
    <text name="lacma.ent20" data="Vase on=ent03 spot=3"/>
    <text name="lacma.ent21" data="Vase on=ent02 spot=4"/>
    <text name="lacma.ent22" data="Box on=ent00 spot=5"/>
    <text name="lacma.ent23" data="Pencil on=ent04 spot=2"/>
    <text name="lacma.ent24" data="Vase on=ent03 spot=4"/>
    <text name="lacma.ent25" data="Bowl on=ent10 spot=0"/>
    <text name="lacma.ent26" data="CreditCard on=ent04 spot=1"/>
    <text name="lacma.ent27" data="Mug on=ent10 spot=4"/>
    <text name="lacma.ent28" data="Pencil on=ent03 spot=0"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1 0.5 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
