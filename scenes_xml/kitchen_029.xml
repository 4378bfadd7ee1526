<mujoco model="kitchen_029">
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
    <light name="sun" directional="true" pos="3.375 2 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.375 2 0" size="0 0 0.05" rgba="0.6648 0.6935 0.6329 1"/>
    <geom name="wall_s" type="box" pos="3.375 -0.05 1.3" size="3.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.8441 0.8156 0.8019 1"/>
    <geom name="wall_n" type="box" pos="3.375 4.05 1.3" size="3.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.8441 0.8156 0.8019 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2 1.3" size="0.05 2 1.3" contype="0" conaffinity="1" rgba="0.8441 0.8156 0.8019 1"/>
    <geom name="wall_e" type="box" pos="6.8 2 1.3" size="0.05 2 1.3" contype="0" conaffinity="1" rgba="0.8441 0.8156 0.8019 1"/>
    <geom name="ceiling" type="box" pos="3.375 2 2.65" size="3.475 2.1 0.05" group="1" rgba="0.8863 0.8564 0.842 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="5.4 3.6835 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="1.1855 0.3165 0.44" rgba="0.8589 0.8029 0.7416 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="1.1855 0.3165 0.02" rgba="0.6871 0.6423 0.5933 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="1.1855 0.3165 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.2755 2.55 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4 0.2755 0.4" rgba="0.9271 0.8721 0.8466 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2155 0.46" size="0.4 0.06 0.46" rgba="0.7417 0.6977 0.6773 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4 0.2755 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.35 3.7345 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.343 0.2655 0.45" rgba="0.271 0.1688 0.2803 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.313 0.2355 0.01" rgba="0.2168 0.135 0.2243 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.343 0.2655 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="6.4015 1.9 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.937 0.3485 0.44" rgba="0.7017 0.7989 0.7044 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.937 0.3485 0.02" rgba="0.5614 0.6391 0.5635 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.937 0.3485 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.95 1.8 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.7525 0.484 0.025" rgba="0.5854 0.3978 0.1981 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.4515 0.2904 0.355" rgba="0.4683 0.3182 0.1585 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.7525 0.484 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="1 3.815 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.185 0.185 0.26" rgba="0.2485 0.2803 0.3638 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1665 0.1665 0.015" rgba="0.1988 0.2242 0.291 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.185 0.185 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.184 0.75 0" euler="0 0 -1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.4735 0.184 0.58" rgba="0.614 0.5566 0.4833 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.4735 0.184 0.02" rgba="0.4912 0.4453 0.3866 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.4735 0.184 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="1.5 0.361 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.346 0.9" size="0.401 0.015 0.9" rgba="0.8679 0.9421 0.8437 1"/>
      <geom name="ent10_left" type="box" pos="-0.386 0 0.9" size="0.015 0.361 0.9" rgba="0.8679 0.9421 0.8437 1"/>
      <geom name="ent10_right" type="box" pos="0.386 0 0.9" size="0.015 0.361 0.9" rgba="0.8679 0.9421 0.8437 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.371 0.331 0.015" rgba="0.8679 0.9421 0.8437 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.371 0.331 0.015" rgba="0.8679 0.9421 0.8437 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.401 0.361 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.401 0.361 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="44.08" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.401 0.015 0.9" size="0.401 0.015 0.9" rgba="0.7377 0.8008 0.7171 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="6.5585 2.554 0.92" euler="0 0 1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.1765 0.16" size="0.263 0.015 0.16" rgba="0.1633 0.1407 0.1331 1"/>
      <geom name="ent11_left" type="box" pos="-0.248 0 0.16" size="0.015 0.1915 0.16" rgba="0.1633 0.1407 0.1331 1"/>
      <geom name="ent11_right" type="box" pos="0.248 0 0.16" size="0.015 0.1915 0.16" rgba="0.1633 0.1407 0.1331 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.233 0.1615 0.015" rgba="0.1633 0.1407 0.1331 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.233 0.1615 0.015" rgba="0.1633 0.1407 0.1331 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.263 0.1915 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.263 0.1915 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.8" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.263 0.015 0.16" size="0.263 0.015 0.16" rgba="0.1388 0.1196 0.1131 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="3.4 0.2775 0" euler="0 0 0">
      <geom name="ent12_back" type="box" pos="0 -0.2625 0.425" size="0.333 0.015 0.425" rgba="0.6436 0.5508 0.3676 1"/>
      <geom name="ent12_left" type="box" pos="-0.318 0 0.425" size="0.015 0.2775 0.425" rgba="0.6436 0.5508 0.3676 1"/>
      <geom name="ent12_right" type="box" pos="0.318 0 0.425" size="0.015 0.2775 0.425" rgba="0.6436 0.5508 0.3676 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.303 0.2475 0.015" rgba="0.6436 0.5508 0.3676 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.303 0.2475 0.015" rgba="0.6436 0.5508 0.3676 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.333 0.2775 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.333 0.2775 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="42.86" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.333 0.015 0.425" size="0.333 0.015 0.425" rgba="0.5471 0.4682 0.3125 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="0.2135 3.45 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.1985 0.35" size="0.235 0.015 0.35" rgba="0.6171 0.4076 0.2334 1"/>
      <geom name="ent13_left" type="box" pos="-0.22 0 0.35" size="0.015 0.2135 0.35" rgba="0.6171 0.4076 0.2334 1"/>
      <geom name="ent13_right" type="box" pos="0.22 0 0.35" size="0.015 0.2135 0.35" rgba="0.6171 0.4076 0.2334 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.205 0.1835 0.015" rgba="0.6171 0.4076 0.2334 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.205 0.1835 0.015" rgba="0.6171 0.4076 0.2334 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.235 0.2135 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2285 0.35" size="0.235 0.015 0.35" rgba="0.5245 0.3464 0.1984 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.175 0.1835 0.015" rgba="0.4319 0.2853 0.1634 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.2278 2.55 0.948" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0395 0.0985 0.148" rgba="0.7459 0.7659 0.7623 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0395 0.0985 0.148" rgba="0.7459 0.7659 0.7623 1"/>
    </body>
    <body name="ent16" mocap="true" pos="4.4517 2.042 0.799" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.039 0.039 0.039" rgba="0.8315 0.0746 0.1514 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.039 0.039 0.039" rgba="0.8315 0.0746 0.1514 1"/>
    </body>
    <body name="ent17" mocap="true" pos="4.4517 1.558 0.798" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.097 0.097 0.038" rgba="0.3485 0.4943 0.8421 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.097 0.097 0.038" rgba="0.3485 0.4943 0.8421 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.4483 1.558 0.82" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0545 0.0545 0.06" rgba="0.8458 0.8598 0.8841 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0545 0.0545 0.06" rgba="0.8458 0.8598 0.8841 1"/>
    </body>
    <body name="ent19" mocap="true" pos="6.3879 3.6835 0.9305" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.156 0.021 0.0105" rgba="0.6867 0.6598 0.681 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.156 0.021 0.0105" rgba="0.6867 0.6598 0.681 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.95 2.042 0.7935" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.048 0.0335 0.0335" rgba="0.5222 0.4603 0.3118 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.048 0.0335 0.0335" rgba="0.5222 0.4603 0.3118 1"/>
    </body>
    <body name="ent21" mocap="true" pos="6.5758 1.9 0.9355" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.1275 0.1275 0.0155" rgba="0.98 0.98 0.9777 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.1275 0.1275 0.0155" rgba="0.98 0.98 0.9777 1"/>
    </body>
    <body name="ent22" mocap="true" pos="5.5976 3.6835 0.948" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.023 0.023 0.028" rgba="0.8826 0.8641 0.79 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.023 0.023 0.028" rgba="0.8826 0.8641 0.79 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.092 1.0657 1.209" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.0765 0.018 0.009" rgba="0.752 0.7109 0.766 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.0765 0.018 0.009" rgba="0.752 0.7109 0.766 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.7473 0.1955 0.88" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.025 0.025 0.03" rgba="0.9406 0.8657 0.7954 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.025 0.025 0.03" rgba="0.9406 0.8657 0.7954 1"/>
    </body>
    <body name="ent25" mocap="true" pos="3.95 1.558 0.806" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.023 0.023 0.046" rgba="0.1031 0.1505 0.1389 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.023 0.023 0.046" rgba="0.1031 0.1505 0.1389 1"/>
    </body>
    <body name="ent26" mocap="true" pos="4.4121 3.6835 0.929" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.083 0.014 0.009" rgba="0.7916 0.6784 0.8203 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.083 0.014 0.009" rgba="0.7916 0.6784 0.8203 1"/>
    </body>
    <body name="ent27" mocap="true" pos="5.2024 3.6835 1.0105" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.131 0.131 0.0905" rgba="0.5702 0.5032 0.5274 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.131 0.131 0.0905" rgba="0.5702 0.5032 0.5274 1"/>
    </body>
    <body name="ent28" mocap="true" pos="6.2272 1.2753 0.971" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0255 0.0255 0.051" rgba="0.1452 0.0615 0.1153 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0255 0.0255 0.051" rgba="0.1452 0.0615 0.1153 1"/>
    </body>
    <body name="ent29" mocap="true" pos="6.2272 1.9 0.927" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0945 0.014 0.007" rgba="0.7618 0.828 0.8094 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0945 0.014 0.007" rgba="0.7618 0.828 0.8094 1"/>
    </body>
    <body name="ent30" mocap="true" pos="6.5758 1.2753 0.95" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.1495 0.1495 0.03" rgba="0.0765 0.2037 0.1883 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.1495 0.1495 0.03" rgba="0.0765 0.2037 0.1883 1"/>
    </body>
    <body name="ent31" mocap="true" pos="3.4483 2.042 0.7705" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.158 0.021 0.0105" rgba="0.7438 0.658 0.7432 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.158 0.021 0.0105" rgba="0.7438 0.658 0.7432 1"/>
    </body>
    <body name="ent32" mocap="true" pos="2.1413 3.6168 1.024" euler="0 0 3.1416">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.0945 0.0755 0.104" rgba="0.5498 0.5263 0.6533 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.0945 0.0755 0.104" rgba="0.5498 0.5263 0.6533 1"/>
    </body>
    <body name="ent33" mocap="true" pos="4.8072 3.6835 0.9535" euler="0 0 3.1416">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.048 0.0335 0.0335" rgba="0.5434 0.427 0.2031 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.048 0.0335 0.0335" rgba="0.5434 0.427 0.2031 1"/>
    </body>
    <body name="ent34" mocap="true" pos="3.4 0.4013 0.096" euler="0 0 0">
      <geom name="ent34_box" type="box" pos="0 0 -50" size="0.044 0.044 0.066" rgba="0.7596 0.7958 0.98 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 0" size="0.044 0.044 0.066" rgba="0.7596 0.7958 0.98 1"/>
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
    <text name="lacma.seed" data="29"/>
    <text name="lacma.size" data="6.75 4"/>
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
    <text name="lacma.ent15" data="Faucet on=ent01 spot=3"/>
    <text name="lacma.ent16" data="Apple on=ent04 spot=2"/>
    <text name="lacma.ent17" data="Bowl on=ent04 spot=5"/>
    <text name="lacma.ent18" data="Mug on=ent04 spot=4"/>
    <text name="lacma.ent19" data="Knife on=ent00 spot=4"/>
    <text name="lacma.ent20" data="Potato on=ent04 spot=0"/>
    <text name="lacma.ent21" data="Plate on=ent03 spot=3"/>
    <text name="lacma.ent22" data="Egg on=ent00 spot=0"/>
    <text name="lacma.ent23" data="Spoon on=ent06 spot=4"/>
    <text name="lacma.ent24" data="Egg on=ent10 spot=5"/>
    <text name="lacma.ent25" data="PepperShaker on=ent04 spot=3"/>
    <text name="lacma.ent26" data="Fork on=ent00 spot=5"/>
    <text name="lacma.ent27" data="Pot on=ent00 spot=1"/>
    <text name="lacma.ent28" data="PepperShaker on=ent03 spot=1"/>
    <text name="lacma.ent29" data="ButterKnife on=ent03 spot=0"/>
    <text name="lacma.ent30" data="Pan on=ent03 spot=4"/>
    <text name="lacma.ent31" data="Knife on=ent04 spot=1"/>
    <text name="lacma.ent32" data="Kettle on=ent02 spot=2"/>
    <text name="lacma.ent33" data="Potato on=ent00 spot=3"/>
    <text name="lacma.ent34" data="Cup on=ent12 spot=0"/>
  </custom>
  <keyframe>
    <key name="start" qpos="4.75 0.5 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
