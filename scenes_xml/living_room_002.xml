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
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.308 0.015 0.425" size="0.308 0.015 0.425" rgba="0.4914 0.4057 0.3712 1"/>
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
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.15 0.015 0.15" size="0.15 0.015 0.15" rgba="0.425 0.425 0.425 1"/>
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
    <body name="ent13" pos="1.05 6.2325 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.2525 0.35" size="0.294 0.015 0.35" rgba="0.6233 0.4087 0.2901 1"/>
      <geom name="ent13_left" type="box" pos="-0.279 0 0.35" size="0.015 0.2675 0.35" rgba="0.6233 0.4087 0.2901 1"/>
      <geom name="ent13_right" type="box" pos="0.279 0 0.35" size="0.015 0.2675 0.35" rgba="0.6233 0.4087 0.2901 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.264 0.2375 0.015" rgba="0.6233 0.4087 0.2901 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.264 0.2375 0.015" rgba="0.6233 0.4087 0.2901 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.294 0.2675 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2825 0.35" size="0.294 0.015 0.35" rgba="0.5298 0.3474 0.2466 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.234 0.2375 0.015" rgba="0.4363 0.2861 0.2031 1"/>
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
    <body name="ent15" mocap="true" pos="0.259 0.259 0.865" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.189 0.189 0.865" rgba="0.7793 0.8695 0.6496 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.189 0.189 0.865" rgba="0.7793 0.8695 0.6496 1"/>
    </body>
    <body name="ent16" mocap="true" pos="6.767 3.2 0.5805" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.183 0.157 0.1305" rgba="0.7919 0.6787 0.4107 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.183 0.157 0.1305" rgba="0.7919 0.6787 0.4107 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.766 0.12 0.562" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0235 0.0855 0.012" rgba="0.0797 0.0469 0.0689 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0235 0.0855 0.012" rgba="0.0797 0.0469 0.0689 1"/>
    </body>
    <body name="ent18" mocap="true" pos="5.6975 6.38 1.2105" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0375 0.0215 0.0105" rgba="0.7717 0.7187 0.2244 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0375 0.0215 0.0105" rgba="0.7717 0.7187 0.2244 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.12 1.2 0.605" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.041 0.0265 0.005" rgba="0.2252 0.5728 0.7266 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.041 0.0265 0.005" rgba="0.2252 0.5728 0.7266 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.12 1.0955 0.7325" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.066 0.066 0.1325" rgba="0.3213 0.557 0.5852 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.066 0.066 0.1325" rgba="0.3213 0.557 0.5852 1"/>
    </body>
    <body name="ent21" mocap="true" pos="7.28 3.2 0.509" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.221 0.172 0.059" rgba="0.9285 0.8493 0.5324 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.221 0.172 0.059" rgba="0.9285 0.8493 0.5324 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.329 1.3045 0.605" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0845 0.005 0.005" rgba="0.9035 0.8481 0.0445 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0845 0.005 0.005" rgba="0.9035 0.8481 0.0445 1"/>
    </body>
    <body name="ent23" mocap="true" pos="1.164 6.35 0.099" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.0315 0.018 0.009" rgba="0.902 0.7483 0.2737 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.0315 0.018 0.009" rgba="0.902 0.7483 0.2737 1"/>
    </body>
    <body name="ent24" mocap="true" pos="3.25 0.268 0.5555" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0465 0.03 0.0055" rgba="0.1316 0.5535 0.7605 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0465 0.03 0.0055" rgba="0.1316 0.5535 0.7605 1"/>
    </body>
    <body name="ent25" mocap="true" pos="7.161 1.5405 0.656" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0505 0.0505 0.056" rgba="0.9495 0.9499 0.7898 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0505 0.0505 0.056" rgba="0.9495 0.9499 0.7898 1"/>
    </body>
    <body name="ent26" mocap="true" pos="4.1365 4.05 0.4615" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.0235 0.084 0.0115" rgba="0.1915 0.125 0.107 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.0235 0.084 0.0115" rgba="0.1915 0.125 0.107 1"/>
    </body>
    <body name="ent27" mocap="true" pos="3.7635 3.659 0.459" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.136 0.0905 0.009" rgba="0.7707 0.9286 0.8876 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.136 0.0905 0.009" rgba="0.7707 0.9286 0.8876 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.766 0.268 0.557" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0375 0.0705 0.007" rgba="0.0747 0.1641 0.1987 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0375 0.0705 0.007" rgba="0.0747 0.1641 0.1987 1"/>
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
    <text name="lacma.ent16" data="Box on=ent00 spot=0"/>
    <text name="lacma.ent17" data="RemoteControl on=ent01 spot=4"/>
    <text name="lacma.ent18" data="KeyChain on=ent04 spot=4"/>
    <text name="lacma.ent19" data="CreditCard on=ent03 spot=3"/>
    <text name="lacma.ent20" data="Vase on=ent03 spot=5"/>
    <text name="lacma.ent21" data="Pillow on=ent00 spot=3"/>
    <text name="lacma.ent22" data="Pencil on=ent03 spot=1"/>
    <text name="lacma.ent23" data="KeyChain on=ent13 spot=4"/>
    <text name="lacma.ent24" data="CreditCard on=ent01 spot=0"/>
    <text name="lacma.ent25" data="Mug on=ent06 spot=1"/>
    <text name="lacma.ent26" data="RemoteControl on=ent02 spot=3"/>
    <text name="lacma.ent27" data="Newspaper on=ent02 spot=1"/>
    <text name="lacma.ent28" data="CellPhone on=ent01 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="5.25 5.5 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
