<mujoco model="kitchen_033">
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
    <light name="sun" directional="true" pos="3.25 2.375 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.25 2.375 0" size="0 0 0.05" rgba="0.6705 0.6891 0.6154 1"/>
    <geom name="wall_s" type="box" pos="3.25 -0.05 1.3" size="3.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.8763 0.879 0.8124 1"/>
    <geom name="wall_n" type="box" pos="3.25 4.8 1.3" size="3.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.8763 0.879 0.8124 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.375 1.3" size="0.05 2.375 1.3" contype="0" conaffinity="1" rgba="0.8763 0.879 0.8124 1"/>
    <geom name="wall_e" type="box" pos="6.55 2.375 1.3" size="0.05 2.375 1.3" contype="0" conaffinity="1" rgba="0.8763 0.879 0.8124 1"/>
    <geom name="ceiling" type="box" pos="3.25 2.375 2.65" size="3.35 2.475 0.05" group="1" rgba="0.9201 0.923 0.853 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.65 4.452 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="0.8855 0.298 0.44" rgba="0.8524 0.8193 0.7046 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="0.8855 0.298 0.02" rgba="0.6819 0.6554 0.5637 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="0.8855 0.298 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="6.2335 3.8 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.387 0.2665 0.4" rgba="0.8809 0.8336 0.8481 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2065 0.46" size="0.387 0.06 0.46" rgba="0.7047 0.6669 0.6785 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.387 0.2665 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="6.2085 2.5 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.3765 0.2915 0.45" rgba="0.2029 0.1402 0.2667 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.3465 0.2615 0.01" rgba="0.1623 0.1121 0.2134 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.3765 0.2915 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="4.7 0.2715 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.638 0.2715 0.44" rgba="0.8582 0.8283 0.7783 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.638 0.2715 0.02" rgba="0.6866 0.6626 0.6226 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.638 0.2715 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="4.1 2.75 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.754 0.485 0.025" rgba="0.57 0.2925 0.1793 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.4524 0.291 0.355" rgba="0.456 0.234 0.1434 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.754 0.485 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="6.3145 1.05 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1855 0.1855 0.26" rgba="0.3052 0.272 0.3492 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.167 0.167 0.015" rgba="0.2441 0.2176 0.2793 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1855 0.1855 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="2 0.156 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.401 0.156 0.58" rgba="0.7217 0.5715 0.4063 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.401 0.156 0.02" rgba="0.5774 0.4572 0.325 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.401 0.156 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.3235 2.4 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.3085 0.9" size="0.359 0.015 0.9" rgba="0.8435 0.8866 0.93 1"/>
      <geom name="ent10_left" type="box" pos="-0.344 0 0.9" size="0.015 0.3235 0.9" rgba="0.8435 0.8866 0.93 1"/>
      <geom name="ent10_right" type="box" pos="0.344 0 0.9" size="0.015 0.3235 0.9" rgba="0.8435 0.8866 0.93 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.329 0.2935 0.015" rgba="0.8435 0.8866 0.93 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.329 0.2935 0.015" rgba="0.8435 0.8866 0.93 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.359 0.3235 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.359 0.3235 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="43.3" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.359 0.015 0.9" size="0.359 0.015 0.9" rgba="0.717 0.7536 0.7905 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="5.014 0.221 0.92" euler="0 0 0">
      <geom name="ent11_back" type="box" pos="0 -0.206 0.16" size="0.304 0.015 0.16" rgba="0.1796 0.1554 0.2198 1"/>
      <geom name="ent11_left" type="box" pos="-0.289 0 0.16" size="0.015 0.221 0.16" rgba="0.1796 0.1554 0.2198 1"/>
      <geom name="ent11_right" type="box" pos="0.289 0 0.16" size="0.015 0.221 0.16" rgba="0.1796 0.1554 0.2198 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.274 0.191 0.015" rgba="0.1796 0.1554 0.2198 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.274 0.191 0.015" rgba="0.1796 0.1554 0.2198 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.304 0.221 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.304 0.221 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="42.39" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.304 0.015 0.16" size="0.304 0.015 0.16" rgba="0.1527 0.1321 0.1869 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="0.224 0.4 0" euler="0 0 -1.5708">
      <geom name="ent12_back" type="box" pos="0 -0.209 0.425" size="0.2685 0.015 0.425" rgba="0.5721 0.5517 0.3812 1"/>
      <geom name="ent12_left" type="box" pos="-0.2535 0 0.425" size="0.015 0.224 0.425" rgba="0.5721 0.5517 0.3812 1"/>
      <geom name="ent12_right" type="box" pos="0.2535 0 0.425" size="0.015 0.224 0.425" rgba="0.5721 0.5517 0.3812 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.2385 0.194 0.015" rgba="0.5721 0.5517 0.3812 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.2385 0.194 0.015" rgba="0.5721 0.5517 0.3812 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.2685 0.224 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.2685 0.224 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="41.88" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.2685 0.015 0.425" size="0.2685 0.015 0.425" rgba="0.4863 0.4689 0.324 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="0.224 1.7 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.209 0.35" size="0.2465 0.015 0.35" rgba="0.6041 0.4301 0.2551 1"/>
      <geom name="ent13_left" type="box" pos="-0.2315 0 0.35" size="0.015 0.224 0.35" rgba="0.6041 0.4301 0.2551 1"/>
      <geom name="ent13_right" type="box" pos="0.2315 0 0.35" size="0.015 0.224 0.35" rgba="0.6041 0.4301 0.2551 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2165 0.194 0.015" rgba="0.6041 0.4301 0.2551 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2165 0.194 0.015" rgba="0.6041 0.4301 0.2551 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2465 0.224 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.239 0.35" size="0.2465 0.015 0.35" rgba="0.5135 0.3656 0.2169 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.1865 0.194 0.015" rgba="0.4229 0.3011 0.1786 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="1.4 4.465 0" euler="0 0 3.1416">
      <geom name="ent14_back" type="box" pos="0 -0.27 0.35" size="0.3135 0.015 0.35" rgba="0.5045 0.4004 0.3256 1"/>
      <geom name="ent14_left" type="box" pos="-0.2985 0 0.35" size="0.015 0.285 0.35" rgba="0.5045 0.4004 0.3256 1"/>
      <geom name="ent14_right" type="box" pos="0.2985 0 0.35" size="0.015 0.285 0.35" rgba="0.5045 0.4004 0.3256 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.2835 0.255 0.015" rgba="0.5045 0.4004 0.3256 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.2835 0.255 0.015" rgba="0.5045 0.4004 0.3256 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.3135 0.285 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.3 0.35" size="0.3135 0.015 0.35" rgba="0.4288 0.3404 0.2768 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.2535 0.255 0.015" rgba="0.3531 0.2803 0.2279 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="6.2767 4.058 0.9515" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0405 0.101 0.1515" rgba="0.6877 0.767 0.7593 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0405 0.101 0.1515" rgba="0.6877 0.767 0.7593 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.65 4.303 0.9575" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.0375 0.0375 0.0375" rgba="0.8558 0.1539 0.0341 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.0375 0.0375 0.0375" rgba="0.8558 0.1539 0.0341 1"/>
    </body>
    <body name="ent17" mocap="true" pos="4.6027 2.5075 0.797" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.0945 0.0945 0.037" rgba="0.224 0.4754 0.9084 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.0945 0.0945 0.037" rgba="0.224 0.4754 0.9084 1"/>
    </body>
    <body name="ent18" mocap="true" pos="4.6027 2.9925 0.8145" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0495 0.0495 0.0545" rgba="0.8936 0.8847 0.7921 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0495 0.0495 0.0545" rgba="0.8936 0.8847 0.7921 1"/>
    </body>
    <body name="ent19" mocap="true" pos="4.1 2.5075 0.77" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.1525 0.0205 0.01" rgba="0.705 0.7242 0.8097 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.1525 0.0205 0.01" rgba="0.705 0.7242 0.8097 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.2403 4.303 0.952" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0455 0.032 0.032" rgba="0.5706 0.512 0.2145 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0455 0.032 0.032" rgba="0.5706 0.512 0.2145 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.0597 4.601 0.9335" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.1145 0.1145 0.0135" rgba="0.9071 0.8917 0.8781 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.1145 0.1145 0.0135" rgba="0.9071 0.8917 0.8781 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.5973 2.9925 0.788" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.023 0.023 0.028" rgba="0.9552 0.9226 0.9151 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.023 0.023 0.028" rgba="0.9552 0.9226 0.9151 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.1767 2.4 0.923" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0835 0.0835 0.073" rgba="0.3218 0.7089 0.3153 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0835 0.0835 0.073" rgba="0.3218 0.7089 0.3153 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.65 4.601 1.0145" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0365 0.0365 0.0945" rgba="0.3658 0.6278 0.4265 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0365 0.0365 0.0945" rgba="0.3658 0.6278 0.4265 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.2673 0.234 1.257" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.038 0.038 0.057" rgba="0.648 0.8469 0.98 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.038 0.038 0.057" rgba="0.648 0.8469 0.98 1"/>
    </body>
    <body name="ent26" mocap="true" pos="4.1 2.9925 0.7745" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.119 0.119 0.0145" rgba="0.9333 0.98 0.8771 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.119 0.119 0.0145" rgba="0.9333 0.98 0.8771 1"/>
    </body>
    <body name="ent27" mocap="true" pos="4.2747 0.4072 0.931" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.093 0.022 0.011" rgba="0.7977 0.8232 0.803 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.093 0.022 0.011" rgba="0.7977 0.8232 0.803 1"/>
    </body>
    <body name="ent28" mocap="true" pos="3.2403 4.601 0.9275" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.099 0.015 0.0075" rgba="0.7588 0.8583 0.8579 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.099 0.015 0.0075" rgba="0.7588 0.8583 0.8579 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2 0.078 1.232" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.161 0.043 0.032" rgba="0.2956 0.3642 0.3624 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.161 0.043 0.032" rgba="0.2956 0.3642 0.3624 1"/>
    </body>
    <body name="ent30" mocap="true" pos="1.7327 0.234 1.233" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.038 0.038 0.033" rgba="0.8606 0.2174 0.1716 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.038 0.038 0.033" rgba="0.8606 0.2174 0.1716 1"/>
    </body>
    <body name="ent31" mocap="true" pos="2.0597 4.303 1.0305" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.1005 0.0805 0.1105" rgba="0.5203 0.5856 0.7182 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.1005 0.0805 0.1105" rgba="0.5203 0.5856 0.7182 1"/>
    </body>
    <body name="ent32" mocap="true" pos="6.3393 2.5 1.0275" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.0975 0.078 0.1075" rgba="0.5621 0.6799 0.6931 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.0975 0.078 0.1075" rgba="0.5621 0.6799 0.6931 1"/>
    </body>
    <body name="ent33" mocap="true" pos="2.2673 0.078 1.21" euler="0 0 0">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.087 0.0205 0.01" rgba="0.6954 0.7879 0.751 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.087 0.0205 0.01" rgba="0.6954 0.7879 0.751 1"/>
    </body>
    <body name="ent34" mocap="true" pos="0.4703 2.6193 0.914" euler="0 0 -1.5708">
      <geom name="ent34_box" type="box" pos="0 0 -50" size="0.073 0.073 0.064" rgba="0.4742 0.7745 0.3213 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 0" size="0.073 0.073 0.064" rgba="0.4742 0.7745 0.3213 1"/>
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
    <text name="lacma.seed" data="33"/>
    <text name="lacma.size" data="6.5 4.75"/>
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
    <text name="lacma.ent15" data="Faucet on=ent01 spot=5"/>
    <text name="lacma.ent16" data="Apple on=ent00 spot=0"/>
    <text name="lacma.ent17" data="Bowl on=ent04 spot=5"/>
    <text name="lacma.ent18" data="Mug on=ent04 spot=2"/>
    <text name="lacma.ent19" data="Knife on=ent04 spot=3"/>
    <text name="lacma.ent20" data="Potato on=ent00 spot=1"/>
    <text name="lacma.ent21" data="Plate on=ent00 spot=5"/>
    <text name="lacma.ent22" data="Egg on=ent04 spot=1"/>
    <text name="lacma.ent23" data="Lettuce on=ent10 spot=3"/>
    <text name="lacma.ent24" data="SoapBottle on=ent00 spot=3"/>
    <text name="lacma.ent25" data="Cup on=ent06 spot=2"/>
    <text name="lacma.ent26" data="Plate on=ent04 spot=0"/>
    <text name="lacma.ent27" data="Spoon on=ent03 spot=1"/>
    <text name="lacma.ent28" data="ButterKnife on=ent00 spot=4"/>
    <text name="lacma.ent29" data="Ladle on=ent06 spot=3"/>
    <text name="lacma.ent30" data="Tomato on=ent06 spot=1"/>
    <text name="lacma.ent31" data="Kettle on=ent00 spot=2"/>
    <text name="lacma.ent32" data="Kettle on=ent02 spot=3"/>
    <text name="lacma.ent33" data="Spoon on=ent06 spot=5"/>
    <text name="lacma.ent34" data="Lettuce on=ent10 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.5 3 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
