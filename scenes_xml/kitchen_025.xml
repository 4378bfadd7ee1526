<mujoco model="kitchen_025">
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
    <light name="sun" directional="true" pos="2.75 2.625 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.75 2.625 0" size="0 0 0.05" rgba="0.7194 0.6651 0.5863 1"/>
    <geom name="wall_s" type="box" pos="2.75 -0.05 1.3" size="2.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8379 0.7976 0.8329 1"/>
    <geom name="wall_n" type="box" pos="2.75 5.3 1.3" size="2.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8379 0.7976 0.8329 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.625 1.3" size="0.05 2.625 1.3" contype="0" conaffinity="1" rgba="0.8379 0.7976 0.8329 1"/>
    <geom name="wall_e" type="box" pos="5.55 2.625 1.3" size="0.05 2.625 1.3" contype="0" conaffinity="1" rgba="0.8379 0.7976 0.8329 1"/>
    <geom name="ceiling" type="box" pos="2.75 2.625 2.65" size="2.85 2.725 0.05" group="1" rgba="0.8798 0.8375 0.8746 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.8 0.288 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="0.6725 0.288 0.44" rgba="0.8559 0.7454 0.7652 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="0.6725 0.288 0.02" rgba="0.6847 0.5963 0.6122 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="0.6725 0.288 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="5.1625 2.7 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.49 0.3375 0.4" rgba="0.8423 0.9028 0.967 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2775 0.46" size="0.49 0.06 0.46" rgba="0.6739 0.7223 0.7736 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.49 0.3375 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="5.1475 4.65 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.46" size="0.4545 0.3525 0.46" rgba="0.2065 0.1759 0.2784 1"/>
      <geom name="ent02_v1" type="box" pos="0 0.05 0.93" size="0.3181 0.2115 0.01" rgba="0.1652 0.1407 0.2227 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.4545 0.3525 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.286 3.8 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.642 0.286 0.44" rgba="0.8376 0.7332 0.6559 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.642 0.286 0.02" rgba="0.6701 0.5865 0.5248 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.642 0.286 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.2 3.6 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.6075 0.3905 0.025" rgba="0.5406 0.304 0.2405 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.3645 0.2343 0.355" rgba="0.4325 0.2432 0.1924 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.6075 0.3905 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="1.15 0.1595 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1595 0.1595 0.26" rgba="0.3426 0.3357 0.3306 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1436 0.1436 0.015" rgba="0.2741 0.2686 0.2645 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1595 0.1595 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="3.85 5.0625 0" euler="0 0 3.1416">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.4825 0.1875 0.58" rgba="0.5914 0.5537 0.47 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.4825 0.1875 0.02" rgba="0.4731 0.443 0.376 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.4825 0.1875 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.8 4.8775 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.3575 0.9" size="0.414 0.015 0.9" rgba="0.8625 0.8779 0.9288 1"/>
      <geom name="ent10_left" type="box" pos="-0.399 0 0.9" size="0.015 0.3725 0.9" rgba="0.8625 0.8779 0.9288 1"/>
      <geom name="ent10_right" type="box" pos="0.399 0 0.9" size="0.015 0.3725 0.9" rgba="0.8625 0.8779 0.9288 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.384 0.3425 0.015" rgba="0.8625 0.8779 0.9288 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.384 0.3425 0.015" rgba="0.8625 0.8779 0.9288 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.414 0.3725 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.414 0.3725 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.414 0.015 0.9" size="0.414 0.015 0.9" rgba="0.7332 0.7462 0.7895 1"/>
      </body>
    </body>
    <body name="ent11" pos="4.203 0.1815 0.92" euler="0 0 0">
      <geom name="ent11_back" type="box" pos="0 -0.1665 0.16" size="0.2495 0.015 0.16" rgba="0.1528 0.1123 0.1327 1"/>
      <geom name="ent11_left" type="box" pos="-0.2345 0 0.16" size="0.015 0.1815 0.16" rgba="0.1528 0.1123 0.1327 1"/>
      <geom name="ent11_right" type="box" pos="0.2345 0 0.16" size="0.015 0.1815 0.16" rgba="0.1528 0.1123 0.1327 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.2195 0.1515 0.015" rgba="0.1528 0.1123 0.1327 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2195 0.1515 0.015" rgba="0.1528 0.1123 0.1327 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.2495 0.1815 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2495 0.1815 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2495 0.015 0.16" size="0.2495 0.015 0.16" rgba="0.1299 0.0955 0.1128 1"/>
      </body>
    </body>
    <body name="ent12" pos="0.2265 2.05 0" euler="0 0 -1.5708">
      <geom name="ent12_back" type="box" pos="0 -0.2115 0.425" size="0.2715 0.015 0.425" rgba="0.6663 0.4342 0.4315 1"/>
      <geom name="ent12_left" type="box" pos="-0.2565 0 0.425" size="0.015 0.2265 0.425" rgba="0.6663 0.4342 0.4315 1"/>
      <geom name="ent12_right" type="box" pos="0.2565 0 0.425" size="0.015 0.2265 0.425" rgba="0.6663 0.4342 0.4315 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.2415 0.1965 0.015" rgba="0.6663 0.4342 0.4315 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.2415 0.1965 0.015" rgba="0.6663 0.4342 0.4315 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.2715 0.2265 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.2715 0.2265 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.2715 0.015 0.425" size="0.2715 0.015 0.425" rgba="0.5663 0.3691 0.3668 1"/>
      </body>
    </body>
    <body name="ent13" pos="5.2145 1.1 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2705 0.35" size="0.314 0.015 0.35" rgba="0.6294 0.4369 0.3736 1"/>
      <geom name="ent13_left" type="box" pos="-0.299 0 0.35" size="0.015 0.2855 0.35" rgba="0.6294 0.4369 0.3736 1"/>
      <geom name="ent13_right" type="box" pos="0.299 0 0.35" size="0.015 0.2855 0.35" rgba="0.6294 0.4369 0.3736 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.284 0.2555 0.015" rgba="0.6294 0.4369 0.3736 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.284 0.2555 0.015" rgba="0.6294 0.4369 0.3736 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.314 0.2855 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.3005 0.35" size="0.314 0.015 0.35" rgba="0.535 0.3714 0.3176 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.254 0.2555 0.015" rgba="0.4406 0.3059 0.2615 1"/>
      </body>
    </body>
    <body name="ent14" pos="2.2 0.239 0" euler="0 0 0">
      <geom name="ent14_back" type="box" pos="0 -0.224 0.35" size="0.263 0.015 0.35" rgba="0.6115 0.4641 0.2569 1"/>
      <geom name="ent14_left" type="box" pos="-0.248 0 0.35" size="0.015 0.239 0.35" rgba="0.6115 0.4641 0.2569 1"/>
      <geom name="ent14_right" type="box" pos="0.248 0 0.35" size="0.015 0.239 0.35" rgba="0.6115 0.4641 0.2569 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.233 0.209 0.015" rgba="0.6115 0.4641 0.2569 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.233 0.209 0.015" rgba="0.6115 0.4641 0.2569 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.263 0.239 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.254 0.35" size="0.263 0.015 0.35" rgba="0.5197 0.3944 0.2184 1"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.203 0.209 0.015" rgba="0.428 0.3248 0.1799 1"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="5.38 2.7 0.936" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0365 0.091 0.136" rgba="0.6783 0.7567 0.8056 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0365 0.091 0.136" rgba="0.6783 0.7567 0.8056 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.452 3.8 0.9575" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.0375 0.0375 0.0375" rgba="0.8618 0.178 0.1336 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.0375 0.0375 0.0375" rgba="0.8618 0.178 0.1336 1"/>
    </body>
    <body name="ent17" mocap="true" pos="3.4875 4.995 1.233" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.0845 0.0845 0.033" rgba="0.2698 0.5585 0.8963 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.0845 0.0845 0.033" rgba="0.2698 0.5585 0.8963 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.9295 3.6 0.8165" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0515 0.0515 0.0565" rgba="0.9154 0.9509 0.8043 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0515 0.0515 0.0565" rgba="0.9154 0.9509 0.8043 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.452 3.278 0.93" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.1515 0.02 0.01" rgba="0.7193 0.6888 0.7415 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.1515 0.02 0.01" rgba="0.7193 0.6888 0.7415 1"/>
    </body>
    <body name="ent20" mocap="true" pos="4.2125 5.13 1.234" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.049 0.034 0.034" rgba="0.6219 0.389 0.2728 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.049 0.034 0.034" rgba="0.6219 0.389 0.2728 1"/>
    </body>
    <body name="ent21" mocap="true" pos="4.2125 4.995 1.2165" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.1375 0.1375 0.0165" rgba="0.9295 0.8886 0.8704 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.1375 0.1375 0.0165" rgba="0.9295 0.8886 0.8704 1"/>
    </body>
    <body name="ent22" mocap="true" pos="1.9295 3.1125 0.7925" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.027 0.027 0.0325" rgba="0.98 0.9449 0.9272 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.027 0.027 0.0325" rgba="0.98 0.9449 0.9272 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.2475 0.456 0.929" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.137 0.0365 0.009" rgba="0.2116 0.155 0.1819 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.137 0.0365 0.009" rgba="0.2116 0.155 0.1819 1"/>
    </body>
    <body name="ent24" mocap="true" pos="3.2475 0.12 1.0625" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.038 0.038 0.1425" rgba="0.2741 0.4141 0.192 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.038 0.038 0.1425" rgba="0.2741 0.4141 0.192 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.117 0.328 0.1005" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.157 0.021 0.0105" rgba="0.7033 0.6243 0.8102 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.157 0.021 0.0105" rgba="0.7033 0.6243 0.8102 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.12 4.322 1.0205" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0915 0.073 0.1005" rgba="0.6132 0.629 0.6679 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0915 0.073 0.1005" rgba="0.6132 0.629 0.6679 1"/>
    </body>
    <body name="ent27" mocap="true" pos="3.85 4.995 1.256" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.051 0.051 0.056" rgba="0.8293 0.9638 0.8532 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.051 0.051 0.056" rgba="0.8293 0.9638 0.8532 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.4705 3.6 0.769" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.078 0.0185 0.009" rgba="0.7231 0.6762 0.8376 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.078 0.0185 0.009" rgba="0.7231 0.6762 0.8376 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.303 1.9285 0.062" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.0825 0.0825 0.032" rgba="0.3161 0.4407 0.8929 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.0825 0.0825 0.032" rgba="0.3161 0.4407 0.8929 1"/>
    </body>
    <body name="ent30" mocap="true" pos="2.4705 3.1125 0.769" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.138 0.037 0.009" rgba="0.1688 0.1984 0.2491 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.138 0.037 0.009" rgba="0.1688 0.1984 0.2491 1"/>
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
    <text name="lacma.seed" data="25"/>
    <text name="lacma.size" data="5.5 5.25"/>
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
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=3"/>
    <text name="lacma.ent16" data="Apple on=ent03 spot=0"/>
    <text name="lacma.ent17" data="Bowl on=ent06 spot=2"/>
    <text name="lacma.ent18" data="Mug on=ent04 spot=0"/>
    <text name="lacma.ent19" data="Knife on=ent03 spot=2"/>
    <text name="lacma.ent20" data="Potato on=ent06 spot=4"/>
    <text name="lacma.ent21" data="Plate on=ent06 spot=1"/>
    <text name="lacma.ent22" data="Egg on=ent04 spot=1"/>
    <text name="lacma.ent23" data="Spatula on=ent00 spot=1"/>
    <text name="lacma.ent24" data="WineBottle on=ent00 spot=4"/>
    <text name="lacma.ent25" data="Knife on=ent14 spot=1"/>
    <text name="lacma.ent26" data="Kettle on=ent03 spot=4"/>
    <text name="lacma.ent27" data="Mug on=ent06 spot=0"/>
    <text name="lacma.ent28" data="Spoon on=ent04 spot=3"/>
    <text name="lacma.ent29" data="Bowl on=ent12 spot=2"/>
    <text name="lacma.ent30" data="Spatula on=ent04 spot=4"/>
  </custom>
  <keyframe>
    <key name="start" qpos="3.5 1.75 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
