<mujoco model="kitchen_013">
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
    <light name="sun" directional="true" pos="3.375 3.125 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.375 3.125 0" size="0 0 0.05" rgba="0.7242 0.62 0.5989 1"/>
    <geom name="wall_s" type="box" pos="3.375 -0.05 1.3" size="3.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.8133 0.7849 0.7746 1"/>
    <geom name="wall_n" type="box" pos="3.375 6.3 1.3" size="3.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.8133 0.7849 0.7746 1"/>
    <geom name="wall_w" type="box" pos="-0.05 3.125 1.3" size="0.05 3.125 1.3" contype="0" conaffinity="1" rgba="0.8133 0.7849 0.7746 1"/>
    <geom name="wall_e" type="box" pos="6.8 3.125 1.3" size="0.05 3.125 1.3" contype="0" conaffinity="1" rgba="0.8133 0.7849 0.7746 1"/>
    <geom name="ceiling" type="box" pos="3.375 3.125 2.65" size="3.475 3.225 0.05" group="1" rgba="0.854 0.8242 0.8134 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.7 5.983 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="0.556 0.267 0.44" rgba="0.8274 0.7857 0.7173 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="0.556 0.267 0.02" rgba="0.6619 0.6285 0.5738 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="0.556 0.267 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="5.85 5.9505 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4345 0.2995 0.4" rgba="0.806 0.943 0.9059 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2395 0.46" size="0.4345 0.06 0.46" rgba="0.6448 0.7544 0.7247 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4345 0.2995 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.354 5.7 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.4565 0.354 0.45" rgba="0.2529 0.2686 0.2181 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.4265 0.324 0.01" rgba="0.2023 0.2149 0.1745 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.4565 0.354 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.3055 2.65 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.956 0.3055 0.44" rgba="0.8015 0.7547 0.6455 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.956 0.3055 0.02" rgba="0.6412 0.6038 0.5164 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.956 0.3055 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.15 2 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.7085 0.4555 0.025" rgba="0.5465 0.3249 0.2481 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.4251 0.2733 0.355" rgba="0.4372 0.2599 0.1985 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.7085 0.4555 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.17 1.35 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.17 0.17 0.26" rgba="0.3374 0.3037 0.2904 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.153 0.153 0.015" rgba="0.2699 0.243 0.2323 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.17 0.17 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="1.75 5.888 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.347 0.9" size="0.402 0.015 0.9" rgba="0.8698 0.9777 0.9704 1"/>
      <geom name="ent10_left" type="box" pos="-0.387 0 0.9" size="0.015 0.362 0.9" rgba="0.8698 0.9777 0.9704 1"/>
      <geom name="ent10_right" type="box" pos="0.387 0 0.9" size="0.015 0.362 0.9" rgba="0.8698 0.9777 0.9704 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.372 0.332 0.015" rgba="0.8698 0.9777 0.9704 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.372 0.332 0.015" rgba="0.8698 0.9777 0.9704 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.402 0.362 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.402 0.362 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="44.1" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.402 0.015 0.9" size="0.402 0.015 0.9" rgba="0.7393 0.831 0.8248 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="3.412 6.0695 0.92" euler="0 0 3.1416">
      <geom name="ent11_back" type="box" pos="0 -0.1655 0.16" size="0.248 0.015 0.16" rgba="0.1032 0.0935 0.158 1"/>
      <geom name="ent11_left" type="box" pos="-0.233 0 0.16" size="0.015 0.1805 0.16" rgba="0.1032 0.0935 0.158 1"/>
      <geom name="ent11_right" type="box" pos="0.233 0 0.16" size="0.015 0.1805 0.16" rgba="0.1032 0.0935 0.158 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.218 0.1505 0.015" rgba="0.1032 0.0935 0.158 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.218 0.1505 0.015" rgba="0.1032 0.0935 0.158 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.248 0.1805 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.248 0.1805 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.61" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.248 0.015 0.16" size="0.248 0.015 0.16" rgba="0.0878 0.0795 0.1343 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="6.5345 3.85 0" euler="0 0 1.5708">
      <geom name="ent12_back" type="box" pos="0 -0.2005 0.425" size="0.2585 0.015 0.425" rgba="0.5418 0.5407 0.4019 1"/>
      <geom name="ent12_left" type="box" pos="-0.2435 0 0.425" size="0.015 0.2155 0.425" rgba="0.5418 0.5407 0.4019 1"/>
      <geom name="ent12_right" type="box" pos="0.2435 0 0.425" size="0.015 0.2155 0.425" rgba="0.5418 0.5407 0.4019 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.2285 0.1855 0.015" rgba="0.5418 0.5407 0.4019 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.2285 0.1855 0.015" rgba="0.5418 0.5407 0.4019 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.2585 0.2155 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.2585 0.2155 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="41.74" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.2585 0.015 0.425" size="0.2585 0.015 0.425" rgba="0.4605 0.4596 0.3416 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="4.25 0.227 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.212 0.35" size="0.2495 0.015 0.35" rgba="0.4803 0.4188 0.2318 1"/>
      <geom name="ent13_left" type="box" pos="-0.2345 0 0.35" size="0.015 0.227 0.35" rgba="0.4803 0.4188 0.2318 1"/>
      <geom name="ent13_right" type="box" pos="0.2345 0 0.35" size="0.015 0.227 0.35" rgba="0.4803 0.4188 0.2318 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2195 0.197 0.015" rgba="0.4803 0.4188 0.2318 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2195 0.197 0.015" rgba="0.4803 0.4188 0.2318 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2495 0.227 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.242 0.35" size="0.2495 0.015 0.35" rgba="0.4083 0.3559 0.197 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.1895 0.197 0.015" rgba="0.3362 0.2931 0.1623 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="5.15 0.2715 0" euler="0 0 0">
      <geom name="ent14_back" type="box" pos="0 -0.2565 0.35" size="0.299 0.015 0.35" rgba="0.4943 0.3728 0.2811 1"/>
      <geom name="ent14_left" type="box" pos="-0.284 0 0.35" size="0.015 0.2715 0.35" rgba="0.4943 0.3728 0.2811 1"/>
      <geom name="ent14_right" type="box" pos="0.284 0 0.35" size="0.015 0.2715 0.35" rgba="0.4943 0.3728 0.2811 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.269 0.2415 0.015" rgba="0.4943 0.3728 0.2811 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.269 0.2415 0.015" rgba="0.4943 0.3728 0.2811 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.299 0.2715 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.2865 0.35" size="0.299 0.015 0.35" rgba="0.4202 0.3169 0.2389 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.239 0.2415 0.015" rgba="0.346 0.261 0.1968 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="6.1397 6.0103 0.9445" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0385 0.0965 0.1445" rgba="0.7596 0.8043 0.7203 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0385 0.0965 0.1445" rgba="0.7596 0.8043 0.7203 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.9222 2.4723 0.797" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.037 0.037 0.037" rgba="0.873 0.1381 0.0456 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.037" rgba="0.873 0.1381 0.0456 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.3055 2.4907 0.9535" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.0865 0.0865 0.0335" rgba="0.35 0.5337 0.8648 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.0865 0.0865 0.0335" rgba="0.35 0.5337 0.8648 1"/>
    </body>
    <body name="ent18" mocap="true" pos="6.6272 3.6977 0.081" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.046 0.046 0.051" rgba="0.8261 0.9533 0.8922 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.046 0.046 0.051" rgba="0.8261 0.9533 0.8922 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.3055 2.172 0.93" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.15 0.02 0.01" rgba="0.7141 0.6975 0.8257 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.15 0.02 0.01" rgba="0.7141 0.6975 0.8257 1"/>
    </body>
    <body name="ent20" mocap="true" pos="4.0707 6.1165 0.952" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.046 0.032 0.032" rgba="0.6447 0.5032 0.2862 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.046 0.032 0.032" rgba="0.6447 0.5032 0.2862 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.3778 2.4723 0.7765" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.136 0.136 0.0165" rgba="0.9532 0.8714 0.98 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.136 0.136 0.0165" rgba="0.9532 0.8714 0.98 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.3778 1.5277 0.7895" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0245 0.0245 0.0295" rgba="0.9787 0.9425 0.8449 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0245 0.0245 0.0295" rgba="0.9787 0.9425 0.8449 1"/>
    </body>
    <body name="ent23" mocap="true" pos="6.6272 3.85 0.0935" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.042 0.042 0.0635" rgba="0.6552 0.9201 0.9262 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.042 0.042 0.0635" rgba="0.6552 0.9201 0.9262 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.9222 1.5277 0.793" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.038 0.038 0.033" rgba="0.8562 0.1227 0.1354 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.038 0.038 0.033" rgba="0.8562 0.1227 0.1354 1"/>
    </body>
    <body name="ent25" mocap="true" pos="6.6272 4.0023 0.082" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.047 0.047 0.052" rgba="0.8406 0.9588 0.7817 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.047 0.047 0.052" rgba="0.8406 0.9588 0.7817 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.516 5.4157 1.038" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.1075 0.086 0.118" rgba="0.6094 0.5488 0.6678 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.1075 0.086 0.118" rgba="0.6094 0.5488 0.6678 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.3055 2.8093 0.989" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.079 0.079 0.069" rgba="0.3874 0.7864 0.3585 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.079 0.079 0.069" rgba="0.3874 0.7864 0.3585 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.3055 1.8533 0.927" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0925 0.014 0.007" rgba="0.7395 0.8261 0.8525 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0925 0.014 0.007" rgba="0.7395 0.8261 0.8525 1"/>
    </body>
    <body name="ent29" mocap="true" pos="4.0707 5.8495 0.951" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.156 0.0415 0.031" rgba="0.3316 0.273 0.2831 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.156 0.0415 0.031" rgba="0.3316 0.273 0.2831 1"/>
    </body>
    <body name="ent30" mocap="true" pos="2.9222 2 0.774" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.115 0.115 0.014" rgba="0.98 0.98 0.9067 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.115 0.115 0.014" rgba="0.98 0.98 0.9067 1"/>
    </body>
    <body name="ent31" mocap="true" pos="1.75 5.722 0.9165" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.076 0.076 0.0665" rgba="0.3342 0.7918 0.3449 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.076 0.076 0.0665" rgba="0.3342 0.7918 0.3449 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.3055 3.4467 0.9415" euler="0 0 -1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.054 0.038 0.0215" rgba="0.98 0.8527 0.2706 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.054 0.038 0.0215" rgba="0.98 0.8527 0.2706 1"/>
    </body>
    <body name="ent33" mocap="true" pos="3.3778 2 0.77" euler="0 0 1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.1505 0.04 0.01" rgba="0.2271 0.199 0.255 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.1505 0.04 0.01" rgba="0.2271 0.199 0.255 1"/>
    </body>
    <body name="ent34" mocap="true" pos="0.3055 3.128 0.935" euler="0 0 -1.5708">
      <geom name="ent34_box" type="box" pos="0 0 -50" size="0.1265 0.1265 0.015" rgba="0.9265 0.8919 0.9783 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 0" size="0.1265 0.1265 0.015" rgba="0.9265 0.8919 0.9783 1"/>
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
    <text name="lacma.seed" data="13"/>
    <text name="lacma.size" data="6.75 6.25"/>
    <text name="lacma.ent00" data="CounterTop"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="StoveBurner"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="DiningTable"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent10" data="Fridge"/>
    <text name="lacma.ent11" data="Microwave"/>
    <text name="lacma.ent12" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=4"/>
    <text name="lacma.ent16" data="Apple on=ent04 spot=2"/>
    <text name="lacma.ent17" data="Bowl on=ent03 spot=1"/>
    <text name="lacma.ent18" data="Mug on=ent12 spot=4"/>
    <text name="lacma.ent19" data="Knife on=ent03 spot=3"/>
    <text name="lacma.ent20" data="Potato on=ent00 spot=4"/>
    <text name="lacma.ent21" data="Plate on=ent04 spot=5"/>
    <text name="lacma.ent22" data="Egg on=ent04 spot=4"/>
    <text name="lacma.ent23" data="Cup on=ent12 spot=3"/>
    <text name="lacma.ent24" data="Tomato on=ent04 spot=1"/>
    <text name="lacma.ent25" data="Mug on=ent12 spot=5"/>
    <text name="lacma.ent26" data="Kettle on=ent02 spot=2"/>
    <text name="lacma.ent27" data="Lettuce on=ent03 spot=0"/>
    <text name="lacma.ent28" data="ButterKnife on=ent03 spot=5"/>
    <text name="lacma.ent29" data="Ladle on=ent00 spot=1"/>
    <text name="lacma.ent30" data="Plate on=ent04 spot=0"/>
    <text name="lacma.ent31" data="Lettuce on=ent10 spot=0"/>
    <text name="lacma.ent32" data="DishSponge on=ent03 spot=4"/>
    <text name="lacma.ent33" data="Spatula on=ent04 spot=3"/>
    <text name="lacma.ent34" data="Plate on=ent03 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.25 3 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
