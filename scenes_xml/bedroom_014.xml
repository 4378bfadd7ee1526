<mujoco model="bedroom_014">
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
    <light name="sun" directional="true" pos="3.125 2 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.125 2 0" size="0 0 0.05" rgba="0.6241 0.4506 0.3637 1"/>
    <geom name="wall_s" type="box" pos="3.125 -0.05 1.3" size="3.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.8643 0.8272 0.753 1"/>
    <geom name="wall_n" type="box" pos="3.125 4.05 1.3" size="3.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.8643 0.8272 0.753 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2 1.3" size="0.05 2 1.3" contype="0" conaffinity="1" rgba="0.8643 0.8272 0.753 1"/>
    <geom name="wall_e" type="box" pos="6.3 2 1.3" size="0.05 2 1.3" contype="0" conaffinity="1" rgba="0.8643 0.8272 0.753 1"/>
    <geom name="ceiling" type="box" pos="3.125 2 2.65" size="3.225 2.1 0.05" group="1" rgba="0.9075 0.8686 0.7906 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.989 2.3 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.7915 0.939 0.3" rgba="0.8444 0.8875 0.9314 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.939 0.5" size="0.7915 0.05 0.5" rgba="0.6755 0.71 0.7452 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.7915 0.989 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="5.96 1.85 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.58 0.29 0.025" rgba="0.5114 0.316 0.2438 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.348 0.174 0.35" rgba="0.4091 0.2528 0.195 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.58 0.29 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.6 3.762 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.524 0.238 0.43" rgba="0.3985 0.3121 0.1352 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.524 0.238 0.02" rgba="0.3188 0.2497 0.1081 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.524 0.238 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2.4 0.217 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.217 0.217 0.025" rgba="0.6212 0.3739 0.2643 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1302 0.1302 0.275" rgba="0.4969 0.2991 0.2114 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.217 0.217 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="4.35 3.803 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.507 0.197 0.58" rgba="0.6873 0.5528 0.4044 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.507 0.197 0.02" rgba="0.5498 0.4423 0.3235 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.507 0.197 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.1615 0.9 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1615 0.1615 0.26" rgba="0.2367 0.4101 0.3501 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1454 0.1454 0.015" rgba="0.1894 0.328 0.2801 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1615 0.1615 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="5.5 3.6115 0" euler="0 0 3.1416">
      <geom name="ent06_v0" type="box" pos="0 0.1 0.225" size="0.3885 0.2885 0.225" rgba="0.5945 0.2637 0.3175 1"/>
      <geom name="ent06_v1" type="box" pos="0 -0.2885 0.4" size="0.3885 0.1 0.4" rgba="0.4756 0.211 0.254 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.4" size="0.3885 0.3885 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0 0 -50" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.135 0.15" size="0.15 0.015 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent10_left" type="box" pos="-0.135 0 0.15" size="0.015 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent10_right" type="box" pos="0.135 0 0.15" size="0.015 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.285" size="0.12 0.12 0.015" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.12 0.12 0.015" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.15" size="0.15 0.15 0.15" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.15 0.15 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.6" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.15 0.015 0.15" size="0.15 0.015 0.15" rgba="0.425 0.425 0.425 1" mass="1"/>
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
    <body name="ent13" pos="1.3 0.2605 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.2455 0.35" size="0.2865 0.015 0.35" rgba="0.5423 0.4241 0.3326 1"/>
      <geom name="ent13_left" type="box" pos="-0.2715 0 0.35" size="0.015 0.2605 0.35" rgba="0.5423 0.4241 0.3326 1"/>
      <geom name="ent13_right" type="box" pos="0.2715 0 0.35" size="0.015 0.2605 0.35" rgba="0.5423 0.4241 0.3326 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2565 0.2305 0.015" rgba="0.5423 0.4241 0.3326 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2565 0.2305 0.015" rgba="0.5423 0.4241 0.3326 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2865 0.2605 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2755 0.35" size="0.2865 0.015 0.35" rgba="0.461 0.3604 0.2827 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2265 0.2305 0.015" rgba="0.3796 0.2968 0.2328 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="4.25 0.2615 0" euler="0 0 0">
      <geom name="ent14_back" type="box" pos="0 -0.2465 0.35" size="0.2875 0.015 0.35" rgba="0.4714 0.3452 0.3232 1"/>
      <geom name="ent14_left" type="box" pos="-0.2725 0 0.35" size="0.015 0.2615 0.35" rgba="0.4714 0.3452 0.3232 1"/>
      <geom name="ent14_right" type="box" pos="0.2725 0 0.35" size="0.015 0.2615 0.35" rgba="0.4714 0.3452 0.3232 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.2575 0.2315 0.015" rgba="0.4714 0.3452 0.3232 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.2575 0.2315 0.015" rgba="0.4714 0.3452 0.3232 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.2875 0.2615 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.2765 0.35" size="0.2875 0.015 0.35" rgba="0.4007 0.2934 0.2747 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.2275 0.2315 0.015" rgba="0.33 0.2416 0.2262 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="5.815 1.85 0.987" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.116 0.116 0.237" rgba="0.9308 0.8784 0.5922 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.116 0.116 0.237" rgba="0.9308 0.8784 0.5922 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.2507 3.643 0.922" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.12 0.087 0.022" rgba="0.6009 0.2622 0.2354 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.12 0.087 0.022" rgba="0.6009 0.2622 0.2354 1"/>
    </body>
    <body name="ent17" mocap="true" pos="6.105 1.85 0.758" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.042 0.079 0.008" rgba="0.113 0.1314 0.0461 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.042 0.079 0.008" rgba="0.113 0.1314 0.0461 1"/>
    </body>
    <body name="ent18" mocap="true" pos="4.688 3.7045 1.2525" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0475 0.0475 0.0525" rgba="0.8776 0.88 0.915 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0475 0.0475 0.0525" rgba="0.8776 0.88 0.915 1"/>
    </body>
    <body name="ent19" mocap="true" pos="4.688 3.9015 1.2545" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.065 0.038 0.0545" rgba="0.8061 0.3364 0.2065 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.065 0.038 0.0545" rgba="0.8061 0.3364 0.2065 1"/>
    </body>
    <body name="ent20" mocap="true" pos="4.35 3.9015 1.2055" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.09 0.0055 0.0055" rgba="0.9746 0.8551 0.1414 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.09 0.0055 0.0055" rgba="0.9746 0.8551 0.1414 1"/>
    </body>
    <body name="ent21" mocap="true" pos="5.815 1.4633 0.7545" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.056 0.056 0.0045" rgba="0.8403 0.9008 0.9432 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.056 0.056 0.0045" rgba="0.8403 0.9008 0.9432 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.6 3.881 0.935" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0895 0.0895 0.035" rgba="0.27 0.4918 0.8654 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0895 0.0895 0.035" rgba="0.27 0.4918 0.8654 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.5085 0.0723 0.6495" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.0595 0.0345 0.0495" rgba="0.754 0.2829 0.1622 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.0595 0.0345 0.0495" rgba="0.754 0.2829 0.1622 1"/>
    </body>
    <body name="ent24" mocap="true" pos="6.105 1.4633 0.8685" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.1655 0.142 0.1185" rgba="0.7058 0.6396 0.3929 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.1655 0.142 0.1185" rgba="0.7058 0.6396 0.3929 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.413 2.6957 0.6635" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.238 0.185 0.0635" rgba="0.849 0.7464 0.6197 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.238 0.185 0.0635" rgba="0.849 0.7464 0.6197 1"/>
    </body>
    <body name="ent26" mocap="true" pos="2.5085 0.217 0.61" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.035 0.02 0.01" rgba="0.861 0.71 0.2843 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.035 0.02 0.01" rgba="0.861 0.71 0.2843 1"/>
    </body>
    <body name="ent27" mocap="true" pos="6.105 2.2367 0.7685" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.103 0.075 0.0185" rgba="0.5959 0.2025 0.2685 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.103 0.075 0.0185" rgba="0.5959 0.2025 0.2685 1"/>
    </body>
    <body name="ent28" mocap="true" pos="1.665 2.6957 0.6165" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.187 0.132 0.0165" rgba="0.3957 0.2872 0.4149 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.187 0.132 0.0165" rgba="0.3957 0.2872 0.4149 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.9493 3.881 0.9325" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.0835 0.0835 0.0325" rgba="0.2305 0.4739 0.8615 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.0835 0.0835 0.0325" rgba="0.2305 0.4739 0.8615 1"/>
    </body>
    <body name="ent30" mocap="true" pos="1.039 1.9043 0.611" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.038 0.022 0.011" rgba="0.8685 0.6874 0.2481 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.038 0.022 0.011" rgba="0.8685 0.6874 0.2481 1"/>
    </body>
    <body name="ent31" mocap="true" pos="1.665 1.9043 0.608" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.0275 0.0275 0.008" rgba="0.6271 0.6279 0.1614 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.0275 0.0275 0.008" rgba="0.6271 0.6279 0.1614 1"/>
    </body>
    <body name="ent32" mocap="true" pos="1.039 2.6957 0.605" euler="0 0 -1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.044 0.0285 0.005" rgba="0.2491 0.5404 0.812 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.044 0.0285 0.005" rgba="0.2491 0.5404 0.812 1"/>
    </body>
    <body name="ent33" mocap="true" pos="0.413 1.9043 0.6135" euler="0 0 -1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.155 0.1095 0.0135" rgba="0.3132 0.2838 0.3299 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.155 0.1095 0.0135" rgba="0.3132 0.2838 0.3299 1"/>
    </body>
    <body name="ent34" mocap="true" pos="1.1867 0.2605 0.1" euler="0 0 0">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.035 0.02 0.01" rgba="0.8431 0.754 0.3507 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.035 0.02 0.01" rgba="0.8431 0.754 0.3507 1"/>
    </body>
    <body name="ent35" mocap="true" pos="2.5085 0.3617 0.605" euler="0 0 0">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.089 0.005 0.005" rgba="0.8732 0.7539 0.1544 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.089 0.005 0.005" rgba="0.8732 0.7539 0.1544 1"/>
    </body>
    <body name="ent36" mocap="true" pos="5.815 2.2367 0.7655" euler="0 0 1.5708">
      <geom name="ent36_box" type="box" pos="0 0 0" size="0.177 0.125 0.0155" rgba="0.3104 0.3642 0.4036 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 -50" size="0.177 0.125 0.0155" rgba="0.3104 0.3642 0.4036 1"/>
    </body>
    <body name="ent37" mocap="true" pos="2.2915 0.3617 0.605" euler="0 0 0">
      <geom name="ent37_box" type="box" pos="0 0 0" size="0.085 0.005 0.005" rgba="0.8926 0.7866 0.0276 1"/>
      <geom name="ent37_ell" type="ellipsoid" pos="0 0 -50" size="0.085 0.005 0.005" rgba="0.8926 0.7866 0.0276 1"/>
    </body>
    <body name="ent38" mocap="true" pos="2.2915 0.0723 0.605" euler="0 0 0">
      <geom name="ent38_box" type="box" pos="0 0 0" size="0.085 0.005 0.005" rgba="0.9591 0.7919 0.0517 1"/>
      <geom name="ent38_ell" type="ellipsoid" pos="0 0 -50" size="0.085 0.005 0.005" rgba="0.9591 0.7919 0.0517 1"/>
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
    <text name="lacma.seed" data="14"/>
    <text name="lacma.size" data="6.25 4"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="ArmChair"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent01 spot=0"/>
    <text name="lacma.ent16" data="Book on=ent02 spot=2"/>
    <text name="lacma.ent17" data="CellPhone on=ent01 spot=3"/>
    <text name="lacma.ent18" data="Mug on=ent04 spot=1"/>
    <text name="lacma.ent19" data="AlarmClock on=ent04 spot=4"/>
    <text name="lacma.ent20" data="Pencil on=ent04 spot=3"/>
    <text name="lacma.ent21" data="CD on=ent01 spot=1"/>
    <text name="lacma.ent22" data="Bowl on=ent02 spot=3"/>
    <text name="lacma.ent23" data="AlarmClock on=ent03 spot=5"/>
    <text name="lacma.ent24" data="Box on=ent01 spot=4"/>
    <text name="lacma.ent25" data="Pillow on=ent00 spot=4"/>
    <text name="lacma.ent26" data="KeyChain on=ent03 spot=3"/>
    <text name="lacma.ent27" data="Book on=ent01 spot=5"/>
    <text name="lacma.ent28" data="Laptop on=ent00 spot=0"/>
    <text name="lacma.ent29" data="Bowl on=ent02 spot=4"/>
    <text name="lacma.ent30" data="KeyChain on=ent00 spot=3"/>
    <text name="lacma.ent31" data="Watch on=ent00 spot=1"/>
    <text name="lacma.ent32" data="CreditCard on=ent00 spot=2"/>
    <text name="lacma.ent33" data="Laptop on=ent00 spot=5"/>
    <text name="lacma.ent34" data="KeyChain on=ent13 spot=2"/>
    <text name="lacma.ent35" data="Pencil on=ent03 spot=1"/>
    <text name="lacma.ent36" data="Laptop on=ent01 spot=2"/>
    <text name="lacma.ent37" data="Pencil on=ent03 spot=0"/>
    <text name="lacma.ent38" data="Pencil on=ent03 spot=4"/>
  </custom>
  <keyframe>
    <key name="start" qpos="6 0.75 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
