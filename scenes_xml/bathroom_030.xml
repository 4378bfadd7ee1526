<mujoco model="bathroom_030">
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
    <light name="sun" directional="true" pos="1.5 1.375 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.5 1.375 0" size="0 0 0.05" rgba="0.843 0.7574 0.7735 1"/>
    <geom name="wall_s" type="box" pos="1.5 -0.05 1.3" size="1.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8392 0.8472 0.789 1"/>
    <geom name="wall_n" type="box" pos="1.5 2.8 1.3" size="1.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8392 0.8472 0.789 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.375 1.3" size="0.05 1.375 1.3" contype="0" conaffinity="1" rgba="0.8392 0.8472 0.789 1"/>
    <geom name="wall_e" type="box" pos="3.05 1.375 1.3" size="0.05 1.375 1.3" contype="0" conaffinity="1" rgba="0.8392 0.8472 0.789 1"/>
    <geom name="ceiling" type="box" pos="1.5 1.375 2.65" size="1.6 1.475 0.05" group="1" rgba="0.8811 0.8896 0.8284 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.67 1.15 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1272 0.23 0.21" rgba="0.8831 0.9317 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.23 0.375" size="0.212 0.1 0.375" rgba="0.7065 0.7454 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.212 0.33 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.2975 1.95 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.432 0.2975 0.4" rgba="0.926 0.8621 0.9308 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2375 0.46" size="0.432 0.06 0.46" rgba="0.7408 0.6897 0.7446 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.432 0.2975 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.55 0.3805 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.761 0.3805 0.075" rgba="0.9089 0.9209 0.9356 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.3305 0.275" size="0.761 0.05 0.275" rgba="0.7271 0.7367 0.7485 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.761 0.3805 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="1.45 2.4725 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.757 0.2775 0.44" rgba="0.8244 0.8012 0.7853 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.757 0.2775 0.02" rgba="0.6595 0.641 0.6283 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.757 0.2775 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.803 2.45 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.197 0.197 0.26" rgba="0.2423 0.3752 0.2823 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1773 0.1773 0.015" rgba="0.1938 0.3001 0.2258 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.197 0.197 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.3 2.688 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 -0.042 0.85" size="0.207 0.02 0.25" rgba="0.6226 0.7557 0.6548 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.207 0.062 0.02" rgba="0.4981 0.6045 0.5238 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.207 0.062 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.267 0.6 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.252 0.425" size="0.32 0.015 0.425" rgba="0.698 0.4902 0.4322 1"/>
      <geom name="ent10_left" type="box" pos="-0.305 0 0.425" size="0.015 0.267 0.425" rgba="0.698 0.4902 0.4322 1"/>
      <geom name="ent10_right" type="box" pos="0.305 0 0.425" size="0.015 0.267 0.425" rgba="0.698 0.4902 0.4322 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.29 0.237 0.015" rgba="0.698 0.4902 0.4322 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.29 0.237 0.015" rgba="0.698 0.4902 0.4322 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.32 0.267 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.32 0.267 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.32 0.015 0.425" size="0.32 0.015 0.425" rgba="0.5933 0.4167 0.3674 1"/>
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
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.15 0.015 0.15" size="0.15 0.015 0.15" rgba="0.425 0.425 0.425 1"/>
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
    <body name="ent13" pos="2.772 0.6 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.213 0.35" size="0.2505 0.015 0.35" rgba="0.5226 0.451 0.2425 1"/>
      <geom name="ent13_left" type="box" pos="-0.2355 0 0.35" size="0.015 0.228 0.35" rgba="0.5226 0.451 0.2425 1"/>
      <geom name="ent13_right" type="box" pos="0.2355 0 0.35" size="0.015 0.228 0.35" rgba="0.5226 0.451 0.2425 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2205 0.198 0.015" rgba="0.5226 0.451 0.2425 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2205 0.198 0.015" rgba="0.5226 0.451 0.2425 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2505 0.228 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.243 0.35" size="0.2505 0.015 0.35" rgba="0.4442 0.3833 0.2062 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.1905 0.198 0.015" rgba="0.3658 0.3157 0.1698 1"/>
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
    <body name="ent15" mocap="true" pos="0.12 2.262 0.947" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.039 0.098 0.147" rgba="0.7327 0.722 0.8462 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.039 0.098 0.147" rgba="0.7327 0.722 0.8462 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.49 1.0728 0.4355" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.047 0.0315 0.0155" rgba="0.9498 0.744 0.8088 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.047 0.0315 0.0155" rgba="0.9498 0.744 0.8088 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.191 0.641 0.159" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.115 0.115 0.009" rgba="0.6178 0.3317 0.6246 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.115 0.115 0.009" rgba="0.6178 0.3317 0.6246 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.45 2.315 0.9765" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.0565 0.0565 0.0565" rgba="0.9009 0.98 0.98 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.0565 0.0565 0.0565" rgba="0.9009 0.98 0.98 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.087 2.315 1.057" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.044 0.044 0.137" rgba="0.2258 0.522 0.9074 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.044 0.044 0.137" rgba="0.2258 0.522 0.9074 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.3 2.7 1.2725" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.152 0.0255 0.2025" rgba="0.2924 0.5491 0.9035 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.152 0.0255 0.2025" rgba="0.2924 0.5491 0.9035 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.3 2.676 1.2725" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.152 0.0255 0.2025" rgba="0.3349 0.5586 0.8478 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.152 0.0255 0.2025" rgba="0.3349 0.5586 0.8478 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.813 2.315 1.008" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.034 0.034 0.088" rgba="0.4063 0.6947 0.4348 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.034 0.034 0.088" rgba="0.4063 0.6947 0.4348 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.813 2.63 0.9665" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.093 0.0555 0.0465" rgba="0.5371 0.8119 0.856 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.093 0.0555 0.0465" rgba="0.5371 0.8119 0.856 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.087 2.63 0.972" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.104 0.0625 0.052" rgba="0.6243 0.7382 0.9263 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.104 0.0625 0.052" rgba="0.6243 0.7382 0.9263 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.191 0.12 0.214" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.032 0.032 0.064" rgba="0.98 0.9481 0.781 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.032 0.032 0.064" rgba="0.98 0.9481 0.781 1"/>
    </body>
    <body name="ent26" mocap="true" pos="1.45 2.63 0.9385" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.046 0.0325 0.0185" rgba="0.8886 0.812 0.183 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.046 0.0325 0.0185" rgba="0.8886 0.812 0.183 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.457 2.676 1.2625" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.1445 0.024 0.1925" rgba="0.3772 0.5225 0.8704 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.1445 0.024 0.1925" rgba="0.3772 0.5225 0.8704 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.49 1.2272 0.473" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.053 0.053 0.053" rgba="0.947 0.9562 0.9006 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.053 0.053 0.053" rgba="0.947 0.9562 0.9006 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.475 1.638 0.8205" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.051 0.0355 0.0205" rgba="0.8872 0.8765 0.2583 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.051 0.0355 0.0205" rgba="0.8872 0.8765 0.2583 1"/>
    </body>
    <body name="ent30" mocap="true" pos="2.49 1.15 0.57" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.06 0.06 0.15" rgba="0.1229 0.6682 0.3159 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.06 0.06 0.15" rgba="0.1229 0.6682 0.3159 1"/>
    </body>
    <body name="ent31" mocap="true" pos="2.85 1.2272 0.5385" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.038 0.038 0.1185" rgba="0.1761 0.4783 0.9688 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.038 0.038 0.1185" rgba="0.1761 0.4783 0.9688 1"/>
    </body>
    <body name="ent32" mocap="true" pos="1.55 0.12 0.359" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.0695 0.0695 0.209" rgba="0.5449 0.141 0.0623 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.0695 0.0695 0.209" rgba="0.5449 0.141 0.0623 1"/>
    </body>
    <body name="ent33" mocap="true" pos="0.909 0.641 0.3725" euler="0 0 0">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.074 0.074 0.2225" rgba="0.4677 0.2242 0.0882 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.074 0.074 0.2225" rgba="0.4677 0.2242 0.0882 1"/>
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
    <text name="lacma.room_type" data="bathroom"/>
    <text name="lacma.seed" data="30"/>
    <text name="lacma.size" data="3 2.75"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=4"/>
    <text name="lacma.ent16" data="SoapBar on=ent00 spot=1"/>
    <text name="lacma.ent17" data="Cloth on=ent02 spot=2"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent03 spot=0"/>
    <text name="lacma.ent19" data="SprayBottle on=ent03 spot=1"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=3"/>
    <text name="lacma.ent21" data="HandTowel on=ent05 spot=0"/>
    <text name="lacma.ent22" data="SoapBottle on=ent03 spot=2"/>
    <text name="lacma.ent23" data="TissueBox on=ent03 spot=5"/>
    <text name="lacma.ent24" data="TissueBox on=ent03 spot=4"/>
    <text name="lacma.ent25" data="Candle on=ent02 spot=5"/>
    <text name="lacma.ent26" data="DishSponge on=ent03 spot=3"/>
    <text name="lacma.ent27" data="HandTowel on=ent05 spot=1"/>
    <text name="lacma.ent28" data="ToiletPaper on=ent00 spot=2"/>
    <text name="lacma.ent29" data="DishSponge on=ent01 spot=2"/>
    <text name="lacma.ent30" data="ScrubBrush on=ent00 spot=0"/>
    <text name="lacma.ent31" data="SprayBottle on=ent00 spot=5"/>
    <text name="lacma.ent32" data="Plunger on=ent02 spot=3"/>
    <text name="lacma.ent33" data="Plunger on=ent02 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="0.75 1.25 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
