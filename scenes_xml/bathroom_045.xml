<mujoco model="bathroom_045">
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
    <light name="sun" directional="true" pos="1.875 1.625 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.875 1.625 0" size="0 0 0.05" rgba="0.8297 0.7981 0.7946 1"/>
    <geom name="wall_s" type="box" pos="1.875 -0.05 1.3" size="1.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8237 0.7844 0.7976 1"/>
    <geom name="wall_n" type="box" pos="1.875 3.3 1.3" size="1.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8237 0.7844 0.7976 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.625 1.3" size="0.05 1.625 1.3" contype="0" conaffinity="1" rgba="0.8237 0.7844 0.7976 1"/>
    <geom name="wall_e" type="box" pos="3.8 1.625 1.3" size="0.05 1.625 1.3" contype="0" conaffinity="1" rgba="0.8237 0.7844 0.7976 1"/>
    <geom name="ceiling" type="box" pos="1.875 1.625 2.65" size="1.975 1.725 0.05" group="1" rgba="0.8649 0.8236 0.8375 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.424 2.8 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1257 0.226 0.21" rgba="0.9411 0.9039 0.9736 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.226 0.375" size="0.2095 0.1 0.375" rgba="0.7528 0.7231 0.7789 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.2095 0.326 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="2.5 2.8955 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.5145 0.3545 0.4" rgba="0.7947 0.8601 0.8341 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2945 0.46" size="0.5145 0.06 0.46" rgba="0.6358 0.6881 0.6673 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.5145 0.3545 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1 2.797 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.9065 0.453 0.075" rgba="0.9266 0.8762 0.8796 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.403 0.275" size="0.9065 0.05 0.275" rgba="0.7413 0.701 0.7036 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.9065 0.453 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="3.435 1.4 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.016 0.315 0.44" rgba="0.8161 0.7213 0.7606 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.016 0.315 0.02" rgba="0.6529 0.5771 0.6085 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.016 0.315 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.18 1.6 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.18 0.18 0.26" rgba="0.353 0.4159 0.288 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.162 0.162 0.015" rgba="0.2824 0.3327 0.2304 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.18 0.18 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="1.2 0.0655 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 -0.0455 0.85" size="0.2185 0.02 0.25" rgba="0.7314 0.6865 0.7852 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.2185 0.0655 0.02" rgba="0.5851 0.5492 0.6282 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.2185 0.0655 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="2.6 0.26 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.245 0.425" size="0.312 0.015 0.425" rgba="0.6006 0.4727 0.3263 1"/>
      <geom name="ent10_left" type="box" pos="-0.297 0 0.425" size="0.015 0.26 0.425" rgba="0.6006 0.4727 0.3263 1"/>
      <geom name="ent10_right" type="box" pos="0.297 0 0.425" size="0.015 0.26 0.425" rgba="0.6006 0.4727 0.3263 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.282 0.23 0.015" rgba="0.6006 0.4727 0.3263 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.282 0.23 0.015" rgba="0.6006 0.4727 0.3263 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.312 0.26 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.312 0.26 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.52" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.312 0.015 0.425" size="0.312 0.015 0.425" rgba="0.5105 0.4018 0.2773 1" mass="1"/>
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
    <body name="ent13" pos="0.2705 0.6 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2555 0.35" size="0.2975 0.015 0.35" rgba="0.5106 0.499 0.2649 1"/>
      <geom name="ent13_left" type="box" pos="-0.2825 0 0.35" size="0.015 0.2705 0.35" rgba="0.5106 0.499 0.2649 1"/>
      <geom name="ent13_right" type="box" pos="0.2825 0 0.35" size="0.015 0.2705 0.35" rgba="0.5106 0.499 0.2649 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2675 0.2405 0.015" rgba="0.5106 0.499 0.2649 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2675 0.2405 0.015" rgba="0.5106 0.499 0.2649 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2975 0.2705 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2855 0.35" size="0.2975 0.015 0.35" rgba="0.434 0.4241 0.2252 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2375 0.2405 0.015" rgba="0.3574 0.3493 0.1854 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="2.157 2.9827 0.947" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.039 0.098 0.147" rgba="0.7369 0.7074 0.8513 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.039 0.098 0.147" rgba="0.7369 0.7074 0.8513 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.435 2.2467 0.935" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.0455 0.0305 0.015" rgba="0.9582 0.7745 0.7782 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.0455 0.0305 0.015" rgba="0.9582 0.7745 0.7782 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1 2.5455 0.16" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.124 0.124 0.01" rgba="0.5831 0.3124 0.6645 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.124 0.124 0.01" rgba="0.5831 0.3124 0.6645 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.435 0.5533 0.9775" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.0575 0.0575 0.0575" rgba="0.98 0.98 0.98 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.0575 0.0575 0.0575" rgba="0.98 0.98 0.98 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.435 1.908 1.0365" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.0375 0.0375 0.1165" rgba="0.2232 0.5449 0.8535 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.0375 0.0375 0.1165" rgba="0.2232 0.5449 0.8535 1"/>
    </body>
    <body name="ent20" mocap="true" pos="1.1636 0.0655 1.265" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.146 0.0245 0.195" rgba="0.2912 0.6468 0.8503 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.146 0.0245 0.195" rgba="0.2912 0.6468 0.8503 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.5 2.6883 0.816" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.0475 0.0315 0.016" rgba="0.9775 0.7394 0.762 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.0475 0.0315 0.016" rgba="0.9775 0.7394 0.762 1"/>
    </body>
    <body name="ent22" mocap="true" pos="1 2.9485 0.3675" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0725 0.0725 0.2175" rgba="0.5465 0.1394 0.1059 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0725 0.0725 0.2175" rgba="0.5465 0.1394 0.1059 1"/>
    </body>
    <body name="ent23" mocap="true" pos="1.6043 2.5455 0.1605" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.131 0.131 0.0105" rgba="0.4706 0.303 0.5301 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.131 0.131 0.0105" rgba="0.4706 0.303 0.5301 1"/>
    </body>
    <body name="ent24" mocap="true" pos="3.324 2.7372 0.539" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.038 0.038 0.119" rgba="0.1701 0.4725 0.9398 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.038 0.038 0.119" rgba="0.1701 0.4725 0.9398 1"/>
    </body>
    <body name="ent25" mocap="true" pos="3.435 1.2307 0.9945" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.037 0.037 0.0745" rgba="0.905 0.8364 0.8001 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.0745" rgba="0.905 0.8364 0.8001 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.1733 2.8628 0.436" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.0485 0.032 0.016" rgba="0.9326 0.6397 0.7379 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.0485 0.032 0.016" rgba="0.9326 0.6397 0.7379 1"/>
    </body>
    <body name="ent27" mocap="true" pos="3.4747 2.8628 0.5685" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.0595 0.0595 0.1485" rgba="0.2327 0.579 0.3133 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.0595 0.0595 0.1485" rgba="0.2327 0.579 0.3133 1"/>
    </body>
    <body name="ent28" mocap="true" pos="3.324 2.8628 0.559" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0555 0.0555 0.139" rgba="0.1674 0.6029 0.2858 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0555 0.0555 0.139" rgba="0.1674 0.6029 0.2858 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.3957 2.5455 0.3735" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.0745 0.0745 0.2235" rgba="0.4345 0.2678 0.1466 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.0745 0.0745 0.2235" rgba="0.4345 0.2678 0.1466 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.4747 2.7372 0.555" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.054 0.054 0.135" rgba="0.2093 0.6098 0.247 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.054 0.054 0.135" rgba="0.2093 0.6098 0.247 1"/>
    </body>
    <body name="ent31" mocap="true" pos="3.435 0.892 0.935" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.0455 0.03 0.015" rgba="0.9281 0.7284 0.8576 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.0455 0.03 0.015" rgba="0.9281 0.7284 0.8576 1"/>
    </body>
    <body name="ent32" mocap="true" pos="3.435 1.5693 1.082" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.065 0.065 0.162" rgba="0.2663 0.6311 0.2863 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.065 0.065 0.162" rgba="0.2663 0.6311 0.2863 1"/>
    </body>
    <body name="ent33" mocap="true" pos="3.1733 2.7372 0.5185" euler="0 0 1.5708">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.038 0.038 0.0985" rgba="0.3599 0.6677 0.331 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.038 0.038 0.0985" rgba="0.3599 0.6677 0.331 1"/>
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
    <text name="lacma.seed" data="45"/>
    <text name="lacma.size" data="3.75 3.25"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=5"/>
    <text name="lacma.ent16" data="SoapBar on=ent03 spot=5"/>
    <text name="lacma.ent17" data="Cloth on=ent02 spot=0"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent03 spot=4"/>
    <text name="lacma.ent19" data="SprayBottle on=ent03 spot=3"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=0"/>
    <text name="lacma.ent21" data="SoapBar on=ent01 spot=0"/>
    <text name="lacma.ent22" data="Plunger on=ent02 spot=3"/>
    <text name="lacma.ent23" data="Cloth on=ent02 spot=1"/>
    <text name="lacma.ent24" data="SprayBottle on=ent00 spot=2"/>
    <text name="lacma.ent25" data="Candle on=ent03 spot=0"/>
    <text name="lacma.ent26" data="SoapBar on=ent00 spot=1"/>
    <text name="lacma.ent27" data="ScrubBrush on=ent00 spot=5"/>
    <text name="lacma.ent28" data="ScrubBrush on=ent00 spot=3"/>
    <text name="lacma.ent29" data="Plunger on=ent02 spot=2"/>
    <text name="lacma.ent30" data="ScrubBrush on=ent00 spot=4"/>
    <text name="lacma.ent31" data="SoapBar on=ent03 spot=2"/>
    <text name="lacma.ent32" data="ScrubBrush on=ent03 spot=1"/>
    <text name="lacma.ent33" data="SoapBottle on=ent00 spot=0"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2 1.5 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
