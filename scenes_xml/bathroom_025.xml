<mujoco model="bathroom_025">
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
    <light name="sun" directional="true" pos="2 1.625 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2 1.625 0" size="0 0 0.05" rgba="0.7916 0.7562 0.8455 1"/>
    <geom name="wall_s" type="box" pos="2 -0.05 1.3" size="2.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.849 0.8739 0.7462 1"/>
    <geom name="wall_n" type="box" pos="2 3.3 1.3" size="2.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.849 0.8739 0.7462 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.625 1.3" size="0.05 1.625 1.3" contype="0" conaffinity="1" rgba="0.849 0.8739 0.7462 1"/>
    <geom name="wall_e" type="box" pos="4.05 1.625 1.3" size="0.05 1.625 1.3" contype="0" conaffinity="1" rgba="0.849 0.8739 0.7462 1"/>
    <geom name="ceiling" type="box" pos="2 1.625 2.65" size="2.1 1.725 0.05" group="1" rgba="0.8914 0.9175 0.7835 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="1 0.3725 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1437 0.2725 0.21" rgba="0.9199 0.98 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.2725 0.375" size="0.2395 0.1 0.375" rgba="0.7359 0.784 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.2395 0.3725 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="1.85 2.922 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.476 0.328 0.4" rgba="0.8432 0.896 0.9739 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.268 0.46" size="0.476 0.06 0.46" rgba="0.6745 0.7168 0.7791 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.476 0.328 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.45 0.457 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.914 0.457 0.075" rgba="0.9556 0.8873 0.9678 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.407 0.275" size="0.914 0.05 0.275" rgba="0.7645 0.7099 0.7742 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.914 0.457 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="3.669 2.2 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.8975 0.331 0.44" rgba="0.7047 0.7264 0.6437 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.8975 0.331 0.02" rgba="0.5638 0.5811 0.5149 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.8975 0.331 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.82 1 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.18 0.18 0.26" rgba="0.3698 0.3391 0.2848 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.162 0.162 0.015" rgba="0.2959 0.2713 0.2279 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.18 0.18 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.068 2.15 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 -0.048 0.85" size="0.226 0.02 0.25" rgba="0.699 0.7689 0.7837 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.226 0.068 0.02" rgba="0.5592 0.6151 0.627 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.226 0.068 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.166 0.75 0" euler="0 0 -1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.4265 0.166 0.58" rgba="0.6221 0.5716 0.463 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.4265 0.166 0.02" rgba="0.4976 0.4573 0.3704 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.4265 0.166 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.75 2.9815 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.2535 0.425" size="0.322 0.015 0.425" rgba="0.5892 0.532 0.3688 1"/>
      <geom name="ent10_left" type="box" pos="-0.307 0 0.425" size="0.015 0.2685 0.425" rgba="0.5892 0.532 0.3688 1"/>
      <geom name="ent10_right" type="box" pos="0.307 0 0.425" size="0.015 0.2685 0.425" rgba="0.5892 0.532 0.3688 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.292 0.2385 0.015" rgba="0.5892 0.532 0.3688 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.292 0.2385 0.015" rgba="0.5892 0.532 0.3688 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.322 0.2685 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.322 0.2685 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.322 0.015 0.425" size="0.322 0.015 0.425" rgba="0.5008 0.4522 0.3135 1"/>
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
    <body name="ent13" pos="2.8 3.0115 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.2235 0.35" size="0.2625 0.015 0.35" rgba="0.6038 0.3933 0.3166 1"/>
      <geom name="ent13_left" type="box" pos="-0.2475 0 0.35" size="0.015 0.2385 0.35" rgba="0.6038 0.3933 0.3166 1"/>
      <geom name="ent13_right" type="box" pos="0.2475 0 0.35" size="0.015 0.2385 0.35" rgba="0.6038 0.3933 0.3166 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2325 0.2085 0.015" rgba="0.6038 0.3933 0.3166 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2325 0.2085 0.015" rgba="0.6038 0.3933 0.3166 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2625 0.2385 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2535 0.35" size="0.2625 0.015 0.35" rgba="0.5132 0.3343 0.2692 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2025 0.2085 0.015" rgba="0.4227 0.2753 0.2217 1"/>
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
    <body name="ent15" mocap="true" pos="1.494 2.714 0.94" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0375 0.0935 0.14" rgba="0.706 0.7822 0.8795 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0375 0.0935 0.14" rgba="0.706 0.7822 0.8795 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.458 2.9775 0.9335" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.041 0.0275 0.0135" rgba="0.98 0.6355 0.8411 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.041 0.0275 0.0135" rgba="0.98 0.6355 0.8411 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.9063 0.595 0.4305" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.13 0.13 0.0105" rgba="0.559 0.2975 0.6138 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.13 0.13 0.0105" rgba="0.559 0.2975 0.6138 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.0937 0.15 0.4765" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.0565 0.0565 0.0565" rgba="0.9176 0.8972 0.9031 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.0565 0.0565 0.0565" rgba="0.9176 0.8972 0.9031 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.458 1.4225 1.052" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.0425 0.0425 0.132" rgba="0.183 0.4782 0.8266 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.0425 0.0425 0.132" rgba="0.183 0.4782 0.8266 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.086 1.974 1.2845" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.1605 0.027 0.2145" rgba="0.3549 0.6635 0.9251 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.1605 0.027 0.2145" rgba="0.3549 0.6635 0.9251 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.244 0.794 0.16" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.123 0.123 0.01" rgba="0.4711 0.3018 0.5788 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.123 0.123 0.01" rgba="0.4711 0.3018 0.5788 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.244 0.12 0.16" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.127 0.127 0.01" rgba="0.5082 0.3265 0.6201 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.127 0.127 0.01" rgba="0.5082 0.3265 0.6201 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.88 1.4225 1.0035" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0325 0.0325 0.0835" rgba="0.3295 0.6882 0.3961 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0325 0.0325 0.0835" rgba="0.3295 0.6882 0.3961 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.212 1.0565 1.3165" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0375 0.0375 0.1165" rgba="0.1394 0.5241 0.8619 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0375 0.0375 0.1165" rgba="0.1394 0.5241 0.8619 1"/>
    </body>
    <body name="ent25" mocap="true" pos="1 0.595 0.4355" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.047 0.0315 0.0155" rgba="0.9623 0.6879 0.8266 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.047 0.0315 0.0155" rgba="0.9623 0.6879 0.8266 1"/>
    </body>
    <body name="ent26" mocap="true" pos="1.656 0.12 0.159" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.113 0.113 0.009" rgba="0.5785 0.2445 0.5723 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.113 0.113 0.009" rgba="0.5785 0.2445 0.5723 1"/>
    </body>
    <body name="ent27" mocap="true" pos="3.88 2.2 1.0675" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.059 0.059 0.1475" rgba="0.2335 0.5891 0.3495 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.059 0.059 0.1475" rgba="0.2335 0.5891 0.3495 1"/>
    </body>
    <body name="ent28" mocap="true" pos="1 0.15 0.6595" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.08 0.08 0.2395" rgba="0.5313 0.2013 0.1192 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.08 0.08 0.2395" rgba="0.5313 0.2013 0.1192 1"/>
    </body>
    <body name="ent29" mocap="true" pos="1.656 0.794 0.165" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.045 0.03 0.015" rgba="0.9541 0.7646 0.87 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.045 0.03 0.015" rgba="0.9541 0.7646 0.87 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.12 0.4435 1.2975" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.038 0.038 0.0975" rgba="0.3464 0.6853 0.4253 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.038 0.038 0.0975" rgba="0.3464 0.6853 0.4253 1"/>
    </body>
    <body name="ent31" mocap="true" pos="1.0937 0.595 0.562" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.057 0.057 0.142" rgba="0.1909 0.633 0.2428 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.057 0.057 0.142" rgba="0.1909 0.633 0.2428 1"/>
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
    <text name="lacma.room_type" data="bathroom"/>
    <text name="lacma.seed" data="25"/>
    <text name="lacma.size" data="4 3.25"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent06" data="Shelf"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=2"/>
    <text name="lacma.ent16" data="SoapBar on=ent03 spot=2"/>
    <text name="lacma.ent17" data="Cloth on=ent00 spot=1"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent00 spot=5"/>
    <text name="lacma.ent19" data="SprayBottle on=ent03 spot=1"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=2"/>
    <text name="lacma.ent21" data="Cloth on=ent02 spot=2"/>
    <text name="lacma.ent22" data="Cloth on=ent02 spot=5"/>
    <text name="lacma.ent23" data="SoapBottle on=ent03 spot=4"/>
    <text name="lacma.ent24" data="SprayBottle on=ent06 spot=1"/>
    <text name="lacma.ent25" data="SoapBar on=ent00 spot=0"/>
    <text name="lacma.ent26" data="Cloth on=ent02 spot=4"/>
    <text name="lacma.ent27" data="ScrubBrush on=ent03 spot=3"/>
    <text name="lacma.ent28" data="Plunger on=ent00 spot=3"/>
    <text name="lacma.ent29" data="SoapBar on=ent02 spot=1"/>
    <text name="lacma.ent30" data="SoapBottle on=ent06 spot=5"/>
    <text name="lacma.ent31" data="ScrubBrush on=ent00 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.25 1.25 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
