<mujoco model="bedroom_002">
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
    <light name="sun" directional="true" pos="3 2.25 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3 2.25 0" size="0 0 0.05" rgba="0.5758 0.4926 0.4038 1"/>
    <geom name="wall_s" type="box" pos="3 -0.05 1.3" size="3.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.91 0.8648 0.8065 1"/>
    <geom name="wall_n" type="box" pos="3 4.55 1.3" size="3.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.91 0.8648 0.8065 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.25 1.3" size="0.05 2.25 1.3" contype="0" conaffinity="1" rgba="0.91 0.8648 0.8065 1"/>
    <geom name="wall_e" type="box" pos="6.05 2.25 1.3" size="0.05 2.25 1.3" contype="0" conaffinity="1" rgba="0.91 0.8648 0.8065 1"/>
    <geom name="ceiling" type="box" pos="3 2.25 2.65" size="3.1 2.35 0.05" group="1" rgba="0.9555 0.908 0.8469 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.8705 2.95 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.6965 0.8205 0.3" rgba="0.7805 0.8801 0.9762 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.8205 0.5" size="0.6965 0.05 0.5" rgba="0.6244 0.7041 0.781 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.6965 0.8705 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.9 4.1885 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.6225 0.3115 0.025" rgba="0.493 0.3903 0.2886 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.3735 0.1869 0.35" rgba="0.3944 0.3122 0.2308 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.6225 0.3115 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3.4 4.2705 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.5045 0.2295 0.43" rgba="0.4345 0.2625 0.1751 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.5045 0.2295 0.02" rgba="0.3476 0.21 0.1401 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.5045 0.2295 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="5.4 4.252 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.248 0.248 0.025" rgba="0.6073 0.4376 0.3776 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1488 0.1488 0.275" rgba="0.4858 0.3501 0.3021 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.248 0.248 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="5.25 0.177 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.4555 0.177 0.58" rgba="0.6926 0.5706 0.4203 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.4555 0.177 0.02" rgba="0.5541 0.4565 0.3362 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.4555 0.177 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="5.8035 1.2 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1965 0.1965 0.26" rgba="0.3583 0.3115 0.2364 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1769 0.1769 0.015" rgba="0.2867 0.2492 0.1891 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1965 0.1965 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="5.7645 2.1 0" euler="0 0 1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.575" size="0.2355 0.2355 0.025" rgba="0.5513 0.4252 0.2235 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.275" size="0.1413 0.1413 0.275" rgba="0.4411 0.3402 0.1788 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.3" size="0.2355 0.2355 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0 0 -50" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.135 0.15" size="0.15 0.015 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent10_left" type="box" pos="-0.135 0 0.15" size="0.015 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent10_right" type="box" pos="0.135 0 0.15" size="0.015 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.285" size="0.12 0.12 0.015" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.12 0.12 0.015" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.15" size="0.15 0.15 0.15" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.15 0.15 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.15 0.015 0.15" size="0.15 0.015 0.15" rgba="0.425 0.425 0.425 1"/>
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
    <body name="ent13" pos="1.2 0.255 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.24 0.35" size="0.2805 0.015 0.35" rgba="0.5801 0.4583 0.3331 1"/>
      <geom name="ent13_left" type="box" pos="-0.2655 0 0.35" size="0.015 0.255 0.35" rgba="0.5801 0.4583 0.3331 1"/>
      <geom name="ent13_right" type="box" pos="0.2655 0 0.35" size="0.015 0.255 0.35" rgba="0.5801 0.4583 0.3331 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2505 0.225 0.015" rgba="0.5801 0.4583 0.3331 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2505 0.225 0.015" rgba="0.5801 0.4583 0.3331 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2805 0.255 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.27 0.35" size="0.2805 0.015 0.35" rgba="0.4931 0.3896 0.2831 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2205 0.225 0.015" rgba="0.4061 0.3208 0.2332 1"/>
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
    <body name="ent15" mocap="true" pos="5.4 4.124 0.818" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1065 0.1065 0.218" rgba="0.9453 0.9144 0.5608 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1065 0.1065 0.218" rgba="0.9453 0.9144 0.5608 1"/>
    </body>
    <body name="ent16" mocap="true" pos="5.25 0.234 1.22" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.109 0.079 0.02" rgba="0.614 0.2576 0.3212 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.109 0.079 0.02" rgba="0.614 0.2576 0.3212 1"/>
    </body>
    <body name="ent17" mocap="true" pos="4.9145 0.12 1.2075" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0395 0.0745 0.0075" rgba="0.1268 0.0899 0.0782 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0395 0.0745 0.0075" rgba="0.1268 0.0899 0.0782 1"/>
    </body>
    <body name="ent18" mocap="true" pos="5.528 4.38 0.6605" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.055 0.055 0.0605" rgba="0.853 0.8745 0.7898 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.055 0.055 0.0605" rgba="0.853 0.8745 0.7898 1"/>
    </body>
    <body name="ent19" mocap="true" pos="5.272 4.38 0.646" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.055 0.032 0.046" rgba="0.866 0.3497 0.2764 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.055 0.032 0.046" rgba="0.866 0.3497 0.2764 1"/>
    </body>
    <body name="ent20" mocap="true" pos="1.4025 3.997 0.755" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.085 0.005 0.005" rgba="0.9785 0.8778 0.0701 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.085 0.005 0.005" rgba="0.9785 0.8778 0.0701 1"/>
    </body>
    <body name="ent21" mocap="true" pos="1.0995 0.36 0.0945" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.057 0.057 0.0045" rgba="0.9109 0.8274 0.8621 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.057 0.057 0.0045" rgba="0.9109 0.8274 0.8621 1"/>
    </body>
    <body name="ent22" mocap="true" pos="5.5855 0.12 1.2075" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.04 0.075 0.0075" rgba="0.1515 0.0857 0.1684 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.04 0.075 0.0075" rgba="0.1515 0.0857 0.1684 1"/>
    </body>
    <body name="ent23" mocap="true" pos="1.571 2.3735 0.656" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.2105 0.1635 0.056" rgba="0.9144 0.7656 0.6054 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.2105 0.1635 0.056" rgba="0.9144 0.7656 0.6054 1"/>
    </body>
    <body name="ent24" mocap="true" pos="3.4 4.161 0.908" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.026 0.026 0.008" rgba="0.6635 0.6516 0.2151 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.026 0.026 0.008" rgba="0.6635 0.6516 0.2151 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.17 2.95 0.615" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.168 0.1185 0.015" rgba="0.3024 0.4003 0.3007 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.168 0.1185 0.015" rgba="0.3024 0.4003 0.3007 1"/>
    </body>
    <body name="ent26" mocap="true" pos="4.9145 0.234 1.208" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.026 0.026 0.008" rgba="0.7173 0.5685 0.2413 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.026 0.026 0.008" rgba="0.7173 0.5685 0.2413 1"/>
    </body>
    <body name="ent27" mocap="true" pos="3.7845 4.161 1.037" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.066 0.066 0.137" rgba="0.7672 0.7431 0.621 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.066 0.066 0.137" rgba="0.7672 0.7431 0.621 1"/>
    </body>
    <body name="ent28" mocap="true" pos="5.88 2.1 0.6065" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0815 0.0065 0.0065" rgba="0.1731 0.2033 0.7392 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0815 0.0065 0.0065" rgba="0.1731 0.2033 0.7392 1"/>
    </body>
    <body name="ent29" mocap="true" pos="5.25 0.12 1.2075" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0405 0.076 0.0075" rgba="0.0236 0.0301 0.1141 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0405 0.076 0.0075" rgba="0.0236 0.0301 0.1141 1"/>
    </body>
    <body name="ent30" mocap="true" pos="5.649 1.9845 0.646" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0555 0.0325 0.046" rgba="0.729 0.3507 0.1302 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0555 0.0325 0.046" rgba="0.729 0.3507 0.1302 1"/>
    </body>
    <body name="ent31" mocap="true" pos="3.7845 4.38 1.0455" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.073 0.073 0.1455" rgba="0.306 0.5876 0.5668 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.073 0.073 0.1455" rgba="0.306 0.5876 0.5668 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.17 2.3735 0.608" euler="0 0 -1.5708">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.026 0.026 0.008" rgba="0.7103 0.6036 0.2672 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.026 0.026 0.008" rgba="0.7103 0.6036 0.2672 1"/>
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
    <text name="lacma.seed" data="2"/>
    <text name="lacma.size" data="6 4.5"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="SideTable"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent03 spot=0"/>
    <text name="lacma.ent16" data="Book on=ent04 spot=0"/>
    <text name="lacma.ent17" data="CellPhone on=ent04 spot=4"/>
    <text name="lacma.ent18" data="Mug on=ent03 spot=4"/>
    <text name="lacma.ent19" data="AlarmClock on=ent03 spot=5"/>
    <text name="lacma.ent20" data="Pencil on=ent01 spot=1"/>
    <text name="lacma.ent21" data="CD on=ent13 spot=1"/>
    <text name="lacma.ent22" data="CellPhone on=ent04 spot=5"/>
    <text name="lacma.ent23" data="Pillow on=ent00 spot=2"/>
    <text name="lacma.ent24" data="Watch on=ent02 spot=0"/>
    <text name="lacma.ent25" data="Laptop on=ent00 spot=3"/>
    <text name="lacma.ent26" data="Watch on=ent04 spot=1"/>
    <text name="lacma.ent27" data="Statue on=ent02 spot=1"/>
    <text name="lacma.ent28" data="Pen on=ent06 spot=3"/>
    <text name="lacma.ent29" data="CellPhone on=ent04 spot=3"/>
    <text name="lacma.ent30" data="AlarmClock on=ent06 spot=1"/>
    <text name="lacma.ent31" data="Vase on=ent02 spot=4"/>
    <text name="lacma.ent32" data="Watch on=ent00 spot=5"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2 0.25 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
