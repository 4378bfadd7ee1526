<mujoco model="bathroom_026">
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
    <light name="sun" directional="true" pos="1.625 1.625 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.625 1.625 0" size="0 0 0.05" rgba="0.8397 0.827 0.8029 1"/>
    <geom name="wall_s" type="box" pos="1.625 -0.05 1.3" size="1.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.9112 0.8044 0.7828 1"/>
    <geom name="wall_n" type="box" pos="1.625 3.3 1.3" size="1.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.9112 0.8044 0.7828 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.625 1.3" size="0.05 1.625 1.3" contype="0" conaffinity="1" rgba="0.9112 0.8044 0.7828 1"/>
    <geom name="wall_e" type="box" pos="3.3 1.625 1.3" size="0.05 1.625 1.3" contype="0" conaffinity="1" rgba="0.9112 0.8044 0.7828 1"/>
    <geom name="ceiling" type="box" pos="1.625 1.625 2.65" size="1.725 1.725 0.05" group="1" rgba="0.9567 0.8447 0.8219 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.65 2.8995 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.135 0.2505 0.21" rgba="0.9718 0.9121 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.2505 0.375" size="0.225 0.1 0.375" rgba="0.7775 0.7297 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.225 0.3505 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.65 0.291 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4225 0.291 0.4" rgba="0.8675 0.8049 0.8415 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.231 0.46" size="0.4225 0.06 0.46" rgba="0.694 0.644 0.6732 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4225 0.291 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.35 0.3995 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.7985 0.3995 0.075" rgba="0.881 0.8654 0.9632 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.3495 0.275" size="0.7985 0.05 0.275" rgba="0.7048 0.6923 0.7705 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.7985 0.3995 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.3485 1.45 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.6855 0.3485 0.44" rgba="0.7599 0.7905 0.7445 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.6855 0.3485 0.02" rgba="0.6079 0.6324 0.5956 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.6855 0.3485 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.087 2.2 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.163 0.163 0.26" rgba="0.3747 0.3333 0.3025 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1467 0.1467 0.015" rgba="0.2998 0.2666 0.242 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.163 0.163 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="3.197 1.8 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 -0.033 0.85" size="0.177 0.02 0.25" rgba="0.7093 0.7601 0.7411 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.177 0.053 0.02" rgba="0.5674 0.6081 0.5929 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.177 0.053 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="1.35 3.082 0" euler="0 0 3.1416">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.4315 0.168 0.58" rgba="0.7247 0.6245 0.45 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.4315 0.168 0.02" rgba="0.5798 0.4996 0.36 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.4315 0.168 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.55 3.009 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.226 0.425" size="0.2895 0.015 0.425" rgba="0.5502 0.5489 0.3463 1"/>
      <geom name="ent10_left" type="box" pos="-0.2745 0 0.425" size="0.015 0.241 0.425" rgba="0.5502 0.5489 0.3463 1"/>
      <geom name="ent10_right" type="box" pos="0.2745 0 0.425" size="0.015 0.241 0.425" rgba="0.5502 0.5489 0.3463 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2595 0.211 0.015" rgba="0.5502 0.5489 0.3463 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2595 0.211 0.015" rgba="0.5502 0.5489 0.3463 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.2895 0.241 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2895 0.241 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2895 0.015 0.425" size="0.2895 0.015 0.425" rgba="0.4677 0.4666 0.2944 1"/>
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
    <body name="ent13" pos="2.9785 1.2 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2565 0.35" size="0.2985 0.015 0.35" rgba="0.6033 0.4599 0.2205 1"/>
      <geom name="ent13_left" type="box" pos="-0.2835 0 0.35" size="0.015 0.2715 0.35" rgba="0.6033 0.4599 0.2205 1"/>
      <geom name="ent13_right" type="box" pos="0.2835 0 0.35" size="0.015 0.2715 0.35" rgba="0.6033 0.4599 0.2205 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2685 0.2415 0.015" rgba="0.6033 0.4599 0.2205 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2685 0.2415 0.015" rgba="0.6033 0.4599 0.2205 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2985 0.2715 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2865 0.35" size="0.2985 0.015 0.35" rgba="0.5128 0.3909 0.1874 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2385 0.2415 0.015" rgba="0.4223 0.3219 0.1543 1"/>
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
    <body name="ent15" mocap="true" pos="0.3475 0.462 0.9485" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0395 0.099 0.1485" rgba="0.7064 0.7425 0.7889 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0395 0.099 0.1485" rgba="0.7064 0.7425 0.7889 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.735 3.1 0.4355" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.046 0.0305 0.0155" rgba="0.98 0.7476 0.7466 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.046 0.0305 0.0155" rgba="0.98 0.7476 0.7466 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.12 1.45 0.93" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.1225 0.1225 0.01" rgba="0.4813 0.3016 0.6099 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.1225 0.1225 0.01" rgba="0.4813 0.3016 0.6099 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.35 3.034 1.256" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.056 0.056 0.056" rgba="0.9712 0.908 0.8923 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.056 0.056 0.056" rgba="0.9712 0.908 0.8923 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.65 3.1 0.5355" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.037 0.037 0.1155" rgba="0.2569 0.5431 0.9358 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.1155" rgba="0.2569 0.5431 0.9358 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.194 1.8 1.2825" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.1595 0.0265 0.2125" rgba="0.2703 0.5619 0.8238 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.1595 0.0265 0.2125" rgba="0.2703 0.5619 0.8238 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.9525 0.462 0.821" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.053 0.037 0.021" rgba="0.9498 0.7991 0.1489 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.053 0.037 0.021" rgba="0.9498 0.7991 0.1489 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.2 1.927 1.2585" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.1415 0.0235 0.1885" rgba="0.2356 0.5771 0.8156 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.1415 0.0235 0.1885" rgba="0.2356 0.5771 0.8156 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.577 0.8845 0.976" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.056 0.056 0.056" rgba="0.98 0.98 0.9777 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.056 0.056 0.056" rgba="0.98 0.98 0.9777 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.577 2.0155 1.0745" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0615 0.0615 0.1545" rgba="0.2766 0.5243 0.2659 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0615 0.0615 0.1545" rgba="0.2766 0.5243 0.2659 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.65 0.462 0.815" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0455 0.03 0.015" rgba="0.9197 0.7025 0.8545 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0455 0.03 0.015" rgba="0.9197 0.7025 0.8545 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.12 0.8845 0.996" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.038 0.038 0.076" rgba="0.9643 0.8842 0.7398 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.038 0.038 0.076" rgba="0.9643 0.8842 0.7398 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.735 2.699 0.4695" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0495 0.0495 0.0495" rgba="0.956 0.98 0.9196 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0495 0.0495 0.0495" rgba="0.956 0.98 0.9196 1"/>
    </body>
    <body name="ent28" mocap="true" pos="1.0385 3.13 1.2845" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.033 0.033 0.0845" rgba="0.4634 0.6548 0.3487 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.033 0.033 0.0845" rgba="0.4634 0.6548 0.3487 1"/>
    </body>
    <body name="ent29" mocap="true" pos="1.0385 3.034 1.316" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.037 0.037 0.116" rgba="0.218 0.4623 0.8468 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.116" rgba="0.218 0.4623 0.8468 1"/>
    </body>
    <body name="ent30" mocap="true" pos="2.565 2.699 0.575" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.062 0.062 0.155" rgba="0.2723 0.6723 0.359 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.062 0.062 0.155" rgba="0.2723 0.6723 0.359 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.9525 0.12 0.816" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.0485 0.0325 0.016" rgba="0.98 0.7764 0.7673 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.0485 0.0325 0.016" rgba="0.98 0.7764 0.7673 1"/>
    </body>
    <body name="ent32" mocap="true" pos="2.65 2.699 0.5415" euler="0 0 3.1416">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.039 0.039 0.1215" rgba="0.2661 0.5469 0.9377 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.039 0.039 0.1215" rgba="0.2661 0.5469 0.9377 1"/>
    </body>
    <body name="ent33" mocap="true" pos="0.12 2.0155 0.9295" euler="0 0 -1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.1195 0.1195 0.0095" rgba="0.5891 0.3786 0.6302 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.1195 0.1195 0.0095" rgba="0.5891 0.3786 0.6302 1"/>
    </body>
    <body name="ent34" mocap="true" pos="3.2 1.8 1.286" euler="0 0 1.5708">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.162 0.027 0.216" rgba="0.2809 0.664 0.9048 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.162 0.027 0.216" rgba="0.2809 0.664 0.9048 1"/>
    </body>
    <body name="ent35" mocap="true" pos="3.0285 0.12 0.225" euler="0 0 0">
      <geom name="ent35_box" type="box" pos="0 0 -50" size="0.0375 0.0375 0.075" rgba="0.98 0.8305 0.7722 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 0" size="0.0375 0.0375 0.075" rgba="0.98 0.8305 0.7722 1"/>
    </body>
    <body name="ent36" mocap="true" pos="3.2 1.673 1.2755" euler="0 0 1.5708">
      <geom name="ent36_box" type="box" pos="0 0 0" size="0.154 0.0255 0.2055" rgba="0.2451 0.5305 0.8068 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 -50" size="0.154 0.0255 0.2055" rgba="0.2451 0.5305 0.8068 1"/>
    </body>
    <body name="ent37" mocap="true" pos="2.565 3.1 0.511" euler="0 0 3.1416">
      <geom name="ent37_box" type="box" pos="0 0 -50" size="0.0355 0.0355 0.091" rgba="0.4394 0.6963 0.4266 1"/>
      <geom name="ent37_ell" type="ellipsoid" pos="0 0 0" size="0.0355 0.0355 0.091" rgba="0.4394 0.6963 0.4266 1"/>
    </body>
    <body name="ent38" mocap="true" pos="1.6615 3.034 1.2555" euler="0 0 3.1416">
      <geom name="ent38_box" type="box" pos="0 0 -50" size="0.0555 0.0555 0.0555" rgba="0.912 0.9216 0.9327 1"/>
      <geom name="ent38_ell" type="ellipsoid" pos="0 0 0" size="0.0555 0.0555 0.0555" rgba="0.912 0.9216 0.9327 1"/>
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
    <text name="lacma.room_type" data="bathroom"/>
    <text name="lacma.seed" data="26"/>
    <text name="lacma.size" data="3.25 3.25"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent06" data="Shelf"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=1"/>
    <text name="lacma.ent16" data="SoapBar on=ent00 spot=4"/>
    <text name="lacma.ent17" data="Cloth on=ent03 spot=3"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent06 spot=0"/>
    <text name="lacma.ent19" data="SprayBottle on=ent00 spot=3"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=0"/>
    <text name="lacma.ent21" data="DishSponge on=ent01 spot=2"/>
    <text name="lacma.ent22" data="HandTowel on=ent05 spot=5"/>
    <text name="lacma.ent23" data="ToiletPaper on=ent03 spot=2"/>
    <text name="lacma.ent24" data="ScrubBrush on=ent03 spot=1"/>
    <text name="lacma.ent25" data="SoapBar on=ent01 spot=0"/>
    <text name="lacma.ent26" data="Candle on=ent03 spot=5"/>
    <text name="lacma.ent27" data="ToiletPaper on=ent00 spot=1"/>
    <text name="lacma.ent28" data="SoapBottle on=ent06 spot=5"/>
    <text name="lacma.ent29" data="SprayBottle on=ent06 spot=2"/>
    <text name="lacma.ent30" data="ScrubBrush on=ent00 spot=2"/>
    <text name="lacma.ent31" data="SoapBar on=ent01 spot=5"/>
    <text name="lacma.ent32" data="SprayBottle on=ent00 spot=0"/>
    <text name="lacma.ent33" data="Cloth on=ent03 spot=4"/>
    <text name="lacma.ent34" data="HandTowel on=ent05 spot=3"/>
    <text name="lacma.ent35" data="Candle on=ent02 spot=5"/>
    <text name="lacma.ent36" data="HandTowel on=ent05 spot=4"/>
    <text name="lacma.ent37" data="SoapBottle on=ent00 spot=5"/>
    <text name="lacma.ent38" data="ToiletPaper on=ent06 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.75 2 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
