<mujoco model="bedroom_000">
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
    <light name="sun" directional="true" pos="2 2.125 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2 2.125 0" size="0 0 0.05" rgba="0.592 0.4775 0.3192 1"/>
    <geom name="wall_s" type="box" pos="2 -0.05 1.3" size="2.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8962 0.8499 0.7513 1"/>
    <geom name="wall_n" type="box" pos="2 4.3 1.3" size="2.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8962 0.8499 0.7513 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.125 1.3" size="0.05 2.125 1.3" contype="0" conaffinity="1" rgba="0.8962 0.8499 0.7513 1"/>
    <geom name="wall_e" type="box" pos="4.05 2.125 1.3" size="0.05 2.125 1.3" contype="0" conaffinity="1" rgba="0.8962 0.8499 0.7513 1"/>
    <geom name="ceiling" type="box" pos="2 2.125 2.65" size="2.1 2.225 0.05" group="1" rgba="0.941 0.8924 0.7889 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.2 3.3105 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.7515 0.8895 0.3" rgba="0.8454 0.8937 0.8749 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.8895 0.5" size="0.7515 0.05 0.5" rgba="0.6763 0.715 0.6999 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.7515 0.9395 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.345 1 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.6905 0.345 0.025" rgba="0.5257 0.449 0.2132 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.4143 0.207 0.35" rgba="0.4205 0.3592 0.1705 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.6905 0.345 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.8 0.26 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.5715 0.26 0.43" rgba="0.4614 0.3406 0.1164 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.5715 0.26 0.02" rgba="0.3691 0.2724 0.0931 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.5715 0.26 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="3.724 0.85 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.276 0.276 0.025" rgba="0.6317 0.4167 0.3594 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1656 0.1656 0.275" rgba="0.5054 0.3334 0.2875 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.276 0.276 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.822 3.25 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.4585 0.178 0.58" rgba="0.597 0.6243 0.4398 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.4585 0.178 0.02" rgba="0.4776 0.4994 0.3518 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.4585 0.178 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.1805 3.2 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1805 0.1805 0.26" rgba="0.3464 0.2787 0.2791 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1625 0.1625 0.015" rgba="0.2771 0.2229 0.2233 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1805 0.1805 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.5 3.864 0" euler="0 0 3.1416">
      <geom name="ent06_v0" type="box" pos="0 0.1 0.225" size="0.386 0.286 0.225" rgba="0.6044 0.2528 0.3386 1"/>
      <geom name="ent06_v1" type="box" pos="0 -0.286 0.4" size="0.386 0.1 0.4" rgba="0.4836 0.2023 0.2709 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.4" size="0.386 0.386 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="3.4 4.009 0" euler="0 0 3.1416">
      <geom name="ent07_v0" type="box" pos="0 0 0.575" size="0.241 0.241 0.025" rgba="0.5829 0.4258 0.2757 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.275" size="0.1446 0.1446 0.275" rgba="0.4663 0.3407 0.2205 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.3" size="0.241 0.241 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3.758 1.9 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.227 0.425" size="0.29 0.015 0.425" rgba="0.6339 0.5381 0.433 1"/>
      <geom name="ent10_left" type="box" pos="-0.275 0 0.425" size="0.015 0.242 0.425" rgba="0.6339 0.5381 0.433 1"/>
      <geom name="ent10_right" type="box" pos="0.275 0 0.425" size="0.015 0.242 0.425" rgba="0.6339 0.5381 0.433 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.26 0.212 0.015" rgba="0.6339 0.5381 0.433 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.26 0.212 0.015" rgba="0.6339 0.5381 0.433 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.29 0.242 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.29 0.242 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.18" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.29 0.015 0.425" size="0.29 0.015 0.425" rgba="0.5388 0.4573 0.3681 1" mass="1"/>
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
    <body name="ent13" pos="0.234 2.65 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.219 0.35" size="0.257 0.015 0.35" rgba="0.5814 0.3868 0.2202 1"/>
      <geom name="ent13_left" type="box" pos="-0.242 0 0.35" size="0.015 0.234 0.35" rgba="0.5814 0.3868 0.2202 1"/>
      <geom name="ent13_right" type="box" pos="0.242 0 0.35" size="0.015 0.234 0.35" rgba="0.5814 0.3868 0.2202 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.227 0.204 0.015" rgba="0.5814 0.3868 0.2202 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.227 0.204 0.015" rgba="0.5814 0.3868 0.2202 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.257 0.234 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.249 0.35" size="0.257 0.015 0.35" rgba="0.4942 0.3288 0.1872 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.197 0.204 0.015" rgba="0.407 0.2708 0.1542 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="3.2795 4.009 0.8405" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1175 0.1175 0.2405" rgba="0.939 0.9001 0.6512 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1175 0.1175 0.2405" rgba="0.939 0.9001 0.6512 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.419 0.13 0.919" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1045 0.076 0.019" rgba="0.5748 0.1619 0.2614 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1045 0.076 0.019" rgba="0.5748 0.1619 0.2614 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.8 0.13 0.907" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0385 0.0725 0.007" rgba="0.119 0.1132 0.0567 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0385 0.0725 0.007" rgba="0.119 0.1132 0.0567 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.5205 4.009 0.6545" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0495 0.0495 0.0545" rgba="0.9331 0.8341 0.797 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0495 0.0495 0.0545" rgba="0.9331 0.8341 0.797 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.181 0.13 0.95" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.06 0.035 0.05" rgba="0.7847 0.3265 0.1733 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.06 0.035 0.05" rgba="0.7847 0.3265 0.1733 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.5205 3.8483 0.6045" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.08 0.0045 0.0045" rgba="0.909 0.7435 0.0648 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.08 0.0045 0.0045" rgba="0.909 0.7435 0.0648 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.911 2.9443 1.205" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.058 0.058 0.005" rgba="0.806 0.8558 0.9699 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.058 0.058 0.005" rgba="0.806 0.8558 0.9699 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.911 3.25 1.2045" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0785 0.0045 0.0045" rgba="0.9769 0.8616 0.18 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0785 0.0045 0.0045" rgba="0.9769 0.8616 0.18 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.1725 1 0.7825" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0835 0.0835 0.0325" rgba="0.306 0.561 0.7785 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0835 0.0835 0.0325" rgba="0.306 0.561 0.7785 1"/>
    </body>
    <body name="ent24" mocap="true" pos="3.652 1.9 0.0655" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0915 0.0915 0.0355" rgba="0.3429 0.57 0.8561 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0915 0.0915 0.0355" rgba="0.3429 0.57 0.8561 1"/>
    </body>
    <body name="ent25" mocap="true" pos="1.8242 2.6675 0.609" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0315 0.018 0.009" rgba="0.7803 0.7365 0.3556 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0315 0.018 0.009" rgba="0.7803 0.7365 0.3556 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.5175 0.5397 0.7555" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.071 0.0055 0.0055" rgba="0.0848 0.1624 0.7326 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.071 0.0055 0.0055" rgba="0.0848 0.1624 0.7326 1"/>
    </body>
    <body name="ent27" mocap="true" pos="3.733 3.25 1.2335" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0865 0.0865 0.0335" rgba="0.2795 0.5424 0.8492 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0865 0.0865 0.0335" rgba="0.2795 0.5424 0.8492 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.234 2.5515 0.0955" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0635 0.0635 0.0055" rgba="0.7956 0.841 0.9596 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0635 0.0635 0.0055" rgba="0.7956 0.841 0.9596 1"/>
    </body>
    <body name="ent29" mocap="true" pos="1.8242 3.8535 0.615" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.172 0.1215 0.015" rgba="0.4244 0.2702 0.3545 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.172 0.1215 0.015" rgba="0.4244 0.2702 0.3545 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.2795 4.1697 0.6065" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.079 0.0065 0.0065" rgba="0.1098 0.2262 0.7602 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.079 0.0065 0.0065" rgba="0.1098 0.2262 0.7602 1"/>
    </body>
    <body name="ent31" mocap="true" pos="3.862 0.85 0.7295" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.062 0.062 0.1295" rgba="0.7576 0.71 0.6266 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.062 0.062 0.1295" rgba="0.7576 0.71 0.6266 1"/>
    </body>
    <body name="ent32" mocap="true" pos="2.181 0.39 1.0205" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.058 0.058 0.1205" rgba="0.7684 0.7457 0.5968 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.058 0.058 0.1205" rgba="0.7684 0.7457 0.5968 1"/>
    </body>
    <body name="ent33" mocap="true" pos="3.862 0.666 0.65" euler="0 0 1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.0455 0.0455 0.05" rgba="0.9059 0.9572 0.8724 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.0455 0.0455 0.05" rgba="0.9059 0.9572 0.8724 1"/>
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
    <text name="lacma.seed" data="0"/>
    <text name="lacma.size" data="4 4.25"/>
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
    <text name="lacma.ent15" data="DeskLamp on=ent07 spot=3"/>
    <text name="lacma.ent16" data="Book on=ent02 spot=4"/>
    <text name="lacma.ent17" data="CellPhone on=ent02 spot=3"/>
    <text name="lacma.ent18" data="Mug on=ent07 spot=2"/>
    <text name="lacma.ent19" data="AlarmClock on=ent02 spot=5"/>
    <text name="lacma.ent20" data="Pencil on=ent07 spot=0"/>
    <text name="lacma.ent21" data="CD on=ent04 spot=4"/>
    <text name="lacma.ent22" data="Pencil on=ent04 spot=3"/>
    <text name="lacma.ent23" data="Bowl on=ent01 spot=3"/>
    <text name="lacma.ent24" data="Bowl on=ent10 spot=0"/>
    <text name="lacma.ent25" data="KeyChain on=ent00 spot=1"/>
    <text name="lacma.ent26" data="Pen on=ent01 spot=2"/>
    <text name="lacma.ent27" data="Bowl on=ent04 spot=0"/>
    <text name="lacma.ent28" data="CD on=ent13 spot=3"/>
    <text name="lacma.ent29" data="Laptop on=ent00 spot=5"/>
    <text name="lacma.ent30" data="Pen on=ent07 spot=5"/>
    <text name="lacma.ent31" data="Statue on=ent03 spot=3"/>
    <text name="lacma.ent32" data="Statue on=ent02 spot=2"/>
    <text name="lacma.ent33" data="Mug on=ent03 spot=4"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.75 0.75 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
