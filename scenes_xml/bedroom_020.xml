<mujoco model="bedroom_020">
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
    <light name="sun" directional="true" pos="2.25 2.5 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.25 2.5 0" size="0 0 0.05" rgba="0.5993 0.4735 0.3557 1"/>
    <geom name="wall_s" type="box" pos="2.25 -0.05 1.3" size="2.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.9048 0.8158 0.7737 1"/>
    <geom name="wall_n" type="box" pos="2.25 5.05 1.3" size="2.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.9048 0.8158 0.7737 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.5 1.3" size="0.05 2.5 1.3" contype="0" conaffinity="1" rgba="0.9048 0.8158 0.7737 1"/>
    <geom name="wall_e" type="box" pos="4.55 2.5 1.3" size="0.05 2.5 1.3" contype="0" conaffinity="1" rgba="0.9048 0.8158 0.7737 1"/>
    <geom name="ceiling" type="box" pos="2.25 2.5 2.65" size="2.35 2.6 0.05" group="1" rgba="0.95 0.8566 0.8123 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.934 2.4 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.747 0.884 0.3" rgba="0.8738 0.845 0.8833 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.884 0.5" size="0.747 0.05 0.5" rgba="0.6991 0.676 0.7066 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.747 0.934 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="4.1645 0.95 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.6715 0.3355 0.025" rgba="0.5316 0.3599 0.1985 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.4029 0.2013 0.35" rgba="0.4253 0.2879 0.1588 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.6715 0.3355 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.9 0.217 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.4775 0.217 0.43" rgba="0.3716 0.2598 0.179 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.4775 0.217 0.02" rgba="0.2973 0.2078 0.1432 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.4775 0.217 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="4.278 4.6 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.222 0.222 0.025" rgba="0.5607 0.3963 0.2729 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1332 0.1332 0.275" rgba="0.4485 0.317 0.2183 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.222 0.222 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="4.321 2.3 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.4605 0.179 0.58" rgba="0.6137 0.5765 0.4928 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.4605 0.179 0.02" rgba="0.491 0.4612 0.3942 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.4605 0.179 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="2.85 0.186 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.186 0.186 0.26" rgba="0.351 0.3831 0.2927 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1674 0.1674 0.015" rgba="0.2808 0.3064 0.2342 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.186 0.186 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.55 4.5235 0" euler="0 0 3.1416">
      <geom name="ent06_v0" type="box" pos="0 0.1 0.225" size="0.4765 0.3765 0.225" rgba="0.6192 0.2337 0.3412 1"/>
      <geom name="ent06_v1" type="box" pos="0 -0.3765 0.4" size="0.4765 0.1 0.4" rgba="0.4954 0.187 0.2729 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.4" size="0.4765 0.4765 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3.45 0.2665 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.2515 0.275" size="0.2665 0.015 0.275" rgba="0.3241 0.4235 0.3371 1"/>
      <geom name="ent10_left" type="box" pos="-0.2515 0 0.275" size="0.015 0.2665 0.275" rgba="0.3241 0.4235 0.3371 1"/>
      <geom name="ent10_right" type="box" pos="0.2515 0 0.275" size="0.015 0.2665 0.275" rgba="0.3241 0.4235 0.3371 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.535" size="0.2365 0.2365 0.015" rgba="0.3241 0.4235 0.3371 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2365 0.2365 0.015" rgba="0.3241 0.4235 0.3371 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.275" size="0.2665 0.2665 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2665 0.2665 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.85" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2665 0.015 0.275" size="0.2665 0.015 0.275" rgba="0.2754 0.36 0.2865 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="0.2645 0.5 0" euler="0 0 -1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.2495 0.425" size="0.3175 0.015 0.425" rgba="0.6857 0.5383 0.4033 1"/>
      <geom name="ent11_left" type="box" pos="-0.3025 0 0.425" size="0.015 0.2645 0.425" rgba="0.6857 0.5383 0.4033 1"/>
      <geom name="ent11_right" type="box" pos="0.3025 0 0.425" size="0.015 0.2645 0.425" rgba="0.6857 0.5383 0.4033 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.835" size="0.2875 0.2345 0.015" rgba="0.6857 0.5383 0.4033 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2875 0.2345 0.015" rgba="0.6857 0.5383 0.4033 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.425" size="0.3175 0.2645 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.3175 0.2645 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="42.6" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.3175 0.015 0.425" size="0.3175 0.015 0.425" rgba="0.5829 0.4575 0.3428 1" mass="1"/>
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
    <body name="ent13" pos="1.45 4.7295 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.2555 0.35" size="0.2975 0.015 0.35" rgba="0.5277 0.3859 0.2438 1"/>
      <geom name="ent13_left" type="box" pos="-0.2825 0 0.35" size="0.015 0.2705 0.35" rgba="0.5277 0.3859 0.2438 1"/>
      <geom name="ent13_right" type="box" pos="0.2825 0 0.35" size="0.015 0.2705 0.35" rgba="0.5277 0.3859 0.2438 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2675 0.2405 0.015" rgba="0.5277 0.3859 0.2438 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2675 0.2405 0.015" rgba="0.5277 0.3859 0.2438 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2975 0.2705 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2855 0.35" size="0.2975 0.015 0.35" rgba="0.4485 0.3281 0.2073 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2375 0.2405 0.015" rgba="0.3694 0.2702 0.1707 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="2.45 4.746 0" euler="0 0 3.1416">
      <geom name="ent14_back" type="box" pos="0 -0.239 0.35" size="0.2795 0.015 0.35" rgba="0.6246 0.468 0.3101 1"/>
      <geom name="ent14_left" type="box" pos="-0.2645 0 0.35" size="0.015 0.254 0.35" rgba="0.6246 0.468 0.3101 1"/>
      <geom name="ent14_right" type="box" pos="0.2645 0 0.35" size="0.015 0.254 0.35" rgba="0.6246 0.468 0.3101 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.2495 0.224 0.015" rgba="0.6246 0.468 0.3101 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.2495 0.224 0.015" rgba="0.6246 0.468 0.3101 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.2795 0.254 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.269 0.35" size="0.2795 0.015 0.35" rgba="0.5309 0.3978 0.2636 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.2195 0.224 0.015" rgba="0.4372 0.3276 0.2171 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="4.278 4.489 0.8085" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.102 0.102 0.2085" rgba="0.975 0.9087 0.576 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.102 0.102 0.2085" rgba="0.975 0.9087 0.576 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.9967 0.95 0.769" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.105 0.0765 0.019" rgba="0.6468 0.2089 0.3105 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.105 0.0765 0.019" rgba="0.6468 0.2089 0.3105 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.5817 0.3255 0.9075" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0395 0.074 0.0075" rgba="0.0844 0.0341 0.1201 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0395 0.074 0.0075" rgba="0.0844 0.0341 0.1201 1"/>
    </body>
    <body name="ent18" mocap="true" pos="4.4105 2.3 1.259" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0535 0.0535 0.059" rgba="0.8878 0.8779 0.8844 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0535 0.0535 0.059" rgba="0.8878 0.8779 0.8844 1"/>
    </body>
    <body name="ent19" mocap="true" pos="4.2315 1.993 1.249" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.059 0.0345 0.049" rgba="0.8586 0.2211 0.1278 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.059 0.0345 0.049" rgba="0.8586 0.2211 0.1278 1"/>
    </body>
    <body name="ent20" mocap="true" pos="4.3323 0.95 0.7545" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.0805 0.0045 0.0045" rgba="0.9492 0.8621 0.1371 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.0805 0.0045 0.0045" rgba="0.9492 0.8621 0.1371 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.3402 4.5967 0.095" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.061 0.061 0.005" rgba="0.824 0.8273 0.9077 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.061 0.061 0.005" rgba="0.824 0.8273 0.9077 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.9967 1.3977 0.883" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.064 0.064 0.133" rgba="0.6828 0.6374 0.5452 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.064 0.064 0.133" rgba="0.6828 0.6374 0.5452 1"/>
    </body>
    <body name="ent23" mocap="true" pos="4.3323 1.3977 0.88" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.182 0.156 0.13" rgba="0.8121 0.5602 0.4676 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.182 0.156 0.13" rgba="0.8121 0.5602 0.4676 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.3947 2.0265 0.66" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.225 0.175 0.06" rgba="0.8981 0.8538 0.5289 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.225 0.175 0.06" rgba="0.8981 0.8538 0.5289 1"/>
    </body>
    <body name="ent25" mocap="true" pos="4.4105 2.607 1.2055" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.045 0.029 0.0055" rgba="0.2695 0.5365 0.7406 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.045 0.029 0.0055" rgba="0.2695 0.5365 0.7406 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.3947 2.7735 0.6155" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.1755 0.124 0.0155" rgba="0.3612 0.3549 0.3261 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.1755 0.124 0.0155" rgba="0.3612 0.3549 0.3261 1"/>
    </body>
    <body name="ent27" mocap="true" pos="4.2315 2.3 1.253" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.106 0.0635 0.053" rgba="0.5924 0.8195 0.7791 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.106 0.0635 0.053" rgba="0.5924 0.8195 0.7791 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.984 2.7735 0.615" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.1725 0.1215 0.015" rgba="0.3378 0.3942 0.4443 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.1725 0.1215 0.015" rgba="0.3378 0.3942 0.4443 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.984 2.0265 0.6155" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.1735 0.1225 0.0155" rgba="0.2833 0.383 0.342 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.1735 0.1225 0.0155" rgba="0.2833 0.383 0.342 1"/>
    </body>
    <body name="ent30" mocap="true" pos="4.2315 2.607 1.3255" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0605 0.0605 0.1255" rgba="0.6975 0.6277 0.6001 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0605 0.0605 0.1255" rgba="0.6975 0.6277 0.6001 1"/>
    </body>
    <body name="ent31" mocap="true" pos="4.426 4.711 0.743" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.0715 0.0715 0.143" rgba="0.3195 0.6622 0.6051 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.0715 0.0715 0.143" rgba="0.3195 0.6622 0.6051 1"/>
    </body>
    <body name="ent32" mocap="true" pos="1.5733 2.7735 0.657" euler="0 0 -1.5708">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.214 0.1665 0.057" rgba="0.9454 0.8606 0.6493 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.214 0.1665 0.057" rgba="0.9454 0.8606 0.6493 1"/>
    </body>
    <body name="ent33" mocap="true" pos="2.5598 4.746 0.095" euler="0 0 3.1416">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.0625 0.0625 0.005" rgba="0.8533 0.8535 0.9439 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.0625 0.0625 0.005" rgba="0.8533 0.8535 0.9439 1"/>
    </body>
    <body name="ent34" mocap="true" pos="4.278 4.711 0.6105" euler="0 0 1.5708">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.0375 0.0215 0.0105" rgba="0.8992 0.7069 0.3009 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.0375 0.0215 0.0105" rgba="0.8992 0.7069 0.3009 1"/>
    </body>
    <body name="ent35" mocap="true" pos="3.9967 0.5023 0.7555" euler="0 0 1.5708">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.069 0.0055 0.0055" rgba="0.0245 0.2631 0.7783 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.069 0.0055 0.0055" rgba="0.0245 0.2631 0.7783 1"/>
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
    <text name="lacma.seed" data="20"/>
    <text name="lacma.size" data="4.5 5"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="ArmChair"/>
    <text name="lacma.ent10" data="Safe"/>
    <text name="lacma.ent11" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent03 spot=2"/>
    <text name="lacma.ent16" data="Book on=ent01 spot=0"/>
    <text name="lacma.ent17" data="CellPhone on=ent02 spot=1"/>
    <text name="lacma.ent18" data="Mug on=ent04 spot=3"/>
    <text name="lacma.ent19" data="AlarmClock on=ent04 spot=1"/>
    <text name="lacma.ent20" data="Pencil on=ent01 spot=3"/>
    <text name="lacma.ent21" data="CD on=ent14 spot=1"/>
    <text name="lacma.ent22" data="Statue on=ent01 spot=2"/>
    <text name="lacma.ent23" data="Box on=ent01 spot=5"/>
    <text name="lacma.ent24" data="Pillow on=ent00 spot=5"/>
    <text name="lacma.ent25" data="CreditCard on=ent04 spot=5"/>
    <text name="lacma.ent26" data="Laptop on=ent00 spot=4"/>
    <text name="lacma.ent27" data="TissueBox on=ent04 spot=0"/>
    <text name="lacma.ent28" data="Laptop on=ent00 spot=2"/>
    <text name="lacma.ent29" data="Laptop on=ent00 spot=3"/>
    <text name="lacma.ent30" data="Statue on=ent04 spot=2"/>
    <text name="lacma.ent31" data="Vase on=ent03 spot=5"/>
    <text name="lacma.ent32" data="Pillow on=ent00 spot=0"/>
    <text name="lacma.ent33" data="CD on=ent14 spot=2"/>
    <text name="lacma.ent34" data="KeyChain on=ent03 spot=3"/>
    <text name="lacma.ent35" data="Pen on=ent01 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="3.25 3.75 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
