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
    <light name="sun" directional="true" pos="1.75 1.375 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.75 1.375 0" size="0 0 0.05" rgba="0.7415 0.7614 0.815 1"/>
    <geom name="wall_s" type="box" pos="1.75 -0.05 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8385 0.885 0.8595 1"/>
    <geom name="wall_n" type="box" pos="1.75 2.8 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8385 0.885 0.8595 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.375 1.3" size="0.05 1.375 1.3" contype="0" conaffinity="1" rgba="0.8385 0.885 0.8595 1"/>
    <geom name="wall_e" type="box" pos="3.55 1.375 1.3" size="0.05 1.375 1.3" contype="0" conaffinity="1" rgba="0.8385 0.885 0.8595 1"/>
    <geom name="ceiling" type="box" pos="1.75 1.375 2.65" size="1.85 1.475 0.05" group="1" rgba="0.8804 0.9293 0.9024 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.194 1.6 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1179 0.206 0.21" rgba="0.969 0.98 0.9542 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.206 0.375" size="0.1965 0.1 0.375" rgba="0.7752 0.784 0.7633 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.1965 0.306 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="1.15 0.3495 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.5075 0.3495 0.4" rgba="0.7767 0.9249 0.9218 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2895 0.46" size="0.5075 0.06 0.46" rgba="0.6213 0.74 0.7375 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.5075 0.3495 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.35 2.3055 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.889 0.4445 0.075" rgba="0.9302 0.9483 0.9369 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.3945 0.275" size="0.889 0.05 0.275" rgba="0.7442 0.7587 0.7495 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.889 0.4445 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2.45 0.2875 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.6525 0.2875 0.44" rgba="0.8169 0.6923 0.6902 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.6525 0.2875 0.02" rgba="0.6535 0.5539 0.5521 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.6525 0.2875 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.311 0.9 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.189 0.189 0.26" rgba="0.3331 0.4209 0.3025 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1701 0.1701 0.015" rgba="0.2665 0.3368 0.242 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.189 0.189 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="3.4325 0.35 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 -0.0475 0.85" size="0.225 0.02 0.25" rgba="0.6679 0.622 0.7535 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.225 0.0675 0.02" rgba="0.5344 0.4976 0.6028 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.225 0.0675 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.1725 1.45 0" euler="0 0 -1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.443 0.1725 0.58" rgba="0.5967 0.5091 0.4156 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.443 0.1725 0.02" rgba="0.4773 0.4073 0.3325 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.443 0.1725 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.5 2.463 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.272 0.425" size="0.3445 0.015 0.425" rgba="0.6497 0.5397 0.4223 1"/>
      <geom name="ent10_left" type="box" pos="-0.3295 0 0.425" size="0.015 0.287 0.425" rgba="0.6497 0.5397 0.4223 1"/>
      <geom name="ent10_right" type="box" pos="0.3295 0 0.425" size="0.015 0.287 0.425" rgba="0.6497 0.5397 0.4223 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.3145 0.257 0.015" rgba="0.6497 0.5397 0.4223 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.3145 0.257 0.015" rgba="0.6497 0.5397 0.4223 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.3445 0.287 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3445 0.287 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3445 0.015 0.425" size="0.3445 0.015 0.425" rgba="0.5522 0.4588 0.359 1"/>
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
    <body name="ent13" pos="0.2675 0.6 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2525 0.35" size="0.294 0.015 0.35" rgba="0.573 0.4225 0.2952 1"/>
      <geom name="ent13_left" type="box" pos="-0.279 0 0.35" size="0.015 0.2675 0.35" rgba="0.573 0.4225 0.2952 1"/>
      <geom name="ent13_right" type="box" pos="0.279 0 0.35" size="0.015 0.2675 0.35" rgba="0.573 0.4225 0.2952 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.264 0.2375 0.015" rgba="0.573 0.4225 0.2952 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.264 0.2375 0.015" rgba="0.573 0.4225 0.2952 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.294 0.2675 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2825 0.35" size="0.294 0.015 0.35" rgba="0.487 0.3591 0.2509 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.234 0.2375 0.015" rgba="0.4011 0.2958 0.2066 1"/>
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
    <body name="ent15" mocap="true" pos="1.15 0.12 0.9585" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.042 0.1055 0.1585" rgba="0.7454 0.7942 0.7579 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.042 0.1055 0.1585" rgba="0.7454 0.7942 0.7579 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.35 1.6679 0.4345" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.044 0.0295 0.0145" rgba="0.9254 0.6792 0.764 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.044 0.0295 0.0145" rgba="0.9254 0.6792 0.764 1"/>
    </body>
    <body name="ent17" mocap="true" pos="3.119 1.981 0.16" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.1275 0.1275 0.01" rgba="0.5325 0.2258 0.665 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.1275 0.1275 0.01" rgba="0.5325 0.2258 0.665 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.9825 0.455 0.9725" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.0525 0.0525 0.0525" rgba="0.9425 0.8973 0.9631 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.0525 0.0525 0.0525" rgba="0.9425 0.8973 0.9631 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.038 1.6 0.542" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.039 0.039 0.122" rgba="0.2759 0.4826 0.8897 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.039 0.039 0.122" rgba="0.2759 0.4826 0.8897 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.45 0.175 1.272" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.1515 0.0255 0.202" rgba="0.3412 0.5367 0.7876 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.1515 0.0255 0.202" rgba="0.3412 0.5367 0.7876 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.45 0.12 1.0565" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.0545 0.0545 0.1365" rgba="0.2541 0.5531 0.2567 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.0545 0.0545 0.1365" rgba="0.2541 0.5531 0.2567 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.12 1.45 1.2095" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.119 0.119 0.0095" rgba="0.5552 0.3318 0.632 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.119 0.119 0.0095" rgba="0.5552 0.3318 0.632 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.45 0.35 1.2815" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.1585 0.0265 0.2115" rgba="0.3272 0.6545 0.8882 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.1585 0.0265 0.2115" rgba="0.3272 0.6545 0.8882 1"/>
    </body>
    <body name="ent24" mocap="true" pos="3.038 1.6679 0.4345" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0435 0.029 0.0145" rgba="0.902 0.6861 0.8623 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0435 0.029 0.0145" rgba="0.902 0.6861 0.8623 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.35 2.63 0.223" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0365 0.0365 0.073" rgba="0.9381 0.9218 0.8083 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0365 0.0365 0.073" rgba="0.9381 0.9218 0.8083 1"/>
    </body>
    <body name="ent26" mocap="true" pos="1.581 2.63 0.161" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.136 0.136 0.011" rgba="0.5444 0.326 0.5459 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.136 0.136 0.011" rgba="0.5444 0.326 0.5459 1"/>
    </body>
    <body name="ent27" mocap="true" pos="1.581 1.981 0.222" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.036 0.036 0.072" rgba="0.98 0.9484 0.6823 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.036 0.036 0.072" rgba="0.98 0.9484 0.6823 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.225 1.45 1.274" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.037 0.037 0.074" rgba="0.98 0.8962 0.6973 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.074" rgba="0.98 0.8962 0.6973 1"/>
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
    <text name="lacma.room_type" data="bathroom"/>
    <text name="lacma.seed" data="27"/>
    <text name="lacma.size" data="3.5 2.75"/>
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
    <text name="lacma.ent16" data="SoapBar on=ent00 spot=5"/>
    <text name="lacma.ent17" data="Cloth on=ent02 spot=1"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent03 spot=2"/>
    <text name="lacma.ent19" data="SprayBottle on=ent00 spot=0"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=4"/>
    <text name="lacma.ent21" data="ScrubBrush on=ent03 spot=3"/>
    <text name="lacma.ent22" data="Cloth on=ent06 spot=3"/>
    <text name="lacma.ent23" data="HandTowel on=ent05 spot=3"/>
    <text name="lacma.ent24" data="SoapBar on=ent00 spot=2"/>
    <text name="lacma.ent25" data="Candle on=ent02 spot=3"/>
    <text name="lacma.ent26" data="Cloth on=ent02 spot=5"/>
    <text name="lacma.ent27" data="Candle on=ent02 spot=2"/>
    <text name="lacma.ent28" data="Candle on=ent06 spot=0"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.25 1.25 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
