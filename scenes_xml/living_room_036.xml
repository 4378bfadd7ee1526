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
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2605 0.015 0.425" size="0.2605 0.015 0.425" rgba="0.5158 0.364 0.3459 1"/>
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
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.15 0.015 0.15" size="0.15 0.015 0.15" rgba="0.425 0.425 0.425 1"/>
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
    <body name="ent13" pos="3.3 0.2545 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.2395 0.35" size="0.2795 0.015 0.35" rgba="0.4824 0.4872 0.2868 1"/>
      <geom name="ent13_left" type="box" pos="-0.2645 0 0.35" size="0.015 0.2545 0.35" rgba="0.4824 0.4872 0.2868 1"/>
      <geom name="ent13_right" type="box" pos="0.2645 0 0.35" size="0.015 0.2545 0.35" rgba="0.4824 0.4872 0.2868 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2495 0.2245 0.015" rgba="0.4824 0.4872 0.2868 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2495 0.2245 0.015" rgba="0.4824 0.4872 0.2868 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2795 0.2545 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2695 0.35" size="0.2795 0.015 0.35" rgba="0.41 0.4141 0.2438 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2195 0.2245 0.015" rgba="0.3377 0.341 0.2008 1"/>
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
    <body name="ent15" mocap="true" pos="4.513 4.513 0.764" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.167 0.167 0.764" rgba="0.7935 0.7785 0.7233 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.167 0.167 0.764" rgba="0.7935 0.7785 0.7233 1"/>
    </body>
    <body name="ent16" mocap="true" pos="4.63 2.237 1.02" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.168 0.144 0.12" rgba="0.745 0.6508 0.4089 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.168 0.144 0.12" rgba="0.745 0.6508 0.4089 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.358 0.404 0.6125" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.025 0.0905 0.0125" rgba="0.1829 0.0425 0.1838 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.025 0.0905 0.0125" rgba="0.1829 0.0425 0.1838 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.4735 2.178 0.46" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0355 0.0205 0.01" rgba="0.8276 0.6796 0.283 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0355 0.0205 0.01" rgba="0.8276 0.6796 0.283 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.642 0.404 0.6055" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0455 0.0295 0.0055" rgba="0.2058 0.4445 0.866 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0455 0.0295 0.0055" rgba="0.2058 0.4445 0.866 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.2265 2.178 0.577" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0635 0.0635 0.127" rgba="0.2816 0.6053 0.6446 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0635 0.0635 0.127" rgba="0.2816 0.6053 0.6446 1"/>
    </body>
    <body name="ent21" mocap="true" pos="1.1975 0.12 1.2075" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.041 0.077 0.0075" rgba="0.1334 0.0362 0.155 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.041 0.077 0.0075" rgba="0.1334 0.0362 0.155 1"/>
    </body>
    <body name="ent22" mocap="true" pos="4.353 3.6 0.606" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.073 0.006 0.006" rgba="0.1447 0.2374 0.6797 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.073 0.006 0.006" rgba="0.1447 0.2374 0.6797 1"/>
    </body>
    <body name="ent23" mocap="true" pos="4.63 2.963 0.907" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.036 0.068 0.007" rgba="0.0729 0.0602 0.151 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.036 0.068 0.007" rgba="0.0729 0.0602 0.151 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.85 1.822 0.465" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.172 0.1215 0.015" rgba="0.3108 0.2767 0.4514 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.172 0.1215 0.015" rgba="0.3108 0.2767 0.4514 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.22 4.1715 0.506" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.2105 0.1635 0.056" rgba="0.904 0.7978 0.6287 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.2105 0.1635 0.056" rgba="0.904 0.7978 0.6287 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.807 3.15 0.5095" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.223 0.1735 0.0595" rgba="0.9755 0.8638 0.553 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.223 0.1735 0.0595" rgba="0.9755 0.8638 0.553 1"/>
    </body>
    <body name="ent27" mocap="true" pos="1.9025 0.12 1.2055" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.045 0.029 0.0055" rgba="0.2247 0.4276 0.7395 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.045 0.029 0.0055" rgba="0.2247 0.4276 0.7395 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.807 4.1715 0.4605" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.1605 0.107 0.0105" rgba="0.8203 0.7707 0.7952 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.1605 0.107 0.0105" rgba="0.8203 0.7707 0.7952 1"/>
    </body>
    <body name="ent29" mocap="true" pos="4.431 2.963 0.938" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.0975 0.0975 0.038" rgba="0.25 0.5428 0.8988 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.0975 0.0975 0.038" rgba="0.25 0.5428 0.8988 1"/>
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
    <text name="lacma.ent16" data="Box on=ent05 spot=4"/>
    <text name="lacma.ent17" data="RemoteControl on=ent03 spot=1"/>
    <text name="lacma.ent18" data="KeyChain on=ent02 spot=1"/>
    <text name="lacma.ent19" data="CreditCard on=ent03 spot=2"/>
    <text name="lacma.ent20" data="Vase on=ent02 spot=2"/>
    <text name="lacma.ent21" data="CellPhone on=ent04 spot=4"/>
    <text name="lacma.ent22" data="Pen on=ent07 spot=0"/>
    <text name="lacma.ent23" data="CellPhone on=ent05 spot=5"/>
    <text name="lacma.ent24" data="Laptop on=ent02 spot=3"/>
    <text name="lacma.ent25" data="Pillow on=ent00 spot=4"/>
    <text name="lacma.ent26" data="Pillow on=ent00 spot=0"/>
    <text name="lacma.ent27" data="CreditCard on=ent04 spot=5"/>
    <text name="lacma.ent28" data="Newspaper on=ent00 spot=1"/>
    <text name="lacma.ent29" data="Bowl on=ent05 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="4 4.5 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
