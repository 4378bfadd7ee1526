<mujoco model="kitchen_030">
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
    <light name="sun" directional="true" pos="3.125 2.125 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.125 2.125 0" size="0 0 0.05" rgba="0.7352 0.6365 0.5694 1"/>
    <geom name="wall_s" type="box" pos="3.125 -0.05 1.3" size="3.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.817 0.816 0.7751 1"/>
    <geom name="wall_n" type="box" pos="3.125 4.3 1.3" size="3.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.817 0.816 0.7751 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.125 1.3" size="0.05 2.125 1.3" contype="0" conaffinity="1" rgba="0.817 0.816 0.7751 1"/>
    <geom name="wall_e" type="box" pos="6.3 2.125 1.3" size="0.05 2.125 1.3" contype="0" conaffinity="1" rgba="0.817 0.816 0.7751 1"/>
    <geom name="ceiling" type="box" pos="3.125 2.125 2.65" size="3.225 2.225 0.05" group="1" rgba="0.8578 0.8568 0.8138 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="1.65 0.346 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="0.72 0.346 0.44" rgba="0.7753 0.8137 0.7186 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="0.72 0.346 0.02" rgba="0.6202 0.651 0.5749 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="0.72 0.346 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="3.05 0.3515 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.51 0.3515 0.4" rgba="0.8405 0.8128 0.9552 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2915 0.46" size="0.51 0.06 0.46" rgba="0.6724 0.6502 0.7641 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.51 0.3515 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.9 3.928 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.46" size="0.4155 0.322 0.46" rgba="0.2651 0.2519 0.2439 1"/>
      <geom name="ent02_v1" type="box" pos="0 0.05 0.93" size="0.2908 0.1932 0.01" rgba="0.2121 0.2015 0.1951 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.4155 0.322 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="4 3.9655 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.1895 0.2845 0.44" rgba="0.7719 0.6828 0.7429 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.1895 0.2845 0.02" rgba="0.6175 0.5462 0.5943 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.1895 0.2845 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="4.45 2.15 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.7545 0.485 0.025" rgba="0.6019 0.3981 0.1264 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.4527 0.291 0.355" rgba="0.4815 0.3185 0.1011 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.7545 0.485 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.161 2.75 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.161 0.161 0.26" rgba="0.2711 0.3813 0.3781 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1449 0.1449 0.015" rgba="0.2168 0.3051 0.3025 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.161 0.161 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="6.0655 2.05 0" euler="0 0 1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.4745 0.1845 0.58" rgba="0.5721 0.5557 0.4227 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.4745 0.1845 0.02" rgba="0.4577 0.4446 0.3381 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.4745 0.1845 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="5.9125 3.65 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.3225 0.9" size="0.375 0.015 0.9" rgba="0.9188 0.9401 0.8454 1"/>
      <geom name="ent10_left" type="box" pos="-0.36 0 0.9" size="0.015 0.3375 0.9" rgba="0.9188 0.9401 0.8454 1"/>
      <geom name="ent10_right" type="box" pos="0.36 0 0.9" size="0.015 0.3375 0.9" rgba="0.9188 0.9401 0.8454 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.345 0.3075 0.015" rgba="0.9188 0.9401 0.8454 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.345 0.3075 0.015" rgba="0.9188 0.9401 0.8454 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.375 0.3375 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.375 0.3375 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.375 0.015 0.9" size="0.375 0.015 0.9" rgba="0.781 0.7991 0.7186 1"/>
      </body>
    </body>
    <body name="ent11" pos="2.061 0.21 0.92" euler="0 0 0">
      <geom name="ent11_back" type="box" pos="0 -0.195 0.16" size="0.289 0.015 0.16" rgba="0.1303 0.1412 0.176 1"/>
      <geom name="ent11_left" type="box" pos="-0.274 0 0.16" size="0.015 0.21 0.16" rgba="0.1303 0.1412 0.176 1"/>
      <geom name="ent11_right" type="box" pos="0.274 0 0.16" size="0.015 0.21 0.16" rgba="0.1303 0.1412 0.176 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.259 0.18 0.015" rgba="0.1303 0.1412 0.176 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.259 0.18 0.015" rgba="0.1303 0.1412 0.176 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.289 0.21 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.289 0.21 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.289 0.015 0.16" size="0.289 0.015 0.16" rgba="0.1107 0.12 0.1496 1"/>
      </body>
    </body>
    <body name="ent12" pos="5.2 0.2295 0" euler="0 0 0">
      <geom name="ent12_back" type="box" pos="0 -0.2145 0.425" size="0.2755 0.015 0.425" rgba="0.6561 0.4981 0.2836 1"/>
      <geom name="ent12_left" type="box" pos="-0.2605 0 0.425" size="0.015 0.2295 0.425" rgba="0.6561 0.4981 0.2836 1"/>
      <geom name="ent12_right" type="box" pos="0.2605 0 0.425" size="0.015 0.2295 0.425" rgba="0.6561 0.4981 0.2836 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.2455 0.1995 0.015" rgba="0.6561 0.4981 0.2836 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.2455 0.1995 0.015" rgba="0.6561 0.4981 0.2836 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.2755 0.2295 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.2755 0.2295 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.2755 0.015 0.425" size="0.2755 0.015 0.425" rgba="0.5577 0.4234 0.2411 1"/>
      </body>
    </body>
    <body name="ent13" pos="5.988 1.2 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.247 0.35" size="0.288 0.015 0.35" rgba="0.5829 0.4235 0.2267 1"/>
      <geom name="ent13_left" type="box" pos="-0.273 0 0.35" size="0.015 0.262 0.35" rgba="0.5829 0.4235 0.2267 1"/>
      <geom name="ent13_right" type="box" pos="0.273 0 0.35" size="0.015 0.262 0.35" rgba="0.5829 0.4235 0.2267 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.258 0.232 0.015" rgba="0.5829 0.4235 0.2267 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.258 0.232 0.015" rgba="0.5829 0.4235 0.2267 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.288 0.262 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.277 0.35" size="0.288 0.015 0.35" rgba="0.4955 0.36 0.1927 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.228 0.232 0.015" rgba="0.408 0.2964 0.1587 1"/>
      </body>
    </body>
    <body name="ent14" pos="4.45 0.2555 0" euler="0 0 0">
      <geom name="ent14_back" type="box" pos="0 -0.2405 0.35" size="0.2815 0.015 0.35" rgba="0.5843 0.4291 0.2913 1"/>
      <geom name="ent14_left" type="box" pos="-0.2665 0 0.35" size="0.015 0.2555 0.35" rgba="0.5843 0.4291 0.2913 1"/>
      <geom name="ent14_right" type="box" pos="0.2665 0 0.35" size="0.015 0.2555 0.35" rgba="0.5843 0.4291 0.2913 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.2515 0.2255 0.015" rgba="0.5843 0.4291 0.2913 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.2515 0.2255 0.015" rgba="0.5843 0.4291 0.2913 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.2815 0.2555 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.2705 0.35" size="0.2815 0.015 0.35" rgba="0.4967 0.3647 0.2476 1"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.2215 0.2255 0.015" rgba="0.409 0.3003 0.2039 1"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="3.05 0.12 0.9395" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.037 0.093 0.1395" rgba="0.7154 0.6895 0.8549 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.037 0.093 0.1395" rgba="0.7154 0.6895 0.8549 1"/>
    </body>
    <body name="ent16" mocap="true" pos="6.13 1.6955 1.239" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.039 0.039 0.039" rgba="0.7283 0.0985 0.0502 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.039 0.039 0.039" rgba="0.7283 0.0985 0.0502 1"/>
    </body>
    <body name="ent17" mocap="true" pos="4 4.13 0.9565" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.0945 0.0945 0.0365" rgba="0.3083 0.4413 0.7888 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.0945 0.0945 0.0365" rgba="0.3083 0.4413 0.7888 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.65 0.12 0.9755" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0505 0.0505 0.0555" rgba="0.9762 0.9795 0.8153 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0505 0.0505 0.0555" rgba="0.9762 0.9795 0.8153 1"/>
    </body>
    <body name="ent19" mocap="true" pos="4 3.801 0.9295" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.1435 0.019 0.0095" rgba="0.6536 0.6683 0.7515 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.1435 0.019 0.0095" rgba="0.6536 0.6683 0.7515 1"/>
    </body>
    <body name="ent20" mocap="true" pos="2.25 0.572 0.952" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0455 0.032 0.032" rgba="0.5652 0.4471 0.1836 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0455 0.032 0.032" rgba="0.5652 0.4471 0.1836 1"/>
    </body>
    <body name="ent21" mocap="true" pos="6.13 2.05 1.2155" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.129 0.129 0.0155" rgba="0.98 0.9277 0.98 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.129 0.129 0.0155" rgba="0.98 0.9277 0.98 1"/>
    </body>
    <body name="ent22" mocap="true" pos="6.1 3.425 0.0615" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.026 0.026 0.0315" rgba="0.9487 0.8735 0.8049 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.026 0.026 0.0315" rgba="0.9487 0.8735 0.8049 1"/>
    </body>
    <body name="ent23" mocap="true" pos="5.0845 1.785 0.7895" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.148 0.0395 0.0295" rgba="0.2999 0.242 0.3746 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.148 0.0395 0.0295" rgba="0.2999 0.242 0.3746 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.65 0.572 0.953" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0475 0.033 0.033" rgba="0.6551 0.4397 0.2597 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0475 0.033 0.033" rgba="0.6551 0.4397 0.2597 1"/>
    </body>
    <body name="ent25" mocap="true" pos="4.45 1.785 0.798" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.038 0.038 0.038" rgba="0.8497 0.1328 0.1378 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.038 0.038 0.038" rgba="0.8497 0.1328 0.1378 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.8155 2.515 0.77" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.1535 0.0205 0.01" rgba="0.6491 0.689 0.8176 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.1535 0.0205 0.01" rgba="0.6491 0.689 0.8176 1"/>
    </body>
    <body name="ent27" mocap="true" pos="5.725 3.425 0.0955" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.075 0.075 0.0655" rgba="0.3751 0.7946 0.3546 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.075 0.075 0.0655" rgba="0.3751 0.7946 0.3546 1"/>
    </body>
    <body name="ent28" mocap="true" pos="5.0695 3.801 0.939" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0475 0.0335 0.019" rgba="0.9405 0.8973 0.2073 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0475 0.0335 0.019" rgba="0.9405 0.8973 0.2073 1"/>
    </body>
    <body name="ent29" mocap="true" pos="6.1 1.092 0.101" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.165 0.044 0.011" rgba="0.2757 0.1955 0.1213 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.165 0.044 0.011" rgba="0.2757 0.1955 0.1213 1"/>
    </body>
    <body name="ent30" mocap="true" pos="2.9305 3.801 0.93" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.089 0.015 0.01" rgba="0.6786 0.6802 0.7548 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.089 0.015 0.01" rgba="0.6786 0.6802 0.7548 1"/>
    </body>
    <body name="ent31" mocap="true" pos="3.8155 1.785 0.798" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.038 0.038 0.038" rgba="0.7594 0.0238 0.1228 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.038 0.038 0.038" rgba="0.7594 0.0238 0.1228 1"/>
    </body>
    <body name="ent32" mocap="true" pos="5.0695 4.13 1.001" euler="0 0 3.1416">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.0315 0.0315 0.081" rgba="0.4753 0.7264 0.4337 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.0315 0.0315 0.081" rgba="0.4753 0.7264 0.4337 1"/>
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
    <text name="lacma.room_type" data="kitchen"/>
    <text name="lacma.seed" data="30"/>
    <text name="lacma.size" data="6.25 4.25"/>
    <text name="lacma.ent00" data="CounterTop"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="StoveBurner"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="DiningTable"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="Shelf"/>
    <text name="lacma.ent10" data="Fridge"/>
    <text name="lacma.ent11" data="Microwave"/>
    <text name="lacma.ent12" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=3"/>
    <text name="lacma.ent16" data="Apple on=ent06 spot=4"/>
    <text name="lacma.ent17" data="Bowl on=ent03 spot=3"/>
    <text name="lacma.ent18" data="Mug on=ent00 spot=3"/>
    <text name="lacma.ent19" data="Knife on=ent03 spot=0"/>
    <text name="lacma.ent20" data="Potato on=ent00 spot=2"/>
    <text name="lacma.ent21" data="Plate on=ent06 spot=3"/>
    <text name="lacma.ent22" data="Egg on=ent10 spot=4"/>
    <text name="lacma.ent23" data="Ladle on=ent04 spot=5"/>
    <text name="lacma.ent24" data="Potato on=ent00 spot=0"/>
    <text name="lacma.ent25" data="Apple on=ent04 spot=3"/>
    <text name="lacma.ent26" data="Knife on=ent04 spot=1"/>
    <text name="lacma.ent27" data="Lettuce on=ent10 spot=1"/>
    <text name="lacma.ent28" data="DishSponge on=ent03 spot=1"/>
    <text name="lacma.ent29" data="Spatula on=ent13 spot=4"/>
    <text name="lacma.ent30" data="Fork on=ent03 spot=2"/>
    <text name="lacma.ent31" data="Apple on=ent04 spot=4"/>
    <text name="lacma.ent32" data="SoapBottle on=ent03 spot=4"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.25 3.25 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
