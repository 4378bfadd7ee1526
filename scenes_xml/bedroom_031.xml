<mujoco model="bedroom_031">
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
    <light name="sun" directional="true" pos="2.375 2.75 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.375 2.75 0" size="0 0 0.05" rgba="0.6138 0.5295 0.3602 1"/>
    <geom name="wall_s" type="box" pos="2.375 -0.05 1.3" size="2.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.8605 0.8313 0.8548 1"/>
    <geom name="wall_n" type="box" pos="2.375 5.55 1.3" size="2.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.8605 0.8313 0.8548 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.75 1.3" size="0.05 2.75 1.3" contype="0" conaffinity="1" rgba="0.8605 0.8313 0.8548 1"/>
    <geom name="wall_e" type="box" pos="4.8 2.75 1.3" size="0.05 2.75 1.3" contype="0" conaffinity="1" rgba="0.8605 0.8313 0.8548 1"/>
    <geom name="ceiling" type="box" pos="2.375 2.75 2.65" size="2.475 2.85 0.05" group="1" rgba="0.9036 0.8729 0.8976 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.9 0.9475 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.758 0.8975 0.3" rgba="0.9297 0.9058 0.9584 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.8975 0.5" size="0.758 0.05 0.5" rgba="0.7437 0.7247 0.7667 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.758 0.9475 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="4.455 3.6 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.59 0.295 0.025" rgba="0.5636 0.3745 0.1803 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.354 0.177 0.35" rgba="0.4509 0.2996 0.1442 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.59 0.295 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.2485 3.45 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.5465 0.2485 0.43" rgba="0.3905 0.3511 0.1852 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.5465 0.2485 0.02" rgba="0.3124 0.2809 0.1481 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.5465 0.2485 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="3.9 5.2785 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2215 0.2215 0.025" rgba="0.5552 0.4997 0.2776 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1329 0.1329 0.275" rgba="0.4442 0.3997 0.2221 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2215 0.2215 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="4.5675 1.3 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.469 0.1825 0.58" rgba="0.5959 0.56 0.4483 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.469 0.1825 0.02" rgba="0.4767 0.448 0.3586 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.469 0.1825 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.9 5.327 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.173 0.173 0.26" rgba="0.3453 0.3287 0.2555 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1557 0.1557 0.015" rgba="0.2762 0.263 0.2044 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.173 0.173 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.3785 0.85 0" euler="0 0 -1.5708">
      <geom name="ent06_v0" type="box" pos="0 0.1 0.225" size="0.3785 0.2785 0.225" rgba="0.5812 0.3153 0.3776 1"/>
      <geom name="ent06_v1" type="box" pos="0 -0.2785 0.4" size="0.3785 0.1 0.4" rgba="0.465 0.2522 0.3021 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.4" size="0.3785 0.3785 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="2.75 5.2695 0" euler="0 0 3.1416">
      <geom name="ent07_v0" type="box" pos="0 0 0.575" size="0.2305 0.2305 0.025" rgba="0.6654 0.4272 0.3709 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.275" size="0.1383 0.1383 0.275" rgba="0.5323 0.3417 0.2968 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.3" size="0.2305 0.2305 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="1.65 5.2775 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.2075 0.425" size="0.267 0.015 0.425" rgba="0.6071 0.4801 0.4342 1"/>
      <geom name="ent10_left" type="box" pos="-0.252 0 0.425" size="0.015 0.2225 0.425" rgba="0.6071 0.4801 0.4342 1"/>
      <geom name="ent10_right" type="box" pos="0.252 0 0.425" size="0.015 0.2225 0.425" rgba="0.6071 0.4801 0.4342 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.237 0.1925 0.015" rgba="0.6071 0.4801 0.4342 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.237 0.1925 0.015" rgba="0.6071 0.4801 0.4342 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.267 0.2225 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.267 0.2225 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.86" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.267 0.015 0.425" size="0.267 0.015 0.425" rgba="0.516 0.4081 0.3691 1" mass="1"/>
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
    <body name="ent13" pos="1.45 0.271 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.256 0.35" size="0.298 0.015 0.35" rgba="0.577 0.481 0.2774 1"/>
      <geom name="ent13_left" type="box" pos="-0.283 0 0.35" size="0.015 0.271 0.35" rgba="0.577 0.481 0.2774 1"/>
      <geom name="ent13_right" type="box" pos="0.283 0 0.35" size="0.015 0.271 0.35" rgba="0.577 0.481 0.2774 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.268 0.241 0.015" rgba="0.577 0.481 0.2774 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.268 0.241 0.015" rgba="0.577 0.481 0.2774 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.298 0.271 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.286 0.35" size="0.298 0.015 0.35" rgba="0.4904 0.4088 0.2358 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.238 0.241 0.015" rgba="0.4039 0.3367 0.1942 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.3728 3.8143 1.1275" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1115 0.1115 0.2275" rgba="0.8985 0.7881 0.6574 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1115 0.1115 0.2275" rgba="0.8985 0.7881 0.6574 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.1242 3.0857 0.92" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1105 0.0805 0.02" rgba="0.5734 0.1754 0.2993 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1105 0.0805 0.02" rgba="0.5734 0.1754 0.2993 1"/>
    </body>
    <body name="ent17" mocap="true" pos="3.279 1.5958 0.6075" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.04 0.0755 0.0075" rgba="0.0739 0.1588 0.1104 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.04 0.0755 0.0075" rgba="0.0739 0.1588 0.1104 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.6348 5.1158 0.652" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0475 0.0475 0.052" rgba="0.9249 0.9282 0.7925 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0475 0.0475 0.052" rgba="0.9249 0.9282 0.7925 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.1242 3.8143 0.952" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0625 0.0365 0.052" rgba="0.8772 0.2915 0.2416 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0625 0.0365 0.052" rgba="0.8772 0.2915 0.2416 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.7893 5.1308 0.6045" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.0805 0.0045 0.0045" rgba="0.98 0.8219 0.1447 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.0805 0.0045 0.0045" rgba="0.98 0.8219 0.1447 1"/>
    </body>
    <body name="ent21" mocap="true" pos="4.6025 3.2067 0.7545" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0565 0.0565 0.0045" rgba="0.8979 0.8357 0.9276 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0565 0.0565 0.0045" rgba="0.8979 0.8357 0.9276 1"/>
    </body>
    <body name="ent22" mocap="true" pos="4.3075 3.2067 0.8" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.06 0.035 0.05" rgba="0.7522 0.3769 0.1428 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.06 0.035 0.05" rgba="0.7522 0.3769 0.1428 1"/>
    </body>
    <body name="ent23" mocap="true" pos="4.6025 3.9933 0.765" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.1685 0.119 0.015" rgba="0.3458 0.3265 0.4044 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.1685 0.119 0.015" rgba="0.3458 0.3265 0.4044 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.65 5.1813 0.0625" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.084 0.084 0.0325" rgba="0.3314 0.5403 0.8721 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.084 0.084 0.0325" rgba="0.3314 0.5403 0.8721 1"/>
    </body>
    <body name="ent25" mocap="true" pos="4.3075 3.6 0.755" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0595 0.0595 0.005" rgba="0.9262 0.9108 0.9184 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0595 0.0595 0.005" rgba="0.9262 0.9108 0.9184 1"/>
    </body>
    <body name="ent26" mocap="true" pos="2.521 0.9975 0.621" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.114 0.083 0.021" rgba="0.5247 0.2103 0.1942 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.114 0.083 0.021" rgba="0.5247 0.2103 0.1942 1"/>
    </body>
    <body name="ent27" mocap="true" pos="3.7893 5.4262 0.6075" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0255 0.0255 0.0075" rgba="0.6431 0.59 0.2068 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0255 0.0255 0.0075" rgba="0.6431 0.59 0.2068 1"/>
    </body>
    <body name="ent28" mocap="true" pos="4.3075 3.9933 0.756" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.076 0.006 0.006" rgba="0.0235 0.1615 0.6498 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.076 0.006 0.006" rgba="0.0235 0.1615 0.6498 1"/>
    </body>
    <body name="ent29" mocap="true" pos="3.279 0.9975 0.6105" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0365 0.0205 0.0105" rgba="0.8561 0.7599 0.3185 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0365 0.0205 0.0105" rgba="0.8561 0.7599 0.3185 1"/>
    </body>
    <body name="ent30" mocap="true" pos="4.6025 3.6 0.7555" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0695 0.0055 0.0055" rgba="0.033 0.233 0.7603 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0695 0.0055 0.0055" rgba="0.033 0.233 0.7603 1"/>
    </body>
    <body name="ent31" mocap="true" pos="4.6588 1.3 1.21" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.0355 0.0205 0.01" rgba="0.8084 0.7061 0.3386 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.0355 0.0205 0.01" rgba="0.8084 0.7061 0.3386 1"/>
    </body>
    <body name="ent32" mocap="true" pos="4.4762 0.9873 1.252" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.104 0.0625 0.052" rgba="0.5589 0.8169 0.8911 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.104 0.0625 0.052" rgba="0.5589 0.8169 0.8911 1"/>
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
    <text name="lacma.seed" data="31"/>
    <text name="lacma.size" data="4.75 5.5"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="ArmChair"/>
    <text name="lacma.ent07" data="SideTable"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent02 spot=1"/>
    <text name="lacma.ent16" data="Book on=ent02 spot=5"/>
    <text name="lacma.ent17" data="CellPhone on=ent00 spot=1"/>
    <text name="lacma.ent18" data="Mug on=ent07 spot=1"/>
    <text name="lacma.ent19" data="AlarmClock on=ent02 spot=4"/>
    <text name="lacma.ent20" data="Pencil on=ent03 spot=1"/>
    <text name="lacma.ent21" data="CD on=ent01 spot=4"/>
    <text name="lacma.ent22" data="AlarmClock on=ent01 spot=1"/>
    <text name="lacma.ent23" data="Laptop on=ent01 spot=5"/>
    <text name="lacma.ent24" data="Bowl on=ent10 spot=0"/>
    <text name="lacma.ent25" data="CD on=ent01 spot=0"/>
    <text name="lacma.ent26" data="Book on=ent00 spot=2"/>
    <text name="lacma.ent27" data="Watch on=ent03 spot=5"/>
    <text name="lacma.ent28" data="Pen on=ent01 spot=2"/>
    <text name="lacma.ent29" data="KeyChain on=ent00 spot=3"/>
    <text name="lacma.ent30" data="Pen on=ent01 spot=3"/>
    <text name="lacma.ent31" data="KeyChain on=ent04 spot=3"/>
    <text name="lacma.ent32" data="TissueBox on=ent04 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="4.25 0.25 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
