<mujoco model="bedroom_035">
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
    <light name="sun" directional="true" pos="2.625 2.125 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.625 2.125 0" size="0 0 0.05" rgba="0.5607 0.4268 0.3795 1"/>
    <geom name="wall_s" type="box" pos="2.625 -0.05 1.3" size="2.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.9036 0.8172 0.8262 1"/>
    <geom name="wall_n" type="box" pos="2.625 4.3 1.3" size="2.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.9036 0.8172 0.8262 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.125 1.3" size="0.05 2.125 1.3" contype="0" conaffinity="1" rgba="0.9036 0.8172 0.8262 1"/>
    <geom name="wall_e" type="box" pos="5.3 2.125 1.3" size="0.05 2.125 1.3" contype="0" conaffinity="1" rgba="0.9036 0.8172 0.8262 1"/>
    <geom name="ceiling" type="box" pos="2.625 2.125 2.65" size="2.725 2.225 0.05" group="1" rgba="0.9488 0.8581 0.8676 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="4.289 2.65 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.769 0.911 0.3" rgba="0.7799 0.9047 0.9593 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.911 0.5" size="0.769 0.05 0.5" rgba="0.6239 0.7237 0.7674 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.769 0.961 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="3.6 0.338 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.676 0.338 0.025" rgba="0.5036 0.3585 0.2392 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.4056 0.2028 0.35" rgba="0.4029 0.2868 0.1914 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.676 0.338 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.6 3.984 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.5855 0.266 0.43" rgba="0.432 0.3567 0.1901 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.5855 0.266 0.02" rgba="0.3456 0.2854 0.152 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.5855 0.266 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="4.05 3.989 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.261 0.261 0.025" rgba="0.6644 0.3806 0.238 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1566 0.1566 0.275" rgba="0.5315 0.3045 0.1904 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.261 0.261 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.1975 3.5 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.5075 0.1975 0.58" rgba="0.6714 0.5752 0.4472 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.5075 0.1975 0.02" rgba="0.5371 0.4602 0.3578 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.5075 0.1975 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="4.7 0.19 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.19 0.19 0.26" rgba="0.3587 0.3742 0.3244 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.171 0.171 0.015" rgba="0.2869 0.2994 0.2595 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.19 0.19 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="2.85 4.0245 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.2105 0.425" size="0.2705 0.015 0.425" rgba="0.556 0.5188 0.4344 1"/>
      <geom name="ent10_left" type="box" pos="-0.2555 0 0.425" size="0.015 0.2255 0.425" rgba="0.556 0.5188 0.4344 1"/>
      <geom name="ent10_right" type="box" pos="0.2555 0 0.425" size="0.015 0.2255 0.425" rgba="0.556 0.5188 0.4344 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2405 0.1955 0.015" rgba="0.556 0.5188 0.4344 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2405 0.1955 0.015" rgba="0.556 0.5188 0.4344 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.2705 0.2255 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2705 0.2255 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.91" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2705 0.015 0.425" size="0.2705 0.015 0.425" rgba="0.4726 0.441 0.3692 1" mass="1"/>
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
    <body name="ent13" pos="0.24 2.65 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.225 0.35" size="0.264 0.015 0.35" rgba="0.5225 0.3482 0.3384 1"/>
      <geom name="ent13_left" type="box" pos="-0.249 0 0.35" size="0.015 0.24 0.35" rgba="0.5225 0.3482 0.3384 1"/>
      <geom name="ent13_right" type="box" pos="0.249 0 0.35" size="0.015 0.24 0.35" rgba="0.5225 0.3482 0.3384 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.234 0.21 0.015" rgba="0.5225 0.3482 0.3384 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.234 0.21 0.015" rgba="0.5225 0.3482 0.3384 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.264 0.24 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.255 0.35" size="0.264 0.015 0.35" rgba="0.4441 0.2959 0.2876 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.204 0.21 0.015" rgba="0.3657 0.2437 0.2369 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="4.0507 0.169 0.965" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.105 0.105 0.215" rgba="0.9658 0.7912 0.5462 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.105 0.105 0.215" rgba="0.9658 0.7912 0.5462 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.6317 3.0345 0.6215" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1185 0.086 0.0215" rgba="0.6698 0.2291 0.1888 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1185 0.086 0.0215" rgba="0.6698 0.2291 0.1888 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.2963 3.8383 1.208" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0435 0.082 0.008" rgba="0.0524 0.1774 0.0654 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0435 0.082 0.008" rgba="0.0524 0.1774 0.0654 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.1493 0.169 0.805" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.05 0.05 0.055" rgba="0.8966 0.8854 0.9229 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.05 0.05 0.055" rgba="0.8966 0.8854 0.9229 1"/>
    </body>
    <body name="ent19" mocap="true" pos="4.224 3.8585 0.649" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0585 0.0345 0.049" rgba="0.8455 0.3135 0.2296 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0585 0.0345 0.049" rgba="0.8455 0.3135 0.2296 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.0987 3.5 1.205" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.0885 0.005 0.005" rgba="0.98 0.7604 0.1367 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.0885 0.005 0.005" rgba="0.98 0.7604 0.1367 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.38 2.752 0.095" euler="0 0 -1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0625 0.0625 0.005" rgba="0.8983 0.8821 0.8928 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0625 0.0625 0.005" rgba="0.8983 0.8821 0.8928 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.6317 2.2655 0.6075" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0255 0.0255 0.0075" rgba="0.7493 0.5226 0.2348 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0255 0.0255 0.0075" rgba="0.7493 0.5226 0.2348 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.6 0.169 0.7655" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.177 0.125 0.0155" rgba="0.2709 0.3918 0.3302 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.177 0.125 0.0155" rgba="0.2709 0.3918 0.3302 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.24 2.548 0.095" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0625 0.0625 0.005" rgba="0.9097 0.907 0.948 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0625 0.0625 0.005" rgba="0.9097 0.907 0.948 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.2963 3.5 1.251" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0465 0.0465 0.051" rgba="0.863 0.8687 0.9245 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0465 0.0465 0.051" rgba="0.863 0.8687 0.9245 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.876 4.1195 0.605" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.0415 0.027 0.005" rgba="0.2473 0.4362 0.7532 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.0415 0.027 0.005" rgba="0.2473 0.4362 0.7532 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.0987 3.8383 1.208" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0265 0.0265 0.008" rgba="0.6528 0.5874 0.1837 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0265 0.0265 0.008" rgba="0.6528 0.5874 0.1837 1"/>
    </body>
    <body name="ent28" mocap="true" pos="4.239 3.0345 0.608" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.042 0.079 0.008" rgba="0.1771 0.107 0.0577 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.042 0.079 0.008" rgba="0.1771 0.107 0.0577 1"/>
    </body>
    <body name="ent29" mocap="true" pos="4.8463 2.2655 0.616" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.1815 0.128 0.016" rgba="0.2755 0.3789 0.4538 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.1815 0.128 0.016" rgba="0.2755 0.3789 0.4538 1"/>
    </body>
    <body name="ent30" mocap="true" pos="1.9903 4.117 0.9105" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.037 0.021 0.0105" rgba="0.7714 0.8217 0.2252 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.037 0.021 0.0105" rgba="0.7714 0.8217 0.2252 1"/>
    </body>
    <body name="ent31" mocap="true" pos="1.9903 3.851 0.92" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.1095 0.0795 0.02" rgba="0.613 0.197 0.2874 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.1095 0.0795 0.02" rgba="0.613 0.197 0.2874 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.0987 3.1617 1.333" euler="0 0 -1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.0635 0.0635 0.133" rgba="0.8066 0.6919 0.5724 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.0635 0.0635 0.133" rgba="0.8066 0.6919 0.5724 1"/>
    </body>
    <body name="ent33" mocap="true" pos="1.6 3.851 0.9075" euler="0 0 3.1416">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.041 0.0765 0.0075" rgba="0.084 0.1233 0.197 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.041 0.0765 0.0075" rgba="0.084 0.1233 0.197 1"/>
    </body>
    <body name="ent34" mocap="true" pos="1.6 4.117 0.909" euler="0 0 3.1416">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.0315 0.018 0.009" rgba="0.8403 0.6906 0.3769 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.0315 0.018 0.009" rgba="0.8403 0.6906 0.3769 1"/>
    </body>
    <body name="ent35" mocap="true" pos="4.0507 0.507 0.764" euler="0 0 0">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.1605 0.1135 0.014" rgba="0.3335 0.3406 0.4333 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.1605 0.1135 0.014" rgba="0.3335 0.3406 0.4333 1"/>
    </body>
    <body name="ent36" mocap="true" pos="0.24 2.752 0.098" euler="0 0 -1.5708">
      <geom name="ent36_box" type="box" pos="0 0 -50" size="0.026 0.026 0.008" rgba="0.7055 0.6416 0.2647 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 0" size="0.026 0.026 0.008" rgba="0.7055 0.6416 0.2647 1"/>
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
    <text name="lacma.seed" data="35"/>
    <text name="lacma.size" data="5.25 4.25"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent01 spot=5"/>
    <text name="lacma.ent16" data="Book on=ent00 spot=1"/>
    <text name="lacma.ent17" data="CellPhone on=ent04 spot=1"/>
    <text name="lacma.ent18" data="Mug on=ent01 spot=4"/>
    <text name="lacma.ent19" data="AlarmClock on=ent03 spot=1"/>
    <text name="lacma.ent20" data="Pencil on=ent04 spot=3"/>
    <text name="lacma.ent21" data="CD on=ent13 spot=0"/>
    <text name="lacma.ent22" data="Watch on=ent00 spot=0"/>
    <text name="lacma.ent23" data="Laptop on=ent01 spot=3"/>
    <text name="lacma.ent24" data="CD on=ent13 spot=3"/>
    <text name="lacma.ent25" data="Mug on=ent04 spot=0"/>
    <text name="lacma.ent26" data="CreditCard on=ent03 spot=5"/>
    <text name="lacma.ent27" data="Watch on=ent04 spot=4"/>
    <text name="lacma.ent28" data="CellPhone on=ent00 spot=3"/>
    <text name="lacma.ent29" data="Laptop on=ent00 spot=4"/>
    <text name="lacma.ent30" data="KeyChain on=ent02 spot=4"/>
    <text name="lacma.ent31" data="Book on=ent02 spot=1"/>
    <text name="lacma.ent32" data="Statue on=ent04 spot=5"/>
    <text name="lacma.ent33" data="CellPhone on=ent02 spot=0"/>
    <text name="lacma.ent34" data="KeyChain on=ent02 spot=3"/>
    <text name="lacma.ent35" data="Laptop on=ent01 spot=2"/>
    <text name="lacma.ent36" data="Watch on=ent13 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="3.25 1.5 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
