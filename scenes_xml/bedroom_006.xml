<mujoco model="bedroom_006">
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
    <light name="sun" directional="true" pos="2.5 2.75 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.5 2.75 0" size="0 0 0.05" rgba="0.6499 0.4342 0.3718 1"/>
    <geom name="wall_s" type="box" pos="2.5 -0.05 1.3" size="2.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8366 0.7881 0.7796 1"/>
    <geom name="wall_n" type="box" pos="2.5 5.55 1.3" size="2.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8366 0.7881 0.7796 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.75 1.3" size="0.05 2.75 1.3" contype="0" conaffinity="1" rgba="0.8366 0.7881 0.7796 1"/>
    <geom name="wall_e" type="box" pos="5.05 2.75 1.3" size="0.05 2.75 1.3" contype="0" conaffinity="1" rgba="0.8366 0.7881 0.7796 1"/>
    <geom name="ceiling" type="box" pos="2.5 2.75 2.65" size="2.6 2.85 0.05" group="1" rgba="0.8785 0.8275 0.8186 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.8955 2.5 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.8835 1.0545 0.3" rgba="0.8064 0.9037 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -1.0545 0.5" size="0.8835 0.05 0.5" rgba="0.6451 0.7229 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.8835 1.1045 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.36 1.05 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.7195 0.36 0.025" rgba="0.4272 0.4133 0.2679 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.4317 0.216 0.35" rgba="0.3418 0.3307 0.2144 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.7195 0.36 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3.15 5.2555 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.538 0.2445 0.43" rgba="0.4784 0.267 0.1569 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.538 0.2445 0.02" rgba="0.3827 0.2136 0.1255 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.538 0.2445 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="4.787 0.4 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.213 0.213 0.025" rgba="0.5577 0.4993 0.2583 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1278 0.1278 0.275" rgba="0.4462 0.3994 0.2067 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.213 0.213 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="1.35 0.1815 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.467 0.1815 0.58" rgba="0.6502 0.5395 0.4233 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.467 0.1815 0.02" rgba="0.5201 0.4316 0.3387 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.467 0.1815 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="4.849 1.3 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.151 0.151 0.26" rgba="0.307 0.2862 0.2505 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1359 0.1359 0.015" rgba="0.2456 0.229 0.2004 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.151 0.151 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.452 3 0" euler="0 0 -1.5708">
      <geom name="ent06_v0" type="box" pos="0 0.1 0.225" size="0.452 0.352 0.225" rgba="0.617 0.308 0.3014 1"/>
      <geom name="ent06_v1" type="box" pos="0 -0.352 0.4" size="0.452 0.1 0.4" rgba="0.4936 0.2464 0.2412 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.4" size="0.452 0.452 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="4.7655 3.8 0" euler="0 0 1.5708">
      <geom name="ent07_v0" type="box" pos="0 0 0.575" size="0.2345 0.2345 0.025" rgba="0.5834 0.4606 0.2705 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.275" size="0.1407 0.1407 0.275" rgba="0.4667 0.3685 0.2164 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.3" size="0.2345 0.2345 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="4.25 5.2445 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.2405 0.425" size="0.3065 0.015 0.425" rgba="0.6989 0.5611 0.4132 1"/>
      <geom name="ent10_left" type="box" pos="-0.2915 0 0.425" size="0.015 0.2555 0.425" rgba="0.6989 0.5611 0.4132 1"/>
      <geom name="ent10_right" type="box" pos="0.2915 0 0.425" size="0.015 0.2555 0.425" rgba="0.6989 0.5611 0.4132 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2765 0.2255 0.015" rgba="0.6989 0.5611 0.4132 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2765 0.2255 0.015" rgba="0.6989 0.5611 0.4132 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.3065 0.2555 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3065 0.2555 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.43" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3065 0.015 0.425" size="0.3065 0.015 0.425" rgba="0.594 0.477 0.3513 1" mass="1"/>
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
    <body name="ent13" pos="4.05 0.272 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.257 0.35" size="0.299 0.015 0.35" rgba="0.53 0.3821 0.3315 1"/>
      <geom name="ent13_left" type="box" pos="-0.284 0 0.35" size="0.015 0.272 0.35" rgba="0.53 0.3821 0.3315 1"/>
      <geom name="ent13_right" type="box" pos="0.284 0 0.35" size="0.015 0.272 0.35" rgba="0.53 0.3821 0.3315 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.269 0.242 0.015" rgba="0.53 0.3821 0.3315 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.269 0.242 0.015" rgba="0.53 0.3821 0.3315 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.299 0.272 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.287 0.35" size="0.299 0.015 0.35" rgba="0.4505 0.3248 0.2818 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.239 0.242 0.015" rgba="0.371 0.2675 0.232 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.18 0.5703 0.96" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1025 0.1025 0.21" rgba="0.9006 0.7919 0.5954 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1025 0.1025 0.21" rgba="0.9006 0.7919 0.5954 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.8455 2.0583 0.6185" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1025 0.0745 0.0185" rgba="0.5551 0.192 0.2873 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1025 0.0745 0.0185" rgba="0.5551 0.192 0.2873 1"/>
    </body>
    <body name="ent17" mocap="true" pos="4.9218 3.6827 0.6075" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0405 0.076 0.0075" rgba="0.1328 0.0219 0.1744 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0405 0.076 0.0075" rgba="0.1328 0.0219 0.1744 1"/>
    </body>
    <body name="ent18" mocap="true" pos="4.787 0.5065 0.6495" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.045 0.045 0.0495" rgba="0.961 0.9236 0.8314 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.045 0.045 0.0495" rgba="0.961 0.9236 0.8314 1"/>
    </body>
    <body name="ent19" mocap="true" pos="4.6092 3.9173 0.6505" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.061 0.0355 0.0505" rgba="0.7969 0.2241 0.2323 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.061 0.0355 0.0505" rgba="0.7969 0.2241 0.2323 1"/>
    </body>
    <body name="ent20" mocap="true" pos="1.35 0.0907 1.2045" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.08 0.0045 0.0045" rgba="0.8702 0.7861 0.0717 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.08 0.0045 0.0045" rgba="0.8702 0.7861 0.0717 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.18 1.5297 0.755" euler="0 0 -1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0585 0.0585 0.005" rgba="0.9214 0.8684 0.9435 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0585 0.0585 0.005" rgba="0.9214 0.8684 0.9435 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.7913 5.1333 0.9495" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0595 0.0345 0.0495" rgba="0.7604 0.3322 0.1478 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0595 0.0345 0.0495" rgba="0.7604 0.3322 0.1478 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.54 1.05 0.8655" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.0555 0.0555 0.1155" rgba="0.6838 0.665 0.5837 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.0555 0.0555 0.1155" rgba="0.6838 0.665 0.5837 1"/>
    </body>
    <body name="ent24" mocap="true" pos="4.9218 3.9173 0.733" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.064 0.064 0.133" rgba="0.714 0.6249 0.6408 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.064 0.064 0.133" rgba="0.714 0.6249 0.6408 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.54 1.5297 0.8795" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.181 0.1555 0.1295" rgba="0.721 0.6512 0.3311 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.181 0.1555 0.1295" rgba="0.721 0.6512 0.3311 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.9305 0.4333 0.0995" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.0335 0.019 0.0095" rgba="0.9024 0.8119 0.3666 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.0335 0.019 0.0095" rgba="0.9024 0.8119 0.3666 1"/>
    </body>
    <body name="ent27" mocap="true" pos="4.4343 5.1317 0.0615" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0815 0.0815 0.0315" rgba="0.2402 0.4536 0.9257 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0815 0.0815 0.0315" rgba="0.2402 0.4536 0.9257 1"/>
    </body>
    <body name="ent28" mocap="true" pos="4.5485 2.0583 0.6135" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.154 0.1085 0.0135" rgba="0.3319 0.3005 0.3807 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.154 0.1085 0.0135" rgba="0.3319 0.3005 0.3807 1"/>
    </body>
    <body name="ent29" mocap="true" pos="1.6613 0.2723 1.3495" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.0745 0.0745 0.1495" rgba="0.3404 0.5405 0.6219 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.0745 0.0745 0.1495" rgba="0.3404 0.5405 0.6219 1"/>
    </body>
    <body name="ent30" mocap="true" pos="1.0387 0.2723 1.2495" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0595 0.035 0.0495" rgba="0.8531 0.3758 0.2454 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0595 0.035 0.0495" rgba="0.8531 0.3758 0.2454 1"/>
    </body>
    <body name="ent31" mocap="true" pos="3.8455 2.9417 0.716" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.0555 0.0555 0.116" rgba="0.8133 0.636 0.552 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.0555 0.0555 0.116" rgba="0.8133 0.636 0.552 1"/>
    </body>
    <body name="ent32" mocap="true" pos="3.15 5.3777 0.936" euler="0 0 3.1416">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.0925 0.0925 0.036" rgba="0.2811 0.5004 0.9126 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.0925 0.0925 0.036" rgba="0.2811 0.5004 0.9126 1"/>
    </body>
    <body name="ent33" mocap="true" pos="2.7913 5.3777 0.9475" euler="0 0 3.1416">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.095 0.057 0.0475" rgba="0.6735 0.7009 0.783 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.095 0.057 0.0475" rgba="0.6735 0.7009 0.783 1"/>
    </body>
    <body name="ent34" mocap="true" pos="4.0657 5.3573 0.0815" euler="0 0 3.1416">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.047 0.047 0.0515" rgba="0.93 0.8794 0.8147 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.047 0.047 0.0515" rgba="0.93 0.8794 0.8147 1"/>
    </body>
    <body name="ent35" mocap="true" pos="1.0387 0.0907 1.3185" euler="0 0 0">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.057 0.057 0.1185" rgba="0.7959 0.731 0.5942 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.057 0.057 0.1185" rgba="0.7959 0.731 0.5942 1"/>
    </body>
    <body name="ent36" mocap="true" pos="1.35 0.2723 1.2535" euler="0 0 0">
      <geom name="ent36_box" type="box" pos="0 0 0" size="0.064 0.0375 0.0535" rgba="0.8445 0.3389 0.1714 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 -50" size="0.064 0.0375 0.0535" rgba="0.8445 0.3389 0.1714 1"/>
    </body>
    <body name="ent37" mocap="true" pos="4.7655 3.9173 0.62" euler="0 0 1.5708">
      <geom name="ent37_box" type="box" pos="0 0 0" size="0.1105 0.08 0.02" rgba="0.6762 0.1909 0.2748 1"/>
      <geom name="ent37_ell" type="ellipsoid" pos="0 0 -50" size="0.1105 0.08 0.02" rgba="0.6762 0.1909 0.2748 1"/>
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
    <text name="lacma.seed" data="6"/>
    <text name="lacma.size" data="5 5.5"/>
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
    <text name="lacma.ent15" data="DeskLamp on=ent01 spot=5"/>
    <text name="lacma.ent16" data="Book on=ent00 spot=2"/>
    <text name="lacma.ent17" data="CellPhone on=ent07 spot=4"/>
    <text name="lacma.ent18" data="Mug on=ent03 spot=3"/>
    <text name="lacma.ent19" data="AlarmClock on=ent07 spot=1"/>
    <text name="lacma.ent20" data="Pencil on=ent04 spot=3"/>
    <text name="lacma.ent21" data="CD on=ent01 spot=4"/>
    <text name="lacma.ent22" data="AlarmClock on=ent02 spot=2"/>
    <text name="lacma.ent23" data="Statue on=ent01 spot=0"/>
    <text name="lacma.ent24" data="Statue on=ent07 spot=5"/>
    <text name="lacma.ent25" data="Box on=ent01 spot=1"/>
    <text name="lacma.ent26" data="KeyChain on=ent13 spot=0"/>
    <text name="lacma.ent27" data="Bowl on=ent10 spot=1"/>
    <text name="lacma.ent28" data="Laptop on=ent00 spot=4"/>
    <text name="lacma.ent29" data="Vase on=ent04 spot=2"/>
    <text name="lacma.ent30" data="AlarmClock on=ent04 spot=1"/>
    <text name="lacma.ent31" data="Statue on=ent00 spot=3"/>
    <text name="lacma.ent32" data="Bowl on=ent02 spot=3"/>
    <text name="lacma.ent33" data="TissueBox on=ent02 spot=5"/>
    <text name="lacma.ent34" data="Mug on=ent10 spot=5"/>
    <text name="lacma.ent35" data="Statue on=ent04 spot=4"/>
    <text name="lacma.ent36" data="AlarmClock on=ent04 spot=0"/>
    <text name="lacma.ent37" data="Book on=ent07 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="3.5 0.25 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
