<mujoco model="bedroom_041">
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
    <light name="sun" directional="true" pos="2.125 2.75 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.125 2.75 0" size="0 0 0.05" rgba="0.5584 0.4803 0.3038 1"/>
    <geom name="wall_s" type="box" pos="2.125 -0.05 1.3" size="2.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.8862 0.8296 0.7448 1"/>
    <geom name="wall_n" type="box" pos="2.125 5.55 1.3" size="2.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.8862 0.8296 0.7448 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.75 1.3" size="0.05 2.75 1.3" contype="0" conaffinity="1" rgba="0.8862 0.8296 0.7448 1"/>
    <geom name="wall_e" type="box" pos="4.3 2.75 1.3" size="0.05 2.75 1.3" contype="0" conaffinity="1" rgba="0.8862 0.8296 0.7448 1"/>
    <geom name="ceiling" type="box" pos="2.125 2.75 2.65" size="2.225 2.85 0.05" group="1" rgba="0.9305 0.8711 0.782 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="1 0.9035 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.723 0.8535 0.3" rgba="0.7795 0.7753 0.9422 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.8535 0.5" size="0.723 0.05 0.5" rgba="0.6236 0.6202 0.7537 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.723 0.9035 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.7 5.197 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.6055 0.303 0.025" rgba="0.5102 0.3108 0.2822 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.3633 0.1818 0.35" rgba="0.4082 0.2487 0.2258 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.6055 0.303 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.2385 2.7 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.5245 0.2385 0.43" rgba="0.3657 0.333 0.147 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.5245 0.2385 0.02" rgba="0.2926 0.2664 0.1176 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.5245 0.2385 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2.85 0.24 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.24 0.24 0.025" rgba="0.642 0.3709 0.2869 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.144 0.144 0.275" rgba="0.5136 0.2967 0.2296 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.24 0.24 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="4.0765 2.7 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1735 0.1735 0.26" rgba="0.3521 0.2899 0.3343 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1561 0.1561 0.015" rgba="0.2817 0.2319 0.2674 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1735 0.1735 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="3.6 0.2725 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 0 0.575" size="0.2725 0.2725 0.025" rgba="0.5524 0.4136 0.3749 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.275" size="0.1635 0.1635 0.275" rgba="0.4419 0.3309 0.2999 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.3" size="0.2725 0.2725 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.254 3.75 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.239 0.425" size="0.305 0.015 0.425" rgba="0.6094 0.4655 0.3226 1"/>
      <geom name="ent10_left" type="box" pos="-0.29 0 0.425" size="0.015 0.254 0.425" rgba="0.6094 0.4655 0.3226 1"/>
      <geom name="ent10_right" type="box" pos="0.29 0 0.425" size="0.015 0.254 0.425" rgba="0.6094 0.4655 0.3226 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.275 0.224 0.015" rgba="0.6094 0.4655 0.3226 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.275 0.224 0.015" rgba="0.6094 0.4655 0.3226 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.305 0.254 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.305 0.254 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.41" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.305 0.015 0.425" size="0.305 0.015 0.425" rgba="0.518 0.3957 0.2742 1" mass="1"/>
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
    <body name="ent13" pos="3.65 5.23 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.255 0.35" size="0.2965 0.015 0.35" rgba="0.4841 0.4755 0.3424 1"/>
      <geom name="ent13_left" type="box" pos="-0.2815 0 0.35" size="0.015 0.27 0.35" rgba="0.4841 0.4755 0.3424 1"/>
      <geom name="ent13_right" type="box" pos="0.2815 0 0.35" size="0.015 0.27 0.35" rgba="0.4841 0.4755 0.3424 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2665 0.24 0.015" rgba="0.4841 0.4755 0.3424 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2665 0.24 0.015" rgba="0.4841 0.4755 0.3424 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2965 0.27 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.285 0.35" size="0.2965 0.015 0.35" rgba="0.4115 0.4041 0.291 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2365 0.24 0.015" rgba="0.3389 0.3328 0.2397 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="1.1037 5.3485 0.9705" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1075 0.1075 0.2205" rgba="0.9741 0.8964 0.5577 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1075 0.1075 0.2205" rgba="0.9741 0.8964 0.5577 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.7363 0.4542 0.621" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.116 0.0845 0.021" rgba="0.6347 0.1383 0.2741 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.116 0.0845 0.021" rgba="0.6347 0.1383 0.2741 1"/>
    </body>
    <body name="ent17" mocap="true" pos="3.01 0.12 0.607" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0385 0.072 0.007" rgba="0.1021 0.1134 0.0915 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0385 0.072 0.007" rgba="0.1021 0.1134 0.0915 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.366 3.5667 0.086" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0505 0.0505 0.056" rgba="0.9596 0.8997 0.8608 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0505 0.0505 0.056" rgba="0.9596 0.8997 0.8608 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.1193 2.7 0.95" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.06 0.035 0.05" rgba="0.7686 0.3454 0.2449 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.06 0.035 0.05" rgba="0.7686 0.3454 0.2449 1"/>
    </body>
    <body name="ent20" mocap="true" pos="2.85 0.36 0.6055" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.09 0.0055 0.0055" rgba="0.98 0.8251 0.154 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.09 0.0055 0.0055" rgba="0.98 0.8251 0.154 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.2963 5.0455 0.755" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.057 0.057 0.005" rgba="0.7965 0.9184 0.8297 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.057 0.057 0.005" rgba="0.7965 0.9184 0.8297 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.4637 0.2725 0.6055" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.071 0.0055 0.0055" rgba="0.0584 0.2157 0.7117 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.071 0.0055 0.0055" rgba="0.0584 0.2157 0.7117 1"/>
    </body>
    <body name="ent23" mocap="true" pos="1.1037 5.0455 0.755" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0585 0.0585 0.005" rgba="0.9015 0.81 0.8387 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0585 0.0585 0.005" rgba="0.9015 0.81 0.8387 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.3577 3.0497 0.932" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.082 0.082 0.032" rgba="0.3548 0.4789 0.7741 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.082 0.082 0.032" rgba="0.3548 0.4789 0.7741 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.1193 2.3503 0.9105" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.036 0.0205 0.0105" rgba="0.7851 0.7668 0.31 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.036 0.0205 0.0105" rgba="0.7851 0.7668 0.31 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.3577 2.7 0.9205" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.113 0.0825 0.0205" rgba="0.5719 0.2514 0.2117 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.113 0.0825 0.0205" rgba="0.5719 0.2514 0.2117 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.2963 5.3485 0.7635" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.154 0.1085 0.0135" rgba="0.3788 0.3116 0.3523 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.154 0.1085 0.0135" rgba="0.3788 0.3116 0.3523 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.3577 2.3503 0.9045" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.04 0.026 0.0045" rgba="0.2119 0.5479 0.7877 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.04 0.026 0.0045" rgba="0.2119 0.5479 0.7877 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.7 5.3485 0.7995" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0595 0.0345 0.0495" rgba="0.8784 0.2262 0.268 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0595 0.0345 0.0495" rgba="0.8784 0.2262 0.268 1"/>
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
    <text name="lacma.room_type" data="bedroom"/>
    <text name="lacma.seed" data="41"/>
    <text name="lacma.size" data="4.25 5.5"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="SideTable"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent01 spot=4"/>
    <text name="lacma.ent16" data="Book on=ent05 spot=1"/>
    <text name="lacma.ent17" data="CellPhone on=ent03 spot=5"/>
    <text name="lacma.ent18" data="Mug on=ent10 spot=2"/>
    <text name="lacma.ent19" data="AlarmClock on=ent02 spot=3"/>
    <text name="lacma.ent20" data="Pencil on=ent03 spot=0"/>
    <text name="lacma.ent21" data="CD on=ent01 spot=2"/>
    <text name="lacma.ent22" data="Pen on=ent05 spot=2"/>
    <text name="lacma.ent23" data="CD on=ent01 spot=1"/>
    <text name="lacma.ent24" data="Bowl on=ent02 spot=1"/>
    <text name="lacma.ent25" data="KeyChain on=ent02 spot=5"/>
    <text name="lacma.ent26" data="Book on=ent02 spot=0"/>
    <text name="lacma.ent27" data="Laptop on=ent01 spot=5"/>
    <text name="lacma.ent28" data="CreditCard on=ent02 spot=2"/>
    <text name="lacma.ent29" data="AlarmClock on=ent01 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="3 3.25 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
