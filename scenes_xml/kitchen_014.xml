<mujoco model="kitchen_014">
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
    <light name="sun" directional="true" pos="2.875 3 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.875 3 0" size="0 0 0.05" rgba="0.6902 0.7065 0.5921 1"/>
    <geom name="wall_s" type="box" pos="2.875 -0.05 1.3" size="2.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8607 0.8776 0.8163 1"/>
    <geom name="wall_n" type="box" pos="2.875 6.05 1.3" size="2.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8607 0.8776 0.8163 1"/>
    <geom name="wall_w" type="box" pos="-0.05 3 1.3" size="0.05 3 1.3" contype="0" conaffinity="1" rgba="0.8607 0.8776 0.8163 1"/>
    <geom name="wall_e" type="box" pos="5.8 3 1.3" size="0.05 3 1.3" contype="0" conaffinity="1" rgba="0.8607 0.8776 0.8163 1"/>
    <geom name="ceiling" type="box" pos="2.875 3 2.65" size="2.975 3.1 0.05" group="1" rgba="0.9037 0.9215 0.8571 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="4.85 0.344 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="0.7485 0.344 0.44" rgba="0.7182 0.7467 0.7385 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="0.7485 0.344 0.02" rgba="0.5745 0.5973 0.5908 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="0.7485 0.344 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="5.4065 2.95 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.499 0.3435 0.4" rgba="0.9155 0.9463 0.9215 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2835 0.46" size="0.499 0.06 0.46" rgba="0.7324 0.757 0.7372 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.499 0.3435 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3.5 0.3265 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.46" size="0.421 0.3265 0.46" rgba="0.1995 0.2345 0.1983 1"/>
      <geom name="ent02_v1" type="box" pos="0 0.05 0.93" size="0.2947 0.1959 0.01" rgba="0.1596 0.1876 0.1586 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.421 0.3265 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2.4 5.684 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.691 0.316 0.44" rgba="0.8555 0.7331 0.7221 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.691 0.316 0.02" rgba="0.6844 0.5865 0.5777 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.691 0.316 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.35 2.6 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.685 0.4405 0.025" rgba="0.6038 0.2886 0.1519 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.411 0.2643 0.355" rgba="0.4831 0.2309 0.1215 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.685 0.4405 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="5.59 2.2 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.16 0.16 0.26" rgba="0.339 0.3771 0.3528 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.144 0.144 0.015" rgba="0.2712 0.3017 0.2823 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.16 0.16 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.315 5.45 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.3 0.9" size="0.35 0.015 0.9" rgba="0.862 0.8879 0.9637 1"/>
      <geom name="ent10_left" type="box" pos="-0.335 0 0.9" size="0.015 0.315 0.9" rgba="0.862 0.8879 0.9637 1"/>
      <geom name="ent10_right" type="box" pos="0.335 0 0.9" size="0.015 0.315 0.9" rgba="0.862 0.8879 0.9637 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.32 0.285 0.015" rgba="0.862 0.8879 0.9637 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.32 0.285 0.015" rgba="0.862 0.8879 0.9637 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.35 0.315 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.35 0.315 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.35 0.015 0.9" size="0.35 0.015 0.9" rgba="0.7327 0.7547 0.8192 1"/>
      </body>
    </body>
    <body name="ent11" pos="5.266 0.227 0.92" euler="0 0 0">
      <geom name="ent11_back" type="box" pos="0 -0.212 0.16" size="0.3125 0.015 0.16" rgba="0.2017 0.0838 0.1945 1"/>
      <geom name="ent11_left" type="box" pos="-0.2975 0 0.16" size="0.015 0.227 0.16" rgba="0.2017 0.0838 0.1945 1"/>
      <geom name="ent11_right" type="box" pos="0.2975 0 0.16" size="0.015 0.227 0.16" rgba="0.2017 0.0838 0.1945 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.2825 0.197 0.015" rgba="0.2017 0.0838 0.1945 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2825 0.197 0.015" rgba="0.2017 0.0838 0.1945 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.3125 0.227 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.3125 0.227 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.3125 0.015 0.16" size="0.3125 0.015 0.16" rgba="0.1715 0.0712 0.1653 1"/>
      </body>
    </body>
    <body name="ent12" pos="0.2845 0.6 0" euler="0 0 -1.5708">
      <geom name="ent12_back" type="box" pos="0 -0.2695 0.425" size="0.3415 0.015 0.425" rgba="0.5779 0.5429 0.3737 1"/>
      <geom name="ent12_left" type="box" pos="-0.3265 0 0.425" size="0.015 0.2845 0.425" rgba="0.5779 0.5429 0.3737 1"/>
      <geom name="ent12_right" type="box" pos="0.3265 0 0.425" size="0.015 0.2845 0.425" rgba="0.5779 0.5429 0.3737 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.3115 0.2545 0.015" rgba="0.5779 0.5429 0.3737 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.3115 0.2545 0.015" rgba="0.5779 0.5429 0.3737 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.3415 0.2845 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.3415 0.2845 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.3415 0.015 0.425" size="0.3415 0.015 0.425" rgba="0.4913 0.4614 0.3177 1"/>
      </body>
    </body>
    <body name="ent13" pos="1.45 0.2235 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.2085 0.35" size="0.2455 0.015 0.35" rgba="0.5235 0.4291 0.3374 1"/>
      <geom name="ent13_left" type="box" pos="-0.2305 0 0.35" size="0.015 0.2235 0.35" rgba="0.5235 0.4291 0.3374 1"/>
      <geom name="ent13_right" type="box" pos="0.2305 0 0.35" size="0.015 0.2235 0.35" rgba="0.5235 0.4291 0.3374 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2155 0.1935 0.015" rgba="0.5235 0.4291 0.3374 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2155 0.1935 0.015" rgba="0.5235 0.4291 0.3374 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2455 0.2235 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2385 0.35" size="0.2455 0.015 0.35" rgba="0.445 0.3647 0.2868 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.1855 0.1935 0.015" rgba="0.3665 0.3004 0.2362 1"/>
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
    <body name="ent15" mocap="true" pos="5.63 3.329 0.941" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0375 0.094 0.141" rgba="0.7436 0.756 0.7491 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0375 0.094 0.141" rgba="0.7436 0.756 0.7491 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.4 5.88 0.961" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.041 0.041 0.041" rgba="0.7239 0.1298 0.1531 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.041 0.041 0.041" rgba="0.7239 0.1298 0.1531 1"/>
    </body>
    <body name="ent17" mocap="true" pos="4.2215 0.568 0.958" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.0975 0.0975 0.038" rgba="0.3596 0.5364 0.8583 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.0975 0.0975 0.038" rgba="0.3596 0.5364 0.8583 1"/>
    </body>
    <body name="ent18" mocap="true" pos="4.85 0.568 0.9755" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0505 0.0505 0.0555" rgba="0.8471 0.8808 0.8697 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0505 0.0505 0.0555" rgba="0.8471 0.8808 0.8697 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.971 5.488 0.931" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.1615 0.0215 0.011" rgba="0.7407 0.6691 0.7107 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.1615 0.0215 0.011" rgba="0.7407 0.6691 0.7107 1"/>
    </body>
    <body name="ent20" mocap="true" pos="4.85 0.12 0.9565" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0525 0.0365 0.0365" rgba="0.5315 0.474 0.234 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0525 0.0365 0.0365" rgba="0.5315 0.474 0.234 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.419 0.4085 0.045" euler="0 0 -1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.126 0.126 0.015" rgba="0.9131 0.98 0.98 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.126 0.126 0.015" rgba="0.9131 0.98 0.98 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.48 5.65 0.0615" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0265 0.0265 0.0315" rgba="0.98 0.863 0.8091 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0265 0.0265 0.0315" rgba="0.98 0.863 0.8091 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.6705 2.6 0.77" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.148 0.0395 0.01" rgba="0.2597 0.2583 0.2459 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.148 0.0395 0.01" rgba="0.2597 0.2583 0.2459 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.829 5.488 0.931" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0915 0.0215 0.011" rgba="0.698 0.7129 0.859 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0915 0.0215 0.011" rgba="0.698 0.7129 0.859 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.0295 3.165 0.8185" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.122 0.0585 0.0585" rgba="0.9189 0.625 0.2826 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.122 0.0585 0.0585" rgba="0.9189 0.625 0.2826 1"/>
    </body>
    <body name="ent26" mocap="true" pos="2.6705 3.165 0.7925" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.084 0.084 0.0325" rgba="0.2854 0.4738 0.872 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.084 0.084 0.0325" rgba="0.2854 0.4738 0.872 1"/>
    </body>
    <body name="ent27" mocap="true" pos="4.2215 0.12 0.9865" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.076 0.076 0.0665" rgba="0.418 0.7003 0.3637 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.076 0.076 0.0665" rgba="0.418 0.7003 0.3637 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.0295 2.035 0.8075" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0235 0.0235 0.0475" rgba="0.1021 0.0697 0.1466 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0235 0.0235 0.0475" rgba="0.1021 0.0697 0.1466 1"/>
    </body>
    <body name="ent29" mocap="true" pos="3.5 0.12 0.9675" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.1385 0.1385 0.0275" rgba="0.149 0.1454 0.0707 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.1385 0.1385 0.0275" rgba="0.149 0.1454 0.0707 1"/>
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
    <text name="lacma.seed" data="14"/>
    <text name="lacma.size" data="5.75 6"/>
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
    <text name="lacma.ent15" data="Faucet on=ent01 spot=5"/>
    <text name="lacma.ent16" data="Apple on=ent03 spot=3"/>
    <text name="lacma.ent17" data="Bowl on=ent00 spot=1"/>
    <text name="lacma.ent18" data="Mug on=ent00 spot=0"/>
    <text name="lacma.ent19" data="Knife on=ent03 spot=1"/>
    <text name="lacma.ent20" data="Potato on=ent00 spot=3"/>
    <text name="lacma.ent21" data="Plate on=ent12 spot=2"/>
    <text name="lacma.ent22" data="Egg on=ent10 spot=1"/>
    <text name="lacma.ent23" data="Spatula on=ent04 spot=3"/>
    <text name="lacma.ent24" data="Spoon on=ent03 spot=2"/>
    <text name="lacma.ent25" data="Bread on=ent04 spot=2"/>
    <text name="lacma.ent26" data="Bowl on=ent04 spot=5"/>
    <text name="lacma.ent27" data="Lettuce on=ent00 spot=4"/>
    <text name="lacma.ent28" data="PepperShaker on=ent04 spot=1"/>
    <text name="lacma.ent29" data="Pan on=ent02 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.75 3.75 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
