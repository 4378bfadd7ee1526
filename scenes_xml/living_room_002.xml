<mujoco model="living_room_002">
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
    <light name="sun" directional="true" pos="3.75 3.25 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.75 3.25 0" size="0 0 0.05" rgba="0.56 0.3925 0.3042 1"/>
    <geom name="wall_s" type="box" pos="3.75 -0.05 1.3" size="3.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8457 0.8547 0.8222 1"/>
    <geom name="wall_n" type="box" pos="3.75 6.55 1.3" size="3.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8457 0.8547 0.8222 1"/>
    <geom name="wall_w" type="box" pos="-0.05 3.25 1.3" size="0.05 3.25 1.3" contype="0" conaffinity="1" rgba="0.8457 0.8547 0.8222 1"/>
    <geom name="wall_e" type="box" pos="7.55 3.25 1.3" size="0.05 3.25 1.3" contype="0" conaffinity="1" rgba="0.8457 0.8547 0.8222 1"/>
    <geom name="ceiling" type="box" pos="3.75 3.25 2.65" size="3.85 3.35 0.05" group="1" rgba="0.8879 0.8974 0.8634 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="7.0235 3.2 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="1.0585 0.3765 0.225" rgba="0.2399 0.3902 0.5731 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.3765 0.4" size="1.0585 0.1 0.4" rgba="0.192 0.3122 0.4585 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="1.0585 0.4765 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="3.25 0.194 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.604 0.194 0.255" rgba="0.2572 0.2915 0.2371 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.604 0.194 0.02" rgba="0.2058 0.2332 0.1897 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.604 0.194 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3.95 4.05 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.511 0.3065 0.025" rgba="0.4805 0.3358 0.2206 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.3066 0.1839 0.2" rgba="0.3844 0.2686 0.1765 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.511 0.3065 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.2245 1.2 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2245 0.2245 0.025" rgba="0.5216 0.3992 0.3777 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1347 0.1347 0.275" rgba="0.4173 0.3194 0.3022 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2245 0.2245 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="5.4 6.3375 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.4175 0.1625 0.58" rgba="0.6295 0.5863 0.4902 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.4175 0.1625 0.02" rgba="0.5036 0.4691 0.3921 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.4175 0.1625 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.1495 2.5 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1495 0.1495 0.26" rgba="0.3248 0.2727 0.3081 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1346 0.1346 0.015" rgba="0.2598 0.2182 0.2465 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1495 0.1495 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="7.2705 1.65 0" euler="0 0 1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.575" size="0.2295 0.2295 0.025" rgba="0.5268 0.4141 0.2576 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.275" size="0.1377 0.1377 0.275" rgba="0.4215 0.3313 0.2061 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.3" size="0.2295 0.2295 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="1.45 2.55 0" euler="0 0 1.5708">
      <geom name="ent07_v0" type="box" pos="0 0 0.19" size="0.287 0.287 0.19" rgba="0.5728 0.4626 0.5287 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.4" size="0.287 0.287 0.02" rgba="0.4583 0.37 0.423 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.21" size="0.287 0.287 0.21" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="6.75 0.2565 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.2415 0.425" size="0.308 0.015 0.425" rgba="0.5782 0.4772 0.4367 1"/>
      <geom name="ent10_left" type="box" pos="-0.293 0 0.425" size="0.015 0.2565 0.425" rgba="0.5782 0.4772 0.4367 1"/>
      <geom name="ent10_right" type="box" pos="0.293 0 0.425" size="0.015 0.2565 0.425" rgba="0.5782 0.4772 0.4367 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.278 0.2265 0.015" rgba="0.5782 0.4772 0.4367 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.278 0.2265 0.015" rgba="0.5782 0.4772 0.4367 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.308 0.2565 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.308 0.2565 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.45" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.308 0.015 0.425" size="0.308 0.015 0.425" rgba="0.4914 0.4057 0.3712 1" mass="1"/>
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
    <body name="ent13" pos="1.05 6.2325 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.2525 0.35" size="0.294 0.015 0.35" rgba="0.6233 0.4087 0.2901 1"/>
      <geom name="ent13_left" type="box" pos="-0.279 0 0.35" size="0.015 0.2675 0.35" rgba="0.6233 0.4087 0.2901 1"/>
      <geom name="ent13_right" type="box" pos="0.279 0 0.35" size="0.015 0.2675 0.35" rgba="0.6233 0.4087 0.2901 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.264 0.2375 0.015" rgba="0.6233 0.4087 0.2901 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.264 0.2375 0.015" rgba="0.6233 0.4087 0.2901 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.294 0.2675 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2825 0.35" size="0.294 0.015 0.35" rgba="0.5298 0.3474 0.2466 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.234 0.2375 0.015" rgba="0.4363 0.2861 0.2031 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.259 0.259 0.865" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.189 0.189 0.865" rgba="0.9195 0.7996 0.6866 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.189 0.189 0.865" rgba="0.9195 0.7996 0.6866 1"/>
    </body>
    <body name="ent16" mocap="true" pos="7.1118 3.9057 0.5705" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.169 0.145 0.1205" rgba="0.8287 0.6107 0.3595 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.169 0.145 0.1205" rgba="0.8287 0.6107 0.3595 1"/>
    </body>
    <body name="ent17" mocap="true" pos="4.1032 4.3907 0.462" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0235 0.0855 0.012" rgba="0.0469 0.0489 0.1983 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0235 0.0855 0.012" rgba="0.0469 0.0489 0.1983 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.7968 3.7093 0.46" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0355 0.0205 0.01" rgba="0.8187 0.6744 0.271 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0355 0.0205 0.01" rgba="0.8187 0.6744 0.271 1"/>
    </body>
    <body name="ent19" mocap="true" pos="1.167 6.0742 0.095" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.044 0.0285 0.005" rgba="0.2728 0.4266 0.7564 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.044 0.0285 0.005" rgba="0.2728 0.4266 0.7564 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.2245 1.0877 0.7415" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0705 0.0705 0.1415" rgba="0.257 0.5852 0.5854 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0705 0.0705 0.1415" rgba="0.257 0.5852 0.5854 1"/>
    </body>
    <body name="ent21" mocap="true" pos="7.1118 3.2 0.512" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.233 0.181 0.062" rgba="0.9493 0.7324 0.5968 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.233 0.181 0.062" rgba="0.9493 0.7324 0.5968 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.3742 1.0877 0.6045" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.079 0.0045 0.0045" rgba="0.98 0.7445 0.0216 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.079 0.0045 0.0045" rgba="0.98 0.7445 0.0216 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.552 0.194 0.5605" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.0375 0.0215 0.0105" rgba="0.8483 0.7237 0.3735 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.0375 0.0215 0.0105" rgba="0.8483 0.7237 0.3735 1"/>
    </body>
    <body name="ent24" mocap="true" pos="5.4 6.4187 1.2055" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.045 0.0295 0.0055" rgba="0.2535 0.4605 0.8118 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.045 0.0295 0.0055" rgba="0.2535 0.4605 0.8118 1"/>
    </body>
    <body name="ent25" mocap="true" pos="6.5647 0.3698 0.0885" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.053 0.053 0.0585" rgba="0.9499 0.8398 0.7969 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.053 0.053 0.0585" rgba="0.9499 0.8398 0.7969 1"/>
    </body>
    <body name="ent26" mocap="true" pos="7.1118 2.4943 0.4625" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.0255 0.091 0.0125" rgba="0.125 0.087 0.0654 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.0255 0.091 0.0125" rgba="0.125 0.087 0.0654 1"/>
    </body>
    <body name="ent27" mocap="true" pos="4.1032 3.7093 0.459" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.135 0.09 0.009" rgba="0.9286 0.9176 0.773 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.135 0.09 0.009" rgba="0.9286 0.9176 0.773 1"/>
    </body>
    <body name="ent28" mocap="true" pos="5.1217 6.2563 1.208" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.042 0.079 0.008" rgba="0.1641 0.1787 0.1918 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.042 0.079 0.008" rgba="0.1641 0.1787 0.1918 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0 0 -50" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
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
    <text name="lacma.room_type" data="living_room"/>
    <text name="lacma.seed" data="2"/>
    <text name="lacma.size" data="7.5 6.5"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="SideTable"/>
    <text name="lacma.ent07" data="Ottoman"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent00 spot=5"/>
    <text name="lacma.ent17" data="RemoteControl on=ent02 spot=5"/>
    <text name="lacma.ent18" data="KeyChain on=ent02 spot=1"/>
    <text name="lacma.ent19" data="CreditCard on=ent13 spot=0"/>
    <text name="lacma.ent20" data="Vase on=ent03 spot=3"/>
    <text name="lacma.ent21" data="Pillow on=ent00 spot=3"/>
    <text name="lacma.ent22" data="Pencil on=ent03 spot=1"/>
    <text name="lacma.ent23" data="KeyChain on=ent01 spot=3"/>
    <text name="lacma.ent24" data="CreditCard on=ent04 spot=3"/>
    <text name="lacma.ent25" data="Mug on=ent10 spot=1"/>
    <text name="lacma.ent26" data="RemoteControl on=ent00 spot=4"/>
    <text name="lacma.ent27" data="Newspaper on=ent02 spot=4"/>
    <text name="lacma.ent28" data="CellPhone on=ent04 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.5 4.5 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
