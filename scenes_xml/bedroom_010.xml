<mujoco model="bedroom_010">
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
    <light name="sun" directional="true" pos="2.875 2.25 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.875 2.25 0" size="0 0 0.05" rgba="0.649 0.5325 0.3127 1"/>
    <geom name="wall_s" type="box" pos="2.875 -0.05 1.3" size="2.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.892 0.8106 0.8215 1"/>
    <geom name="wall_n" type="box" pos="2.875 4.55 1.3" size="2.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.892 0.8106 0.8215 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.25 1.3" size="0.05 2.25 1.3" contype="0" conaffinity="1" rgba="0.892 0.8106 0.8215 1"/>
    <geom name="wall_e" type="box" pos="5.8 2.25 1.3" size="0.05 2.25 1.3" contype="0" conaffinity="1" rgba="0.892 0.8106 0.8215 1"/>
    <geom name="ceiling" type="box" pos="2.875 2.25 2.65" size="2.975 2.35 0.05" group="1" rgba="0.9366 0.8512 0.8626 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="1.1 3.541 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.7675 0.909 0.3" rgba="0.9041 0.8755 0.9483 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.909 0.5" size="0.7675 0.05 0.5" rgba="0.7233 0.7004 0.7587 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.7675 0.959 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="2.5 4.216 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.568 0.284 0.025" rgba="0.5113 0.308 0.29 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.3408 0.1704 0.35" rgba="0.409 0.2464 0.232 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.568 0.284 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="4 4.22 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.616 0.28 0.43" rgba="0.3733 0.2825 0.1659 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.616 0.28 0.02" rgba="0.2987 0.226 0.1327 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.616 0.28 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="3.2 0.2565 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2565 0.2565 0.025" rgba="0.5848 0.4422 0.3792 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1539 0.1539 0.275" rgba="0.4679 0.3537 0.3034 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2565 0.2565 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="5.57 1.35 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.4635 0.18 0.58" rgba="0.6781 0.4928 0.4103 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.4635 0.18 0.02" rgba="0.5425 0.3943 0.3283 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.4635 0.18 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="5.5835 4.05 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1665 0.1665 0.26" rgba="0.348 0.3242 0.2529 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1499 0.1499 0.015" rgba="0.2784 0.2593 0.2023 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1665 0.1665 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="5.5075 3.55 0" euler="0 0 1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.575" size="0.2425 0.2425 0.025" rgba="0.6121 0.3862 0.3357 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.275" size="0.1455 0.1455 0.275" rgba="0.4897 0.3089 0.2686 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.3" size="0.2425 0.2425 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.45 0.268 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.253 0.425" size="0.3215 0.015 0.425" rgba="0.6064 0.4604 0.4049 1"/>
      <geom name="ent10_left" type="box" pos="-0.3065 0 0.425" size="0.015 0.268 0.425" rgba="0.6064 0.4604 0.4049 1"/>
      <geom name="ent10_right" type="box" pos="0.3065 0 0.425" size="0.015 0.268 0.425" rgba="0.6064 0.4604 0.4049 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2915 0.238 0.015" rgba="0.6064 0.4604 0.4049 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2915 0.238 0.015" rgba="0.6064 0.4604 0.4049 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.3215 0.268 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3215 0.268 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.67" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3215 0.015 0.425" size="0.3215 0.015 0.425" rgba="0.5154 0.3913 0.3442 1" mass="1"/>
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
    <body name="ent13" pos="5.15 0.219 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.204 0.35" size="0.2405 0.015 0.35" rgba="0.5684 0.4747 0.3736 1"/>
      <geom name="ent13_left" type="box" pos="-0.2255 0 0.35" size="0.015 0.219 0.35" rgba="0.5684 0.4747 0.3736 1"/>
      <geom name="ent13_right" type="box" pos="0.2255 0 0.35" size="0.015 0.219 0.35" rgba="0.5684 0.4747 0.3736 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2105 0.189 0.015" rgba="0.5684 0.4747 0.3736 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2105 0.189 0.015" rgba="0.5684 0.4747 0.3736 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2405 0.219 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.234 0.35" size="0.2405 0.015 0.35" rgba="0.4831 0.4035 0.3175 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.1805 0.189 0.015" rgba="0.3979 0.3323 0.2615 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="5.5365 2.85 0" euler="0 0 1.5708">
      <geom name="ent14_back" type="box" pos="0 -0.1985 0.35" size="0.235 0.015 0.35" rgba="0.6121 0.3541 0.254 1"/>
      <geom name="ent14_left" type="box" pos="-0.22 0 0.35" size="0.015 0.2135 0.35" rgba="0.6121 0.3541 0.254 1"/>
      <geom name="ent14_right" type="box" pos="0.22 0 0.35" size="0.015 0.2135 0.35" rgba="0.6121 0.3541 0.254 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.205 0.1835 0.015" rgba="0.6121 0.3541 0.254 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.205 0.1835 0.015" rgba="0.6121 0.3541 0.254 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.235 0.2135 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.2285 0.35" size="0.235 0.015 0.35" rgba="0.5203 0.301 0.2159 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.175 0.1835 0.015" rgba="0.4285 0.2479 0.1778 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="2.8787 4.074 0.977" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.111 0.111 0.227" rgba="0.9245 0.9235 0.6188 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.111 0.111 0.227" rgba="0.9245 0.9235 0.6188 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.5 4.074 0.77" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.111 0.0805 0.02" rgba="0.5282 0.2038 0.2124 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.111 0.0805 0.02" rgba="0.5282 0.2038 0.2124 1"/>
    </body>
    <body name="ent17" mocap="true" pos="4 4.36 0.908" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.044 0.082 0.008" rgba="0.0643 0.1669 0.1723 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.044 0.082 0.008" rgba="0.0643 0.1669 0.1723 1"/>
    </body>
    <body name="ent18" mocap="true" pos="5.5075 3.6713 0.652" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0475 0.0475 0.052" rgba="0.8885 0.8654 0.8456 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0475 0.0475 0.052" rgba="0.8885 0.8654 0.8456 1"/>
    </body>
    <body name="ent19" mocap="true" pos="5.48 1.041 1.25" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0605 0.035 0.05" rgba="0.8038 0.2763 0.241 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0605 0.035 0.05" rgba="0.8038 0.2763 0.241 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.2 0.3848 0.6055" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.092 0.0055 0.0055" rgba="0.9653 0.739 0.119 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.092 0.0055 0.0055" rgba="0.9653 0.739 0.119 1"/>
    </body>
    <body name="ent21" mocap="true" pos="5.48 1.35 1.2055" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0645 0.0645 0.0055" rgba="0.9042 0.8565 0.8388 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0645 0.0645 0.0055" rgba="0.9042 0.8565 0.8388 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.371 0.1282 0.607" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.038 0.0715 0.007" rgba="0.1133 0.1304 0.1179 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.038 0.0715 0.007" rgba="0.1133 0.1304 0.1179 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.029 0.1282 0.7445" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0725 0.0725 0.1445" rgba="0.356 0.5994 0.6461 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0725 0.0725 0.1445" rgba="0.356 0.5994 0.6461 1"/>
    </body>
    <body name="ent24" mocap="true" pos="3.5893 4.08 1.0495" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.075 0.075 0.1495" rgba="0.3377 0.6765 0.6475 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.075 0.075 0.1495" rgba="0.3377 0.6765 0.6475 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.8787 4.358 0.765" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.1705 0.1205 0.015" rgba="0.4263 0.3299 0.3933 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.1705 0.1205 0.015" rgba="0.4263 0.3299 0.3933 1"/>
    </body>
    <body name="ent26" mocap="true" pos="5.5075 3.4287 0.6485" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.0965 0.058 0.0485" rgba="0.666 0.7012 0.8951 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.0965 0.058 0.0485" rgba="0.666 0.7012 0.8951 1"/>
    </body>
    <body name="ent27" mocap="true" pos="5.66 1.659 1.22" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.11 0.08 0.02" rgba="0.5624 0.141 0.2437 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.11 0.08 0.02" rgba="0.5624 0.141 0.2437 1"/>
    </body>
    <body name="ent28" mocap="true" pos="4.4107 4.36 0.947" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0565 0.033 0.047" rgba="0.7961 0.3221 0.1616 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0565 0.033 0.047" rgba="0.7961 0.3221 0.1616 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2.1213 4.358 0.7705" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.114 0.0825 0.0205" rgba="0.6727 0.1268 0.2754 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.114 0.0825 0.0205" rgba="0.6727 0.1268 0.2754 1"/>
    </body>
    <body name="ent30" mocap="true" pos="2.1213 4.074 0.867" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.1635 0.14 0.117" rgba="0.8156 0.6798 0.4026 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.1635 0.14 0.117" rgba="0.8156 0.6798 0.4026 1"/>
    </body>
    <body name="ent31" mocap="true" pos="1.4837 2.885 0.6205" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.1135 0.0825 0.0205" rgba="0.6229 0.2452 0.3 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.1135 0.0825 0.0205" rgba="0.6229 0.2452 0.3 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.2557 0.387 0.0845" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.0495 0.0495 0.0545" rgba="0.8214 0.9261 0.795 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.0495 0.0495 0.0545" rgba="0.8214 0.9261 0.795 1"/>
    </body>
    <body name="ent33" mocap="true" pos="5.66 1.041 1.205" euler="0 0 1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.041 0.0265 0.005" rgba="0.1796 0.5598 0.7214 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.041 0.0265 0.005" rgba="0.1796 0.5598 0.7214 1"/>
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
    <text name="lacma.seed" data="10"/>
    <text name="lacma.size" data="5.75 4.5"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="SideTable"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent01 spot=1"/>
    <text name="lacma.ent16" data="Book on=ent01 spot=0"/>
    <text name="lacma.ent17" data="CellPhone on=ent02 spot=3"/>
    <text name="lacma.ent18" data="Mug on=ent06 spot=3"/>
    <text name="lacma.ent19" data="AlarmClock on=ent04 spot=1"/>
    <text name="lacma.ent20" data="Pencil on=ent03 spot=0"/>
    <text name="lacma.ent21" data="CD on=ent04 spot=0"/>
    <text name="lacma.ent22" data="CellPhone on=ent03 spot=5"/>
    <text name="lacma.ent23" data="Vase on=ent03 spot=4"/>
    <text name="lacma.ent24" data="Vase on=ent02 spot=2"/>
    <text name="lacma.ent25" data="Laptop on=ent01 spot=4"/>
    <text name="lacma.ent26" data="TissueBox on=ent06 spot=2"/>
    <text name="lacma.ent27" data="Book on=ent04 spot=5"/>
    <text name="lacma.ent28" data="AlarmClock on=ent02 spot=4"/>
    <text name="lacma.ent29" data="Book on=ent01 spot=5"/>
    <text name="lacma.ent30" data="Box on=ent01 spot=2"/>
    <text name="lacma.ent31" data="Book on=ent00 spot=0"/>
    <text name="lacma.ent32" data="Mug on=ent10 spot=1"/>
    <text name="lacma.ent33" data="CreditCard on=ent04 spot=4"/>
  </custom>
  <keyframe>
    <key name="start" qpos="3.75 1.5 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
