<mujoco model="bathroom_016">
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
    <light name="sun" directional="true" pos="2 1.875 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2 1.875 0" size="0 0 0.05" rgba="0.7937 0.7826 0.8582 1"/>
    <geom name="wall_s" type="box" pos="2 -0.05 1.3" size="2.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8958 0.7916 0.8523 1"/>
    <geom name="wall_n" type="box" pos="2 3.8 1.3" size="2.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8958 0.7916 0.8523 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.8958 0.7916 0.8523 1"/>
    <geom name="wall_e" type="box" pos="4.05 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.8958 0.7916 0.8523 1"/>
    <geom name="ceiling" type="box" pos="2 1.875 2.65" size="2.1 1.975 0.05" group="1" rgba="0.9406 0.8311 0.8949 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.6 0.3095 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1194 0.2095 0.21" rgba="0.9612 0.98 0.9266 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.2095 0.375" size="0.199 0.1 0.375" rgba="0.769 0.784 0.7412 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.199 0.3095 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.3325 2.15 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.483 0.3325 0.4" rgba="0.8428 0.9432 0.9021 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2725 0.46" size="0.483 0.06 0.46" rgba="0.6742 0.7545 0.7217 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.483 0.3325 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.8 3.398 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.7045 0.352 0.075" rgba="0.8648 0.8593 0.9288 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.302 0.275" size="0.7045 0.05 0.275" rgba="0.6918 0.6874 0.743 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.7045 0.352 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="3.6485 1.9 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.7985 0.3515 0.44" rgba="0.757 0.7267 0.7821 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.7985 0.3515 0.02" rgba="0.6056 0.5814 0.6257 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.7985 0.3515 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3 3.5605 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1895 0.1895 0.26" rgba="0.293 0.3797 0.3597 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1706 0.1706 0.015" rgba="0.2344 0.3038 0.2877 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1895 0.1895 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.0675 0.65 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 -0.0475 0.85" size="0.2245 0.02 0.25" rgba="0.7437 0.7295 0.7255 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.2245 0.0675 0.02" rgba="0.5949 0.5836 0.5804 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.2245 0.0675 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="2 0.2755 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.2605 0.425" size="0.3305 0.015 0.425" rgba="0.6859 0.542 0.3471 1"/>
      <geom name="ent10_left" type="box" pos="-0.3155 0 0.425" size="0.015 0.2755 0.425" rgba="0.6859 0.542 0.3471 1"/>
      <geom name="ent10_right" type="box" pos="0.3155 0 0.425" size="0.015 0.2755 0.425" rgba="0.6859 0.542 0.3471 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.3005 0.2455 0.015" rgba="0.6859 0.542 0.3471 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.3005 0.2455 0.015" rgba="0.6859 0.542 0.3471 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.3305 0.2755 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3305 0.2755 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.81" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3305 0.015 0.425" size="0.3305 0.015 0.425" rgba="0.583 0.4607 0.295 1" mass="1"/>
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
    <body name="ent13" pos="2.4 3.5085 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.2265 0.35" size="0.2655 0.015 0.35" rgba="0.607 0.395 0.2761 1"/>
      <geom name="ent13_left" type="box" pos="-0.2505 0 0.35" size="0.015 0.2415 0.35" rgba="0.607 0.395 0.2761 1"/>
      <geom name="ent13_right" type="box" pos="0.2505 0 0.35" size="0.015 0.2415 0.35" rgba="0.607 0.395 0.2761 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2355 0.2115 0.015" rgba="0.607 0.395 0.2761 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2355 0.2115 0.015" rgba="0.607 0.395 0.2761 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2655 0.2415 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2565 0.35" size="0.2655 0.015 0.35" rgba="0.516 0.3358 0.2347 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2055 0.2115 0.015" rgba="0.4249 0.2765 0.1933 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.2562 2.472 0.955" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0415 0.1035 0.155" rgba="0.764 0.7195 0.7648 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0415 0.1035 0.155" rgba="0.764 0.7195 0.7648 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.2697 3.499 0.165" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.045 0.03 0.015" rgba="0.9366 0.7363 0.8518 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.045 0.03 0.015" rgba="0.9366 0.7363 0.8518 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.8 3.499 0.1605" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.131 0.131 0.0105" rgba="0.5752 0.2782 0.5596 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.131 0.131 0.0105" rgba="0.5752 0.2782 0.5596 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.4727 1.9 0.9795" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.0595 0.0595 0.0595" rgba="0.98 0.9558 0.9697 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.0595 0.0595 0.0595" rgba="0.98 0.9558 0.9697 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.6597 0.5492 0.538" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.038 0.038 0.118" rgba="0.1632 0.5186 0.8308 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.038 0.038 0.118" rgba="0.1632 0.5186 0.8308 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.0675 0.6126 1.257" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.1405 0.0235 0.187" rgba="0.3282 0.5501 0.7828 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.1405 0.0235 0.187" rgba="0.3282 0.5501 0.7828 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.6597 0.2698 0.5365" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.037 0.037 0.1165" rgba="0.2078 0.5373 0.9046 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.1165" rgba="0.2078 0.5373 0.9046 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.5288 2.15 0.814" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0415 0.0275 0.014" rgba="0.9031 0.7565 0.8715 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0415 0.0275 0.014" rgba="0.9031 0.7565 0.8715 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.4727 1.3677 0.9395" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.049 0.034 0.0195" rgba="0.98 0.8863 0.2484 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.049 0.034 0.0195" rgba="0.98 0.8863 0.2484 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.5288 2.472 0.816" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0485 0.0325 0.016" rgba="0.9162 0.6329 0.7542 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0485 0.0325 0.016" rgba="0.9162 0.6329 0.7542 1"/>
    </body>
    <body name="ent25" mocap="true" pos="3.8243 1.3677 0.977" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.057 0.057 0.057" rgba="0.9686 0.98 0.9274 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.057 0.057 0.057" rgba="0.9686 0.98 0.9274 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.8 3.197 0.1595" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.1205 0.1205 0.0095" rgba="0.6237 0.2317 0.6621 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.1205 0.1205 0.0095" rgba="0.6237 0.2317 0.6621 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.5288 1.828 0.8145" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.044 0.0295 0.0145" rgba="0.8895 0.6619 0.8206 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.044 0.0295 0.0145" rgba="0.8895 0.6619 0.8206 1"/>
    </body>
    <body name="ent28" mocap="true" pos="3.5403 0.4095 0.434" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0425 0.0285 0.014" rgba="0.98 0.7043 0.8786 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0425 0.0285 0.014" rgba="0.98 0.7043 0.8786 1"/>
    </body>
    <body name="ent29" mocap="true" pos="3.8243 1.9 0.97" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.1005 0.06 0.05" rgba="0.6568 0.7782 0.8936 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.1005 0.06 0.05" rgba="0.6568 0.7782 0.8936 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.8243 2.4323 0.9925" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.036 0.036 0.0725" rgba="0.98 0.8789 0.7865 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.036 0.036 0.0725" rgba="0.98 0.8789 0.7865 1"/>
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
    <text name="lacma.seed" data="16"/>
    <text name="lacma.size" data="4 3.75"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=4"/>
    <text name="lacma.ent16" data="SoapBar on=ent02 spot=4"/>
    <text name="lacma.ent17" data="Cloth on=ent02 spot=3"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent03 spot=0"/>
    <text name="lacma.ent19" data="SprayBottle on=ent00 spot=1"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=1"/>
    <text name="lacma.ent21" data="SprayBottle on=ent00 spot=5"/>
    <text name="lacma.ent22" data="SoapBar on=ent01 spot=0"/>
    <text name="lacma.ent23" data="DishSponge on=ent03 spot=1"/>
    <text name="lacma.ent24" data="SoapBar on=ent01 spot=1"/>
    <text name="lacma.ent25" data="ToiletPaper on=ent03 spot=4"/>
    <text name="lacma.ent26" data="Cloth on=ent02 spot=0"/>
    <text name="lacma.ent27" data="SoapBar on=ent01 spot=2"/>
    <text name="lacma.ent28" data="SoapBar on=ent00 spot=2"/>
    <text name="lacma.ent29" data="TissueBox on=ent03 spot=3"/>
    <text name="lacma.ent30" data="Candle on=ent03 spot=5"/>
  </custom>
  <keyframe>
    <key name="start" qpos="3.75 3 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
