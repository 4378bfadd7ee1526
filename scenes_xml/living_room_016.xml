<mujoco model="living_room_016">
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
    <light name="sun" directional="true" pos="2.75 3.125 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.75 3.125 0" size="0 0 0.05" rgba="0.5821 0.4789 0.2829 1"/>
    <geom name="wall_s" type="box" pos="2.75 -0.05 1.3" size="2.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8553 0.8312 0.7535 1"/>
    <geom name="wall_n" type="box" pos="2.75 6.3 1.3" size="2.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8553 0.8312 0.7535 1"/>
    <geom name="wall_w" type="box" pos="-0.05 3.125 1.3" size="0.05 3.125 1.3" contype="0" conaffinity="1" rgba="0.8553 0.8312 0.7535 1"/>
    <geom name="wall_e" type="box" pos="5.55 3.125 1.3" size="0.05 3.125 1.3" contype="0" conaffinity="1" rgba="0.8553 0.8312 0.7535 1"/>
    <geom name="ceiling" type="box" pos="2.75 3.125 2.65" size="2.85 3.225 0.05" group="1" rgba="0.8981 0.8728 0.7911 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="4.9975 2.15 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="1.1165 0.4025 0.225" rgba="0.2721 0.3259 0.6776 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.4025 0.4" size="1.1165 0.1 0.4" rgba="0.2177 0.2607 0.5421 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="1.1165 0.5025 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="4.55 0.207 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.644 0.207 0.255" rgba="0.2179 0.3253 0.2138 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.644 0.207 0.02" rgba="0.1743 0.2603 0.1711 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.644 0.207 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.35 3.2 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.55 0.33 0.025" rgba="0.4102 0.2546 0.15 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.33 0.198 0.2" rgba="0.3281 0.2036 0.12 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.55 0.33 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2.85 5.9935 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2565 0.2565 0.025" rgba="0.5729 0.5082 0.309 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1539 0.1539 0.275" rgba="0.4583 0.4065 0.2472 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2565 0.2565 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.2615 2.45 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.43" size="0.5755 0.2615 0.43" rgba="0.4493 0.3144 0.1228 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.88" size="0.5755 0.2615 0.02" rgba="0.3595 0.2515 0.0983 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.45" size="0.5755 0.2615 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="2.15 0.1715 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1715 0.1715 0.26" rgba="0.234 0.4286 0.2777 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1544 0.1544 0.015" rgba="0.1872 0.3428 0.2222 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1715 0.1715 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="2.6 1.45 0" euler="0 0 1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.19" size="0.3005 0.3005 0.19" rgba="0.5477 0.4005 0.5195 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.4" size="0.3005 0.3005 0.02" rgba="0.4382 0.3204 0.4156 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.21" size="0.3005 0.3005 0.21" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="4.5 5.9795 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.2555 0.425" size="0.3245 0.015 0.425" rgba="0.6553 0.5009 0.4023 1"/>
      <geom name="ent10_left" type="box" pos="-0.3095 0 0.425" size="0.015 0.2705 0.425" rgba="0.6553 0.5009 0.4023 1"/>
      <geom name="ent10_right" type="box" pos="0.3095 0 0.425" size="0.015 0.2705 0.425" rgba="0.6553 0.5009 0.4023 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2945 0.2405 0.015" rgba="0.6553 0.5009 0.4023 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2945 0.2405 0.015" rgba="0.6553 0.5009 0.4023 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.3245 0.2705 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3245 0.2705 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.72" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3245 0.015 0.425" size="0.3245 0.015 0.425" rgba="0.557 0.4257 0.342 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="0.2715 4 0" euler="0 0 -1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.2565 0.275" size="0.2715 0.015 0.275" rgba="0.298 0.2857 0.3543 1"/>
      <geom name="ent11_left" type="box" pos="-0.2565 0 0.275" size="0.015 0.2715 0.275" rgba="0.298 0.2857 0.3543 1"/>
      <geom name="ent11_right" type="box" pos="0.2565 0 0.275" size="0.015 0.2715 0.275" rgba="0.298 0.2857 0.3543 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.535" size="0.2415 0.2415 0.015" rgba="0.298 0.2857 0.3543 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2415 0.2415 0.015" rgba="0.298 0.2857 0.3543 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.275" size="0.2715 0.2715 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2715 0.2715 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.92" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2715 0.015 0.275" size="0.2715 0.015 0.275" rgba="0.2533 0.2429 0.3012 1" mass="1"/>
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
    <body name="ent13" pos="5.228 4.95 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.257 0.35" size="0.299 0.015 0.35" rgba="0.5473 0.3811 0.2355 1"/>
      <geom name="ent13_left" type="box" pos="-0.284 0 0.35" size="0.015 0.272 0.35" rgba="0.5473 0.3811 0.2355 1"/>
      <geom name="ent13_right" type="box" pos="0.284 0 0.35" size="0.015 0.272 0.35" rgba="0.5473 0.3811 0.2355 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.269 0.242 0.015" rgba="0.5473 0.3811 0.2355 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.269 0.242 0.015" rgba="0.5473 0.3811 0.2355 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.299 0.272 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.287 0.35" size="0.299 0.015 0.35" rgba="0.4652 0.3239 0.2002 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.239 0.242 0.015" rgba="0.3831 0.2667 0.1649 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.261 5.989 0.874" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.191 0.191 0.874" rgba="0.8702 0.8517 0.6443 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.191 0.191 0.874" rgba="0.8702 0.8517 0.6443 1"/>
    </body>
    <body name="ent16" mocap="true" pos="4.6962 2.8943 0.586" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.19 0.163 0.136" rgba="0.6716 0.563 0.3741 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.19 0.163 0.136" rgba="0.6716 0.563 0.3741 1"/>
    </body>
    <body name="ent17" mocap="true" pos="3.021 6.1218 0.6115" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0225 0.0815 0.0115" rgba="0.1074 0.0661 0.1581 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0225 0.0815 0.0115" rgba="0.1074 0.0661 0.1581 1"/>
    </body>
    <body name="ent18" mocap="true" pos="5.0667 4.8305 0.0995" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0325 0.0185 0.0095" rgba="0.7817 0.7497 0.3032 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0325 0.0185 0.0095" rgba="0.7817 0.7497 0.3032 1"/>
    </body>
    <body name="ent19" mocap="true" pos="4.4427 0.207 0.555" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0435 0.028 0.005" rgba="0.262 0.5166 0.7582 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0435 0.028 0.005" rgba="0.262 0.5166 0.7582 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.1307 2.0663 1.052" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.076 0.076 0.152" rgba="0.3285 0.6585 0.6634 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.076 0.076 0.152" rgba="0.3285 0.6585 0.6634 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.85 6.1218 0.605" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.0835 0.005 0.005" rgba="0.8773 0.7986 0.0445 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.0835 0.005 0.005" rgba="0.8773 0.7986 0.0445 1"/>
    </body>
    <body name="ent22" mocap="true" pos="5.0988 2.8943 0.459" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.1375 0.0915 0.009" rgba="0.8509 0.8031 0.8676 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.1375 0.0915 0.009" rgba="0.8509 0.8031 0.8676 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.7167 3.365 0.482" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0825 0.0825 0.032" rgba="0.2827 0.5688 0.7894 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0825 0.0825 0.032" rgba="0.2827 0.5688 0.7894 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.3923 2.45 0.936" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.093 0.093 0.036" rgba="0.3076 0.5052 0.7861 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.093 0.093 0.036" rgba="0.3076 0.5052 0.7861 1"/>
    </body>
    <body name="ent25" mocap="true" pos="5.0867 0.207 0.555" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0445 0.029 0.005" rgba="0.1986 0.5425 0.7363 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0445 0.029 0.005" rgba="0.1986 0.5425 0.7363 1"/>
    </body>
    <body name="ent26" mocap="true" pos="2.85 5.8652 0.6105" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.0375 0.0215 0.0105" rgba="0.9017 0.6876 0.271 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.0375 0.0215 0.0105" rgba="0.9017 0.6876 0.271 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.679 5.8652 0.613" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.026 0.0945 0.013" rgba="0.1855 0.1734 0.1379 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.026 0.0945 0.013" rgba="0.1855 0.1734 0.1379 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.7167 3.035 0.465" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.169 0.1195 0.015" rgba="0.3407 0.4191 0.3155 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.169 0.1195 0.015" rgba="0.3407 0.4191 0.3155 1"/>
    </body>
    <body name="ent29" mocap="true" pos="4.6962 2.15 0.5735" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.173 0.148 0.1235" rgba="0.7114 0.5574 0.4481 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.173 0.148 0.1235" rgba="0.7114 0.5574 0.4481 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.1307 2.45 0.9535" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.107 0.064 0.0535" rgba="0.6211 0.7007 0.8783 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.107 0.064 0.0535" rgba="0.6211 0.7007 0.8783 1"/>
    </body>
    <body name="ent31" mocap="true" pos="1.9833 3.365 0.469" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.1045 0.076 0.019" rgba="0.6628 0.1451 0.312 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.1045 0.076 0.019" rgba="0.6628 0.1451 0.312 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.3923 2.0663 0.949" euler="0 0 -1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.0985 0.059 0.049" rgba="0.6578 0.6932 0.887 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.0985 0.059 0.049" rgba="0.6578 0.6932 0.887 1"/>
    </body>
    <body name="ent33" mocap="true" pos="2.35 3.035 0.4845" euler="0 0 0">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.0885 0.0885 0.0345" rgba="0.3256 0.4344 0.9176 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.0885 0.0885 0.0345" rgba="0.3256 0.4344 0.9176 1"/>
    </body>
    <body name="ent34" mocap="true" pos="1.9833 3.035 0.576" euler="0 0 0">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.1765 0.151 0.126" rgba="0.7626 0.5473 0.3998 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.1765 0.151 0.126" rgba="0.7626 0.5473 0.3998 1"/>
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
    <text name="lacma.room_type" data="living_room"/>
    <text name="lacma.seed" data="16"/>
    <text name="lacma.size" data="5.5 6.25"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Dresser"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="Ottoman"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent11" data="Safe"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent00 spot=2"/>
    <text name="lacma.ent17" data="RemoteControl on=ent03 spot=4"/>
    <text name="lacma.ent18" data="KeyChain on=ent13 spot=0"/>
    <text name="lacma.ent19" data="CreditCard on=ent01 spot=0"/>
    <text name="lacma.ent20" data="Vase on=ent04 spot=5"/>
    <text name="lacma.ent21" data="Pencil on=ent03 spot=3"/>
    <text name="lacma.ent22" data="Newspaper on=ent00 spot=5"/>
    <text name="lacma.ent23" data="Bowl on=ent02 spot=2"/>
    <text name="lacma.ent24" data="Bowl on=ent04 spot=0"/>
    <text name="lacma.ent25" data="CreditCard on=ent01 spot=5"/>
    <text name="lacma.ent26" data="KeyChain on=ent03 spot=0"/>
    <text name="lacma.ent27" data="RemoteControl on=ent03 spot=2"/>
    <text name="lacma.ent28" data="Laptop on=ent02 spot=5"/>
    <text name="lacma.ent29" data="Box on=ent00 spot=0"/>
    <text name="lacma.ent30" data="TissueBox on=ent04 spot=3"/>
    <text name="lacma.ent31" data="Book on=ent02 spot=1"/>
    <text name="lacma.ent32" data="TissueBox on=ent04 spot=2"/>
    <text name="lacma.ent33" data="Bowl on=ent02 spot=3"/>
    <text name="lacma.ent34" data="Box on=ent02 spot=4"/>
  </custom>
  <keyframe>
    <key name="start" qpos="4.25 3.5 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
