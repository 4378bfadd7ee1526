<mujoco model="living_room_030">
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
    <light name="sun" directional="true" pos="3.375 2.375 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.375 2.375 0" size="0 0 0.05" rgba="0.5343 0.4428 0.3099 1"/>
    <geom name="wall_s" type="box" pos="3.375 -0.05 1.3" size="3.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.8254 0.7835 0.7631 1"/>
    <geom name="wall_n" type="box" pos="3.375 4.8 1.3" size="3.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.8254 0.7835 0.7631 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.375 1.3" size="0.05 2.375 1.3" contype="0" conaffinity="1" rgba="0.8254 0.7835 0.7631 1"/>
    <geom name="wall_e" type="box" pos="6.8 2.375 1.3" size="0.05 2.375 1.3" contype="0" conaffinity="1" rgba="0.8254 0.7835 0.7631 1"/>
    <geom name="ceiling" type="box" pos="3.375 2.375 2.65" size="3.475 2.475 0.05" group="1" rgba="0.8666 0.8227 0.8012 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.4525 1.65 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="1.006 0.3525 0.225" rgba="0.2948 0.4024 0.5386 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.3525 0.4" size="1.006 0.1 0.4" rgba="0.2358 0.3219 0.4309 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="1.006 0.4525 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="1.1 4.5055 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.76 0.2445 0.255" rgba="0.3292 0.1847 0.2622 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.76 0.2445 0.02" rgba="0.2633 0.1478 0.2098 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.76 0.2445 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="4.85 2.6 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.565 0.339 0.025" rgba="0.4536 0.2822 0.2444 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.339 0.2034 0.2" rgba="0.3629 0.2257 0.1955 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.565 0.339 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="6.483 1.65 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.267 0.267 0.025" rgba="0.5316 0.4161 0.2238 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1602 0.1602 0.275" rgba="0.4253 0.3329 0.179 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.267 0.267 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="6.05 4.565 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.476 0.185 0.58" rgba="0.6786 0.6052 0.3515 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.476 0.185 0.02" rgba="0.5428 0.4842 0.2812 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.476 0.185 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.2155 3.5 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.43" size="0.4735 0.2155 0.43" rgba="0.371 0.3134 0.2315 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.88" size="0.4735 0.2155 0.02" rgba="0.2968 0.2507 0.1852 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.45" size="0.4735 0.2155 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.3 0.181 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.26" size="0.181 0.181 0.26" rgba="0.3712 0.2951 0.311 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.535" size="0.1629 0.1629 0.015" rgba="0.2969 0.2361 0.2488 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.275" size="0.181 0.181 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="6.5365 2.2 0" euler="0 0 1.5708">
      <geom name="ent07_v0" type="box" pos="0 0 0.575" size="0.2135 0.2135 0.025" rgba="0.5585 0.439 0.2525 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.275" size="0.1281 0.1281 0.275" rgba="0.4468 0.3512 0.202 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.3" size="0.2135 0.2135 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent08" pos="2.35 2.6 0" euler="0 0 0">
      <geom name="ent08_v0" type="box" pos="0 0 0.19" size="0.311 0.311 0.19" rgba="0.4661 0.4109 0.5061 1"/>
      <geom name="ent08_v1" type="box" pos="0 0 0.4" size="0.311 0.311 0.02" rgba="0.3728 0.3287 0.4049 1"/>
      <geom name="ent08_col" type="box" pos="0 0 0.21" size="0.311 0.311 0.21" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent09" pos="0 0 -50" euler="0 0 0">
      <geom name="ent09_v0" type="box" pos="0 0 0.13" size="0.15 0.15 0.13" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent09_v1" type="box" pos="0 0 0.28" size="0.15 0.15 0.02" rgba="0.4 0.4 0.4 1"/>
      <geom name="ent09_col" type="box" pos="0 0 0.15" size="0.15 0.15 0.15" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent10" pos="4.95 0.248 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.233 0.425" size="0.298 0.015 0.425" rgba="0.6133 0.5795 0.3069 1"/>
      <geom name="ent10_left" type="box" pos="-0.283 0 0.425" size="0.015 0.248 0.425" rgba="0.6133 0.5795 0.3069 1"/>
      <geom name="ent10_right" type="box" pos="0.283 0 0.425" size="0.015 0.248 0.425" rgba="0.6133 0.5795 0.3069 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.268 0.218 0.015" rgba="0.6133 0.5795 0.3069 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.268 0.218 0.015" rgba="0.6133 0.5795 0.3069 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.298 0.248 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.298 0.248 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.298 0.015 0.425" size="0.298 0.015 0.425" rgba="0.5213 0.4926 0.2609 1"/>
      </body>
    </body>
    <body name="ent11" pos="6.535 3 0" euler="0 0 1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.2 0.275" size="0.215 0.015 0.275" rgba="0.3037 0.2821 0.4017 1"/>
      <geom name="ent11_left" type="box" pos="-0.2 0 0.275" size="0.015 0.215 0.275" rgba="0.3037 0.2821 0.4017 1"/>
      <geom name="ent11_right" type="box" pos="0.2 0 0.275" size="0.015 0.215 0.275" rgba="0.3037 0.2821 0.4017 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.535" size="0.185 0.185 0.015" rgba="0.3037 0.2821 0.4017 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.185 0.185 0.015" rgba="0.3037 0.2821 0.4017 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.275" size="0.215 0.215 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.215 0.215 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.215 0.015 0.275" size="0.215 0.015 0.275" rgba="0.2582 0.2397 0.3415 1"/>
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
    <body name="ent13" pos="1.85 0.2495 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.2345 0.35" size="0.2745 0.015 0.35" rgba="0.5306 0.4064 0.2662 1"/>
      <geom name="ent13_left" type="box" pos="-0.2595 0 0.35" size="0.015 0.2495 0.35" rgba="0.5306 0.4064 0.2662 1"/>
      <geom name="ent13_right" type="box" pos="0.2595 0 0.35" size="0.015 0.2495 0.35" rgba="0.5306 0.4064 0.2662 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2445 0.2195 0.015" rgba="0.5306 0.4064 0.2662 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2445 0.2195 0.015" rgba="0.5306 0.4064 0.2662 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2745 0.2495 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2645 0.35" size="0.2745 0.015 0.35" rgba="0.451 0.3454 0.2263 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2145 0.2195 0.015" rgba="0.3714 0.2845 0.1864 1"/>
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
    <body name="ent15" mocap="true" pos="6.497 0.253 0.8365" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.183 0.183 0.8365" rgba="0.7878 0.8552 0.5815 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.183 0.183 0.8365" rgba="0.7878 0.8552 0.5815 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.685 1.65 0.5675" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.165 0.1415 0.1175" rgba="0.759 0.6196 0.3356 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.165 0.1415 0.1175" rgba="0.759 0.6196 0.3356 1"/>
    </body>
    <body name="ent17" mocap="true" pos="6.336 1.503 0.6115" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0235 0.084 0.0115" rgba="0.1021 0.0954 0.1153 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0235 0.084 0.0115" rgba="0.1021 0.0954 0.1153 1"/>
    </body>
    <body name="ent18" mocap="true" pos="5.069 3.045 0.4595" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0325 0.0185 0.0095" rgba="0.7734 0.7964 0.3116 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0325 0.0185 0.0095" rgba="0.7734 0.7964 0.3116 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.12 3.5 0.9055" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0455 0.0295 0.0055" rgba="0.2147 0.4574 0.8153 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0455 0.0295 0.0055" rgba="0.2147 0.4574 0.8153 1"/>
    </body>
    <body name="ent20" mocap="true" pos="6.443 2.1065 0.73" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.065 0.065 0.13" rgba="0.2452 0.5276 0.523 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.065 0.065 0.13" rgba="0.2452 0.5276 0.523 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.311 3.1465 0.92" euler="0 0 -1.5708">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.1095 0.0795 0.02" rgba="0.5252 0.2269 0.2919 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.1095 0.0795 0.02" rgba="0.5252 0.2269 0.2919 1"/>
    </body>
    <body name="ent22" mocap="true" pos="4.631 2.6 0.469" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.103 0.075 0.019" rgba="0.6753 0.1588 0.2992 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.103 0.075 0.019" rgba="0.6753 0.1588 0.2992 1"/>
    </body>
    <body name="ent23" mocap="true" pos="6.05 4.63 1.2375" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0965 0.0965 0.0375" rgba="0.2464 0.5053 0.8273 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0965 0.0965 0.0375" rgba="0.2464 0.5053 0.8273 1"/>
    </body>
    <body name="ent24" mocap="true" pos="6.406 4.63 1.207" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0235 0.0235 0.007" rgba="0.6676 0.5222 0.1288 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0235 0.0235 0.007" rgba="0.6676 0.5222 0.1288 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.12 3.1465 0.908" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.043 0.0805 0.008" rgba="0.1389 0.083 0.181 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.043 0.0805 0.008" rgba="0.1389 0.083 0.181 1"/>
    </body>
    <body name="ent26" mocap="true" pos="6.63 1.503 0.659" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.0535 0.0535 0.059" rgba="0.9777 0.9443 0.8807 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.0535 0.0535 0.059" rgba="0.9777 0.9443 0.8807 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.22 0.764 0.4605" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.1565 0.1045 0.0105" rgba="0.929 0.9119 0.879 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.1565 0.1045 0.0105" rgba="0.929 0.9119 0.879 1"/>
    </body>
    <body name="ent28" mocap="true" pos="1.1 4.63 0.557" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0375 0.07 0.007" rgba="0.0435 0.123 0.1654 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0375 0.07 0.007" rgba="0.0435 0.123 0.1654 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.311 3.5 0.907" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0365 0.068 0.007" rgba="0.0601 0.1286 0.107 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0365 0.068 0.007" rgba="0.0601 0.1286 0.107 1"/>
    </body>
    <body name="ent30" mocap="true" pos="4.631 3.045 0.5235" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.037 0.037 0.0735" rgba="0.8739 0.9511 0.7553 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.0735" rgba="0.8739 0.9511 0.7553 1"/>
    </body>
    <body name="ent31" mocap="true" pos="6.63 1.65 0.607" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.023 0.023 0.007" rgba="0.7049 0.6682 0.2389 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.023 0.023 0.007" rgba="0.7049 0.6682 0.2389 1"/>
    </body>
    <body name="ent32" mocap="true" pos="4.631 2.155 0.464" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.16 0.113 0.014" rgba="0.3394 0.4221 0.334 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.16 0.113 0.014" rgba="0.3394 0.4221 0.334 1"/>
    </body>
    <body name="ent33" mocap="true" pos="0.22 2.536 0.458" euler="0 0 -1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.0415 0.078 0.008" rgba="0.1291 0.123 0.0655 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.0415 0.078 0.008" rgba="0.1291 0.123 0.0655 1"/>
    </body>
    <body name="ent34" mocap="true" pos="0.685 2.536 0.46" euler="0 0 -1.5708">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.1495 0.0995 0.01" rgba="0.7862 0.8853 0.8568 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.1495 0.0995 0.01" rgba="0.7862 0.8853 0.8568 1"/>
    </body>
    <body name="ent35" mocap="true" pos="6.443 2.2 0.612" euler="0 0 1.5708">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.024 0.086 0.012" rgba="0.1006 0.1215 0.1049 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.024 0.086 0.012" rgba="0.1006 0.1215 0.1049 1"/>
    </body>
    <body name="ent36" mocap="true" pos="6.443 2.2935 0.6055" euler="0 0 1.5708">
      <geom name="ent36_box" type="box" pos="0 0 0" size="0.0675 0.0055 0.0055" rgba="0.0813 0.2028 0.7019 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 -50" size="0.0675 0.0055 0.0055" rgba="0.0813 0.2028 0.7019 1"/>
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
    <text name="lacma.seed" data="30"/>
    <text name="lacma.size" data="6.75 4.75"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="Dresser"/>
    <text name="lacma.ent06" data="GarbageCan"/>
    <text name="lacma.ent07" data="SideTable"/>
    <text name="lacma.ent08" data="Ottoman"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent11" data="Safe"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent00 spot=0"/>
    <text name="lacma.ent17" data="RemoteControl on=ent03 spot=1"/>
    <text name="lacma.ent18" data="KeyChain on=ent02 spot=5"/>
    <text name="lacma.ent19" data="CreditCard on=ent05 spot=3"/>
    <text name="lacma.ent20" data="Vase on=ent07 spot=1"/>
    <text name="lacma.ent21" data="Book on=ent05 spot=2"/>
    <text name="lacma.ent22" data="Book on=ent02 spot=0"/>
    <text name="lacma.ent23" data="Bowl on=ent04 spot=3"/>
    <text name="lacma.ent24" data="Watch on=ent04 spot=4"/>
    <text name="lacma.ent25" data="CellPhone on=ent05 spot=5"/>
    <text name="lacma.ent26" data="Mug on=ent03 spot=4"/>
    <text name="lacma.ent27" data="Newspaper on=ent00 spot=5"/>
    <text name="lacma.ent28" data="CellPhone on=ent01 spot=3"/>
    <text name="lacma.ent29" data="CellPhone on=ent05 spot=0"/>
    <text name="lacma.ent30" data="Candle on=ent02 spot=2"/>
    <text name="lacma.ent31" data="Watch on=ent03 spot=3"/>
    <text name="lacma.ent32" data="Laptop on=ent02 spot=1"/>
    <text name="lacma.ent33" data="CellPhone on=ent00 spot=4"/>
    <text name="lacma.ent34" data="Newspaper on=ent00 spot=1"/>
    <text name="lacma.ent35" data="RemoteControl on=ent07 spot=0"/>
    <text name="lacma.ent36" data="Pen on=ent07 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="5.75 2.75 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
