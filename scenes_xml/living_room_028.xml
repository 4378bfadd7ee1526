<mujoco model="living_room_028">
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
    <light name="sun" directional="true" pos="2.875 2.125 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.875 2.125 0" size="0 0 0.05" rgba="0.4941 0.418 0.3143 1"/>
    <geom name="wall_s" type="box" pos="2.875 -0.05 1.3" size="2.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8914 0.854 0.8134 1"/>
    <geom name="wall_n" type="box" pos="2.875 4.3 1.3" size="2.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8914 0.854 0.8134 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.125 1.3" size="0.05 2.125 1.3" contype="0" conaffinity="1" rgba="0.8914 0.854 0.8134 1"/>
    <geom name="wall_e" type="box" pos="5.8 2.125 1.3" size="0.05 2.125 1.3" contype="0" conaffinity="1" rgba="0.8914 0.854 0.8134 1"/>
    <geom name="ceiling" type="box" pos="2.875 2.125 2.65" size="2.975 2.225 0.05" group="1" rgba="0.936 0.8967 0.854 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.7 0.4025 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="0.895 0.3025 0.225" rgba="0.3598 0.325 0.5458 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.3025 0.4" size="0.895 0.1 0.4" rgba="0.2878 0.26 0.4367 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="0.895 0.4025 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.2155 1.45 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.6705 0.2155 0.255" rgba="0.3117 0.2723 0.3147 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.6705 0.2155 0.02" rgba="0.2494 0.2178 0.2517 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.6705 0.2155 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.65 2 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.497 0.2985 0.025" rgba="0.5074 0.3125 0.1873 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.2982 0.1791 0.2" rgba="0.4059 0.25 0.1498 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.497 0.2985 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="5.5055 1.55 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2445 0.2445 0.025" rgba="0.6213 0.4538 0.2904 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1467 0.1467 0.275" rgba="0.497 0.363 0.2323 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2445 0.2445 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.8 3.86 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0.1 0.225" size="0.39 0.29 0.225" rgba="0.6057 0.3297 0.343 1"/>
      <geom name="ent04_v1" type="box" pos="0 -0.29 0.4" size="0.39 0.1 0.4" rgba="0.4846 0.2638 0.2744 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.4" size="0.39 0.39 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="1.9 0.1515 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 0 0.58" size="0.39 0.1515 0.58" rgba="0.6307 0.5486 0.421 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.18" size="0.39 0.1515 0.02" rgba="0.5046 0.4388 0.3368 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.6" size="0.39 0.1515 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="3.95 3.9885 0" euler="0 0 3.1416">
      <geom name="ent06_v0" type="box" pos="0 0 0.43" size="0.5755 0.2615 0.43" rgba="0.3599 0.272 0.2385 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.88" size="0.5755 0.2615 0.02" rgba="0.2879 0.2176 0.1908 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.45" size="0.5755 0.2615 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="0.17 2.95 0" euler="0 0 -1.5708">
      <geom name="ent07_v0" type="box" pos="0 0 0.26" size="0.17 0.17 0.26" rgba="0.3472 0.3078 0.2793 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.535" size="0.153 0.153 0.015" rgba="0.2778 0.2463 0.2235 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.275" size="0.17 0.17 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.22 0.45 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.205 0.425" size="0.264 0.015 0.425" rgba="0.6408 0.569 0.3902 1"/>
      <geom name="ent10_left" type="box" pos="-0.249 0 0.425" size="0.015 0.22 0.425" rgba="0.6408 0.569 0.3902 1"/>
      <geom name="ent10_right" type="box" pos="0.249 0 0.425" size="0.015 0.22 0.425" rgba="0.6408 0.569 0.3902 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.234 0.19 0.015" rgba="0.6408 0.569 0.3902 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.234 0.19 0.015" rgba="0.6408 0.569 0.3902 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.264 0.22 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.264 0.22 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.264 0.015 0.425" size="0.264 0.015 0.425" rgba="0.5447 0.4837 0.3316 1"/>
      </body>
    </body>
    <body name="ent11" pos="5.5165 2.35 0" euler="0 0 1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.2185 0.275" size="0.2335 0.015 0.275" rgba="0.3378 0.3015 0.3393 1"/>
      <geom name="ent11_left" type="box" pos="-0.2185 0 0.275" size="0.015 0.2335 0.275" rgba="0.3378 0.3015 0.3393 1"/>
      <geom name="ent11_right" type="box" pos="0.2185 0 0.275" size="0.015 0.2335 0.275" rgba="0.3378 0.3015 0.3393 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.535" size="0.2035 0.2035 0.015" rgba="0.3378 0.3015 0.3393 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2035 0.2035 0.015" rgba="0.3378 0.3015 0.3393 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.275" size="0.2335 0.2335 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2335 0.2335 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2335 0.015 0.275" size="0.2335 0.015 0.275" rgba="0.2871 0.2563 0.2884 1"/>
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
    <body name="ent13" pos="0.8 3.978 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.257 0.35" size="0.299 0.015 0.35" rgba="0.6114 0.3417 0.2789 1"/>
      <geom name="ent13_left" type="box" pos="-0.284 0 0.35" size="0.015 0.272 0.35" rgba="0.6114 0.3417 0.2789 1"/>
      <geom name="ent13_right" type="box" pos="0.284 0 0.35" size="0.015 0.272 0.35" rgba="0.6114 0.3417 0.2789 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.269 0.242 0.015" rgba="0.6114 0.3417 0.2789 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.269 0.242 0.015" rgba="0.6114 0.3417 0.2789 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.299 0.272 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.287 0.35" size="0.299 0.015 0.35" rgba="0.5197 0.2904 0.237 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.239 0.242 0.015" rgba="0.428 0.2392 0.1952 1"/>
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
    <body name="ent15" mocap="true" pos="5.511 4.011 0.7715" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.169 0.169 0.7715" rgba="0.8434 0.7856 0.6301 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.169 0.169 0.7715" rgba="0.8434 0.7856 0.6301 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.925 0.585 0.571" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.169 0.145 0.121" rgba="0.7566 0.6524 0.3303 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.169 0.145 0.121" rgba="0.7566 0.6524 0.3303 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.65 1.8215 0.462" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.024 0.0865 0.012" rgba="0.063 0.1799 0.118 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.024 0.0865 0.012" rgba="0.063 0.1799 0.118 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.65 2.1785 0.4595" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.033 0.019 0.0095" rgba="0.8914 0.8219 0.2658 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.033 0.019 0.0095" rgba="0.8914 0.8219 0.2658 1"/>
    </body>
    <body name="ent19" mocap="true" pos="1.63 0.12 1.2055" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.046 0.03 0.0055" rgba="0.1848 0.5561 0.7634 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.046 0.03 0.0055" rgba="0.1848 0.5561 0.7634 1"/>
    </body>
    <body name="ent20" mocap="true" pos="1.63 0.183 1.3405" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0705 0.0705 0.1405" rgba="0.2455 0.6785 0.6563 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0705 0.0705 0.1405" rgba="0.2455 0.6785 0.6563 1"/>
    </body>
    <body name="ent21" mocap="true" pos="1.9 0.183 1.2555" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.0505 0.0505 0.0555" rgba="0.8918 0.8827 0.906 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.0505 0.0505 0.0555" rgba="0.8918 0.8827 0.906 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.53 3.69 0.516" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.2465 0.192 0.066" rgba="0.871 0.8327 0.618 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.2465 0.192 0.066" rgba="0.871 0.8327 0.618 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.027 2.1785 0.46" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.1515 0.101 0.01" rgba="0.8983 0.8365 0.8541 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.1515 0.101 0.01" rgba="0.8983 0.8365 0.8541 1"/>
    </body>
    <body name="ent24" mocap="true" pos="4.4055 3.847 0.9525" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.1045 0.063 0.0525" rgba="0.5793 0.6938 0.7949 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.1045 0.063 0.0525" rgba="0.5793 0.6938 0.7949 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.17 0.183 1.2675" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.034 0.034 0.0675" rgba="0.8832 0.9659 0.7616 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.034 0.034 0.0675" rgba="0.8832 0.9659 0.7616 1"/>
    </body>
    <body name="ent26" mocap="true" pos="2.925 0.22 0.46" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.1515 0.101 0.01" rgba="0.9084 0.8249 0.7556 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.1515 0.101 0.01" rgba="0.9084 0.8249 0.7556 1"/>
    </body>
    <body name="ent27" mocap="true" pos="5.63 1.4255 0.6685" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.034 0.034 0.0685" rgba="0.8817 0.9516 0.8034 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.034 0.034 0.0685" rgba="0.8817 0.9516 0.8034 1"/>
    </body>
    <body name="ent28" mocap="true" pos="5.381 1.55 0.653" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.1065 0.064 0.053" rgba="0.5684 0.7769 0.86 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.1065 0.064 0.053" rgba="0.5684 0.7769 0.86 1"/>
    </body>
    <body name="ent29" mocap="true" pos="5.381 1.6745 0.6535" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.107 0.064 0.0535" rgba="0.6423 0.7899 0.8963 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.107 0.064 0.0535" rgba="0.6423 0.7899 0.8963 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.027 1.8215 0.4605" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.159 0.106 0.0105" rgba="0.8813 0.8713 0.7959 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.159 0.106 0.0105" rgba="0.8813 0.8713 0.7959 1"/>
    </body>
    <body name="ent31" mocap="true" pos="4.4055 4.13 0.9195" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.1075 0.078 0.0195" rgba="0.6535 0.2225 0.2541 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.1075 0.078 0.0195" rgba="0.6535 0.2225 0.2541 1"/>
    </body>
    <body name="ent32" mocap="true" pos="2.17 0.12 1.2045" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.0765 0.0045 0.0045" rgba="0.98 0.8027 0.1781 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.0765 0.0045 0.0045" rgba="0.98 0.8027 0.1781 1"/>
    </body>
    <body name="ent33" mocap="true" pos="3.95 3.847 1.0325" euler="0 0 3.1416">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.066 0.066 0.1325" rgba="0.2925 0.5604 0.5919 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.066 0.066 0.1325" rgba="0.2925 0.5604 0.5919 1"/>
    </body>
    <body name="ent34" mocap="true" pos="0.15 0.45 0.081" euler="0 0 -1.5708">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.046 0.046 0.051" rgba="0.824 0.956 0.7972 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.046 0.046 0.051" rgba="0.824 0.956 0.7972 1"/>
    </body>
    <body name="ent35" mocap="true" pos="3.4945 4.13 0.9495" euler="0 0 3.1416">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.099 0.0595 0.0495" rgba="0.5397 0.6893 0.8013 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.099 0.0595 0.0495" rgba="0.5397 0.6893 0.8013 1"/>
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
    <text name="lacma.room_type" data="living_room"/>
    <text name="lacma.seed" data="28"/>
    <text name="lacma.size" data="5.75 4.25"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="ArmChair"/>
    <text name="lacma.ent05" data="Shelf"/>
    <text name="lacma.ent06" data="Dresser"/>
    <text name="lacma.ent07" data="GarbageCan"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent11" data="Safe"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent00 spot=1"/>
    <text name="lacma.ent17" data="RemoteControl on=ent02 spot=3"/>
    <text name="lacma.ent18" data="KeyChain on=ent02 spot=0"/>
    <text name="lacma.ent19" data="CreditCard on=ent05 spot=4"/>
    <text name="lacma.ent20" data="Vase on=ent05 spot=1"/>
    <text name="lacma.ent21" data="Mug on=ent05 spot=0"/>
    <text name="lacma.ent22" data="Pillow on=ent04 spot=2"/>
    <text name="lacma.ent23" data="Newspaper on=ent02 spot=2"/>
    <text name="lacma.ent24" data="TissueBox on=ent06 spot=1"/>
    <text name="lacma.ent25" data="Candle on=ent05 spot=2"/>
    <text name="lacma.ent26" data="Newspaper on=ent00 spot=4"/>
    <text name="lacma.ent27" data="Candle on=ent03 spot=4"/>
    <text name="lacma.ent28" data="TissueBox on=ent03 spot=0"/>
    <text name="lacma.ent29" data="TissueBox on=ent03 spot=2"/>
    <text name="lacma.ent30" data="Newspaper on=ent02 spot=5"/>
    <text name="lacma.ent31" data="Book on=ent06 spot=4"/>
    <text name="lacma.ent32" data="Pencil on=ent05 spot=5"/>
    <text name="lacma.ent33" data="Vase on=ent06 spot=0"/>
    <text name="lacma.ent34" data="Mug on=ent10 spot=3"/>
    <text name="lacma.ent35" data="TissueBox on=ent06 spot=5"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.25 1.25 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
