<mujoco model="bedroom_005">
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
    <light name="sun" directional="true" pos="2.125 2.875 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.125 2.875 0" size="0 0 0.05" rgba="0.5523 0.4539 0.4147 1"/>
    <geom name="wall_s" type="box" pos="2.125 -0.05 1.3" size="2.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.9078 0.8493 0.8229 1"/>
    <geom name="wall_n" type="box" pos="2.125 5.8 1.3" size="2.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.9078 0.8493 0.8229 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.875 1.3" size="0.05 2.875 1.3" contype="0" conaffinity="1" rgba="0.9078 0.8493 0.8229 1"/>
    <geom name="wall_e" type="box" pos="4.3 2.875 1.3" size="0.05 2.875 1.3" contype="0" conaffinity="1" rgba="0.9078 0.8493 0.8229 1"/>
    <geom name="ceiling" type="box" pos="2.125 2.875 2.65" size="2.225 2.975 0.05" group="1" rgba="0.9532 0.8918 0.864 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.1 4.6045 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.9165 1.0955 0.3" rgba="0.8685 0.8199 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -1.0955 0.5" size="0.9165 0.05 0.5" rgba="0.6948 0.6559 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.9165 1.1455 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="2 0.351 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.702 0.351 0.025" rgba="0.4996 0.3826 0.2923 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.4212 0.2106 0.35" rgba="0.3996 0.3061 0.2338 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.702 0.351 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.283 4 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.6225 0.283 0.43" rgba="0.3531 0.3013 0.161 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.6225 0.283 0.02" rgba="0.2825 0.241 0.1288 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.6225 0.283 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.6 0.2495 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2495 0.2495 0.025" rgba="0.584 0.4082 0.3639 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1497 0.1497 0.275" rgba="0.4672 0.3265 0.2911 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2495 0.2495 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.1825 1.3 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.4685 0.1825 0.58" rgba="0.6411 0.5639 0.3485 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.4685 0.1825 0.02" rgba="0.5129 0.4511 0.2788 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.4685 0.1825 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="4.099 1 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.151 0.151 0.26" rgba="0.3739 0.3283 0.2827 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1359 0.1359 0.015" rgba="0.2991 0.2626 0.2262 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.151 0.151 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="3.25 0.3975 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0.1 0.225" size="0.3975 0.2975 0.225" rgba="0.6616 0.2798 0.2202 1"/>
      <geom name="ent06_v1" type="box" pos="0 -0.2975 0.4" size="0.3975 0.1 0.4" rgba="0.5293 0.2238 0.1761 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.4" size="0.3975 0.3975 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="4.001 1.75 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.234 0.275" size="0.249 0.015 0.275" rgba="0.4196 0.3991 0.4139 1"/>
      <geom name="ent10_left" type="box" pos="-0.234 0 0.275" size="0.015 0.249 0.275" rgba="0.4196 0.3991 0.4139 1"/>
      <geom name="ent10_right" type="box" pos="0.234 0 0.275" size="0.015 0.249 0.275" rgba="0.4196 0.3991 0.4139 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.535" size="0.219 0.219 0.015" rgba="0.4196 0.3991 0.4139 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.219 0.219 0.015" rgba="0.4196 0.3991 0.4139 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.275" size="0.249 0.249 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.249 0.249 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.62" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.249 0.015 0.275" size="0.249 0.015 0.275" rgba="0.3567 0.3392 0.3518 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="0.281 2.5 0" euler="0 0 -1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.266 0.425" size="0.337 0.015 0.425" rgba="0.6603 0.4606 0.4065 1"/>
      <geom name="ent11_left" type="box" pos="-0.322 0 0.425" size="0.015 0.281 0.425" rgba="0.6603 0.4606 0.4065 1"/>
      <geom name="ent11_right" type="box" pos="0.322 0 0.425" size="0.015 0.281 0.425" rgba="0.6603 0.4606 0.4065 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.835" size="0.307 0.251 0.015" rgba="0.6603 0.4606 0.4065 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.307 0.251 0.015" rgba="0.6603 0.4606 0.4065 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.425" size="0.337 0.281 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.337 0.281 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="42.92" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.337 0.015 0.425" size="0.337 0.015 0.425" rgba="0.5612 0.3915 0.3455 1" mass="1"/>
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
    <body name="ent13" pos="0.2135 5.15 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.1985 0.35" size="0.235 0.015 0.35" rgba="0.5702 0.3667 0.3511 1"/>
      <geom name="ent13_left" type="box" pos="-0.22 0 0.35" size="0.015 0.2135 0.35" rgba="0.5702 0.3667 0.3511 1"/>
      <geom name="ent13_right" type="box" pos="0.22 0 0.35" size="0.015 0.2135 0.35" rgba="0.5702 0.3667 0.3511 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.205 0.1835 0.015" rgba="0.5702 0.3667 0.3511 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.205 0.1835 0.015" rgba="0.5702 0.3667 0.3511 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.235 0.2135 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2285 0.35" size="0.235 0.015 0.35" rgba="0.4846 0.3117 0.2984 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.175 0.1835 0.015" rgba="0.3991 0.2567 0.2458 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="2 0.5265 0.9675" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1065 0.1065 0.2175" rgba="0.9217 0.8275 0.6358 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1065 0.1065 0.2175" rgba="0.9217 0.8275 0.6358 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.5582 3.8242 0.618" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1 0.073 0.018" rgba="0.5549 0.2212 0.2387 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1 0.073 0.018" rgba="0.5549 0.2212 0.2387 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.2738 1.6123 1.207" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.038 0.0715 0.007" rgba="0.0785 0.1026 0.1946 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.038 0.0715 0.007" rgba="0.0785 0.1026 0.1946 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.4065 2.7047 0.0825" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.048 0.048 0.0525" rgba="0.8641 0.93 0.9138 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.048 0.048 0.0525" rgba="0.8641 0.93 0.9138 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.4752 0.2495 0.648" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0575 0.0335 0.048" rgba="0.8663 0.3019 0.2481 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0575 0.0335 0.048" rgba="0.8663 0.3019 0.2481 1"/>
    </body>
    <body name="ent20" mocap="true" pos="2.468 0.5265 0.755" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.085 0.005 0.005" rgba="0.9669 0.7751 0.0619 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.085 0.005 0.005" rgba="0.9669 0.7751 0.0619 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2 0.1755 0.755" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.058 0.058 0.005" rgba="0.9012 0.843 0.938 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.058 0.058 0.005" rgba="0.9012 0.843 0.938 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.2738 1.3 1.206" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0755 0.006 0.006" rgba="0.0534 0.2635 0.6613 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0755 0.006 0.006" rgba="0.0534 0.2635 0.6613 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.4245 4 0.936" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.092 0.092 0.036" rgba="0.2534 0.5087 0.7886 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.092 0.092 0.036" rgba="0.2534 0.5087 0.7886 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.4245 4.415 0.9075" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0405 0.0765 0.0075" rgba="0.0235 0.0401 0.1913 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0405 0.0765 0.0075" rgba="0.0235 0.0401 0.1913 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.7248 0.4158 0.607" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.037 0.0695 0.007" rgba="0.1369 0.0383 0.1661 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.037 0.0695 0.007" rgba="0.1369 0.0383 0.1661 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.7248 0.0832 0.714" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.055 0.055 0.114" rgba="0.7726 0.6536 0.6222 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.055 0.055 0.114" rgba="0.7726 0.6536 0.6222 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.6418 4.5545 0.607" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.0365 0.068 0.007" rgba="0.0232 0.063 0.106 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.0365 0.068 0.007" rgba="0.0232 0.063 0.106 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.3358 5.2375 0.1005" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.037 0.021 0.0105" rgba="0.7961 0.8187 0.3021 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.037 0.021 0.0105" rgba="0.7961 0.8187 0.3021 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.1415 3.585 0.907" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0365 0.069 0.007" rgba="0.1382 0.0412 0.0967 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0365 0.069 0.007" rgba="0.1382 0.0412 0.0967 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.1415 4.415 0.9045" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.04 0.026 0.0045" rgba="0.2442 0.5448 0.7502 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.04 0.026 0.0045" rgba="0.2442 0.5448 0.7502 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.4752 0.4158 0.66" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.0545 0.0545 0.06" rgba="0.872 0.935 0.7847 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.0545 0.0545 0.06" rgba="0.872 0.935 0.7847 1"/>
    </body>
    <body name="ent32" mocap="true" pos="1.532 0.5265 0.88" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.1815 0.1555 0.13" rgba="0.7603 0.6477 0.3236 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.1815 0.1555 0.13" rgba="0.7603 0.6477 0.3236 1"/>
    </body>
    <body name="ent33" mocap="true" pos="0.0912 0.9877 1.2065" euler="0 0 -1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.079 0.0065 0.0065" rgba="0.0275 0.2286 0.6986 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.079 0.0065 0.0065" rgba="0.0275 0.2286 0.6986 1"/>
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
    <text name="lacma.seed" data="5"/>
    <text name="lacma.size" data="4.25 5.75"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="ArmChair"/>
    <text name="lacma.ent10" data="Safe"/>
    <text name="lacma.ent11" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent01 spot=0"/>
    <text name="lacma.ent16" data="Book on=ent00 spot=0"/>
    <text name="lacma.ent17" data="CellPhone on=ent04 spot=1"/>
    <text name="lacma.ent18" data="Mug on=ent11 spot=1"/>
    <text name="lacma.ent19" data="AlarmClock on=ent03 spot=2"/>
    <text name="lacma.ent20" data="Pencil on=ent01 spot=2"/>
    <text name="lacma.ent21" data="CD on=ent01 spot=3"/>
    <text name="lacma.ent22" data="Pen on=ent04 spot=0"/>
    <text name="lacma.ent23" data="Bowl on=ent02 spot=0"/>
    <text name="lacma.ent24" data="CellPhone on=ent02 spot=1"/>
    <text name="lacma.ent25" data="CellPhone on=ent03 spot=1"/>
    <text name="lacma.ent26" data="Statue on=ent03 spot=5"/>
    <text name="lacma.ent27" data="CellPhone on=ent00 spot=3"/>
    <text name="lacma.ent28" data="KeyChain on=ent13 spot=0"/>
    <text name="lacma.ent29" data="CellPhone on=ent02 spot=5"/>
    <text name="lacma.ent30" data="CreditCard on=ent02 spot=4"/>
    <text name="lacma.ent31" data="Mug on=ent03 spot=0"/>
    <text name="lacma.ent32" data="Box on=ent01 spot=1"/>
    <text name="lacma.ent33" data="Pen on=ent04 spot=5"/>
  </custom>
  <keyframe>
    <key name="start" qpos="3 1.25 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
