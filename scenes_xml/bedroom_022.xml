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
    <body name="ent04" pos="3.3 0.1735 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1735 0.1735 0.26" rgba="0.3525 0.4031 0.2819 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1561 0.1561 0.015" rgba="0.282 0.3224 0.2255 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1735 0.1735 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="1.85 4.5775 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0.1 0.225" size="0.4225 0.3225 0.225" rgba="0.5607 0.2783 0.3068 1"/>
      <geom name="ent05_v1" type="box" pos="0 -0.3225 0.4" size="0.4225 0.1 0.4" rgba="0.4485 0.2227 0.2454 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.4" size="0.4225 0.4225 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.2205 3.05 0" euler="0 0 -1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.575" size="0.2205 0.2205 0.025" rgba="0.5938 0.3701 0.3215 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.275" size="0.1323 0.1323 0.275" rgba="0.4751 0.2961 0.2572 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.3" size="0.2205 0.2205 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.89" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.269 0.015 0.425" size="0.269 0.015 0.425" rgba="0.5263 0.4189 0.3039 1" mass="1"/>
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
    <body name="ent13" pos="3.9 4.776 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.209 0.35" size="0.2465 0.015 0.35" rgba="0.6289 0.4465 0.2975 1"/>
      <geom name="ent13_left" type="box" pos="-0.2315 0 0.35" size="0.015 0.224 0.35" rgba="0.6289 0.4465 0.2975 1"/>
      <geom name="ent13_right" type="box" pos="0.2315 0 0.35" size="0.015 0.224 0.35" rgba="0.6289 0.4465 0.2975 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2165 0.194 0.015" rgba="0.6289 0.4465 0.2975 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2165 0.194 0.015" rgba="0.6289 0.4465 0.2975 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2465 0.224 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.239 0.35" size="0.2465 0.015 0.35" rgba="0.5345 0.3796 0.2529 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.1865 0.194 0.015" rgba="0.4402 0.3126 0.2082 1" mass="0.5"/>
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
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.248 0.35" size="0.256 0.015 0.35" rgba="0.524 0.3254 0.1901 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.196 0.203 0.015" rgba="0.4315 0.268 0.1565 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="4.1202 1.0307 1.119" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.107 0.107 0.219" rgba="0.9146 0.8551 0.6312 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.107 0.107 0.219" rgba="0.9146 0.8551 0.6312 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.8608 0.65 0.9195" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1065 0.0775 0.0195" rgba="0.614 0.1815 0.2041 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1065 0.0775 0.0195" rgba="0.614 0.1815 0.2041 1"/>
    </body>
    <body name="ent17" mocap="true" pos="3.7625 2.05 0.7575" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.041 0.0765 0.0075" rgba="0.1735 0.0448 0.1497 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.041 0.0765 0.0075" rgba="0.1735 0.0448 0.1497 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.7625 1.6167 0.8005" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.046 0.046 0.0505" rgba="0.8514 0.8245 0.8244 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.046 0.046 0.0505" rgba="0.8514 0.8245 0.8244 1"/>
    </body>
    <body name="ent19" mocap="true" pos="4.0295 4.0103 0.6485" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0585 0.034 0.0485" rgba="0.7571 0.3197 0.2145 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0585 0.034 0.0485" rgba="0.7571 0.3197 0.2145 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.3675 2.9397 0.605" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.0875 0.005 0.005" rgba="0.9019 0.8004 0.1261 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.0875 0.005 0.005" rgba="0.9019 0.8004 0.1261 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.652 0.233 0.095" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0595 0.0595 0.005" rgba="0.7721 0.8512 0.8517 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0595 0.0595 0.005" rgba="0.7721 0.8512 0.8517 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.8608 0.2693 0.9495" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.099 0.0595 0.0495" rgba="0.6006 0.6724 0.9222 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.099 0.0595 0.0495" rgba="0.6006 0.6724 0.9222 1"/>
    </body>
    <body name="ent23" mocap="true" pos="1.6523 1.9017 0.718" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.0565 0.0565 0.118" rgba="0.7244 0.7032 0.6777 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.0565 0.0565 0.118" rgba="0.7244 0.7032 0.6777 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.0735 3.1603 0.7435" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0715 0.0715 0.1435" rgba="0.3395 0.5832 0.5238 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0715 0.0715 0.1435" rgba="0.3395 0.5832 0.5238 1"/>
    </body>
    <body name="ent25" mocap="true" pos="4.0875 1.6167 0.7715" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.1185 0.086 0.0215" rgba="0.5257 0.1698 0.1767 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.1185 0.086 0.0215" rgba="0.5257 0.1698 0.1767 1"/>
    </body>
    <body name="ent26" mocap="true" pos="4.0875 2.4833 0.766" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.181 0.1275 0.016" rgba="0.3803 0.2918 0.3785 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.181 0.1275 0.016" rgba="0.3803 0.2918 0.3785 1"/>
    </body>
    <body name="ent27" mocap="true" pos="4.0875 2.05 0.7555" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.0915 0.0055 0.0055" rgba="0.9321 0.8159 0.0787 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.0915 0.0055 0.0055" rgba="0.9321 0.8159 0.0787 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.0735 2.9397 0.608" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0265 0.0265 0.008" rgba="0.631 0.5901 0.1325 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0265 0.0265 0.008" rgba="0.631 0.5901 0.1325 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.127 4.7593 0.084" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.049 0.049 0.054" rgba="0.9358 0.8457 0.8928 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.049 0.049 0.054" rgba="0.9358 0.8457 0.8928 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.7477 1.9017 0.615" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.1685 0.119 0.015" rgba="0.3254 0.325 0.3806 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.1685 0.119 0.015" rgba="0.3254 0.325 0.3806 1"/>
    </body>
    <body name="ent31" mocap="true" pos="1.6523 0.4603 0.616" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.181 0.128 0.016" rgba="0.3812 0.3683 0.3922 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.181 0.128 0.016" rgba="0.3812 0.3683 0.3922 1"/>
    </body>
    <body name="ent32" mocap="true" pos="3.7625 2.4833 0.7555" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.046 0.03 0.0055" rgba="0.1841 0.5349 0.8302 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.046 0.03 0.0055" rgba="0.1841 0.5349 0.8302 1"/>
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
    <text name="lacma.ent15" data="DeskLamp on=ent02 spot=5"/>
    <text name="lacma.ent16" data="Book on=ent02 spot=0"/>
    <text name="lacma.ent17" data="CellPhone on=ent01 spot=0"/>
    <text name="lacma.ent18" data="Mug on=ent01 spot=1"/>
    <text name="lacma.ent19" data="AlarmClock on=ent03 spot=3"/>
    <text name="lacma.ent20" data="Pencil on=ent06 spot=1"/>
    <text name="lacma.ent21" data="CD on=ent14 spot=2"/>
    <text name="lacma.ent22" data="TissueBox on=ent02 spot=1"/>
    <text name="lacma.ent23" data="Statue on=ent00 spot=1"/>
    <text name="lacma.ent24" data="Vase on=ent06 spot=4"/>
    <text name="lacma.ent25" data="Book on=ent01 spot=4"/>
    <text name="lacma.ent26" data="Laptop on=ent01 spot=5"/>
    <text name="lacma.ent27" data="Pencil on=ent01 spot=3"/>
    <text name="lacma.ent28" data="Watch on=ent06 spot=5"/>
    <text name="lacma.ent29" data="Mug on=ent10 spot=4"/>
    <text name="lacma.ent30" data="Laptop on=ent00 spot=0"/>
    <text name="lacma.ent31" data="Laptop on=ent00 spot=5"/>
    <text name="lacma.ent32" data="CreditCard on=ent01 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.25 3.25 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
