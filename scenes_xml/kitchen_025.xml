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
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.4545 0.3525 0.45" rgba="0.2065 0.1759 0.2784 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.4245 0.3225 0.01" rgba="0.1652 0.1407 0.2227 1"/>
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
    <body name="ent10" pos="2.1 0.3725 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.3575 0.9" size="0.414 0.015 0.9" rgba="0.9088 0.8507 0.8816 1"/>
      <geom name="ent10_left" type="box" pos="-0.399 0 0.9" size="0.015 0.3725 0.9" rgba="0.9088 0.8507 0.8816 1"/>
      <geom name="ent10_right" type="box" pos="0.399 0 0.9" size="0.015 0.3725 0.9" rgba="0.9088 0.8507 0.8816 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.384 0.3425 0.015" rgba="0.9088 0.8507 0.8816 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.384 0.3425 0.015" rgba="0.9088 0.8507 0.8816 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.414 0.3725 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.414 0.3725 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="44.34" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.414 0.015 0.9" size="0.414 0.015 0.9" rgba="0.7725 0.7231 0.7494 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="0.201 3.4545 0.92" euler="0 0 -1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.186 0.16" size="0.2765 0.015 0.16" rgba="0.1123 0.1127 0.1193 1"/>
      <geom name="ent11_left" type="box" pos="-0.2615 0 0.16" size="0.015 0.201 0.16" rgba="0.1123 0.1127 0.1193 1"/>
      <geom name="ent11_right" type="box" pos="0.2615 0 0.16" size="0.015 0.201 0.16" rgba="0.1123 0.1127 0.1193 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.2465 0.171 0.015" rgba="0.1123 0.1127 0.1193 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2465 0.171 0.015" rgba="0.1123 0.1127 0.1193 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.2765 0.201 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2765 0.201 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.99" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2765 0.015 0.16" size="0.2765 0.015 0.16" rgba="0.0955 0.0958 0.1014 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="0.223 2.05 0" euler="0 0 -1.5708">
      <geom name="ent12_back" type="box" pos="0 -0.208 0.425" size="0.2675 0.015 0.425" rgba="0.6663 0.4342 0.4315 1"/>
      <geom name="ent12_left" type="box" pos="-0.2525 0 0.425" size="0.015 0.223 0.425" rgba="0.6663 0.4342 0.4315 1"/>
      <geom name="ent12_right" type="box" pos="0.2525 0 0.425" size="0.015 0.223 0.425" rgba="0.6663 0.4342 0.4315 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.2375 0.193 0.015" rgba="0.6663 0.4342 0.4315 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.2375 0.193 0.015" rgba="0.6663 0.4342 0.4315 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.2675 0.223 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.2675 0.223 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="41.86" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.2675 0.015 0.425" size="0.2675 0.015 0.425" rgba="0.5663 0.3691 0.3668 1" mass="1"/>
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
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.3005 0.35" size="0.314 0.015 0.35" rgba="0.535 0.3714 0.3176 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.254 0.2555 0.015" rgba="0.4406 0.3059 0.2615 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="0.239 2.8 0" euler="0 0 -1.5708">
      <geom name="ent14_back" type="box" pos="0 -0.224 0.35" size="0.263 0.015 0.35" rgba="0.4763 0.3483 0.3067 1"/>
      <geom name="ent14_left" type="box" pos="-0.248 0 0.35" size="0.015 0.239 0.35" rgba="0.4763 0.3483 0.3067 1"/>
      <geom name="ent14_right" type="box" pos="0.248 0 0.35" size="0.015 0.239 0.35" rgba="0.4763 0.3483 0.3067 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.233 0.209 0.015" rgba="0.4763 0.3483 0.3067 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.233 0.209 0.015" rgba="0.4763 0.3483 0.3067 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.263 0.239 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.254 0.35" size="0.263 0.015 0.35" rgba="0.4049 0.2961 0.2607 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.203 0.209 0.015" rgba="0.3334 0.2438 0.2147 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="5.2412 2.7 0.9565" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0415 0.104 0.1565" rgba="0.7198 0.8085 0.8463 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0415 0.104 0.1565" rgba="0.7198 0.8085 0.8463 1"/>
    </body>
    <body name="ent16" mocap="true" pos="4.2483 0.144 0.961" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.041 0.041 0.041" rgba="0.7508 0.1154 0.1509 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.041 0.041 0.041" rgba="0.7508 0.1154 0.1509 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.429 4.228 0.953" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.085 0.085 0.033" rgba="0.3193 0.4888 0.8415 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.085 0.085 0.033" rgba="0.3193 0.4888 0.8415 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.85 4.9688 1.254" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.049 0.049 0.054" rgba="0.9216 0.9219 0.789 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.049 0.049 0.054" rgba="0.9216 0.9219 0.789 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.85 5.1562 1.2105" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.1545 0.0205 0.0105" rgba="0.6795 0.6386 0.6704 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.1545 0.0205 0.0105" rgba="0.6795 0.6386 0.6704 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.5283 5.1562 1.238" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.054 0.038 0.038" rgba="0.53 0.4943 0.2749 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.054 0.038 0.038" rgba="0.53 0.4943 0.2749 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.8 0.144 0.9365" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.137 0.137 0.0165" rgba="0.9616 0.905 0.9319 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.137 0.137 0.0165" rgba="0.9616 0.905 0.9319 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.3517 0.432 0.9485" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0235 0.0235 0.0285" rgba="0.98 0.98 0.8641 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0235 0.0235 0.0285" rgba="0.98 0.98 0.8641 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.143 4.228 0.9275" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.099 0.015 0.0075" rgba="0.8033 0.7243 0.8802 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.099 0.015 0.0075" rgba="0.8033 0.7243 0.8802 1"/>
    </body>
    <body name="ent24" mocap="true" pos="5.3087 4.65 1.0205" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0915 0.073 0.1005" rgba="0.6073 0.6132 0.679 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0915 0.073 0.1005" rgba="0.6073 0.6132 0.679 1"/>
    </body>
    <body name="ent25" mocap="true" pos="3.5283 4.9688 1.2715" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.082 0.082 0.0715" rgba="0.3293 0.8138 0.3032 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.082 0.082 0.0715" rgba="0.3293 0.8138 0.3032 1"/>
    </body>
    <body name="ent26" mocap="true" pos="2.3953 4.005 0.7875" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.023 0.023 0.0275" rgba="0.98 0.8931 0.7762 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.023 0.023 0.0275" rgba="0.98 0.8931 0.7762 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.356 0.2012 0.9235" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.084 0.084 0.0735" rgba="0.4161 0.6907 0.3429 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.084 0.084 0.0735" rgba="0.4161 0.6907 0.3429 1"/>
    </body>
    <body name="ent28" mocap="true" pos="4.2483 0.432 0.929" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.078 0.0185 0.009" rgba="0.7791 0.7188 0.7984 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.078 0.0185 0.009" rgba="0.7791 0.7188 0.7984 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2.3953 3.6 0.797" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.0425 0.0425 0.037" rgba="0.885 0.1209 0.1208 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.0425 0.0425 0.037" rgba="0.885 0.1209 0.1208 1"/>
    </body>
    <body name="ent30" mocap="true" pos="4.1717 4.9688 1.251" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.0255 0.0255 0.051" rgba="0.2091 0.1603 0.1032 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.0255 0.0255 0.051" rgba="0.2091 0.1603 0.1032 1"/>
    </body>
    <body name="ent31" mocap="true" pos="2.1 0.5438 0.9925" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.038 0.038 0.1425" rgba="0.1296 0.444 0.1703 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.038 0.038 0.1425" rgba="0.1296 0.444 0.1703 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.143 3.8 1.0015" euler="0 0 -1.5708">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.0315 0.0315 0.0815" rgba="0.3737 0.682 0.3523 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.0315 0.0315 0.0815" rgba="0.3737 0.682 0.3523 1"/>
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
    <text name="lacma.ent16" data="Apple on=ent00 spot=5"/>
    <text name="lacma.ent17" data="Bowl on=ent03 spot=1"/>
    <text name="lacma.ent18" data="Mug on=ent06 spot=0"/>
    <text name="lacma.ent19" data="Knife on=ent06 spot=3"/>
    <text name="lacma.ent20" data="Potato on=ent06 spot=5"/>
    <text name="lacma.ent21" data="Plate on=ent00 spot=3"/>
    <text name="lacma.ent22" data="Egg on=ent00 spot=1"/>
    <text name="lacma.ent23" data="ButterKnife on=ent03 spot=4"/>
    <text name="lacma.ent24" data="Kettle on=ent02 spot=3"/>
    <text name="lacma.ent25" data="Lettuce on=ent06 spot=2"/>
    <text name="lacma.ent26" data="Egg on=ent04 spot=5"/>
    <text name="lacma.ent27" data="Lettuce on=ent10 spot=5"/>
    <text name="lacma.ent28" data="Spoon on=ent00 spot=2"/>
    <text name="lacma.ent29" data="Tomato on=ent04 spot=3"/>
    <text name="lacma.ent30" data="PepperShaker on=ent06 spot=1"/>
    <text name="lacma.ent31" data="WineBottle on=ent10 spot=0"/>
    <text name="lacma.ent32" data="SoapBottle on=ent03 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="0.25 1.25 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
