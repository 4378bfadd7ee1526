<mujoco model="bathroom_020">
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
    <light name="sun" directional="true" pos="1.625 1.75 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.625 1.75 0" size="0 0 0.05" rgba="0.7691 0.7486 0.8525 1"/>
    <geom name="wall_s" type="box" pos="1.625 -0.05 1.3" size="1.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8277 0.8377 0.802 1"/>
    <geom name="wall_n" type="box" pos="1.625 3.55 1.3" size="1.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8277 0.8377 0.802 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.75 1.3" size="0.05 1.75 1.3" contype="0" conaffinity="1" rgba="0.8277 0.8377 0.802 1"/>
    <geom name="wall_e" type="box" pos="3.3 1.75 1.3" size="0.05 1.75 1.3" contype="0" conaffinity="1" rgba="0.8277 0.8377 0.802 1"/>
    <geom name="ceiling" type="box" pos="1.625 1.75 2.65" size="1.725 1.85 0.05" group="1" rgba="0.869 0.8796 0.8421 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.8545 0.5 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1527 0.2955 0.21" rgba="0.9379 0.9213 0.9293 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.2955 0.375" size="0.2545 0.1 0.375" rgba="0.7503 0.7371 0.7435 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.2545 0.3955 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="1.1 0.3195 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4635 0.3195 0.4" rgba="0.8179 0.8345 0.9596 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2595 0.46" size="0.4635 0.06 0.46" rgba="0.6543 0.6676 0.7677 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4635 0.3195 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.8355 1.9 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.829 0.4145 0.075" rgba="0.98 0.98 0.9133 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.3645 0.275" size="0.829 0.05 0.275" rgba="0.784 0.784 0.7306 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.829 0.4145 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.3015 2 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.7555 0.3015 0.44" rgba="0.838 0.7745 0.6932 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.7555 0.3015 0.02" rgba="0.6704 0.6196 0.5546 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.7555 0.3015 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.178 0.65 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.178 0.178 0.26" rgba="0.3206 0.3954 0.2358 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1602 0.1602 0.015" rgba="0.2565 0.3163 0.1887 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.178 0.178 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="2.05 0.059 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 -0.039 0.85" size="0.197 0.02 0.25" rgba="0.6872 0.7706 0.6602 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.197 0.059 0.02" rgba="0.5498 0.6165 0.5281 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.197 0.059 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="1.5 3.2545 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.2305 0.425" size="0.2945 0.015 0.425" rgba="0.6175 0.5286 0.289 1"/>
      <geom name="ent10_left" type="box" pos="-0.2795 0 0.425" size="0.015 0.2455 0.425" rgba="0.6175 0.5286 0.289 1"/>
      <geom name="ent10_right" type="box" pos="0.2795 0 0.425" size="0.015 0.2455 0.425" rgba="0.6175 0.5286 0.289 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2645 0.2155 0.015" rgba="0.6175 0.5286 0.289 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2645 0.2155 0.015" rgba="0.6175 0.5286 0.289 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.2945 0.2455 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2945 0.2455 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2945 0.015 0.425" size="0.2945 0.015 0.425" rgba="0.5249 0.4493 0.2457 1"/>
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
    <body name="ent13" pos="2.5 3.239 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.246 0.35" size="0.2875 0.015 0.35" rgba="0.5471 0.4294 0.3701 1"/>
      <geom name="ent13_left" type="box" pos="-0.2725 0 0.35" size="0.015 0.261 0.35" rgba="0.5471 0.4294 0.3701 1"/>
      <geom name="ent13_right" type="box" pos="0.2725 0 0.35" size="0.015 0.261 0.35" rgba="0.5471 0.4294 0.3701 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2575 0.231 0.015" rgba="0.5471 0.4294 0.3701 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2575 0.231 0.015" rgba="0.5471 0.4294 0.3701 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2875 0.261 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.276 0.35" size="0.2875 0.015 0.35" rgba="0.465 0.365 0.3146 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2275 0.231 0.015" rgba="0.383 0.3006 0.2591 1"/>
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
    <body name="ent15" mocap="true" pos="1.1 0.12 0.959" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0425 0.106 0.159" rgba="0.7748 0.6845 0.7558 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0425 0.106 0.159" rgba="0.7748 0.6845 0.7558 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.03 0.5327 0.436" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.0485 0.0325 0.016" rgba="0.9563 0.7492 0.7437 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.0485 0.0325 0.016" rgba="0.9563 0.7492 0.7437 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.12 2 0.931" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.1355 0.1355 0.011" rgba="0.6035 0.2337 0.6491 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.1355 0.1355 0.011" rgba="0.6035 0.2337 0.6491 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.03 0.5 0.4735" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.0535 0.0535 0.0535" rgba="0.98 0.9401 0.98 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.0535 0.0535 0.0535" rgba="0.98 0.9401 0.98 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.12 2.6355 1.0465" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.0405 0.0405 0.1265" rgba="0.1476 0.5745 0.9352 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.0405 0.0405 0.1265" rgba="0.1476 0.5745 0.9352 1"/>
    </body>
    <body name="ent20" mocap="true" pos="1.903 0.068 1.284" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.1605 0.027 0.214" rgba="0.2445 0.6641 0.7953 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.1605 0.027 0.214" rgba="0.2445 0.6641 0.7953 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.541 1.9 0.159" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.1155 0.1155 0.009" rgba="0.5665 0.2886 0.624 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.1155 0.1155 0.009" rgba="0.5665 0.2886 0.624 1"/>
    </body>
    <body name="ent22" mocap="true" pos="1.4435 0.12 0.819" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.048 0.0335 0.019" rgba="0.9316 0.8216 0.2075 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.048 0.0335 0.019" rgba="0.9316 0.8216 0.2075 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.483 1.3645 0.9705" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.101 0.0605 0.0505" rgba="0.6337 0.6812 0.8973 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.101 0.0605 0.0505" rgba="0.6337 0.6812 0.8973 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.541 1.191 0.1605" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.129 0.129 0.0105" rgba="0.471 0.2503 0.577 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.129 0.129 0.0105" rgba="0.471 0.2503 0.577 1"/>
    </body>
    <body name="ent25" mocap="true" pos="3.03 0.4673 0.4295" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.1205 0.1205 0.0095" rgba="0.5017 0.3595 0.5493 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.1205 0.1205 0.0095" rgba="0.5017 0.3595 0.5493 1"/>
    </body>
    <body name="ent26" mocap="true" pos="2.05 0.068 1.277" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.1555 0.026 0.207" rgba="0.3592 0.5654 0.8502 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.1555 0.026 0.207" rgba="0.3592 0.5654 0.8502 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.483 2.6355 1.053" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0425 0.0425 0.133" rgba="0.168 0.5682 0.8942 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0425 0.0425 0.133" rgba="0.168 0.5682 0.8942 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.679 0.5 0.666" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.082 0.082 0.246" rgba="0.5761 0.249 0.0836 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.082 0.082 0.246" rgba="0.5761 0.249 0.0836 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2.679 0.4673 0.5565" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.044 0.044 0.1365" rgba="0.2028 0.4525 0.8743 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.044 0.044 0.1365" rgba="0.2028 0.4525 0.8743 1"/>
    </body>
    <body name="ent30" mocap="true" pos="2.679 0.5327 0.548" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.041 0.041 0.128" rgba="0.1914 0.4858 0.9107 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.041 0.041 0.128" rgba="0.1914 0.4858 0.9107 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.483 2 1.081" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.0645 0.0645 0.161" rgba="0.2238 0.5231 0.2773 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.0645 0.0645 0.161" rgba="0.2238 0.5231 0.2773 1"/>
    </body>
    <body name="ent32" mocap="true" pos="2.541 2.609 0.216" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.033 0.033 0.066" rgba="0.98 0.8493 0.7956 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.033 0.033 0.066" rgba="0.98 0.8493 0.7956 1"/>
    </body>
    <body name="ent33" mocap="true" pos="3.13 2.609 0.1605" euler="0 0 1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.132 0.132 0.0105" rgba="0.5346 0.2988 0.5554 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.132 0.132 0.0105" rgba="0.5346 0.2988 0.5554 1"/>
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
    <text name="lacma.seed" data="20"/>
    <text name="lacma.size" data="3.25 3.5"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=3"/>
    <text name="lacma.ent16" data="SoapBar on=ent00 spot=5"/>
    <text name="lacma.ent17" data="Cloth on=ent03 spot=3"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent00 spot=3"/>
    <text name="lacma.ent19" data="SprayBottle on=ent03 spot=4"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=1"/>
    <text name="lacma.ent21" data="Cloth on=ent02 spot=0"/>
    <text name="lacma.ent22" data="DishSponge on=ent01 spot=5"/>
    <text name="lacma.ent23" data="TissueBox on=ent03 spot=2"/>
    <text name="lacma.ent24" data="Cloth on=ent02 spot=1"/>
    <text name="lacma.ent25" data="Cloth on=ent00 spot=4"/>
    <text name="lacma.ent26" data="HandTowel on=ent05 spot=0"/>
    <text name="lacma.ent27" data="SprayBottle on=ent03 spot=1"/>
    <text name="lacma.ent28" data="Plunger on=ent00 spot=0"/>
    <text name="lacma.ent29" data="SprayBottle on=ent00 spot=1"/>
    <text name="lacma.ent30" data="SprayBottle on=ent00 spot=2"/>
    <text name="lacma.ent31" data="ScrubBrush on=ent03 spot=0"/>
    <text name="lacma.ent32" data="Candle on=ent02 spot=2"/>
    <text name="lacma.ent33" data="Cloth on=ent02 spot=5"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.75 1.25 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
