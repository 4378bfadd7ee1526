<mujoco model="kitchen_015">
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
    <light name="sun" directional="true" pos="3.375 2.75 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.375 2.75 0" size="0 0 0.05" rgba="0.7272 0.6994 0.623 1"/>
    <geom name="wall_s" type="box" pos="3.375 -0.05 1.3" size="3.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.8865 0.8971 0.8352 1"/>
    <geom name="wall_n" type="box" pos="3.375 5.55 1.3" size="3.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.8865 0.8971 0.8352 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.75 1.3" size="0.05 2.75 1.3" contype="0" conaffinity="1" rgba="0.8865 0.8971 0.8352 1"/>
    <geom name="wall_e" type="box" pos="6.8 2.75 1.3" size="0.05 2.75 1.3" contype="0" conaffinity="1" rgba="0.8865 0.8971 0.8352 1"/>
    <geom name="ceiling" type="box" pos="3.375 2.75 2.65" size="3.475 2.85 0.05" group="1" rgba="0.9308 0.942 0.877 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.3155 3.4 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="1.3035 0.3155 0.44" rgba="0.8349 0.6925 0.7201 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="1.3035 0.3155 0.02" rgba="0.6679 0.554 0.5761 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="1.3035 0.3155 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="1.05 0.339 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4925 0.339 0.4" rgba="0.8765 0.9069 0.9369 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.279 0.46" size="0.4925 0.06 0.46" rgba="0.7012 0.7255 0.7495 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4925 0.339 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="4.45 5.1795 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.4135 0.3205 0.45" rgba="0.2508 0.1525 0.217 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.3835 0.2905 0.01" rgba="0.2006 0.122 0.1736 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.4135 0.3205 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="6.3965 3.55 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.152 0.3535 0.44" rgba="0.7204 0.7462 0.7777 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.152 0.3535 0.02" rgba="0.5763 0.5969 0.6221 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.152 0.3535 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.6 2.7 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.719 0.4625 0.025" rgba="0.5793 0.3895 0.2619 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.4314 0.2775 0.355" rgba="0.4634 0.3116 0.2095 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.719 0.4625 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="4.65 0.168 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.168 0.168 0.26" rgba="0.2804 0.3293 0.3106 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1512 0.1512 0.015" rgba="0.2243 0.2634 0.2485 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.168 0.168 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3 5.1825 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.3025 0.9" size="0.353 0.015 0.9" rgba="0.8272 0.9111 0.8796 1"/>
      <geom name="ent10_left" type="box" pos="-0.338 0 0.9" size="0.015 0.3175 0.9" rgba="0.8272 0.9111 0.8796 1"/>
      <geom name="ent10_right" type="box" pos="0.338 0 0.9" size="0.015 0.3175 0.9" rgba="0.8272 0.9111 0.8796 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.323 0.2875 0.015" rgba="0.8272 0.9111 0.8796 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.323 0.2875 0.015" rgba="0.8272 0.9111 0.8796 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.353 0.3175 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.353 0.3175 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="43.2" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.353 0.015 0.9" size="0.353 0.015 0.9" rgba="0.7031 0.7744 0.7477 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="6.5595 4.4205 0.92" euler="0 0 1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.1755 0.16" size="0.2615 0.015 0.16" rgba="0.0732 0.1559 0.2209 1"/>
      <geom name="ent11_left" type="box" pos="-0.2465 0 0.16" size="0.015 0.1905 0.16" rgba="0.0732 0.1559 0.2209 1"/>
      <geom name="ent11_right" type="box" pos="0.2465 0 0.16" size="0.015 0.1905 0.16" rgba="0.0732 0.1559 0.2209 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.2315 0.1605 0.015" rgba="0.0732 0.1559 0.2209 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2315 0.1605 0.015" rgba="0.0732 0.1559 0.2209 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.2615 0.1905 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2615 0.1905 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.78" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2615 0.015 0.16" size="0.2615 0.015 0.16" rgba="0.0622 0.1325 0.1878 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="1.75 5.2825 0" euler="0 0 3.1416">
      <geom name="ent12_back" type="box" pos="0 -0.2025 0.425" size="0.261 0.015 0.425" rgba="0.577 0.5767 0.3726 1"/>
      <geom name="ent12_left" type="box" pos="-0.246 0 0.425" size="0.015 0.2175 0.425" rgba="0.577 0.5767 0.3726 1"/>
      <geom name="ent12_right" type="box" pos="0.246 0 0.425" size="0.015 0.2175 0.425" rgba="0.577 0.5767 0.3726 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.231 0.1875 0.015" rgba="0.577 0.5767 0.3726 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.231 0.1875 0.015" rgba="0.577 0.5767 0.3726 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.261 0.2175 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.261 0.2175 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="41.78" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.261 0.015 0.425" size="0.261 0.015 0.425" rgba="0.4904 0.4902 0.3167 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="3.7 0.2555 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.2405 0.35" size="0.281 0.015 0.35" rgba="0.502 0.3961 0.2466 1"/>
      <geom name="ent13_left" type="box" pos="-0.266 0 0.35" size="0.015 0.2555 0.35" rgba="0.502 0.3961 0.2466 1"/>
      <geom name="ent13_right" type="box" pos="0.266 0 0.35" size="0.015 0.2555 0.35" rgba="0.502 0.3961 0.2466 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.251 0.2255 0.015" rgba="0.502 0.3961 0.2466 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.251 0.2255 0.015" rgba="0.502 0.3961 0.2466 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.281 0.2555 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2705 0.35" size="0.281 0.015 0.35" rgba="0.4267 0.3367 0.2096 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.221 0.2255 0.015" rgba="0.3514 0.2773 0.1726 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="6.4895 1.15 0" euler="0 0 1.5708">
      <geom name="ent14_back" type="box" pos="0 -0.2455 0.35" size="0.2865 0.015 0.35" rgba="0.498 0.482 0.3286 1"/>
      <geom name="ent14_left" type="box" pos="-0.2715 0 0.35" size="0.015 0.2605 0.35" rgba="0.498 0.482 0.3286 1"/>
      <geom name="ent14_right" type="box" pos="0.2715 0 0.35" size="0.015 0.2605 0.35" rgba="0.498 0.482 0.3286 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.2565 0.2305 0.015" rgba="0.498 0.482 0.3286 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.2565 0.2305 0.015" rgba="0.498 0.482 0.3286 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.2865 0.2605 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.2755 0.35" size="0.2865 0.015 0.35" rgba="0.4233 0.4097 0.2793 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.2265 0.2305 0.015" rgba="0.3486 0.3374 0.23 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="1.05 0.5385 0.9455" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.039 0.097 0.1455" rgba="0.7954 0.7931 0.7345 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.039 0.097 0.1455" rgba="0.7954 0.7931 0.7345 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.3155 2.7482 0.9615" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.0415 0.0415 0.0415" rgba="0.837 0.0547 0.1147 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.0415 0.0415 0.0415" rgba="0.837 0.0547 0.1147 1"/>
    </body>
    <body name="ent17" mocap="true" pos="6.3965 2.59 0.954" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.0875 0.0875 0.034" rgba="0.3109 0.4436 0.9045 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.0875 0.0875 0.034" rgba="0.3109 0.4436 0.9045 1"/>
    </body>
    <body name="ent18" mocap="true" pos="6.3965 2.974 0.972" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0475 0.0475 0.052" rgba="0.8718 0.9106 0.8461 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0475 0.0475 0.052" rgba="0.8718 0.9106 0.8461 1"/>
    </body>
    <body name="ent19" mocap="true" pos="4.0793 2.4687 0.769" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.136 0.018 0.009" rgba="0.6454 0.7156 0.6825 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.136 0.018 0.009" rgba="0.6454 0.7156 0.6825 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.1207 2.4687 0.7915" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.045 0.0315 0.0315" rgba="0.5379 0.4882 0.3218 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.045 0.0315 0.0315" rgba="0.5379 0.4882 0.3218 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.6 2.4687 0.7735" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.1135 0.1135 0.0135" rgba="0.8722 0.9022 0.9159 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.1135 0.1135 0.0135" rgba="0.8722 0.9022 0.9159 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.7847 5.3262 0.881" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.026 0.026 0.031" rgba="0.8807 0.9268 0.8297 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.026 0.026 0.031" rgba="0.8807 0.9268 0.8297 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.3155 2.3138 0.94" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.0505 0.035 0.02" rgba="0.9034 0.921 0.1295 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.0505 0.035 0.02" rgba="0.9034 0.921 0.1295 1"/>
    </body>
    <body name="ent24" mocap="true" pos="4.0793 2.9313 0.7675" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0985 0.015 0.0075" rgba="0.7549 0.8165 0.8607 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0985 0.015 0.0075" rgba="0.7549 0.8165 0.8607 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.3155 4.0518 0.9295" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0835 0.014 0.0095" rgba="0.7074 0.78 0.7167 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0835 0.014 0.0095" rgba="0.7074 0.78 0.7167 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.2153 5.3262 0.8815" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0265 0.0265 0.0315" rgba="0.98 0.9036 0.8068 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0265 0.0265 0.0315" rgba="0.98 0.9036 0.8068 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.7847 5.0388 0.888" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.038 0.038 0.038" rgba="0.8224 0.1081 0.1521 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.038 0.038 0.038" rgba="0.8224 0.1081 0.1521 1"/>
    </body>
    <body name="ent28" mocap="true" pos="3.1207 2.9313 0.767" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0955 0.0145 0.007" rgba="0.7335 0.8344 0.8644 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0955 0.0145 0.007" rgba="0.7335 0.8344 0.8644 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.3155 3.6173 0.949" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.146 0.039 0.029" rgba="0.3664 0.3243 0.235 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.146 0.039 0.029" rgba="0.3664 0.3243 0.235 1"/>
    </body>
    <body name="ent30" mocap="true" pos="6.3965 3.358 0.969" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.0245 0.0245 0.049" rgba="0.98 0.9312 0.98 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.0245 0.0245 0.049" rgba="0.98 0.9312 0.98 1"/>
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
    <text name="lacma.room_type" data="kitchen"/>
    <text name="lacma.seed" data="15"/>
    <text name="lacma.size" data="6.75 5.5"/>
    <text name="lacma.ent00" data="CounterTop"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="StoveBurner"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="DiningTable"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent10" data="Fridge"/>
    <text name="lacma.ent11" data="Microwave"/>
    <text name="lacma.ent12" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=0"/>
    <text name="lacma.ent16" data="Apple on=ent00 spot=3"/>
    <text name="lacma.ent17" data="Bowl on=ent03 spot=4"/>
    <text name="lacma.ent18" data="Mug on=ent03 spot=2"/>
    <text name="lacma.ent19" data="Knife on=ent04 spot=5"/>
    <text name="lacma.ent20" data="Potato on=ent04 spot=4"/>
    <text name="lacma.ent21" data="Plate on=ent04 spot=3"/>
    <text name="lacma.ent22" data="Egg on=ent10 spot=5"/>
    <text name="lacma.ent23" data="DishSponge on=ent00 spot=5"/>
    <text name="lacma.ent24" data="ButterKnife on=ent04 spot=2"/>
    <text name="lacma.ent25" data="Fork on=ent00 spot=2"/>
    <text name="lacma.ent26" data="Egg on=ent10 spot=4"/>
    <text name="lacma.ent27" data="Apple on=ent10 spot=2"/>
    <text name="lacma.ent28" data="ButterKnife on=ent04 spot=1"/>
    <text name="lacma.ent29" data="Ladle on=ent00 spot=0"/>
    <text name="lacma.ent30" data="SaltShaker on=ent03 spot=0"/>
  </custom>
  <keyframe>
    <key name="start" qpos="4.25 4.25 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
