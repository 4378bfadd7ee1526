<mujoco model="living_room_008">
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
    <light name="sun" directional="true" pos="2.5 2.125 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.5 2.125 0" size="0 0 0.05" rgba="0.5611 0.4182 0.3488 1"/>
    <geom name="wall_s" type="box" pos="2.5 -0.05 1.3" size="2.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8236 0.8906 0.7874 1"/>
    <geom name="wall_n" type="box" pos="2.5 4.3 1.3" size="2.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8236 0.8906 0.7874 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.125 1.3" size="0.05 2.125 1.3" contype="0" conaffinity="1" rgba="0.8236 0.8906 0.7874 1"/>
    <geom name="wall_e" type="box" pos="5.05 2.125 1.3" size="0.05 2.125 1.3" contype="0" conaffinity="1" rgba="0.8236 0.8906 0.7874 1"/>
    <geom name="ceiling" type="box" pos="2.5 2.125 2.65" size="2.6 2.225 0.05" group="1" rgba="0.8648 0.9351 0.8268 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.4 3.7575 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="1.095 0.3925 0.225" rgba="0.3723 0.4359 0.6635 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.3925 0.4" size="1.095 0.1 0.4" rgba="0.2978 0.3488 0.5308 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="1.095 0.4925 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="4.8 2.45 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.623 0.2 0.255" rgba="0.2921 0.276 0.2004 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.623 0.2 0.02" rgba="0.2337 0.2208 0.1603 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.623 0.2 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.2 1.95 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.461 0.2765 0.025" rgba="0.4799 0.3065 0.2564 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.2766 0.1659 0.2" rgba="0.3839 0.2452 0.2051 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.461 0.2765 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.2415 2.8 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2415 0.2415 0.025" rgba="0.6423 0.3974 0.2296 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1449 0.1449 0.275" rgba="0.5138 0.3179 0.1837 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2415 0.2415 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.41 1.75 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0.1 0.225" size="0.41 0.31 0.225" rgba="0.6089 0.36 0.2814 1"/>
      <geom name="ent04_v1" type="box" pos="0 -0.31 0.4" size="0.41 0.1 0.4" rgba="0.4871 0.288 0.2251 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.4" size="0.41 0.41 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="4.35 4.085 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.58" size="0.4235 0.165 0.58" rgba="0.6199 0.4733 0.4609 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.18" size="0.4235 0.165 0.02" rgba="0.4959 0.3786 0.3688 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.6" size="0.4235 0.165 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="3.85 0.255 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.43" size="0.5605 0.255 0.43" rgba="0.4504 0.3171 0.1111 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.88" size="0.5605 0.255 0.02" rgba="0.3603 0.2537 0.0889 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.45" size="0.5605 0.255 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="4.833 0.3 0" euler="0 0 1.5708">
      <geom name="ent07_v0" type="box" pos="0 0 0.26" size="0.167 0.167 0.26" rgba="0.2926 0.3961 0.237 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.535" size="0.1503 0.1503 0.015" rgba="0.2341 0.3169 0.1896 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.275" size="0.167 0.167 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent08" pos="2 0.2445 0" euler="0 0 0">
      <geom name="ent08_v0" type="box" pos="0 0 0.575" size="0.2445 0.2445 0.025" rgba="0.6707 0.3944 0.3298 1"/>
      <geom name="ent08_v1" type="box" pos="0 0 0.275" size="0.1467 0.1467 0.275" rgba="0.5366 0.3155 0.2639 1"/>
      <geom name="ent08_col" type="box" pos="0 0 0.3" size="0.2445 0.2445 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent09" pos="0 0 -50" euler="0 0 0">
      <geom name="ent09_v0" type="box" pos="0 0 0.13" size="0.15 0.15 0.13" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent09_v1" type="box" pos="0 0 0.28" size="0.15 0.15 0.02" rgba="0.4 0.4 0.4 1"/>
      <geom name="ent09_col" type="box" pos="0 0 0.15" size="0.15 0.15 0.15" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent10" pos="4.714 1 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.271 0.425" size="0.3435 0.015 0.425" rgba="0.5467 0.5099 0.3163 1"/>
      <geom name="ent10_left" type="box" pos="-0.3285 0 0.425" size="0.015 0.286 0.425" rgba="0.5467 0.5099 0.3163 1"/>
      <geom name="ent10_right" type="box" pos="0.3285 0 0.425" size="0.015 0.286 0.425" rgba="0.5467 0.5099 0.3163 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.3135 0.256 0.015" rgba="0.5467 0.5099 0.3163 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.3135 0.256 0.015" rgba="0.5467 0.5099 0.3163 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.3435 0.286 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3435 0.286 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="43.03" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3435 0.015 0.425" size="0.3435 0.015 0.425" rgba="0.4647 0.4334 0.2688 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="0.55 3.9635 0" euler="0 0 3.1416">
      <geom name="ent11_back" type="box" pos="0 -0.2715 0.275" size="0.2865 0.015 0.275" rgba="0.3412 0.3066 0.4614 1"/>
      <geom name="ent11_left" type="box" pos="-0.2715 0 0.275" size="0.015 0.2865 0.275" rgba="0.3412 0.3066 0.4614 1"/>
      <geom name="ent11_right" type="box" pos="0.2715 0 0.275" size="0.015 0.2865 0.275" rgba="0.3412 0.3066 0.4614 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.535" size="0.2565 0.2565 0.015" rgba="0.3412 0.3066 0.4614 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2565 0.2565 0.015" rgba="0.3412 0.3066 0.4614 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.275" size="0.2865 0.2865 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2865 0.2865 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="42.13" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2865 0.015 0.275" size="0.2865 0.015 0.275" rgba="0.29 0.2606 0.3922 1" mass="1"/>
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
    <body name="ent13" pos="0.2395 0.95 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2245 0.35" size="0.2635 0.015 0.35" rgba="0.4757 0.4471 0.3494 1"/>
      <geom name="ent13_left" type="box" pos="-0.2485 0 0.35" size="0.015 0.2395 0.35" rgba="0.4757 0.4471 0.3494 1"/>
      <geom name="ent13_right" type="box" pos="0.2485 0 0.35" size="0.015 0.2395 0.35" rgba="0.4757 0.4471 0.3494 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2335 0.2095 0.015" rgba="0.4757 0.4471 0.3494 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2335 0.2095 0.015" rgba="0.4757 0.4471 0.3494 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2635 0.2395 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2545 0.35" size="0.2635 0.015 0.35" rgba="0.4043 0.38 0.297 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2035 0.2095 0.015" rgba="0.333 0.313 0.2446 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.2525 0.2525 0.834" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1825 0.1825 0.834" rgba="0.8141 0.823 0.6258 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1825 0.1825 0.834" rgba="0.8141 0.823 0.6258 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.67 3.8538 0.5695" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1675 0.1435 0.1195" rgba="0.7607 0.6773 0.4148 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1675 0.1435 0.1195" rgba="0.7607 0.6773 0.4148 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.665 1.4767 0.463" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0265 0.0955 0.013" rgba="0.0864 0.0533 0.1111 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0265 0.0955 0.013" rgba="0.0864 0.0533 0.1111 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.0618 2.2573 0.46" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.035 0.02 0.01" rgba="0.8688 0.802 0.3421 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.035 0.02 0.01" rgba="0.8688 0.802 0.3421 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.3792 0.8482 0.0945" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0395 0.0255 0.0045" rgba="0.203 0.4457 0.789 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0395 0.0255 0.0045" rgba="0.203 0.4457 0.789 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.1207 2.639 0.7505" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.075 0.075 0.1505" rgba="0.3706 0.6033 0.6398 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.075 0.075 0.1505" rgba="0.3706 0.6033 0.6398 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.1207 2.961 0.7265" euler="0 0 -1.5708">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.0605 0.0605 0.1265" rgba="0.8169 0.6792 0.5887 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.0605 0.0605 0.1265" rgba="0.8169 0.6792 0.5887 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.3382 1.6427 0.527" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0385 0.0385 0.077" rgba="0.98 0.866 0.6859 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0385 0.0385 0.077" rgba="0.98 0.866 0.6859 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.3382 2.2573 0.458" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.0435 0.0815 0.008" rgba="0.02 0.1285 0.1727 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.0435 0.0815 0.008" rgba="0.02 0.1285 0.1727 1"/>
    </body>
    <body name="ent24" mocap="true" pos="4.8 2.1385 0.5705" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.1115 0.081 0.0205" rgba="0.6437 0.1397 0.2704 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.1115 0.081 0.0205" rgba="0.6437 0.1397 0.2704 1"/>
    </body>
    <body name="ent25" mocap="true" pos="4.8 1.9308 0.555" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.041 0.0265 0.005" rgba="0.2321 0.4435 0.7579 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.041 0.0265 0.005" rgba="0.2321 0.4435 0.7579 1"/>
    </body>
    <body name="ent26" mocap="true" pos="2.0618 1.95 0.457" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.036 0.0675 0.007" rgba="0.17 0.0665 0.0514 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.036 0.0675 0.007" rgba="0.17 0.0665 0.0514 1"/>
    </body>
    <body name="ent27" mocap="true" pos="4.6323 4.0025 1.21" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.036 0.0205 0.01" rgba="0.8487 0.8054 0.3051 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.036 0.0205 0.01" rgba="0.8487 0.8054 0.3051 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.4 3.8538 0.563" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.158 0.1355 0.113" rgba="0.7519 0.585 0.3508 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.158 0.1355 0.113" rgba="0.7519 0.585 0.3508 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2.3382 1.95 0.46" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.1535 0.1025 0.01" rgba="0.9214 0.8196 0.8908 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.1535 0.1025 0.01" rgba="0.9214 0.8196 0.8908 1"/>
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
    <text name="lacma.seed" data="8"/>
    <text name="lacma.size" data="5 4.25"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="ArmChair"/>
    <text name="lacma.ent05" data="Shelf"/>
    <text name="lacma.ent06" data="Dresser"/>
    <text name="lacma.ent07" data="GarbageCan"/>
    <text name="lacma.ent08" data="SideTable"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent11" data="Safe"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent00 spot=5"/>
    <text name="lacma.ent17" data="RemoteControl on=ent04 spot=2"/>
    <text name="lacma.ent18" data="KeyChain on=ent02 spot=2"/>
    <text name="lacma.ent19" data="CreditCard on=ent13 spot=1"/>
    <text name="lacma.ent20" data="Vase on=ent03 spot=5"/>
    <text name="lacma.ent21" data="Statue on=ent03 spot=4"/>
    <text name="lacma.ent22" data="Candle on=ent02 spot=4"/>
    <text name="lacma.ent23" data="CellPhone on=ent02 spot=5"/>
    <text name="lacma.ent24" data="Book on=ent01 spot=2"/>
    <text name="lacma.ent25" data="CreditCard on=ent01 spot=4"/>
    <text name="lacma.ent26" data="CellPhone on=ent02 spot=0"/>
    <text name="lacma.ent27" data="KeyChain on=ent05 spot=1"/>
    <text name="lacma.ent28" data="Box on=ent00 spot=3"/>
    <text name="lacma.ent29" data="Newspaper on=ent02 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="4.25 2.75 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
