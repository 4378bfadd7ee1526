<mujoco model="living_room_037">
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
    <light name="sun" directional="true" pos="3 3.25 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3 3.25 0" size="0 0 0.05" rgba="0.5188 0.4285 0.2801 1"/>
    <geom name="wall_s" type="box" pos="3 -0.05 1.3" size="3.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8211 0.7906 0.8351 1"/>
    <geom name="wall_n" type="box" pos="3 6.55 1.3" size="3.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8211 0.7906 0.8351 1"/>
    <geom name="wall_w" type="box" pos="-0.05 3.25 1.3" size="0.05 3.25 1.3" contype="0" conaffinity="1" rgba="0.8211 0.7906 0.8351 1"/>
    <geom name="wall_e" type="box" pos="6.05 3.25 1.3" size="0.05 3.25 1.3" contype="0" conaffinity="1" rgba="0.8211 0.7906 0.8351 1"/>
    <geom name="ceiling" type="box" pos="3 3.25 2.65" size="3.1 3.35 0.05" group="1" rgba="0.8621 0.8301 0.8768 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="5.543 2.5 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="1.015 0.357 0.225" rgba="0.3229 0.4558 0.5867 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.357 0.4" size="1.015 0.1 0.4" rgba="0.2583 0.3646 0.4694 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="1.015 0.457 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.7 0.2115 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.658 0.2115 0.255" rgba="0.1875 0.2035 0.3107 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.658 0.2115 0.02" rgba="0.15 0.1628 0.2486 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.658 0.2115 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3 4.1 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.465 0.279 0.025" rgba="0.379 0.3599 0.1891 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.279 0.1674 0.2" rgba="0.3032 0.2879 0.1513 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.465 0.279 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="4.1 6.2695 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2305 0.2305 0.025" rgba="0.6361 0.4912 0.3464 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1383 0.1383 0.275" rgba="0.5089 0.393 0.2771 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2305 0.2305 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="5.838 4.1 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.4165 0.162 0.58" rgba="0.605 0.4711 0.3519 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.4165 0.162 0.02" rgba="0.484 0.3769 0.2815 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.4165 0.162 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.75 6.2185 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.43" size="0.6195 0.2815 0.43" rgba="0.4835 0.2951 0.1631 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.88" size="0.6195 0.2815 0.02" rgba="0.3868 0.2361 0.1305 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.45" size="0.6195 0.2815 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.174 1.55 0" euler="0 0 -1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.26" size="0.174 0.174 0.26" rgba="0.2229 0.3042 0.2764 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.535" size="0.1566 0.1566 0.015" rgba="0.1783 0.2433 0.2211 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.275" size="0.174 0.174 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="2 2.35 0" euler="0 0 1.5708">
      <geom name="ent07_v0" type="box" pos="0 0 0.19" size="0.3375 0.3375 0.19" rgba="0.449 0.4745 0.4877 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.4" size="0.3375 0.3375 0.02" rgba="0.3592 0.3796 0.3902 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.21" size="0.3375 0.3375 0.21" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="5.7695 4.95 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.2155 0.425" size="0.2765 0.015 0.425" rgba="0.5681 0.4458 0.3797 1"/>
      <geom name="ent10_left" type="box" pos="-0.2615 0 0.425" size="0.015 0.2305 0.425" rgba="0.5681 0.4458 0.3797 1"/>
      <geom name="ent10_right" type="box" pos="0.2615 0 0.425" size="0.015 0.2305 0.425" rgba="0.5681 0.4458 0.3797 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2465 0.2005 0.015" rgba="0.5681 0.4458 0.3797 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2465 0.2005 0.015" rgba="0.5681 0.4458 0.3797 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.2765 0.2305 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2765 0.2305 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.99" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2765 0.015 0.425" size="0.2765 0.015 0.425" rgba="0.4828 0.3789 0.3227 1" mass="1"/>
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
    <body name="ent13" pos="5.15 6.283 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.202 0.35" size="0.2385 0.015 0.35" rgba="0.5906 0.3825 0.3798 1"/>
      <geom name="ent13_left" type="box" pos="-0.2235 0 0.35" size="0.015 0.217 0.35" rgba="0.5906 0.3825 0.3798 1"/>
      <geom name="ent13_right" type="box" pos="0.2235 0 0.35" size="0.015 0.217 0.35" rgba="0.5906 0.3825 0.3798 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2085 0.187 0.015" rgba="0.5906 0.3825 0.3798 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2085 0.187 0.015" rgba="0.5906 0.3825 0.3798 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2385 0.217 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.232 0.35" size="0.2385 0.015 0.35" rgba="0.502 0.3251 0.3229 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.1785 0.187 0.015" rgba="0.4134 0.2677 0.2659 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="5.7535 0.2465 0.807" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1765 0.1765 0.807" rgba="0.8935 0.7654 0.638 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1765 0.1765 0.807" rgba="0.8935 0.7654 0.638 1"/>
    </body>
    <body name="ent16" mocap="true" pos="5.6215 2.5 0.5685" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.166 0.1425 0.1185" rgba="0.7417 0.5369 0.4515 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.166 0.1425 0.1185" rgba="0.7417 0.5369 0.4515 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.5903 0.2115 0.562" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.024 0.087 0.012" rgba="0.0871 0.0797 0.1027 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.024 0.087 0.012" rgba="0.0871 0.0797 0.1027 1"/>
    </body>
    <body name="ent18" mocap="true" pos="5.2392 6.1583 0.101" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0385 0.022 0.011" rgba="0.7828 0.7474 0.3402 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0385 0.022 0.011" rgba="0.7828 0.7474 0.3402 1"/>
    </body>
    <body name="ent19" mocap="true" pos="4.2152 6.1158 0.6055" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0465 0.03 0.0055" rgba="0.2044 0.5293 0.7435 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0465 0.03 0.0055" rgba="0.2044 0.5293 0.7435 1"/>
    </body>
    <body name="ent20" mocap="true" pos="5.919 4.3777 1.34" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.07 0.07 0.14" rgba="0.2877 0.5619 0.6229 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.07 0.07 0.14" rgba="0.2877 0.5619 0.6229 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.9848 6.2695 0.6645" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0325 0.0325 0.0645" rgba="0.8861 0.8509 0.8149 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0325 0.0325 0.0645" rgba="0.8861 0.8509 0.8149 1"/>
    </body>
    <body name="ent22" mocap="true" pos="5.6215 3.1767 0.5795" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.181 0.1555 0.1295" rgba="0.7979 0.5353 0.4023 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.181 0.1555 0.1295" rgba="0.7979 0.5353 0.4023 1"/>
    </body>
    <body name="ent23" mocap="true" pos="1.163 6.3593 0.9345" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0885 0.0885 0.0345" rgba="0.3095 0.5486 0.8338 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0885 0.0885 0.0345" rgba="0.3095 0.5486 0.8338 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.8605 4.1 0.466" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.183 0.129 0.016" rgba="0.3302 0.4123 0.3366 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.183 0.129 0.016" rgba="0.3302 0.4123 0.3366 1"/>
    </body>
    <body name="ent25" mocap="true" pos="5.2645 3.1767 0.4595" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.145 0.0965 0.0095" rgba="0.9113 0.8163 0.883 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.145 0.0965 0.0095" rgba="0.9113 0.8163 0.883 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.1395 4.1 0.466" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.1835 0.1295 0.016" rgba="0.3622 0.3347 0.4309 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.1835 0.1295 0.016" rgba="0.3622 0.3347 0.4309 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.75 6.3593 0.9325" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.084 0.084 0.0325" rgba="0.3688 0.4536 0.8685 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.084 0.084 0.0325" rgba="0.3688 0.4536 0.8685 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.371 0.2115 0.557" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0235 0.0235 0.007" rgba="0.6898 0.5865 0.2616 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0235 0.0235 0.007" rgba="0.6898 0.5865 0.2616 1"/>
    </body>
    <body name="ent29" mocap="true" pos="5.8697 4.7857 0.0905" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.055 0.055 0.0605" rgba="0.8928 0.9075 0.8604 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.055 0.055 0.0605" rgba="0.8928 0.9075 0.8604 1"/>
    </body>
    <body name="ent30" mocap="true" pos="2.8605 3.79 0.462" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0245 0.088 0.012" rgba="0.1456 0.1869 0.082 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0245 0.088 0.012" rgba="0.1456 0.1869 0.082 1"/>
    </body>
    <body name="ent31" mocap="true" pos="4.2152 6.4232 0.6715" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.036 0.036 0.0715" rgba="0.8991 0.8595 0.7283 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.036 0.036 0.0715" rgba="0.8991 0.8595 0.7283 1"/>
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
    <text name="lacma.seed" data="37"/>
    <text name="lacma.size" data="6 6.5"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="Dresser"/>
    <text name="lacma.ent06" data="GarbageCan"/>
    <text name="lacma.ent07" data="Ottoman"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent00 spot=3"/>
    <text name="lacma.ent17" data="RemoteControl on=ent01 spot=0"/>
    <text name="lacma.ent18" data="KeyChain on=ent13 spot=0"/>
    <text name="lacma.ent19" data="CreditCard on=ent03 spot=0"/>
    <text name="lacma.ent20" data="Vase on=ent04 spot=5"/>
    <text name="lacma.ent21" data="Candle on=ent03 spot=3"/>
    <text name="lacma.ent22" data="Box on=ent00 spot=5"/>
    <text name="lacma.ent23" data="Bowl on=ent05 spot=4"/>
    <text name="lacma.ent24" data="Laptop on=ent02 spot=0"/>
    <text name="lacma.ent25" data="Newspaper on=ent00 spot=2"/>
    <text name="lacma.ent26" data="Laptop on=ent02 spot=3"/>
    <text name="lacma.ent27" data="Bowl on=ent05 spot=3"/>
    <text name="lacma.ent28" data="Watch on=ent01 spot=2"/>
    <text name="lacma.ent29" data="Mug on=ent10 spot=4"/>
    <text name="lacma.ent30" data="RemoteControl on=ent02 spot=1"/>
    <text name="lacma.ent31" data="Candle on=ent03 spot=4"/>
  </custom>
  <keyframe>
    <key name="start" qpos="4 4 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
