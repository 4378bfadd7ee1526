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
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3225 0.015 0.425" size="0.3225 0.015 0.425" rgba="0.4991 0.4484 0.2435 1"/>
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
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.245 0.015 0.275" size="0.245 0.015 0.275" rgba="0.2619 0.2542 0.3285 1"/>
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
    <body name="ent13" pos="0.2155 4.7 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2005 0.35" size="0.237 0.015 0.35" rgba="0.4936 0.4263 0.351 1"/>
      <geom name="ent13_left" type="box" pos="-0.222 0 0.35" size="0.015 0.2155 0.35" rgba="0.4936 0.4263 0.351 1"/>
      <geom name="ent13_right" type="box" pos="0.222 0 0.35" size="0.015 0.2155 0.35" rgba="0.4936 0.4263 0.351 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.207 0.1855 0.015" rgba="0.4936 0.4263 0.351 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.207 0.1855 0.015" rgba="0.4936 0.4263 0.351 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.237 0.2155 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2305 0.35" size="0.237 0.015 0.35" rgba="0.4196 0.3624 0.2984 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.177 0.1855 0.015" rgba="0.3455 0.2984 0.2457 1"/>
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
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.165 0.15" size="0.15 0.015 0.15" rgba="0.425 0.425 0.425 1"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.09 0.12 0.015" rgba="0.35 0.35 0.35 1"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="0.229 5.771 0.7275" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.159 0.159 0.7275" rgba="0.772 0.732 0.6691 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.159 0.159 0.7275" rgba="0.772 0.732 0.6691 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.8355 0.621 0.5845" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.188 0.1615 0.1345" rgba="0.728 0.5604 0.3546 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.188 0.1615 0.1345" rgba="0.728 0.5604 0.3546 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.8355 4.15 0.4615" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0235 0.084 0.0115" rgba="0.1208 0.194 0.0938 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0235 0.084 0.0115" rgba="0.1208 0.194 0.0938 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.12 3.2 0.6105" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.037 0.021 0.0105" rgba="0.8849 0.6843 0.3106 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.037 0.021 0.0105" rgba="0.8849 0.6843 0.3106 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.15 4.643 0.095" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0425 0.0275 0.005" rgba="0.1699 0.4263 0.7925 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0425 0.0275 0.005" rgba="0.1699 0.4263 0.7925 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.12 3.0345 0.742" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.071 0.071 0.142" rgba="0.3095 0.6663 0.6761 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.071 0.071 0.142" rgba="0.3095 0.6663 0.6761 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.8355 3.761 0.484" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0875 0.0875 0.034" rgba="0.3545 0.5013 0.8793 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0875 0.0875 0.034" rgba="0.3545 0.5013 0.8793 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.451 3.3655 0.6045" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.04 0.026 0.0045" rgba="0.179 0.5642 0.8106 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.04 0.026 0.0045" rgba="0.179 0.5642 0.8106 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.4645 3.761 0.464" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.161 0.1135 0.014" rgba="0.3272 0.3982 0.318 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.161 0.1135 0.014" rgba="0.3272 0.3982 0.318 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.12 3.3655 0.6045" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.077 0.0045 0.0045" rgba="0.8774 0.7949 0.1101 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.077 0.0045 0.0045" rgba="0.8774 0.7949 0.1101 1"/>
    </body>
    <body name="ent25" mocap="true" pos="4.863 2.2 0.065" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0905 0.0905 0.035" rgba="0.2225 0.4689 0.8559 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0905 0.0905 0.035" rgba="0.2225 0.4689 0.8559 1"/>
    </body>
    <body name="ent26" mocap="true" pos="2.8355 4.539 0.483" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.085 0.085 0.033" rgba="0.2418 0.4462 0.7743 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.085 0.085 0.033" rgba="0.2418 0.4462 0.7743 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.4645 4.15 0.4575" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.025 0.025 0.0075" rgba="0.6359 0.5446 0.1733 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.025 0.025 0.0075" rgba="0.6359 0.5446 0.1733 1"/>
    </body>
    <body name="ent28" mocap="true" pos="4.615 3.1425 0.5115" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.2305 0.1795 0.0615" rgba="0.9518 0.7477 0.5987 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.2305 0.1795 0.0615" rgba="0.9518 0.7477 0.5987 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.15 1.3 0.0405" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0375 0.0215 0.0105" rgba="0.7986 0.7682 0.3688 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0375 0.0215 0.0105" rgba="0.7986 0.7682 0.3688 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.451 3.2 0.606" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0765 0.006 0.006" rgba="0.1494 0.1895 0.6966 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0765 0.006 0.006" rgba="0.1494 0.1895 0.6966 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.12 0.487 0.612" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.0245 0.088 0.012" rgba="0.1853 0.1058 0.1542 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.0245 0.088 0.012" rgba="0.1853 0.1058 0.1542 1"/>
    </body>
    <body name="ent32" mocap="true" pos="2.4645 4.539 0.501" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.0465 0.0465 0.051" rgba="0.8992 0.9368 0.9179 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.0465 0.0465 0.051" rgba="0.8992 0.9368 0.9179 1"/>
    </body>
    <body name="ent33" mocap="true" pos="3.4645 0.22 0.5695" euler="0 0 0">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.1675 0.1435 0.1195" rgba="0.6883 0.6171 0.4163 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.1675 0.1435 0.1195" rgba="0.6883 0.6171 0.4163 1"/>
    </body>
    <body name="ent34" mocap="true" pos="0.12 0.35 0.6055" euler="0 0 -1.5708">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.045 0.029 0.0055" rgba="0.2029 0.5744 0.7215 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.045 0.029 0.0055" rgba="0.2029 0.5744 0.7215 1"/>
    </body>
    <body name="ent35" mocap="true" pos="2.4 5.65 0.557" euler="0 0 3.1416">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.0385 0.072 0.007" rgba="0.029 0.1686 0.0851 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.0385 0.072 0.007" rgba="0.029 0.1686 0.0851 1"/>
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
    <text name="lacma.ent16" data="Box on=ent00 spot=1"/>
    <text name="lacma.ent17" data="RemoteControl on=ent02 spot=3"/>
    <text name="lacma.ent18" data="KeyChain on=ent03 spot=3"/>
    <text name="lacma.ent19" data="CreditCard on=ent13 spot=5"/>
    <text name="lacma.ent20" data="Vase on=ent03 spot=5"/>
    <text name="lacma.ent21" data="Bowl on=ent02 spot=4"/>
    <text name="lacma.ent22" data="CreditCard on=ent03 spot=1"/>
    <text name="lacma.ent23" data="Laptop on=ent02 spot=1"/>
    <text name="lacma.ent24" data="Pencil on=ent03 spot=4"/>
    <text name="lacma.ent25" data="Bowl on=ent10 spot=0"/>
    <text name="lacma.ent26" data="Bowl on=ent02 spot=5"/>
    <text name="lacma.ent27" data="Watch on=ent02 spot=0"/>
    <text name="lacma.ent28" data="Pillow on=ent04 spot=1"/>
    <text name="lacma.ent29" data="KeyChain on=ent11 spot=3"/>
    <text name="lacma.ent30" data="Pen on=ent03 spot=0"/>
    <text name="lacma.ent31" data="RemoteControl on=ent06 spot=4"/>
    <text name="lacma.ent32" data="Mug on=ent02 spot=2"/>
    <text name="lacma.ent33" data="Box on=ent00 spot=5"/>
    <text name="lacma.ent34" data="CreditCard on=ent06 spot=3"/>
    <text name="lacma.ent35" data="CellPhone on=ent01 spot=0"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2 4.5 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
