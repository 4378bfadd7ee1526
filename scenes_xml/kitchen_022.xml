<mujoco model="kitchen_022">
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
    <light name="sun" directional="true" pos="2.375 3.125 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.375 3.125 0" size="0 0 0.05" rgba="0.6875 0.6928 0.6115 1"/>
    <geom name="wall_s" type="box" pos="2.375 -0.05 1.3" size="2.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.8325 0.8534 0.7567 1"/>
    <geom name="wall_n" type="box" pos="2.375 6.3 1.3" size="2.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.8325 0.8534 0.7567 1"/>
    <geom name="wall_w" type="box" pos="-0.05 3.125 1.3" size="0.05 3.125 1.3" contype="0" conaffinity="1" rgba="0.8325 0.8534 0.7567 1"/>
    <geom name="wall_e" type="box" pos="4.8 3.125 1.3" size="0.05 3.125 1.3" contype="0" conaffinity="1" rgba="0.8325 0.8534 0.7567 1"/>
    <geom name="ceiling" type="box" pos="2.375 3.125 2.65" size="2.475 3.225 0.05" group="1" rgba="0.8742 0.8961 0.7946 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.2785 3.65 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="0.662 0.2785 0.44" rgba="0.8042 0.7335 0.7617 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="0.662 0.2785 0.02" rgba="0.6434 0.5868 0.6094 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="0.662 0.2785 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="1.95 0.2995 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4345 0.2995 0.4" rgba="0.8041 0.8472 0.8881 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2395 0.46" size="0.4345 0.06 0.46" rgba="0.6433 0.6777 0.7105 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4345 0.2995 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3.15 5.9095 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.4395 0.3405 0.45" rgba="0.1573 0.1366 0.239 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.4095 0.3105 0.01" rgba="0.1258 0.1093 0.1912 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.4395 0.3405 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="4.439 2.8 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.23 0.311 0.44" rgba="0.729 0.7405 0.7695 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.23 0.311 0.02" rgba="0.5832 0.5924 0.6156 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.23 0.311 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.05 4.05 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.6785 0.436 0.025" rgba="0.5156 0.3685 0.2064 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.4071 0.2616 0.355" rgba="0.4125 0.2948 0.1651 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.6785 0.436 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.1915 1.15 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1915 0.1915 0.26" rgba="0.33 0.2752 0.3439 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1724 0.1724 0.015" rgba="0.264 0.2202 0.2751 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1915 0.1915 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="3.6 0.15 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.3865 0.15 0.58" rgba="0.7207 0.5558 0.4615 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.3865 0.15 0.02" rgba="0.5765 0.4446 0.3692 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.3865 0.15 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.3325 1.9 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.3175 0.9" size="0.3695 0.015 0.9" rgba="0.9576 0.9461 0.8852 1"/>
      <geom name="ent10_left" type="box" pos="-0.3545 0 0.9" size="0.015 0.3325 0.9" rgba="0.9576 0.9461 0.8852 1"/>
      <geom name="ent10_right" type="box" pos="0.3545 0 0.9" size="0.015 0.3325 0.9" rgba="0.9576 0.9461 0.8852 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.3395 0.3025 0.015" rgba="0.9576 0.9461 0.8852 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.3395 0.3025 0.015" rgba="0.9576 0.9461 0.8852 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.3695 0.3325 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3695 0.3325 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="43.49" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3695 0.015 0.9" size="0.3695 0.015 0.9" rgba="0.814 0.8042 0.7524 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="0.219 3.309 0.92" euler="0 0 -1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.204 0.16" size="0.301 0.015 0.16" rgba="0.2172 0.1428 0.1645 1"/>
      <geom name="ent11_left" type="box" pos="-0.286 0 0.16" size="0.015 0.219 0.16" rgba="0.2172 0.1428 0.1645 1"/>
      <geom name="ent11_right" type="box" pos="0.286 0 0.16" size="0.015 0.219 0.16" rgba="0.2172 0.1428 0.1645 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.271 0.189 0.015" rgba="0.2172 0.1428 0.1645 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.271 0.189 0.015" rgba="0.2172 0.1428 0.1645 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.301 0.219 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.301 0.219 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="42.35" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.301 0.015 0.16" size="0.301 0.015 0.16" rgba="0.1846 0.1214 0.1398 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="0.95 0.2505 0" euler="0 0 0">
      <geom name="ent12_back" type="box" pos="0 -0.2355 0.425" size="0.3005 0.015 0.425" rgba="0.5963 0.4468 0.3944 1"/>
      <geom name="ent12_left" type="box" pos="-0.2855 0 0.425" size="0.015 0.2505 0.425" rgba="0.5963 0.4468 0.3944 1"/>
      <geom name="ent12_right" type="box" pos="0.2855 0 0.425" size="0.015 0.2505 0.425" rgba="0.5963 0.4468 0.3944 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.2705 0.2205 0.015" rgba="0.5963 0.4468 0.3944 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.2705 0.2205 0.015" rgba="0.5963 0.4468 0.3944 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.3005 0.2505 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.3005 0.2505 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="42.34" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.3005 0.015 0.425" size="0.3005 0.015 0.425" rgba="0.5068 0.3798 0.3353 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="4.474 5.05 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.261 0.35" size="0.3035 0.015 0.35" rgba="0.4872 0.4844 0.2255 1"/>
      <geom name="ent13_left" type="box" pos="-0.2885 0 0.35" size="0.015 0.276 0.35" rgba="0.4872 0.4844 0.2255 1"/>
      <geom name="ent13_right" type="box" pos="0.2885 0 0.35" size="0.015 0.276 0.35" rgba="0.4872 0.4844 0.2255 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2735 0.246 0.015" rgba="0.4872 0.4844 0.2255 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2735 0.246 0.015" rgba="0.4872 0.4844 0.2255 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.3035 0.276 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.291 0.35" size="0.3035 0.015 0.35" rgba="0.4141 0.4118 0.1917 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2435 0.246 0.015" rgba="0.3411 0.3391 0.1579 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="0.2745 5.75 0" euler="0 0 -1.5708">
      <geom name="ent14_back" type="box" pos="0 -0.2595 0.35" size="0.302 0.015 0.35" rgba="0.5397 0.4006 0.3307 1"/>
      <geom name="ent14_left" type="box" pos="-0.287 0 0.35" size="0.015 0.2745 0.35" rgba="0.5397 0.4006 0.3307 1"/>
      <geom name="ent14_right" type="box" pos="0.287 0 0.35" size="0.015 0.2745 0.35" rgba="0.5397 0.4006 0.3307 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.272 0.2445 0.015" rgba="0.5397 0.4006 0.3307 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.272 0.2445 0.015" rgba="0.5397 0.4006 0.3307 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.302 0.2745 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.2895 0.35" size="0.302 0.015 0.35" rgba="0.4587 0.3405 0.2811 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.242 0.2445 0.015" rgba="0.3778 0.2804 0.2315 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="1.6603 0.4792 0.9635" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0435 0.109 0.1635" rgba="0.7795 0.6892 0.7396 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0435 0.109 0.1635" rgba="0.7795 0.6892 0.7396 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.3423 0.225 1.237" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.037 0.037 0.037" rgba="0.7693 0.1542 0.0794 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.037" rgba="0.7693 0.1542 0.0794 1"/>
    </body>
    <body name="ent17" mocap="true" pos="4.439 2.595 0.9575" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.0965 0.0965 0.0375" rgba="0.3587 0.5008 0.8629 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.0965 0.0965 0.0375" rgba="0.3587 0.5008 0.8629 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.95 0.1402 0.083" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.048 0.048 0.053" rgba="0.9135 0.8852 0.7704 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.048 0.048 0.053" rgba="0.9135 0.8852 0.7704 1"/>
    </body>
    <body name="ent19" mocap="true" pos="4.439 1.775 0.931" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.1615 0.0215 0.011" rgba="0.6876 0.7244 0.739 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.1615 0.0215 0.011" rgba="0.6876 0.7244 0.739 1"/>
    </body>
    <body name="ent20" mocap="true" pos="4.439 3.005 0.9565" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.052 0.0365 0.0365" rgba="0.5657 0.4568 0.1846 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.052 0.0365 0.0365" rgba="0.5657 0.4568 0.1846 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.1393 4.0913 0.9345" euler="0 0 -1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.12 0.12 0.0145" rgba="0.9608 0.98 0.98 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.12 0.12 0.0145" rgba="0.9608 0.98 0.98 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.4838 2.1263 0.8805" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0255 0.0255 0.0305" rgba="0.8742 0.98 0.7993 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0255 0.0255 0.0305" rgba="0.8742 0.98 0.7993 1"/>
    </body>
    <body name="ent23" mocap="true" pos="4.439 2.185 1.0175" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.038 0.038 0.0975" rgba="0.4678 0.7622 0.4277 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.038 0.038 0.0975" rgba="0.4678 0.7622 0.4277 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.4177 4.0913 0.9725" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0265 0.0265 0.0525" rgba="0.1549 0.069 0.05 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0265 0.0265 0.0525" rgba="0.1549 0.069 0.05 1"/>
    </body>
    <body name="ent25" mocap="true" pos="4.439 3.825 0.9305" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0925 0.0155 0.0105" rgba="0.7304 0.7448 0.7431 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0925 0.0155 0.0105" rgba="0.7304 0.7448 0.7431 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.4375 5.629 0.099" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.078 0.0185 0.009" rgba="0.7051 0.7002 0.8762 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.078 0.0185 0.009" rgba="0.7051 0.7002 0.8762 1"/>
    </body>
    <body name="ent27" mocap="true" pos="3.6 0.075 1.351" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0405 0.0405 0.151" rgba="0.1232 0.3603 0.1568 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0405 0.0405 0.151" rgba="0.1232 0.3603 0.1568 1"/>
    </body>
    <body name="ent28" mocap="true" pos="1.5977 3.832 0.7675" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.102 0.0155 0.0075" rgba="0.7956 0.7482 0.7573 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.102 0.0155 0.0075" rgba="0.7956 0.7482 0.7573 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2.05 3.832 0.775" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.124 0.124 0.015" rgba="0.98 0.9403 0.98 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.124 0.124 0.015" rgba="0.98 0.9403 0.98 1"/>
    </body>
    <body name="ent30" mocap="true" pos="2.5023 3.832 0.77" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.153 0.0205 0.01" rgba="0.7446 0.6365 0.738 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.153 0.0205 0.01" rgba="0.7446 0.6365 0.738 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.7697 0.3608 0.0625" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.083 0.083 0.0325" rgba="0.2452 0.4626 0.8526 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.083 0.083 0.0325" rgba="0.2452 0.4626 0.8526 1"/>
    </body>
    <body name="ent32" mocap="true" pos="3.15 5.7543 0.9495" euler="0 0 3.1416">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.1485 0.1485 0.0295" rgba="0.1683 0.1612 0.1396 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.1485 0.1485 0.0295" rgba="0.1683 0.1612 0.1396 1"/>
    </body>
    <body name="ent33" mocap="true" pos="3.6 0.225 1.21" euler="0 0 0">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.092 0.0155 0.01" rgba="0.7639 0.7071 0.7198 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.092 0.0155 0.01" rgba="0.7639 0.7071 0.7198 1"/>
    </body>
    <body name="ent34" mocap="true" pos="3.15 6.0647 1.018" euler="0 0 3.1416">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.142 0.142 0.098" rgba="0.5426 0.5335 0.532 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.142 0.142 0.098" rgba="0.5426 0.5335 0.532 1"/>
    </body>
    <body name="ent35" mocap="true" pos="3.3423 0.075 1.259" euler="0 0 0">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.123 0.059 0.059" rgba="0.7719 0.5968 0.3573 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.123 0.059 0.059" rgba="0.7719 0.5968 0.3573 1"/>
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
    <text name="lacma.seed" data="22"/>
    <text name="lacma.size" data="4.75 6.25"/>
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
    <text name="lacma.ent15" data="Faucet on=ent01 spot=1"/>
    <text name="lacma.ent16" data="Apple on=ent06 spot=1"/>
    <text name="lacma.ent17" data="Bowl on=ent03 spot=0"/>
    <text name="lacma.ent18" data="Mug on=ent12 spot=3"/>
    <text name="lacma.ent19" data="Knife on=ent03 spot=4"/>
    <text name="lacma.ent20" data="Potato on=ent03 spot=1"/>
    <text name="lacma.ent21" data="Plate on=ent00 spot=4"/>
    <text name="lacma.ent22" data="Egg on=ent10 spot=1"/>
    <text name="lacma.ent23" data="SoapBottle on=ent03 spot=2"/>
    <text name="lacma.ent24" data="PepperShaker on=ent00 spot=1"/>
    <text name="lacma.ent25" data="Fork on=ent03 spot=5"/>
    <text name="lacma.ent26" data="Spoon on=ent14 spot=1"/>
    <text name="lacma.ent27" data="WineBottle on=ent06 spot=3"/>
    <text name="lacma.ent28" data="ButterKnife on=ent04 spot=4"/>
    <text name="lacma.ent29" data="Plate on=ent04 spot=3"/>
    <text name="lacma.ent30" data="Knife on=ent04 spot=5"/>
    <text name="lacma.ent31" data="Bowl on=ent12 spot=1"/>
    <text name="lacma.ent32" data="Pan on=ent02 spot=0"/>
    <text name="lacma.ent33" data="Fork on=ent06 spot=0"/>
    <text name="lacma.ent34" data="Pot on=ent02 spot=3"/>
    <text name="lacma.ent35" data="Bread on=ent06 spot=4"/>
  </custom>
  <keyframe>
    <key name="start" qpos="3.25 5 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
