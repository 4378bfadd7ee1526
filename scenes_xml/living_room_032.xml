<mujoco model="living_room_032">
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
    <light name="sun" directional="true" pos="2.625 3 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.625 3 0" size="0 0 0.05" rgba="0.5815 0.3837 0.2588 1"/>
    <geom name="wall_s" type="box" pos="2.625 -0.05 1.3" size="2.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8967 0.8775 0.7875 1"/>
    <geom name="wall_n" type="box" pos="2.625 6.05 1.3" size="2.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8967 0.8775 0.7875 1"/>
    <geom name="wall_w" type="box" pos="-0.05 3 1.3" size="0.05 3 1.3" contype="0" conaffinity="1" rgba="0.8967 0.8775 0.7875 1"/>
    <geom name="wall_e" type="box" pos="5.3 3 1.3" size="0.05 3 1.3" contype="0" conaffinity="1" rgba="0.8967 0.8775 0.7875 1"/>
    <geom name="ceiling" type="box" pos="2.625 3 2.65" size="2.725 3.1 0.05" group="1" rgba="0.9415 0.9214 0.8269 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.65 0.4205 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="0.9345 0.3205 0.225" rgba="0.3044 0.3872 0.6762 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.3205 0.4" size="0.9345 0.1 0.4" rgba="0.2435 0.3098 0.541 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="0.9345 0.4205 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="2.4 5.765 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.731 0.235 0.255" rgba="0.2647 0.2201 0.2704 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.731 0.235 0.02" rgba="0.2118 0.1761 0.2163 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.731 0.235 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.65 4.15 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.509 0.3055 0.025" rgba="0.4538 0.2653 0.1729 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.3054 0.1833 0.2" rgba="0.363 0.2122 0.1383 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.509 0.3055 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.2855 3.2 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2855 0.2855 0.025" rgba="0.56 0.4262 0.2516 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1713 0.1713 0.275" rgba="0.448 0.341 0.2013 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2855 0.2855 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="4.8225 3.45 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0.1 0.225" size="0.4275 0.3275 0.225" rgba="0.6159 0.3144 0.3698 1"/>
      <geom name="ent04_v1" type="box" pos="0 -0.3275 0.4" size="0.4275 0.1 0.4" rgba="0.4927 0.2515 0.2959 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.4" size="0.4275 0.4275 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="3.6 5.8295 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1705 0.1705 0.26" rgba="0.224 0.3649 0.2649 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1535 0.1535 0.015" rgba="0.1792 0.2919 0.2119 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1705 0.1705 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.257 0.35 0" euler="0 0 -1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.575" size="0.257 0.257 0.025" rgba="0.6444 0.4039 0.2896 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.275" size="0.1542 0.1542 0.275" rgba="0.5155 0.3231 0.2317 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.3" size="0.257 0.257 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="3.25 2.05 0" euler="0 0 0">
      <geom name="ent07_v0" type="box" pos="0 0 0.19" size="0.332 0.332 0.19" rgba="0.5123 0.4744 0.4797 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.4" size="0.332 0.332 0.02" rgba="0.4099 0.3795 0.3837 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.21" size="0.332 0.332 0.21" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="4.9815 2.2 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.2535 0.425" size="0.3225 0.015 0.425" rgba="0.5872 0.5275 0.2865 1"/>
      <geom name="ent10_left" type="box" pos="-0.3075 0 0.425" size="0.015 0.2685 0.425" rgba="0.5872 0.5275 0.2865 1"/>
      <geom name="ent10_right" type="box" pos="0.3075 0 0.425" size="0.015 0.2685 0.425" rgba="0.5872 0.5275 0.2865 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2925 0.2385 0.015" rgba="0.5872 0.5275 0.2865 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2925 0.2385 0.015" rgba="0.5872 0.5275 0.2865 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.3225 0.2685 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3225 0.2685 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.68" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3225 0.015 0.425" size="0.3225 0.015 0.425" rgba="0.4991 0.4484 0.2435 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="0.245 1.3 0" euler="0 0 -1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.23 0.275" size="0.245 0.015 0.275" rgba="0.3082 0.2991 0.3864 1"/>
      <geom name="ent11_left" type="box" pos="-0.23 0 0.275" size="0.015 0.245 0.275" rgba="0.3082 0.2991 0.3864 1"/>
      <geom name="ent11_right" type="box" pos="0.23 0 0.275" size="0.015 0.245 0.275" rgba="0.3082 0.2991 0.3864 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.535" size="0.215 0.215 0.015" rgba="0.3082 0.2991 0.3864 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.215 0.215 0.015" rgba="0.3082 0.2991 0.3864 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.275" size="0.245 0.245 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.245 0.245 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.57" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.245 0.015 0.275" size="0.245 0.015 0.275" rgba="0.2619 0.2542 0.3285 1" mass="1"/>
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
    <body name="ent13" pos="0.2155 4.7 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2005 0.35" size="0.237 0.015 0.35" rgba="0.4936 0.4263 0.351 1"/>
      <geom name="ent13_left" type="box" pos="-0.222 0 0.35" size="0.015 0.2155 0.35" rgba="0.4936 0.4263 0.351 1"/>
      <geom name="ent13_right" type="box" pos="0.222 0 0.35" size="0.015 0.2155 0.35" rgba="0.4936 0.4263 0.351 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.207 0.1855 0.015" rgba="0.4936 0.4263 0.351 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.207 0.1855 0.015" rgba="0.4936 0.4263 0.351 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.237 0.2155 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2305 0.35" size="0.237 0.015 0.35" rgba="0.4196 0.3624 0.2984 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.177 0.1855 0.015" rgba="0.3455 0.2984 0.2457 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="5.021 5.771 0.7275" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.159 0.159 0.7275" rgba="0.782 0.8191 0.7103 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.159 0.159 0.7275" rgba="0.782 0.8191 0.7103 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.8028 4.15 0.573" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1725 0.1475 0.123" rgba="0.7104 0.5546 0.3482 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1725 0.1475 0.123" rgba="0.7104 0.5546 0.3482 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.7908 5.765 0.5625" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.025 0.09 0.0125" rgba="0.194 0.0738 0.1895 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.025 0.09 0.0125" rgba="0.194 0.0738 0.1895 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.4282 3.3903 0.6095" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.033 0.019 0.0095" rgba="0.7843 0.7606 0.302 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.033 0.019 0.0095" rgba="0.7843 0.7606 0.302 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.1428 3.3903 0.605" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.041 0.0265 0.005" rgba="0.1263 0.4925 0.81 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.041 0.0265 0.005" rgba="0.1263 0.4925 0.81 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.257 0.2215 0.75" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.075 0.075 0.15" rgba="0.3663 0.6761 0.5781 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.075 0.075 0.15" rgba="0.3663 0.6761 0.5781 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.4972 4.15 0.4875" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.096 0.096 0.0375" rgba="0.3013 0.5293 0.8017 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.096 0.096 0.0375" rgba="0.3013 0.5293 0.8017 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.0918 4.7885 0.095" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.041 0.0265 0.005" rgba="0.2642 0.5106 0.7575 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.041 0.0265 0.005" rgba="0.2642 0.5106 0.7575 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.4972 3.8107 0.4645" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.165 0.1165 0.0145" rgba="0.3982 0.288 0.3031 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.165 0.1165 0.0145" rgba="0.3982 0.288 0.3031 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.4282 3.0097 0.6045" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.077 0.0045 0.0045" rgba="0.9449 0.8101 0.1034 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.077 0.0045 0.0045" rgba="0.9449 0.8101 0.1034 1"/>
    </body>
    <body name="ent25" mocap="true" pos="4.8623 2.005 0.0615" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0815 0.0815 0.0315" rgba="0.2689 0.5059 0.8062 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0815 0.0815 0.0315" rgba="0.2689 0.5059 0.8062 1"/>
    </body>
    <body name="ent26" mocap="true" pos="4.8623 2.395 0.066" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.093 0.093 0.036" rgba="0.2462 0.4243 0.8563 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.093 0.093 0.036" rgba="0.2462 0.4243 0.8563 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.2155 4.7885 0.097" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.023 0.023 0.007" rgba="0.6446 0.5733 0.2201 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.023 0.023 0.007" rgba="0.6446 0.5733 0.2201 1"/>
    </body>
    <body name="ent28" mocap="true" pos="4.8862 3.45 0.5055" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.209 0.1625 0.0555" rgba="0.8477 0.7987 0.6589 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.209 0.1625 0.0555" rgba="0.8477 0.7987 0.6589 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.4283 0.2215 0.6095" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.033 0.0185 0.0095" rgba="0.8682 0.8188 0.3158 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.033 0.0185 0.0095" rgba="0.8682 0.8188 0.3158 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.1428 3.0097 0.6065" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0815 0.0065 0.0065" rgba="0.0895 0.1966 0.6806 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0815 0.0065 0.0065" rgba="0.0895 0.1966 0.6806 1"/>
    </body>
    <body name="ent31" mocap="true" pos="4.5588 3.165 0.4635" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.027 0.0975 0.0135" rgba="0.1058 0.1342 0.0832 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.027 0.0975 0.0135" rgba="0.1058 0.1342 0.0832 1"/>
    </body>
    <body name="ent32" mocap="true" pos="2.8028 4.4893 0.5095" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.054 0.054 0.0595" rgba="0.9368 0.9679 0.8153 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.054 0.054 0.0595" rgba="0.9368 0.9679 0.8153 1"/>
    </body>
    <body name="ent33" mocap="true" pos="2.65 0.3603 0.5655" euler="0 0 0">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.1615 0.1385 0.1155" rgba="0.7671 0.6163 0.4458 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.1615 0.1385 0.1155" rgba="0.7671 0.6163 0.4458 1"/>
    </body>
    <body name="ent34" mocap="true" pos="0.3392 4.7885 0.095" euler="0 0 -1.5708">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.0405 0.0265 0.005" rgba="0.2744 0.4215 0.7678 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.0405 0.0265 0.005" rgba="0.2744 0.4215 0.7678 1"/>
    </body>
    <body name="ent35" mocap="true" pos="3.0092 5.765 0.557" euler="0 0 3.1416">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.0365 0.0685 0.007" rgba="0.1686 0.0651 0.1459 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.0365 0.0685 0.007" rgba="0.1686 0.0651 0.1459 1"/>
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
    <text name="lacma.room_type" data="living_room"/>
    <text name="lacma.seed" data="32"/>
    <text name="lacma.size" data="5.25 6"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="ArmChair"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="SideTable"/>
    <text name="lacma.ent07" data="Ottoman"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent11" data="Safe"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent02 spot=3"/>
    <text name="lacma.ent17" data="RemoteControl on=ent01 spot=5"/>
    <text name="lacma.ent18" data="KeyChain on=ent03 spot=1"/>
    <text name="lacma.ent19" data="CreditCard on=ent03 spot=4"/>
    <text name="lacma.ent20" data="Vase on=ent06 spot=3"/>
    <text name="lacma.ent21" data="Bowl on=ent02 spot=0"/>
    <text name="lacma.ent22" data="CreditCard on=ent13 spot=4"/>
    <text name="lacma.ent23" data="Laptop on=ent02 spot=1"/>
    <text name="lacma.ent24" data="Pencil on=ent03 spot=2"/>
    <text name="lacma.ent25" data="Bowl on=ent10 spot=1"/>
    <text name="lacma.ent26" data="Bowl on=ent10 spot=2"/>
    <text name="lacma.ent27" data="Watch on=ent13 spot=2"/>
    <text name="lacma.ent28" data="Pillow on=ent04 spot=3"/>
    <text name="lacma.ent29" data="KeyChain on=ent06 spot=1"/>
    <text name="lacma.ent30" data="Pen on=ent03 spot=5"/>
    <text name="lacma.ent31" data="RemoteControl on=ent04 spot=1"/>
    <text name="lacma.ent32" data="Mug on=ent02 spot=5"/>
    <text name="lacma.ent33" data="Box on=ent00 spot=3"/>
    <text name="lacma.ent34" data="CreditCard on=ent13 spot=0"/>
    <text name="lacma.ent35" data="CellPhone on=ent01 spot=4"/>
  </custom>
  <keyframe>
    <key name="start" qpos="4.75 2.75 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
