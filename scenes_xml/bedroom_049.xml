<mujoco model="bedroom_049">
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
    <light name="sun" directional="true" pos="3 2.125 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3 2.125 0" size="0 0 0.05" rgba="0.5633 0.4259 0.3822 1"/>
    <geom name="wall_s" type="box" pos="3 -0.05 1.3" size="3.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8036 0.8835 0.8495 1"/>
    <geom name="wall_n" type="box" pos="3 4.3 1.3" size="3.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8036 0.8835 0.8495 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.125 1.3" size="0.05 2.125 1.3" contype="0" conaffinity="1" rgba="0.8036 0.8835 0.8495 1"/>
    <geom name="wall_e" type="box" pos="6.05 2.125 1.3" size="0.05 2.125 1.3" contype="0" conaffinity="1" rgba="0.8036 0.8835 0.8495 1"/>
    <geom name="ceiling" type="box" pos="3 2.125 2.65" size="3.1 2.225 0.05" group="1" rgba="0.8438 0.9277 0.8919 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.85 1.05 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.84 1 0.3" rgba="0.8212 0.9001 0.9568 1"/>
      <geom name="ent00_v1" type="box" pos="0 -1 0.5" size="0.84 0.05 0.5" rgba="0.657 0.7201 0.7654 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.84 1.05 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.318 1.65 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.6365 0.318 0.025" rgba="0.4755 0.4427 0.2666 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.3819 0.1908 0.35" rgba="0.3804 0.3542 0.2133 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.6365 0.318 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.229 3.45 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.5045 0.229 0.43" rgba="0.3531 0.2032 0.2217 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.5045 0.229 0.02" rgba="0.2825 0.1626 0.1774 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.5045 0.229 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2.45 3.996 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.254 0.254 0.025" rgba="0.6126 0.5217 0.3245 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1524 0.1524 0.275" rgba="0.4901 0.4174 0.2596 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.254 0.254 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="5.827 1.7 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.173 0.173 0.26" rgba="0.3596 0.3506 0.2993 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1557 0.1557 0.015" rgba="0.2877 0.2805 0.2394 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.173 0.173 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0 0 -50" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 0 0.13" size="0.15 0.15 0.13" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.28" size="0.15 0.15 0.02" rgba="0.4 0.4 0.4 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.15" size="0.15 0.15 0.15" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="5.7715 2.4 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.2135 0.425" size="0.274 0.015 0.425" rgba="0.6094 0.5202 0.3352 1"/>
      <geom name="ent10_left" type="box" pos="-0.259 0 0.425" size="0.015 0.2285 0.425" rgba="0.6094 0.5202 0.3352 1"/>
      <geom name="ent10_right" type="box" pos="0.259 0 0.425" size="0.015 0.2285 0.425" rgba="0.6094 0.5202 0.3352 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.244 0.1985 0.015" rgba="0.6094 0.5202 0.3352 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.244 0.1985 0.015" rgba="0.6094 0.5202 0.3352 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.274 0.2285 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.274 0.2285 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.95" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.274 0.015 0.425" size="0.274 0.015 0.425" rgba="0.518 0.4422 0.2849 1" mass="1"/>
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
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="40.6" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.15 0.015 0.15" size="0.15 0.015 0.15" rgba="0.425 0.425 0.425 1" mass="1"/>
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
    <body name="ent13" pos="0.6 0.281 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.266 0.35" size="0.3095 0.015 0.35" rgba="0.5893 0.4757 0.2675 1"/>
      <geom name="ent13_left" type="box" pos="-0.2945 0 0.35" size="0.015 0.281 0.35" rgba="0.5893 0.4757 0.2675 1"/>
      <geom name="ent13_right" type="box" pos="0.2945 0 0.35" size="0.015 0.281 0.35" rgba="0.5893 0.4757 0.2675 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2795 0.251 0.015" rgba="0.5893 0.4757 0.2675 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2795 0.251 0.015" rgba="0.5893 0.4757 0.2675 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.3095 0.281 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.296 0.35" size="0.3095 0.015 0.35" rgba="0.5009 0.4043 0.2274 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2495 0.251 0.015" rgba="0.4125 0.333 0.1873 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.477 1.65 0.9605" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.103 0.103 0.2105" rgba="0.8346 0.8138 0.6524 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.103 0.103 0.2105" rgba="0.8346 0.8138 0.6524 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.159 2.0743 0.769" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1055 0.0765 0.019" rgba="0.6345 0.2336 0.238 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1055 0.0765 0.019" rgba="0.6345 0.2336 0.238 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.1145 3.1137 0.9075" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0405 0.076 0.0075" rgba="0.1799 0.0287 0.0776 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0405 0.076 0.0075" rgba="0.1799 0.0287 0.0776 1"/>
    </body>
    <body name="ent18" mocap="true" pos="5.8708 2.4 0.083" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.048 0.048 0.053" rgba="0.88 0.9558 0.7784 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.048 0.048 0.053" rgba="0.88 0.9558 0.7784 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.1145 3.7863 0.9525" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0635 0.037 0.0525" rgba="0.7355 0.3614 0.1848 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0635 0.037 0.0525" rgba="0.7355 0.3614 0.1848 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.477 1.2257 0.755" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.082 0.005 0.005" rgba="0.9363 0.8508 0.0688 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.082 0.005 0.005" rgba="0.9363 0.8508 0.0688 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.159 1.65 0.7545" euler="0 0 -1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.054 0.054 0.0045" rgba="0.8179 0.8644 0.9793 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.054 0.054 0.0045" rgba="0.8179 0.8644 0.9793 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.477 2.0743 0.755" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0585 0.0585 0.005" rgba="0.8685 0.812 0.9135 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0585 0.0585 0.005" rgba="0.8685 0.812 0.9135 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.159 1.2257 0.8015" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.047 0.047 0.0515" rgba="0.8873 0.9086 0.9029 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.047 0.047 0.0515" rgba="0.8873 0.9086 0.9029 1"/>
    </body>
    <body name="ent24" mocap="true" pos="4.27 1.7667 0.607" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0235 0.0235 0.007" rgba="0.7703 0.5706 0.2581 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0235 0.0235 0.007" rgba="0.7703 0.5706 0.2581 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.1145 3.45 1.031" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0655 0.0655 0.131" rgba="0.2418 0.5585 0.6609 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0655 0.0655 0.131" rgba="0.2418 0.5585 0.6609 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.3435 3.1137 0.951" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.1025 0.0615 0.051" rgba="0.6183 0.7433 0.7923 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.1025 0.0615 0.051" rgba="0.6183 0.7433 0.7923 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.323 4.1653 0.607" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0235 0.0235 0.007" rgba="0.7523 0.6045 0.1725 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0235 0.0235 0.007" rgba="0.7523 0.6045 0.1725 1"/>
    </body>
    <body name="ent28" mocap="true" pos="3.43 1.7667 0.608" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.043 0.08 0.008" rgba="0.1678 0.152 0.0906 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.043 0.08 0.008" rgba="0.1678 0.152 0.0906 1"/>
    </body>
    <body name="ent29" mocap="true" pos="4.27 0.4333 0.614" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.1595 0.1125 0.014" rgba="0.3042 0.3953 0.3498 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.1595 0.1125 0.014" rgba="0.3042 0.3953 0.3498 1"/>
    </body>
    <body name="ent30" mocap="true" pos="2.577 3.996 0.6055" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.069 0.0055 0.0055" rgba="0.0943 0.1307 0.676 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.069 0.0055 0.0055" rgba="0.0943 0.1307 0.676 1"/>
    </body>
    <body name="ent31" mocap="true" pos="3.43 1.1 0.664" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.2405 0.187 0.064" rgba="0.8659 0.81 0.5652 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.2405 0.187 0.064" rgba="0.8659 0.81 0.5652 1"/>
    </body>
    <body name="ent32" mocap="true" pos="2.577 3.8267 0.606" euler="0 0 3.1416">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.073 0.006 0.006" rgba="0.0894 0.2195 0.7749 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.073 0.006 0.006" rgba="0.0894 0.2195 0.7749 1"/>
    </body>
    <body name="ent33" mocap="true" pos="0.3435 3.7863 0.9505" euler="0 0 -1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.0605 0.0355 0.0505" rgba="0.7793 0.3342 0.2099 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.0605 0.0355 0.0505" rgba="0.7793 0.3342 0.2099 1"/>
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
    <text name="lacma.seed" data="49"/>
    <text name="lacma.size" data="6 4.25"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent01 spot=0"/>
    <text name="lacma.ent16" data="Book on=ent01 spot=4"/>
    <text name="lacma.ent17" data="CellPhone on=ent02 spot=5"/>
    <text name="lacma.ent18" data="Mug on=ent10 spot=3"/>
    <text name="lacma.ent19" data="AlarmClock on=ent02 spot=4"/>
    <text name="lacma.ent20" data="Pencil on=ent01 spot=2"/>
    <text name="lacma.ent21" data="CD on=ent01 spot=3"/>
    <text name="lacma.ent22" data="CD on=ent01 spot=1"/>
    <text name="lacma.ent23" data="Mug on=ent01 spot=5"/>
    <text name="lacma.ent24" data="Watch on=ent00 spot=1"/>
    <text name="lacma.ent25" data="Vase on=ent02 spot=3"/>
    <text name="lacma.ent26" data="TissueBox on=ent02 spot=2"/>
    <text name="lacma.ent27" data="Watch on=ent03 spot=5"/>
    <text name="lacma.ent28" data="CellPhone on=ent00 spot=0"/>
    <text name="lacma.ent29" data="Laptop on=ent00 spot=5"/>
    <text name="lacma.ent30" data="Pen on=ent03 spot=2"/>
    <text name="lacma.ent31" data="Pillow on=ent00 spot=2"/>
    <text name="lacma.ent32" data="Pen on=ent03 spot=0"/>
    <text name="lacma.ent33" data="AlarmClock on=ent02 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="3.25 2.5 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
