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
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.82" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.264 0.015 0.425" size="0.264 0.015 0.425" rgba="0.5447 0.4837 0.3316 1" mass="1"/>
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
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.43" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2335 0.015 0.275" size="0.2335 0.015 0.275" rgba="0.2871 0.2563 0.2884 1" mass="1"/>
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
    <body name="ent13" pos="0.8 3.978 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.257 0.35" size="0.299 0.015 0.35" rgba="0.6114 0.3417 0.2789 1"/>
      <geom name="ent13_left" type="box" pos="-0.284 0 0.35" size="0.015 0.272 0.35" rgba="0.6114 0.3417 0.2789 1"/>
      <geom name="ent13_right" type="box" pos="0.284 0 0.35" size="0.015 0.272 0.35" rgba="0.6114 0.3417 0.2789 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.269 0.242 0.015" rgba="0.6114 0.3417 0.2789 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.269 0.242 0.015" rgba="0.6114 0.3417 0.2789 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.299 0.272 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.287 0.35" size="0.299 0.015 0.35" rgba="0.5197 0.2904 0.237 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.239 0.242 0.015" rgba="0.428 0.2392 0.1952 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="5.511 4.011 0.7715" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.169 0.169 0.7715" rgba="0.7805 0.7934 0.6356 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.169 0.169 0.7715" rgba="0.7805 0.7934 0.6356 1"/>
    </body>
    <body name="ent16" mocap="true" pos="4.2967 0.3512 0.572" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1705 0.1465 0.122" rgba="0.7231 0.6066 0.4524 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1705 0.1465 0.122" rgba="0.7231 0.6066 0.4524 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.65 1.8507 0.4615" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.023 0.082 0.0115" rgba="0.1108 0.063 0.1999 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.023 0.082 0.0115" rgba="0.1108 0.063 0.1999 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.9813 2.1493 0.4595" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.034 0.0195 0.0095" rgba="0.8005 0.7914 0.3719 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.034 0.0195 0.0095" rgba="0.8005 0.7914 0.3719 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.95 4.1193 0.905" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0405 0.0265 0.005" rgba="0.2209 0.4848 0.8561 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0405 0.0265 0.005" rgba="0.2209 0.4848 0.8561 1"/>
    </body>
    <body name="ent20" mocap="true" pos="4.3337 4.1193 1.0335" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.067 0.067 0.1335" rgba="0.303 0.5455 0.6785 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.067 0.067 0.1335" rgba="0.303 0.5455 0.6785 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.3187 1.8507 0.509" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.0535 0.0535 0.059" rgba="0.9354 0.8918 0.8327 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.0535 0.0535 0.059" rgba="0.9354 0.8918 0.8327 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.1033 0.3512 0.461" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.1645 0.1095 0.011" rgba="0.821 0.8827 0.838 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.1645 0.1095 0.011" rgba="0.821 0.8827 0.838 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.95 3.8577 0.9505" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.101 0.0605 0.0505" rgba="0.6483 0.7365 0.8841 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.101 0.0605 0.0505" rgba="0.6483 0.7365 0.8841 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.64 0.2273 1.273" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0365 0.0365 0.073" rgba="0.9293 0.8438 0.6949 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0365 0.0365 0.073" rgba="0.9293 0.8438 0.6949 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.3187 2.1493 0.4595" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.1445 0.0965 0.0095" rgba="0.7832 0.9159 0.8316 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.1445 0.0965 0.0095" rgba="0.7832 0.9159 0.8316 1"/>
    </body>
    <body name="ent26" mocap="true" pos="5.6277 1.55 0.6705" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0355 0.0355 0.0705" rgba="0.98 0.8749 0.6856 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0355 0.0355 0.0705" rgba="0.98 0.8749 0.6856 1"/>
    </body>
    <body name="ent27" mocap="true" pos="4.3337 3.8577 0.949" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.0975 0.0585 0.049" rgba="0.5317 0.8016 0.9034 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.0975 0.0585 0.049" rgba="0.5317 0.8016 0.9034 1"/>
    </body>
    <body name="ent28" mocap="true" pos="5.3833 1.55 0.653" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.1065 0.064 0.053" rgba="0.5684 0.7769 0.86 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.1065 0.064 0.053" rgba="0.5684 0.7769 0.86 1"/>
    </body>
    <body name="ent29" mocap="true" pos="3.7 0.6537 0.4605" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.16 0.107 0.0105" rgba="0.8923 0.8899 0.8663 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.16 0.107 0.0105" rgba="0.8923 0.8899 0.8663 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.5663 4.1193 0.921" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.117 0.085 0.021" rgba="0.6313 0.2213 0.2259 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.117 0.085 0.021" rgba="0.6313 0.2213 0.2259 1"/>
    </body>
    <body name="ent31" mocap="true" pos="2.16 0.0757 1.205" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.083 0.005 0.005" rgba="0.98 0.8225 0.1041 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.083 0.005 0.005" rgba="0.98 0.8225 0.1041 1"/>
    </body>
    <body name="ent32" mocap="true" pos="1.64 0.0757 1.3265" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.063 0.063 0.1265" rgba="0.3379 0.6027 0.6781 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.063 0.063 0.1265" rgba="0.3379 0.6027 0.6781 1"/>
    </body>
    <body name="ent33" mocap="true" pos="1.9 0.2273 1.252" euler="0 0 0">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.0475 0.0475 0.052" rgba="0.8925 0.8604 0.8419 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.0475 0.0475 0.052" rgba="0.8925 0.8604 0.8419 1"/>
    </body>
    <body name="ent34" mocap="true" pos="2.16 0.2273 1.246" euler="0 0 0">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.0925 0.0555 0.046" rgba="0.524 0.806 0.7972 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.0925 0.0555 0.046" rgba="0.524 0.806 0.7972 1"/>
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
    <text name="lacma.ent16" data="Box on=ent00 spot=5"/>
    <text name="lacma.ent17" data="RemoteControl on=ent02 spot=3"/>
    <text name="lacma.ent18" data="KeyChain on=ent02 spot=2"/>
    <text name="lacma.ent19" data="CreditCard on=ent06 spot=3"/>
    <text name="lacma.ent20" data="Vase on=ent06 spot=4"/>
    <text name="lacma.ent21" data="Mug on=ent02 spot=4"/>
    <text name="lacma.ent22" data="Newspaper on=ent00 spot=4"/>
    <text name="lacma.ent23" data="TissueBox on=ent06 spot=0"/>
    <text name="lacma.ent24" data="Candle on=ent05 spot=1"/>
    <text name="lacma.ent25" data="Newspaper on=ent02 spot=1"/>
    <text name="lacma.ent26" data="Candle on=ent03 spot=3"/>
    <text name="lacma.ent27" data="TissueBox on=ent06 spot=1"/>
    <text name="lacma.ent28" data="TissueBox on=ent03 spot=0"/>
    <text name="lacma.ent29" data="Newspaper on=ent00 spot=0"/>
    <text name="lacma.ent30" data="Book on=ent06 spot=5"/>
    <text name="lacma.ent31" data="Pencil on=ent05 spot=5"/>
    <text name="lacma.ent32" data="Vase on=ent05 spot=4"/>
    <text name="lacma.ent33" data="Mug on=ent05 spot=0"/>
    <text name="lacma.ent34" data="TissueBox on=ent05 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="4.75 1.25 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
