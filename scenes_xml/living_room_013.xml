<mujoco model="living_room_013">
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
    <light name="sun" directional="true" pos="3.75 2.25 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.75 2.25 0" size="0 0 0.05" rgba="0.5638 0.4054 0.357 1"/>
    <geom name="wall_s" type="box" pos="3.75 -0.05 1.3" size="3.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8587 0.8587 0.7866 1"/>
    <geom name="wall_n" type="box" pos="3.75 4.55 1.3" size="3.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8587 0.8587 0.7866 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.25 1.3" size="0.05 2.25 1.3" contype="0" conaffinity="1" rgba="0.8587 0.8587 0.7866 1"/>
    <geom name="wall_e" type="box" pos="7.55 2.25 1.3" size="0.05 2.25 1.3" contype="0" conaffinity="1" rgba="0.8587 0.8587 0.7866 1"/>
    <geom name="ceiling" type="box" pos="3.75 2.25 2.65" size="3.85 2.35 0.05" group="1" rgba="0.9016 0.9016 0.8259 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="5.6 0.4425 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="0.983 0.3425 0.225" rgba="0.2989 0.3839 0.642 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.3425 0.4" size="0.983 0.1 0.4" rgba="0.2391 0.3071 0.5136 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="0.983 0.4425 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="4.5 4.265 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.7315 0.235 0.255" rgba="0.171 0.1732 0.3291 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.7315 0.235 0.02" rgba="0.1368 0.1386 0.2633 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.7315 0.235 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.3 2.9 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.4885 0.293 0.025" rgba="0.4381 0.3011 0.2307 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.2931 0.1758 0.2" rgba="0.3505 0.2408 0.1845 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.4885 0.293 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2.2 0.238 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.238 0.238 0.025" rgba="0.6561 0.4627 0.2941 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1428 0.1428 0.275" rgba="0.5249 0.3702 0.2353 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.238 0.238 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3 4.2655 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.43" size="0.516 0.2345 0.43" rgba="0.436 0.2692 0.1979 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.88" size="0.516 0.2345 0.02" rgba="0.3488 0.2153 0.1583 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.45" size="0.516 0.2345 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="7.3005 2.4 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1995 0.1995 0.26" rgba="0.2326 0.4142 0.3789 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1796 0.1796 0.015" rgba="0.1861 0.3313 0.3031 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1995 0.1995 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="1 0.2225 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.575" size="0.2225 0.2225 0.025" rgba="0.5586 0.4004 0.3306 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.275" size="0.1335 0.1335 0.275" rgba="0.4469 0.3203 0.2645 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.3" size="0.2225 0.2225 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.4 0.246 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.231 0.425" size="0.295 0.015 0.425" rgba="0.5853 0.47 0.3315 1"/>
      <geom name="ent10_left" type="box" pos="-0.28 0 0.425" size="0.015 0.246 0.425" rgba="0.5853 0.47 0.3315 1"/>
      <geom name="ent10_right" type="box" pos="0.28 0 0.425" size="0.015 0.246 0.425" rgba="0.5853 0.47 0.3315 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.265 0.216 0.015" rgba="0.5853 0.47 0.3315 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.265 0.216 0.015" rgba="0.5853 0.47 0.3315 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.295 0.246 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.295 0.246 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.26" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.295 0.015 0.425" size="0.295 0.015 0.425" rgba="0.4975 0.3995 0.2818 1" mass="1"/>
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
    <body name="ent13" pos="0.2465 1.7 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2315 0.35" size="0.271 0.015 0.35" rgba="0.5932 0.3863 0.3678 1"/>
      <geom name="ent13_left" type="box" pos="-0.256 0 0.35" size="0.015 0.2465 0.35" rgba="0.5932 0.3863 0.3678 1"/>
      <geom name="ent13_right" type="box" pos="0.256 0 0.35" size="0.015 0.2465 0.35" rgba="0.5932 0.3863 0.3678 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.241 0.2165 0.015" rgba="0.5932 0.3863 0.3678 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.241 0.2165 0.015" rgba="0.5932 0.3863 0.3678 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.271 0.2465 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2615 0.35" size="0.271 0.015 0.35" rgba="0.5042 0.3284 0.3127 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.211 0.2165 0.015" rgba="0.4153 0.2704 0.2575 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.2435 4.2565 0.793" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1735 0.1735 0.793" rgba="0.8115 0.7636 0.5938 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1735 0.1735 0.793" rgba="0.8115 0.7636 0.5938 1"/>
    </body>
    <body name="ent16" mocap="true" pos="4.9447 0.7138 0.5795" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.181 0.155 0.1295" rgba="0.7696 0.5416 0.4043 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.181 0.155 0.1295" rgba="0.7696 0.5416 0.4043 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1 0.1113 0.612" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.024 0.087 0.012" rgba="0.0965 0.1918 0.1003 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.024 0.087 0.012" rgba="0.0965 0.1918 0.1003 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.344 4.1482 0.9105" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.036 0.0205 0.0105" rgba="0.8743 0.6825 0.2501 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.036 0.0205 0.0105" rgba="0.8743 0.6825 0.2501 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.8904 4.265 0.555" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0415 0.027 0.005" rgba="0.2654 0.5125 0.7769 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0415 0.027 0.005" rgba="0.2654 0.5125 0.7769 1"/>
    </body>
    <body name="ent20" mocap="true" pos="2.4465 2.5743 0.5875" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0685 0.0685 0.1375" rgba="0.2792 0.63 0.5844 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0685 0.0685 0.1375" rgba="0.2792 0.63 0.5844 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.1535 2.9 0.4655" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.1775 0.125 0.0155" rgba="0.3546 0.33 0.3429 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.1775 0.125 0.0155" rgba="0.3546 0.33 0.3429 1"/>
    </body>
    <body name="ent22" mocap="true" pos="6.2553 0.3713 0.4595" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.144 0.096 0.0095" rgba="0.8066 0.8798 0.8863 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.144 0.096 0.0095" rgba="0.8066 0.8798 0.8863 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.5767 0.354 0.0825" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.0475 0.0475 0.0525" rgba="0.8435 0.8559 0.9157 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.0475 0.0475 0.0525" rgba="0.8435 0.8559 0.9157 1"/>
    </body>
    <body name="ent24" mocap="true" pos="5.1096 4.265 0.5705" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.113 0.082 0.0205" rgba="0.5829 0.2749 0.3192 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.113 0.082 0.0205" rgba="0.5829 0.2749 0.3192 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.081 0.0793 0.7355" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0675 0.0675 0.1355" rgba="0.2512 0.5527 0.5434 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0675 0.0675 0.1355" rgba="0.2512 0.5527 0.5434 1"/>
    </body>
    <body name="ent26" mocap="true" pos="2.656 4.1482 0.91" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.035 0.02 0.01" rgba="0.8397 0.7588 0.2709 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.035 0.02 0.01" rgba="0.8397 0.7588 0.2709 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.319 0.3967 0.6705" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0355 0.0355 0.0705" rgba="0.98 0.9155 0.8209 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0355 0.0355 0.0705" rgba="0.98 0.9155 0.8209 1"/>
    </body>
    <body name="ent28" mocap="true" pos="1.1483 0.3337 0.651" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0465 0.0465 0.051" rgba="0.8801 0.8851 0.7768 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0465 0.0465 0.051" rgba="0.8801 0.8851 0.7768 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2.081 0.3967 0.6055" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.068 0.0055 0.0055" rgba="0.0734 0.2397 0.7058 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.068 0.0055 0.0055" rgba="0.0734 0.2397 0.7058 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3 4.3828 0.947" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.094 0.0565 0.047" rgba="0.6492 0.7507 0.8298 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.094 0.0565 0.047" rgba="0.6492 0.7507 0.8298 1"/>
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
    <text name="lacma.seed" data="13"/>
    <text name="lacma.size" data="7.5 4.5"/>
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
    <text name="lacma.ent17" data="RemoteControl on=ent06 spot=3"/>
    <text name="lacma.ent18" data="KeyChain on=ent04 spot=1"/>
    <text name="lacma.ent19" data="CreditCard on=ent01 spot=5"/>
    <text name="lacma.ent20" data="Vase on=ent02 spot=4"/>
    <text name="lacma.ent21" data="Laptop on=ent02 spot=0"/>
    <text name="lacma.ent22" data="Newspaper on=ent00 spot=5"/>
    <text name="lacma.ent23" data="Mug on=ent10 spot=2"/>
    <text name="lacma.ent24" data="Book on=ent01 spot=4"/>
    <text name="lacma.ent25" data="Vase on=ent03 spot=4"/>
    <text name="lacma.ent26" data="KeyChain on=ent04 spot=2"/>
    <text name="lacma.ent27" data="Candle on=ent03 spot=1"/>
    <text name="lacma.ent28" data="Mug on=ent06 spot=2"/>
    <text name="lacma.ent29" data="Pen on=ent03 spot=0"/>
    <text name="lacma.ent30" data="TissueBox on=ent04 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="3.25 0.5 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
