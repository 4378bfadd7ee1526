<mujoco model="living_room_004">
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
    <light name="sun" directional="true" pos="3.125 3 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.125 3 0" size="0 0 0.05" rgba="0.5645 0.4535 0.2942 1"/>
    <geom name="wall_s" type="box" pos="3.125 -0.05 1.3" size="3.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.8395 0.8937 0.811 1"/>
    <geom name="wall_n" type="box" pos="3.125 6.05 1.3" size="3.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.8395 0.8937 0.811 1"/>
    <geom name="wall_w" type="box" pos="-0.05 3 1.3" size="0.05 3 1.3" contype="0" conaffinity="1" rgba="0.8395 0.8937 0.811 1"/>
    <geom name="wall_e" type="box" pos="6.3 3 1.3" size="0.05 3 1.3" contype="0" conaffinity="1" rgba="0.8395 0.8937 0.811 1"/>
    <geom name="ceiling" type="box" pos="3.125 3 2.65" size="3.225 3.1 0.05" group="1" rgba="0.8814 0.9384 0.8515 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="1.25 0.449 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="0.9975 0.349 0.225" rgba="0.2331 0.3212 0.562 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.349 0.4" size="0.9975 0.1 0.4" rgba="0.1865 0.257 0.4496 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="0.9975 0.449 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="6.033 3.85 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.676 0.217 0.255" rgba="0.2256 0.2503 0.2676 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.676 0.217 0.02" rgba="0.1805 0.2002 0.2141 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.676 0.217 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.55 3.4 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.5495 0.33 0.025" rgba="0.4547 0.261 0.1332 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.3297 0.198 0.2" rgba="0.3638 0.2088 0.1065 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.5495 0.33 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="5.75 5.7755 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2245 0.2245 0.025" rgba="0.597 0.4562 0.2245 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1347 0.1347 0.275" rgba="0.4776 0.365 0.1796 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2245 0.2245 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.167 2.5 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.4295 0.167 0.58" rgba="0.6216 0.4941 0.4832 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.4295 0.167 0.02" rgba="0.4973 0.3953 0.3865 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.4295 0.167 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.7 5.719 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.43" size="0.6185 0.281 0.43" rgba="0.3635 0.2491 0.1118 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.88" size="0.6185 0.281 0.02" rgba="0.2908 0.1993 0.0895 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.45" size="0.6185 0.281 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="6.0535 1.9 0" euler="0 0 1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.26" size="0.1965 0.1965 0.26" rgba="0.2719 0.427 0.3504 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.535" size="0.1769 0.1769 0.015" rgba="0.2175 0.3416 0.2803 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.275" size="0.1965 0.1965 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="5.967 5.05 0" euler="0 0 1.5708">
      <geom name="ent07_v0" type="box" pos="0 0 0.575" size="0.283 0.283 0.025" rgba="0.5763 0.3984 0.2435 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.275" size="0.1698 0.1698 0.275" rgba="0.461 0.3187 0.1948 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.3" size="0.283 0.283 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent08" pos="4.65 3.3 0" euler="0 0 1.5708">
      <geom name="ent08_v0" type="box" pos="0 0 0.19" size="0.272 0.272 0.19" rgba="0.4607 0.4605 0.5061 1"/>
      <geom name="ent08_v1" type="box" pos="0 0 0.4" size="0.272 0.272 0.02" rgba="0.3686 0.3684 0.4049 1"/>
      <geom name="ent08_col" type="box" pos="0 0 0.21" size="0.272 0.272 0.21" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent09" pos="0 0 -50" euler="0 0 0">
      <geom name="ent09_v0" type="box" pos="0 0 0.13" size="0.15 0.15 0.13" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent09_v1" type="box" pos="0 0 0.28" size="0.15 0.15 0.02" rgba="0.4 0.4 0.4 1"/>
      <geom name="ent09_col" type="box" pos="0 0 0.15" size="0.15 0.15 0.15" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent10" pos="5.9735 0.9 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.2615 0.425" size="0.3315 0.015 0.425" rgba="0.6777 0.5791 0.4336 1"/>
      <geom name="ent10_left" type="box" pos="-0.3165 0 0.425" size="0.015 0.2765 0.425" rgba="0.6777 0.5791 0.4336 1"/>
      <geom name="ent10_right" type="box" pos="0.3165 0 0.425" size="0.015 0.2765 0.425" rgba="0.6777 0.5791 0.4336 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.3015 0.2465 0.015" rgba="0.6777 0.5791 0.4336 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.3015 0.2465 0.015" rgba="0.6777 0.5791 0.4336 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.3315 0.2765 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3315 0.2765 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.83" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3315 0.015 0.425" size="0.3315 0.015 0.425" rgba="0.5761 0.4922 0.3686 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="3.05 5.7645 0" euler="0 0 3.1416">
      <geom name="ent11_back" type="box" pos="0 -0.2205 0.275" size="0.2355 0.015 0.275" rgba="0.329 0.3468 0.4293 1"/>
      <geom name="ent11_left" type="box" pos="-0.2205 0 0.275" size="0.015 0.2355 0.275" rgba="0.329 0.3468 0.4293 1"/>
      <geom name="ent11_right" type="box" pos="0.2205 0 0.275" size="0.015 0.2355 0.275" rgba="0.329 0.3468 0.4293 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.535" size="0.2055 0.2055 0.015" rgba="0.329 0.3468 0.4293 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2055 0.2055 0.015" rgba="0.329 0.3468 0.4293 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.275" size="0.2355 0.2355 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2355 0.2355 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.45" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2355 0.015 0.275" size="0.2355 0.015 0.275" rgba="0.2796 0.2948 0.3649 1" mass="1"/>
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
    <body name="ent13" pos="4.75 0.2785 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.2635 0.35" size="0.3065 0.015 0.35" rgba="0.6108 0.4854 0.2369 1"/>
      <geom name="ent13_left" type="box" pos="-0.2915 0 0.35" size="0.015 0.2785 0.35" rgba="0.6108 0.4854 0.2369 1"/>
      <geom name="ent13_right" type="box" pos="0.2915 0 0.35" size="0.015 0.2785 0.35" rgba="0.6108 0.4854 0.2369 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2765 0.2485 0.015" rgba="0.6108 0.4854 0.2369 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2765 0.2485 0.015" rgba="0.6108 0.4854 0.2369 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.3065 0.2785 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2935 0.35" size="0.3065 0.015 0.35" rgba="0.5192 0.4126 0.2013 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2465 0.2485 0.015" rgba="0.4276 0.3398 0.1658 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="5.988 0.262 0.8765" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.192 0.192 0.8765" rgba="0.8024 0.7842 0.7182 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.192 0.192 0.8765" rgba="0.8024 0.7842 0.7182 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.585 0.7235 0.5725" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.172 0.1475 0.1225" rgba="0.7697 0.579 0.4278 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.172 0.1475 0.1225" rgba="0.7697 0.579 0.4278 1"/>
    </body>
    <body name="ent17" mocap="true" pos="5.7783 5.1915 0.6125" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0255 0.0915 0.0125" rgba="0.0877 0.1355 0.1516 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0255 0.0915 0.0125" rgba="0.0877 0.1355 0.1516 1"/>
    </body>
    <body name="ent18" mocap="true" pos="6.033 3.9627 0.559" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0315 0.018 0.009" rgba="0.8567 0.688 0.3287 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0315 0.018 0.009" rgba="0.8567 0.688 0.3287 1"/>
    </body>
    <body name="ent19" mocap="true" pos="6.033 4.4133 0.555" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.042 0.0275 0.005" rgba="0.2151 0.5026 0.7795 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.042 0.0275 0.005" rgba="0.2151 0.5026 0.7795 1"/>
    </body>
    <body name="ent20" mocap="true" pos="2.715 3.4 0.602" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.076 0.076 0.152" rgba="0.3016 0.6537 0.6118 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.076 0.076 0.152" rgba="0.3016 0.6537 0.6118 1"/>
    </body>
    <body name="ent21" mocap="true" pos="1.915 0.3745 0.569" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.167 0.143 0.119" rgba="0.6829 0.6348 0.4068 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.167 0.143 0.119" rgba="0.6829 0.6348 0.4068 1"/>
    </body>
    <body name="ent22" mocap="true" pos="6.033 3.512 0.555" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.042 0.027 0.005" rgba="0.1569 0.5245 0.7538 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.042 0.027 0.005" rgba="0.1569 0.5245 0.7538 1"/>
    </body>
    <body name="ent23" mocap="true" pos="1.25 0.3745 0.5075" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.2165 0.1685 0.0575" rgba="0.8617 0.8378 0.6139 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.2165 0.1685 0.0575" rgba="0.8617 0.8378 0.6139 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.0835 2.7863 1.207" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0235 0.0235 0.007" rgba="0.7709 0.5396 0.2506 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0235 0.0235 0.007" rgba="0.7709 0.5396 0.2506 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.385 3.7663 0.5755" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.1755 0.1505 0.1255" rgba="0.7235 0.5824 0.3428 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.1755 0.1505 0.1255" rgba="0.7235 0.5824 0.3428 1"/>
    </body>
    <body name="ent26" mocap="true" pos="5.6377 5.9252 0.654" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.049 0.049 0.054" rgba="0.8234 0.8703 0.8191 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.049 0.049 0.054" rgba="0.8234 0.8703 0.8191 1"/>
    </body>
    <body name="ent27" mocap="true" pos="5.967 4.9085 0.65" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.1005 0.06 0.05" rgba="0.6017 0.744 0.8423 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.1005 0.06 0.05" rgba="0.6017 0.744 0.8423 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.0835 2.2137 1.318" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0565 0.0565 0.118" rgba="0.6767 0.7788 0.6216 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0565 0.0565 0.118" rgba="0.6767 0.7788 0.6216 1"/>
    </body>
    <body name="ent29" mocap="true" pos="1.1123 5.8595 0.905" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0415 0.027 0.005" rgba="0.1953 0.432 0.7687 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0415 0.027 0.005" rgba="0.1953 0.432 0.7687 1"/>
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
    <text name="lacma.seed" data="4"/>
    <text name="lacma.size" data="6.25 6"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="Dresser"/>
    <text name="lacma.ent06" data="GarbageCan"/>
    <text name="lacma.ent07" data="SideTable"/>
    <text name="lacma.ent08" data="Ottoman"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent11" data="Safe"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent00 spot=1"/>
    <text name="lacma.ent17" data="RemoteControl on=ent07 spot=1"/>
    <text name="lacma.ent18" data="KeyChain on=ent01 spot=1"/>
    <text name="lacma.ent19" data="CreditCard on=ent01 spot=5"/>
    <text name="lacma.ent20" data="Vase on=ent02 spot=3"/>
    <text name="lacma.ent21" data="Box on=ent00 spot=5"/>
    <text name="lacma.ent22" data="CreditCard on=ent01 spot=2"/>
    <text name="lacma.ent23" data="Pillow on=ent00 spot=3"/>
    <text name="lacma.ent24" data="Watch on=ent04 spot=4"/>
    <text name="lacma.ent25" data="Box on=ent02 spot=2"/>
    <text name="lacma.ent26" data="Mug on=ent03 spot=5"/>
    <text name="lacma.ent27" data="TissueBox on=ent07 spot=2"/>
    <text name="lacma.ent28" data="Statue on=ent04 spot=5"/>
    <text name="lacma.ent29" data="CreditCard on=ent05 spot=4"/>
  </custom>
  <keyframe>
    <key name="start" qpos="4 0.25 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
