<mujoco model="living_room_003">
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
    <light name="sun" directional="true" pos="2.875 2.75 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.875 2.75 0" size="0 0 0.05" rgba="0.5604 0.4709 0.3275 1"/>
    <geom name="wall_s" type="box" pos="2.875 -0.05 1.3" size="2.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8646 0.8004 0.748 1"/>
    <geom name="wall_n" type="box" pos="2.875 5.55 1.3" size="2.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8646 0.8004 0.748 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.75 1.3" size="0.05 2.75 1.3" contype="0" conaffinity="1" rgba="0.8646 0.8004 0.748 1"/>
    <geom name="wall_e" type="box" pos="5.8 2.75 1.3" size="0.05 2.75 1.3" contype="0" conaffinity="1" rgba="0.8646 0.8004 0.748 1"/>
    <geom name="ceiling" type="box" pos="2.875 2.75 2.65" size="2.975 2.85 0.05" group="1" rgba="0.9078 0.8404 0.7854 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="4.5 0.5105 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="1.134 0.4105 0.225" rgba="0.3236 0.398 0.6702 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.4105 0.4" size="1.134 0.1 0.4" rgba="0.2589 0.3184 0.5361 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="1.134 0.5105 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="1.65 0.222 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.691 0.222 0.255" rgba="0.1743 0.1878 0.351 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.691 0.222 0.02" rgba="0.1395 0.1502 0.2808 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.691 0.222 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.2 2.95 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.475 0.285 0.025" rgba="0.5057 0.3142 0.1776 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.285 0.171 0.2" rgba="0.4046 0.2514 0.1421 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.475 0.285 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="5.535 2.2 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.215 0.215 0.025" rgba="0.5617 0.4827 0.2441 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.129 0.129 0.275" rgba="0.4493 0.3862 0.1953 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.215 0.215 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="1.2 5.0205 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0.1 0.225" size="0.4795 0.3795 0.225" rgba="0.6269 0.2627 0.3114 1"/>
      <geom name="ent04_v1" type="box" pos="0 -0.3795 0.4" size="0.4795 0.1 0.4" rgba="0.5015 0.2102 0.2491 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.4" size="0.4795 0.4795 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="2.6 5.2625 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.43" size="0.522 0.2375 0.43" rgba="0.4238 0.3594 0.2502 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.88" size="0.522 0.2375 0.02" rgba="0.339 0.2875 0.2001 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.45" size="0.522 0.2375 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="5.561 3.5 0" euler="0 0 1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.26" size="0.189 0.189 0.26" rgba="0.3756 0.3717 0.3433 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.535" size="0.1701 0.1701 0.015" rgba="0.3005 0.2973 0.2747 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.275" size="0.189 0.189 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="0.213 1.25 0" euler="0 0 -1.5708">
      <geom name="ent07_v0" type="box" pos="0 0 0.575" size="0.213 0.213 0.025" rgba="0.5913 0.4829 0.3698 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.275" size="0.1278 0.1278 0.275" rgba="0.4731 0.3863 0.2958 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.3" size="0.213 0.213 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.2275 2.55 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.2125 0.425" size="0.273 0.015 0.425" rgba="0.5913 0.56 0.3794 1"/>
      <geom name="ent10_left" type="box" pos="-0.258 0 0.425" size="0.015 0.2275 0.425" rgba="0.5913 0.56 0.3794 1"/>
      <geom name="ent10_right" type="box" pos="0.258 0 0.425" size="0.015 0.2275 0.425" rgba="0.5913 0.56 0.3794 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.243 0.1975 0.015" rgba="0.5913 0.56 0.3794 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.243 0.1975 0.015" rgba="0.5913 0.56 0.3794 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.273 0.2275 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.273 0.2275 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.94" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.273 0.015 0.425" size="0.273 0.015 0.425" rgba="0.5026 0.476 0.3225 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="5.15 5.2445 0" euler="0 0 3.1416">
      <geom name="ent11_back" type="box" pos="0 -0.2405 0.275" size="0.2555 0.015 0.275" rgba="0.3606 0.3639 0.3811 1"/>
      <geom name="ent11_left" type="box" pos="-0.2405 0 0.275" size="0.015 0.2555 0.275" rgba="0.3606 0.3639 0.3811 1"/>
      <geom name="ent11_right" type="box" pos="0.2405 0 0.275" size="0.015 0.2555 0.275" rgba="0.3606 0.3639 0.3811 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.535" size="0.2255 0.2255 0.015" rgba="0.3606 0.3639 0.3811 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2255 0.2255 0.015" rgba="0.3606 0.3639 0.3811 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.275" size="0.2555 0.2555 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2555 0.2555 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.7" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2555 0.015 0.275" size="0.2555 0.015 0.275" rgba="0.3065 0.3093 0.3239 1" mass="1"/>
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
    <body name="ent13" pos="4.3 5.2425 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.2425 0.35" size="0.2835 0.015 0.35" rgba="0.5879 0.4182 0.3707 1"/>
      <geom name="ent13_left" type="box" pos="-0.2685 0 0.35" size="0.015 0.2575 0.35" rgba="0.5879 0.4182 0.3707 1"/>
      <geom name="ent13_right" type="box" pos="0.2685 0 0.35" size="0.015 0.2575 0.35" rgba="0.5879 0.4182 0.3707 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2535 0.2275 0.015" rgba="0.5879 0.4182 0.3707 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2535 0.2275 0.015" rgba="0.5879 0.4182 0.3707 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2835 0.2575 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2725 0.35" size="0.2835 0.015 0.35" rgba="0.4997 0.3555 0.3151 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2235 0.2275 0.015" rgba="0.4115 0.2927 0.2595 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.2505 0.2505 0.8245" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1805 0.1805 0.8245" rgba="0.877 0.8597 0.6393 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1805 0.1805 0.8245" rgba="0.877 0.8597 0.6393 1"/>
    </body>
    <body name="ent16" mocap="true" pos="4.5 0.4053 0.565" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.161 0.138 0.115" rgba="0.7754 0.5466 0.411 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.161 0.138 0.115" rgba="0.7754 0.5466 0.411 1"/>
    </body>
    <body name="ent17" mocap="true" pos="5.4275 2.3433 0.6115" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.023 0.082 0.0115" rgba="0.1663 0.1266 0.1003 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.023 0.082 0.0115" rgba="0.1663 0.1266 0.1003 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.213 1.3565 0.6095" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0325 0.0185 0.0095" rgba="0.9002 0.7813 0.335 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0325 0.0185 0.0095" rgba="0.9002 0.7813 0.335 1"/>
    </body>
    <body name="ent19" mocap="true" pos="1.5348 0.222 0.5545" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.04 0.026 0.0045" rgba="0.1552 0.422 0.8333 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.04 0.026 0.0045" rgba="0.1552 0.422 0.8333 1"/>
    </body>
    <body name="ent20" mocap="true" pos="5.6425 2.0567 0.7265" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0635 0.0635 0.1265" rgba="0.3513 0.5847 0.6206 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0635 0.0635 0.1265" rgba="0.3513 0.5847 0.6206 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.2 3.0925 0.4545" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.0395 0.0255 0.0045" rgba="0.1503 0.5278 0.8214 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.0395 0.0255 0.0045" rgba="0.1503 0.5278 0.8214 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.252 5.3812 1.017" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.056 0.056 0.117" rgba="0.72 0.6453 0.5562 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.056 0.056 0.117" rgba="0.72 0.6453 0.5562 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.5167 2.8075 0.459" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.1385 0.092 0.009" rgba="0.9095 0.8198 0.7637 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.1385 0.092 0.009" rgba="0.9095 0.8198 0.7637 1"/>
    </body>
    <body name="ent24" mocap="true" pos="5.6425 2.3433 0.6135" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0265 0.0955 0.0135" rgba="0.1504 0.1898 0.1241 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0265 0.0955 0.0135" rgba="0.1504 0.1898 0.1241 1"/>
    </body>
    <body name="ent25" mocap="true" pos="1.8833 2.8075 0.597" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0735 0.0735 0.147" rgba="0.2638 0.5397 0.5552 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0735 0.0735 0.147" rgba="0.2638 0.5397 0.5552 1"/>
    </body>
    <body name="ent26" mocap="true" pos="4.5 0.8157 0.5745" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.174 0.149 0.1245" rgba="0.8171 0.5495 0.4686 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.174 0.149 0.1245" rgba="0.8171 0.5495 0.4686 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.252 5.1438 0.938" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.098 0.098 0.038" rgba="0.289 0.4943 0.8604 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.098 0.098 0.038" rgba="0.289 0.4943 0.8604 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.071 1.3565 0.6555" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0505 0.0505 0.0555" rgba="0.8404 0.8694 0.9138 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0505 0.0505 0.0555" rgba="0.8404 0.8694 0.9138 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.3263 2.388 0.088" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.053 0.053 0.058" rgba="0.9782 0.9784 0.9237 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.053 0.053 0.058" rgba="0.9782 0.9784 0.9237 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.355 1.1435 0.606" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0725 0.006 0.006" rgba="0.1272 0.1534 0.6249 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0725 0.006 0.006" rgba="0.1272 0.1534 0.6249 1"/>
    </body>
    <body name="ent31" mocap="true" pos="4.1883 5.3942 0.0945" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.0395 0.0255 0.0045" rgba="0.1881 0.5655 0.773 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.0395 0.0255 0.0045" rgba="0.1881 0.5655 0.773 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.071 1.1435 0.608" euler="0 0 -1.5708">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.027 0.027 0.008" rgba="0.664 0.621 0.2436 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.027 0.027 0.008" rgba="0.664 0.621 0.2436 1"/>
    </body>
    <body name="ent33" mocap="true" pos="1.3045 0.222 0.663" euler="0 0 0">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.0545 0.0545 0.113" rgba="0.7969 0.654 0.5351 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.0545 0.0545 0.113" rgba="0.7969 0.654 0.5351 1"/>
    </body>
    <body name="ent34" mocap="true" pos="2.6 5.1438 1.0435" euler="0 0 3.1416">
      <geom name="ent34_box" type="box" pos="0 0 -50" size="0.072 0.072 0.1435" rgba="0.2995 0.5887 0.5579 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 0" size="0.072 0.072 0.1435" rgba="0.2995 0.5887 0.5579 1"/>
    </body>
    <body name="ent35" mocap="true" pos="5.6425 2.2 0.6135" euler="0 0 1.5708">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.027 0.0965 0.0135" rgba="0.1464 0.0934 0.1165 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.027 0.0965 0.0135" rgba="0.1464 0.0934 0.1165 1"/>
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
    <text name="lacma.seed" data="3"/>
    <text name="lacma.size" data="5.75 5.5"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="ArmChair"/>
    <text name="lacma.ent05" data="Dresser"/>
    <text name="lacma.ent06" data="GarbageCan"/>
    <text name="lacma.ent07" data="SideTable"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent11" data="Safe"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent00 spot=3"/>
    <text name="lacma.ent17" data="RemoteControl on=ent03 spot=2"/>
    <text name="lacma.ent18" data="KeyChain on=ent07 spot=2"/>
    <text name="lacma.ent19" data="CreditCard on=ent01 spot=0"/>
    <text name="lacma.ent20" data="Vase on=ent03 spot=4"/>
    <text name="lacma.ent21" data="CreditCard on=ent02 spot=0"/>
    <text name="lacma.ent22" data="Statue on=ent05 spot=5"/>
    <text name="lacma.ent23" data="Newspaper on=ent02 spot=5"/>
    <text name="lacma.ent24" data="RemoteControl on=ent03 spot=5"/>
    <text name="lacma.ent25" data="Vase on=ent02 spot=4"/>
    <text name="lacma.ent26" data="Box on=ent00 spot=0"/>
    <text name="lacma.ent27" data="Bowl on=ent05 spot=2"/>
    <text name="lacma.ent28" data="Mug on=ent07 spot=4"/>
    <text name="lacma.ent29" data="Mug on=ent10 spot=2"/>
    <text name="lacma.ent30" data="Pen on=ent07 spot=1"/>
    <text name="lacma.ent31" data="CreditCard on=ent13 spot=5"/>
    <text name="lacma.ent32" data="Watch on=ent07 spot=5"/>
    <text name="lacma.ent33" data="Statue on=ent01 spot=2"/>
    <text name="lacma.ent34" data="Vase on=ent05 spot=0"/>
    <text name="lacma.ent35" data="RemoteControl on=ent03 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.75 3.75 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
