<mujoco model="bedroom_048">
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
    <light name="sun" directional="true" pos="2.625 2.375 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.625 2.375 0" size="0 0 0.05" rgba="0.6262 0.5264 0.3495 1"/>
    <geom name="wall_s" type="box" pos="2.625 -0.05 1.3" size="2.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8746 0.8552 0.8385 1"/>
    <geom name="wall_n" type="box" pos="2.625 4.8 1.3" size="2.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8746 0.8552 0.8385 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.375 1.3" size="0.05 2.375 1.3" contype="0" conaffinity="1" rgba="0.8746 0.8552 0.8385 1"/>
    <geom name="wall_e" type="box" pos="5.3 2.375 1.3" size="0.05 2.375 1.3" contype="0" conaffinity="1" rgba="0.8746 0.8552 0.8385 1"/>
    <geom name="ceiling" type="box" pos="2.625 2.375 2.65" size="2.725 2.475 0.05" group="1" rgba="0.9183 0.898 0.8804 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.87 2.4 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.696 0.82 0.3" rgba="0.8882 0.8259 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.82 0.5" size="0.696 0.05 0.5" rgba="0.7106 0.6607 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.696 0.87 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="4.3 0.3605 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.7205 0.3605 0.025" rgba="0.5785 0.3024 0.1923 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.4323 0.2163 0.35" rgba="0.4628 0.2419 0.1538 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.7205 0.3605 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="4.1 4.513 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.521 0.237 0.43" rgba="0.3658 0.295 0.1148 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.521 0.237 0.02" rgba="0.2926 0.236 0.0919 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.521 0.237 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="5.0175 4.2 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2325 0.2325 0.025" rgba="0.6541 0.3795 0.2571 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1395 0.1395 0.275" rgba="0.5233 0.3036 0.2057 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2325 0.2325 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="5.0985 3.5 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.3895 0.1515 0.58" rgba="0.7299 0.5887 0.4288 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.3895 0.1515 0.02" rgba="0.584 0.471 0.343 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.3895 0.1515 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.152 3.45 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.152 0.152 0.26" rgba="0.2402 0.2739 0.2988 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1368 0.1368 0.015" rgba="0.1921 0.2191 0.239 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.152 0.152 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="2.15 0.366 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0.1 0.225" size="0.366 0.266 0.225" rgba="0.544 0.2747 0.2609 1"/>
      <geom name="ent06_v1" type="box" pos="0 -0.266 0.4" size="0.366 0.1 0.4" rgba="0.4352 0.2197 0.2087 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.4" size="0.366 0.366 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="5.03 1.1 0" euler="0 0 1.5708">
      <geom name="ent07_v0" type="box" pos="0 0 0.575" size="0.22 0.22 0.025" rgba="0.5436 0.37 0.2288 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.275" size="0.132 0.132 0.275" rgba="0.4348 0.296 0.183 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.3" size="0.22 0.22 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="2.85 4.529 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.206 0.425" size="0.2655 0.015 0.425" rgba="0.5664 0.4936 0.3819 1"/>
      <geom name="ent10_left" type="box" pos="-0.2505 0 0.425" size="0.015 0.221 0.425" rgba="0.5664 0.4936 0.3819 1"/>
      <geom name="ent10_right" type="box" pos="0.2505 0 0.425" size="0.015 0.221 0.425" rgba="0.5664 0.4936 0.3819 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2355 0.191 0.015" rgba="0.5664 0.4936 0.3819 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2355 0.191 0.015" rgba="0.5664 0.4936 0.3819 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.2655 0.221 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2655 0.221 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.84" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2655 0.015 0.425" size="0.2655 0.015 0.425" rgba="0.4814 0.4196 0.3246 1" mass="1"/>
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
    <body name="ent13" pos="0.2465 4.2 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2315 0.35" size="0.271 0.015 0.35" rgba="0.4862 0.3504 0.3189 1"/>
      <geom name="ent13_left" type="box" pos="-0.256 0 0.35" size="0.015 0.2465 0.35" rgba="0.4862 0.3504 0.3189 1"/>
      <geom name="ent13_right" type="box" pos="0.256 0 0.35" size="0.015 0.2465 0.35" rgba="0.4862 0.3504 0.3189 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.241 0.2165 0.015" rgba="0.4862 0.3504 0.3189 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.241 0.2165 0.015" rgba="0.4862 0.3504 0.3189 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.271 0.2465 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2615 0.35" size="0.271 0.015 0.35" rgba="0.4133 0.2979 0.271 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.211 0.2165 0.015" rgba="0.3404 0.2453 0.2232 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="4.4473 4.6315 1.129" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.112 0.112 0.229" rgba="0.8577 0.8248 0.5291 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.112 0.112 0.229" rgba="0.8577 0.8248 0.5291 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.4667 2.052 0.6215" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.118 0.086 0.0215" rgba="0.6179 0.2161 0.3117 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.118 0.086 0.0215" rgba="0.6179 0.2161 0.3117 1"/>
    </body>
    <body name="ent17" mocap="true" pos="5.03 0.99 0.6075" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.04 0.0755 0.0075" rgba="0.1328 0.1409 0.1881 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.04 0.0755 0.0075" rgba="0.1328 0.1409 0.1881 1"/>
    </body>
    <body name="ent18" mocap="true" pos="5.03 1.21 0.66" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0545 0.0545 0.06" rgba="0.9347 0.8308 0.7926 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0545 0.0545 0.06" rgba="0.9347 0.8308 0.7926 1"/>
    </body>
    <body name="ent19" mocap="true" pos="5.1767 0.99 0.6475" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0565 0.033 0.0475" rgba="0.783 0.3088 0.2432 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0565 0.033 0.0475" rgba="0.783 0.3088 0.2432 1"/>
    </body>
    <body name="ent20" mocap="true" pos="5.1743 3.7597 1.205" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.089 0.005 0.005" rgba="0.9616 0.8351 0.0994 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.089 0.005 0.005" rgba="0.9616 0.8351 0.0994 1"/>
    </body>
    <body name="ent21" mocap="true" pos="4.3 0.5408 0.7545" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.056 0.056 0.0045" rgba="0.8124 0.8042 0.879 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.056 0.056 0.0045" rgba="0.8124 0.8042 0.879 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.3733 2.748 0.62" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.109 0.079 0.02" rgba="0.523 0.271 0.1789 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.109 0.079 0.02" rgba="0.523 0.271 0.1789 1"/>
    </body>
    <body name="ent23" mocap="true" pos="5.0175 4.0837 0.65" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.06 0.035 0.05" rgba="0.7962 0.2608 0.2746 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.06 0.035 0.05" rgba="0.7962 0.2608 0.2746 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.3733 2.052 0.662" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.232 0.1805 0.062" rgba="0.8995 0.755 0.6612 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.232 0.1805 0.062" rgba="0.8995 0.755 0.6612 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.92 2.052 0.716" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0555 0.0555 0.116" rgba="0.7874 0.6399 0.61 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0555 0.0555 0.116" rgba="0.7874 0.6399 0.61 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.92 2.748 0.657" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.213 0.1655 0.057" rgba="0.9532 0.8464 0.587 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.213 0.1655 0.057" rgba="0.9532 0.8464 0.587 1"/>
    </body>
    <body name="ent27" mocap="true" pos="5.0175 4.3163 0.6555" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.0505 0.0505 0.0555" rgba="0.8336 0.9336 0.7923 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.0505 0.0505 0.0555" rgba="0.8336 0.9336 0.7923 1"/>
    </body>
    <body name="ent28" mocap="true" pos="4.7803 0.1802 0.8675" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.165 0.141 0.1175" rgba="0.7579 0.545 0.4497 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.165 0.141 0.1175" rgba="0.7579 0.545 0.4497 1"/>
    </body>
    <body name="ent29" mocap="true" pos="5.1743 3.5 1.2185" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.101 0.0735 0.0185" rgba="0.5594 0.1382 0.1735 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.101 0.0735 0.0185" rgba="0.5594 0.1382 0.1735 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.8197 0.1802 0.7815" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.081 0.081 0.0315" rgba="0.2929 0.4818 0.8901 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.081 0.081 0.0315" rgba="0.2929 0.4818 0.8901 1"/>
    </body>
    <body name="ent31" mocap="true" pos="1.4667 2.748 0.6585" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.2185 0.17 0.0585" rgba="0.9249 0.8672 0.6631 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.2185 0.17 0.0585" rgba="0.9249 0.8672 0.6631 1"/>
    </body>
    <body name="ent32" mocap="true" pos="4.8833 0.99 0.724" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.0595 0.0595 0.124" rgba="0.7914 0.6801 0.5476 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.0595 0.0595 0.124" rgba="0.7914 0.6801 0.5476 1"/>
    </body>
    <body name="ent33" mocap="true" pos="5.0227 3.7597 1.207" euler="0 0 1.5708">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.023 0.023 0.007" rgba="0.7371 0.6234 0.1446 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.023 0.023 0.007" rgba="0.7371 0.6234 0.1446 1"/>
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
    <text name="lacma.room_type" data="bedroom"/>
    <text name="lacma.seed" data="48"/>
    <text name="lacma.size" data="5.25 4.75"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="ArmChair"/>
    <text name="lacma.ent07" data="SideTable"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent02 spot=4"/>
    <text name="lacma.ent16" data="Book on=ent00 spot=1"/>
    <text name="lacma.ent17" data="CellPhone on=ent07 spot=2"/>
    <text name="lacma.ent18" data="Mug on=ent07 spot=3"/>
    <text name="lacma.ent19" data="AlarmClock on=ent07 spot=4"/>
    <text name="lacma.ent20" data="Pencil on=ent04 spot=5"/>
    <text name="lacma.ent21" data="CD on=ent01 spot=0"/>
    <text name="lacma.ent22" data="Book on=ent00 spot=4"/>
    <text name="lacma.ent23" data="AlarmClock on=ent03 spot=2"/>
    <text name="lacma.ent24" data="Pillow on=ent00 spot=5"/>
    <text name="lacma.ent25" data="Statue on=ent00 spot=3"/>
    <text name="lacma.ent26" data="Pillow on=ent00 spot=2"/>
    <text name="lacma.ent27" data="Mug on=ent03 spot=3"/>
    <text name="lacma.ent28" data="Box on=ent01 spot=5"/>
    <text name="lacma.ent29" data="Book on=ent04 spot=3"/>
    <text name="lacma.ent30" data="Bowl on=ent01 spot=4"/>
    <text name="lacma.ent31" data="Pillow on=ent00 spot=0"/>
    <text name="lacma.ent32" data="Statue on=ent07 spot=0"/>
    <text name="lacma.ent33" data="Watch on=ent04 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="4 4 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
