<mujoco model="living_room_042">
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
    <light name="sun" directional="true" pos="3.125 2.75 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.125 2.75 0" size="0 0 0.05" rgba="0.5914 0.4013 0.3038 1"/>
    <geom name="wall_s" type="box" pos="3.125 -0.05 1.3" size="3.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.8741 0.8493 0.7472 1"/>
    <geom name="wall_n" type="box" pos="3.125 5.55 1.3" size="3.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.8741 0.8493 0.7472 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.75 1.3" size="0.05 2.75 1.3" contype="0" conaffinity="1" rgba="0.8741 0.8493 0.7472 1"/>
    <geom name="wall_e" type="box" pos="6.3 2.75 1.3" size="0.05 2.75 1.3" contype="0" conaffinity="1" rgba="0.8741 0.8493 0.7472 1"/>
    <geom name="ceiling" type="box" pos="3.125 2.75 2.65" size="3.225 2.85 0.05" group="1" rgba="0.9178 0.8918 0.7846 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.2 0.403 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="0.895 0.303 0.225" rgba="0.2453 0.4733 0.6613 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.303 0.4" size="0.895 0.1 0.4" rgba="0.1962 0.3786 0.5291 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="0.895 0.403 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.1915 2.6 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.5955 0.1915 0.255" rgba="0.2425 0.3184 0.2259 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.5955 0.1915 0.02" rgba="0.194 0.2548 0.1807 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.5955 0.1915 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="4.6 3.05 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.446 0.2675 0.025" rgba="0.4297 0.2211 0.2536 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.2676 0.1605 0.2" rgba="0.3437 0.1769 0.2028 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.446 0.2675 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.273 4.85 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.273 0.273 0.025" rgba="0.6421 0.3772 0.2524 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1638 0.1638 0.275" rgba="0.5136 0.3017 0.2019 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.273 0.273 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="4.7 0.4105 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0.1 0.225" size="0.4105 0.3105 0.225" rgba="0.5434 0.2955 0.3565 1"/>
      <geom name="ent04_v1" type="box" pos="0 -0.3105 0.4" size="0.4105 0.1 0.4" rgba="0.4348 0.2364 0.2852 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.4" size="0.4105 0.4105 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="4.65 5.335 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.58" size="0.4245 0.165 0.58" rgba="0.7134 0.519 0.3542 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.18" size="0.4245 0.165 0.02" rgba="0.5707 0.4152 0.2834 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.6" size="0.4245 0.165 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.275 0.95 0" euler="0 0 -1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.43" size="0.6055 0.275 0.43" rgba="0.4287 0.2107 0.1791 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.88" size="0.6055 0.275 0.02" rgba="0.343 0.1686 0.1433 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.45" size="0.6055 0.275 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="5.5 0.2 0" euler="0 0 0">
      <geom name="ent07_v0" type="box" pos="0 0 0.26" size="0.2 0.2 0.26" rgba="0.2869 0.2804 0.3551 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.535" size="0.18 0.18 0.015" rgba="0.2295 0.2243 0.2841 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.275" size="0.2 0.2 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3.05 5.2455 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.2395 0.425" size="0.3055 0.015 0.425" rgba="0.6961 0.5581 0.3723 1"/>
      <geom name="ent10_left" type="box" pos="-0.2905 0 0.425" size="0.015 0.2545 0.425" rgba="0.6961 0.5581 0.3723 1"/>
      <geom name="ent10_right" type="box" pos="0.2905 0 0.425" size="0.015 0.2545 0.425" rgba="0.6961 0.5581 0.3723 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2755 0.2245 0.015" rgba="0.6961 0.5581 0.3723 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2755 0.2245 0.015" rgba="0.6961 0.5581 0.3723 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.3055 0.2545 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3055 0.2545 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.42" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3055 0.015 0.425" size="0.3055 0.015 0.425" rgba="0.5917 0.4744 0.3165 1" mass="1"/>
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
    <body name="ent13" pos="5.5 5.248 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.237 0.35" size="0.277 0.015 0.35" rgba="0.4795 0.389 0.3616 1"/>
      <geom name="ent13_left" type="box" pos="-0.262 0 0.35" size="0.015 0.252 0.35" rgba="0.4795 0.389 0.3616 1"/>
      <geom name="ent13_right" type="box" pos="0.262 0 0.35" size="0.015 0.252 0.35" rgba="0.4795 0.389 0.3616 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.247 0.222 0.015" rgba="0.4795 0.389 0.3616 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.247 0.222 0.015" rgba="0.4795 0.389 0.3616 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.277 0.252 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.267 0.35" size="0.277 0.015 0.35" rgba="0.4076 0.3306 0.3074 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.217 0.222 0.015" rgba="0.3356 0.2723 0.2531 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="6.0125 0.2375 0.7665" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1675 0.1675 0.7665" rgba="0.8117 0.7601 0.6581 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1675 0.1675 0.7665" rgba="0.8117 0.7601 0.6581 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.6033 0.3515 0.569" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1665 0.1425 0.119" rgba="0.7514 0.608 0.3291 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1665 0.1425 0.119" rgba="0.7514 0.608 0.3291 1"/>
    </body>
    <body name="ent17" mocap="true" pos="4.9737 0.3553 0.4615" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0235 0.084 0.0115" rgba="0.0625 0.1984 0.1552 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0235 0.084 0.0115" rgba="0.0625 0.1984 0.1552 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.1915 3.0963 0.5595" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0325 0.0185 0.0095" rgba="0.8548 0.6938 0.2847 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0325 0.0185 0.0095" rgba="0.8548 0.6938 0.2847 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.1375 0.95 0.905" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.042 0.027 0.005" rgba="0.1749 0.5666 0.7393 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.042 0.027 0.005" rgba="0.1749 0.5666 0.7393 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.4095 4.668 0.737" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0685 0.0685 0.137" rgba="0.3337 0.5284 0.6276 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0685 0.0685 0.137" rgba="0.3337 0.5284 0.6276 1"/>
    </body>
    <body name="ent21" mocap="true" pos="4.367 5.2525 1.2535" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.0485 0.0485 0.0535" rgba="0.9226 0.8357 0.8769 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.0485 0.0485 0.0535" rgba="0.9226 0.8357 0.8769 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.2337 5.3578 0.0805" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.046 0.046 0.0505" rgba="0.842 0.8458 0.8739 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.046 0.046 0.0505" rgba="0.842 0.8458 0.8739 1"/>
    </body>
    <body name="ent23" mocap="true" pos="4.65 5.4175 1.2765" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0385 0.0385 0.0765" rgba="0.9053 0.8207 0.7417 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0385 0.0385 0.0765" rgba="0.9053 0.8207 0.7417 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.1365 4.85 0.6055" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0715 0.0055 0.0055" rgba="0.09 0.2186 0.718 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0715 0.0055 0.0055" rgba="0.09 0.2186 0.718 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.4125 0.95 0.954" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.108 0.0645 0.054" rgba="0.5986 0.6792 0.9237 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.108 0.0645 0.054" rgba="0.5986 0.6792 0.9237 1"/>
    </body>
    <body name="ent26" mocap="true" pos="4.3027 3.1838 0.4715" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.1175 0.0855 0.0215" rgba="0.6235 0.1833 0.207 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.1175 0.0855 0.0215" rgba="0.6235 0.1833 0.207 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.1365 5.032 0.6595" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.054 0.054 0.0595" rgba="0.8901 0.8326 0.8854 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.054 0.054 0.0595" rgba="0.8901 0.8326 0.8854 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.4095 5.032 0.7325" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0635 0.0635 0.1325" rgba="0.6864 0.7428 0.6739 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0635 0.0635 0.1325" rgba="0.6864 0.7428 0.6739 1"/>
    </body>
    <body name="ent29" mocap="true" pos="4.367 5.4175 1.2045" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0385 0.025 0.0045" rgba="0.2612 0.4654 0.8436 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0385 0.025 0.0045" rgba="0.2612 0.4654 0.8436 1"/>
    </body>
    <body name="ent30" mocap="true" pos="4.933 5.4175 1.247" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.094 0.0565 0.047" rgba="0.6315 0.6833 0.8627 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.094 0.0565 0.047" rgba="0.6315 0.6833 0.8627 1"/>
    </body>
    <body name="ent31" mocap="true" pos="3.2 0.3515 0.46" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.147 0.098 0.01" rgba="0.9081 0.8346 0.8845 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.147 0.098 0.01" rgba="0.9081 0.8346 0.8845 1"/>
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
    <text name="lacma.seed" data="42"/>
    <text name="lacma.size" data="6.25 5.5"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="ArmChair"/>
    <text name="lacma.ent05" data="Shelf"/>
    <text name="lacma.ent06" data="Dresser"/>
    <text name="lacma.ent07" data="GarbageCan"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent00 spot=4"/>
    <text name="lacma.ent17" data="RemoteControl on=ent04 spot=5"/>
    <text name="lacma.ent18" data="KeyChain on=ent01 spot=4"/>
    <text name="lacma.ent19" data="CreditCard on=ent06 spot=3"/>
    <text name="lacma.ent20" data="Vase on=ent03 spot=2"/>
    <text name="lacma.ent21" data="Mug on=ent05 spot=2"/>
    <text name="lacma.ent22" data="Mug on=ent10 spot=4"/>
    <text name="lacma.ent23" data="Candle on=ent05 spot=3"/>
    <text name="lacma.ent24" data="Pen on=ent03 spot=3"/>
    <text name="lacma.ent25" data="TissueBox on=ent06 spot=0"/>
    <text name="lacma.ent26" data="Book on=ent02 spot=1"/>
    <text name="lacma.ent27" data="Mug on=ent03 spot=4"/>
    <text name="lacma.ent28" data="Statue on=ent03 spot=1"/>
    <text name="lacma.ent29" data="CreditCard on=ent05 spot=5"/>
    <text name="lacma.ent30" data="TissueBox on=ent05 spot=4"/>
    <text name="lacma.ent31" data="Newspaper on=ent00 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="4 4.75 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
