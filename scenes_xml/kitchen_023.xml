<mujoco model="kitchen_023">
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
    <light name="sun" directional="true" pos="3.125 2.875 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.125 2.875 0" size="0 0 0.05" rgba="0.6983 0.7352 0.5611 1"/>
    <geom name="wall_s" type="box" pos="3.125 -0.05 1.3" size="3.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.8636 0.7822 0.7767 1"/>
    <geom name="wall_n" type="box" pos="3.125 5.8 1.3" size="3.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.8636 0.7822 0.7767 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.875 1.3" size="0.05 2.875 1.3" contype="0" conaffinity="1" rgba="0.8636 0.7822 0.7767 1"/>
    <geom name="wall_e" type="box" pos="6.3 2.875 1.3" size="0.05 2.875 1.3" contype="0" conaffinity="1" rgba="0.8636 0.7822 0.7767 1"/>
    <geom name="ceiling" type="box" pos="3.125 2.875 2.65" size="3.225 2.975 0.05" group="1" rgba="0.9068 0.8213 0.8156 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="5.9285 2.6 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="1.1665 0.3215 0.44" rgba="0.8017 0.7785 0.6982 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="1.1665 0.3215 0.02" rgba="0.6413 0.6228 0.5586 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="1.1665 0.3215 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="1.65 0.3315 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.481 0.3315 0.4" rgba="0.7938 0.8691 0.8643 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2715 0.46" size="0.481 0.06 0.46" rgba="0.6351 0.6953 0.6914 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.481 0.3315 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3.5 5.3965 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.456 0.3535 0.45" rgba="0.1817 0.2229 0.21 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.426 0.3235 0.01" rgba="0.1454 0.1783 0.168 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.456 0.3535 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="1.6 5.4255 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.8125 0.3245 0.44" rgba="0.7805 0.7382 0.7756 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.8125 0.3245 0.02" rgba="0.6244 0.5905 0.6205 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.8125 0.3245 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.7 2.15 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.7845 0.5045 0.025" rgba="0.54 0.3585 0.1707 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.4707 0.3027 0.355" rgba="0.432 0.2868 0.1366 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.7845 0.5045 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="5.2 5.5965 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1535 0.1535 0.26" rgba="0.339 0.3845 0.2213 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1381 0.1381 0.015" rgba="0.2712 0.3076 0.177 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1535 0.1535 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="6.075 4.45 0" euler="0 0 1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.45 0.175 0.58" rgba="0.6945 0.6077 0.3659 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.45 0.175 0.02" rgba="0.5556 0.4862 0.2927 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.45 0.175 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="4.4 0.3485 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.3335 0.9" size="0.3875 0.015 0.9" rgba="0.8691 0.8828 0.8823 1"/>
      <geom name="ent10_left" type="box" pos="-0.3725 0 0.9" size="0.015 0.3485 0.9" rgba="0.8691 0.8828 0.8823 1"/>
      <geom name="ent10_right" type="box" pos="0.3725 0 0.9" size="0.015 0.3485 0.9" rgba="0.8691 0.8828 0.8823 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.3575 0.3185 0.015" rgba="0.8691 0.8828 0.8823 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.3575 0.3185 0.015" rgba="0.8691 0.8828 0.8823 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.3875 0.3485 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3875 0.3485 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="43.82" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3875 0.015 0.9" size="0.3875 0.015 0.9" rgba="0.7387 0.7504 0.75 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="1.0845 5.5485 0.92" euler="0 0 3.1416">
      <geom name="ent11_back" type="box" pos="0 -0.1865 0.16" size="0.277 0.015 0.16" rgba="0.1679 0.2253 0.1366 1"/>
      <geom name="ent11_left" type="box" pos="-0.262 0 0.16" size="0.015 0.2015 0.16" rgba="0.1679 0.2253 0.1366 1"/>
      <geom name="ent11_right" type="box" pos="0.262 0 0.16" size="0.015 0.2015 0.16" rgba="0.1679 0.2253 0.1366 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.247 0.1715 0.015" rgba="0.1679 0.2253 0.1366 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.247 0.1715 0.015" rgba="0.1679 0.2253 0.1366 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.277 0.2015 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.277 0.2015 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="42.0" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.277 0.015 0.16" size="0.277 0.015 0.16" rgba="0.1427 0.1915 0.1161 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="0.2495 0.4 0" euler="0 0 -1.5708">
      <geom name="ent12_back" type="box" pos="0 -0.2345 0.425" size="0.299 0.015 0.425" rgba="0.543 0.4243 0.3787 1"/>
      <geom name="ent12_left" type="box" pos="-0.284 0 0.425" size="0.015 0.2495 0.425" rgba="0.543 0.4243 0.3787 1"/>
      <geom name="ent12_right" type="box" pos="0.284 0 0.425" size="0.015 0.2495 0.425" rgba="0.543 0.4243 0.3787 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.269 0.2195 0.015" rgba="0.543 0.4243 0.3787 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.269 0.2195 0.015" rgba="0.543 0.4243 0.3787 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.299 0.2495 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.299 0.2495 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="42.32" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.299 0.015 0.425" size="0.299 0.015 0.425" rgba="0.4615 0.3607 0.3219 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="0.2595 3.1 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2445 0.35" size="0.285 0.015 0.35" rgba="0.5286 0.3959 0.3612 1"/>
      <geom name="ent13_left" type="box" pos="-0.27 0 0.35" size="0.015 0.2595 0.35" rgba="0.5286 0.3959 0.3612 1"/>
      <geom name="ent13_right" type="box" pos="0.27 0 0.35" size="0.015 0.2595 0.35" rgba="0.5286 0.3959 0.3612 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.255 0.2295 0.015" rgba="0.5286 0.3959 0.3612 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.255 0.2295 0.015" rgba="0.5286 0.3959 0.3612 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.285 0.2595 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2745 0.35" size="0.285 0.015 0.35" rgba="0.4493 0.3365 0.307 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.225 0.2295 0.015" rgba="0.37 0.2771 0.2528 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="1.65 0.5272 0.95" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.04 0.1 0.15" rgba="0.7053 0.7503 0.8059 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.04 0.1 0.15" rgba="0.7053 0.7503 0.8059 1"/>
    </body>
    <body name="ent16" mocap="true" pos="6.1625 4.75 1.2405" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.0405 0.0405 0.0405" rgba="0.81 0.0456 0.081 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.0405 0.0405 0.0405" rgba="0.81 0.0456 0.081 1"/>
    </body>
    <body name="ent17" mocap="true" pos="5.9285 3.1832 0.958" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.0975 0.0975 0.038" rgba="0.2772 0.5131 0.8316 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.0975 0.0975 0.038" rgba="0.2772 0.5131 0.8316 1"/>
    </body>
    <body name="ent18" mocap="true" pos="6.1625 4.45 1.251" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0465 0.0465 0.051" rgba="0.8621 0.8484 0.8094 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0465 0.0465 0.051" rgba="0.8621 0.8484 0.8094 1"/>
    </body>
    <body name="ent19" mocap="true" pos="4.223 1.8978 0.7695" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.146 0.0195 0.0095" rgba="0.7132 0.7768 0.7634 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.146 0.0195 0.0095" rgba="0.7132 0.7768 0.7634 1"/>
    </body>
    <body name="ent20" mocap="true" pos="5.9285 2.7944 0.9565" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.052 0.0365 0.0365" rgba="0.6182 0.4323 0.1942 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.052 0.0365 0.0365" rgba="0.6182 0.4323 0.1942 1"/>
    </body>
    <body name="ent21" mocap="true" pos="1.6 5.5877 0.9335" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.1145 0.1145 0.0135" rgba="0.98 0.9052 0.9544 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.1145 0.1145 0.0135" rgba="0.98 0.9052 0.9544 1"/>
    </body>
    <body name="ent22" mocap="true" pos="5.9285 2.0168 0.95" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.025 0.025 0.03" rgba="0.9392 0.8468 0.8718 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.025 0.025 0.03" rgba="0.9392 0.8468 0.8718 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.177 1.8978 0.7955" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.051 0.0355 0.0355" rgba="0.5314 0.5246 0.1875 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.051 0.0355 0.0355" rgba="0.5314 0.5246 0.1875 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.6 5.2633 0.958" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.097 0.097 0.038" rgba="0.3357 0.4745 0.8536 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.097 0.097 0.038" rgba="0.3357 0.4745 0.8536 1"/>
    </body>
    <body name="ent25" mocap="true" pos="4.4 0.5078 0.9255" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.086 0.086 0.0755" rgba="0.4633 0.7681 0.3305 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.086 0.086 0.0755" rgba="0.4633 0.7681 0.3305 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.7 2.4022 0.7975" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.096 0.096 0.0375" rgba="0.2768 0.5119 0.8635 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.096 0.096 0.0375" rgba="0.2768 0.5119 0.8635 1"/>
    </body>
    <body name="ent27" mocap="true" pos="5.9285 1.6279 0.978" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.053 0.053 0.058" rgba="0.8449 0.9389 0.8364 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.053 0.053 0.058" rgba="0.8449 0.9389 0.8364 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.4125 2.9875 0.1" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0835 0.0195 0.01" rgba="0.6944 0.7644 0.7961 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0835 0.0195 0.01" rgba="0.6944 0.7644 0.7961 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2.1417 5.2633 1.0375" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.107 0.0855 0.1175" rgba="0.648 0.5925 0.6888 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.107 0.0855 0.1175" rgba="0.648 0.5925 0.6888 1"/>
    </body>
    <body name="ent30" mocap="true" pos="5.9875 4.15 1.207" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0945 0.014 0.007" rgba="0.8644 0.8274 0.8107 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0945 0.014 0.007" rgba="0.8644 0.8274 0.8107 1"/>
    </body>
    <body name="ent31" mocap="true" pos="5.9285 3.5721 0.9525" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.0375 0.0375 0.0325" rgba="0.9266 0.1763 0.1649 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.0375 0.0375 0.0325" rgba="0.9266 0.1763 0.1649 1"/>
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
    <text name="lacma.room_type" data="kitchen"/>
    <text name="lacma.seed" data="23"/>
    <text name="lacma.size" data="6.25 5.75"/>
    <text name="lacma.ent00" data="CounterTop"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="StoveBurner"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="DiningTable"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="Shelf"/>
    <text name="lacma.ent10" data="Fridge"/>
    <text name="lacma.ent11" data="Microwave"/>
    <text name="lacma.ent12" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=0"/>
    <text name="lacma.ent16" data="Apple on=ent06 spot=5"/>
    <text name="lacma.ent17" data="Bowl on=ent00 spot=3"/>
    <text name="lacma.ent18" data="Mug on=ent06 spot=3"/>
    <text name="lacma.ent19" data="Knife on=ent04 spot=5"/>
    <text name="lacma.ent20" data="Potato on=ent00 spot=1"/>
    <text name="lacma.ent21" data="Plate on=ent03 spot=3"/>
    <text name="lacma.ent22" data="Egg on=ent00 spot=2"/>
    <text name="lacma.ent23" data="Potato on=ent04 spot=4"/>
    <text name="lacma.ent24" data="Bowl on=ent03 spot=0"/>
    <text name="lacma.ent25" data="Lettuce on=ent10 spot=0"/>
    <text name="lacma.ent26" data="Bowl on=ent04 spot=0"/>
    <text name="lacma.ent27" data="Mug on=ent00 spot=4"/>
    <text name="lacma.ent28" data="Spoon on=ent13 spot=1"/>
    <text name="lacma.ent29" data="Kettle on=ent03 spot=1"/>
    <text name="lacma.ent30" data="ButterKnife on=ent06 spot=1"/>
    <text name="lacma.ent31" data="Tomato on=ent00 spot=5"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.25 1.75 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
