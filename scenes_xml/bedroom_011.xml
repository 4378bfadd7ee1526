<mujoco model="bedroom_011">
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
    <light name="sun" directional="true" pos="2.875 2 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.875 2 0" size="0 0 0.05" rgba="0.599 0.5078 0.3962 1"/>
    <geom name="wall_s" type="box" pos="2.875 -0.05 1.3" size="2.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8472 0.8673 0.7556 1"/>
    <geom name="wall_n" type="box" pos="2.875 4.05 1.3" size="2.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8472 0.8673 0.7556 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2 1.3" size="0.05 2 1.3" contype="0" conaffinity="1" rgba="0.8472 0.8673 0.7556 1"/>
    <geom name="wall_e" type="box" pos="5.8 2 1.3" size="0.05 2 1.3" contype="0" conaffinity="1" rgba="0.8472 0.8673 0.7556 1"/>
    <geom name="ceiling" type="box" pos="2.875 2 2.65" size="2.975 2.1 0.05" group="1" rgba="0.8896 0.9107 0.7934 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.45 3.111 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.711 0.839 0.3" rgba="0.8976 0.8582 0.9278 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.839 0.5" size="0.711 0.05 0.5" rgba="0.718 0.6866 0.7423 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.711 0.889 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.85 3.67 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.6595 0.33 0.025" rgba="0.4648 0.4259 0.1891 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.3957 0.198 0.35" rgba="0.3718 0.3407 0.1513 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.6595 0.33 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.232 1.5 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.511 0.232 0.43" rgba="0.4771 0.342 0.226 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.511 0.232 0.02" rgba="0.3817 0.2736 0.1808 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.511 0.232 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.2565 2.55 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2565 0.2565 0.025" rgba="0.6343 0.386 0.3536 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1539 0.1539 0.275" rgba="0.5074 0.3088 0.2829 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2565 0.2565 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="4.7 3.8115 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1885 0.1885 0.26" rgba="0.2546 0.4119 0.3511 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1696 0.1696 0.015" rgba="0.2037 0.3295 0.2808 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1885 0.1885 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.7 0.441 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 0.1 0.225" size="0.441 0.341 0.225" rgba="0.5399 0.3402 0.2922 1"/>
      <geom name="ent05_v1" type="box" pos="0 -0.341 0.4" size="0.441 0.1 0.4" rgba="0.4319 0.2721 0.2338 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.4" size="0.441 0.441 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="2.25 0.22 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.575" size="0.22 0.22 0.025" rgba="0.6563 0.4518 0.3201 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.275" size="0.132 0.132 0.275" rgba="0.525 0.3615 0.2561 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.3" size="0.22 0.22 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="2.15 3.7605 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.2245 0.425" size="0.2875 0.015 0.425" rgba="0.6038 0.4861 0.3307 1"/>
      <geom name="ent10_left" type="box" pos="-0.2725 0 0.425" size="0.015 0.2395 0.425" rgba="0.6038 0.4861 0.3307 1"/>
      <geom name="ent10_right" type="box" pos="0.2725 0 0.425" size="0.015 0.2395 0.425" rgba="0.6038 0.4861 0.3307 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2575 0.2095 0.015" rgba="0.6038 0.4861 0.3307 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2575 0.2095 0.015" rgba="0.6038 0.4861 0.3307 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.2875 0.2395 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2875 0.2395 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.15" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2875 0.015 0.425" size="0.2875 0.015 0.425" rgba="0.5132 0.4132 0.2811 1" mass="1"/>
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
    <body name="ent13" pos="5.4955 2.5 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2395 0.35" size="0.28 0.015 0.35" rgba="0.5666 0.4731 0.3553 1"/>
      <geom name="ent13_left" type="box" pos="-0.265 0 0.35" size="0.015 0.2545 0.35" rgba="0.5666 0.4731 0.3553 1"/>
      <geom name="ent13_right" type="box" pos="0.265 0 0.35" size="0.015 0.2545 0.35" rgba="0.5666 0.4731 0.3553 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.25 0.2245 0.015" rgba="0.5666 0.4731 0.3553 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.25 0.2245 0.015" rgba="0.5666 0.4731 0.3553 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.28 0.2545 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2695 0.35" size="0.28 0.015 0.35" rgba="0.4816 0.4021 0.302 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.22 0.2245 0.015" rgba="0.3966 0.3312 0.2487 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="5.4835 0.8 0" euler="0 0 1.5708">
      <geom name="ent14_back" type="box" pos="0 -0.2515 0.35" size="0.2935 0.015 0.35" rgba="0.4779 0.4163 0.2557 1"/>
      <geom name="ent14_left" type="box" pos="-0.2785 0 0.35" size="0.015 0.2665 0.35" rgba="0.4779 0.4163 0.2557 1"/>
      <geom name="ent14_right" type="box" pos="0.2785 0 0.35" size="0.015 0.2665 0.35" rgba="0.4779 0.4163 0.2557 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.2635 0.2365 0.015" rgba="0.4779 0.4163 0.2557 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.2635 0.2365 0.015" rgba="0.4779 0.4163 0.2557 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.2935 0.2665 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.2815 0.35" size="0.2935 0.015 0.35" rgba="0.4062 0.3539 0.2174 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.2335 0.2365 0.015" rgba="0.3345 0.2914 0.179 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="0.85 3.835 0.954" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1 0.1 0.204" rgba="0.8647 0.9224 0.5517 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1 0.1 0.204" rgba="0.8647 0.9224 0.5517 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.2897 3.835 0.77" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.111 0.0805 0.02" rgba="0.6102 0.2508 0.2089 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.111 0.0805 0.02" rgba="0.6102 0.2508 0.2089 1"/>
    </body>
    <body name="ent17" mocap="true" pos="3.0945 3.061 0.608" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0425 0.08 0.008" rgba="0.1185 0.1532 0.1911 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0425 0.08 0.008" rgba="0.1185 0.1532 0.1911 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.36 0.3667 0.6575" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0525 0.0525 0.0575" rgba="0.9518 0.865 0.9171 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0525 0.0525 0.0575" rgba="0.9518 0.865 0.9171 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.4103 3.835 0.7965" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.056 0.0325 0.0465" rgba="0.8394 0.3494 0.1638 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.056 0.0325 0.0465" rgba="0.8394 0.3494 0.1638 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.85 3.505 0.755" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.0815 0.005 0.005" rgba="0.9428 0.8734 0.0256 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.0815 0.005 0.005" rgba="0.9428 0.8734 0.0256 1"/>
    </body>
    <body name="ent21" mocap="true" pos="5.4835 0.6832 0.0945" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.055 0.055 0.0045" rgba="0.8564 0.7817 0.9611 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.055 0.055 0.0045" rgba="0.8564 0.7817 0.9611 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.14 0.3667 0.605" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.082 0.005 0.005" rgba="0.9614 0.8584 0.1488 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.082 0.005 0.005" rgba="0.9614 0.8584 0.1488 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.8055 3.061 0.6205" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.113 0.0825 0.0205" rgba="0.523 0.2679 0.2923 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.113 0.0825 0.0205" rgba="0.523 0.2679 0.2923 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.3848 2.379 0.607" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0385 0.072 0.007" rgba="0.0862 0.0973 0.1825 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0385 0.072 0.007" rgba="0.0862 0.0973 0.1825 1"/>
    </body>
    <body name="ent25" mocap="true" pos="3.8055 2.5017 0.608" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.043 0.081 0.008" rgba="0.0881 0.0988 0.1872 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.043 0.081 0.008" rgba="0.0881 0.0988 0.1872 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.348 1.5 0.9545" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.0655 0.0385 0.0545" rgba="0.8544 0.3116 0.2396 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.0655 0.0385 0.0545" rgba="0.8544 0.3116 0.2396 1"/>
    </body>
    <body name="ent27" mocap="true" pos="3.8055 3.6203 0.6195" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.1075 0.0785 0.0195" rgba="0.6602 0.2542 0.299 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.1075 0.0785 0.0195" rgba="0.6602 0.2542 0.299 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.116 1.1593 1.0345" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0645 0.0645 0.1345" rgba="0.7898 0.7788 0.6482 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0645 0.0645 0.1345" rgba="0.7898 0.7788 0.6482 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2.36 0.22 0.6055" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0705 0.0055 0.0055" rgba="0.0312 0.2561 0.6432 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0705 0.0055 0.0055" rgba="0.0312 0.2561 0.6432 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.0945 3.6203 0.6095" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.033 0.019 0.0095" rgba="0.898 0.7309 0.2681 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.033 0.019 0.0095" rgba="0.898 0.7309 0.2681 1"/>
    </body>
    <body name="ent31" mocap="true" pos="5.3458 2.61 0.098" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.026 0.026 0.008" rgba="0.6998 0.5619 0.1853 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.026 0.026 0.008" rgba="0.6998 0.5619 0.1853 1"/>
    </body>
    <body name="ent32" mocap="true" pos="1.2897 3.505 0.7555" euler="0 0 3.1416">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.069 0.0055 0.0055" rgba="0.0857 0.2003 0.6705 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.069 0.0055 0.0055" rgba="0.0857 0.2003 0.6705 1"/>
    </body>
    <body name="ent33" mocap="true" pos="0.4103 3.505 0.8775" euler="0 0 3.1416">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.1785 0.153 0.1275" rgba="0.6828 0.6205 0.3511 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.1785 0.153 0.1275" rgba="0.6828 0.6205 0.3511 1"/>
    </body>
    <body name="ent34" mocap="true" pos="0.348 1.8407 0.9345" euler="0 0 -1.5708">
      <geom name="ent34_box" type="box" pos="0 0 -50" size="0.089 0.089 0.0345" rgba="0.3693 0.5144 0.8796 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 0" size="0.089 0.089 0.0345" rgba="0.3693 0.5144 0.8796 1"/>
    </body>
    <body name="ent35" mocap="true" pos="0.3848 2.55 0.6055" euler="0 0 -1.5708">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.0905 0.0055 0.0055" rgba="0.8856 0.7461 0.1247 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.0905 0.0055 0.0055" rgba="0.8856 0.7461 0.1247 1"/>
    </body>
    <body name="ent36" mocap="true" pos="0.116 1.8407 0.9465" euler="0 0 -1.5708">
      <geom name="ent36_box" type="box" pos="0 0 0" size="0.0935 0.056 0.0465" rgba="0.5664 0.7449 0.8753 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 -50" size="0.0935 0.056 0.0465" rgba="0.5664 0.7449 0.8753 1"/>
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
    <text name="lacma.seed" data="11"/>
    <text name="lacma.size" data="5.75 4"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="ArmChair"/>
    <text name="lacma.ent06" data="SideTable"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent01 spot=3"/>
    <text name="lacma.ent16" data="Book on=ent01 spot=4"/>
    <text name="lacma.ent17" data="CellPhone on=ent00 spot=3"/>
    <text name="lacma.ent18" data="Mug on=ent06 spot=1"/>
    <text name="lacma.ent19" data="AlarmClock on=ent01 spot=5"/>
    <text name="lacma.ent20" data="Pencil on=ent01 spot=0"/>
    <text name="lacma.ent21" data="CD on=ent14 spot=2"/>
    <text name="lacma.ent22" data="Pencil on=ent06 spot=0"/>
    <text name="lacma.ent23" data="Book on=ent00 spot=2"/>
    <text name="lacma.ent24" data="CellPhone on=ent03 spot=2"/>
    <text name="lacma.ent25" data="CellPhone on=ent00 spot=0"/>
    <text name="lacma.ent26" data="AlarmClock on=ent02 spot=0"/>
    <text name="lacma.ent27" data="Book on=ent00 spot=4"/>
    <text name="lacma.ent28" data="Statue on=ent02 spot=5"/>
    <text name="lacma.ent29" data="Pen on=ent06 spot=3"/>
    <text name="lacma.ent30" data="KeyChain on=ent00 spot=5"/>
    <text name="lacma.ent31" data="Watch on=ent13 spot=1"/>
    <text name="lacma.ent32" data="Pen on=ent01 spot=1"/>
    <text name="lacma.ent33" data="Box on=ent01 spot=2"/>
    <text name="lacma.ent34" data="Bowl on=ent02 spot=1"/>
    <text name="lacma.ent35" data="Pencil on=ent03 spot=0"/>
    <text name="lacma.ent36" data="TissueBox on=ent02 spot=4"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.5 1.25 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
