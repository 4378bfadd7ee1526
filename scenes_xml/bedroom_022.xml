<mujoco model="bedroom_022">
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
    <light name="sun" directional="true" pos="2.125 2.5 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.125 2.5 0" size="0 0 0.05" rgba="0.6468 0.474 0.3053 1"/>
    <geom name="wall_s" type="box" pos="2.125 -0.05 1.3" size="2.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.9009 0.8162 0.8238 1"/>
    <geom name="wall_n" type="box" pos="2.125 5.05 1.3" size="2.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.9009 0.8162 0.8238 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.5 1.3" size="0.05 2.5 1.3" contype="0" conaffinity="1" rgba="0.9009 0.8162 0.8238 1"/>
    <geom name="wall_e" type="box" pos="4.3 2.5 1.3" size="0.05 2.5 1.3" contype="0" conaffinity="1" rgba="0.9009 0.8162 0.8238 1"/>
    <geom name="ceiling" type="box" pos="2.125 2.5 2.65" size="2.225 2.6 0.05" group="1" rgba="0.946 0.8571 0.8649 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="1.2 1.131 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.9045 1.081 0.3" rgba="0.7776 0.8655 0.933 1"/>
      <geom name="ent00_v1" type="box" pos="0 -1.081 0.5" size="0.9045 0.05 0.5" rgba="0.622 0.6924 0.7464 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.9045 1.131 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="3.925 2.05 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.65 0.325 0.025" rgba="0.4653 0.3167 0.2642 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.39 0.195 0.35" rgba="0.3723 0.2533 0.2114 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.65 0.325 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3.9905 0.65 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.571 0.2595 0.43" rgba="0.4863 0.3587 0.2584 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.571 0.2595 0.02" rgba="0.389 0.2869 0.2067 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.571 0.2595 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="4.0295 3.9 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2205 0.2205 0.025" rgba="0.5815 0.4105 0.2787 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1323 0.1323 0.275" rgba="0.4652 0.3284 0.223 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2205 0.2205 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="1.15 4.8265 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1735 0.1735 0.26" rgba="0.2941 0.3396 0.3441 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1561 0.1561 0.015" rgba="0.2353 0.2717 0.2753 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1735 0.1735 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="3.1 4.542 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0.1 0.225" size="0.458 0.358 0.225" rgba="0.6525 0.3531 0.2819 1"/>
      <geom name="ent05_v1" type="box" pos="0 -0.358 0.4" size="0.458 0.1 0.4" rgba="0.522 0.2824 0.2255 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.4" size="0.458 0.458 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="1.65 4.7515 0" euler="0 0 3.1416">
      <geom name="ent06_v0" type="box" pos="0 0 0.575" size="0.2485 0.2485 0.025" rgba="0.6068 0.4592 0.2368 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.275" size="0.1491 0.1491 0.275" rgba="0.4854 0.3674 0.1894 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.3" size="0.2485 0.2485 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.224 4.6 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.209 0.425" size="0.269 0.015 0.425" rgba="0.6192 0.4928 0.3576 1"/>
      <geom name="ent10_left" type="box" pos="-0.254 0 0.425" size="0.015 0.224 0.425" rgba="0.6192 0.4928 0.3576 1"/>
      <geom name="ent10_right" type="box" pos="0.254 0 0.425" size="0.015 0.224 0.425" rgba="0.6192 0.4928 0.3576 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.239 0.194 0.015" rgba="0.6192 0.4928 0.3576 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.239 0.194 0.015" rgba="0.6192 0.4928 0.3576 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.269 0.224 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.269 0.224 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.269 0.015 0.425" size="0.269 0.015 0.425" rgba="0.5263 0.4189 0.3039 1"/>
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
    <body name="ent13" pos="3.9 4.776 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.209 0.35" size="0.2465 0.015 0.35" rgba="0.6289 0.4465 0.2975 1"/>
      <geom name="ent13_left" type="box" pos="-0.2315 0 0.35" size="0.015 0.224 0.35" rgba="0.6289 0.4465 0.2975 1"/>
      <geom name="ent13_right" type="box" pos="0.2315 0 0.35" size="0.015 0.224 0.35" rgba="0.6289 0.4465 0.2975 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2165 0.194 0.015" rgba="0.6289 0.4465 0.2975 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2165 0.194 0.015" rgba="0.6289 0.4465 0.2975 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2465 0.224 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.239 0.35" size="0.2465 0.015 0.35" rgba="0.5345 0.3796 0.2529 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.1865 0.194 0.015" rgba="0.4402 0.3126 0.2082 1"/>
      </body>
    </body>
    <body name="ent14" pos="2.75 0.233 0" euler="0 0 0">
      <geom name="ent14_back" type="box" pos="0 -0.218 0.35" size="0.256 0.015 0.35" rgba="0.6165 0.3828 0.2236 1"/>
      <geom name="ent14_left" type="box" pos="-0.241 0 0.35" size="0.015 0.233 0.35" rgba="0.6165 0.3828 0.2236 1"/>
      <geom name="ent14_right" type="box" pos="0.241 0 0.35" size="0.015 0.233 0.35" rgba="0.6165 0.3828 0.2236 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.226 0.203 0.015" rgba="0.6165 0.3828 0.2236 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.226 0.203 0.015" rgba="0.6165 0.3828 0.2236 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.256 0.233 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.248 0.35" size="0.256 0.015 0.35" rgba="0.524 0.3254 0.1901 1"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.196 0.203 0.015" rgba="0.4315 0.268 0.1565 1"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="3.929 3.9 0.81" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1025 0.1025 0.21" rgba="0.9375 0.7969 0.6196 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1025 0.1025 0.21" rgba="0.9375 0.7969 0.6196 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.72 2.58 0.77" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.109 0.0795 0.02" rgba="0.5201 0.2215 0.3224 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.109 0.0795 0.02" rgba="0.5201 0.2215 0.3224 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.2 0.17 0.6075" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.041 0.077 0.0075" rgba="0.1486 0.1556 0.0845 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.041 0.077 0.0075" rgba="0.1486 0.1556 0.0845 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.5215 4.623 0.6535" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0485 0.0485 0.0535" rgba="0.9097 0.9146 0.8551 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0485 0.0485 0.0535" rgba="0.9097 0.9146 0.8551 1"/>
    </body>
    <body name="ent19" mocap="true" pos="1.65 4.623 0.652" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0625 0.0365 0.052" rgba="0.814 0.2815 0.1541 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0625 0.0365 0.052" rgba="0.814 0.2815 0.1541 1"/>
    </body>
    <body name="ent20" mocap="true" pos="4.13 2.58 0.755" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.087 0.005 0.005" rgba="0.9107 0.8735 0.0448 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.087 0.005 0.005" rgba="0.9107 0.8735 0.0448 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.75 0.316 0.095" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.062 0.062 0.005" rgba="0.8014 0.7745 0.8744 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.062 0.062 0.005" rgba="0.8014 0.7745 0.8744 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.9 4.85 0.0975" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0245 0.0245 0.0075" rgba="0.7272 0.5571 0.2197 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0245 0.0245 0.0075" rgba="0.7272 0.5571 0.2197 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.72 2.05 0.7655" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.173 0.122 0.0155" rgba="0.3019 0.3504 0.4061 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.173 0.122 0.0155" rgba="0.3019 0.3504 0.4061 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.674 0.15 0.095" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0595 0.0595 0.005" rgba="0.7749 0.7721 0.9012 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0595 0.0595 0.005" rgba="0.7749 0.7721 0.9012 1"/>
    </body>
    <body name="ent25" mocap="true" pos="4.13 4.0005 0.6055" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0705 0.0055 0.0055" rgba="0.1006 0.1224 0.7722 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0705 0.0055 0.0055" rgba="0.1006 0.1224 0.7722 1"/>
    </body>
    <body name="ent26" mocap="true" pos="4.13 3.9 0.6055" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.071 0.0055 0.0055" rgba="0.1648 0.1744 0.7032 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.071 0.0055 0.0055" rgba="0.1648 0.1744 0.7032 1"/>
    </body>
    <body name="ent27" mocap="true" pos="4.13 1.52 0.7885" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0985 0.0985 0.0385" rgba="0.3395 0.4832 0.7738 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0985 0.0985 0.0385" rgba="0.3395 0.4832 0.7738 1"/>
    </body>
    <body name="ent28" mocap="true" pos="4.13 1.101 0.9215" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.1185 0.086 0.0215" rgba="0.6685 0.1257 0.2198 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.1185 0.086 0.0215" rgba="0.6685 0.1257 0.2198 1"/>
    </body>
    <body name="ent29" mocap="true" pos="4.13 2.05 0.7555" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.068 0.0055 0.0055" rgba="0.1303 0.1418 0.6985 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.068 0.0055 0.0055" rgba="0.1303 0.1418 0.6985 1"/>
    </body>
    <body name="ent30" mocap="true" pos="1.7785 4.88 0.6065" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0805 0.0065 0.0065" rgba="0.1721 0.1821 0.7159 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0805 0.0065 0.0065" rgba="0.1721 0.1821 0.7159 1"/>
    </body>
    <body name="ent31" mocap="true" pos="4.13 0.65 1.0215" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.0585 0.0585 0.1215" rgba="0.681 0.6901 0.5325 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.0585 0.0585 0.1215" rgba="0.681 0.6901 0.5325 1"/>
    </body>
    <body name="ent32" mocap="true" pos="3.72 1.52 0.7645" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.1665 0.1175 0.0145" rgba="0.2892 0.3858 0.3257 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.1665 0.1175 0.0145" rgba="0.2892 0.3858 0.3257 1"/>
    </body>
    <body name="ent33" mocap="true" pos="0.298 4.481 0.088" euler="0 0 -1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.0525 0.0525 0.058" rgba="0.8754 0.875 0.8506 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.0525 0.0525 0.058" rgba="0.8754 0.875 0.8506 1"/>
    </body>
    <body name="ent34" mocap="true" pos="3.929 3.7995 0.6585" euler="0 0 1.5708">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.0535 0.0535 0.0585" rgba="0.864 0.9312 0.8683 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.0535 0.0535 0.0585" rgba="0.864 0.9312 0.8683 1"/>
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
    <text name="lacma.seed" data="22"/>
    <text name="lacma.size" data="4.25 5"/>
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
    <text name="lacma.ent15" data="DeskLamp on=ent03 spot=0"/>
    <text name="lacma.ent16" data="Book on=ent01 spot=2"/>
    <text name="lacma.ent17" data="CellPhone on=ent00 spot=3"/>
    <text name="lacma.ent18" data="Mug on=ent06 spot=2"/>
    <text name="lacma.ent19" data="AlarmClock on=ent06 spot=0"/>
    <text name="lacma.ent20" data="Pencil on=ent01 spot=5"/>
    <text name="lacma.ent21" data="CD on=ent14 spot=0"/>
    <text name="lacma.ent22" data="Watch on=ent13 spot=3"/>
    <text name="lacma.ent23" data="Laptop on=ent01 spot=0"/>
    <text name="lacma.ent24" data="CD on=ent14 spot=4"/>
    <text name="lacma.ent25" data="Pen on=ent03 spot=5"/>
    <text name="lacma.ent26" data="Pen on=ent03 spot=3"/>
    <text name="lacma.ent27" data="Bowl on=ent01 spot=4"/>
    <text name="lacma.ent28" data="Book on=ent02 spot=5"/>
    <text name="lacma.ent29" data="Pen on=ent01 spot=3"/>
    <text name="lacma.ent30" data="Pen on=ent06 spot=4"/>
    <text name="lacma.ent31" data="Statue on=ent02 spot=3"/>
    <text name="lacma.ent32" data="Laptop on=ent01 spot=1"/>
    <text name="lacma.ent33" data="Mug on=ent10 spot=2"/>
    <text name="lacma.ent34" data="Mug on=ent03 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.25 3.75 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
