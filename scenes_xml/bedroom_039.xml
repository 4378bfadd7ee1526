<mujoco model="bedroom_039">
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
    <geom name="floor" type="plane" pos="3.125 2.875 0" size="0 0 0.05" rgba="0.6164 0.4629 0.3447 1"/>
    <geom name="wall_s" type="box" pos="3.125 -0.05 1.3" size="3.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.8126 0.8673 0.8377 1"/>
    <geom name="wall_n" type="box" pos="3.125 5.8 1.3" size="3.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.8126 0.8673 0.8377 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.875 1.3" size="0.05 2.875 1.3" contype="0" conaffinity="1" rgba="0.8126 0.8673 0.8377 1"/>
    <geom name="wall_e" type="box" pos="6.3 2.875 1.3" size="0.05 2.875 1.3" contype="0" conaffinity="1" rgba="0.8126 0.8673 0.8377 1"/>
    <geom name="ceiling" type="box" pos="3.125 2.875 2.65" size="3.225 2.975 0.05" group="1" rgba="0.8532 0.9107 0.8796 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2 1.146 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.917 1.096 0.3" rgba="0.9255 0.8622 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -1.096 0.5" size="0.917 0.05 0.5" rgba="0.7404 0.6898 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.917 1.146 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="5.9135 0.9 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.673 0.3365 0.025" rgba="0.5129 0.3598 0.1984 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.4038 0.2019 0.35" rgba="0.4103 0.2879 0.1587 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.673 0.3365 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3.7 0.2485 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.547 0.2485 0.43" rgba="0.4483 0.274 0.2036 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.547 0.2485 0.02" rgba="0.3587 0.2192 0.1629 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.547 0.2485 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="4.55 5.4925 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2575 0.2575 0.025" rgba="0.5586 0.3976 0.36 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1545 0.1545 0.275" rgba="0.4469 0.3181 0.288 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2575 0.2575 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.1845 3.15 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.474 0.1845 0.58" rgba="0.7131 0.5101 0.4698 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.474 0.1845 0.02" rgba="0.5705 0.4081 0.3759 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.474 0.1845 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="6.096 4.15 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.154 0.154 0.26" rgba="0.3322 0.4038 0.3526 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1386 0.1386 0.015" rgba="0.2658 0.323 0.2821 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.154 0.154 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.373 0.75 0" euler="0 0 -1.5708">
      <geom name="ent06_v0" type="box" pos="0 0.1 0.225" size="0.373 0.273 0.225" rgba="0.5265 0.2671 0.2825 1"/>
      <geom name="ent06_v1" type="box" pos="0 -0.273 0.4" size="0.373 0.1 0.4" rgba="0.4212 0.2137 0.226 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.4" size="0.373 0.373 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="3.3 5.526 0" euler="0 0 3.1416">
      <geom name="ent07_v0" type="box" pos="0 0 0.575" size="0.224 0.224 0.025" rgba="0.6276 0.375 0.2749 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.275" size="0.1344 0.1344 0.275" rgba="0.5021 0.3 0.2199 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.3" size="0.224 0.224 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="5.9795 4.85 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.2555 0.275" size="0.2705 0.015 0.275" rgba="0.2923 0.3563 0.4036 1"/>
      <geom name="ent10_left" type="box" pos="-0.2555 0 0.275" size="0.015 0.2705 0.275" rgba="0.2923 0.3563 0.4036 1"/>
      <geom name="ent10_right" type="box" pos="0.2555 0 0.275" size="0.015 0.2705 0.275" rgba="0.2923 0.3563 0.4036 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.535" size="0.2405 0.2405 0.015" rgba="0.2923 0.3563 0.4036 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2405 0.2405 0.015" rgba="0.2923 0.3563 0.4036 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.275" size="0.2705 0.2705 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2705 0.2705 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.91" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2705 0.015 0.275" size="0.2705 0.015 0.275" rgba="0.2484 0.3029 0.343 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="1.1 5.4665 0" euler="0 0 3.1416">
      <geom name="ent11_back" type="box" pos="0 -0.2685 0.425" size="0.3405 0.015 0.425" rgba="0.5966 0.5628 0.4213 1"/>
      <geom name="ent11_left" type="box" pos="-0.3255 0 0.425" size="0.015 0.2835 0.425" rgba="0.5966 0.5628 0.4213 1"/>
      <geom name="ent11_right" type="box" pos="0.3255 0 0.425" size="0.015 0.2835 0.425" rgba="0.5966 0.5628 0.4213 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.835" size="0.3105 0.2535 0.015" rgba="0.5966 0.5628 0.4213 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.3105 0.2535 0.015" rgba="0.5966 0.5628 0.4213 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.425" size="0.3405 0.2835 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.3405 0.2835 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="42.98" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.3405 0.015 0.425" size="0.3405 0.015 0.425" rgba="0.5071 0.4784 0.3581 1" mass="1"/>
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
    <body name="ent13" pos="2.5 5.4685 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.2665 0.35" size="0.3095 0.015 0.35" rgba="0.4958 0.4225 0.2247 1"/>
      <geom name="ent13_left" type="box" pos="-0.2945 0 0.35" size="0.015 0.2815 0.35" rgba="0.4958 0.4225 0.2247 1"/>
      <geom name="ent13_right" type="box" pos="0.2945 0 0.35" size="0.015 0.2815 0.35" rgba="0.4958 0.4225 0.2247 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2795 0.2515 0.015" rgba="0.4958 0.4225 0.2247 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2795 0.2515 0.015" rgba="0.4958 0.4225 0.2247 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.3095 0.2815 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2965 0.35" size="0.3095 0.015 0.35" rgba="0.4214 0.3591 0.191 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2495 0.2515 0.015" rgba="0.347 0.2957 0.1573 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="0.243 4.25 0" euler="0 0 -1.5708">
      <geom name="ent14_back" type="box" pos="0 -0.228 0.35" size="0.267 0.015 0.35" rgba="0.4845 0.3701 0.2913 1"/>
      <geom name="ent14_left" type="box" pos="-0.252 0 0.35" size="0.015 0.243 0.35" rgba="0.4845 0.3701 0.2913 1"/>
      <geom name="ent14_right" type="box" pos="0.252 0 0.35" size="0.015 0.243 0.35" rgba="0.4845 0.3701 0.2913 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.237 0.213 0.015" rgba="0.4845 0.3701 0.2913 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.237 0.213 0.015" rgba="0.4845 0.3701 0.2913 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.267 0.243 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.258 0.35" size="0.267 0.015 0.35" rgba="0.4119 0.3146 0.2476 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.207 0.213 0.015" rgba="0.3392 0.2591 0.2039 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="4.0647 0.1242 1.1415" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.118 0.118 0.2415" rgba="0.8924 0.8772 0.5213 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.118 0.118 0.2415" rgba="0.8924 0.8772 0.5213 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.2767 2.834 1.2215" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1175 0.0855 0.0215" rgba="0.6435 0.2455 0.27 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1175 0.0855 0.0215" rgba="0.6435 0.2455 0.27 1"/>
    </body>
    <body name="ent17" mocap="true" pos="6.0817 0.9 0.7575" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.04 0.0755 0.0075" rgba="0.0846 0.0924 0.0406 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.04 0.0755 0.0075" rgba="0.0846 0.0924 0.0406 1"/>
    </body>
    <body name="ent18" mocap="true" pos="4.6787 5.4925 0.658" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0525 0.0525 0.058" rgba="0.8596 0.8452 0.9017 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0525 0.0525 0.058" rgba="0.8596 0.8452 0.9017 1"/>
    </body>
    <body name="ent19" mocap="true" pos="4.6787 5.6642 0.65" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.06 0.035 0.05" rgba="0.7877 0.344 0.1258 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.06 0.035 0.05" rgba="0.7877 0.344 0.1258 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.3 5.414 0.605" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.081 0.005 0.005" rgba="0.8786 0.7808 0.0923 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.081 0.005 0.005" rgba="0.8786 0.7808 0.0923 1"/>
    </body>
    <body name="ent21" mocap="true" pos="6.0817 1.3487 0.7555" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.066 0.066 0.0055" rgba="0.8645 0.8794 0.8782 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.066 0.066 0.0055" rgba="0.8645 0.8794 0.8782 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.0923 3.15 1.211" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0375 0.0215 0.011" rgba="0.8684 0.8023 0.2912 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0375 0.0215 0.011" rgba="0.8684 0.8023 0.2912 1"/>
    </body>
    <body name="ent23" mocap="true" pos="6.0817 0.4513 0.755" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.058 0.058 0.005" rgba="0.8383 0.8709 0.9791 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.058 0.058 0.005" rgba="0.8383 0.8709 0.9791 1"/>
    </body>
    <body name="ent24" mocap="true" pos="4.4213 5.3208 0.6095" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0335 0.019 0.0095" rgba="0.8011 0.6963 0.3181 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0335 0.019 0.0095" rgba="0.8011 0.6963 0.3181 1"/>
    </body>
    <body name="ent25" mocap="true" pos="5.7453 1.3487 0.7655" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.176 0.1245 0.0155" rgba="0.4077 0.3641 0.3374 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.176 0.1245 0.0155" rgba="0.4077 0.3641 0.3374 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.2767 3.15 1.339" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0695 0.0695 0.139" rgba="0.2829 0.643 0.6566 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0695 0.0695 0.139" rgba="0.2829 0.643 0.6566 1"/>
    </body>
    <body name="ent27" mocap="true" pos="5.7453 0.4513 0.799" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.059 0.0345 0.049" rgba="0.7484 0.3191 0.264 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.059 0.0345 0.049" rgba="0.7484 0.3191 0.264 1"/>
    </body>
    <body name="ent28" mocap="true" pos="3.1507 5.414 0.607" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.023 0.023 0.007" rgba="0.6339 0.6495 0.2008 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.023 0.023 0.007" rgba="0.6339 0.6495 0.2008 1"/>
    </body>
    <body name="ent29" mocap="true" pos="1.307 5.5933 0.067" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.095 0.095 0.037" rgba="0.2858 0.4282 0.853 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.095 0.095 0.037" rgba="0.2858 0.4282 0.853 1"/>
    </body>
    <body name="ent30" mocap="true" pos="5.7453 0.9 0.7575" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.025 0.025 0.0075" rgba="0.6957 0.5716 0.1727 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.025 0.025 0.0075" rgba="0.6957 0.5716 0.1727 1"/>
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
    <text name="lacma.room_type" data="bedroom"/>
    <text name="lacma.seed" data="39"/>
    <text name="lacma.size" data="6.25 5.75"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="ArmChair"/>
    <text name="lacma.ent07" data="SideTable"/>
    <text name="lacma.ent10" data="Safe"/>
    <text name="lacma.ent11" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent02 spot=5"/>
    <text name="lacma.ent16" data="Book on=ent04 spot=2"/>
    <text name="lacma.ent17" data="CellPhone on=ent01 spot=3"/>
    <text name="lacma.ent18" data="Mug on=ent03 spot=2"/>
    <text name="lacma.ent19" data="AlarmClock on=ent03 spot=4"/>
    <text name="lacma.ent20" data="Pencil on=ent07 spot=0"/>
    <text name="lacma.ent21" data="CD on=ent01 spot=5"/>
    <text name="lacma.ent22" data="KeyChain on=ent04 spot=3"/>
    <text name="lacma.ent23" data="CD on=ent01 spot=4"/>
    <text name="lacma.ent24" data="KeyChain on=ent03 spot=1"/>
    <text name="lacma.ent25" data="Laptop on=ent01 spot=2"/>
    <text name="lacma.ent26" data="Vase on=ent04 spot=0"/>
    <text name="lacma.ent27" data="AlarmClock on=ent01 spot=1"/>
    <text name="lacma.ent28" data="Watch on=ent07 spot=2"/>
    <text name="lacma.ent29" data="Bowl on=ent11 spot=4"/>
    <text name="lacma.ent30" data="Watch on=ent01 spot=0"/>
  </custom>
  <keyframe>
    <key name="start" qpos="3.5 4.25 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
