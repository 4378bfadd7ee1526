<mujoco model="kitchen_024">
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
    <light name="sun" directional="true" pos="2.5 2.125 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.5 2.125 0" size="0 0 0.05" rgba="0.7409 0.6663 0.6693 1"/>
    <geom name="wall_s" type="box" pos="2.5 -0.05 1.3" size="2.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8593 0.8256 0.7436 1"/>
    <geom name="wall_n" type="box" pos="2.5 4.3 1.3" size="2.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8593 0.8256 0.7436 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.125 1.3" size="0.05 2.125 1.3" contype="0" conaffinity="1" rgba="0.8593 0.8256 0.7436 1"/>
    <geom name="wall_e" type="box" pos="5.05 2.125 1.3" size="0.05 2.125 1.3" contype="0" conaffinity="1" rgba="0.8593 0.8256 0.7436 1"/>
    <geom name="ceiling" type="box" pos="2.5 2.125 2.65" size="2.6 2.225 0.05" group="1" rgba="0.9023 0.8669 0.7807 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.339 2.95 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="1.2065 0.339 0.44" rgba="0.8079 0.7062 0.7499 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="1.2065 0.339 0.02" rgba="0.6464 0.565 0.5999 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="1.2065 0.339 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="3.25 0.3525 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.5115 0.3525 0.4" rgba="0.9158 0.801 0.8994 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2925 0.46" size="0.5115 0.06 0.46" rgba="0.7326 0.6408 0.7195 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.5115 0.3525 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3.8 3.961 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.46" size="0.373 0.289 0.46" rgba="0.2323 0.1466 0.2507 1"/>
      <geom name="ent02_v1" type="box" pos="0 0.05 0.93" size="0.2611 0.1734 0.01" rgba="0.1859 0.1173 0.2006 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.373 0.289 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="1.05 0.273 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.91 0.273 0.44" rgba="0.7725 0.7181 0.7527 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.91 0.273 0.02" rgba="0.618 0.5745 0.6022 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.91 0.273 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="1.95 2.5 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.6475 0.4165 0.025" rgba="0.6296 0.3374 0.2092 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.3885 0.2499 0.355" rgba="0.5037 0.2699 0.1674 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.6475 0.4165 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="4.851 1.35 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.149 0.149 0.26" rgba="0.2666 0.3049 0.333 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1341 0.1341 0.015" rgba="0.2133 0.2439 0.2664 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.149 0.149 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.3825 1.2 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.3675 0.9" size="0.425 0.015 0.9" rgba="0.9072 0.8521 0.947 1"/>
      <geom name="ent10_left" type="box" pos="-0.41 0 0.9" size="0.015 0.3825 0.9" rgba="0.9072 0.8521 0.947 1"/>
      <geom name="ent10_right" type="box" pos="0.41 0 0.9" size="0.015 0.3825 0.9" rgba="0.9072 0.8521 0.947 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.395 0.3525 0.015" rgba="0.9072 0.8521 0.947 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.395 0.3525 0.015" rgba="0.9072 0.8521 0.947 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.425 0.3825 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.425 0.3825 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.425 0.015 0.9" size="0.425 0.015 0.9" rgba="0.7711 0.7243 0.805 1"/>
      </body>
    </body>
    <body name="ent11" pos="0.1925 2.028 0.92" euler="0 0 -1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.1775 0.16" size="0.2645 0.015 0.16" rgba="0.2145 0.1093 0.0905 1"/>
      <geom name="ent11_left" type="box" pos="-0.2495 0 0.16" size="0.015 0.1925 0.16" rgba="0.2145 0.1093 0.0905 1"/>
      <geom name="ent11_right" type="box" pos="0.2495 0 0.16" size="0.015 0.1925 0.16" rgba="0.2145 0.1093 0.0905 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.2345 0.1625 0.015" rgba="0.2145 0.1093 0.0905 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2345 0.1625 0.015" rgba="0.2145 0.1093 0.0905 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.2645 0.1925 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2645 0.1925 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2645 0.015 0.16" size="0.2645 0.015 0.16" rgba="0.1824 0.0929 0.0769 1"/>
      </body>
    </body>
    <body name="ent12" pos="4.714 0.75 0" euler="0 0 1.5708">
      <geom name="ent12_back" type="box" pos="0 -0.271 0.425" size="0.343 0.015 0.425" rgba="0.5537 0.5684 0.3614 1"/>
      <geom name="ent12_left" type="box" pos="-0.328 0 0.425" size="0.015 0.286 0.425" rgba="0.5537 0.5684 0.3614 1"/>
      <geom name="ent12_right" type="box" pos="0.328 0 0.425" size="0.015 0.286 0.425" rgba="0.5537 0.5684 0.3614 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.313 0.256 0.015" rgba="0.5537 0.5684 0.3614 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.313 0.256 0.015" rgba="0.5537 0.5684 0.3614 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.343 0.286 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.343 0.286 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.343 0.015 0.425" size="0.343 0.015 0.425" rgba="0.4706 0.4832 0.3072 1"/>
      </body>
    </body>
    <body name="ent13" pos="4.7675 2.95 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2175 0.35" size="0.256 0.015 0.35" rgba="0.5515 0.3842 0.3606 1"/>
      <geom name="ent13_left" type="box" pos="-0.241 0 0.35" size="0.015 0.2325 0.35" rgba="0.5515 0.3842 0.3606 1"/>
      <geom name="ent13_right" type="box" pos="0.241 0 0.35" size="0.015 0.2325 0.35" rgba="0.5515 0.3842 0.3606 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.226 0.2025 0.015" rgba="0.5515 0.3842 0.3606 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.226 0.2025 0.015" rgba="0.5515 0.3842 0.3606 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.256 0.2325 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2475 0.35" size="0.256 0.015 0.35" rgba="0.4688 0.3266 0.3065 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.196 0.2025 0.015" rgba="0.3861 0.269 0.2524 1"/>
      </body>
    </body>
    <body name="ent14" pos="4.7515 2.05 0" euler="0 0 1.5708">
      <geom name="ent14_back" type="box" pos="0 -0.2335 0.35" size="0.2735 0.015 0.35" rgba="0.5418 0.4059 0.3195 1"/>
      <geom name="ent14_left" type="box" pos="-0.2585 0 0.35" size="0.015 0.2485 0.35" rgba="0.5418 0.4059 0.3195 1"/>
      <geom name="ent14_right" type="box" pos="0.2585 0 0.35" size="0.015 0.2485 0.35" rgba="0.5418 0.4059 0.3195 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.2435 0.2185 0.015" rgba="0.5418 0.4059 0.3195 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.2435 0.2185 0.015" rgba="0.5418 0.4059 0.3195 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.2735 0.2485 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.2635 0.35" size="0.2735 0.015 0.35" rgba="0.4605 0.345 0.2716 1"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.2135 0.2185 0.015" rgba="0.3793 0.2841 0.2237 1"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="3.6415 0.585 0.9455" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.039 0.097 0.1455" rgba="0.6764 0.7814 0.8773 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.039 0.097 0.1455" rgba="0.6764 0.7814 0.8773 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.2465 1.9725 0.802" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.042 0.042 0.042" rgba="0.7288 0.0343 0.0322 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.042 0.042 0.042" rgba="0.7288 0.0343 0.0322 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.84 0.426 0.952" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.0825 0.0825 0.032" rgba="0.2701 0.5427 0.8041 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.0825 0.0825 0.032" rgba="0.2701 0.5427 0.8041 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.2465 2.5 0.811" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0465 0.0465 0.051" rgba="0.9611 0.9672 0.8539 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0465 0.0465 0.051" rgba="0.9611 0.9672 0.8539 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.2465 3.0275 0.7705" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.1605 0.0215 0.0105" rgba="0.6986 0.732 0.7072 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.1605 0.0215 0.0105" rgba="0.6986 0.732 0.7072 1"/>
    </body>
    <body name="ent20" mocap="true" pos="1.05 0.426 0.9545" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0495 0.0345 0.0345" rgba="0.5346 0.5032 0.3253 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0495 0.0345 0.0345" rgba="0.5346 0.5032 0.3253 1"/>
    </body>
    <body name="ent21" mocap="true" pos="1.6535 3.0275 0.7765" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.137 0.137 0.0165" rgba="0.9767 0.8888 0.9305 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.137 0.137 0.0165" rgba="0.9767 0.8888 0.9305 1"/>
    </body>
    <body name="ent22" mocap="true" pos="1.6535 2.5 0.788" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.023 0.023 0.028" rgba="0.9011 0.9408 0.8284 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.023 0.023 0.028" rgba="0.9011 0.9408 0.8284 1"/>
    </body>
    <body name="ent23" mocap="true" pos="4.578 0.557 0.063" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0845 0.0845 0.033" rgba="0.3286 0.5483 0.7906 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0845 0.0845 0.033" rgba="0.3286 0.5483 0.7906 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.558 4.0365 0.9305" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0875 0.0205 0.0105" rgba="0.8285 0.6712 0.8598 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0875 0.0205 0.0105" rgba="0.8285 0.6712 0.8598 1"/>
    </body>
    <body name="ent25" mocap="true" pos="1.6535 1.9725 0.916" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0415 0.0415 0.156" rgba="0.1347 0.4141 0.1991 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0415 0.0415 0.156" rgba="0.1347 0.4141 0.1991 1"/>
    </body>
    <body name="ent26" mocap="true" pos="4.85 0.943 0.0645" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0885 0.0885 0.0345" rgba="0.3357 0.4378 0.7986 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0885 0.0885 0.0345" rgba="0.3357 0.4378 0.7986 1"/>
    </body>
    <body name="ent27" mocap="true" pos="4.85 1.9565 0.1005" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.1545 0.0205 0.0105" rgba="0.6406 0.708 0.6868 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.1545 0.0205 0.0105" rgba="0.6406 0.708 0.6868 1"/>
    </body>
    <body name="ent28" mocap="true" pos="4.685 2.874 0.1" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.088 0.0145 0.01" rgba="0.7282 0.6658 0.7143 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.088 0.0145 0.01" rgba="0.7282 0.6658 0.7143 1"/>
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
    <text name="lacma.seed" data="24"/>
    <text name="lacma.size" data="5 4.25"/>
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
    <text name="lacma.ent15" data="Faucet on=ent01 spot=2"/>
    <text name="lacma.ent16" data="Apple on=ent04 spot=4"/>
    <text name="lacma.ent17" data="Bowl on=ent03 spot=2"/>
    <text name="lacma.ent18" data="Mug on=ent04 spot=3"/>
    <text name="lacma.ent19" data="Knife on=ent04 spot=5"/>
    <text name="lacma.ent20" data="Potato on=ent03 spot=0"/>
    <text name="lacma.ent21" data="Plate on=ent04 spot=2"/>
    <text name="lacma.ent22" data="Egg on=ent04 spot=0"/>
    <text name="lacma.ent23" data="Bowl on=ent12 spot=1"/>
    <text name="lacma.ent24" data="Spoon on=ent00 spot=1"/>
    <text name="lacma.ent25" data="WineBottle on=ent04 spot=1"/>
    <text name="lacma.ent26" data="Bowl on=ent12 spot=5"/>
    <text name="lacma.ent27" data="Knife on=ent14 spot=4"/>
    <text name="lacma.ent28" data="Fork on=ent13 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.75 1.25 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
