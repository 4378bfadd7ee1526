<mujoco model="bathroom_022">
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
    <light name="sun" directional="true" pos="1.625 1.375 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.625 1.375 0" size="0 0 0.05" rgba="0.8389 0.7945 0.8042 1"/>
    <geom name="wall_s" type="box" pos="1.625 -0.05 1.3" size="1.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8479 0.8776 0.7671 1"/>
    <geom name="wall_n" type="box" pos="1.625 2.8 1.3" size="1.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8479 0.8776 0.7671 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.375 1.3" size="0.05 1.375 1.3" contype="0" conaffinity="1" rgba="0.8479 0.8776 0.7671 1"/>
    <geom name="wall_e" type="box" pos="3.3 1.375 1.3" size="0.05 1.375 1.3" contype="0" conaffinity="1" rgba="0.8479 0.8776 0.7671 1"/>
    <geom name="ceiling" type="box" pos="1.625 1.375 2.65" size="1.725 1.475 0.05" group="1" rgba="0.8903 0.9215 0.8055 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="1.85 0.358 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1383 0.258 0.21" rgba="0.9339 0.98 0.9617 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.258 0.375" size="0.2305 0.1 0.375" rgba="0.7471 0.784 0.7693 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.2305 0.358 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.9 0.325 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4715 0.325 0.4" rgba="0.7862 0.7911 0.9664 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.265 0.46" size="0.4715 0.06 0.46" rgba="0.629 0.6329 0.7731 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4715 0.325 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.8815 0.9 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.737 0.3685 0.075" rgba="0.881 0.891 0.9605 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.3185 0.275" size="0.737 0.05 0.275" rgba="0.7048 0.7128 0.7684 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.737 0.3685 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="1.1 2.478 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.0375 0.272 0.44" rgba="0.7885 0.7052 0.7879 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.0375 0.272 0.02" rgba="0.6308 0.5642 0.6304 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.0375 0.272 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.152 0.35 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.152 0.152 0.26" rgba="0.3111 0.3769 0.302 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1368 0.1368 0.015" rgba="0.2488 0.3015 0.2416 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.152 0.152 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.065 1.1 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 -0.045 0.85" size="0.217 0.02 0.25" rgba="0.6871 0.7509 0.7466 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.217 0.065 0.02" rgba="0.5496 0.6007 0.5973 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.217 0.065 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.2735 1.75 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.2585 0.425" size="0.328 0.015 0.425" rgba="0.6004 0.4814 0.2827 1"/>
      <geom name="ent10_left" type="box" pos="-0.313 0 0.425" size="0.015 0.2735 0.425" rgba="0.6004 0.4814 0.2827 1"/>
      <geom name="ent10_right" type="box" pos="0.313 0 0.425" size="0.015 0.2735 0.425" rgba="0.6004 0.4814 0.2827 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.298 0.2435 0.015" rgba="0.6004 0.4814 0.2827 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.298 0.2435 0.015" rgba="0.6004 0.4814 0.2827 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.328 0.2735 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.328 0.2735 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.77" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.328 0.015 0.425" size="0.328 0.015 0.425" rgba="0.5103 0.4092 0.2403 1" mass="1"/>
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
    <body name="ent13" pos="2.85 2.5215 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.2135 0.35" size="0.251 0.015 0.35" rgba="0.6254 0.3912 0.2805 1"/>
      <geom name="ent13_left" type="box" pos="-0.236 0 0.35" size="0.015 0.2285 0.35" rgba="0.6254 0.3912 0.2805 1"/>
      <geom name="ent13_right" type="box" pos="0.236 0 0.35" size="0.015 0.2285 0.35" rgba="0.6254 0.3912 0.2805 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.221 0.1985 0.015" rgba="0.6254 0.3912 0.2805 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.221 0.1985 0.015" rgba="0.6254 0.3912 0.2805 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.251 0.2285 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2435 0.35" size="0.251 0.015 0.35" rgba="0.5316 0.3325 0.2385 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.191 0.1985 0.015" rgba="0.4378 0.2738 0.1964 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.5857 0.5175 0.9355" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.036 0.0905 0.1355" rgba="0.8238 0.6846 0.7264 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.036 0.0905 0.1355" rgba="0.8238 0.6846 0.7264 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.9646 2.478 0.9355" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.0465 0.031 0.0155" rgba="0.9568 0.7485 0.8044 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.0465 0.031 0.0155" rgba="0.9568 0.7485 0.8044 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.6722 1.3913 0.1605" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.131 0.131 0.0105" rgba="0.571 0.3338 0.595 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.131 0.131 0.0105" rgba="0.571 0.3338 0.595 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.2354 2.478 0.9785" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.0585 0.0585 0.0585" rgba="0.98 0.9449 0.911 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.0585 0.0585 0.0585" rgba="0.98 0.9449 0.911 1"/>
    </body>
    <body name="ent19" mocap="true" pos="1.7808 0.458 0.537" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.0375 0.0375 0.117" rgba="0.1548 0.4901 0.8722 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.0375 0.0375 0.117" rgba="0.1548 0.4901 0.8722 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.065 1.1362 1.286" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.162 0.027 0.216" rgba="0.2974 0.6514 0.8943 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.162 0.027 0.216" rgba="0.2974 0.6514 0.8943 1"/>
    </body>
    <body name="ent21" mocap="true" pos="1.7808 0.286 0.5695" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.06 0.06 0.1495" rgba="0.131 0.5919 0.2318 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.06 0.06 0.1495" rgba="0.131 0.5919 0.2318 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.9908 0.9 0.3595" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.07 0.07 0.2095" rgba="0.4911 0.2534 0.0835 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.07 0.07 0.2095" rgba="0.4911 0.2534 0.0835 1"/>
    </body>
    <body name="ent23" mocap="true" pos="1.7808 0.63 0.518" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.038 0.038 0.098" rgba="0.4258 0.7705 0.4115 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.038 0.038 0.098" rgba="0.4258 0.7705 0.4115 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.9908 0.4087 0.3725" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.074 0.074 0.2225" rgba="0.5024 0.1832 0.139 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.074 0.074 0.2225" rgba="0.5024 0.1832 0.139 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.6722 0.4087 0.373" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0745 0.0745 0.223" rgba="0.5612 0.2372 0.1353 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0745 0.0745 0.223" rgba="0.5612 0.2372 0.1353 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.9 0.5175 0.8215" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.054 0.038 0.0215" rgba="0.8736 0.8242 0.22 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.054 0.038 0.0215" rgba="0.8736 0.8242 0.22 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.9271 2.478 0.93" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.126 0.126 0.01" rgba="0.6121 0.2366 0.5378 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.126 0.126 0.01" rgba="0.6121 0.2366 0.5378 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.6722 0.9 0.37" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0735 0.0735 0.22" rgba="0.5522 0.2119 0.0545 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0735 0.0735 0.22" rgba="0.5522 0.2119 0.0545 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.9 0.2525 0.814" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0425 0.0285 0.014" rgba="0.8898 0.6683 0.8798 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0425 0.0285 0.014" rgba="0.8898 0.6683 0.8798 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.5857 0.2525 0.821" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.052 0.0365 0.021" rgba="0.98 0.9165 0.1664 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.052 0.0365 0.021" rgba="0.98 0.9165 0.1664 1"/>
    </body>
    <body name="ent31" mocap="true" pos="1.2143 0.2525 0.82" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.0505 0.035 0.02" rgba="0.905 0.8708 0.2211 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.0505 0.035 0.02" rgba="0.905 0.8708 0.2211 1"/>
    </body>
    <body name="ent32" mocap="true" pos="1.9192 0.458 0.4765" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.0565 0.0565 0.0565" rgba="0.98 0.98 0.8982 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.0565 0.0565 0.0565" rgba="0.98 0.98 0.8982 1"/>
    </body>
    <body name="ent33" mocap="true" pos="1.9192 0.63 0.556" euler="0 0 0">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.0545 0.0545 0.136" rgba="0.2721 0.621 0.2699 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.0545 0.0545 0.136" rgba="0.2721 0.621 0.2699 1"/>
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
    <text name="lacma.seed" data="22"/>
    <text name="lacma.size" data="3.25 2.75"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=1"/>
    <text name="lacma.ent16" data="SoapBar on=ent03 spot=4"/>
    <text name="lacma.ent17" data="Cloth on=ent02 spot=2"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent03 spot=5"/>
    <text name="lacma.ent19" data="SprayBottle on=ent00 spot=2"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=0"/>
    <text name="lacma.ent21" data="ScrubBrush on=ent00 spot=4"/>
    <text name="lacma.ent22" data="Plunger on=ent02 spot=3"/>
    <text name="lacma.ent23" data="SoapBottle on=ent00 spot=0"/>
    <text name="lacma.ent24" data="Plunger on=ent02 spot=4"/>
    <text name="lacma.ent25" data="Plunger on=ent02 spot=1"/>
    <text name="lacma.ent26" data="DishSponge on=ent01 spot=0"/>
    <text name="lacma.ent27" data="Cloth on=ent03 spot=1"/>
    <text name="lacma.ent28" data="Plunger on=ent02 spot=0"/>
    <text name="lacma.ent29" data="SoapBar on=ent01 spot=3"/>
    <text name="lacma.ent30" data="DishSponge on=ent01 spot=4"/>
    <text name="lacma.ent31" data="DishSponge on=ent01 spot=5"/>
    <text name="lacma.ent32" data="ToiletPaper on=ent00 spot=3"/>
    <text name="lacma.ent33" data="ScrubBrush on=ent00 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="0.75 1.25 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
