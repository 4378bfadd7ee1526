<mujoco model="bedroom_038">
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
    <light name="sun" directional="true" pos="3 2.125 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3 2.125 0" size="0 0 0.05" rgba="0.6589 0.4384 0.3987 1"/>
    <geom name="wall_s" type="box" pos="3 -0.05 1.3" size="3.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.848 0.8173 0.826 1"/>
    <geom name="wall_n" type="box" pos="3 4.3 1.3" size="3.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.848 0.8173 0.826 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.125 1.3" size="0.05 2.125 1.3" contype="0" conaffinity="1" rgba="0.848 0.8173 0.826 1"/>
    <geom name="wall_e" type="box" pos="6.05 2.125 1.3" size="0.05 2.125 1.3" contype="0" conaffinity="1" rgba="0.848 0.8173 0.826 1"/>
    <geom name="ceiling" type="box" pos="3 2.125 2.65" size="3.1 2.225 0.05" group="1" rgba="0.8904 0.8582 0.8673 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.5 3.318 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.7455 0.882 0.3" rgba="0.8326 0.7724 0.9565 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.882 0.5" size="0.7455 0.05 0.5" rgba="0.6661 0.6179 0.7652 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.7455 0.932 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="3.2 0.2825 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.565 0.2825 0.025" rgba="0.476 0.4037 0.2887 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.339 0.1695 0.35" rgba="0.3808 0.323 0.231 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.565 0.2825 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="5.2 4.0085 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.5315 0.2415 0.43" rgba="0.4992 0.3485 0.171 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.5315 0.2415 0.02" rgba="0.3994 0.2788 0.1368 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.5315 0.2415 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.5 0.266 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.266 0.266 0.025" rgba="0.6612 0.5153 0.2371 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1596 0.1596 0.275" rgba="0.5289 0.4122 0.1896 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.266 0.266 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="4.1 4.09 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.4115 0.16 0.58" rgba="0.6782 0.6284 0.3484 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.4115 0.16 0.02" rgba="0.5426 0.5027 0.2787 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.4115 0.16 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="5.845 1.4 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.155 0.155 0.26" rgba="0.3789 0.2731 0.3393 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1395 0.1395 0.015" rgba="0.3031 0.2185 0.2714 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.155 0.155 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="1.75 0.449 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0.1 0.225" size="0.449 0.349 0.225" rgba="0.671 0.3383 0.3712 1"/>
      <geom name="ent06_v1" type="box" pos="0 -0.349 0.4" size="0.449 0.1 0.4" rgba="0.5368 0.2706 0.297 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.4" size="0.449 0.449 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="1.25 4.007 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.228 0.275" size="0.243 0.015 0.275" rgba="0.2833 0.4279 0.4192 1"/>
      <geom name="ent10_left" type="box" pos="-0.228 0 0.275" size="0.015 0.243 0.275" rgba="0.2833 0.4279 0.4192 1"/>
      <geom name="ent10_right" type="box" pos="0.228 0 0.275" size="0.015 0.243 0.275" rgba="0.2833 0.4279 0.4192 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.535" size="0.213 0.213 0.015" rgba="0.2833 0.4279 0.4192 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.213 0.213 0.015" rgba="0.2833 0.4279 0.4192 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.275" size="0.243 0.243 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.243 0.243 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.54" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.243 0.015 0.275" size="0.243 0.015 0.275" rgba="0.2408 0.3637 0.3563 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="5.7485 0.8 0" euler="0 0 1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.2365 0.425" size="0.302 0.015 0.425" rgba="0.5581 0.5062 0.4072 1"/>
      <geom name="ent11_left" type="box" pos="-0.287 0 0.425" size="0.015 0.2515 0.425" rgba="0.5581 0.5062 0.4072 1"/>
      <geom name="ent11_right" type="box" pos="0.287 0 0.425" size="0.015 0.2515 0.425" rgba="0.5581 0.5062 0.4072 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.835" size="0.272 0.2215 0.015" rgba="0.5581 0.5062 0.4072 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.272 0.2215 0.015" rgba="0.5581 0.5062 0.4072 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.425" size="0.302 0.2515 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.302 0.2515 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="42.36" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.302 0.015 0.425" size="0.302 0.015 0.425" rgba="0.4744 0.4302 0.3461 1" mass="1"/>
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
    <body name="ent13" pos="0.222 1.45 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.207 0.35" size="0.244 0.015 0.35" rgba="0.6165 0.4974 0.3792 1"/>
      <geom name="ent13_left" type="box" pos="-0.229 0 0.35" size="0.015 0.222 0.35" rgba="0.6165 0.4974 0.3792 1"/>
      <geom name="ent13_right" type="box" pos="0.229 0 0.35" size="0.015 0.222 0.35" rgba="0.6165 0.4974 0.3792 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.214 0.192 0.015" rgba="0.6165 0.4974 0.3792 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.214 0.192 0.015" rgba="0.6165 0.4974 0.3792 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.244 0.222 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.237 0.35" size="0.244 0.015 0.35" rgba="0.524 0.4227 0.3223 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.184 0.192 0.015" rgba="0.4315 0.3481 0.2654 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="5.773 3.1 0" euler="0 0 1.5708">
      <geom name="ent14_back" type="box" pos="0 -0.212 0.35" size="0.25 0.015 0.35" rgba="0.5984 0.4606 0.2737 1"/>
      <geom name="ent14_left" type="box" pos="-0.235 0 0.35" size="0.015 0.227 0.35" rgba="0.5984 0.4606 0.2737 1"/>
      <geom name="ent14_right" type="box" pos="0.235 0 0.35" size="0.015 0.227 0.35" rgba="0.5984 0.4606 0.2737 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.22 0.197 0.015" rgba="0.5984 0.4606 0.2737 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.22 0.197 0.015" rgba="0.5984 0.4606 0.2737 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.25 0.227 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.242 0.35" size="0.25 0.015 0.35" rgba="0.5086 0.3915 0.2327 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.19 0.197 0.015" rgba="0.4189 0.3224 0.1916 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="3.5767 0.4237 0.9895" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.117 0.117 0.2395" rgba="0.9435 0.9057 0.5937 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.117 0.117 0.2395" rgba="0.9435 0.9057 0.5937 1"/>
    </body>
    <body name="ent16" mocap="true" pos="5.5543 4.1293 0.92" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1105 0.0805 0.02" rgba="0.5586 0.1211 0.2761 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1105 0.0805 0.02" rgba="0.5586 0.1211 0.2761 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.1272 3.856 0.6075" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0395 0.0745 0.0075" rgba="0.1163 0.045 0.1335 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0395 0.0745 0.0075" rgba="0.1163 0.045 0.1335 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.8233 0.4237 0.8025" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0475 0.0475 0.0525" rgba="0.9569 0.833 0.8417 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0475 0.0475 0.0525" rgba="0.9569 0.833 0.8417 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.2 0.4237 0.799" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.059 0.0345 0.049" rgba="0.8752 0.2322 0.1447 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.059 0.0345 0.049" rgba="0.8752 0.2322 0.1447 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.367 0.0887 0.605" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.0835 0.005 0.005" rgba="0.98 0.8488 0.1229 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.0835 0.005 0.005" rgba="0.98 0.8488 0.1229 1"/>
    </body>
    <body name="ent21" mocap="true" pos="4.3743 4.01 1.2055" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.064 0.064 0.0055" rgba="0.9018 0.7827 0.9614 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.064 0.064 0.0055" rgba="0.9018 0.7827 0.9614 1"/>
    </body>
    <body name="ent22" mocap="true" pos="4.3743 4.17 1.219" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.1045 0.076 0.019" rgba="0.6387 0.2115 0.3114 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.1045 0.076 0.019" rgba="0.6387 0.2115 0.3114 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.35 1.542 0.0945" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0565 0.0565 0.0045" rgba="0.8483 0.8089 0.9661 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0565 0.0565 0.0045" rgba="0.8483 0.8089 0.9661 1"/>
    </body>
    <body name="ent24" mocap="true" pos="4.8457 4.1293 1.028" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.064 0.064 0.128" rgba="0.3112 0.6571 0.532 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.064 0.064 0.128" rgba="0.3112 0.6571 0.532 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.8728 3.856 0.6215" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.1185 0.0865 0.0215" rgba="0.5788 0.2728 0.2528 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.1185 0.0865 0.0215" rgba="0.5788 0.2728 0.2528 1"/>
    </body>
    <body name="ent26" mocap="true" pos="2.1272 3.268 0.6605" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.228 0.177 0.0605" rgba="0.8884 0.8075 0.5201 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.228 0.177 0.0605" rgba="0.8884 0.8075 0.5201 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.633 0.266 0.6495" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.099 0.0595 0.0495" rgba="0.6255 0.7328 0.873 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.099 0.0595 0.0495" rgba="0.6255 0.7328 0.873 1"/>
    </body>
    <body name="ent28" mocap="true" pos="5.5543 3.8877 1.0445" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0725 0.0725 0.1445" rgba="0.2524 0.5597 0.5897 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0725 0.0725 0.1445" rgba="0.2524 0.5597 0.5897 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2.8233 0.1413 0.7885" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.0985 0.0985 0.0385" rgba="0.3788 0.425 0.8825 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.0985 0.0985 0.0385" rgba="0.3788 0.425 0.8825 1"/>
    </body>
    <body name="ent30" mocap="true" pos="2.8728 3.268 0.614" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.156 0.11 0.014" rgba="0.3411 0.378 0.4229 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.156 0.11 0.014" rgba="0.3411 0.378 0.4229 1"/>
    </body>
    <body name="ent31" mocap="true" pos="5.2 3.8877 0.921" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.115 0.0835 0.021" rgba="0.5901 0.1417 0.313 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.115 0.0835 0.021" rgba="0.5901 0.1417 0.313 1"/>
    </body>
    <body name="ent32" mocap="true" pos="3.2 0.1413 0.7635" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.154 0.1085 0.0135" rgba="0.2944 0.3964 0.406 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.154 0.1085 0.0135" rgba="0.2944 0.3964 0.406 1"/>
    </body>
    <body name="ent33" mocap="true" pos="0.633 0.4433 0.607" euler="0 0 0">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.038 0.0715 0.007" rgba="0.0507 0.0241 0.0943 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.038 0.0715 0.007" rgba="0.0507 0.0241 0.0943 1"/>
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
    <text name="lacma.seed" data="38"/>
    <text name="lacma.size" data="6 4.25"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="ArmChair"/>
    <text name="lacma.ent10" data="Safe"/>
    <text name="lacma.ent11" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent01 spot=2"/>
    <text name="lacma.ent16" data="Book on=ent02 spot=4"/>
    <text name="lacma.ent17" data="CellPhone on=ent00 spot=5"/>
    <text name="lacma.ent18" data="Mug on=ent01 spot=1"/>
    <text name="lacma.ent19" data="AlarmClock on=ent01 spot=0"/>
    <text name="lacma.ent20" data="Pencil on=ent03 spot=4"/>
    <text name="lacma.ent21" data="CD on=ent04 spot=1"/>
    <text name="lacma.ent22" data="Book on=ent04 spot=4"/>
    <text name="lacma.ent23" data="CD on=ent13 spot=0"/>
    <text name="lacma.ent24" data="Vase on=ent02 spot=5"/>
    <text name="lacma.ent25" data="Book on=ent00 spot=4"/>
    <text name="lacma.ent26" data="Pillow on=ent00 spot=3"/>
    <text name="lacma.ent27" data="TissueBox on=ent03 spot=3"/>
    <text name="lacma.ent28" data="Vase on=ent02 spot=1"/>
    <text name="lacma.ent29" data="Bowl on=ent01 spot=4"/>
    <text name="lacma.ent30" data="Laptop on=ent00 spot=2"/>
    <text name="lacma.ent31" data="Book on=ent02 spot=0"/>
    <text name="lacma.ent32" data="Laptop on=ent01 spot=3"/>
    <text name="lacma.ent33" data="CellPhone on=ent03 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="5 0.25 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
