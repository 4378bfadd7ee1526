<mujoco model="bathroom_027">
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
    <light name="sun" directional="true" pos="1.875 1.75 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.875 1.75 0" size="0 0 0.05" rgba="0.8105 0.8047 0.7981 1"/>
    <geom name="wall_s" type="box" pos="1.875 -0.05 1.3" size="1.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8347 0.8132 0.7729 1"/>
    <geom name="wall_n" type="box" pos="1.875 3.55 1.3" size="1.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8347 0.8132 0.7729 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.75 1.3" size="0.05 1.75 1.3" contype="0" conaffinity="1" rgba="0.8347 0.8132 0.7729 1"/>
    <geom name="wall_e" type="box" pos="3.8 1.75 1.3" size="0.05 1.75 1.3" contype="0" conaffinity="1" rgba="0.8347 0.8132 0.7729 1"/>
    <geom name="ceiling" type="box" pos="1.875 1.75 2.65" size="1.975 1.85 0.05" group="1" rgba="0.8764 0.8538 0.8116 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.4405 2.75 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1194 0.2095 0.21" rgba="0.98 0.98 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.2095 0.375" size="0.199 0.1 0.375" rgba="0.784 0.784 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.199 0.3095 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.3385 0.8 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4915 0.3385 0.4" rgba="0.8079 0.8575 0.978 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2785 0.46" size="0.4915 0.06 0.46" rgba="0.6463 0.686 0.7824 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4915 0.3385 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.1 3.1195 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.7605 0.3805 0.075" rgba="0.9656 0.98 0.9028 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.3305 0.275" size="0.7605 0.05 0.275" rgba="0.7725 0.784 0.7223 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.7605 0.3805 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2.1 0.2905 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.123 0.2905 0.44" rgba="0.7467 0.6839 0.7444 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.123 0.2905 0.02" rgba="0.5974 0.5471 0.5955 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.123 0.2905 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.2 3.3505 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1495 0.1495 0.26" rgba="0.3406 0.383 0.2499 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1346 0.1346 0.015" rgba="0.2725 0.3064 0.2 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1495 0.1495 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="3.684 1.95 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 -0.046 0.85" size="0.22 0.02 0.25" rgba="0.7386 0.7677 0.7666 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.22 0.066 0.02" rgba="0.5909 0.6141 0.6133 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.22 0.066 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.173 2.95 0" euler="0 0 -1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.4445 0.173 0.58" rgba="0.6619 0.4718 0.3625 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.4445 0.173 0.02" rgba="0.5295 0.3774 0.29 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.4445 0.173 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3.534 1.25 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.201 0.425" size="0.259 0.015 0.425" rgba="0.5834 0.4469 0.3116 1"/>
      <geom name="ent10_left" type="box" pos="-0.244 0 0.425" size="0.015 0.216 0.425" rgba="0.5834 0.4469 0.3116 1"/>
      <geom name="ent10_right" type="box" pos="0.244 0 0.425" size="0.015 0.216 0.425" rgba="0.5834 0.4469 0.3116 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.229 0.186 0.015" rgba="0.5834 0.4469 0.3116 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.229 0.186 0.015" rgba="0.5834 0.4469 0.3116 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.259 0.216 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.259 0.216 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.75" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.259 0.015 0.425" size="0.259 0.015 0.425" rgba="0.4959 0.3799 0.2649 1" mass="1"/>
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
    <body name="ent13" pos="0.2545 2.15 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2395 0.35" size="0.2795 0.015 0.35" rgba="0.4893 0.3461 0.2822 1"/>
      <geom name="ent13_left" type="box" pos="-0.2645 0 0.35" size="0.015 0.2545 0.35" rgba="0.4893 0.3461 0.2822 1"/>
      <geom name="ent13_right" type="box" pos="0.2645 0 0.35" size="0.015 0.2545 0.35" rgba="0.4893 0.3461 0.2822 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2495 0.2245 0.015" rgba="0.4893 0.3461 0.2822 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2495 0.2245 0.015" rgba="0.4893 0.3461 0.2822 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2795 0.2545 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2695 0.35" size="0.2795 0.015 0.35" rgba="0.4159 0.2942 0.2399 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2195 0.2245 0.015" rgba="0.3425 0.2423 0.1975 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.2593 0.8 0.946" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.039 0.0975 0.146" rgba="0.779 0.7779 0.7233 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.039 0.0975 0.146" rgba="0.779 0.7779 0.7233 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.4802 2.6903 0.434" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.0415 0.0275 0.014" rgba="0.98 0.6407 0.8051 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.0415 0.0275 0.014" rgba="0.98 0.6407 0.8051 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.6615 0.2905 0.93" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.125 0.125 0.01" rgba="0.6007 0.2366 0.5635 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.125 0.125 0.01" rgba="0.6007 0.2366 0.5635 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.0865 2.6537 1.253" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.053 0.053 0.053" rgba="0.9473 0.9763 0.98 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.053 0.053 0.053" rgba="0.9473 0.9763 0.98 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.3405 2.8097 0.548" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.041 0.041 0.128" rgba="0.2047 0.5377 0.8518 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.041 0.041 0.128" rgba="0.2047 0.5377 0.8518 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.684 1.9133 1.2845" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.161 0.027 0.2145" rgba="0.3486 0.6067 0.8504 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.161 0.027 0.2145" rgba="0.3486 0.6067 0.8504 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.607 2.9042 0.1595" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.12 0.12 0.0095" rgba="0.4701 0.3178 0.5353 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.12 0.12 0.0095" rgba="0.4701 0.3178 0.5353 1"/>
    </body>
    <body name="ent22" mocap="true" pos="1.1642 0.2905 0.987" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0335 0.0335 0.067" rgba="0.9651 0.8844 0.6842 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0335 0.0335 0.067" rgba="0.9651 0.8844 0.6842 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.0358 0.2905 0.9295" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.12 0.12 0.0095" rgba="0.5675 0.2594 0.6082 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.12 0.12 0.0095" rgba="0.5675 0.2594 0.6082 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.2593 0.4723 0.8195" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.048 0.034 0.0195" rgba="0.9772 0.8033 0.2007 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.048 0.034 0.0195" rgba="0.9772 0.8033 0.2007 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.5377 0.4723 0.822" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.055 0.0385 0.022" rgba="0.8957 0.8287 0.1678 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.055 0.0385 0.022" rgba="0.8957 0.8287 0.1678 1"/>
    </body>
    <body name="ent26" mocap="true" pos="2.2872 0.2905 0.968" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.096 0.0575 0.048" rgba="0.6569 0.7033 0.7883 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.096 0.0575 0.048" rgba="0.6569 0.7033 0.7883 1"/>
    </body>
    <body name="ent27" mocap="true" pos="1.5385 0.2905 1.0785" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.0635 0.0635 0.1585" rgba="0.2378 0.6259 0.2741 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.0635 0.0635 0.1585" rgba="0.2378 0.6259 0.2741 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.0865 3.2463 1.3245" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.04 0.04 0.1245" rgba="0.1354 0.4841 0.887 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.04 0.04 0.1245" rgba="0.1354 0.4841 0.887 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2.1 2.9042 0.364" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.0715 0.0715 0.214" rgba="0.4594 0.2517 0.1466 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.0715 0.0715 0.214" rgba="0.4594 0.2517 0.1466 1"/>
    </body>
    <body name="ent30" mocap="true" pos="1.9128 0.2905 0.971" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.051 0.051 0.051" rgba="0.8989 0.9136 0.9317 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.051 0.051 0.051" rgba="0.8989 0.9136 0.9317 1"/>
    </body>
    <body name="ent31" mocap="true" pos="3.3405 2.6903 0.515" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.037 0.037 0.095" rgba="0.4685 0.7703 0.3225 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.095" rgba="0.4685 0.7703 0.3225 1"/>
    </body>
    <body name="ent32" mocap="true" pos="2.607 3.2348 0.37" euler="0 0 3.1416">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.0735 0.0735 0.22" rgba="0.4622 0.167 0.0347 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.0735 0.0735 0.22" rgba="0.4622 0.167 0.0347 1"/>
    </body>
    <body name="ent33" mocap="true" pos="0.2595 2.6537 1.2545" euler="0 0 -1.5708">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.0545 0.0545 0.0545" rgba="0.9567 0.98 0.98 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.0545 0.0545 0.0545" rgba="0.9567 0.98 0.98 1"/>
    </body>
    <body name="ent34" mocap="true" pos="1.593 3.2348 0.39" euler="0 0 3.1416">
      <geom name="ent34_box" type="box" pos="0 0 -50" size="0.08 0.08 0.24" rgba="0.4543 0.1598 0.0529 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 0" size="0.08 0.08 0.24" rgba="0.4543 0.1598 0.0529 1"/>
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
    <text name="lacma.room_type" data="bathroom"/>
    <text name="lacma.seed" data="27"/>
    <text name="lacma.size" data="3.75 3.5"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent06" data="Shelf"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=3"/>
    <text name="lacma.ent16" data="SoapBar on=ent00 spot=4"/>
    <text name="lacma.ent17" data="Cloth on=ent03 spot=3"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent06 spot=5"/>
    <text name="lacma.ent19" data="SprayBottle on=ent00 spot=3"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=0"/>
    <text name="lacma.ent21" data="Cloth on=ent02 spot=1"/>
    <text name="lacma.ent22" data="Candle on=ent03 spot=4"/>
    <text name="lacma.ent23" data="Cloth on=ent03 spot=5"/>
    <text name="lacma.ent24" data="DishSponge on=ent01 spot=5"/>
    <text name="lacma.ent25" data="DishSponge on=ent01 spot=2"/>
    <text name="lacma.ent26" data="TissueBox on=ent03 spot=1"/>
    <text name="lacma.ent27" data="ScrubBrush on=ent03 spot=2"/>
    <text name="lacma.ent28" data="SprayBottle on=ent06 spot=4"/>
    <text name="lacma.ent29" data="Plunger on=ent02 spot=0"/>
    <text name="lacma.ent30" data="ToiletPaper on=ent03 spot=0"/>
    <text name="lacma.ent31" data="SoapBottle on=ent00 spot=2"/>
    <text name="lacma.ent32" data="Plunger on=ent02 spot=4"/>
    <text name="lacma.ent33" data="ToiletPaper on=ent06 spot=2"/>
    <text name="lacma.ent34" data="Plunger on=ent02 spot=5"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.75 1.75 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
