<mujoco model="living_room_031">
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
    <light name="sun" directional="true" pos="2.5 2.5 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.5 2.5 0" size="0 0 0.05" rgba="0.5705 0.4655 0.2613 1"/>
    <geom name="wall_s" type="box" pos="2.5 -0.05 1.3" size="2.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8126 0.8559 0.8385 1"/>
    <geom name="wall_n" type="box" pos="2.5 5.05 1.3" size="2.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8126 0.8559 0.8385 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.5 1.3" size="0.05 2.5 1.3" contype="0" conaffinity="1" rgba="0.8126 0.8559 0.8385 1"/>
    <geom name="wall_e" type="box" pos="5.05 2.5 1.3" size="0.05 2.5 1.3" contype="0" conaffinity="1" rgba="0.8126 0.8559 0.8385 1"/>
    <geom name="ceiling" type="box" pos="2.5 2.5 2.65" size="2.6 2.6 0.05" group="1" rgba="0.8532 0.8987 0.8804 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.3 4.5785 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="0.9365 0.3215 0.225" rgba="0.2976 0.3726 0.6247 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.3215 0.4" size="0.9365 0.1 0.4" rgba="0.2381 0.2981 0.4998 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="0.9365 0.4215 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="4.785 1.65 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.6685 0.215 0.255" rgba="0.2294 0.3113 0.2401 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.6685 0.215 0.02" rgba="0.1835 0.249 0.1921 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.6685 0.215 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.5 1.7 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.571 0.3425 0.025" rgba="0.3893 0.2771 0.191 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.3426 0.2055 0.2" rgba="0.3114 0.2216 0.1528 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.571 0.3425 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2.85 0.2825 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2825 0.2825 0.025" rgba="0.645 0.3747 0.3046 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1695 0.1695 0.275" rgba="0.516 0.2998 0.2437 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2825 0.2825 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.181 1 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.465 0.181 0.58" rgba="0.7293 0.572 0.3956 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.465 0.181 0.02" rgba="0.5835 0.4576 0.3165 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.465 0.181 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="1 0.1835 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1835 0.1835 0.26" rgba="0.2507 0.2811 0.3589 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1651 0.1651 0.015" rgba="0.2005 0.2249 0.2871 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1835 0.1835 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="1.1 3.3 0" euler="0 0 1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.19" size="0.2975 0.2975 0.19" rgba="0.474 0.3564 0.5705 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.4" size="0.2975 0.2975 0.02" rgba="0.3792 0.2852 0.4564 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.21" size="0.2975 0.2975 0.21" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="1.9 0.2265 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.2115 0.425" size="0.272 0.015 0.425" rgba="0.6864 0.53 0.3908 1"/>
      <geom name="ent10_left" type="box" pos="-0.257 0 0.425" size="0.015 0.2265 0.425" rgba="0.6864 0.53 0.3908 1"/>
      <geom name="ent10_right" type="box" pos="0.257 0 0.425" size="0.015 0.2265 0.425" rgba="0.6864 0.53 0.3908 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.242 0.1965 0.015" rgba="0.6864 0.53 0.3908 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.242 0.1965 0.015" rgba="0.6864 0.53 0.3908 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.272 0.2265 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.272 0.2265 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.93" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.272 0.015 0.425" size="0.272 0.015 0.425" rgba="0.5835 0.4505 0.3322 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="1.5 4.7695 0" euler="0 0 3.1416">
      <geom name="ent11_back" type="box" pos="0 -0.2155 0.275" size="0.2305 0.015 0.275" rgba="0.4029 0.3682 0.3292 1"/>
      <geom name="ent11_left" type="box" pos="-0.2155 0 0.275" size="0.015 0.2305 0.275" rgba="0.4029 0.3682 0.3292 1"/>
      <geom name="ent11_right" type="box" pos="0.2155 0 0.275" size="0.015 0.2305 0.275" rgba="0.4029 0.3682 0.3292 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.535" size="0.2005 0.2005 0.015" rgba="0.4029 0.3682 0.3292 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2005 0.2005 0.015" rgba="0.4029 0.3682 0.3292 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.275" size="0.2305 0.2305 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2305 0.2305 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.39" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2305 0.015 0.275" size="0.2305 0.015 0.275" rgba="0.3424 0.313 0.2798 1" mass="1"/>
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
    <body name="ent13" pos="4.7165 3.6 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2685 0.35" size="0.312 0.015 0.35" rgba="0.4919 0.3759 0.2248 1"/>
      <geom name="ent13_left" type="box" pos="-0.297 0 0.35" size="0.015 0.2835 0.35" rgba="0.4919 0.3759 0.2248 1"/>
      <geom name="ent13_right" type="box" pos="0.297 0 0.35" size="0.015 0.2835 0.35" rgba="0.4919 0.3759 0.2248 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.282 0.2535 0.015" rgba="0.4919 0.3759 0.2248 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.282 0.2535 0.015" rgba="0.4919 0.3759 0.2248 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.312 0.2835 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2985 0.35" size="0.312 0.015 0.35" rgba="0.4181 0.3196 0.1911 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.252 0.2535 0.015" rgba="0.3443 0.2632 0.1574 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="4.763 0.237 0.7635" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.167 0.167 0.7635" rgba="0.8084 0.8409 0.6815 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.167 0.167 0.7635" rgba="0.8084 0.8409 0.6815 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.1193 1.8713 0.563" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1585 0.136 0.113" rgba="0.7984 0.6161 0.3821 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1585 0.136 0.113" rgba="0.7984 0.6161 0.3821 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.6757 4.3178 0.4615" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.023 0.0825 0.0115" rgba="0.1222 0.077 0.1893 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.023 0.0825 0.0115" rgba="0.1222 0.077 0.1893 1"/>
    </body>
    <body name="ent18" mocap="true" pos="4.7165 3.474 0.1005" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0375 0.0215 0.0105" rgba="0.7793 0.8152 0.3103 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0375 0.0215 0.0105" rgba="0.7793 0.8152 0.3103 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.5 1.5287 0.455" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.043 0.028 0.005" rgba="0.1247 0.4872 0.851 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.043 0.028 0.005" rgba="0.1247 0.4872 0.851 1"/>
    </body>
    <body name="ent20" mocap="true" pos="2.5 1.8713 0.5815" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0655 0.0655 0.1315" rgba="0.3574 0.6159 0.6211 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0655 0.0655 0.1315" rgba="0.3574 0.6159 0.6211 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.2715 0.69 1.3185" euler="0 0 -1.5708">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.057 0.057 0.1185" rgba="0.7987 0.7777 0.5545 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.057 0.057 0.1185" rgba="0.7987 0.7777 0.5545 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.8807 1.8713 0.506" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.051 0.051 0.056" rgba="0.9664 0.9566 0.7785 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.051 0.051 0.056" rgba="0.9664 0.9566 0.7785 1"/>
    </body>
    <body name="ent23" mocap="true" pos="4.785 1.7614 0.5615" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.023 0.0825 0.0115" rgba="0.1298 0.1356 0.085 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.023 0.0825 0.0115" rgba="0.1298 0.1356 0.085 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.0905 1.31 1.2045" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.077 0.0045 0.0045" rgba="0.9654 0.7477 0.1307 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.077 0.0045 0.0045" rgba="0.9654 0.7477 0.1307 1"/>
    </body>
    <body name="ent25" mocap="true" pos="3.0383 0.4237 0.7285" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0615 0.0615 0.1285" rgba="0.6711 0.7748 0.5222 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0615 0.0615 0.1285" rgba="0.6711 0.7748 0.5222 1"/>
    </body>
    <body name="ent26" mocap="true" pos="2.8807 1.5287 0.4555" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.0465 0.03 0.0055" rgba="0.1241 0.5597 0.7869 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.0465 0.03 0.0055" rgba="0.1241 0.5597 0.7869 1"/>
    </body>
    <body name="ent27" mocap="true" pos="4.785 1.9843 0.6955" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.073 0.073 0.1455" rgba="0.3001 0.5349 0.6193 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.073 0.073 0.1455" rgba="0.3001 0.5349 0.6193 1"/>
    </body>
    <body name="ent28" mocap="true" pos="3.9243 4.3178 0.5745" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.174 0.1495 0.1245" rgba="0.7163 0.6787 0.3707 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.174 0.1495 0.1245" rgba="0.7163 0.6787 0.3707 1"/>
    </body>
    <body name="ent29" mocap="true" pos="4.785 1.3157 0.57" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.1105 0.0805 0.02" rgba="0.5481 0.1909 0.323 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.1105 0.0805 0.02" rgba="0.5481 0.1909 0.323 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.0905 0.69 1.209" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.032 0.0185 0.009" rgba="0.8592 0.7969 0.2377 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.032 0.0185 0.009" rgba="0.8592 0.7969 0.2377 1"/>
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
    <text name="lacma.seed" data="31"/>
    <text name="lacma.size" data="5 5"/>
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
    <text name="lacma.ent16" data="Box on=ent02 spot=1"/>
    <text name="lacma.ent17" data="RemoteControl on=ent00 spot=2"/>
    <text name="lacma.ent18" data="KeyChain on=ent13 spot=2"/>
    <text name="lacma.ent19" data="CreditCard on=ent02 spot=3"/>
    <text name="lacma.ent20" data="Vase on=ent02 spot=0"/>
    <text name="lacma.ent21" data="Statue on=ent04 spot=2"/>
    <text name="lacma.ent22" data="Mug on=ent02 spot=2"/>
    <text name="lacma.ent23" data="RemoteControl on=ent01 spot=1"/>
    <text name="lacma.ent24" data="Pencil on=ent04 spot=4"/>
    <text name="lacma.ent25" data="Statue on=ent03 spot=2"/>
    <text name="lacma.ent26" data="CreditCard on=ent02 spot=5"/>
    <text name="lacma.ent27" data="Vase on=ent01 spot=3"/>
    <text name="lacma.ent28" data="Box on=ent00 spot=1"/>
    <text name="lacma.ent29" data="Book on=ent01 spot=2"/>
    <text name="lacma.ent30" data="KeyChain on=ent04 spot=5"/>
  </custom>
  <keyframe>
    <key name="start" qpos="4 2.25 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
