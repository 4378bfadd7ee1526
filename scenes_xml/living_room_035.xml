<mujoco model="living_room_035">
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
    <light name="sun" directional="true" pos="2.875 2.5 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.875 2.5 0" size="0 0 0.05" rgba="0.5029 0.3726 0.2947 1"/>
    <geom name="wall_s" type="box" pos="2.875 -0.05 1.3" size="2.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.9194 0.8065 0.8394 1"/>
    <geom name="wall_n" type="box" pos="2.875 5.05 1.3" size="2.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.9194 0.8065 0.8394 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.5 1.3" size="0.05 2.5 1.3" contype="0" conaffinity="1" rgba="0.9194 0.8065 0.8394 1"/>
    <geom name="wall_e" type="box" pos="5.8 2.5 1.3" size="0.05 2.5 1.3" contype="0" conaffinity="1" rgba="0.9194 0.8065 0.8394 1"/>
    <geom name="ceiling" type="box" pos="2.875 2.5 2.65" size="2.975 2.6 0.05" group="1" rgba="0.9654 0.8468 0.8813 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="5.27 1.3 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="1.067 0.38 0.225" rgba="0.2882 0.4368 0.6351 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.38 0.4" size="1.067 0.1 0.4" rgba="0.2306 0.3495 0.5081 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="1.067 0.48 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.2335 0.9 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.727 0.2335 0.255" rgba="0.3285 0.1867 0.3067 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.727 0.2335 0.02" rgba="0.2628 0.1494 0.2454 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.727 0.2335 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.9 1.3 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.4635 0.278 0.025" rgba="0.5179 0.3323 0.1962 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.2781 0.1668 0.2" rgba="0.4143 0.2658 0.1569 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.4635 0.278 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="5.4775 4.35 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2725 0.2725 0.025" rgba="0.5625 0.4153 0.3632 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1635 0.1635 0.275" rgba="0.45 0.3322 0.2906 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2725 0.2725 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="5.27 2.95 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0.1 0.225" size="0.48 0.38 0.225" rgba="0.6607 0.2737 0.2603 1"/>
      <geom name="ent04_v1" type="box" pos="0 -0.38 0.4" size="0.48 0.1 0.4" rgba="0.5286 0.2189 0.2083 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.4" size="0.48 0.48 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="2.2 0.185 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 0 0.58" size="0.476 0.185 0.58" rgba="0.6697 0.5429 0.362 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.18" size="0.476 0.185 0.02" rgba="0.5358 0.4343 0.2896 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.6" size="0.476 0.185 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.2795 2.35 0" euler="0 0 -1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.43" size="0.615 0.2795 0.43" rgba="0.4181 0.3221 0.1051 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.88" size="0.615 0.2795 0.02" rgba="0.3345 0.2577 0.0841 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.45" size="0.615 0.2795 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="1.6 4.833 0" euler="0 0 3.1416">
      <geom name="ent07_v0" type="box" pos="0 0 0.26" size="0.167 0.167 0.26" rgba="0.3377 0.2876 0.2288 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.535" size="0.1503 0.1503 0.015" rgba="0.2702 0.2301 0.183 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.275" size="0.167 0.167 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent08" pos="0.2435 3.85 0" euler="0 0 -1.5708">
      <geom name="ent08_v0" type="box" pos="0 0 0.575" size="0.2435 0.2435 0.025" rgba="0.6714 0.3815 0.3149 1"/>
      <geom name="ent08_v1" type="box" pos="0 0 0.275" size="0.1461 0.1461 0.275" rgba="0.5371 0.3052 0.2519 1"/>
      <geom name="ent08_col" type="box" pos="0 0 0.3" size="0.2435 0.2435 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent09" pos="2.15 3 0" euler="0 0 1.5708">
      <geom name="ent09_v0" type="box" pos="0 0 0.19" size="0.3095 0.3095 0.19" rgba="0.5798 0.4435 0.4946 1"/>
      <geom name="ent09_v1" type="box" pos="0 0 0.4" size="0.3095 0.3095 0.02" rgba="0.4639 0.3548 0.3957 1"/>
      <geom name="ent09_col" type="box" pos="0 0 0.21" size="0.3095 0.3095 0.21" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent10" pos="3.5 0.2585 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.2435 0.425" size="0.31 0.015 0.425" rgba="0.6636 0.5373 0.3966 1"/>
      <geom name="ent10_left" type="box" pos="-0.295 0 0.425" size="0.015 0.2585 0.425" rgba="0.6636 0.5373 0.3966 1"/>
      <geom name="ent10_right" type="box" pos="0.295 0 0.425" size="0.015 0.2585 0.425" rgba="0.6636 0.5373 0.3966 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.28 0.2285 0.015" rgba="0.6636 0.5373 0.3966 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.28 0.2285 0.015" rgba="0.6636 0.5373 0.3966 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.31 0.2585 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.31 0.2585 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.49" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.31 0.015 0.425" size="0.31 0.015 0.425" rgba="0.564 0.4567 0.3371 1" mass="1"/>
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
    <body name="ent13" pos="4.2 4.7825 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.2025 0.35" size="0.239 0.015 0.35" rgba="0.5219 0.4013 0.2935 1"/>
      <geom name="ent13_left" type="box" pos="-0.224 0 0.35" size="0.015 0.2175 0.35" rgba="0.5219 0.4013 0.2935 1"/>
      <geom name="ent13_right" type="box" pos="0.224 0 0.35" size="0.015 0.2175 0.35" rgba="0.5219 0.4013 0.2935 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.209 0.1875 0.015" rgba="0.5219 0.4013 0.2935 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.209 0.1875 0.015" rgba="0.5219 0.4013 0.2935 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.239 0.2175 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2325 0.35" size="0.239 0.015 0.35" rgba="0.4436 0.3411 0.2495 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.179 0.1875 0.015" rgba="0.3653 0.2809 0.2054 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.2575 4.7425 0.858" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1875 0.1875 0.858" rgba="0.8443 0.7809 0.632 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1875 0.1875 0.858" rgba="0.8443 0.7809 0.632 1"/>
    </body>
    <body name="ent16" mocap="true" pos="4.98 1.3 0.5705" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.169 0.1445 0.1205" rgba="0.7961 0.5324 0.4516 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.169 0.1445 0.1205" rgba="0.7961 0.5324 0.4516 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.2435 3.7283 0.6135" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.027 0.0965 0.0135" rgba="0.1567 0.1491 0.182 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.027 0.0965 0.0135" rgba="0.1567 0.1491 0.182 1"/>
    </body>
    <body name="ent18" mocap="true" pos="5.2958 4.2137 0.61" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0355 0.0205 0.01" rgba="0.9294 0.7917 0.2752 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0355 0.0205 0.01" rgba="0.9294 0.7917 0.2752 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.1397 2.35 0.905" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.044 0.0285 0.005" rgba="0.1209 0.5042 0.8768 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.044 0.0285 0.005" rgba="0.1209 0.5042 0.8768 1"/>
    </body>
    <body name="ent20" mocap="true" pos="1.9 1.439 0.6" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.075 0.075 0.15" rgba="0.2895 0.5673 0.5498 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.075 0.075 0.15" rgba="0.2895 0.5673 0.5498 1"/>
    </body>
    <body name="ent21" mocap="true" pos="5.6592 4.4863 0.733" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.064 0.064 0.133" rgba="0.8011 0.6378 0.678 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.064 0.064 0.133" rgba="0.8011 0.6378 0.678 1"/>
    </body>
    <body name="ent22" mocap="true" pos="1.591 1.439 0.4685" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.1005 0.073 0.0185" rgba="0.6275 0.2221 0.2278 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.1005 0.073 0.0185" rgba="0.6275 0.2221 0.2278 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.2335 0.7788 0.561" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.038 0.022 0.011" rgba="0.7978 0.7049 0.2783 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.038 0.022 0.011" rgba="0.7978 0.7049 0.2783 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.4058 3.9717 0.646" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.092 0.055 0.046" rgba="0.6335 0.7484 0.8936 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.092 0.055 0.046" rgba="0.6335 0.7484 0.8936 1"/>
    </body>
    <body name="ent25" mocap="true" pos="4.98 0.5887 0.5805" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.183 0.157 0.1305" rgba="0.7973 0.6695 0.4679 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.183 0.157 0.1305" rgba="0.7973 0.6695 0.4679 1"/>
    </body>
    <body name="ent26" mocap="true" pos="5.4775 4.2137 0.6055" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.0705 0.0055 0.0055" rgba="0.1305 0.217 0.6473 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.0705 0.0055 0.0055" rgba="0.1305 0.217 0.6473 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.2435 3.9717 0.734" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.067 0.067 0.134" rgba="0.2833 0.5687 0.5647 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.067 0.067 0.134" rgba="0.2833 0.5687 0.5647 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.4058 3.7283 0.6065" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0795 0.0065 0.0065" rgba="0.1701 0.2055 0.7094 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0795 0.0065 0.0065" rgba="0.1701 0.2055 0.7094 1"/>
    </body>
    <body name="ent29" mocap="true" pos="1.591 1.161 0.4685" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.1025 0.0745 0.0185" rgba="0.582 0.1804 0.2032 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.1025 0.0745 0.0185" rgba="0.582 0.1804 0.2032 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0 0 -50" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0 0 -50" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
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
    <text name="lacma.seed" data="35"/>
    <text name="lacma.size" data="5.75 5"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="ArmChair"/>
    <text name="lacma.ent05" data="Shelf"/>
    <text name="lacma.ent06" data="Dresser"/>
    <text name="lacma.ent07" data="GarbageCan"/>
    <text name="lacma.ent08" data="SideTable"/>
    <text name="lacma.ent09" data="Ottoman"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent00 spot=0"/>
    <text name="lacma.ent17" data="RemoteControl on=ent08 spot=3"/>
    <text name="lacma.ent18" data="KeyChain on=ent03 spot=0"/>
    <text name="lacma.ent19" data="CreditCard on=ent06 spot=3"/>
    <text name="lacma.ent20" data="Vase on=ent02 spot=0"/>
    <text name="lacma.ent21" data="Statue on=ent03 spot=5"/>
    <text name="lacma.ent22" data="Book on=ent02 spot=1"/>
    <text name="lacma.ent23" data="KeyChain on=ent01 spot=1"/>
    <text name="lacma.ent24" data="TissueBox on=ent08 spot=0"/>
    <text name="lacma.ent25" data="Box on=ent00 spot=1"/>
    <text name="lacma.ent26" data="Pen on=ent03 spot=2"/>
    <text name="lacma.ent27" data="Vase on=ent08 spot=2"/>
    <text name="lacma.ent28" data="Pen on=ent08 spot=1"/>
    <text name="lacma.ent29" data="Book on=ent02 spot=4"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1 3.5 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
