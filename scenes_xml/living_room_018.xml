<mujoco model="living_room_018">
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
    <light name="sun" directional="true" pos="2.25 2.5 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.25 2.5 0" size="0 0 0.05" rgba="0.5628 0.4755 0.2797 1"/>
    <geom name="wall_s" type="box" pos="2.25 -0.05 1.3" size="2.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.8925 0.8325 0.7444 1"/>
    <geom name="wall_n" type="box" pos="2.25 5.05 1.3" size="2.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.8925 0.8325 0.7444 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.5 1.3" size="0.05 2.5 1.3" contype="0" conaffinity="1" rgba="0.8925 0.8325 0.7444 1"/>
    <geom name="wall_e" type="box" pos="4.55 2.5 1.3" size="0.05 2.5 1.3" contype="0" conaffinity="1" rgba="0.8925 0.8325 0.7444 1"/>
    <geom name="ceiling" type="box" pos="2.25 2.5 2.65" size="2.35 2.6 0.05" group="1" rgba="0.9371 0.8741 0.7817 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="4.064 2.6 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="0.969 0.336 0.225" rgba="0.3253 0.4365 0.662 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.336 0.4" size="0.969 0.1 0.4" rgba="0.2603 0.3492 0.5296 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="0.969 0.436 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.2155 3 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.6705 0.2155 0.255" rgba="0.3119 0.2395 0.3285 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.6705 0.2155 0.02" rgba="0.2495 0.1916 0.2628 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.6705 0.2155 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.85 1.6 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.428 0.257 0.025" rgba="0.4078 0.2258 0.1041 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.2568 0.1542 0.2" rgba="0.3263 0.1807 0.0833 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.428 0.257 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="1.1 4.7495 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2505 0.2505 0.025" rgba="0.5777 0.4792 0.3369 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1503 0.1503 0.275" rgba="0.4621 0.3834 0.2695 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2505 0.2505 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.95 4.7455 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.43" size="0.5595 0.2545 0.43" rgba="0.4292 0.3016 0.2465 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.88" size="0.5595 0.2545 0.02" rgba="0.3434 0.2413 0.1972 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.45" size="0.5595 0.2545 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="4.3035 0.85 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1965 0.1965 0.26" rgba="0.2295 0.3475 0.345 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1769 0.1769 0.015" rgba="0.1836 0.278 0.276 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1965 0.1965 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="1.05 0.2515 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.575" size="0.2515 0.2515 0.025" rgba="0.6181 0.4604 0.2628 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.275" size="0.1509 0.1509 0.275" rgba="0.4944 0.3684 0.2102 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.3" size="0.2515 0.2515 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="1.95 3.15 0" euler="0 0 0">
      <geom name="ent07_v0" type="box" pos="0 0 0.19" size="0.2735 0.2735 0.19" rgba="0.5497 0.3579 0.5568 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.4" size="0.2735 0.2735 0.02" rgba="0.4398 0.2863 0.4454 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.21" size="0.2735 0.2735 0.21" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.2585 4.65 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.2435 0.425" size="0.3105 0.015 0.425" rgba="0.6315 0.5637 0.3325 1"/>
      <geom name="ent10_left" type="box" pos="-0.2955 0 0.425" size="0.015 0.2585 0.425" rgba="0.6315 0.5637 0.3325 1"/>
      <geom name="ent10_right" type="box" pos="0.2955 0 0.425" size="0.015 0.2585 0.425" rgba="0.6315 0.5637 0.3325 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2805 0.2285 0.015" rgba="0.6315 0.5637 0.3325 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2805 0.2285 0.015" rgba="0.6315 0.5637 0.3325 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.3105 0.2585 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3105 0.2585 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3105 0.015 0.425" size="0.3105 0.015 0.425" rgba="0.5367 0.4791 0.2826 1"/>
      </body>
    </body>
    <body name="ent11" pos="0.247 0.55 0" euler="0 0 -1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.232 0.275" size="0.247 0.015 0.275" rgba="0.3523 0.3009 0.4368 1"/>
      <geom name="ent11_left" type="box" pos="-0.232 0 0.275" size="0.015 0.247 0.275" rgba="0.3523 0.3009 0.4368 1"/>
      <geom name="ent11_right" type="box" pos="0.232 0 0.275" size="0.015 0.247 0.275" rgba="0.3523 0.3009 0.4368 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.535" size="0.217 0.217 0.015" rgba="0.3523 0.3009 0.4368 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.217 0.217 0.015" rgba="0.3523 0.3009 0.4368 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.275" size="0.247 0.247 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.247 0.247 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.247 0.015 0.275" size="0.247 0.015 0.275" rgba="0.2995 0.2557 0.3713 1"/>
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
    <body name="ent13" pos="2.2 0.246 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.231 0.35" size="0.2705 0.015 0.35" rgba="0.6069 0.4755 0.3091 1"/>
      <geom name="ent13_left" type="box" pos="-0.2555 0 0.35" size="0.015 0.246 0.35" rgba="0.6069 0.4755 0.3091 1"/>
      <geom name="ent13_right" type="box" pos="0.2555 0 0.35" size="0.015 0.246 0.35" rgba="0.6069 0.4755 0.3091 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2405 0.216 0.015" rgba="0.6069 0.4755 0.3091 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2405 0.216 0.015" rgba="0.6069 0.4755 0.3091 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2705 0.246 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.261 0.35" size="0.2705 0.015 0.35" rgba="0.5159 0.4042 0.2628 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2105 0.216 0.015" rgba="0.4248 0.3328 0.2164 1"/>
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
    <body name="ent15" mocap="true" pos="4.267 0.233 0.7445" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.163 0.163 0.7445" rgba="0.9198 0.8391 0.6584 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.163 0.163 0.7445" rgba="0.9198 0.8391 0.6584 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.542 1.737 0.5725" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1715 0.147 0.1225" rgba="0.6849 0.6303 0.4394 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1715 0.147 0.1225" rgba="0.6849 0.6303 0.4394 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.05 0.12 0.612" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0245 0.0875 0.012" rgba="0.0985 0.0897 0.2186 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0245 0.0875 0.012" rgba="0.0985 0.0897 0.2186 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.344 0.55 0.04" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0355 0.0205 0.01" rgba="0.8445 0.8188 0.2474 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0355 0.0205 0.01" rgba="0.8445 0.8188 0.2474 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.9185 0.383 0.6045" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.039 0.025 0.0045" rgba="0.1939 0.5797 0.7916 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.039 0.025 0.0045" rgba="0.1939 0.5797 0.7916 1"/>
    </body>
    <body name="ent20" mocap="true" pos="1.1815 0.12 0.7275" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0635 0.0635 0.1275" rgba="0.2817 0.6328 0.5621 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0635 0.0635 0.1275" rgba="0.2817 0.6328 0.5621 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.9185 0.12 0.6065" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.0785 0.0065 0.0065" rgba="0.0445 0.1906 0.6472 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.0785 0.0065 0.0065" rgba="0.0445 0.1906 0.6472 1"/>
    </body>
    <body name="ent22" mocap="true" pos="4.28 2.6 0.5875" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.1925 0.165 0.1375" rgba="0.8083 0.6586 0.4515 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.1925 0.165 0.1375" rgba="0.8083 0.6586 0.4515 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.12 3.5505 0.555" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.041 0.0265 0.005" rgba="0.264 0.5323 0.8304 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.041 0.0265 0.005" rgba="0.264 0.5323 0.8304 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.542 1.463 0.524" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.037 0.037 0.074" rgba="0.9596 0.835 0.7968 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.074" rgba="0.9596 0.835 0.7968 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.9695 4.619 0.6055" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0925 0.0055 0.0055" rgba="0.9346 0.7546 0.1238 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0925 0.0055 0.0055" rgba="0.9346 0.7546 0.1238 1"/>
    </body>
    <body name="ent26" mocap="true" pos="1.85 1.737 0.576" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.0605 0.0605 0.126" rgba="0.8192 0.6522 0.5988 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.0605 0.0605 0.126" rgba="0.8192 0.6522 0.5988 1"/>
    </body>
    <body name="ent27" mocap="true" pos="4.28 1.751 0.5045" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.205 0.1595 0.0545" rgba="0.9445 0.7734 0.6683 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.205 0.1595 0.0545" rgba="0.9445 0.7734 0.6683 1"/>
    </body>
    <body name="ent28" mocap="true" pos="1.85 1.463 0.5775" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0615 0.0615 0.1275" rgba="0.692 0.7697 0.6016 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0615 0.0615 0.1275" rgba="0.692 0.7697 0.6016 1"/>
    </body>
    <body name="ent29" mocap="true" pos="1.1 4.619 0.618" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.1 0.073 0.018" rgba="0.5762 0.2378 0.2523 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.1 0.073 0.018" rgba="0.5762 0.2378 0.2523 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.311 3.5505 0.5575" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0395 0.074 0.0075" rgba="0.1314 0.1311 0.1586 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0395 0.074 0.0075" rgba="0.1314 0.1311 0.1586 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.15 0.453 0.0375" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.026 0.026 0.0075" rgba="0.6857 0.6291 0.2165 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.026 0.026 0.0075" rgba="0.6857 0.6291 0.2165 1"/>
    </body>
    <body name="ent32" mocap="true" pos="1.2305 4.88 0.6545" euler="0 0 3.1416">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.109 0.0655 0.0545" rgba="0.6337 0.8144 0.7944 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.109 0.0655 0.0545" rgba="0.6337 0.8144 0.7944 1"/>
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
    <text name="lacma.seed" data="18"/>
    <text name="lacma.size" data="4.5 5"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Dresser"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="SideTable"/>
    <text name="lacma.ent07" data="Ottoman"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent11" data="Safe"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent02 spot=1"/>
    <text name="lacma.ent17" data="RemoteControl on=ent06 spot=3"/>
    <text name="lacma.ent18" data="KeyChain on=ent11 spot=0"/>
    <text name="lacma.ent19" data="CreditCard on=ent06 spot=1"/>
    <text name="lacma.ent20" data="Vase on=ent06 spot=5"/>
    <text name="lacma.ent21" data="Pen on=ent06 spot=4"/>
    <text name="lacma.ent22" data="Box on=ent00 spot=3"/>
    <text name="lacma.ent23" data="CreditCard on=ent01 spot=4"/>
    <text name="lacma.ent24" data="Candle on=ent02 spot=4"/>
    <text name="lacma.ent25" data="Pencil on=ent03 spot=2"/>
    <text name="lacma.ent26" data="Statue on=ent02 spot=0"/>
    <text name="lacma.ent27" data="Pillow on=ent00 spot=4"/>
    <text name="lacma.ent28" data="Statue on=ent02 spot=3"/>
    <text name="lacma.ent29" data="Book on=ent03 spot=0"/>
    <text name="lacma.ent30" data="CellPhone on=ent01 spot=1"/>
    <text name="lacma.ent31" data="Watch on=ent11 spot=5"/>
    <text name="lacma.ent32" data="TissueBox on=ent03 spot=4"/>
  </custom>
  <keyframe>
    <key name="start" qpos="0.25 1.75 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
