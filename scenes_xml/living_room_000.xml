<mujoco model="living_room_000">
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
    <light name="sun" directional="true" pos="2.75 2.5 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.75 2.5 0" size="0 0 0.05" rgba="0.5774 0.3825 0.2466 1"/>
    <geom name="wall_s" type="box" pos="2.75 -0.05 1.3" size="2.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8977 0.791 0.812 1"/>
    <geom name="wall_n" type="box" pos="2.75 5.05 1.3" size="2.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8977 0.791 0.812 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.5 1.3" size="0.05 2.5 1.3" contype="0" conaffinity="1" rgba="0.8977 0.791 0.812 1"/>
    <geom name="wall_e" type="box" pos="5.55 2.5 1.3" size="0.05 2.5 1.3" contype="0" conaffinity="1" rgba="0.8977 0.791 0.812 1"/>
    <geom name="ceiling" type="box" pos="2.75 2.5 2.65" size="2.85 2.6 0.05" group="1" rgba="0.9426 0.8306 0.8526 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.476 1.4 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="1.058 0.376 0.225" rgba="0.2523 0.4615 0.6288 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.376 0.4" size="1.058 0.1 0.4" rgba="0.2018 0.3692 0.503 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="1.058 0.476 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="2.8 4.7515 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.7735 0.2485 0.255" rgba="0.265 0.3079 0.2701 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.7735 0.2485 0.02" rgba="0.212 0.2464 0.2161 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.7735 0.2485 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3.3 2.05 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.559 0.3355 0.025" rgba="0.4537 0.2546 0.1161 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.3354 0.2013 0.2" rgba="0.3629 0.2037 0.0929 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.559 0.3355 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="4.4 4.7845 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2155 0.2155 0.025" rgba="0.5816 0.5258 0.3147 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1293 0.1293 0.275" rgba="0.4653 0.4206 0.2518 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2155 0.2155 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="5.341 1.2 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.409 0.159 0.58" rgba="0.6666 0.488 0.3432 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.409 0.159 0.02" rgba="0.5333 0.3904 0.2745 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.409 0.159 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="2.5 0.154 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.154 0.154 0.26" rgba="0.2982 0.3692 0.3006 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1386 0.1386 0.015" rgba="0.2385 0.2954 0.2405 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.154 0.154 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3.05 0.233 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.218 0.425" size="0.2795 0.015 0.425" rgba="0.564 0.4892 0.3871 1"/>
      <geom name="ent10_left" type="box" pos="-0.2645 0 0.425" size="0.015 0.233 0.425" rgba="0.564 0.4892 0.3871 1"/>
      <geom name="ent10_right" type="box" pos="0.2645 0 0.425" size="0.015 0.233 0.425" rgba="0.564 0.4892 0.3871 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2495 0.203 0.015" rgba="0.564 0.4892 0.3871 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2495 0.203 0.015" rgba="0.564 0.4892 0.3871 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.2795 0.233 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2795 0.233 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.03" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2795 0.015 0.425" size="0.2795 0.015 0.425" rgba="0.4794 0.4158 0.329 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="0.26 4.55 0" euler="0 0 -1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.245 0.275" size="0.26 0.015 0.275" rgba="0.3793 0.3427 0.35 1"/>
      <geom name="ent11_left" type="box" pos="-0.245 0 0.275" size="0.015 0.26 0.275" rgba="0.3793 0.3427 0.35 1"/>
      <geom name="ent11_right" type="box" pos="0.245 0 0.275" size="0.015 0.26 0.275" rgba="0.3793 0.3427 0.35 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.535" size="0.23 0.23 0.015" rgba="0.3793 0.3427 0.35 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.23 0.23 0.015" rgba="0.3793 0.3427 0.35 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.275" size="0.26 0.26 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.26 0.26 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.76" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.26 0.015 0.275" size="0.26 0.015 0.275" rgba="0.3224 0.2913 0.2975 1" mass="1"/>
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
    <body name="ent13" pos="0.2385 3.7 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2235 0.35" size="0.2625 0.015 0.35" rgba="0.5209 0.4879 0.2953 1"/>
      <geom name="ent13_left" type="box" pos="-0.2475 0 0.35" size="0.015 0.2385 0.35" rgba="0.5209 0.4879 0.2953 1"/>
      <geom name="ent13_right" type="box" pos="0.2475 0 0.35" size="0.015 0.2385 0.35" rgba="0.5209 0.4879 0.2953 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2325 0.2085 0.015" rgba="0.5209 0.4879 0.2953 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2325 0.2085 0.015" rgba="0.5209 0.4879 0.2953 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2625 0.2385 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2535 0.35" size="0.2625 0.015 0.35" rgba="0.4428 0.4147 0.251 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2025 0.2085 0.015" rgba="0.3646 0.3415 0.2067 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="5.2485 0.2515 0.83" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1815 0.1815 0.83" rgba="0.7767 0.7674 0.7183 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1815 0.1815 0.83" rgba="0.7767 0.7674 0.7183 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.764 2.1053 0.582" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.185 0.1585 0.132" rgba="0.7175 0.5216 0.4524 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.185 0.1585 0.132" rgba="0.7175 0.5216 0.4524 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.764 1.4 0.4615" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.023 0.083 0.0115" rgba="0.0492 0.1971 0.1313 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.023 0.083 0.0115" rgba="0.0492 0.1971 0.1313 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.1868 4.7515 0.5595" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0335 0.0195 0.0095" rgba="0.8323 0.7286 0.3038 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0335 0.0195 0.0095" rgba="0.8323 0.7286 0.3038 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.3775 3.5987 0.0945" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0385 0.025 0.0045" rgba="0.1437 0.4536 0.7905 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0385 0.025 0.0045" rgba="0.1437 0.4536 0.7905 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.3 2.2178 0.5845" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.067 0.067 0.1345" rgba="0.2657 0.6655 0.6739 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.067 0.067 0.1345" rgba="0.2657 0.6655 0.6739 1"/>
    </body>
    <body name="ent21" mocap="true" pos="4.2923 4.7845 0.7275" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.064 0.064 0.1275" rgba="0.2534 0.6101 0.6433 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.064 0.064 0.1275" rgba="0.2534 0.6101 0.6433 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.6727 1.8822 0.4635" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.155 0.1095 0.0135" rgba="0.3431 0.377 0.4445 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.155 0.1095 0.0135" rgba="0.3431 0.377 0.4445 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.764 0.6947 0.584" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.188 0.161 0.134" rgba="0.797 0.5284 0.4763 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.188 0.161 0.134" rgba="0.797 0.5284 0.4763 1"/>
    </body>
    <body name="ent24" mocap="true" pos="5.4205 1.4727 1.2075" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.041 0.0765 0.0075" rgba="0.0608 0.1193 0.1017 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.041 0.0765 0.0075" rgba="0.0608 0.1193 0.1017 1"/>
    </body>
    <body name="ent25" mocap="true" pos="4.5077 4.6408 0.606" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.074 0.006 0.006" rgba="0.1487 0.2518 0.7075 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.074 0.006 0.006" rgba="0.1487 0.2518 0.7075 1"/>
    </body>
    <body name="ent26" mocap="true" pos="5.2615 1.2 1.2065" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.0795 0.0065 0.0065" rgba="0.1759 0.2168 0.7748 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.0795 0.0065 0.0065" rgba="0.1759 0.2168 0.7748 1"/>
    </body>
    <body name="ent27" mocap="true" pos="4.2923 4.6408 0.6635" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.032 0.032 0.0635" rgba="0.98 0.9095 0.7842 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.032 0.032 0.0635" rgba="0.98 0.9095 0.7842 1"/>
    </body>
    <body name="ent28" mocap="true" pos="5.2615 0.9273 1.2055" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0705 0.0055 0.0055" rgba="0.0663 0.1369 0.6205 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0705 0.0055 0.0055" rgba="0.0663 0.1369 0.6205 1"/>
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
    <text name="lacma.room_type" data="living_room"/>
    <text name="lacma.seed" data="0"/>
    <text name="lacma.size" data="5.5 5"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent11" data="Safe"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent00 spot=1"/>
    <text name="lacma.ent17" data="RemoteControl on=ent00 spot=0"/>
    <text name="lacma.ent18" data="KeyChain on=ent01 spot=2"/>
    <text name="lacma.ent19" data="CreditCard on=ent13 spot=1"/>
    <text name="lacma.ent20" data="Vase on=ent02 spot=0"/>
    <text name="lacma.ent21" data="Vase on=ent03 spot=3"/>
    <text name="lacma.ent22" data="Laptop on=ent02 spot=5"/>
    <text name="lacma.ent23" data="Box on=ent00 spot=2"/>
    <text name="lacma.ent24" data="CellPhone on=ent04 spot=5"/>
    <text name="lacma.ent25" data="Pen on=ent03 spot=0"/>
    <text name="lacma.ent26" data="Pen on=ent04 spot=0"/>
    <text name="lacma.ent27" data="Candle on=ent03 spot=1"/>
    <text name="lacma.ent28" data="Pen on=ent04 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="3.25 0.75 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
