<mujoco model="bedroom_037">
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
    <light name="sun" directional="true" pos="2.25 2.625 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.25 2.625 0" size="0 0 0.05" rgba="0.581 0.4726 0.3764 1"/>
    <geom name="wall_s" type="box" pos="2.25 -0.05 1.3" size="2.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.8724 0.8059 0.8163 1"/>
    <geom name="wall_n" type="box" pos="2.25 5.3 1.3" size="2.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.8724 0.8059 0.8163 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.625 1.3" size="0.05 2.625 1.3" contype="0" conaffinity="1" rgba="0.8724 0.8059 0.8163 1"/>
    <geom name="wall_e" type="box" pos="4.55 2.625 1.3" size="0.05 2.625 1.3" contype="0" conaffinity="1" rgba="0.8724 0.8059 0.8163 1"/>
    <geom name="ceiling" type="box" pos="2.25 2.625 2.65" size="2.35 2.725 0.05" group="1" rgba="0.916 0.8462 0.8572 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.3 1.0925 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.874 1.0425 0.3" rgba="0.8697 0.8323 0.9014 1"/>
      <geom name="ent00_v1" type="box" pos="0 -1.0425 0.5" size="0.874 0.05 0.5" rgba="0.6958 0.6658 0.7211 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.874 1.0925 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="3.7 4.957 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.5865 0.293 0.025" rgba="0.5793 0.4359 0.2294 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.3519 0.1758 0.35" rgba="0.4634 0.3487 0.1836 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.5865 0.293 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.45 5.0145 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.518 0.2355 0.43" rgba="0.4297 0.2521 0.1211 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.518 0.2355 0.02" rgba="0.3437 0.2017 0.0969 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.518 0.2355 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="4.2205 2.7 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2795 0.2795 0.025" rgba="0.6223 0.4737 0.2988 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1677 0.1677 0.275" rgba="0.4979 0.3789 0.239 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2795 0.2795 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="1.4 0.1595 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1595 0.1595 0.26" rgba="0.3792 0.2993 0.2805 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1436 0.1436 0.015" rgba="0.3034 0.2395 0.2244 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1595 0.1595 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.25 3.1 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.575" size="0.25 0.25 0.025" rgba="0.5336 0.3919 0.2628 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.275" size="0.15 0.15 0.275" rgba="0.4269 0.3136 0.2102 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.3" size="0.25 0.25 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.95 4.9775 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.2575 0.275" size="0.2725 0.015 0.275" rgba="0.3961 0.4171 0.3901 1"/>
      <geom name="ent10_left" type="box" pos="-0.2575 0 0.275" size="0.015 0.2725 0.275" rgba="0.3961 0.4171 0.3901 1"/>
      <geom name="ent10_right" type="box" pos="0.2575 0 0.275" size="0.015 0.2725 0.275" rgba="0.3961 0.4171 0.3901 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.535" size="0.2425 0.2425 0.015" rgba="0.3961 0.4171 0.3901 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2425 0.2425 0.015" rgba="0.3961 0.4171 0.3901 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.275" size="0.2725 0.2725 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2725 0.2725 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.93" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2725 0.015 0.275" size="0.2725 0.015 0.275" rgba="0.3367 0.3545 0.3315 1" mass="1"/>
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
    <body name="ent13" pos="0.35 5 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.235 0.35" size="0.275 0.015 0.35" rgba="0.6097 0.3929 0.2558 1"/>
      <geom name="ent13_left" type="box" pos="-0.26 0 0.35" size="0.015 0.25 0.35" rgba="0.6097 0.3929 0.2558 1"/>
      <geom name="ent13_right" type="box" pos="0.26 0 0.35" size="0.015 0.25 0.35" rgba="0.6097 0.3929 0.2558 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.245 0.22 0.015" rgba="0.6097 0.3929 0.2558 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.245 0.22 0.015" rgba="0.6097 0.3929 0.2558 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.275 0.25 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.265 0.35" size="0.275 0.015 0.35" rgba="0.5182 0.334 0.2174 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.215 0.22 0.015" rgba="0.4268 0.275 0.179 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.25 2.975 0.836" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1155 0.1155 0.236" rgba="0.8465 0.8906 0.6147 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1155 0.1155 0.236" rgba="0.8465 0.8906 0.6147 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.737 1.8375 0.6185" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1005 0.073 0.0185" rgba="0.57 0.1245 0.3144 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1005 0.073 0.0185" rgba="0.57 0.1245 0.3144 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.863 0.4475 0.608" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0425 0.0795 0.008" rgba="0.1607 0.1731 0.1413 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0425 0.0795 0.008" rgba="0.1607 0.1731 0.1413 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.7 4.8105 0.8055" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0505 0.0505 0.0555" rgba="0.868 0.9394 0.8121 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0505 0.0505 0.0555" rgba="0.868 0.9394 0.8121 1"/>
    </body>
    <body name="ent19" mocap="true" pos="4.091 5.1035 0.801" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.061 0.0355 0.051" rgba="0.8552 0.3367 0.2067 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.061 0.0355 0.051" rgba="0.8552 0.3367 0.2067 1"/>
    </body>
    <body name="ent20" mocap="true" pos="4.091 4.8105 0.755" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.083 0.005 0.005" rgba="0.9081 0.7778 0.0823 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.083 0.005 0.005" rgba="0.9081 0.7778 0.0823 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.4575 5 0.095" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.062 0.062 0.005" rgba="0.8936 0.7926 0.8407 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.062 0.062 0.005" rgba="0.8936 0.7926 0.8407 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.4167 3.225 0.7495" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.075 0.075 0.1495" rgba="0.2214 0.631 0.6699 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.075 0.075 0.1495" rgba="0.2214 0.631 0.6699 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.7953 4.8968 1.0225" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.059 0.059 0.1225" rgba="0.7188 0.6991 0.6172 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.059 0.059 0.1225" rgba="0.7188 0.6991 0.6172 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.25 3.225 0.6525" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0475 0.0475 0.0525" rgba="0.9019 0.85 0.7809 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0475 0.0475 0.0525" rgba="0.9019 0.85 0.7809 1"/>
    </body>
    <body name="ent25" mocap="true" pos="4.0342 2.8398 0.7365" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0655 0.0655 0.1365" rgba="0.8163 0.7715 0.6379 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0655 0.0655 0.1365" rgba="0.8163 0.7715 0.6379 1"/>
    </body>
    <body name="ent26" mocap="true" pos="2.1047 4.8968 0.9545" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.0655 0.038 0.0545" rgba="0.8472 0.2252 0.1974 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.0655 0.038 0.0545" rgba="0.8472 0.2252 0.1974 1"/>
    </body>
    <body name="ent27" mocap="true" pos="3.7 5.1035 0.772" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.12 0.0875 0.022" rgba="0.5825 0.1828 0.2 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.12 0.0875 0.022" rgba="0.5825 0.1828 0.2 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.2425 5 0.097" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.023 0.023 0.007" rgba="0.6344 0.6785 0.1812 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.023 0.023 0.007" rgba="0.6344 0.6785 0.1812 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2.45 5.1322 0.9485" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.058 0.034 0.0485" rgba="0.858 0.3005 0.2373 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.058 0.034 0.0485" rgba="0.858 0.3005 0.2373 1"/>
    </body>
    <body name="ent30" mocap="true" pos="2.1047 5.1322 1.04" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.07 0.07 0.14" rgba="0.3106 0.5746 0.5389 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.07 0.07 0.14" rgba="0.3106 0.5746 0.5389 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.0833 3.225 0.6545" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.0495 0.0495 0.0545" rgba="0.8668 0.9403 0.9017 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.0495 0.0495 0.0545" rgba="0.8668 0.9403 0.9017 1"/>
    </body>
    <body name="ent32" mocap="true" pos="2.863 1.8375 0.616" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.1795 0.1265 0.016" rgba="0.3756 0.3994 0.3124 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.1795 0.1265 0.016" rgba="0.3756 0.3994 0.3124 1"/>
    </body>
    <body name="ent33" mocap="true" pos="2.7953 5.1322 0.9195" euler="0 0 3.1416">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.108 0.0785 0.0195" rgba="0.6077 0.2795 0.3294 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.108 0.0785 0.0195" rgba="0.6077 0.2795 0.3294 1"/>
    </body>
    <body name="ent34" mocap="true" pos="3.737 1.1425 0.6565" euler="0 0 0">
      <geom name="ent34_box" type="box" pos="0 0 -50" size="0.2125 0.1655 0.0565" rgba="0.8836 0.7947 0.5934 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 0" size="0.2125 0.1655 0.0565" rgba="0.8836 0.7947 0.5934 1"/>
    </body>
    <body name="ent35" mocap="true" pos="4.0342 2.5602 0.731" euler="0 0 1.5708">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.063 0.063 0.131" rgba="0.6738 0.7207 0.5442 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.063 0.063 0.131" rgba="0.6738 0.7207 0.5442 1"/>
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
    <text name="lacma.seed" data="37"/>
    <text name="lacma.size" data="4.5 5.25"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="SideTable"/>
    <text name="lacma.ent10" data="Safe"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent05 spot=3"/>
    <text name="lacma.ent16" data="Book on=ent00 spot=1"/>
    <text name="lacma.ent17" data="CellPhone on=ent00 spot=4"/>
    <text name="lacma.ent18" data="Mug on=ent01 spot=0"/>
    <text name="lacma.ent19" data="AlarmClock on=ent01 spot=4"/>
    <text name="lacma.ent20" data="Pencil on=ent01 spot=1"/>
    <text name="lacma.ent21" data="CD on=ent13 spot=2"/>
    <text name="lacma.ent22" data="Vase on=ent05 spot=0"/>
    <text name="lacma.ent23" data="Statue on=ent02 spot=1"/>
    <text name="lacma.ent24" data="Mug on=ent05 spot=2"/>
    <text name="lacma.ent25" data="Statue on=ent03 spot=1"/>
    <text name="lacma.ent26" data="AlarmClock on=ent02 spot=2"/>
    <text name="lacma.ent27" data="Book on=ent01 spot=3"/>
    <text name="lacma.ent28" data="Watch on=ent13 spot=3"/>
    <text name="lacma.ent29" data="AlarmClock on=ent02 spot=3"/>
    <text name="lacma.ent30" data="Vase on=ent02 spot=5"/>
    <text name="lacma.ent31" data="Mug on=ent05 spot=4"/>
    <text name="lacma.ent32" data="Laptop on=ent00 spot=0"/>
    <text name="lacma.ent33" data="Book on=ent02 spot=4"/>
    <text name="lacma.ent34" data="Pillow on=ent00 spot=3"/>
    <text name="lacma.ent35" data="Statue on=ent03 spot=0"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.25 3 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
