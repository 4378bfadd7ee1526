<mujoco model="kitchen_035">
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
    <light name="sun" directional="true" pos="2.75 2.25 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.75 2.25 0" size="0 0 0.05" rgba="0.7436 0.6794 0.6014 1"/>
    <geom name="wall_s" type="box" pos="2.75 -0.05 1.3" size="2.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8918 0.8554 0.8263 1"/>
    <geom name="wall_n" type="box" pos="2.75 4.55 1.3" size="2.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8918 0.8554 0.8263 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.25 1.3" size="0.05 2.25 1.3" contype="0" conaffinity="1" rgba="0.8918 0.8554 0.8263 1"/>
    <geom name="wall_e" type="box" pos="5.55 2.25 1.3" size="0.05 2.25 1.3" contype="0" conaffinity="1" rgba="0.8918 0.8554 0.8263 1"/>
    <geom name="ceiling" type="box" pos="2.75 2.25 2.65" size="2.85 2.35 0.05" group="1" rgba="0.9364 0.8981 0.8676 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.3425 1.4 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="0.728 0.3425 0.44" rgba="0.7667 0.7456 0.716 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="0.728 0.3425 0.02" rgba="0.6133 0.5965 0.5728 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="0.728 0.3425 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.95 0.286 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.415 0.286 0.4" rgba="0.8019 0.8023 0.9624 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.226 0.46" size="0.415 0.06 0.46" rgba="0.6415 0.6418 0.7699 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.415 0.286 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.2865 2.9 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.37 0.2865 0.45" rgba="0.2249 0.2132 0.1567 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.34 0.2565 0.01" rgba="0.1799 0.1705 0.1254 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.37 0.2865 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="5.192 2.85 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.9135 0.308 0.44" rgba="0.7325 0.8317 0.7804 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.9135 0.308 0.02" rgba="0.586 0.6654 0.6243 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.9135 0.308 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.8 2.6 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.786 0.5055 0.025" rgba="0.509 0.433 0.1517 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.4716 0.3033 0.355" rgba="0.4072 0.3464 0.1214 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.786 0.5055 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.1755 4.1 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1755 0.1755 0.26" rgba="0.249 0.3021 0.2439 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.158 0.158 0.015" rgba="0.1992 0.2417 0.1951 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1755 0.1755 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="3.65 0.1815 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.466 0.1815 0.58" rgba="0.6627 0.4931 0.3741 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.466 0.1815 0.02" rgba="0.5302 0.3945 0.2993 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.466 0.1815 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="1.2 4.176 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.309 0.9" size="0.36 0.015 0.9" rgba="0.825 0.9353 0.98 1"/>
      <geom name="ent10_left" type="box" pos="-0.345 0 0.9" size="0.015 0.324 0.9" rgba="0.825 0.9353 0.98 1"/>
      <geom name="ent10_right" type="box" pos="0.345 0 0.9" size="0.015 0.324 0.9" rgba="0.825 0.9353 0.98 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.33 0.294 0.015" rgba="0.825 0.9353 0.98 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.33 0.294 0.015" rgba="0.825 0.9353 0.98 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.36 0.324 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.36 0.324 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="43.32" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.36 0.015 0.9" size="0.36 0.015 0.9" rgba="0.7013 0.795 0.833 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="5.313 3.4865 0.92" euler="0 0 1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.172 0.16" size="0.257 0.015 0.16" rgba="0.1172 0.1775 0.2085 1"/>
      <geom name="ent11_left" type="box" pos="-0.242 0 0.16" size="0.015 0.187 0.16" rgba="0.1172 0.1775 0.2085 1"/>
      <geom name="ent11_right" type="box" pos="0.242 0 0.16" size="0.015 0.187 0.16" rgba="0.1172 0.1775 0.2085 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.227 0.157 0.015" rgba="0.1172 0.1775 0.2085 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.227 0.157 0.015" rgba="0.1172 0.1775 0.2085 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.257 0.187 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.257 0.187 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.72" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.257 0.015 0.16" size="0.257 0.015 0.16" rgba="0.0996 0.1509 0.1773 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="5.264 4.15 0" euler="0 0 1.5708">
      <geom name="ent12_back" type="box" pos="0 -0.221 0.425" size="0.2835 0.015 0.425" rgba="0.5852 0.5332 0.2901 1"/>
      <geom name="ent12_left" type="box" pos="-0.2685 0 0.425" size="0.015 0.236 0.425" rgba="0.5852 0.5332 0.2901 1"/>
      <geom name="ent12_right" type="box" pos="0.2685 0 0.425" size="0.015 0.236 0.425" rgba="0.5852 0.5332 0.2901 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.2535 0.206 0.015" rgba="0.5852 0.5332 0.2901 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.2535 0.206 0.015" rgba="0.5852 0.5332 0.2901 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.2835 0.236 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.2835 0.236 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="42.09" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.2835 0.015 0.425" size="0.2835 0.015 0.425" rgba="0.4974 0.4532 0.2466 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="5.286 1.6 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.199 0.35" size="0.2355 0.015 0.35" rgba="0.5822 0.4227 0.2621 1"/>
      <geom name="ent13_left" type="box" pos="-0.2205 0 0.35" size="0.015 0.214 0.35" rgba="0.5822 0.4227 0.2621 1"/>
      <geom name="ent13_right" type="box" pos="0.2205 0 0.35" size="0.015 0.214 0.35" rgba="0.5822 0.4227 0.2621 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2055 0.184 0.015" rgba="0.5822 0.4227 0.2621 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2055 0.184 0.015" rgba="0.5822 0.4227 0.2621 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2355 0.214 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.229 0.35" size="0.2355 0.015 0.35" rgba="0.4949 0.3593 0.2228 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.1755 0.184 0.015" rgba="0.4076 0.2959 0.1835 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="5.2 0.2425 0" euler="0 0 0">
      <geom name="ent14_back" type="box" pos="0 -0.2275 0.35" size="0.267 0.015 0.35" rgba="0.4771 0.4242 0.2263 1"/>
      <geom name="ent14_left" type="box" pos="-0.252 0 0.35" size="0.015 0.2425 0.35" rgba="0.4771 0.4242 0.2263 1"/>
      <geom name="ent14_right" type="box" pos="0.252 0 0.35" size="0.015 0.2425 0.35" rgba="0.4771 0.4242 0.2263 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.237 0.2125 0.015" rgba="0.4771 0.4242 0.2263 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.237 0.2125 0.015" rgba="0.4771 0.4242 0.2263 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.267 0.2425 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.2575 0.35" size="0.267 0.015 0.35" rgba="0.4056 0.3606 0.1924 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.207 0.2125 0.015" rgba="0.334 0.2969 0.1584 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="0.6733 0.459 0.9575" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.042 0.105 0.1575" rgba="0.8205 0.7082 0.8586 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.042 0.105 0.1575" rgba="0.8205 0.7082 0.8586 1"/>
    </body>
    <body name="ent16" mocap="true" pos="5.346 2.241 0.9615" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.0415 0.0415 0.0415" rgba="0.7733 0.1276 0.133 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.0415 0.0415 0.0415" rgba="0.7733 0.1276 0.133 1"/>
    </body>
    <body name="ent17" mocap="true" pos="3.65 0.2723 1.2325" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.084 0.084 0.0325" rgba="0.2565 0.5096 0.8912 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.084 0.084 0.0325" rgba="0.2565 0.5096 0.8912 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.324 2.8528 0.8115" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0465 0.0465 0.0515" rgba="0.8632 0.9007 0.9075 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0465 0.0465 0.0515" rgba="0.8632 0.9007 0.9075 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.5138 1.4 0.93" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.1535 0.0205 0.01" rgba="0.7458 0.758 0.7325 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.1535 0.0205 0.01" rgba="0.7458 0.758 0.7325 1"/>
    </body>
    <body name="ent20" mocap="true" pos="5.038 2.85 0.954" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.049 0.034 0.034" rgba="0.677 0.3856 0.2739 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.049 0.034 0.034" rgba="0.677 0.3856 0.2739 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.1712 1.8853 0.935" euler="0 0 -1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.123 0.123 0.015" rgba="0.8898 0.9246 0.98 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.123 0.123 0.015" rgba="0.8898 0.9246 0.98 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.8 2.8528 0.7925" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.027 0.027 0.0325" rgba="0.9393 0.9609 0.7787 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.027 0.027 0.0325" rgba="0.9393 0.9609 0.7787 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.324 2.3472 0.774" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.1155 0.1155 0.014" rgba="0.8842 0.9316 0.9031 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.1155 0.1155 0.014" rgba="0.8842 0.9316 0.9031 1"/>
    </body>
    <body name="ent24" mocap="true" pos="3.3393 0.2723 1.265" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.1355 0.065 0.065" rgba="0.7749 0.5858 0.4085 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.1355 0.065 0.065" rgba="0.7749 0.5858 0.4085 1"/>
    </body>
    <body name="ent25" mocap="true" pos="3.9607 0.2723 1.265" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0745 0.0745 0.065" rgba="0.4143 0.7734 0.2368 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0745 0.0745 0.065" rgba="0.4143 0.7734 0.2368 1"/>
    </body>
    <body name="ent26" mocap="true" pos="5.161 3.981 0.0885" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.053 0.053 0.0585" rgba="0.9528 0.8531 0.8098 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.053 0.053 0.0585" rgba="0.9528 0.8531 0.8098 1"/>
    </body>
    <body name="ent27" mocap="true" pos="1.2267 0.233 0.821" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.0525 0.0365 0.021" rgba="0.98 0.8881 0.126 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.0525 0.0365 0.021" rgba="0.98 0.8881 0.126 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.8 2.3472 0.768" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.1095 0.0165 0.008" rgba="0.7352 0.7631 0.8907 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.1095 0.0165 0.008" rgba="0.7352 0.7631 0.8907 1"/>
    </body>
    <body name="ent29" mocap="true" pos="3.65 0.0907 1.2465" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.0235 0.0235 0.0465" rgba="0.2258 0.1166 0.119 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.0235 0.0235 0.0465" rgba="0.2258 0.1166 0.119 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.1712 1.4 0.966" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.023 0.023 0.046" rgba="0.0814 0.1162 0.1733 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.023 0.023 0.046" rgba="0.0814 0.1162 0.1733 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.4148 3.1267 1.023" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.0935 0.075 0.103" rgba="0.6295 0.5396 0.6263 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.0935 0.075 0.103" rgba="0.6295 0.5396 0.6263 1"/>
    </body>
    <body name="ent32" mocap="true" pos="3.3393 0.0907 1.2105" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.1545 0.041 0.0105" rgba="0.2165 0.2677 0.147 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.1545 0.041 0.0105" rgba="0.2165 0.2677 0.147 1"/>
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
    <text name="lacma.seed" data="35"/>
    <text name="lacma.size" data="5.5 4.5"/>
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
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=1"/>
    <text name="lacma.ent16" data="Apple on=ent03 spot=4"/>
    <text name="lacma.ent17" data="Bowl on=ent06 spot=0"/>
    <text name="lacma.ent18" data="Mug on=ent04 spot=2"/>
    <text name="lacma.ent19" data="Knife on=ent00 spot=0"/>
    <text name="lacma.ent20" data="Potato on=ent03 spot=0"/>
    <text name="lacma.ent21" data="Plate on=ent00 spot=4"/>
    <text name="lacma.ent22" data="Egg on=ent04 spot=0"/>
    <text name="lacma.ent23" data="Plate on=ent04 spot=5"/>
    <text name="lacma.ent24" data="Bread on=ent06 spot=1"/>
    <text name="lacma.ent25" data="Lettuce on=ent06 spot=2"/>
    <text name="lacma.ent26" data="Mug on=ent12 spot=1"/>
    <text name="lacma.ent27" data="DishSponge on=ent01 spot=5"/>
    <text name="lacma.ent28" data="ButterKnife on=ent04 spot=3"/>
    <text name="lacma.ent29" data="PepperShaker on=ent06 spot=3"/>
    <text name="lacma.ent30" data="PepperShaker on=ent00 spot=3"/>
    <text name="lacma.ent31" data="Kettle on=ent02 spot=1"/>
    <text name="lacma.ent32" data="Spatula on=ent06 spot=4"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.5 3 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
