<mujoco model="bathroom_004">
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
    <geom name="floor" type="plane" pos="1.875 1.5 0" size="0 0 0.05" rgba="0.7568 0.8571 0.8271 1"/>
    <geom name="wall_s" type="box" pos="1.875 -0.05 1.3" size="1.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8049 0.8017 0.8356 1"/>
    <geom name="wall_n" type="box" pos="1.875 3.05 1.3" size="1.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8049 0.8017 0.8356 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.5 1.3" size="0.05 1.5 1.3" contype="0" conaffinity="1" rgba="0.8049 0.8017 0.8356 1"/>
    <geom name="wall_e" type="box" pos="3.8 1.5 1.3" size="0.05 1.5 1.3" contype="0" conaffinity="1" rgba="0.8049 0.8017 0.8356 1"/>
    <geom name="ceiling" type="box" pos="1.875 1.5 2.65" size="1.975 1.6 0.05" group="1" rgba="0.8451 0.8418 0.8774 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.5 2.636 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1404 0.264 0.21" rgba="0.9584 0.935 0.9117 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.264 0.375" size="0.234 0.1 0.375" rgba="0.7667 0.748 0.7294 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.234 0.364 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="2.1 0.3475 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.5045 0.3475 0.4" rgba="0.8762 0.863 0.8408 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2875 0.46" size="0.5045 0.06 0.46" rgba="0.7009 0.6904 0.6726 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.5045 0.3475 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.3615 0.9 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.723 0.3615 0.075" rgba="0.8996 0.9658 0.98 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.3115 0.275" size="0.723 0.05 0.275" rgba="0.7197 0.7726 0.784 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.723 0.3615 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="1.05 2.663 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.904 0.337 0.44" rgba="0.7161 0.7968 0.6545 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.904 0.337 0.02" rgba="0.5729 0.6374 0.5236 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.904 0.337 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.579 2.6 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.171 0.171 0.26" rgba="0.2546 0.4206 0.3206 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1539 0.1539 0.015" rgba="0.2037 0.3365 0.2565 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.171 0.171 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="1.25 0.0665 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 -0.0465 0.85" size="0.221 0.02 0.25" rgba="0.6803 0.7108 0.7403 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.221 0.0665 0.02" rgba="0.5442 0.5687 0.5922 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.221 0.0665 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3.5155 1.55 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.2195 0.425" size="0.2815 0.015 0.425" rgba="0.5462 0.5546 0.3853 1"/>
      <geom name="ent10_left" type="box" pos="-0.2665 0 0.425" size="0.015 0.2345 0.425" rgba="0.5462 0.5546 0.3853 1"/>
      <geom name="ent10_right" type="box" pos="0.2665 0 0.425" size="0.015 0.2345 0.425" rgba="0.5462 0.5546 0.3853 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2515 0.2045 0.015" rgba="0.5462 0.5546 0.3853 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2515 0.2045 0.015" rgba="0.5462 0.5546 0.3853 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.2815 0.2345 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2815 0.2345 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.06" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2815 0.015 0.425" size="0.2815 0.015 0.425" rgba="0.4643 0.4714 0.3275 1" mass="1"/>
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
    <body name="ent13" pos="3.3 0.258 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.243 0.35" size="0.284 0.015 0.35" rgba="0.5401 0.4761 0.3225 1"/>
      <geom name="ent13_left" type="box" pos="-0.269 0 0.35" size="0.015 0.258 0.35" rgba="0.5401 0.4761 0.3225 1"/>
      <geom name="ent13_right" type="box" pos="0.269 0 0.35" size="0.015 0.258 0.35" rgba="0.5401 0.4761 0.3225 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.254 0.228 0.015" rgba="0.5401 0.4761 0.3225 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.254 0.228 0.015" rgba="0.5401 0.4761 0.3225 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.284 0.258 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.273 0.35" size="0.284 0.015 0.35" rgba="0.4591 0.4047 0.2741 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.224 0.228 0.015" rgba="0.3781 0.3333 0.2257 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="2.1 0.2638 0.9555" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0415 0.104 0.1555" rgba="0.79 0.6907 0.7813 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0415 0.104 0.1555" rgba="0.79 0.6907 0.7813 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.6527 2.4945 0.934" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.042 0.028 0.014" rgba="0.9568 0.7423 0.777 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.042 0.028 0.014" rgba="0.9568 0.7423 0.777 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.05 2.4945 0.929" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.114 0.114 0.009" rgba="0.6077 0.2436 0.5633 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.114 0.114 0.009" rgba="0.6077 0.2436 0.5633 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.4473 2.8315 0.9785" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.0585 0.0585 0.0585" rgba="0.98 0.98 0.9434 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.0585 0.0585 0.0585" rgba="0.98 0.98 0.9434 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.5702 2.36 0.5355" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.037 0.037 0.1155" rgba="0.2366 0.4217 0.8405 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.1155" rgba="0.2366 0.4217 0.8405 1"/>
    </body>
    <body name="ent20" mocap="true" pos="1.2868 0.0665 1.2785" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.1565 0.026 0.2085" rgba="0.3341 0.5405 0.8761 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.1565 0.026 0.2085" rgba="0.3341 0.5405 0.8761 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.5702 2.712 0.5465" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0405 0.0405 0.1265" rgba="0.2513 0.5711 0.8396 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0405 0.0405 0.1265" rgba="0.2513 0.5711 0.8396 1"/>
    </body>
    <body name="ent22" mocap="true" pos="1.6527 2.8315 0.9675" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.095 0.057 0.0475" rgba="0.5384 0.815 0.8221 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.095 0.057 0.0475" rgba="0.5384 0.815 0.8221 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.5673 1.382 0.1595" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.117 0.117 0.0095" rgba="0.5163 0.2353 0.6078 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.117 0.117 0.0095" rgba="0.5163 0.2353 0.6078 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.2557 0.9 0.16" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.122 0.122 0.01" rgba="0.595 0.2829 0.5861 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.122 0.122 0.01" rgba="0.595 0.2829 0.5861 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.4298 2.712 0.4365" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.049 0.0325 0.0165" rgba="0.98 0.7368 0.7283 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.049 0.0325 0.0165" rgba="0.98 0.7368 0.7283 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.4473 2.4945 1.002" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.032 0.032 0.082" rgba="0.4731 0.7523 0.4486 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.032 0.032 0.082" rgba="0.4731 0.7523 0.4486 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.4298 2.536 0.5425" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.039 0.039 0.1225" rgba="0.238 0.522 0.9751 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.039 0.039 0.1225" rgba="0.238 0.522 0.9751 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.4363 0.5512 0.8185" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.046 0.032 0.0185" rgba="0.98 0.8716 0.1365 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.046 0.032 0.0185" rgba="0.98 0.8716 0.1365 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.5673 0.9 0.159" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.115 0.115 0.009" rgba="0.5554 0.3699 0.5887 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.115 0.115 0.009" rgba="0.5554 0.3699 0.5887 1"/>
    </body>
    <body name="ent30" mocap="true" pos="2.4298 2.36 0.4775" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.0575 0.0575 0.0575" rgba="0.98 0.98 0.9467 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.0575 0.0575 0.0575" rgba="0.98 0.98 0.9467 1"/>
    </body>
    <body name="ent31" mocap="true" pos="1.7637 0.2638 0.8145" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.0435 0.029 0.0145" rgba="0.9508 0.6716 0.7243 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.0435 0.029 0.0145" rgba="0.9508 0.6716 0.7243 1"/>
    </body>
    <body name="ent32" mocap="true" pos="1.7637 0.5512 0.821" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.052 0.0365 0.021" rgba="0.9771 0.9068 0.1415 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.052 0.0365 0.021" rgba="0.9771 0.9068 0.1415 1"/>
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
    <text name="lacma.seed" data="4"/>
    <text name="lacma.size" data="3.75 3"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=3"/>
    <text name="lacma.ent16" data="SoapBar on=ent03 spot=1"/>
    <text name="lacma.ent17" data="Cloth on=ent03 spot=0"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent03 spot=5"/>
    <text name="lacma.ent19" data="SprayBottle on=ent00 spot=0"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=1"/>
    <text name="lacma.ent21" data="SprayBottle on=ent00 spot=4"/>
    <text name="lacma.ent22" data="TissueBox on=ent03 spot=4"/>
    <text name="lacma.ent23" data="Cloth on=ent02 spot=1"/>
    <text name="lacma.ent24" data="Cloth on=ent02 spot=3"/>
    <text name="lacma.ent25" data="SoapBar on=ent00 spot=5"/>
    <text name="lacma.ent26" data="SoapBottle on=ent03 spot=2"/>
    <text name="lacma.ent27" data="SprayBottle on=ent00 spot=3"/>
    <text name="lacma.ent28" data="DishSponge on=ent01 spot=2"/>
    <text name="lacma.ent29" data="Cloth on=ent02 spot=0"/>
    <text name="lacma.ent30" data="ToiletPaper on=ent00 spot=1"/>
    <text name="lacma.ent31" data="SoapBar on=ent01 spot=4"/>
    <text name="lacma.ent32" data="DishSponge on=ent01 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.25 1.5 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
