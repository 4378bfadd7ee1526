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
    <body name="ent00" pos="3.566 1.45 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.747 0.884 0.3" rgba="0.8459 0.8738 0.945 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.884 0.5" size="0.747 0.05 0.5" rgba="0.6767 0.6991 0.756 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.747 0.934 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.2845 2.9 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.5685 0.2845 0.025" rgba="0.4569 0.3756 0.3069 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.3411 0.1707 0.35" rgba="0.3655 0.3005 0.2455 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.5685 0.2845 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.8 0.228 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.501 0.228 0.43" rgba="0.3585 0.2096 0.1646 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.501 0.228 0.02" rgba="0.2868 0.1677 0.1317 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.501 0.228 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.8 4.7725 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2275 0.2275 0.025" rgba="0.6792 0.525 0.2607 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1365 0.1365 0.275" rgba="0.5433 0.42 0.2085 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2275 0.2275 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="4.334 3.15 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.427 0.166 0.58" rgba="0.7228 0.5828 0.4733 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.427 0.166 0.02" rgba="0.5782 0.4663 0.3787 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.427 0.166 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.85 0.172 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.172 0.172 0.26" rgba="0.2749 0.3082 0.3675 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1548 0.1548 0.015" rgba="0.2199 0.2465 0.294 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.172 0.172 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3.45 0.2665 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.2515 0.275" size="0.2665 0.015 0.275" rgba="0.3241 0.4235 0.3371 1"/>
      <geom name="ent10_left" type="box" pos="-0.2515 0 0.275" size="0.015 0.2665 0.275" rgba="0.3241 0.4235 0.3371 1"/>
      <geom name="ent10_right" type="box" pos="0.2515 0 0.275" size="0.015 0.2665 0.275" rgba="0.3241 0.4235 0.3371 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.535" size="0.2365 0.2365 0.015" rgba="0.3241 0.4235 0.3371 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2365 0.2365 0.015" rgba="0.3241 0.4235 0.3371 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.275" size="0.2665 0.2665 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2665 0.2665 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2665 0.015 0.275" size="0.2665 0.015 0.275" rgba="0.2754 0.36 0.2865 1"/>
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
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.3175 0.015 0.425" size="0.3175 0.015 0.425" rgba="0.5829 0.4575 0.3428 1"/>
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
    <body name="ent13" pos="1.45 4.7295 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.2555 0.35" size="0.2975 0.015 0.35" rgba="0.5277 0.3859 0.2438 1"/>
      <geom name="ent13_left" type="box" pos="-0.2825 0 0.35" size="0.015 0.2705 0.35" rgba="0.5277 0.3859 0.2438 1"/>
      <geom name="ent13_right" type="box" pos="0.2825 0 0.35" size="0.015 0.2705 0.35" rgba="0.5277 0.3859 0.2438 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2675 0.2405 0.015" rgba="0.5277 0.3859 0.2438 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2675 0.2405 0.015" rgba="0.5277 0.3859 0.2438 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2975 0.2705 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2855 0.35" size="0.2975 0.015 0.35" rgba="0.4485 0.3281 0.2073 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2375 0.2405 0.015" rgba="0.3694 0.2702 0.1707 1"/>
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
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.269 0.35" size="0.2795 0.015 0.35" rgba="0.5309 0.3978 0.2636 1"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.2195 0.224 0.015" rgba="0.4372 0.3276 0.2171 1"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="1.8 0.336 1.1025" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.099 0.099 0.2025" rgba="0.9192 0.7837 0.6412 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.099 0.099 0.2025" rgba="0.9192 0.7837 0.6412 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.8 4.88 0.621" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1165 0.0845 0.021" rgba="0.5784 0.2562 0.3069 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1165 0.0845 0.021" rgba="0.5784 0.2562 0.3069 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.9075 4.88 0.608" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.042 0.0785 0.008" rgba="0.0833 0.0677 0.1861 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.042 0.0785 0.008" rgba="0.0833 0.0677 0.1861 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.449 3.3485 0.801" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0465 0.0465 0.051" rgba="0.9587 0.876 0.8125 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0465 0.0465 0.051" rgba="0.9587 0.876 0.8125 1"/>
    </body>
    <body name="ent19" mocap="true" pos="4.38 3.457 1.2495" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0595 0.035 0.0495" rgba="0.8468 0.3089 0.2605 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0595 0.035 0.0495" rgba="0.8468 0.3089 0.2605 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.6925 4.88 0.605" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.0835 0.005 0.005" rgba="0.8841 0.8001 0.1553 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.0835 0.005 0.005" rgba="0.8841 0.8001 0.1553 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.3505 4.642 0.0955" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.064 0.064 0.0055" rgba="0.8378 0.8279 0.9344 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.064 0.064 0.0055" rgba="0.8378 0.8279 0.9344 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.12 3.3485 0.8725" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.1715 0.147 0.1225" rgba="0.6711 0.5278 0.36 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.1715 0.147 0.1225" rgba="0.6711 0.5278 0.36 1"/>
    </body>
    <body name="ent23" mocap="true" pos="4.288 2.843 1.3165" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.056 0.056 0.1165" rgba="0.7492 0.7621 0.6371 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.056 0.056 0.1165" rgba="0.7492 0.7621 0.6371 1"/>
    </body>
    <body name="ent24" mocap="true" pos="4.38 3.15 1.206" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.076 0.006 0.006" rgba="0.0773 0.2077 0.7508 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.076 0.006 0.006" rgba="0.0773 0.2077 0.7508 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.181 0.336 0.953" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0635 0.037 0.053" rgba="0.7328 0.2374 0.1452 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0635 0.037 0.053" rgba="0.7328 0.2374 0.1452 1"/>
    </body>
    <body name="ent26" mocap="true" pos="2.181 0.12 1.03" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.182 0.156 0.13" rgba="0.7102 0.6676 0.3998 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.182 0.156 0.13" rgba="0.7102 0.6676 0.3998 1"/>
    </body>
    <body name="ent27" mocap="true" pos="4.33 2.077 0.666" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.247 0.192 0.066" rgba="0.8981 0.8538 0.5289 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.247 0.192 0.066" rgba="0.8981 0.8538 0.5289 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.802 2.077 0.616" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.18 0.127 0.016" rgba="0.3865 0.2906 0.4062 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.18 0.127 0.016" rgba="0.3865 0.2906 0.4062 1"/>
    </body>
    <body name="ent29" mocap="true" pos="4.288 3.457 1.205" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.063 0.063 0.005" rgba="0.8612 0.8549 0.8461 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.063 0.063 0.005" rgba="0.8612 0.8549 0.8461 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.8 4.665 0.653" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0635 0.037 0.053" rgba="0.8695 0.2291 0.2114 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0635 0.037 0.053" rgba="0.8695 0.2291 0.2114 1"/>
    </body>
    <body name="ent31" mocap="true" pos="1.419 0.336 0.951" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.061 0.0355 0.051" rgba="0.7878 0.3442 0.2643 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.061 0.0355 0.051" rgba="0.7878 0.3442 0.2643 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.449 2.9 0.755" euler="0 0 -1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.087 0.005 0.005" rgba="0.98 0.762 0.1045 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.087 0.005 0.005" rgba="0.98 0.762 0.1045 1"/>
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
    <text name="lacma.seed" data="20"/>
    <text name="lacma.size" data="4.5 5"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent10" data="Safe"/>
    <text name="lacma.ent11" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent02 spot=0"/>
    <text name="lacma.ent16" data="Book on=ent03 spot=3"/>
    <text name="lacma.ent17" data="CellPhone on=ent03 spot=4"/>
    <text name="lacma.ent18" data="Mug on=ent01 spot=1"/>
    <text name="lacma.ent19" data="AlarmClock on=ent04 spot=5"/>
    <text name="lacma.ent20" data="Pencil on=ent03 spot=5"/>
    <text name="lacma.ent21" data="CD on=ent14 spot=2"/>
    <text name="lacma.ent22" data="Box on=ent01 spot=4"/>
    <text name="lacma.ent23" data="Statue on=ent04 spot=1"/>
    <text name="lacma.ent24" data="Pen on=ent04 spot=3"/>
    <text name="lacma.ent25" data="AlarmClock on=ent02 spot=2"/>
    <text name="lacma.ent26" data="Box on=ent02 spot=5"/>
    <text name="lacma.ent27" data="Pillow on=ent00 spot=5"/>
    <text name="lacma.ent28" data="Laptop on=ent00 spot=2"/>
    <text name="lacma.ent29" data="CD on=ent04 spot=2"/>
    <text name="lacma.ent30" data="AlarmClock on=ent03 spot=0"/>
    <text name="lacma.ent31" data="AlarmClock on=ent02 spot=1"/>
    <text name="lacma.ent32" data="Pencil on=ent01 spot=0"/>
  </custom>
  <keyframe>
    <key name="start" qpos="0.5 4 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
