<mujoco model="bedroom_015">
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
    <light name="sun" directional="true" pos="2.25 2.875 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.25 2.875 0" size="0 0 0.05" rgba="0.5758 0.5166 0.406 1"/>
    <geom name="wall_s" type="box" pos="2.25 -0.05 1.3" size="2.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.8963 0.8482 0.8504 1"/>
    <geom name="wall_n" type="box" pos="2.25 5.8 1.3" size="2.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.8963 0.8482 0.8504 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.875 1.3" size="0.05 2.875 1.3" contype="0" conaffinity="1" rgba="0.8963 0.8482 0.8504 1"/>
    <geom name="wall_e" type="box" pos="4.55 2.875 1.3" size="0.05 2.875 1.3" contype="0" conaffinity="1" rgba="0.8963 0.8482 0.8504 1"/>
    <geom name="ceiling" type="box" pos="2.25 2.875 2.65" size="2.35 2.975 0.05" group="1" rgba="0.9411 0.8906 0.8929 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.516 2.75 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.787 0.934 0.3" rgba="0.8902 0.8251 0.9251 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.934 0.5" size="0.787 0.05 0.5" rgba="0.7122 0.6601 0.7401 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.787 0.984 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="2.55 0.28 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.5605 0.28 0.025" rgba="0.4897 0.4151 0.324 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.3363 0.168 0.35" rgba="0.3918 0.3321 0.2592 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.5605 0.28 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.8 5.5065 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.5355 0.2435 0.43" rgba="0.4588 0.2793 0.1074 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.5355 0.2435 0.02" rgba="0.3671 0.2234 0.086 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.5355 0.2435 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="4.2605 1.55 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2395 0.2395 0.025" rgba="0.5744 0.5163 0.2754 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1437 0.1437 0.275" rgba="0.4595 0.413 0.2203 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2395 0.2395 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.4 5.5525 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1975 0.1975 0.26" rgba="0.232 0.3734 0.2613 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1778 0.1778 0.015" rgba="0.1856 0.2987 0.2091 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1975 0.1975 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.369 2 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 0.1 0.225" size="0.369 0.269 0.225" rgba="0.5551 0.3497 0.3325 1"/>
      <geom name="ent05_v1" type="box" pos="0 -0.269 0.4" size="0.369 0.1 0.4" rgba="0.4441 0.2798 0.266 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.4" size="0.369 0.369 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.217 3.6 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.202 0.275" size="0.217 0.015 0.275" rgba="0.3811 0.3198 0.3769 1"/>
      <geom name="ent10_left" type="box" pos="-0.202 0 0.275" size="0.015 0.217 0.275" rgba="0.3811 0.3198 0.3769 1"/>
      <geom name="ent10_right" type="box" pos="0.202 0 0.275" size="0.015 0.217 0.275" rgba="0.3811 0.3198 0.3769 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.535" size="0.187 0.187 0.015" rgba="0.3811 0.3198 0.3769 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.187 0.187 0.015" rgba="0.3811 0.3198 0.3769 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.275" size="0.217 0.217 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.217 0.217 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.24" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.217 0.015 0.275" size="0.217 0.015 0.275" rgba="0.3239 0.2718 0.3203 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="0.9 0.2655 0" euler="0 0 0">
      <geom name="ent11_back" type="box" pos="0 -0.2505 0.425" size="0.3185 0.015 0.425" rgba="0.5732 0.5248 0.3643 1"/>
      <geom name="ent11_left" type="box" pos="-0.3035 0 0.425" size="0.015 0.2655 0.425" rgba="0.5732 0.5248 0.3643 1"/>
      <geom name="ent11_right" type="box" pos="0.3035 0 0.425" size="0.015 0.2655 0.425" rgba="0.5732 0.5248 0.3643 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.835" size="0.2885 0.2355 0.015" rgba="0.5732 0.5248 0.3643 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2885 0.2355 0.015" rgba="0.5732 0.5248 0.3643 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.425" size="0.3185 0.2655 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.3185 0.2655 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="42.62" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.3185 0.015 0.425" size="0.3185 0.015 0.425" rgba="0.4872 0.446 0.3097 1" mass="1"/>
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
    <body name="ent13" pos="0.2515 4.9 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2365 0.35" size="0.2765 0.015 0.35" rgba="0.4948 0.3505 0.3688 1"/>
      <geom name="ent13_left" type="box" pos="-0.2615 0 0.35" size="0.015 0.2515 0.35" rgba="0.4948 0.3505 0.3688 1"/>
      <geom name="ent13_right" type="box" pos="0.2615 0 0.35" size="0.015 0.2515 0.35" rgba="0.4948 0.3505 0.3688 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2465 0.2215 0.015" rgba="0.4948 0.3505 0.3688 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2465 0.2215 0.015" rgba="0.4948 0.3505 0.3688 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2765 0.2515 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2665 0.35" size="0.2765 0.015 0.35" rgba="0.4206 0.2979 0.3135 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2165 0.2215 0.015" rgba="0.3464 0.2453 0.2582 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="4.2605 1.6698 0.8405" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1175 0.1175 0.2405" rgba="0.9092 0.87 0.6313 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1175 0.1175 0.2405" rgba="0.9092 0.87 0.6313 1"/>
    </body>
    <body name="ent16" mocap="true" pos="4.0887 2.3565 0.619" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.104 0.0755 0.019" rgba="0.5732 0.1258 0.3224 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.104 0.0755 0.019" rgba="0.5732 0.1258 0.3224 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.443 5.6282 0.908" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0425 0.08 0.008" rgba="0.104 0.1172 0.0497 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0425 0.08 0.008" rgba="0.104 0.1172 0.0497 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.9 0.1478 0.085" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.05 0.05 0.055" rgba="0.8986 0.8994 0.7899 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.05 0.05 0.055" rgba="0.8986 0.8994 0.7899 1"/>
    </body>
    <body name="ent19" mocap="true" pos="4.4202 1.4302 0.6485" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.058 0.034 0.0485" rgba="0.791 0.2356 0.2557 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.058 0.034 0.0485" rgba="0.791 0.2356 0.2557 1"/>
    </body>
    <body name="ent20" mocap="true" pos="2.9237 0.14 0.755" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.0875 0.005 0.005" rgba="0.8745 0.79 0.1198 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.0875 0.005 0.005" rgba="0.8745 0.79 0.1198 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.2515 4.7918 0.095" euler="0 0 -1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0585 0.0585 0.005" rgba="0.8768 0.9283 0.9226 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0585 0.0585 0.005" rgba="0.8768 0.9283 0.9226 1"/>
    </body>
    <body name="ent22" mocap="true" pos="4.4202 1.6698 0.6055" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0695 0.0055 0.0055" rgba="0.0818 0.1416 0.6751 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0695 0.0055 0.0055" rgba="0.0818 0.1416 0.6751 1"/>
    </body>
    <body name="ent23" mocap="true" pos="4.2605 1.4302 0.61" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.036 0.0205 0.01" rgba="0.8108 0.7186 0.2685 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.036 0.0205 0.01" rgba="0.8108 0.7186 0.2685 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.8 5.6282 1.028" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.064 0.064 0.128" rgba="0.2399 0.6301 0.5252 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.064 0.064 0.128" rgba="0.2399 0.6301 0.5252 1"/>
    </body>
    <body name="ent25" mocap="true" pos="4.1008 1.4302 0.7295" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0645 0.0645 0.1295" rgba="0.3326 0.6449 0.5457 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0645 0.0645 0.1295" rgba="0.3326 0.6449 0.5457 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.2515 5.0082 0.101" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.038 0.0215 0.011" rgba="0.871 0.7365 0.3592 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.038 0.0215 0.011" rgba="0.871 0.7365 0.3592 1"/>
    </body>
    <body name="ent27" mocap="true" pos="4.0887 3.1435 0.6095" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.034 0.0195 0.0095" rgba="0.7853 0.7788 0.2487 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.034 0.0195 0.0095" rgba="0.7853 0.7788 0.2487 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.443 5.3848 0.9075" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0255 0.0255 0.0075" rgba="0.7091 0.5493 0.1504 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0255 0.0255 0.0075" rgba="0.7091 0.5493 0.1504 1"/>
    </body>
    <body name="ent29" mocap="true" pos="3.157 5.3848 1.0165" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.056 0.056 0.1165" rgba="0.7039 0.7302 0.5882 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.056 0.056 0.1165" rgba="0.7039 0.7302 0.5882 1"/>
    </body>
    <body name="ent30" mocap="true" pos="2.8433 3.1435 0.725" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.06 0.06 0.125" rgba="0.7331 0.7537 0.593 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.06 0.06 0.125" rgba="0.7331 0.7537 0.593 1"/>
    </body>
    <body name="ent31" mocap="true" pos="2.9237 0.42 0.756" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.0745 0.006 0.006" rgba="0.0455 0.1815 0.7002 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.0745 0.006 0.006" rgba="0.0455 0.1815 0.7002 1"/>
    </body>
    <body name="ent32" mocap="true" pos="2.1763 0.42 0.801" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.061 0.0355 0.051" rgba="0.7696 0.262 0.2068 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.061 0.0355 0.051" rgba="0.7696 0.262 0.2068 1"/>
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
    <text name="lacma.room_type" data="bedroom"/>
    <text name="lacma.seed" data="15"/>
    <text name="lacma.size" data="4.5 5.75"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="ArmChair"/>
    <text name="lacma.ent10" data="Safe"/>
    <text name="lacma.ent11" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent03 spot=3"/>
    <text name="lacma.ent16" data="Book on=ent00 spot=4"/>
    <text name="lacma.ent17" data="CellPhone on=ent02 spot=5"/>
    <text name="lacma.ent18" data="Mug on=ent11 spot=3"/>
    <text name="lacma.ent19" data="AlarmClock on=ent03 spot=4"/>
    <text name="lacma.ent20" data="Pencil on=ent01 spot=5"/>
    <text name="lacma.ent21" data="CD on=ent13 spot=3"/>
    <text name="lacma.ent22" data="Pen on=ent03 spot=5"/>
    <text name="lacma.ent23" data="KeyChain on=ent03 spot=2"/>
    <text name="lacma.ent24" data="Vase on=ent02 spot=3"/>
    <text name="lacma.ent25" data="Vase on=ent03 spot=0"/>
    <text name="lacma.ent26" data="KeyChain on=ent13 spot=2"/>
    <text name="lacma.ent27" data="KeyChain on=ent00 spot=5"/>
    <text name="lacma.ent28" data="Watch on=ent02 spot=2"/>
    <text name="lacma.ent29" data="Statue on=ent02 spot=1"/>
    <text name="lacma.ent30" data="Statue on=ent00 spot=1"/>
    <text name="lacma.ent31" data="Pen on=ent01 spot=2"/>
    <text name="lacma.ent32" data="AlarmClock on=ent01 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="3.75 5.5 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
