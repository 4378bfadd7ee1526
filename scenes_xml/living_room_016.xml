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
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3245 0.015 0.425" size="0.3245 0.015 0.425" rgba="0.557 0.4257 0.342 1"/>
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
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2715 0.015 0.275" size="0.2715 0.015 0.275" rgba="0.2533 0.2429 0.3012 1"/>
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
    <body name="ent13" pos="5.228 4.95 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.257 0.35" size="0.299 0.015 0.35" rgba="0.5473 0.3811 0.2355 1"/>
      <geom name="ent13_left" type="box" pos="-0.284 0 0.35" size="0.015 0.272 0.35" rgba="0.5473 0.3811 0.2355 1"/>
      <geom name="ent13_right" type="box" pos="0.284 0 0.35" size="0.015 0.272 0.35" rgba="0.5473 0.3811 0.2355 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.269 0.242 0.015" rgba="0.5473 0.3811 0.2355 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.269 0.242 0.015" rgba="0.5473 0.3811 0.2355 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.299 0.272 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.287 0.35" size="0.299 0.015 0.35" rgba="0.4652 0.3239 0.2002 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.239 0.242 0.015" rgba="0.3831 0.2667 0.1649 1"/>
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
    <body name="ent15" mocap="true" pos="0.261 0.261 0.874" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.191 0.191 0.874" rgba="0.7843 0.8202 0.7017 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.191 0.191 0.874" rgba="0.7843 0.8202 0.7017 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.35 3.41 0.574" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1735 0.149 0.124" rgba="0.8187 0.5216 0.363 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1735 0.149 0.124" rgba="0.8187 0.5216 0.363 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.9865 6.13 0.612" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.024 0.087 0.012" rgba="0.0466 0.1074 0.0861 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.024 0.087 0.012" rgba="0.0466 0.1074 0.0861 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.403 2.9055 0.91" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.036 0.0205 0.01" rgba="0.7717 0.6817 0.2997 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.036 0.0205 0.01" rgba="0.7717 0.6817 0.2997 1"/>
    </body>
    <body name="ent19" mocap="true" pos="5.35 4.831 0.095" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0425 0.0275 0.005" rgba="0.2202 0.562 0.8166 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0425 0.0275 0.005" rgba="0.2202 0.562 0.8166 1"/>
    </body>
    <body name="ent20" mocap="true" pos="4.55 0.294 0.6825" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0665 0.0665 0.1325" rgba="0.3469 0.6285 0.6585 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0665 0.0665 0.1325" rgba="0.3469 0.6285 0.6585 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.7135 6.13 0.6055" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.0915 0.0055 0.0055" rgba="0.938 0.7273 0.0986 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.0915 0.0055 0.0055" rgba="0.938 0.7273 0.0986 1"/>
    </body>
    <body name="ent22" mocap="true" pos="5.28 2.15 0.4595" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.1395 0.093 0.0095" rgba="0.811 0.8509 0.7731 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.1395 0.093 0.0095" rgba="0.811 0.8509 0.7731 1"/>
    </body>
    <body name="ent23" mocap="true" pos="4.6745 5.859 0.067" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0955 0.0955 0.037" rgba="0.2352 0.4827 0.9188 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0955 0.0955 0.037" rgba="0.2352 0.4827 0.9188 1"/>
    </body>
    <body name="ent24" mocap="true" pos="4.6745 6.1 0.0625" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.083 0.083 0.0325" rgba="0.2585 0.5076 0.8552 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.083 0.083 0.0325" rgba="0.2585 0.5076 0.8552 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.85 5.857 0.6045" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.039 0.0255 0.0045" rgba="0.2391 0.4986 0.8425 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.039 0.0255 0.0045" rgba="0.2391 0.4986 0.8425 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.15 4 0.039" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.032 0.0185 0.009" rgba="0.9193 0.8017 0.2376 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.032 0.0185 0.009" rgba="0.9193 0.8017 0.2376 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.85 6.13 0.605" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.082 0.005 0.005" rgba="0.9705 0.8384 0.1655 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.082 0.005 0.005" rgba="0.9705 0.8384 0.1655 1"/>
    </body>
    <body name="ent28" mocap="true" pos="4.715 1.1535 0.4635" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0265 0.096 0.0135" rgba="0.1163 0.0409 0.1307 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0265 0.096 0.0135" rgba="0.1163 0.0409 0.1307 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2.35 2.99 0.4665" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.1845 0.1305 0.0165" rgba="0.2855 0.3398 0.3414 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.1845 0.1305 0.0165" rgba="0.2855 0.3398 0.3414 1"/>
    </body>
    <body name="ent30" mocap="true" pos="2.78 3.41 0.5685" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.1655 0.142 0.1185" rgba="0.805 0.5967 0.4211 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.1655 0.142 0.1185" rgba="0.805 0.5967 0.4211 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.12 2.9055 0.947" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.094 0.0565 0.047" rgba="0.6283 0.7098 0.9128 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.094 0.0565 0.047" rgba="0.6283 0.7098 0.9128 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.403 2.45 0.9185" euler="0 0 -1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.1025 0.0745 0.0185" rgba="0.5861 0.1899 0.3078 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.1025 0.0745 0.0185" rgba="0.5861 0.1899 0.3078 1"/>
    </body>
    <body name="ent33" mocap="true" pos="0.12 1.9945 0.9465" euler="0 0 -1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.093 0.0555 0.0465" rgba="0.637 0.7379 0.8756 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.093 0.0555 0.0465" rgba="0.637 0.7379 0.8756 1"/>
    </body>
    <body name="ent34" mocap="true" pos="1.92 2.99 0.482" euler="0 0 0">
      <geom name="ent34_box" type="box" pos="0 0 -50" size="0.0825 0.0825 0.032" rgba="0.3059 0.5646 0.8626 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 0" size="0.0825 0.0825 0.032" rgba="0.3059 0.5646 0.8626 1"/>
    </body>
    <body name="ent35" mocap="true" pos="0.12 2.45 1.017" euler="0 0 -1.5708">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.1635 0.14 0.117" rgba="0.7498 0.6161 0.4201 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.1635 0.14 0.117" rgba="0.7498 0.6161 0.4201 1"/>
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
    <text name="lacma.ent16" data="Box on=ent02 spot=0"/>
    <text name="lacma.ent17" data="RemoteControl on=ent03 spot=4"/>
    <text name="lacma.ent18" data="KeyChain on=ent04 spot=1"/>
    <text name="lacma.ent19" data="CreditCard on=ent13 spot=4"/>
    <text name="lacma.ent20" data="Vase on=ent01 spot=0"/>
    <text name="lacma.ent21" data="Pencil on=ent03 spot=5"/>
    <text name="lacma.ent22" data="Newspaper on=ent00 spot=3"/>
    <text name="lacma.ent23" data="Bowl on=ent10 spot=1"/>
    <text name="lacma.ent24" data="Bowl on=ent10 spot=4"/>
    <text name="lacma.ent25" data="CreditCard on=ent03 spot=0"/>
    <text name="lacma.ent26" data="KeyChain on=ent11 spot=3"/>
    <text name="lacma.ent27" data="Pencil on=ent03 spot=3"/>
    <text name="lacma.ent28" data="RemoteControl on=ent00 spot=1"/>
    <text name="lacma.ent29" data="Laptop on=ent02 spot=3"/>
    <text name="lacma.ent30" data="Box on=ent02 spot=2"/>
    <text name="lacma.ent31" data="TissueBox on=ent04 spot=4"/>
    <text name="lacma.ent32" data="Book on=ent04 spot=0"/>
    <text name="lacma.ent33" data="TissueBox on=ent04 spot=5"/>
    <text name="lacma.ent34" data="Bowl on=ent02 spot=4"/>
    <text name="lacma.ent35" data="Box on=ent04 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="4.75 4.5 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
