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
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.3" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.298 0.015 0.425" size="0.298 0.015 0.425" rgba="0.5213 0.4926 0.2609 1" mass="1"/>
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
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.21" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.215 0.015 0.275" size="0.215 0.015 0.275" rgba="0.2582 0.2397 0.3415 1" mass="1"/>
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
    <body name="ent13" pos="1.85 0.2495 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.2345 0.35" size="0.2745 0.015 0.35" rgba="0.5306 0.4064 0.2662 1"/>
      <geom name="ent13_left" type="box" pos="-0.2595 0 0.35" size="0.015 0.2495 0.35" rgba="0.5306 0.4064 0.2662 1"/>
      <geom name="ent13_right" type="box" pos="0.2595 0 0.35" size="0.015 0.2495 0.35" rgba="0.5306 0.4064 0.2662 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2445 0.2195 0.015" rgba="0.5306 0.4064 0.2662 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2445 0.2195 0.015" rgba="0.5306 0.4064 0.2662 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2745 0.2495 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2645 0.35" size="0.2745 0.015 0.35" rgba="0.451 0.3454 0.2263 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2145 0.2195 0.015" rgba="0.3714 0.2845 0.1864 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="6.497 0.253 0.8365" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.183 0.183 0.8365" rgba="0.9052 0.7315 0.6034 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.183 0.183 0.8365" rgba="0.9052 0.7315 0.6034 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.7288 2.3207 0.579" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1805 0.1545 0.129" rgba="0.759 0.6196 0.3356 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1805 0.1545 0.129" rgba="0.759 0.6196 0.3356 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.3763 1.65 0.4615" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0235 0.084 0.0115" rgba="0.0954 0.0953 0.0815 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0235 0.084 0.0115" rgba="0.0954 0.0953 0.0815 1"/>
    </body>
    <body name="ent18" mocap="true" pos="5.0195 2.2233 0.4605" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.037 0.021 0.0105" rgba="0.7734 0.7964 0.3116 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.037 0.021 0.0105" rgba="0.7734 0.7964 0.3116 1"/>
    </body>
    <body name="ent19" mocap="true" pos="6.6165 1.828 0.6055" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0455 0.0295 0.0055" rgba="0.1574 0.5153 0.7433 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0455 0.0295 0.0055" rgba="0.1574 0.5153 0.7433 1"/>
    </body>
    <body name="ent20" mocap="true" pos="6.3673 4.4725 1.3475" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.074 0.074 0.1475" rgba="0.2452 0.5276 0.523 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.074 0.074 0.1475" rgba="0.2452 0.5276 0.523 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.4667 4.5055 0.57" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.1095 0.0795 0.02" rgba="0.6269 0.2419 0.2004 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.1095 0.0795 0.02" rgba="0.6269 0.2419 0.2004 1"/>
    </body>
    <body name="ent22" mocap="true" pos="1.2267 4.5055 0.5705" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.114 0.0825 0.0205" rgba="0.6753 0.1588 0.2992 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.114 0.0825 0.0205" rgba="0.6753 0.1588 0.2992 1"/>
    </body>
    <body name="ent23" mocap="true" pos="4.6805 2.2233 0.4875" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0965 0.0965 0.0375" rgba="0.3053 0.4773 0.8016 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0965 0.0965 0.0375" rgba="0.3053 0.4773 0.8016 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.9733 4.5055 0.558" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0265 0.0265 0.008" rgba="0.6676 0.5222 0.1288 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0265 0.0265 0.008" rgba="0.6676 0.5222 0.1288 1"/>
    </body>
    <body name="ent25" mocap="true" pos="5.0195 2.6 0.458" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.043 0.0805 0.008" rgba="0.083 0.161 0.1788 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.043 0.0805 0.008" rgba="0.083 0.161 0.1788 1"/>
    </body>
    <body name="ent26" mocap="true" pos="5.7327 4.6575 1.255" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.05 0.05 0.055" rgba="0.9777 0.9443 0.8807 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.05 0.05 0.055" rgba="0.9777 0.9443 0.8807 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.7288 0.9793 0.4605" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.1565 0.1045 0.0105" rgba="0.9119 0.909 0.7651 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.1565 0.1045 0.0105" rgba="0.9119 0.909 0.7651 1"/>
    </body>
    <body name="ent28" mocap="true" pos="6.6432 2.3423 0.608" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.042 0.0785 0.008" rgba="0.0435 0.123 0.1654 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.042 0.0785 0.008" rgba="0.0435 0.123 0.1654 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.3232 3.5 0.907" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0365 0.068 0.007" rgba="0.1286 0.087 0.1627 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0365 0.068 0.007" rgba="0.1286 0.087 0.1627 1"/>
    </body>
    <body name="ent30" mocap="true" pos="6.3495 1.472 0.672" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.036 0.036 0.072" rgba="0.8739 0.9511 0.7553 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.036 0.036 0.072" rgba="0.8739 0.9511 0.7553 1"/>
    </body>
    <body name="ent31" mocap="true" pos="1.7428 0.2495 0.097" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.023 0.023 0.007" rgba="0.7682 0.6389 0.1524 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.023 0.023 0.007" rgba="0.7682 0.6389 0.1524 1"/>
    </body>
    <body name="ent32" mocap="true" pos="4.6805 2.9767 0.464" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.1585 0.1115 0.014" rgba="0.3394 0.4221 0.334 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.1585 0.1115 0.014" rgba="0.3394 0.4221 0.334 1"/>
    </body>
    <body name="ent33" mocap="true" pos="6.4298 2.3423 0.608" euler="0 0 1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.0415 0.078 0.008" rgba="0.123 0.0455 0.1179 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.0415 0.078 0.008" rgba="0.123 0.0455 0.1179 1"/>
    </body>
    <body name="ent34" mocap="true" pos="4.6805 2.6 0.4605" euler="0 0 1.5708">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.158 0.105 0.0105" rgba="0.7862 0.8853 0.8568 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.158 0.105 0.0105" rgba="0.7862 0.8853 0.8568 1"/>
    </body>
    <body name="ent35" mocap="true" pos="0.7288 1.65 0.462" euler="0 0 -1.5708">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.024 0.086 0.012" rgba="0.1215 0.0849 0.0623 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.024 0.086 0.012" rgba="0.1215 0.0849 0.0623 1"/>
    </body>
    <body name="ent36" mocap="true" pos="6.6165 1.472 0.6065" euler="0 0 1.5708">
      <geom name="ent36_box" type="box" pos="0 0 0" size="0.081 0.0065 0.0065" rgba="0.0813 0.2028 0.7019 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 -50" size="0.081 0.0065 0.0065" rgba="0.0813 0.2028 0.7019 1"/>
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
    <text name="lacma.ent16" data="Box on=ent00 spot=1"/>
    <text name="lacma.ent17" data="RemoteControl on=ent00 spot=3"/>
    <text name="lacma.ent18" data="KeyChain on=ent02 spot=4"/>
    <text name="lacma.ent19" data="CreditCard on=ent03 spot=5"/>
    <text name="lacma.ent20" data="Vase on=ent04 spot=1"/>
    <text name="lacma.ent21" data="Book on=ent01 spot=5"/>
    <text name="lacma.ent22" data="Book on=ent01 spot=0"/>
    <text name="lacma.ent23" data="Bowl on=ent02 spot=1"/>
    <text name="lacma.ent24" data="Watch on=ent01 spot=1"/>
    <text name="lacma.ent25" data="CellPhone on=ent02 spot=3"/>
    <text name="lacma.ent26" data="Mug on=ent04 spot=5"/>
    <text name="lacma.ent27" data="Newspaper on=ent00 spot=2"/>
    <text name="lacma.ent28" data="CellPhone on=ent07 spot=5"/>
    <text name="lacma.ent29" data="CellPhone on=ent05 spot=0"/>
    <text name="lacma.ent30" data="Candle on=ent03 spot=1"/>
    <text name="lacma.ent31" data="Watch on=ent13 spot=2"/>
    <text name="lacma.ent32" data="Laptop on=ent02 spot=2"/>
    <text name="lacma.ent33" data="CellPhone on=ent07 spot=2"/>
    <text name="lacma.ent34" data="Newspaper on=ent02 spot=0"/>
    <text name="lacma.ent35" data="RemoteControl on=ent00 spot=0"/>
    <text name="lacma.ent36" data="Pen on=ent03 spot=4"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.25 3.75 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
