<mujoco model="living_room_019">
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
    <light name="sun" directional="true" pos="3.25 2.625 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.25 2.625 0" size="0 0 0.05" rgba="0.5383 0.4117 0.3275 1"/>
    <geom name="wall_s" type="box" pos="3.25 -0.05 1.3" size="3.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.8867 0.8772 0.7896 1"/>
    <geom name="wall_n" type="box" pos="3.25 5.3 1.3" size="3.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.8867 0.8772 0.7896 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.625 1.3" size="0.05 2.625 1.3" contype="0" conaffinity="1" rgba="0.8867 0.8772 0.7896 1"/>
    <geom name="wall_e" type="box" pos="6.55 2.625 1.3" size="0.05 2.625 1.3" contype="0" conaffinity="1" rgba="0.8867 0.8772 0.7896 1"/>
    <geom name="ceiling" type="box" pos="3.25 2.625 2.65" size="3.35 2.725 0.05" group="1" rgba="0.9311 0.921 0.8291 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="5.4 0.428 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="0.951 0.328 0.225" rgba="0.3039 0.3698 0.541 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.328 0.4" size="0.951 0.1 0.4" rgba="0.2431 0.2958 0.4328 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="0.951 0.428 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="3.55 0.257 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.8005 0.257 0.255" rgba="0.2469 0.2168 0.3361 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.8005 0.257 0.02" rgba="0.1976 0.1734 0.2689 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.8005 0.257 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="4.5 3.15 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.543 0.3255 0.025" rgba="0.3737 0.2905 0.1838 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.3258 0.1953 0.2" rgba="0.299 0.2324 0.147 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.543 0.3255 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.231 2.2 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.231 0.231 0.025" rgba="0.6783 0.4107 0.2745 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1386 0.1386 0.275" rgba="0.5426 0.3285 0.2196 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.231 0.231 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.401 1.1 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0.1 0.225" size="0.401 0.301 0.225" rgba="0.565 0.3329 0.3785 1"/>
      <geom name="ent04_v1" type="box" pos="0 -0.301 0.4" size="0.401 0.1 0.4" rgba="0.452 0.2663 0.3028 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.4" size="0.401 0.401 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="6.3085 4.25 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1915 0.1915 0.26" rgba="0.3628 0.3887 0.3014 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1724 0.1724 0.015" rgba="0.2902 0.311 0.2411 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1915 0.1915 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="2.2 4.989 0" euler="0 0 3.1416">
      <geom name="ent06_v0" type="box" pos="0 0 0.575" size="0.261 0.261 0.025" rgba="0.5535 0.5148 0.2406 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.275" size="0.1566 0.1566 0.275" rgba="0.4428 0.4118 0.1924 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.3" size="0.261 0.261 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.2795 4.5 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.2645 0.425" size="0.3355 0.015 0.425" rgba="0.613 0.4325 0.3434 1"/>
      <geom name="ent10_left" type="box" pos="-0.3205 0 0.425" size="0.015 0.2795 0.425" rgba="0.613 0.4325 0.3434 1"/>
      <geom name="ent10_right" type="box" pos="0.3205 0 0.425" size="0.015 0.2795 0.425" rgba="0.613 0.4325 0.3434 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.3055 0.2495 0.015" rgba="0.613 0.4325 0.3434 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.3055 0.2495 0.015" rgba="0.613 0.4325 0.3434 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.3355 0.2795 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3355 0.2795 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.9" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3355 0.015 0.425" size="0.3355 0.015 0.425" rgba="0.521 0.3676 0.2919 1" mass="1"/>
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
    <body name="ent13" pos="6.2405 2.1 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2445 0.35" size="0.2855 0.015 0.35" rgba="0.6222 0.4122 0.3515 1"/>
      <geom name="ent13_left" type="box" pos="-0.2705 0 0.35" size="0.015 0.2595 0.35" rgba="0.6222 0.4122 0.3515 1"/>
      <geom name="ent13_right" type="box" pos="0.2705 0 0.35" size="0.015 0.2595 0.35" rgba="0.6222 0.4122 0.3515 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2555 0.2295 0.015" rgba="0.6222 0.4122 0.3515 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2555 0.2295 0.015" rgba="0.6222 0.4122 0.3515 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2855 0.2595 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2745 0.35" size="0.2855 0.015 0.35" rgba="0.5289 0.3504 0.2988 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2255 0.2295 0.015" rgba="0.4356 0.2885 0.2461 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.2345 0.2345 0.751" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1645 0.1645 0.751" rgba="0.7709 0.797 0.7294 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1645 0.1645 0.751" rgba="0.7709 0.797 0.7294 1"/>
    </body>
    <body name="ent16" mocap="true" pos="4.766 0.364 0.582" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1845 0.1585 0.132" rgba="0.7514 0.6489 0.3362 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1845 0.1585 0.132" rgba="0.7514 0.6489 0.3362 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.6515 1.3673 0.4615" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0235 0.084 0.0115" rgba="0.1541 0.1724 0.063 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0235 0.084 0.0115" rgba="0.1541 0.1724 0.063 1"/>
    </body>
    <body name="ent18" mocap="true" pos="4.138 3.3128 0.46" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.034 0.0195 0.01" rgba="0.7802 0.801 0.3318 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.034 0.0195 0.01" rgba="0.7802 0.801 0.3318 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.026 5.1195 0.6055" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0455 0.0295 0.0055" rgba="0.124 0.5285 0.7316 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0455 0.0295 0.0055" rgba="0.124 0.5285 0.7316 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.6834 0.257 0.6765" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.063 0.063 0.1265" rgba="0.3521 0.5364 0.6765 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.063 0.063 0.1265" rgba="0.3521 0.5364 0.6765 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.2 4.8585 0.6055" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.0905 0.0055 0.0055" rgba="0.9256 0.7505 0.1218 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.0905 0.0055 0.0055" rgba="0.9256 0.7505 0.1218 1"/>
    </body>
    <body name="ent22" mocap="true" pos="4.766 0.692 0.4605" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.1565 0.1045 0.0105" rgba="0.8796 0.9015 0.7688 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.1565 0.1045 0.0105" rgba="0.8796 0.9015 0.7688 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.231 2.3155 0.7195" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.0575 0.0575 0.1195" rgba="0.7217 0.7799 0.6493 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.0575 0.0575 0.1195" rgba="0.7217 0.7799 0.6493 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.2 5.1195 0.6075" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0245 0.0245 0.0075" rgba="0.7402 0.6556 0.1978 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0245 0.0245 0.0075" rgba="0.7402 0.6556 0.1978 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.026 4.8585 0.607" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0235 0.0235 0.007" rgba="0.7654 0.6161 0.179 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0235 0.0235 0.007" rgba="0.7654 0.6161 0.179 1"/>
    </body>
    <body name="ent26" mocap="true" pos="2.374 5.1195 0.728" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.0615 0.0615 0.128" rgba="0.7957 0.7662 0.5649 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.0615 0.0615 0.128" rgba="0.7957 0.7662 0.5649 1"/>
    </body>
    <body name="ent27" mocap="true" pos="6.2405 2.2128 0.0955" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.045 0.029 0.0055" rgba="0.2205 0.5553 0.7851 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.045 0.029 0.0055" rgba="0.2205 0.5553 0.7851 1"/>
    </body>
    <body name="ent28" mocap="true" pos="5.4 0.692 0.46" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.1475 0.098 0.01" rgba="0.9247 0.8373 0.8779 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.1475 0.098 0.01" rgba="0.9247 0.8373 0.8779 1"/>
    </body>
    <body name="ent29" mocap="true" pos="6.034 0.364 0.5775" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.1785 0.153 0.1275" rgba="0.7374 0.5768 0.3411 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.1785 0.153 0.1275" rgba="0.7374 0.5768 0.3411 1"/>
    </body>
    <body name="ent30" mocap="true" pos="6.0875 2.2128 0.097" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.0235 0.0235 0.007" rgba="0.7023 0.5753 0.1643 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.0235 0.0235 0.007" rgba="0.7023 0.5753 0.1643 1"/>
    </body>
    <body name="ent31" mocap="true" pos="4.862 2.9872 0.5735" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.173 0.148 0.1235" rgba="0.7894 0.6684 0.4271 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.173 0.148 0.1235" rgba="0.7894 0.6684 0.4271 1"/>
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
    <text name="lacma.seed" data="19"/>
    <text name="lacma.size" data="6.5 5.25"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="ArmChair"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="SideTable"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent00 spot=4"/>
    <text name="lacma.ent17" data="RemoteControl on=ent04 spot=1"/>
    <text name="lacma.ent18" data="KeyChain on=ent02 spot=1"/>
    <text name="lacma.ent19" data="CreditCard on=ent06 spot=5"/>
    <text name="lacma.ent20" data="Vase on=ent01 spot=1"/>
    <text name="lacma.ent21" data="Pencil on=ent06 spot=0"/>
    <text name="lacma.ent22" data="Newspaper on=ent00 spot=1"/>
    <text name="lacma.ent23" data="Statue on=ent03 spot=2"/>
    <text name="lacma.ent24" data="Watch on=ent06 spot=3"/>
    <text name="lacma.ent25" data="Watch on=ent06 spot=2"/>
    <text name="lacma.ent26" data="Statue on=ent06 spot=4"/>
    <text name="lacma.ent27" data="CreditCard on=ent13 spot=3"/>
    <text name="lacma.ent28" data="Newspaper on=ent00 spot=0"/>
    <text name="lacma.ent29" data="Box on=ent00 spot=5"/>
    <text name="lacma.ent30" data="Watch on=ent13 spot=1"/>
    <text name="lacma.ent31" data="Box on=ent02 spot=5"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.5 4.75 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
