<mujoco model="bedroom_008">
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
    <light name="sun" directional="true" pos="2.375 2.875 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.375 2.875 0" size="0 0 0.05" rgba="0.6142 0.5279 0.4145 1"/>
    <geom name="wall_s" type="box" pos="2.375 -0.05 1.3" size="2.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.8595 0.8202 0.7584 1"/>
    <geom name="wall_n" type="box" pos="2.375 5.8 1.3" size="2.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.8595 0.8202 0.7584 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.875 1.3" size="0.05 2.875 1.3" contype="0" conaffinity="1" rgba="0.8595 0.8202 0.7584 1"/>
    <geom name="wall_e" type="box" pos="4.8 2.875 1.3" size="0.05 2.875 1.3" contype="0" conaffinity="1" rgba="0.8595 0.8202 0.7584 1"/>
    <geom name="ceiling" type="box" pos="2.375 2.875 2.65" size="2.475 2.975 0.05" group="1" rgba="0.9025 0.8612 0.7963 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.05 4.726 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.819 0.974 0.3" rgba="0.8049 0.7959 0.9428 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.974 0.5" size="0.819 0.05 0.5" rgba="0.6439 0.6368 0.7542 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.819 1.024 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.303 2.8 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.6065 0.303 0.025" rgba="0.5625 0.3888 0.2287 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.3639 0.1818 0.35" rgba="0.45 0.3111 0.183 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.6065 0.303 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.25 0.2735 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.602 0.2735 0.43" rgba="0.3457 0.2289 0.17 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.602 0.2735 0.02" rgba="0.2766 0.1831 0.136 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.602 0.2735 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.95 5.4705 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2795 0.2795 0.025" rgba="0.6049 0.5085 0.3226 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1677 0.1677 0.275" rgba="0.4839 0.4068 0.2581 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2795 0.2795 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="4.5855 0.45 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.423 0.1645 0.58" rgba="0.6636 0.4979 0.4767 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.423 0.1645 0.02" rgba="0.5309 0.3983 0.3814 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.423 0.1645 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.1675 0.35 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1675 0.1675 0.26" rgba="0.3181 0.3123 0.3536 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1508 0.1508 0.015" rgba="0.2545 0.2499 0.2829 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1675 0.1675 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.75 0.249 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.234 0.275" size="0.249 0.015 0.275" rgba="0.4297 0.4074 0.3247 1"/>
      <geom name="ent10_left" type="box" pos="-0.234 0 0.275" size="0.015 0.249 0.275" rgba="0.4297 0.4074 0.3247 1"/>
      <geom name="ent10_right" type="box" pos="0.234 0 0.275" size="0.015 0.249 0.275" rgba="0.4297 0.4074 0.3247 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.535" size="0.219 0.219 0.015" rgba="0.4297 0.4074 0.3247 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.219 0.219 0.015" rgba="0.4297 0.4074 0.3247 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.275" size="0.249 0.249 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.249 0.249 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.62" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.249 0.015 0.275" size="0.249 0.015 0.275" rgba="0.3652 0.3463 0.276 1" mass="1"/>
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
    <body name="ent13" pos="4.5045 3.5 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2305 0.35" size="0.27 0.015 0.35" rgba="0.5332 0.4145 0.2225 1"/>
      <geom name="ent13_left" type="box" pos="-0.255 0 0.35" size="0.015 0.2455 0.35" rgba="0.5332 0.4145 0.2225 1"/>
      <geom name="ent13_right" type="box" pos="0.255 0 0.35" size="0.015 0.2455 0.35" rgba="0.5332 0.4145 0.2225 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.24 0.2155 0.015" rgba="0.5332 0.4145 0.2225 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.24 0.2155 0.015" rgba="0.5332 0.4145 0.2225 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.27 0.2455 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2605 0.35" size="0.27 0.015 0.35" rgba="0.4532 0.3524 0.1891 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.21 0.2155 0.015" rgba="0.3732 0.2902 0.1558 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="0.26 4.55 0" euler="0 0 -1.5708">
      <geom name="ent14_back" type="box" pos="0 -0.245 0.35" size="0.286 0.015 0.35" rgba="0.5514 0.3748 0.2636 1"/>
      <geom name="ent14_left" type="box" pos="-0.271 0 0.35" size="0.015 0.26 0.35" rgba="0.5514 0.3748 0.2636 1"/>
      <geom name="ent14_right" type="box" pos="0.271 0 0.35" size="0.015 0.26 0.35" rgba="0.5514 0.3748 0.2636 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.256 0.23 0.015" rgba="0.5514 0.3748 0.2636 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.256 0.23 0.015" rgba="0.5514 0.3748 0.2636 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.286 0.26 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.275 0.35" size="0.286 0.015 0.35" rgba="0.4687 0.3186 0.2241 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.226 0.23 0.015" rgba="0.386 0.2624 0.1845 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="0.1515 3.2043 0.953" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.099 0.099 0.203" rgba="0.9063 0.8425 0.5775 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.099 0.099 0.203" rgba="0.9063 0.8425 0.5775 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.6405 4.0267 0.619" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.105 0.0765 0.019" rgba="0.527 0.1426 0.1807 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.105 0.0765 0.019" rgba="0.527 0.1426 0.1807 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.0898 5.6568 0.608" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.043 0.081 0.008" rgba="0.152 0.1077 0.0499 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.043 0.081 0.008" rgba="0.152 0.1077 0.0499 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.1515 2.3957 0.8085" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.053 0.053 0.0585" rgba="0.9483 0.9203 0.9011 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.053 0.053 0.0585" rgba="0.9483 0.9203 0.9011 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.25 0.4102 0.95" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.06 0.035 0.05" rgba="0.79 0.315 0.2554 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.06 0.035 0.05" rgba="0.79 0.315 0.2554 1"/>
    </body>
    <body name="ent20" mocap="true" pos="1.0898 5.2842 0.605" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.089 0.005 0.005" rgba="0.8788 0.7397 0.128 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.089 0.005 0.005" rgba="0.8788 0.7397 0.128 1"/>
    </body>
    <body name="ent21" mocap="true" pos="4.3608 3.605 0.095" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0615 0.0615 0.005" rgba="0.8143 0.859 0.9101 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0615 0.0615 0.005" rgba="0.8143 0.859 0.9101 1"/>
    </body>
    <body name="ent22" mocap="true" pos="4.5033 0.45 1.2535" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.049 0.049 0.0535" rgba="0.8579 0.8816 0.7721 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.049 0.049 0.0535" rgba="0.8579 0.8816 0.7721 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.4595 5.3253 0.6645" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.242 0.188 0.0645" rgba="0.9701 0.8063 0.6122 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.242 0.188 0.0645" rgba="0.9701 0.8063 0.6122 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.8102 5.6568 0.608" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.027 0.027 0.008" rgba="0.7044 0.5298 0.208 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.027 0.027 0.008" rgba="0.7044 0.5298 0.208 1"/>
    </body>
    <body name="ent25" mocap="true" pos="1.8487 0.1368 0.9505" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0605 0.0355 0.0505" rgba="0.8233 0.2714 0.264 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0605 0.0355 0.0505" rgba="0.8233 0.2714 0.264 1"/>
    </body>
    <body name="ent26" mocap="true" pos="2.6513 0.4102 0.9355" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.091 0.091 0.0355" rgba="0.3183 0.4269 0.9168 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.091 0.091 0.0355" rgba="0.3183 0.4269 0.9168 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.4545 3.2043 0.7655" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.1765 0.1245 0.0155" rgba="0.2735 0.2986 0.3926 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.1765 0.1245 0.0155" rgba="0.2735 0.2986 0.3926 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.25 0.1368 0.9075" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0415 0.0775 0.0075" rgba="0.0461 0.0486 0.1809 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0415 0.0775 0.0075" rgba="0.0461 0.0486 0.1809 1"/>
    </body>
    <body name="ent29" mocap="true" pos="4.6482 3.395 0.1005" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.037 0.021 0.0105" rgba="0.925 0.7619 0.247 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.037 0.021 0.0105" rgba="0.925 0.7619 0.247 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.8102 5.4705 0.6535" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.064 0.0375 0.0535" rgba="0.8133 0.3191 0.2464 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.064 0.0375 0.0535" rgba="0.8133 0.3191 0.2464 1"/>
    </body>
    <body name="ent31" mocap="true" pos="2.6405 5.3253 0.6075" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.0245 0.0245 0.0075" rgba="0.7638 0.5712 0.1227 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.0245 0.0245 0.0075" rgba="0.7638 0.5712 0.1227 1"/>
    </body>
    <body name="ent32" mocap="true" pos="4.6677 0.45 1.2495" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.099 0.0595 0.0495" rgba="0.6206 0.7539 0.857 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.099 0.0595 0.0495" rgba="0.6206 0.7539 0.857 1"/>
    </body>
    <body name="ent33" mocap="true" pos="4.5033 0.168 1.35" euler="0 0 1.5708">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.075 0.075 0.15" rgba="0.2739 0.5446 0.6762 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.075 0.075 0.15" rgba="0.2739 0.5446 0.6762 1"/>
    </body>
    <body name="ent34" mocap="true" pos="0.8102 5.2842 0.652" euler="0 0 3.1416">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.104 0.0625 0.052" rgba="0.6113 0.7557 0.8954 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.104 0.0625 0.052" rgba="0.6113 0.7557 0.8954 1"/>
    </body>
    <body name="ent35" mocap="true" pos="0.4545 2.8 0.8035" euler="0 0 -1.5708">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.0485 0.0485 0.0535" rgba="0.9793 0.8439 0.8412 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.0485 0.0485 0.0535" rgba="0.9793 0.8439 0.8412 1"/>
    </body>
    <body name="ent36" mocap="true" pos="0.4133 4.437 0.1005" euler="0 0 -1.5708">
      <geom name="ent36_box" type="box" pos="0 0 0" size="0.037 0.0215 0.0105" rgba="0.8143 0.7727 0.3581 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 -50" size="0.037 0.0215 0.0105" rgba="0.8143 0.7727 0.3581 1"/>
    </body>
    <body name="ent37" mocap="true" pos="0.1515 2.8 0.7545" euler="0 0 -1.5708">
      <geom name="ent37_box" type="box" pos="0 0 -50" size="0.0545 0.0545 0.0045" rgba="0.9034 0.8659 0.8952 1"/>
      <geom name="ent37_ell" type="ellipsoid" pos="0 0 0" size="0.0545 0.0545 0.0045" rgba="0.9034 0.8659 0.8952 1"/>
    </body>
    <body name="ent38" mocap="true" pos="4.6677 0.732 1.2055" euler="0 0 1.5708">
      <geom name="ent38_box" type="box" pos="0 0 0" size="0.068 0.0055 0.0055" rgba="0.1619 0.131 0.72 1"/>
      <geom name="ent38_ell" type="ellipsoid" pos="0 0 -50" size="0.068 0.0055 0.0055" rgba="0.1619 0.131 0.72 1"/>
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
    <text name="lacma.seed" data="8"/>
    <text name="lacma.size" data="4.75 5.75"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent10" data="Safe"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent01 spot=4"/>
    <text name="lacma.ent16" data="Book on=ent00 spot=1"/>
    <text name="lacma.ent17" data="CellPhone on=ent03 spot=4"/>
    <text name="lacma.ent18" data="Mug on=ent01 spot=5"/>
    <text name="lacma.ent19" data="AlarmClock on=ent02 spot=0"/>
    <text name="lacma.ent20" data="Pencil on=ent03 spot=0"/>
    <text name="lacma.ent21" data="CD on=ent13 spot=1"/>
    <text name="lacma.ent22" data="Mug on=ent04 spot=0"/>
    <text name="lacma.ent23" data="Pillow on=ent00 spot=4"/>
    <text name="lacma.ent24" data="Watch on=ent03 spot=5"/>
    <text name="lacma.ent25" data="AlarmClock on=ent02 spot=4"/>
    <text name="lacma.ent26" data="Bowl on=ent02 spot=2"/>
    <text name="lacma.ent27" data="Laptop on=ent01 spot=1"/>
    <text name="lacma.ent28" data="CellPhone on=ent02 spot=3"/>
    <text name="lacma.ent29" data="KeyChain on=ent13 spot=4"/>
    <text name="lacma.ent30" data="AlarmClock on=ent03 spot=3"/>
    <text name="lacma.ent31" data="Watch on=ent00 spot=5"/>
    <text name="lacma.ent32" data="TissueBox on=ent04 spot=3"/>
    <text name="lacma.ent33" data="Vase on=ent04 spot=1"/>
    <text name="lacma.ent34" data="TissueBox on=ent03 spot=1"/>
    <text name="lacma.ent35" data="Mug on=ent01 spot=0"/>
    <text name="lacma.ent36" data="KeyChain on=ent14 spot=1"/>
    <text name="lacma.ent37" data="CD on=ent01 spot=3"/>
    <text name="lacma.ent38" data="Pen on=ent04 spot=5"/>
  </custom>
  <keyframe>
    <key name="start" qpos="0.5 1.25 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
