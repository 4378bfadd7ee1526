<mujoco model="bedroom_032">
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
    <light name="sun" directional="true" pos="2.25 2.75 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.25 2.75 0" size="0 0 0.05" rgba="0.5718 0.5399 0.3043 1"/>
    <geom name="wall_s" type="box" pos="2.25 -0.05 1.3" size="2.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.8175 0.897 0.7557 1"/>
    <geom name="wall_n" type="box" pos="2.25 5.55 1.3" size="2.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.8175 0.897 0.7557 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.75 1.3" size="0.05 2.75 1.3" contype="0" conaffinity="1" rgba="0.8175 0.897 0.7557 1"/>
    <geom name="wall_e" type="box" pos="4.55 2.75 1.3" size="0.05 2.75 1.3" contype="0" conaffinity="1" rgba="0.8175 0.897 0.7557 1"/>
    <geom name="ceiling" type="box" pos="2.25 2.75 2.65" size="2.35 2.85 0.05" group="1" rgba="0.8583 0.9419 0.7934 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="1.1435 2.5 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.915 1.0935 0.3" rgba="0.831 0.7887 0.9764 1"/>
      <geom name="ent00_v1" type="box" pos="0 -1.0935 0.5" size="0.915 0.05 0.5" rgba="0.6648 0.631 0.7812 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.915 1.1435 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="3.4 5.1635 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.6725 0.3365 0.025" rgba="0.481 0.3635 0.3397 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.4035 0.2019 0.35" rgba="0.3848 0.2908 0.2717 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.6725 0.3365 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.7 5.2525 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.5445 0.2475 0.43" rgba="0.3413 0.2231 0.1283 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.5445 0.2475 0.02" rgba="0.273 0.1785 0.1026 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.5445 0.2475 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2 0.2675 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2675 0.2675 0.025" rgba="0.5602 0.3826 0.254 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1605 0.1605 0.275" rgba="0.4481 0.3061 0.2032 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2675 0.2675 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.1865 1.1 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1865 0.1865 0.26" rgba="0.3685 0.3826 0.3114 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1678 0.1678 0.015" rgba="0.2948 0.3061 0.2491 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1865 0.1865 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0 0 -50" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 0 0.13" size="0.15 0.15 0.13" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.28" size="0.15 0.15 0.02" rgba="0.4 0.4 0.4 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.15" size="0.15 0.15 0.15" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="2.05 5.2365 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.2485 0.275" size="0.2635 0.015 0.275" rgba="0.3902 0.3046 0.3612 1"/>
      <geom name="ent10_left" type="box" pos="-0.2485 0 0.275" size="0.015 0.2635 0.275" rgba="0.3902 0.3046 0.3612 1"/>
      <geom name="ent10_right" type="box" pos="0.2485 0 0.275" size="0.015 0.2635 0.275" rgba="0.3902 0.3046 0.3612 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.535" size="0.2335 0.2335 0.015" rgba="0.3902 0.3046 0.3612 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2335 0.2335 0.015" rgba="0.3902 0.3046 0.3612 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.275" size="0.2635 0.2635 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2635 0.2635 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.81" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2635 0.015 0.275" size="0.2635 0.015 0.275" rgba="0.3317 0.2589 0.307 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="3.4 0.2825 0" euler="0 0 0">
      <geom name="ent11_back" type="box" pos="0 -0.2675 0.425" size="0.3395 0.015 0.425" rgba="0.674 0.4653 0.3542 1"/>
      <geom name="ent11_left" type="box" pos="-0.3245 0 0.425" size="0.015 0.2825 0.425" rgba="0.674 0.4653 0.3542 1"/>
      <geom name="ent11_right" type="box" pos="0.3245 0 0.425" size="0.015 0.2825 0.425" rgba="0.674 0.4653 0.3542 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.835" size="0.3095 0.2525 0.015" rgba="0.674 0.4653 0.3542 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.3095 0.2525 0.015" rgba="0.674 0.4653 0.3542 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.425" size="0.3395 0.2825 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.3395 0.2825 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="42.96" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.3395 0.015 0.425" size="0.3395 0.015 0.425" rgba="0.5729 0.3955 0.3011 1" mass="1"/>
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
    <body name="ent13" pos="4.286 3.4 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.199 0.35" size="0.2355 0.015 0.35" rgba="0.5114 0.4005 0.3715 1"/>
      <geom name="ent13_left" type="box" pos="-0.2205 0 0.35" size="0.015 0.214 0.35" rgba="0.5114 0.4005 0.3715 1"/>
      <geom name="ent13_right" type="box" pos="0.2205 0 0.35" size="0.015 0.214 0.35" rgba="0.5114 0.4005 0.3715 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2055 0.184 0.015" rgba="0.5114 0.4005 0.3715 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2055 0.184 0.015" rgba="0.5114 0.4005 0.3715 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2355 0.214 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.229 0.35" size="0.2355 0.015 0.35" rgba="0.4347 0.3404 0.3158 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.1755 0.184 0.015" rgba="0.3579 0.2803 0.26 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.337 5.1287 1.131" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.113 0.113 0.231" rgba="0.8593 0.8489 0.5908 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.113 0.113 0.231" rgba="0.8593 0.8489 0.5908 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.1935 2.9575 0.619" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1045 0.076 0.019" rgba="0.559 0.1853 0.2424 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1045 0.076 0.019" rgba="0.559 0.1853 0.2424 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.063 5.3763 0.907" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0375 0.0705 0.007" rgba="0.0377 0.0906 0.1718 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0375 0.0705 0.007" rgba="0.0377 0.0906 0.1718 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.8483 5.3317 0.8025" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.048 0.048 0.0525" rgba="0.8829 0.9773 0.8557 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.048 0.048 0.0525" rgba="0.8829 0.9773 0.8557 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.337 5.3763 0.948" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.058 0.0335 0.048" rgba="0.7559 0.3637 0.2529 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.058 0.0335 0.048" rgba="0.7559 0.3637 0.2529 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.8483 4.9953 0.7555" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.0895 0.0055 0.0055" rgba="0.9087 0.7766 0.058 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.0895 0.0055 0.0055" rgba="0.9087 0.7766 0.058 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.4 5.3317 0.755" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0575 0.0575 0.005" rgba="0.8935 0.8565 0.913 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0575 0.0575 0.005" rgba="0.8935 0.8565 0.913 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.7 5.1287 0.951" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0615 0.0355 0.051" rgba="0.7855 0.3087 0.2345 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0615 0.0355 0.051" rgba="0.7855 0.3087 0.2345 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.9517 4.9953 0.7845" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0885 0.0885 0.0345" rgba="0.3615 0.5409 0.8819 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0885 0.0885 0.0345" rgba="0.3615 0.5409 0.8819 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.1338 0.0892 0.605" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.082 0.005 0.005" rgba="0.9296 0.7938 0.1789 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.082 0.005 0.005" rgba="0.9296 0.7938 0.1789 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.4645 2.0425 0.7225" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.059 0.059 0.1225" rgba="0.7708 0.7123 0.6203 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.059 0.059 0.1225" rgba="0.7708 0.7123 0.6203 1"/>
    </body>
    <body name="ent26" mocap="true" pos="2.9517 5.3317 0.87" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.1675 0.144 0.12" rgba="0.6806 0.5774 0.3425 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.1675 0.144 0.12" rgba="0.6806 0.5774 0.3425 1"/>
    </body>
    <body name="ent27" mocap="true" pos="1.8662 0.0892 0.6055" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.093 0.0055 0.0055" rgba="0.9481 0.875 0.0633 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.093 0.0055 0.0055" rgba="0.9481 0.875 0.0633 1"/>
    </body>
    <body name="ent28" mocap="true" pos="1.8662 0.2675 0.6475" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.095 0.057 0.0475" rgba="0.5614 0.6965 0.7884 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.095 0.057 0.0475" rgba="0.5614 0.6965 0.7884 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2.1338 0.4458 0.6095" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0335 0.019 0.0095" rgba="0.8456 0.8111 0.3791 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0335 0.019 0.0095" rgba="0.8456 0.8111 0.3791 1"/>
    </body>
    <body name="ent30" mocap="true" pos="2.1338 0.2675 0.6545" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.109 0.0655 0.0545" rgba="0.5368 0.7136 0.7813 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.109 0.0655 0.0545" rgba="0.5368 0.7136 0.7813 1"/>
    </body>
    <body name="ent31" mocap="true" pos="1.9225 2.9575 0.6195" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.1075 0.0785 0.0195" rgba="0.6466 0.2615 0.1811 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.1075 0.0785 0.0195" rgba="0.6466 0.2615 0.1811 1"/>
    </body>
    <body name="ent32" mocap="true" pos="3.4 4.9953 0.756" euler="0 0 3.1416">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.0755 0.006 0.006" rgba="0.1144 0.2432 0.7379 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.0755 0.006 0.006" rgba="0.1144 0.2432 0.7379 1"/>
    </body>
    <body name="ent33" mocap="true" pos="1.063 5.1287 0.9075" euler="0 0 3.1416">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.0405 0.0755 0.0075" rgba="0.0474 0.1334 0.1608 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.0405 0.0755 0.0075" rgba="0.0474 0.1334 0.1608 1"/>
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
    <text name="lacma.seed" data="32"/>
    <text name="lacma.size" data="4.5 5.5"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent10" data="Safe"/>
    <text name="lacma.ent11" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent02 spot=2"/>
    <text name="lacma.ent16" data="Book on=ent00 spot=2"/>
    <text name="lacma.ent17" data="CellPhone on=ent02 spot=4"/>
    <text name="lacma.ent18" data="Mug on=ent01 spot=4"/>
    <text name="lacma.ent19" data="AlarmClock on=ent02 spot=5"/>
    <text name="lacma.ent20" data="Pencil on=ent01 spot=1"/>
    <text name="lacma.ent21" data="CD on=ent01 spot=3"/>
    <text name="lacma.ent22" data="AlarmClock on=ent02 spot=0"/>
    <text name="lacma.ent23" data="Bowl on=ent01 spot=2"/>
    <text name="lacma.ent24" data="Pencil on=ent03 spot=5"/>
    <text name="lacma.ent25" data="Statue on=ent00 spot=5"/>
    <text name="lacma.ent26" data="Box on=ent01 spot=5"/>
    <text name="lacma.ent27" data="Pencil on=ent03 spot=4"/>
    <text name="lacma.ent28" data="TissueBox on=ent03 spot=2"/>
    <text name="lacma.ent29" data="KeyChain on=ent03 spot=1"/>
    <text name="lacma.ent30" data="TissueBox on=ent03 spot=3"/>
    <text name="lacma.ent31" data="Book on=ent00 spot=0"/>
    <text name="lacma.ent32" data="Pen on=ent01 spot=0"/>
    <text name="lacma.ent33" data="CellPhone on=ent02 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="3.75 4.25 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
