<mujoco model="kitchen_019">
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
    <light name="sun" directional="true" pos="2.75 3 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.75 3 0" size="0 0 0.05" rgba="0.6926 0.6418 0.6656 1"/>
    <geom name="wall_s" type="box" pos="2.75 -0.05 1.3" size="2.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8882 0.7814 0.8048 1"/>
    <geom name="wall_n" type="box" pos="2.75 6.05 1.3" size="2.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8882 0.7814 0.8048 1"/>
    <geom name="wall_w" type="box" pos="-0.05 3 1.3" size="0.05 3 1.3" contype="0" conaffinity="1" rgba="0.8882 0.7814 0.8048 1"/>
    <geom name="wall_e" type="box" pos="5.55 3 1.3" size="0.05 3 1.3" contype="0" conaffinity="1" rgba="0.8882 0.7814 0.8048 1"/>
    <geom name="ceiling" type="box" pos="2.75 3 2.65" size="2.85 3.1 0.05" group="1" rgba="0.9326 0.8205 0.8451 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.9 5.6865 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="1.0045 0.3135 0.44" rgba="0.7694 0.8329 0.7024 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="1.0045 0.3135 0.02" rgba="0.6155 0.6663 0.5619 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="1.0045 0.3135 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.312 3.85 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.453 0.312 0.4" rgba="0.8432 0.8407 0.8246 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.252 0.46" size="0.453 0.06 0.46" rgba="0.6746 0.6726 0.6597 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.453 0.312 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.3185 0.85 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.411 0.3185 0.45" rgba="0.2661 0.234 0.1725 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.381 0.2885 0.01" rgba="0.2129 0.1872 0.138 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.411 0.3185 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.322 5 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.6375 0.322 0.44" rgba="0.8311 0.752 0.7058 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.6375 0.322 0.02" rgba="0.6648 0.6016 0.5647 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.6375 0.322 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.6 1.65 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.761 0.489 0.025" rgba="0.4882 0.3481 0.142 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.4566 0.2934 0.355" rgba="0.3906 0.2785 0.1136 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.761 0.489 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="5.349 1.4 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.151 0.151 0.26" rgba="0.3031 0.4218 0.3404 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1359 0.1359 0.015" rgba="0.2425 0.3375 0.2723 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.151 0.151 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="5.339 3.6 0" euler="0 0 1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.414 0.161 0.58" rgba="0.6992 0.5382 0.4569 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.414 0.161 0.02" rgba="0.5594 0.4306 0.3655 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.414 0.161 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.334 2.85 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.319 0.9" size="0.371 0.015 0.9" rgba="0.8413 0.9098 0.8408 1"/>
      <geom name="ent10_left" type="box" pos="-0.356 0 0.9" size="0.015 0.334 0.9" rgba="0.8413 0.9098 0.8408 1"/>
      <geom name="ent10_right" type="box" pos="0.356 0 0.9" size="0.015 0.334 0.9" rgba="0.8413 0.9098 0.8408 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.341 0.304 0.015" rgba="0.8413 0.9098 0.8408 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.341 0.304 0.015" rgba="0.8413 0.9098 0.8408 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.371 0.334 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.371 0.334 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="43.52" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.371 0.015 0.9" size="0.371 0.015 0.9" rgba="0.7151 0.7733 0.7147 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="3.2175 5.7805 0.92" euler="0 0 3.1416">
      <geom name="ent11_back" type="box" pos="0 -0.2045 0.16" size="0.302 0.015 0.16" rgba="0.193 0.1635 0.2145 1"/>
      <geom name="ent11_left" type="box" pos="-0.287 0 0.16" size="0.015 0.2195 0.16" rgba="0.193 0.1635 0.2145 1"/>
      <geom name="ent11_right" type="box" pos="0.287 0 0.16" size="0.015 0.2195 0.16" rgba="0.193 0.1635 0.2145 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.272 0.1895 0.015" rgba="0.193 0.1635 0.2145 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.272 0.1895 0.015" rgba="0.193 0.1635 0.2145 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.302 0.2195 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.302 0.2195 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="42.36" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.302 0.015 0.16" size="0.302 0.015 0.16" rgba="0.1641 0.139 0.1823 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="1.25 0.2285 0" euler="0 0 0">
      <geom name="ent12_back" type="box" pos="0 -0.2135 0.425" size="0.2745 0.015 0.425" rgba="0.6504 0.4508 0.3734 1"/>
      <geom name="ent12_left" type="box" pos="-0.2595 0 0.425" size="0.015 0.2285 0.425" rgba="0.6504 0.4508 0.3734 1"/>
      <geom name="ent12_right" type="box" pos="0.2595 0 0.425" size="0.015 0.2285 0.425" rgba="0.6504 0.4508 0.3734 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.2445 0.1985 0.015" rgba="0.6504 0.4508 0.3734 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.2445 0.1985 0.015" rgba="0.6504 0.4508 0.3734 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.2745 0.2285 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.2745 0.2285 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="41.96" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.2745 0.015 0.425" size="0.2745 0.015 0.425" rgba="0.5528 0.3832 0.3174 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="2.05 0.2275 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.2125 0.35" size="0.25 0.015 0.35" rgba="0.6082 0.3621 0.3735 1"/>
      <geom name="ent13_left" type="box" pos="-0.235 0 0.35" size="0.015 0.2275 0.35" rgba="0.6082 0.3621 0.3735 1"/>
      <geom name="ent13_right" type="box" pos="0.235 0 0.35" size="0.015 0.2275 0.35" rgba="0.6082 0.3621 0.3735 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.22 0.1975 0.015" rgba="0.6082 0.3621 0.3735 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.22 0.1975 0.015" rgba="0.6082 0.3621 0.3735 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.25 0.2275 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2425 0.35" size="0.25 0.015 0.35" rgba="0.517 0.3078 0.3175 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.19 0.1975 0.015" rgba="0.4258 0.2535 0.2615 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.498 4.152 0.952" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0405 0.1015 0.152" rgba="0.8274 0.6887 0.8678 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0405 0.1015 0.152" rgba="0.8274 0.6887 0.8678 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.161 5.425 0.961" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.041 0.041 0.041" rgba="0.8589 0.1359 0.0532 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.041 0.041 0.041" rgba="0.8589 0.1359 0.0532 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.483 4.575 0.9585" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.099 0.099 0.0385" rgba="0.3703 0.4583 0.8825 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.099 0.099 0.0385" rgba="0.3703 0.4583 0.8825 1"/>
    </body>
    <body name="ent18" mocap="true" pos="5.4195 3.6 1.256" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.051 0.051 0.056" rgba="0.9777 0.912 0.9084 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.051 0.051 0.056" rgba="0.9777 0.912 0.9084 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.1073 1.8945 0.769" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.1385 0.0185 0.009" rgba="0.6759 0.6508 0.766 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.1385 0.0185 0.009" rgba="0.6759 0.6508 0.766 1"/>
    </body>
    <body name="ent20" mocap="true" pos="5.2585 3.324 1.234" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0485 0.034 0.034" rgba="0.6519 0.3745 0.2949 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0485 0.034 0.034" rgba="0.6519 0.3745 0.2949 1"/>
    </body>
    <body name="ent21" mocap="true" pos="4.0674 5.6865 0.936" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.1335 0.1335 0.016" rgba="0.98 0.9428 0.8995 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.1335 0.1335 0.016" rgba="0.98 0.9428 0.8995 1"/>
    </body>
    <body name="ent22" mocap="true" pos="5.2585 3.876 1.233" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0275 0.0275 0.033" rgba="0.9792 0.9791 0.7913 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0275 0.0275 0.033" rgba="0.9792 0.9791 0.7913 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.6 1.4055 0.7885" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.143 0.038 0.0285" rgba="0.3795 0.2613 0.2346 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.143 0.038 0.0285" rgba="0.3795 0.2613 0.2346 1"/>
    </body>
    <body name="ent24" mocap="true" pos="4.7371 5.6865 0.9295" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0855 0.0145 0.0095" rgba="0.77 0.676 0.7115 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0855 0.0145 0.0095" rgba="0.77 0.676 0.7115 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.161 5 0.9575" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.097 0.097 0.0375" rgba="0.2758 0.5423 0.9016 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.097 0.097 0.0375" rgba="0.2758 0.5423 0.9016 1"/>
    </body>
    <body name="ent26" mocap="true" pos="5.4195 3.324 1.23" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.025 0.025 0.03" rgba="0.9531 0.9479 0.9056 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.025 0.025 0.03" rgba="0.9531 0.9479 0.9056 1"/>
    </body>
    <body name="ent27" mocap="true" pos="3.7326 5.6865 0.985" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.1355 0.065 0.065" rgba="0.9232 0.5935 0.3735 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.1355 0.065 0.065" rgba="0.9232 0.5935 0.3735 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.6 1.8945 0.7945" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0885 0.0885 0.0345" rgba="0.2466 0.5223 0.8283 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0885 0.0885 0.0345" rgba="0.2466 0.5223 0.8283 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0 0 -50" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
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
    <text name="lacma.room_type" data="kitchen"/>
    <text name="lacma.seed" data="19"/>
    <text name="lacma.size" data="5.5 6"/>
    <text name="lacma.ent00" data="CounterTop"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="StoveBurner"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="DiningTable"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="Shelf"/>
    <text name="lacma.ent10" data="Fridge"/>
    <text name="lacma.ent11" data="Microwave"/>
    <text name="lacma.ent12" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=1"/>
    <text name="lacma.ent16" data="Apple on=ent03 spot=4"/>
    <text name="lacma.ent17" data="Bowl on=ent03 spot=2"/>
    <text name="lacma.ent18" data="Mug on=ent06 spot=3"/>
    <text name="lacma.ent19" data="Knife on=ent04 spot=2"/>
    <text name="lacma.ent20" data="Potato on=ent06 spot=1"/>
    <text name="lacma.ent21" data="Plate on=ent00 spot=0"/>
    <text name="lacma.ent22" data="Egg on=ent06 spot=2"/>
    <text name="lacma.ent23" data="Ladle on=ent04 spot=3"/>
    <text name="lacma.ent24" data="Fork on=ent00 spot=4"/>
    <text name="lacma.ent25" data="Bowl on=ent03 spot=3"/>
    <text name="lacma.ent26" data="Egg on=ent06 spot=4"/>
    <text name="lacma.ent27" data="Bread on=ent00 spot=1"/>
    <text name="lacma.ent28" data="Bowl on=ent04 spot=0"/>
  </custom>
  <keyframe>
    <key name="start" qpos="4.25 4 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
