<mujoco model="bathroom_046">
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
    <light name="sun" directional="true" pos="1.875 1.5 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.875 1.5 0" size="0 0 0.05" rgba="0.8051 0.7892 0.7677 1"/>
    <geom name="wall_s" type="box" pos="1.875 -0.05 1.3" size="1.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8633 0.8362 0.7751 1"/>
    <geom name="wall_n" type="box" pos="1.875 3.05 1.3" size="1.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8633 0.8362 0.7751 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.5 1.3" size="0.05 1.5 1.3" contype="0" conaffinity="1" rgba="0.8633 0.8362 0.7751 1"/>
    <geom name="wall_e" type="box" pos="3.8 1.5 1.3" size="0.05 1.5 1.3" contype="0" conaffinity="1" rgba="0.8633 0.8362 0.7751 1"/>
    <geom name="ceiling" type="box" pos="1.875 1.5 2.65" size="1.975 1.6 0.05" group="1" rgba="0.9064 0.878 0.8139 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.1 2.6745 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1254 0.2255 0.21" rgba="0.9747 0.8763 0.9736 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.2255 0.375" size="0.209 0.1 0.375" rgba="0.7797 0.7011 0.7789 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.209 0.3255 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.332 2 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4825 0.332 0.4" rgba="0.8249 0.8092 0.8643 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.272 0.46" size="0.4825 0.06 0.46" rgba="0.6599 0.6474 0.6914 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4825 0.332 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3.3715 1.2 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.757 0.3785 0.075" rgba="0.8816 0.957 0.98 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.3285 0.275" size="0.757 0.05 0.275" rgba="0.7053 0.7656 0.784 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.757 0.3785 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="1.7 2.72 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.711 0.28 0.44" rgba="0.7883 0.7771 0.6672 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.711 0.28 0.02" rgba="0.6306 0.6217 0.5338 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.711 0.28 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.1795 1.15 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1795 0.1795 0.26" rgba="0.2986 0.3206 0.2671 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1615 0.1615 0.015" rgba="0.2389 0.2565 0.2137 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1795 0.1795 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="3.45 0.059 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 -0.039 0.85" size="0.197 0.02 0.25" rgba="0.7022 0.7325 0.7431 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.197 0.059 0.02" rgba="0.5618 0.586 0.5944 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.197 0.059 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.153 0.45 0" euler="0 0 -1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.394 0.153 0.58" rgba="0.6951 0.5895 0.3516 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.394 0.153 0.02" rgba="0.5561 0.4716 0.2813 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.394 0.153 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="2.6 0.2355 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.2205 0.425" size="0.283 0.015 0.425" rgba="0.6926 0.5356 0.3458 1"/>
      <geom name="ent10_left" type="box" pos="-0.268 0 0.425" size="0.015 0.2355 0.425" rgba="0.6926 0.5356 0.3458 1"/>
      <geom name="ent10_right" type="box" pos="0.268 0 0.425" size="0.015 0.2355 0.425" rgba="0.6926 0.5356 0.3458 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.253 0.2055 0.015" rgba="0.6926 0.5356 0.3458 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.253 0.2055 0.015" rgba="0.6926 0.5356 0.3458 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.283 0.2355 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.283 0.2355 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.08" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.283 0.015 0.425" size="0.283 0.015 0.425" rgba="0.5887 0.4552 0.2939 1" mass="1"/>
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
    <body name="ent13" pos="0.95 0.284 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.269 0.35" size="0.3125 0.015 0.35" rgba="0.6231 0.3665 0.225 1"/>
      <geom name="ent13_left" type="box" pos="-0.2975 0 0.35" size="0.015 0.284 0.35" rgba="0.6231 0.3665 0.225 1"/>
      <geom name="ent13_right" type="box" pos="0.2975 0 0.35" size="0.015 0.284 0.35" rgba="0.6231 0.3665 0.225 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2825 0.254 0.015" rgba="0.6231 0.3665 0.225 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2825 0.254 0.015" rgba="0.6231 0.3665 0.225 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.3125 0.284 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.299 0.35" size="0.3125 0.015 0.35" rgba="0.5296 0.3115 0.1913 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2525 0.254 0.015" rgba="0.4362 0.2565 0.1575 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.256 2.3217 0.947" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.039 0.098 0.147" rgba="0.7336 0.7941 0.8098 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.039 0.098 0.147" rgba="0.7336 0.7941 0.8098 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.174 2.58 0.934" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.0415 0.0275 0.014" rgba="0.8801 0.6973 0.8275 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.0415 0.0275 0.014" rgba="0.8801 0.6973 0.8275 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.226 2.86 0.9295" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.1155 0.1155 0.0095" rgba="0.5357 0.3313 0.526 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.1155 0.1155 0.0095" rgba="0.5357 0.3313 0.526 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.1627 2.4242 0.4745" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.0545 0.0545 0.0545" rgba="0.98 0.9329 0.9206 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.0545 0.0545 0.0545" rgba="0.98 0.9329 0.9206 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.0373 2.4242 0.5495" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.0415 0.0415 0.1295" rgba="0.1275 0.4308 0.8414 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.0415 0.0415 0.1295" rgba="0.1275 0.4308 0.8414 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.4828 0.059 1.282" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.159 0.0265 0.212" rgba="0.3024 0.5888 0.789 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.159 0.0265 0.212" rgba="0.3024 0.5888 0.789 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.0373 2.5745 0.514" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0365 0.0365 0.094" rgba="0.4162 0.6893 0.4113 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0365 0.0365 0.094" rgba="0.4162 0.6893 0.4113 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.1573 1.2 0.1605" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.13 0.13 0.0105" rgba="0.4771 0.2428 0.5723 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.13 0.13 0.0105" rgba="0.4771 0.2428 0.5723 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.4858 0.6953 0.1595" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.118 0.118 0.0095" rgba="0.4786 0.3718 0.5443 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.118 0.118 0.0095" rgba="0.4786 0.3718 0.5443 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.174 2.86 0.9745" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0545 0.0545 0.0545" rgba="0.9691 0.9319 0.9113 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0545 0.0545 0.0545" rgba="0.9691 0.9319 0.9113 1"/>
    </body>
    <body name="ent25" mocap="true" pos="1.7 2.58 1.0555" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0435 0.0435 0.1355" rgba="0.2327 0.4718 0.9595 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0435 0.0435 0.1355" rgba="0.2327 0.4718 0.9595 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.256 2 0.8195" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.049 0.0345 0.0195" rgba="0.9631 0.7922 0.1276 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.049 0.0345 0.0195" rgba="0.9631 0.7922 0.1276 1"/>
    </body>
    <body name="ent27" mocap="true" pos="3.1627 2.5745 0.476" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.056 0.056 0.056" rgba="0.9693 0.98 0.98 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.056 0.056 0.056" rgba="0.9693 0.98 0.98 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.2295 0.7127 1.2965" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0375 0.0375 0.0965" rgba="0.4762 0.6245 0.3387 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0375 0.0375 0.0965" rgba="0.4762 0.6245 0.3387 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.2295 0.45 1.2515" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.0515 0.0515 0.0515" rgba="0.9227 0.98 0.98 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.0515 0.0515 0.0515" rgba="0.9227 0.98 0.98 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.1573 1.7047 0.1595" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.117 0.117 0.0095" rgba="0.5878 0.3111 0.6325 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.117 0.117 0.0095" rgba="0.5878 0.3111 0.6325 1"/>
    </body>
    <body name="ent31" mocap="true" pos="3.4858 1.7047 0.16" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.1225 0.1225 0.01" rgba="0.5055 0.3254 0.6427 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.1225 0.1225 0.01" rgba="0.5055 0.3254 0.6427 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.256 1.6783 0.816" euler="0 0 -1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.0485 0.032 0.016" rgba="0.8963 0.7537 0.7725 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.0485 0.032 0.016" rgba="0.8963 0.7537 0.7725 1"/>
    </body>
    <body name="ent33" mocap="true" pos="0.0765 0.1873 1.294" euler="0 0 -1.5708">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.0365 0.0365 0.094" rgba="0.4395 0.7021 0.332 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.0365 0.0365 0.094" rgba="0.4395 0.7021 0.332 1"/>
    </body>
    <body name="ent34" mocap="true" pos="1.7 2.86 1.077" euler="0 0 3.1416">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.063 0.063 0.157" rgba="0.1908 0.5419 0.2552 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.063 0.063 0.157" rgba="0.1908 0.5419 0.2552 1"/>
    </body>
    <body name="ent35" mocap="true" pos="1.226 2.58 1.077" euler="0 0 3.1416">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.063 0.063 0.157" rgba="0.1891 0.5727 0.3323 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.063 0.063 0.157" rgba="0.1891 0.5727 0.3323 1"/>
    </body>
    <body name="ent36" mocap="true" pos="0.0765 0.45 1.254" euler="0 0 -1.5708">
      <geom name="ent36_box" type="box" pos="0 0 0" size="0.108 0.065 0.054" rgba="0.5208 0.8211 0.8039 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 -50" size="0.108 0.065 0.054" rgba="0.5208 0.8211 0.8039 1"/>
    </body>
    <body name="ent37" mocap="true" pos="3.1573 0.6953 0.3725" euler="0 0 1.5708">
      <geom name="ent37_box" type="box" pos="0 0 -50" size="0.074 0.074 0.2225" rgba="0.5707 0.2569 0.1 1"/>
      <geom name="ent37_ell" type="ellipsoid" pos="0 0 0" size="0.074 0.074 0.2225" rgba="0.5707 0.2569 0.1 1"/>
    </body>
    <body name="ent38" mocap="true" pos="3.4858 1.2 0.381" euler="0 0 1.5708">
      <geom name="ent38_box" type="box" pos="0 0 -50" size="0.077 0.077 0.231" rgba="0.4381 0.1254 0.1388 1"/>
      <geom name="ent38_ell" type="ellipsoid" pos="0 0 0" size="0.077 0.077 0.231" rgba="0.4381 0.1254 0.1388 1"/>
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
    <text name="lacma.seed" data="46"/>
    <text name="lacma.size" data="3.75 3"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent06" data="Shelf"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=4"/>
    <text name="lacma.ent16" data="SoapBar on=ent03 spot=1"/>
    <text name="lacma.ent17" data="Cloth on=ent03 spot=5"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent00 spot=0"/>
    <text name="lacma.ent19" data="SprayBottle on=ent00 spot=1"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=1"/>
    <text name="lacma.ent21" data="SoapBottle on=ent00 spot=3"/>
    <text name="lacma.ent22" data="Cloth on=ent02 spot=0"/>
    <text name="lacma.ent23" data="Cloth on=ent02 spot=4"/>
    <text name="lacma.ent24" data="ToiletPaper on=ent03 spot=4"/>
    <text name="lacma.ent25" data="SprayBottle on=ent03 spot=0"/>
    <text name="lacma.ent26" data="DishSponge on=ent01 spot=3"/>
    <text name="lacma.ent27" data="ToiletPaper on=ent00 spot=2"/>
    <text name="lacma.ent28" data="SoapBottle on=ent06 spot=1"/>
    <text name="lacma.ent29" data="ToiletPaper on=ent06 spot=0"/>
    <text name="lacma.ent30" data="Cloth on=ent02 spot=2"/>
    <text name="lacma.ent31" data="Cloth on=ent02 spot=5"/>
    <text name="lacma.ent32" data="SoapBar on=ent01 spot=5"/>
    <text name="lacma.ent33" data="SoapBottle on=ent06 spot=5"/>
    <text name="lacma.ent34" data="ScrubBrush on=ent03 spot=3"/>
    <text name="lacma.ent35" data="ScrubBrush on=ent03 spot=2"/>
    <text name="lacma.ent36" data="TissueBox on=ent06 spot=3"/>
    <text name="lacma.ent37" data="Plunger on=ent02 spot=1"/>
    <text name="lacma.ent38" data="Plunger on=ent02 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2 0.75 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
