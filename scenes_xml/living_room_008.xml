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
    <body name="ent01" pos="0.2 2.75 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.623 0.2 0.255" rgba="0.2674 0.2893 0.2493 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.623 0.2 0.02" rgba="0.2139 0.2314 0.1994 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.623 0.2 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.95 1.35 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.565 0.339 0.025" rgba="0.4086 0.2905 0.2119 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.339 0.2034 0.2" rgba="0.3268 0.2324 0.1696 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.565 0.339 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="4.713 3.15 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.287 0.287 0.025" rgba="0.6049 0.4638 0.3189 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1722 0.1722 0.275" rgba="0.4839 0.3711 0.2551 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.287 0.287 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="1.6 0.1805 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.4635 0.1805 0.58" rgba="0.7271 0.554 0.492 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.4635 0.1805 0.02" rgba="0.5817 0.4432 0.3936 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.4635 0.1805 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="4.25 3.9795 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.43" size="0.5955 0.2705 0.43" rgba="0.4014 0.3096 0.2223 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.88" size="0.5955 0.2705 0.02" rgba="0.3211 0.2477 0.1778 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.45" size="0.5955 0.2705 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.1575 0.45 0" euler="0 0 -1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.26" size="0.1575 0.1575 0.26" rgba="0.2277 0.3309 0.3394 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.535" size="0.1418 0.1418 0.015" rgba="0.1822 0.2647 0.2715 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.275" size="0.1575 0.1575 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="4.714 1 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.271 0.425" size="0.3435 0.015 0.425" rgba="0.5467 0.5099 0.3163 1"/>
      <geom name="ent10_left" type="box" pos="-0.3285 0 0.425" size="0.015 0.286 0.425" rgba="0.5467 0.5099 0.3163 1"/>
      <geom name="ent10_right" type="box" pos="0.3285 0 0.425" size="0.015 0.286 0.425" rgba="0.5467 0.5099 0.3163 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.3135 0.256 0.015" rgba="0.5467 0.5099 0.3163 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.3135 0.256 0.015" rgba="0.5467 0.5099 0.3163 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.3435 0.286 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3435 0.286 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3435 0.015 0.425" size="0.3435 0.015 0.425" rgba="0.4647 0.4334 0.2688 1"/>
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
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2865 0.015 0.275" size="0.2865 0.015 0.275" rgba="0.29 0.2606 0.3922 1"/>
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
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.15 0.015 0.15" size="0.15 0.015 0.15" rgba="0.425 0.425 0.425 1"/>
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
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2545 0.35" size="0.2635 0.015 0.35" rgba="0.4043 0.38 0.297 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2035 0.2095 0.015" rgba="0.333 0.313 0.2446 1"/>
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
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.165 0.15" size="0.15 0.015 0.15" rgba="0.425 0.425 0.425 1"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.09 0.12 0.015" rgba="0.35 0.35 0.35 1"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="4.7615 0.2385 0.77" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1685 0.1685 0.77" rgba="0.805 0.8263 0.648 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1685 0.1685 0.77" rgba="0.805 0.8263 0.648 1"/>
    </body>
    <body name="ent16" mocap="true" pos="4.7255 4.13 1.027" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1775 0.152 0.127" rgba="0.6956 0.6664 0.4568 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1775 0.152 0.127" rgba="0.6956 0.6664 0.4568 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.425 3.485 0.463" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.026 0.0935 0.013" rgba="0.0511 0.0959 0.1842 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.026 0.0935 0.013" rgba="0.0511 0.0959 0.1842 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.6 0.241 1.2095" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.033 0.019 0.0095" rgba="0.7745 0.7426 0.3461 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.033 0.019 0.0095" rgba="0.7745 0.7426 0.3461 1"/>
    </body>
    <body name="ent19" mocap="true" pos="4.88 2.983 0.6045" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.039 0.0255 0.0045" rgba="0.1879 0.4374 0.769 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.039 0.0255 0.0045" rgba="0.1879 0.4374 0.769 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.28 2.247 0.7015" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.076 0.076 0.1515" rgba="0.2975 0.6532 0.575 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.076 0.076 0.1515" rgba="0.2975 0.6532 0.575 1"/>
    </body>
    <body name="ent21" mocap="true" pos="1.2565 0.12 1.209" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.032 0.018 0.009" rgba="0.9207 0.6944 0.3298 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.032 0.018 0.009" rgba="0.9207 0.6944 0.3298 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.12 2.75 0.56" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0345 0.0195 0.01" rgba="0.8049 0.7293 0.3351 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0345 0.0195 0.01" rgba="0.8049 0.7293 0.3351 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.375 3.485 0.505" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.207 0.161 0.055" rgba="0.8216 0.8264 0.6404 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.207 0.161 0.055" rgba="0.8216 0.8264 0.6404 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.2565 0.241 1.25" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0995 0.06 0.05" rgba="0.592 0.7846 0.8815 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0995 0.06 0.05" rgba="0.592 0.7846 0.8815 1"/>
    </body>
    <body name="ent25" mocap="true" pos="4.88 3.15 0.6065" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0795 0.0065 0.0065" rgba="0.1356 0.2008 0.6935 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0795 0.0065 0.0065" rgba="0.1356 0.2008 0.6935 1"/>
    </body>
    <body name="ent26" mocap="true" pos="4.88 3.317 0.654" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.049 0.049 0.054" rgba="0.8339 0.8852 0.8834 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.049 0.049 0.054" rgba="0.8339 0.8852 0.8834 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.731 1.35 0.4665" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.1845 0.1305 0.0165" rgba="0.284 0.388 0.4572 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.1845 0.1305 0.0165" rgba="0.284 0.388 0.4572 1"/>
    </body>
    <body name="ent28" mocap="true" pos="4.546 3.15 0.6505" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.101 0.0605 0.0505" rgba="0.5202 0.6776 0.9048 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.101 0.0605 0.0505" rgba="0.5202 0.6776 0.9048 1"/>
    </body>
    <body name="ent29" mocap="true" pos="4.546 3.317 0.613" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.026 0.094 0.013" rgba="0.1653 0.0864 0.2066 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.026 0.094 0.013" rgba="0.1653 0.0864 0.2066 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.12 3.253 0.557" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.037 0.0695 0.007" rgba="0.1755 0.075 0.1199 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.037 0.0695 0.007" rgba="0.1755 0.075 0.1199 1"/>
    </body>
    <body name="ent31" mocap="true" pos="4.546 2.983 0.6585" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.053 0.053 0.0585" rgba="0.8522 0.8249 0.8919 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.053 0.053 0.0585" rgba="0.8522 0.8249 0.8919 1"/>
    </body>
    <body name="ent32" mocap="true" pos="4.25 3.829 0.907" euler="0 0 3.1416">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.023 0.023 0.007" rgba="0.7086 0.5733 0.2515 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.023 0.023 0.007" rgba="0.7086 0.5733 0.2515 1"/>
    </body>
    <body name="ent33" mocap="true" pos="0.28 3.253 0.56" euler="0 0 -1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.0355 0.0205 0.01" rgba="0.9118 0.8241 0.3731 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.0355 0.0205 0.01" rgba="0.9118 0.8241 0.3731 1"/>
    </body>
    <body name="ent34" mocap="true" pos="0.6865 4.1 0.037" euler="0 0 3.1416">
      <geom name="ent34_box" type="box" pos="0 0 -50" size="0.0235 0.0235 0.007" rgba="0.7533 0.5874 0.1919 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 0" size="0.0235 0.0235 0.007" rgba="0.7533 0.5874 0.1919 1"/>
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
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="Dresser"/>
    <text name="lacma.ent06" data="GarbageCan"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent11" data="Safe"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent05 spot=4"/>
    <text name="lacma.ent17" data="RemoteControl on=ent00 spot=2"/>
    <text name="lacma.ent18" data="KeyChain on=ent04 spot=0"/>
    <text name="lacma.ent19" data="CreditCard on=ent03 spot=4"/>
    <text name="lacma.ent20" data="Vase on=ent01 spot=2"/>
    <text name="lacma.ent21" data="KeyChain on=ent04 spot=4"/>
    <text name="lacma.ent22" data="KeyChain on=ent01 spot=3"/>
    <text name="lacma.ent23" data="Pillow on=ent00 spot=1"/>
    <text name="lacma.ent24" data="TissueBox on=ent04 spot=1"/>
    <text name="lacma.ent25" data="Pen on=ent03 spot=3"/>
    <text name="lacma.ent26" data="Mug on=ent03 spot=5"/>
    <text name="lacma.ent27" data="Laptop on=ent02 spot=0"/>
    <text name="lacma.ent28" data="TissueBox on=ent03 spot=0"/>
    <text name="lacma.ent29" data="RemoteControl on=ent03 spot=2"/>
    <text name="lacma.ent30" data="CellPhone on=ent01 spot=4"/>
    <text name="lacma.ent31" data="Mug on=ent03 spot=1"/>
    <text name="lacma.ent32" data="Watch on=ent05 spot=0"/>
    <text name="lacma.ent33" data="KeyChain on=ent01 spot=1"/>
    <text name="lacma.ent34" data="Watch on=ent11 spot=4"/>
  </custom>
  <keyframe>
    <key name="start" qpos="4.75 2.25 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
