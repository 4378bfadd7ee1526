<mujoco model="bedroom_047">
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
    <light name="sun" directional="true" pos="2.125 2.375 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.125 2.375 0" size="0 0 0.05" rgba="0.6304 0.4893 0.3433 1"/>
    <geom name="wall_s" type="box" pos="2.125 -0.05 1.3" size="2.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.8818 0.8471 0.7787 1"/>
    <geom name="wall_n" type="box" pos="2.125 4.8 1.3" size="2.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.8818 0.8471 0.7787 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.375 1.3" size="0.05 2.375 1.3" contype="0" conaffinity="1" rgba="0.8818 0.8471 0.7787 1"/>
    <geom name="wall_e" type="box" pos="4.3 2.375 1.3" size="0.05 2.375 1.3" contype="0" conaffinity="1" rgba="0.8818 0.8471 0.7787 1"/>
    <geom name="ceiling" type="box" pos="2.125 2.375 2.65" size="2.225 2.475 0.05" group="1" rgba="0.9258 0.8895 0.8176 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="1.35 1.0865 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.8695 1.0365 0.3" rgba="0.8525 0.9095 0.9499 1"/>
      <geom name="ent00_v1" type="box" pos="0 -1.0365 0.5" size="0.8695 0.05 0.5" rgba="0.682 0.7276 0.7599 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.8695 1.0865 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="3.9075 3.1 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.6855 0.3425 0.025" rgba="0.5081 0.3143 0.2443 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.4113 0.2055 0.35" rgba="0.4065 0.2515 0.1954 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.6855 0.3425 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.231 3.6 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.508 0.231 0.43" rgba="0.4665 0.2983 0.1757 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.508 0.231 0.02" rgba="0.3732 0.2386 0.1406 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.508 0.231 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="3.05 0.224 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.224 0.224 0.025" rgba="0.6583 0.4043 0.2403 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1344 0.1344 0.275" rgba="0.5267 0.3234 0.1922 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.224 0.224 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.95 0.1755 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1755 0.1755 0.26" rgba="0.3196 0.2933 0.2761 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.158 0.158 0.015" rgba="0.2557 0.2347 0.2208 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1755 0.1755 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="3.765 1.6 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 0.1 0.225" size="0.485 0.385 0.225" rgba="0.6543 0.3185 0.3296 1"/>
      <geom name="ent05_v1" type="box" pos="0 -0.385 0.4" size="0.485 0.1 0.4" rgba="0.5234 0.2548 0.2637 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.4" size="0.485 0.485 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="3.95 4.4845 0" euler="0 0 3.1416">
      <geom name="ent06_v0" type="box" pos="0 0 0.575" size="0.2655 0.2655 0.025" rgba="0.6443 0.4599 0.361 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.275" size="0.1593 0.1593 0.275" rgba="0.5154 0.3679 0.2888 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.3" size="0.2655 0.2655 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.261 2.55 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.246 0.275" size="0.261 0.015 0.275" rgba="0.3401 0.4279 0.3253 1"/>
      <geom name="ent10_left" type="box" pos="-0.246 0 0.275" size="0.015 0.261 0.275" rgba="0.3401 0.4279 0.3253 1"/>
      <geom name="ent10_right" type="box" pos="0.246 0 0.275" size="0.015 0.261 0.275" rgba="0.3401 0.4279 0.3253 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.535" size="0.231 0.231 0.015" rgba="0.3401 0.4279 0.3253 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.231 0.231 0.015" rgba="0.3401 0.4279 0.3253 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.275" size="0.261 0.261 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.261 0.261 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.78" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.261 0.015 0.275" size="0.261 0.015 0.275" rgba="0.2891 0.3637 0.2765 1" mass="1"/>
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
    <body name="ent13" pos="2.85 4.53 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.205 0.35" size="0.242 0.015 0.35" rgba="0.6211 0.4579 0.2499 1"/>
      <geom name="ent13_left" type="box" pos="-0.227 0 0.35" size="0.015 0.22 0.35" rgba="0.6211 0.4579 0.2499 1"/>
      <geom name="ent13_right" type="box" pos="0.227 0 0.35" size="0.015 0.22 0.35" rgba="0.6211 0.4579 0.2499 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.212 0.19 0.015" rgba="0.6211 0.4579 0.2499 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.212 0.19 0.015" rgba="0.6211 0.4579 0.2499 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.242 0.22 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.235 0.35" size="0.242 0.015 0.35" rgba="0.5279 0.3892 0.2124 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.182 0.19 0.015" rgba="0.4348 0.3205 0.1749 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="1.2 4.4635 0" euler="0 0 3.1416">
      <geom name="ent14_back" type="box" pos="0 -0.2715 0.35" size="0.315 0.015 0.35" rgba="0.519 0.4849 0.2285 1"/>
      <geom name="ent14_left" type="box" pos="-0.3 0 0.35" size="0.015 0.2865 0.35" rgba="0.519 0.4849 0.2285 1"/>
      <geom name="ent14_right" type="box" pos="0.3 0 0.35" size="0.015 0.2865 0.35" rgba="0.519 0.4849 0.2285 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.285 0.2565 0.015" rgba="0.519 0.4849 0.2285 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.285 0.2565 0.015" rgba="0.519 0.4849 0.2285 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.315 0.2865 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.3015 0.35" size="0.315 0.015 0.35" rgba="0.4412 0.4122 0.1942 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.255 0.2565 0.015" rgba="0.3633 0.3395 0.1599 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="3.05 0.336 0.8285" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1115 0.1115 0.2285" rgba="0.8462 0.8982 0.528 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1115 0.1115 0.2285" rgba="0.8462 0.8982 0.528 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.7847 1.1365 0.62" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1105 0.08 0.02" rgba="0.6494 0.1735 0.1903 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1105 0.08 0.02" rgba="0.6494 0.1735 0.1903 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.1155 3.2613 0.9075" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0395 0.0745 0.0075" rgba="0.1472 0.1787 0.1942 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0395 0.0745 0.0075" rgba="0.1472 0.1787 0.1942 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.773 4.6173 0.6525" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0475 0.0475 0.0525" rgba="0.8327 0.8608 0.8311 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0475 0.0475 0.0525" rgba="0.8327 0.8608 0.8311 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.1155 3.9387 0.9545" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0655 0.0385 0.0545" rgba="0.846 0.2902 0.1712 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0655 0.0385 0.0545" rgba="0.846 0.2902 0.1712 1"/>
    </body>
    <body name="ent20" mocap="true" pos="4.0788 3.1 0.7555" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.0895 0.0055 0.0055" rgba="0.8733 0.8464 0.1597 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.0895 0.0055 0.0055" rgba="0.8733 0.8464 0.1597 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.7362 2.643 0.7545" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0565 0.0565 0.0045" rgba="0.9081 0.9108 0.8823 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0565 0.0565 0.0045" rgba="0.9081 0.9108 0.8823 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.9153 1.8275 0.616" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.1785 0.126 0.016" rgba="0.2868 0.3653 0.3925 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.1785 0.126 0.016" rgba="0.2868 0.3653 0.3925 1"/>
    </body>
    <body name="ent23" mocap="true" pos="4.0788 2.643 0.755" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.058 0.058 0.005" rgba="0.7708 0.867 0.8905 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.058 0.058 0.005" rgba="0.7708 0.867 0.8905 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.3465 3.9387 1.0185" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.057 0.057 0.1185" rgba="0.7035 0.7383 0.5679 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.057 0.057 0.1185" rgba="0.7035 0.7383 0.5679 1"/>
    </body>
    <body name="ent25" mocap="true" pos="3.7362 3.1 0.8665" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.056 0.056 0.1165" rgba="0.8079 0.7395 0.5734 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.056 0.056 0.1165" rgba="0.8079 0.7395 0.5734 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.1155 3.6 0.953" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.1055 0.0635 0.053" rgba="0.5904 0.8264 0.9297 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.1055 0.0635 0.053" rgba="0.5904 0.8264 0.9297 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.3465 3.6 1.0355" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.068 0.068 0.1355" rgba="0.2224 0.5734 0.5948 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.068 0.068 0.1355" rgba="0.2224 0.5734 0.5948 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.9007 0.112 0.6075" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0255 0.0255 0.0075" rgba="0.7721 0.6733 0.2708 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0255 0.0255 0.0075" rgba="0.7721 0.6733 0.2708 1"/>
    </body>
    <body name="ent29" mocap="true" pos="1.3275 4.4635 0.097" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.023 0.023 0.007" rgba="0.764 0.5247 0.1767 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.023 0.023 0.007" rgba="0.764 0.5247 0.1767 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.95 4.6173 0.606" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0765 0.006 0.006" rgba="0.174 0.1889 0.7244 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0765 0.006 0.006" rgba="0.174 0.1889 0.7244 1"/>
    </body>
    <body name="ent31" mocap="true" pos="3.7362 3.557 0.865" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.161 0.138 0.115" rgba="0.6799 0.6483 0.3435 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.161 0.138 0.115" rgba="0.6799 0.6483 0.3435 1"/>
    </body>
    <body name="ent32" mocap="true" pos="4.127 4.6173 0.6095" euler="0 0 3.1416">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.033 0.019 0.0095" rgba="0.7834 0.8265 0.3667 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.033 0.019 0.0095" rgba="0.7834 0.8265 0.3667 1"/>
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
    <text name="lacma.seed" data="47"/>
    <text name="lacma.size" data="4.25 4.75"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="ArmChair"/>
    <text name="lacma.ent06" data="SideTable"/>
    <text name="lacma.ent10" data="Safe"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent03 spot=0"/>
    <text name="lacma.ent16" data="Book on=ent00 spot=3"/>
    <text name="lacma.ent17" data="CellPhone on=ent02 spot=5"/>
    <text name="lacma.ent18" data="Mug on=ent06 spot=5"/>
    <text name="lacma.ent19" data="AlarmClock on=ent02 spot=4"/>
    <text name="lacma.ent20" data="Pencil on=ent01 spot=3"/>
    <text name="lacma.ent21" data="CD on=ent01 spot=1"/>
    <text name="lacma.ent22" data="Laptop on=ent00 spot=0"/>
    <text name="lacma.ent23" data="CD on=ent01 spot=4"/>
    <text name="lacma.ent24" data="Statue on=ent02 spot=1"/>
    <text name="lacma.ent25" data="Statue on=ent01 spot=0"/>
    <text name="lacma.ent26" data="TissueBox on=ent02 spot=3"/>
    <text name="lacma.ent27" data="Vase on=ent02 spot=0"/>
    <text name="lacma.ent28" data="Watch on=ent03 spot=4"/>
    <text name="lacma.ent29" data="Watch on=ent14 spot=2"/>
    <text name="lacma.ent30" data="Pen on=ent06 spot=3"/>
    <text name="lacma.ent31" data="Box on=ent01 spot=2"/>
    <text name="lacma.ent32" data="KeyChain on=ent06 spot=4"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.75 3.25 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
