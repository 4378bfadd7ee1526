<mujoco model="kitchen_045">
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
    <light name="sun" directional="true" pos="2.875 2.25 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.875 2.25 0" size="0 0 0.05" rgba="0.6414 0.6828 0.6095 1"/>
    <geom name="wall_s" type="box" pos="2.875 -0.05 1.3" size="2.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8564 0.8757 0.7506 1"/>
    <geom name="wall_n" type="box" pos="2.875 4.55 1.3" size="2.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8564 0.8757 0.7506 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.25 1.3" size="0.05 2.25 1.3" contype="0" conaffinity="1" rgba="0.8564 0.8757 0.7506 1"/>
    <geom name="wall_e" type="box" pos="5.8 2.25 1.3" size="0.05 2.25 1.3" contype="0" conaffinity="1" rgba="0.8564 0.8757 0.7506 1"/>
    <geom name="ceiling" type="box" pos="2.875 2.25 2.65" size="2.975 2.35 0.05" group="1" rgba="0.8992 0.9195 0.7882 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.1 0.323 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="1.3095 0.323 0.44" rgba="0.7107 0.7817 0.6759 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="1.3095 0.323 0.02" rgba="0.5686 0.6254 0.5408 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="1.3095 0.323 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.33 0.55 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.479 0.33 0.4" rgba="0.8461 0.895 0.9678 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.27 0.46" size="0.479 0.06 0.46" rgba="0.6769 0.716 0.7742 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.479 0.33 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3.2 4.1845 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.407 0.3155 0.45" rgba="0.1892 0.1314 0.1793 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.377 0.2855 0.01" rgba="0.1514 0.1051 0.1435 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.407 0.3155 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="5.431 2.5 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.0395 0.319 0.44" rgba="0.7605 0.7314 0.7914 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.0395 0.319 0.02" rgba="0.6084 0.5852 0.6331 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.0395 0.319 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.2 2 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.7665 0.493 0.025" rgba="0.5162 0.3277 0.14 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.4599 0.2958 0.355" rgba="0.413 0.2622 0.112 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.7665 0.493 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.174 2.95 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.174 0.174 0.26" rgba="0.2945 0.3832 0.2877 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1566 0.1566 0.015" rgba="0.2356 0.3066 0.2302 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.174 0.174 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="4.2 4.1465 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.3385 0.9" size="0.393 0.015 0.9" rgba="0.8365 0.9011 0.9085 1"/>
      <geom name="ent10_left" type="box" pos="-0.378 0 0.9" size="0.015 0.3535 0.9" rgba="0.8365 0.9011 0.9085 1"/>
      <geom name="ent10_right" type="box" pos="0.378 0 0.9" size="0.015 0.3535 0.9" rgba="0.8365 0.9011 0.9085 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.363 0.3235 0.015" rgba="0.8365 0.9011 0.9085 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.363 0.3235 0.015" rgba="0.8365 0.9011 0.9085 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.393 0.3535 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.393 0.3535 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="43.93" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.393 0.015 0.9" size="0.393 0.015 0.9" rgba="0.7111 0.766 0.7722 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="5.5735 3.277 0.92" euler="0 0 1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.1615 0.16" size="0.2425 0.015 0.16" rgba="0.1882 0.0791 0.1445 1"/>
      <geom name="ent11_left" type="box" pos="-0.2275 0 0.16" size="0.015 0.1765 0.16" rgba="0.1882 0.0791 0.1445 1"/>
      <geom name="ent11_right" type="box" pos="0.2275 0 0.16" size="0.015 0.1765 0.16" rgba="0.1882 0.0791 0.1445 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.2125 0.1465 0.015" rgba="0.1882 0.0791 0.1445 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2125 0.1465 0.015" rgba="0.1882 0.0791 0.1445 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.2425 0.1765 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2425 0.1765 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.54" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2425 0.015 0.16" size="0.2425 0.015 0.16" rgba="0.16 0.0673 0.1228 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="0.24 1.45 0" euler="0 0 -1.5708">
      <geom name="ent12_back" type="box" pos="0 -0.225 0.425" size="0.288 0.015 0.425" rgba="0.582 0.5651 0.4311 1"/>
      <geom name="ent12_left" type="box" pos="-0.273 0 0.425" size="0.015 0.24 0.425" rgba="0.582 0.5651 0.4311 1"/>
      <geom name="ent12_right" type="box" pos="0.273 0 0.425" size="0.015 0.24 0.425" rgba="0.582 0.5651 0.4311 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.258 0.21 0.015" rgba="0.582 0.5651 0.4311 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.258 0.21 0.015" rgba="0.582 0.5651 0.4311 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.288 0.24 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.288 0.24 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="42.15" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.288 0.015 0.425" size="0.288 0.015 0.425" rgba="0.4947 0.4803 0.3665 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="0.85 4.2335 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.2515 0.35" size="0.293 0.015 0.35" rgba="0.6081 0.3877 0.3153 1"/>
      <geom name="ent13_left" type="box" pos="-0.278 0 0.35" size="0.015 0.2665 0.35" rgba="0.6081 0.3877 0.3153 1"/>
      <geom name="ent13_right" type="box" pos="0.278 0 0.35" size="0.015 0.2665 0.35" rgba="0.6081 0.3877 0.3153 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.263 0.2365 0.015" rgba="0.6081 0.3877 0.3153 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.263 0.2365 0.015" rgba="0.6081 0.3877 0.3153 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.293 0.2665 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2815 0.35" size="0.293 0.015 0.35" rgba="0.5169 0.3295 0.268 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.233 0.2365 0.015" rgba="0.4257 0.2714 0.2207 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="5.536 3.9 0" euler="0 0 1.5708">
      <geom name="ent14_back" type="box" pos="0 -0.199 0.35" size="0.2355 0.015 0.35" rgba="0.5843 0.4375 0.3459 1"/>
      <geom name="ent14_left" type="box" pos="-0.2205 0 0.35" size="0.015 0.214 0.35" rgba="0.5843 0.4375 0.3459 1"/>
      <geom name="ent14_right" type="box" pos="0.2205 0 0.35" size="0.015 0.214 0.35" rgba="0.5843 0.4375 0.3459 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.2055 0.184 0.015" rgba="0.5843 0.4375 0.3459 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.2055 0.184 0.015" rgba="0.5843 0.4375 0.3459 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.2355 0.214 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.229 0.35" size="0.2355 0.015 0.35" rgba="0.4967 0.3719 0.294 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.1755 0.184 0.015" rgba="0.409 0.3063 0.2421 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="0.525 0.8693 0.939" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.037 0.0925 0.139" rgba="0.7546 0.7922 0.7737 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.037 0.0925 0.139" rgba="0.7546 0.7922 0.7737 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.7547 0.323 0.957" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.037 0.037 0.037" rgba="0.7768 0.0346 0.0251 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.037" rgba="0.7768 0.0346 0.0251 1"/>
    </body>
    <body name="ent17" mocap="true" pos="4.1912 0.323 0.952" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.0825 0.0825 0.032" rgba="0.2247 0.5471 0.8371 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.0825 0.0825 0.032" rgba="0.2247 0.5471 0.8371 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.4453 0.323 0.972" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.047 0.047 0.052" rgba="0.9155 0.8646 0.8944 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.047 0.047 0.052" rgba="0.9155 0.8646 0.8944 1"/>
    </body>
    <body name="ent19" mocap="true" pos="5.431 1.6338 0.9295" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.1415 0.019 0.0095" rgba="0.7395 0.6481 0.8258 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.1415 0.019 0.0095" rgba="0.7395 0.6481 0.8258 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.3183 0.323 0.952" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.046 0.032 0.032" rgba="0.5734 0.3993 0.2954 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.046 0.032 0.032" rgba="0.5734 0.3993 0.2954 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.711 2.2465 0.7755" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.1275 0.1275 0.0155" rgba="0.886 0.9477 0.9752 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.1275 0.1275 0.0155" rgba="0.886 0.9477 0.9752 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.2 2.2465 0.7885" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.024 0.024 0.0285" rgba="0.8868 0.8666 0.7855 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.024 0.024 0.0285" rgba="0.8868 0.8666 0.7855 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.8817 0.323 0.9485" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.1425 0.038 0.0285" rgba="0.3177 0.2672 0.2215 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.1425 0.038 0.0285" rgba="0.3177 0.2672 0.2215 1"/>
    </body>
    <body name="ent24" mocap="true" pos="5.431 2.3267 0.9275" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.1005 0.015 0.0075" rgba="0.8093 0.8461 0.7558 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.1005 0.015 0.0075" rgba="0.8093 0.8461 0.7558 1"/>
    </body>
    <body name="ent25" mocap="true" pos="3.2 1.7535 0.795" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.04 0.04 0.035" rgba="0.9046 0.2604 0.0267 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.04 0.04 0.035" rgba="0.9046 0.2604 0.0267 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.711 1.7535 0.81" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.025 0.025 0.05" rgba="0.081 0.1145 0.0591 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.025 0.025 0.05" rgba="0.081 0.1145 0.0591 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.0088 0.323 1.0345" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.104 0.083 0.1145" rgba="0.6783 0.6242 0.7232 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.104 0.083 0.1145" rgba="0.6783 0.6242 0.7232 1"/>
    </body>
    <body name="ent28" mocap="true" pos="5.431 2.6733 0.9505" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.1525 0.0405 0.0305" rgba="0.3138 0.2764 0.3417 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.1525 0.0405 0.0305" rgba="0.3138 0.2764 0.3417 1"/>
    </body>
    <body name="ent29" mocap="true" pos="5.431 1.9803 1.0155" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.037 0.037 0.0955" rgba="0.4111 0.7662 0.4179 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.0955" rgba="0.4111 0.7662 0.4179 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0 0 -50" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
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
    <text name="lacma.room_type" data="kitchen"/>
    <text name="lacma.seed" data="45"/>
    <text name="lacma.size" data="5.75 4.5"/>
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
    <text name="lacma.ent15" data="Faucet on=ent01 spot=1"/>
    <text name="lacma.ent16" data="Apple on=ent00 spot=3"/>
    <text name="lacma.ent17" data="Bowl on=ent00 spot=5"/>
    <text name="lacma.ent18" data="Mug on=ent00 spot=2"/>
    <text name="lacma.ent19" data="Knife on=ent03 spot=4"/>
    <text name="lacma.ent20" data="Potato on=ent00 spot=1"/>
    <text name="lacma.ent21" data="Plate on=ent04 spot=2"/>
    <text name="lacma.ent22" data="Egg on=ent04 spot=0"/>
    <text name="lacma.ent23" data="Ladle on=ent00 spot=0"/>
    <text name="lacma.ent24" data="ButterKnife on=ent03 spot=0"/>
    <text name="lacma.ent25" data="Tomato on=ent04 spot=3"/>
    <text name="lacma.ent26" data="PepperShaker on=ent04 spot=5"/>
    <text name="lacma.ent27" data="Kettle on=ent00 spot=4"/>
    <text name="lacma.ent28" data="Ladle on=ent03 spot=1"/>
    <text name="lacma.ent29" data="SoapBottle on=ent03 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.25 3.75 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
