<mujoco model="bathroom_021">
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
    <light name="sun" directional="true" pos="1.75 1.875 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.75 1.875 0" size="0 0 0.05" rgba="0.802 0.8574 0.8048 1"/>
    <geom name="wall_s" type="box" pos="1.75 -0.05 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8685 0.8537 0.7508 1"/>
    <geom name="wall_n" type="box" pos="1.75 3.8 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8685 0.8537 0.7508 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.8685 0.8537 0.7508 1"/>
    <geom name="wall_e" type="box" pos="3.55 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.8685 0.8537 0.7508 1"/>
    <geom name="ceiling" type="box" pos="1.75 1.875 2.65" size="1.85 1.975 0.05" group="1" rgba="0.912 0.8964 0.7883 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.141 0.65 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1386 0.259 0.21" rgba="0.9769 0.8856 0.8902 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.259 0.375" size="0.231 0.1 0.375" rgba="0.7816 0.7085 0.7121 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.231 0.359 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="1.85 3.4755 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.3985 0.2745 0.4" rgba="0.8189 0.8681 0.859 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2145 0.46" size="0.3985 0.06 0.46" rgba="0.6551 0.6945 0.6872 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.3985 0.2745 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.05 0.3785 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.757 0.3785 0.075" rgba="0.8956 0.8711 0.9164 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.3285 0.275" size="0.757 0.05 0.275" rgba="0.7165 0.6969 0.7332 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.757 0.3785 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.2955 2 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.032 0.2955 0.44" rgba="0.7092 0.8028 0.7435 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.032 0.2955 0.02" rgba="0.5673 0.6422 0.5948 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.032 0.2955 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.2 0.1575 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1575 0.1575 0.26" rgba="0.3137 0.3089 0.2558 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1418 0.1418 0.015" rgba="0.2509 0.2471 0.2046 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1575 0.1575 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="2.85 0.069 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 -0.049 0.85" size="0.23 0.02 0.25" rgba="0.628 0.7673 0.7469 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.23 0.069 0.02" rgba="0.5024 0.6138 0.5975 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.23 0.069 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="3.306 2.8 0" euler="0 0 1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.4995 0.194 0.58" rgba="0.6283 0.5011 0.4872 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.4995 0.194 0.02" rgba="0.5026 0.4009 0.3898 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.4995 0.194 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3.241 1.4 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.244 0.425" size="0.311 0.015 0.425" rgba="0.5883 0.4474 0.363 1"/>
      <geom name="ent10_left" type="box" pos="-0.296 0 0.425" size="0.015 0.259 0.425" rgba="0.5883 0.4474 0.363 1"/>
      <geom name="ent10_right" type="box" pos="0.296 0 0.425" size="0.015 0.259 0.425" rgba="0.5883 0.4474 0.363 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.281 0.229 0.015" rgba="0.5883 0.4474 0.363 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.281 0.229 0.015" rgba="0.5883 0.4474 0.363 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.311 0.259 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.311 0.259 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.311 0.015 0.425" size="0.311 0.015 0.425" rgba="0.5001 0.3803 0.3086 1"/>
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
    <body name="ent13" pos="0.4 3.5275 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.2075 0.35" size="0.2445 0.015 0.35" rgba="0.5115 0.4008 0.2256 1"/>
      <geom name="ent13_left" type="box" pos="-0.2295 0 0.35" size="0.015 0.2225 0.35" rgba="0.5115 0.4008 0.2256 1"/>
      <geom name="ent13_right" type="box" pos="0.2295 0 0.35" size="0.015 0.2225 0.35" rgba="0.5115 0.4008 0.2256 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2145 0.1925 0.015" rgba="0.5115 0.4008 0.2256 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2145 0.1925 0.015" rgba="0.5115 0.4008 0.2256 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2445 0.2225 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2375 0.35" size="0.2445 0.015 0.35" rgba="0.4348 0.3407 0.1918 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.1845 0.1925 0.015" rgba="0.358 0.2805 0.1579 1"/>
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
    <body name="ent15" mocap="true" pos="1.85 3.63 0.951" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.04 0.1005 0.151" rgba="0.7288 0.818 0.7434 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.04 0.1005 0.151" rgba="0.7288 0.818 0.7434 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.932 0.7386 0.4355" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.0465 0.031 0.0155" rgba="0.98 0.7737 0.8588 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.0465 0.031 0.0155" rgba="0.98 0.7737 0.8588 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.471 2 0.931" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.1375 0.1375 0.011" rgba="0.5202 0.2384 0.5232 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.1375 0.1375 0.011" rgba="0.5202 0.2384 0.5232 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.12 2.912 0.9745" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.0545 0.0545 0.0545" rgba="0.98 0.9389 0.9023 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.0545 0.0545 0.0545" rgba="0.98 0.9389 0.9023 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.932 0.5614 0.5415" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.039 0.039 0.1215" rgba="0.2547 0.5022 0.8712 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.039 0.039 0.1215" rgba="0.2547 0.5022 0.8712 1"/>
    </body>
    <body name="ent20" mocap="true" pos="2.85 0.088 1.2585" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.141 0.0235 0.1885" rgba="0.2318 0.5371 0.9008 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.141 0.0235 0.1885" rgba="0.2318 0.5371 0.9008 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.35 0.5614 0.5545" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.043 0.043 0.1345" rgba="0.1228 0.4799 0.8334 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.043 0.043 0.1345" rgba="0.1228 0.4799 0.8334 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.232 2.8 1.2095" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.1175 0.1175 0.0095" rgba="0.5387 0.3036 0.5499 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.1175 0.1175 0.0095" rgba="0.5387 0.3036 0.5499 1"/>
    </body>
    <body name="ent23" mocap="true" pos="1.687 0.12 0.1655" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.046 0.0305 0.0155" rgba="0.882 0.7664 0.8102 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.046 0.0305 0.0155" rgba="0.882 0.7664 0.8102 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.12 2 0.9385" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.046 0.032 0.0185" rgba="0.98 0.9132 0.1918 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.046 0.032 0.0185" rgba="0.98 0.9132 0.1918 1"/>
    </body>
    <body name="ent25" mocap="true" pos="1.687 0.637 0.3665" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.072 0.072 0.2165" rgba="0.481 0.1568 0.1127 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.072 0.072 0.2165" rgba="0.481 0.1568 0.1127 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.471 2.912 1.053" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0425 0.0425 0.133" rgba="0.1809 0.5583 0.9452 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0425 0.0425 0.133" rgba="0.1809 0.5583 0.9452 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.67 0.088 1.256" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.1395 0.0235 0.186" rgba="0.2273 0.6075 0.9209 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.1395 0.0235 0.186" rgba="0.2273 0.6075 0.9209 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.1285 3.321 0.815" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.045 0.03 0.015" rgba="0.9788 0.6723 0.7414 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.045 0.03 0.015" rgba="0.9788 0.6723 0.7414 1"/>
    </body>
    <body name="ent29" mocap="true" pos="3.232 2.4205 1.2465" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.093 0.056 0.0465" rgba="0.5491 0.6751 0.8312 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.093 0.056 0.0465" rgba="0.5491 0.6751 0.8312 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.35 0.65 0.5125" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.036 0.036 0.0925" rgba="0.3847 0.6615 0.3474 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.036 0.036 0.0925" rgba="0.3847 0.6615 0.3474 1"/>
    </body>
    <body name="ent31" mocap="true" pos="2.932 0.65 0.656" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.0785 0.0785 0.236" rgba="0.56 0.241 0.1667 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.0785 0.0785 0.236" rgba="0.56 0.241 0.1667 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.12 1.088 0.966" euler="0 0 -1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.092 0.055 0.046" rgba="0.5906 0.8101 0.8268 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.092 0.055 0.046" rgba="0.5906 0.8101 0.8268 1"/>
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
    <text name="lacma.room_type" data="bathroom"/>
    <text name="lacma.seed" data="21"/>
    <text name="lacma.size" data="3.5 3.75"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent06" data="Shelf"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=3"/>
    <text name="lacma.ent16" data="SoapBar on=ent00 spot=2"/>
    <text name="lacma.ent17" data="Cloth on=ent03 spot=0"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent03 spot=4"/>
    <text name="lacma.ent19" data="SprayBottle on=ent00 spot=1"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=0"/>
    <text name="lacma.ent21" data="SprayBottle on=ent00 spot=4"/>
    <text name="lacma.ent22" data="Cloth on=ent06 spot=0"/>
    <text name="lacma.ent23" data="SoapBar on=ent02 spot=5"/>
    <text name="lacma.ent24" data="DishSponge on=ent03 spot=3"/>
    <text name="lacma.ent25" data="Plunger on=ent02 spot=2"/>
    <text name="lacma.ent26" data="SprayBottle on=ent03 spot=1"/>
    <text name="lacma.ent27" data="HandTowel on=ent05 spot=1"/>
    <text name="lacma.ent28" data="SoapBar on=ent01 spot=1"/>
    <text name="lacma.ent29" data="TissueBox on=ent06 spot=1"/>
    <text name="lacma.ent30" data="SoapBottle on=ent00 spot=3"/>
    <text name="lacma.ent31" data="Plunger on=ent00 spot=0"/>
    <text name="lacma.ent32" data="TissueBox on=ent03 spot=5"/>
  </custom>
  <keyframe>
    <key name="start" qpos="3 2 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
