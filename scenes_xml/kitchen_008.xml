<mujoco model="kitchen_008">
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
    <light name="sun" directional="true" pos="2.75 3.125 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.75 3.125 0" size="0 0 0.05" rgba="0.7334 0.7309 0.6645 1"/>
    <geom name="wall_s" type="box" pos="2.75 -0.05 1.3" size="2.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8814 0.8246 0.8258 1"/>
    <geom name="wall_n" type="box" pos="2.75 6.3 1.3" size="2.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8814 0.8246 0.8258 1"/>
    <geom name="wall_w" type="box" pos="-0.05 3.125 1.3" size="0.05 3.125 1.3" contype="0" conaffinity="1" rgba="0.8814 0.8246 0.8258 1"/>
    <geom name="wall_e" type="box" pos="5.55 3.125 1.3" size="0.05 3.125 1.3" contype="0" conaffinity="1" rgba="0.8814 0.8246 0.8258 1"/>
    <geom name="ceiling" type="box" pos="2.75 3.125 2.65" size="2.85 3.225 0.05" group="1" rgba="0.9255 0.8659 0.8671 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="5.228 5.15 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="0.9755 0.272 0.44" rgba="0.728 0.7412 0.7555 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="0.9755 0.272 0.02" rgba="0.5824 0.593 0.6044 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="0.9755 0.272 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.2965 3.45 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.43 0.2965 0.4" rgba="0.8804 0.8906 0.9599 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2365 0.46" size="0.43 0.06 0.46" rgba="0.7043 0.7124 0.7679 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.43 0.2965 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.9 5.9015 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.4495 0.3485 0.45" rgba="0.2463 0.2119 0.2689 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.4195 0.3185 0.01" rgba="0.197 0.1695 0.2151 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.4495 0.3485 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="1.6 0.35 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.2325 0.35 0.44" rgba="0.7915 0.7814 0.6728 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.2325 0.35 0.02" rgba="0.6332 0.6251 0.5382 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.2325 0.35 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.65 4.2 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.656 0.4215 0.025" rgba="0.5509 0.3898 0.177 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.3936 0.2529 0.355" rgba="0.4407 0.3119 0.1416 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.656 0.4215 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="3.95 0.1825 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1825 0.1825 0.26" rgba="0.2493 0.3606 0.2497 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1643 0.1643 0.015" rgba="0.1995 0.2885 0.1997 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1825 0.1825 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="4.8 0.168 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.4315 0.168 0.58" rgba="0.6674 0.5245 0.4279 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.4315 0.168 0.02" rgba="0.5339 0.4196 0.3423 1"/>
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
    <body name="ent10" pos="3.7 5.9085 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.3265 0.9" size="0.3795 0.015 0.9" rgba="0.9381 0.8304 0.875 1"/>
      <geom name="ent10_left" type="box" pos="-0.3645 0 0.9" size="0.015 0.3415 0.9" rgba="0.9381 0.8304 0.875 1"/>
      <geom name="ent10_right" type="box" pos="0.3645 0 0.9" size="0.015 0.3415 0.9" rgba="0.9381 0.8304 0.875 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.3495 0.3115 0.015" rgba="0.9381 0.8304 0.875 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.3495 0.3115 0.015" rgba="0.9381 0.8304 0.875 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.3795 0.3415 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3795 0.3415 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="43.67" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3795 0.015 0.9" size="0.3795 0.015 0.9" rgba="0.7974 0.7058 0.7437 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="2.531 0.2045 0.92" euler="0 0 0">
      <geom name="ent11_back" type="box" pos="0 -0.1895 0.16" size="0.2815 0.015 0.16" rgba="0.1554 0.2294 0.1443 1"/>
      <geom name="ent11_left" type="box" pos="-0.2665 0 0.16" size="0.015 0.2045 0.16" rgba="0.1554 0.2294 0.1443 1"/>
      <geom name="ent11_right" type="box" pos="0.2665 0 0.16" size="0.015 0.2045 0.16" rgba="0.1554 0.2294 0.1443 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.2515 0.1745 0.015" rgba="0.1554 0.2294 0.1443 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2515 0.1745 0.015" rgba="0.1554 0.2294 0.1443 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.2815 0.2045 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2815 0.2045 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="42.06" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2815 0.015 0.16" size="0.2815 0.015 0.16" rgba="0.1321 0.1949 0.1227 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="4.6 6.0315 0" euler="0 0 3.1416">
      <geom name="ent12_back" type="box" pos="0 -0.2035 0.425" size="0.262 0.015 0.425" rgba="0.5635 0.446 0.3023 1"/>
      <geom name="ent12_left" type="box" pos="-0.247 0 0.425" size="0.015 0.2185 0.425" rgba="0.5635 0.446 0.3023 1"/>
      <geom name="ent12_right" type="box" pos="0.247 0 0.425" size="0.015 0.2185 0.425" rgba="0.5635 0.446 0.3023 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.232 0.1885 0.015" rgba="0.5635 0.446 0.3023 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.232 0.1885 0.015" rgba="0.5635 0.446 0.3023 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.262 0.2185 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.262 0.2185 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="41.79" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.262 0.015 0.425" size="0.262 0.015 0.425" rgba="0.4789 0.3791 0.2569 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="5.234 1.1 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.251 0.35" size="0.2925 0.015 0.35" rgba="0.4786 0.3522 0.3667 1"/>
      <geom name="ent13_left" type="box" pos="-0.2775 0 0.35" size="0.015 0.266 0.35" rgba="0.4786 0.3522 0.3667 1"/>
      <geom name="ent13_right" type="box" pos="0.2775 0 0.35" size="0.015 0.266 0.35" rgba="0.4786 0.3522 0.3667 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2625 0.236 0.015" rgba="0.4786 0.3522 0.3667 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2625 0.236 0.015" rgba="0.4786 0.3522 0.3667 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2925 0.266 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.281 0.35" size="0.2925 0.015 0.35" rgba="0.4068 0.2994 0.3117 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2325 0.236 0.015" rgba="0.335 0.2465 0.2567 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="0.2565 2.65 0" euler="0 0 -1.5708">
      <geom name="ent14_back" type="box" pos="0 -0.2415 0.35" size="0.2825 0.015 0.35" rgba="0.6099 0.3426 0.3054 1"/>
      <geom name="ent14_left" type="box" pos="-0.2675 0 0.35" size="0.015 0.2565 0.35" rgba="0.6099 0.3426 0.3054 1"/>
      <geom name="ent14_right" type="box" pos="0.2675 0 0.35" size="0.015 0.2565 0.35" rgba="0.6099 0.3426 0.3054 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.2525 0.2265 0.015" rgba="0.6099 0.3426 0.3054 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.2525 0.2265 0.015" rgba="0.6099 0.3426 0.3054 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.2825 0.2565 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.2715 0.35" size="0.2825 0.015 0.35" rgba="0.5185 0.2912 0.2595 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.2225 0.2265 0.015" rgba="0.427 0.2398 0.2137 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="0.2383 3.1633 0.9365" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0365 0.091 0.1365" rgba="0.7805 0.784 0.8007 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0365 0.091 0.1365" rgba="0.7805 0.784 0.8007 1"/>
    </body>
    <body name="ent16" mocap="true" pos="4.5123 0.252 1.2405" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.0405 0.0405 0.0405" rgba="0.7443 0.1036 0.1428 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.0405 0.0405 0.0405" rgba="0.7443 0.1036 0.1428 1"/>
    </body>
    <body name="ent17" mocap="true" pos="5.228 4.9874 0.955" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.0905 0.0905 0.035" rgba="0.2298 0.4813 0.8643 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.0905 0.0905 0.035" rgba="0.2298 0.4813 0.8643 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.8607 4.6373 0.8185" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.053 0.053 0.0585" rgba="0.8358 0.8865 0.8349 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.053 0.053 0.0585" rgba="0.8358 0.8865 0.8349 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.4393 3.7627 0.7695" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.145 0.0195 0.0095" rgba="0.6828 0.6243 0.781 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.145 0.0195 0.0095" rgba="0.6828 0.6243 0.781 1"/>
    </body>
    <body name="ent20" mocap="true" pos="2.4393 4.2 0.7965" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.052 0.0365 0.0365" rgba="0.5822 0.471 0.1877 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.052 0.0365 0.0365" rgba="0.5822 0.471 0.1877 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.8607 4.2 0.774" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.1165 0.1165 0.014" rgba="0.9549 0.9104 0.9796 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.1165 0.1165 0.014" rgba="0.9549 0.9104 0.9796 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.467 5.7527 0.878" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0235 0.0235 0.028" rgba="0.9507 0.9143 0.8056 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0235 0.0235 0.028" rgba="0.9507 0.9143 0.8056 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.4747 3.45 0.82" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.0505 0.0355 0.02" rgba="0.98 0.9219 0.1703 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.0505 0.0355 0.02" rgba="0.98 0.9219 0.1703 1"/>
    </body>
    <body name="ent24" mocap="true" pos="4.6 6.1258 0.087" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.038 0.038 0.057" rgba="0.6978 0.7974 0.98 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.038 0.038 0.057" rgba="0.6978 0.7974 0.98 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.4393 4.6373 0.806" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.023 0.023 0.046" rgba="0.1937 0.0474 0.1138 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.023 0.023 0.046" rgba="0.1937 0.0474 0.1138 1"/>
    </body>
    <body name="ent26" mocap="true" pos="1.8054 0.35 0.9695" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0245 0.0245 0.0495" rgba="0.2119 0.1718 0.0851 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0245 0.0245 0.0495" rgba="0.2119 0.1718 0.0851 1"/>
    </body>
    <body name="ent27" mocap="true" pos="5.228 5.6377 0.951" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.026 0.026 0.031" rgba="0.98 0.9029 0.7954 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.026 0.026 0.031" rgba="0.98 0.9029 0.7954 1"/>
    </body>
    <body name="ent28" mocap="true" pos="1.1797 6.0608 1.0355" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.105 0.084 0.1155" rgba="0.5683 0.6114 0.5876 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.105 0.084 0.1155" rgba="0.5683 0.6114 0.5876 1"/>
    </body>
    <body name="ent29" mocap="true" pos="3.933 6.0643 1.0115" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.043 0.043 0.1615" rgba="0.2081 0.4149 0.2648 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.043 0.043 0.1615" rgba="0.2081 0.4149 0.2648 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.933 5.7527 0.878" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.0235 0.0235 0.028" rgba="0.9373 0.9397 0.9052 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.0235 0.0235 0.028" rgba="0.9373 0.9397 0.9052 1"/>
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
    <text name="lacma.seed" data="8"/>
    <text name="lacma.size" data="5.5 6.25"/>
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
    <text name="lacma.ent15" data="Faucet on=ent01 spot=5"/>
    <text name="lacma.ent16" data="Apple on=ent06 spot=1"/>
    <text name="lacma.ent17" data="Bowl on=ent00 spot=0"/>
    <text name="lacma.ent18" data="Mug on=ent04 spot=5"/>
    <text name="lacma.ent19" data="Knife on=ent04 spot=1"/>
    <text name="lacma.ent20" data="Potato on=ent04 spot=0"/>
    <text name="lacma.ent21" data="Plate on=ent04 spot=3"/>
    <text name="lacma.ent22" data="Egg on=ent10 spot=2"/>
    <text name="lacma.ent23" data="DishSponge on=ent01 spot=0"/>
    <text name="lacma.ent24" data="Cup on=ent12 spot=3"/>
    <text name="lacma.ent25" data="PepperShaker on=ent04 spot=2"/>
    <text name="lacma.ent26" data="PepperShaker on=ent03 spot=1"/>
    <text name="lacma.ent27" data="Egg on=ent00 spot=3"/>
    <text name="lacma.ent28" data="Kettle on=ent02 spot=4"/>
    <text name="lacma.ent29" data="WineBottle on=ent10 spot=4"/>
    <text name="lacma.ent30" data="Egg on=ent10 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.5 1 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
