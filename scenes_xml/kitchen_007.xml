<mujoco model="kitchen_007">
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
    <light name="sun" directional="true" pos="3.25 2.375 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.25 2.375 0" size="0 0 0.05" rgba="0.7221 0.7182 0.6161 1"/>
    <geom name="wall_s" type="box" pos="3.25 -0.05 1.3" size="3.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.8525 0.7935 0.8063 1"/>
    <geom name="wall_n" type="box" pos="3.25 4.8 1.3" size="3.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.8525 0.7935 0.8063 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.375 1.3" size="0.05 2.375 1.3" contype="0" conaffinity="1" rgba="0.8525 0.7935 0.8063 1"/>
    <geom name="wall_e" type="box" pos="6.55 2.375 1.3" size="0.05 2.375 1.3" contype="0" conaffinity="1" rgba="0.8525 0.7935 0.8063 1"/>
    <geom name="ceiling" type="box" pos="3.25 2.375 2.65" size="3.35 2.475 0.05" group="1" rgba="0.8952 0.8331 0.8466 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.3375 1.6 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="1.3065 0.3375 0.44" rgba="0.708 0.758 0.641 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="1.3065 0.3375 0.02" rgba="0.5664 0.6064 0.5128 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="1.3065 0.3375 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="2.95 4.449 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.437 0.301 0.4" rgba="0.8067 0.9398 0.9016 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.241 0.46" size="0.437 0.06 0.46" rgba="0.6453 0.7519 0.7213 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.437 0.301 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="5.9 0.3485 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.45 0.3485 0.45" rgba="0.2176 0.2549 0.1704 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.42 0.3185 0.01" rgba="0.1741 0.2039 0.1363 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.45 0.3485 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="6.21 3.75 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.77 0.29 0.44" rgba="0.7152 0.6842 0.7559 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.77 0.29 0.02" rgba="0.5722 0.5474 0.6047 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.77 0.29 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.75 2.25 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.746 0.4795 0.025" rgba="0.5792 0.3192 0.2458 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.4476 0.2877 0.355" rgba="0.4634 0.2554 0.1966 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.746 0.4795 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="3.25 0.149 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.149 0.149 0.26" rgba="0.2323 0.3616 0.242 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1341 0.1341 0.015" rgba="0.1859 0.2893 0.1936 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.149 0.149 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="1.65 4.573 0" euler="0 0 3.1416">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.4555 0.177 0.58" rgba="0.7075 0.4799 0.4931 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.4555 0.177 0.02" rgba="0.566 0.3839 0.3945 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.4555 0.177 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="4.6 4.4345 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.3005 0.9" size="0.3505 0.015 0.9" rgba="0.9452 0.926 0.9464 1"/>
      <geom name="ent10_left" type="box" pos="-0.3355 0 0.9" size="0.015 0.3155 0.9" rgba="0.9452 0.926 0.9464 1"/>
      <geom name="ent10_right" type="box" pos="0.3355 0 0.9" size="0.015 0.3155 0.9" rgba="0.9452 0.926 0.9464 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.3205 0.2855 0.015" rgba="0.9452 0.926 0.9464 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.3205 0.2855 0.015" rgba="0.9452 0.926 0.9464 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.3505 0.3155 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3505 0.3155 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="43.15" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3505 0.015 0.9" size="0.3505 0.015 0.9" rgba="0.8034 0.7871 0.8044 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="6.2715 4.186 0.92" euler="0 0 1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.2135 0.16" size="0.314 0.015 0.16" rgba="0.1249 0.2247 0.1239 1"/>
      <geom name="ent11_left" type="box" pos="-0.299 0 0.16" size="0.015 0.2285 0.16" rgba="0.1249 0.2247 0.1239 1"/>
      <geom name="ent11_right" type="box" pos="0.299 0 0.16" size="0.015 0.2285 0.16" rgba="0.1249 0.2247 0.1239 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.284 0.1985 0.015" rgba="0.1249 0.2247 0.1239 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.284 0.1985 0.015" rgba="0.1249 0.2247 0.1239 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.314 0.2285 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.314 0.2285 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="42.55" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.314 0.015 0.16" size="0.314 0.015 0.16" rgba="0.1061 0.191 0.1053 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="6.2665 1.1 0" euler="0 0 1.5708">
      <geom name="ent12_back" type="box" pos="0 -0.2185 0.425" size="0.28 0.015 0.425" rgba="0.638 0.5696 0.3435 1"/>
      <geom name="ent12_left" type="box" pos="-0.265 0 0.425" size="0.015 0.2335 0.425" rgba="0.638 0.5696 0.3435 1"/>
      <geom name="ent12_right" type="box" pos="0.265 0 0.425" size="0.015 0.2335 0.425" rgba="0.638 0.5696 0.3435 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.25 0.2035 0.015" rgba="0.638 0.5696 0.3435 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.25 0.2035 0.015" rgba="0.638 0.5696 0.3435 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.28 0.2335 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.28 0.2335 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="42.04" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.28 0.015 0.425" size="0.28 0.015 0.425" rgba="0.5423 0.4841 0.292 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="2.65 0.28 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.265 0.35" size="0.308 0.015 0.35" rgba="0.5699 0.3819 0.2443 1"/>
      <geom name="ent13_left" type="box" pos="-0.293 0 0.35" size="0.015 0.28 0.35" rgba="0.5699 0.3819 0.2443 1"/>
      <geom name="ent13_right" type="box" pos="0.293 0 0.35" size="0.015 0.28 0.35" rgba="0.5699 0.3819 0.2443 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.278 0.25 0.015" rgba="0.5699 0.3819 0.2443 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.278 0.25 0.015" rgba="0.5699 0.3819 0.2443 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.308 0.28 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.295 0.35" size="0.308 0.015 0.35" rgba="0.4844 0.3246 0.2076 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.248 0.25 0.015" rgba="0.3989 0.2674 0.171 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="3.2413 4.2685 0.9615" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.043 0.1075 0.1615" rgba="0.7815 0.6861 0.762 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.043 0.1075 0.1615" rgba="0.7815 0.6861 0.762 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.3375 2.6888 0.959" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.039 0.039 0.039" rgba="0.7352 0.1199 0.113 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.039 0.039 0.039" rgba="0.7352 0.1199 0.113 1"/>
    </body>
    <body name="ent17" mocap="true" pos="6.355 3.75 0.955" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.09 0.09 0.035" rgba="0.2914 0.4453 0.8483 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.09 0.09 0.035" rgba="0.2914 0.4453 0.8483 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.2473 2.0103 0.8135" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.049 0.049 0.0535" rgba="0.8971 0.8481 0.8456 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.049 0.049 0.0535" rgba="0.8971 0.8481 0.8456 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.3375 2.2532 0.9295" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.14 0.0185 0.0095" rgba="0.7735 0.6302 0.6902 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.14 0.0185 0.0095" rgba="0.7735 0.6302 0.6902 1"/>
    </body>
    <body name="ent20" mocap="true" pos="6.065 3.75 0.9545" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0495 0.0345 0.0345" rgba="0.6788 0.4271 0.2014 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0495 0.0345 0.0345" rgba="0.6788 0.4271 0.2014 1"/>
    </body>
    <body name="ent21" mocap="true" pos="6.355 3.2367 0.9355" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.1305 0.1305 0.0155" rgba="0.899 0.98 0.9728 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.1305 0.1305 0.0155" rgba="0.899 0.98 0.9728 1"/>
    </body>
    <body name="ent22" mocap="true" pos="1.3463 4.6615 1.2295" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0245 0.0245 0.0295" rgba="0.9058 0.8514 0.842 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0245 0.0245 0.0295" rgba="0.9058 0.8514 0.842 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.2527 2.0103 0.798" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.054 0.038 0.038" rgba="0.6332 0.4393 0.214 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.054 0.038 0.038" rgba="0.6332 0.4393 0.214 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.75 2.4897 0.8145" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.027 0.027 0.0545" rgba="0.98 0.9318 0.8756 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.027 0.027 0.0545" rgba="0.98 0.9318 0.8756 1"/>
    </body>
    <body name="ent25" mocap="true" pos="6.065 3.2367 0.957" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0525 0.037 0.037" rgba="0.6334 0.3836 0.2569 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0525 0.037 0.037" rgba="0.6334 0.3836 0.2569 1"/>
    </body>
    <body name="ent26" mocap="true" pos="4.8137 4.5772 0.993" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.038 0.038 0.143" rgba="0.1433 0.3945 0.1371 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.038 0.038 0.143" rgba="0.1433 0.3945 0.1371 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.3375 0.9468 0.936" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.1355 0.1355 0.016" rgba="0.968 0.9251 0.8722 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.1355 0.1355 0.016" rgba="0.968 0.9251 0.8722 1"/>
    </body>
    <body name="ent28" mocap="true" pos="1.65 4.6615 1.21" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0835 0.0195 0.01" rgba="0.7674 0.6771 0.7614 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0835 0.0195 0.01" rgba="0.7674 0.6771 0.7614 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.3375 1.8177 0.975" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.05 0.05 0.055" rgba="0.8896 0.8599 0.9038 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.05 0.05 0.055" rgba="0.8896 0.8599 0.9038 1"/>
    </body>
    <body name="ent30" mocap="true" pos="1.65 4.4845 1.2305" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.1525 0.0405 0.0305" rgba="0.3501 0.379 0.3632 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.1525 0.0405 0.0305" rgba="0.3501 0.379 0.3632 1"/>
    </body>
    <body name="ent31" mocap="true" pos="2.2527 2.4897 0.792" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.159 0.0425 0.032" rgba="0.2888 0.3794 0.2389 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.159 0.0425 0.032" rgba="0.2888 0.3794 0.2389 1"/>
    </body>
    <body name="ent32" mocap="true" pos="3.2473 2.4897 0.776" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.1355 0.1355 0.016" rgba="0.976 0.98 0.8988 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.1355 0.1355 0.016" rgba="0.976 0.98 0.8988 1"/>
    </body>
    <body name="ent33" mocap="true" pos="0.3375 0.5112 0.9305" euler="0 0 -1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.1565 0.0415 0.0105" rgba="0.2756 0.1985 0.268 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.1565 0.0415 0.0105" rgba="0.2756 0.1985 0.268 1"/>
    </body>
    <body name="ent34" mocap="true" pos="2.95 4.5095 0.8185" euler="0 0 3.1416">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.046 0.032 0.0185" rgba="0.9497 0.867 0.1229 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.046 0.032 0.0185" rgba="0.9497 0.867 0.1229 1"/>
    </body>
    <body name="ent35" mocap="true" pos="2.75 2.0103 0.796" euler="0 0 0">
      <geom name="ent35_box" type="box" pos="0 0 -50" size="0.0925 0.0925 0.036" rgba="0.3786 0.5706 0.835 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 0" size="0.0925 0.0925 0.036" rgba="0.3786 0.5706 0.835 1"/>
    </body>
    <body name="ent36" mocap="true" pos="1.3463 4.4845 1.254" euler="0 0 3.1416">
      <geom name="ent36_box" type="box" pos="0 0 0" size="0.049 0.049 0.054" rgba="0.8579 0.9274 0.8027 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 -50" size="0.049 0.049 0.054" rgba="0.8579 0.9274 0.8027 1"/>
    </body>
    <body name="ent37" mocap="true" pos="1.9537 4.6615 1.2465" euler="0 0 3.1416">
      <geom name="ent37_box" type="box" pos="0 0 -50" size="0.023 0.023 0.0465" rgba="0.98 0.98 0.891 1"/>
      <geom name="ent37_ell" type="ellipsoid" pos="0 0 0" size="0.023 0.023 0.0465" rgba="0.98 0.98 0.891 1"/>
    </body>
    <body name="ent38" mocap="true" pos="0.3375 1.3823 1.0095" euler="0 0 -1.5708">
      <geom name="ent38_box" type="box" pos="0 0 0" size="0.1295 0.1295 0.0895" rgba="0.4758 0.4802 0.5365 1"/>
      <geom name="ent38_ell" type="ellipsoid" pos="0 0 -50" size="0.1295 0.1295 0.0895" rgba="0.4758 0.4802 0.5365 1"/>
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
    <text name="lacma.seed" data="7"/>
    <text name="lacma.size" data="6.5 4.75"/>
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
    <text name="lacma.ent15" data="Faucet on=ent01 spot=1"/>
    <text name="lacma.ent16" data="Apple on=ent00 spot=4"/>
    <text name="lacma.ent17" data="Bowl on=ent03 spot=3"/>
    <text name="lacma.ent18" data="Mug on=ent04 spot=5"/>
    <text name="lacma.ent19" data="Knife on=ent00 spot=2"/>
    <text name="lacma.ent20" data="Potato on=ent03 spot=0"/>
    <text name="lacma.ent21" data="Plate on=ent03 spot=4"/>
    <text name="lacma.ent22" data="Egg on=ent06 spot=5"/>
    <text name="lacma.ent23" data="Potato on=ent04 spot=4"/>
    <text name="lacma.ent24" data="SaltShaker on=ent04 spot=0"/>
    <text name="lacma.ent25" data="Potato on=ent03 spot=1"/>
    <text name="lacma.ent26" data="WineBottle on=ent10 spot=4"/>
    <text name="lacma.ent27" data="Plate on=ent00 spot=3"/>
    <text name="lacma.ent28" data="Spoon on=ent06 spot=3"/>
    <text name="lacma.ent29" data="Mug on=ent00 spot=0"/>
    <text name="lacma.ent30" data="Ladle on=ent06 spot=0"/>
    <text name="lacma.ent31" data="Ladle on=ent04 spot=1"/>
    <text name="lacma.ent32" data="Plate on=ent04 spot=2"/>
    <text name="lacma.ent33" data="Spatula on=ent00 spot=5"/>
    <text name="lacma.ent34" data="DishSponge on=ent01 spot=3"/>
    <text name="lacma.ent35" data="Bowl on=ent04 spot=3"/>
    <text name="lacma.ent36" data="Mug on=ent06 spot=2"/>
    <text name="lacma.ent37" data="SaltShaker on=ent06 spot=4"/>
    <text name="lacma.ent38" data="Pot on=ent00 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1 2.75 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
