<mujoco model="living_room_036">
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
    <light name="sun" directional="true" pos="2.375 2.375 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.375 2.375 0" size="0 0 0.05" rgba="0.5449 0.4607 0.3514 1"/>
    <geom name="wall_s" type="box" pos="2.375 -0.05 1.3" size="2.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.8246 0.8061 0.7638 1"/>
    <geom name="wall_n" type="box" pos="2.375 4.8 1.3" size="2.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.8246 0.8061 0.7638 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.375 1.3" size="0.05 2.375 1.3" contype="0" conaffinity="1" rgba="0.8246 0.8061 0.7638 1"/>
    <geom name="wall_e" type="box" pos="4.8 2.375 1.3" size="0.05 2.375 1.3" contype="0" conaffinity="1" rgba="0.8246 0.8061 0.7638 1"/>
    <geom name="ceiling" type="box" pos="2.375 2.375 2.65" size="2.475 2.475 0.05" group="1" rgba="0.8658 0.8464 0.802 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.5135 3.15 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="1.1415 0.4135 0.225" rgba="0.2711 0.455 0.5994 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.4135 0.4" size="1.1415 0.1 0.4" rgba="0.2169 0.364 0.4795 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="1.1415 0.5135 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="2.15 4.5245 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.702 0.2255 0.255" rgba="0.2075 0.1993 0.2018 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.702 0.2255 0.02" rgba="0.166 0.1595 0.1615 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.702 0.2255 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.85 2 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.4965 0.298 0.025" rgba="0.4847 0.3548 0.2449 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.2979 0.1788 0.2" rgba="0.3877 0.2838 0.1959 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.4965 0.298 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2.5 0.262 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.262 0.262 0.025" rgba="0.5652 0.4614 0.29 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1572 0.1572 0.275" rgba="0.4522 0.3691 0.232 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.262 0.262 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="1.55 0.184 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.4725 0.184 0.58" rgba="0.6801 0.6216 0.4928 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.4725 0.184 0.02" rgba="0.5441 0.4972 0.3942 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.4725 0.184 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="4.5305 2.6 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.43" size="0.483 0.2195 0.43" rgba="0.4905 0.2146 0.2489 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.88" size="0.483 0.2195 0.02" rgba="0.3924 0.1717 0.1991 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.45" size="0.483 0.2195 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="1.15 4.5785 0" euler="0 0 3.1416">
      <geom name="ent06_v0" type="box" pos="0 0 0.26" size="0.1715 0.1715 0.26" rgba="0.3258 0.4076 0.2214 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.535" size="0.1544 0.1544 0.015" rgba="0.2607 0.3261 0.1771 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.275" size="0.1715 0.1715 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="4.4915 3.6 0" euler="0 0 1.5708">
      <geom name="ent07_v0" type="box" pos="0 0 0.575" size="0.2585 0.2585 0.025" rgba="0.5861 0.4713 0.2692 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.275" size="0.1551 0.1551 0.275" rgba="0.4689 0.3771 0.2154 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.3" size="0.2585 0.2585 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="4.533 1.5 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.202 0.425" size="0.2605 0.015 0.425" rgba="0.6069 0.4283 0.4069 1"/>
      <geom name="ent10_left" type="box" pos="-0.2455 0 0.425" size="0.015 0.217 0.425" rgba="0.6069 0.4283 0.4069 1"/>
      <geom name="ent10_right" type="box" pos="0.2455 0 0.425" size="0.015 0.217 0.425" rgba="0.6069 0.4283 0.4069 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2305 0.187 0.015" rgba="0.6069 0.4283 0.4069 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2305 0.187 0.015" rgba="0.6069 0.4283 0.4069 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.2605 0.217 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2605 0.217 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.77" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2605 0.015 0.425" size="0.2605 0.015 0.425" rgba="0.5158 0.364 0.3459 1" mass="1"/>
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
    <body name="ent13" pos="3.3 0.2545 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.2395 0.35" size="0.2795 0.015 0.35" rgba="0.4824 0.4872 0.2868 1"/>
      <geom name="ent13_left" type="box" pos="-0.2645 0 0.35" size="0.015 0.2545 0.35" rgba="0.4824 0.4872 0.2868 1"/>
      <geom name="ent13_right" type="box" pos="0.2645 0 0.35" size="0.015 0.2545 0.35" rgba="0.4824 0.4872 0.2868 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2495 0.2245 0.015" rgba="0.4824 0.4872 0.2868 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2495 0.2245 0.015" rgba="0.4824 0.4872 0.2868 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2795 0.2545 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2695 0.35" size="0.2795 0.015 0.35" rgba="0.41 0.4141 0.2438 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2195 0.2245 0.015" rgba="0.3377 0.341 0.2008 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="4.513 0.237 0.764" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.167 0.167 0.764" rgba="0.8285 0.8733 0.6172 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.167 0.167 0.764" rgba="0.8285 0.8733 0.6172 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.8202 2.389 0.5785" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.18 0.1545 0.1285" rgba="0.8008 0.6089 0.4063 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.18 0.1545 0.1285" rgba="0.8008 0.6089 0.4063 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.735 4.5245 0.5635" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.027 0.097 0.0135" rgba="0.0425 0.1638 0.1558 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.027 0.097 0.0135" rgba="0.0425 0.1638 0.1558 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.631 0.0873 0.61" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.035 0.02 0.01" rgba="0.7796 0.733 0.3562 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.035 0.02 0.01" rgba="0.7796 0.733 0.3562 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.519 1.851 0.455" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.043 0.0275 0.005" rgba="0.1445 0.566 0.7268 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.043 0.0275 0.005" rgba="0.1445 0.566 0.7268 1"/>
    </body>
    <body name="ent20" mocap="true" pos="4.6638 3.4707 0.745" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0725 0.0725 0.145" rgba="0.3053 0.6446 0.6223 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0725 0.0725 0.145" rgba="0.3053 0.6446 0.6223 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.181 1.851 0.458" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.0415 0.078 0.008" rgba="0.0362 0.135 0.0993 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.0415 0.078 0.008" rgba="0.0362 0.135 0.0993 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.369 0.4367 0.6065" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.08 0.0065 0.0065" rgba="0.1374 0.1797 0.6234 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.08 0.0065 0.0065" rgba="0.1374 0.1797 0.6234 1"/>
    </body>
    <body name="ent23" mocap="true" pos="4.6403 2.6 0.907" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.0385 0.0725 0.007" rgba="0.0602 0.131 0.1299 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.0385 0.0725 0.007" rgba="0.0602 0.131 0.1299 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.85 2.149 0.466" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.1795 0.127 0.016" rgba="0.2767 0.4214 0.3281 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.1795 0.127 0.016" rgba="0.2767 0.4214 0.3281 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.8202 3.911 0.5105" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.226 0.176 0.0605" rgba="0.8978 0.8287 0.5921 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.226 0.176 0.0605" rgba="0.8978 0.8287 0.5921 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.4067 2.389 0.5125" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.235 0.1825 0.0625" rgba="0.9638 0.753 0.6503 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.235 0.1825 0.0625" rgba="0.9638 0.753 0.6503 1"/>
    </body>
    <body name="ent27" mocap="true" pos="4.6638 3.7293 0.605" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.044 0.0285 0.005" rgba="0.1276 0.4395 0.8568 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.044 0.0285 0.005" rgba="0.1276 0.4395 0.8568 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.4067 3.15 0.461" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.1625 0.1085 0.011" rgba="0.7707 0.8252 0.8848 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.1625 0.1085 0.011" rgba="0.7707 0.8252 0.8848 1"/>
    </body>
    <body name="ent29" mocap="true" pos="1.55 0.276 1.233" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.0845 0.0845 0.033" rgba="0.3428 0.5488 0.8295 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.0845 0.0845 0.033" rgba="0.3428 0.5488 0.8295 1"/>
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
    <text name="lacma.seed" data="36"/>
    <text name="lacma.size" data="4.75 4.75"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="Dresser"/>
    <text name="lacma.ent06" data="GarbageCan"/>
    <text name="lacma.ent07" data="SideTable"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent00 spot=2"/>
    <text name="lacma.ent17" data="RemoteControl on=ent01 spot=4"/>
    <text name="lacma.ent18" data="KeyChain on=ent03 spot=5"/>
    <text name="lacma.ent19" data="CreditCard on=ent02 spot=4"/>
    <text name="lacma.ent20" data="Vase on=ent07 spot=4"/>
    <text name="lacma.ent21" data="CellPhone on=ent02 spot=5"/>
    <text name="lacma.ent22" data="Pen on=ent03 spot=0"/>
    <text name="lacma.ent23" data="CellPhone on=ent05 spot=3"/>
    <text name="lacma.ent24" data="Laptop on=ent02 spot=0"/>
    <text name="lacma.ent25" data="Pillow on=ent00 spot=1"/>
    <text name="lacma.ent26" data="Pillow on=ent00 spot=5"/>
    <text name="lacma.ent27" data="CreditCard on=ent07 spot=5"/>
    <text name="lacma.ent28" data="Newspaper on=ent00 spot=3"/>
    <text name="lacma.ent29" data="Bowl on=ent04 spot=0"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.75 3 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
