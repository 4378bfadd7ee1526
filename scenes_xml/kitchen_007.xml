<mujoco model="kitchen_007">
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
    <light name="sun" directional="true" pos="2.5 2.75 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.5 2.75 0" size="0 0 0.05" rgba="0.6718 0.6642 0.5813 1"/>
    <geom name="wall_s" type="box" pos="2.5 -0.05 1.3" size="2.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8774 0.8212 0.8446 1"/>
    <geom name="wall_n" type="box" pos="2.5 5.55 1.3" size="2.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8774 0.8212 0.8446 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.75 1.3" size="0.05 2.75 1.3" contype="0" conaffinity="1" rgba="0.8774 0.8212 0.8446 1"/>
    <geom name="wall_e" type="box" pos="5.05 2.75 1.3" size="0.05 2.75 1.3" contype="0" conaffinity="1" rgba="0.8774 0.8212 0.8446 1"/>
    <geom name="ceiling" type="box" pos="2.5 2.75 2.65" size="2.6 2.85 0.05" group="1" rgba="0.9212 0.8623 0.8868 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.2845 3.8 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="1.073 0.2845 0.44" rgba="0.7797 0.8286 0.7042 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="1.073 0.2845 0.02" rgba="0.6237 0.6629 0.5634 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="1.073 0.2845 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.8 5.229 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.3935 0.271 0.4" rgba="0.8319 0.9166 0.8667 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.211 0.46" size="0.3935 0.06 0.46" rgba="0.6655 0.7333 0.6933 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.3935 0.271 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="4.706 4.45 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.46" size="0.3795 0.294 0.46" rgba="0.1692 0.2245 0.1487 1"/>
      <geom name="ent02_v1" type="box" pos="0 0.05 0.93" size="0.2656 0.1764 0.01" rgba="0.1354 0.1796 0.119 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.3795 0.294 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="3.65 0.3535 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.0295 0.3535 0.44" rgba="0.7453 0.8368 0.6806 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.0295 0.3535 0.02" rgba="0.5962 0.6694 0.5445 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.0295 0.3535 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.8 2.35 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.636 0.409 0.025" rgba="0.5423 0.4381 0.1609 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.3816 0.2454 0.355" rgba="0.4338 0.3505 0.1287 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.636 0.409 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="2.85 5.307 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.193 0.193 0.26" rgba="0.259 0.3804 0.3323 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1737 0.1737 0.015" rgba="0.2072 0.3043 0.2659 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.193 0.193 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="4.05 5.319 0" euler="0 0 3.1416">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.465 0.181 0.58" rgba="0.595 0.5572 0.4195 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.465 0.181 0.02" rgba="0.476 0.4458 0.3356 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.465 0.181 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.391 1.95 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.376 0.9" size="0.4345 0.015 0.9" rgba="0.8866 0.977 0.9086 1"/>
      <geom name="ent10_left" type="box" pos="-0.4195 0 0.9" size="0.015 0.391 0.9" rgba="0.8866 0.977 0.9086 1"/>
      <geom name="ent10_right" type="box" pos="0.4195 0 0.9" size="0.015 0.391 0.9" rgba="0.8866 0.977 0.9086 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.4045 0.361 0.015" rgba="0.8866 0.977 0.9086 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.4045 0.361 0.015" rgba="0.8866 0.977 0.9086 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.4345 0.391 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.4345 0.391 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.4345 0.015 0.9" size="0.4345 0.015 0.9" rgba="0.7536 0.8305 0.7723 1"/>
      </body>
    </body>
    <body name="ent11" pos="0.198 3.019 0.92" euler="0 0 -1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.183 0.16" size="0.272 0.015 0.16" rgba="0.1727 0.1479 0.1655 1"/>
      <geom name="ent11_left" type="box" pos="-0.257 0 0.16" size="0.015 0.198 0.16" rgba="0.1727 0.1479 0.1655 1"/>
      <geom name="ent11_right" type="box" pos="0.257 0 0.16" size="0.015 0.198 0.16" rgba="0.1727 0.1479 0.1655 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.242 0.168 0.015" rgba="0.1727 0.1479 0.1655 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.242 0.168 0.015" rgba="0.1727 0.1479 0.1655 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.272 0.198 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.272 0.198 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.272 0.015 0.16" size="0.272 0.015 0.16" rgba="0.1468 0.1257 0.1407 1"/>
      </body>
    </body>
    <body name="ent12" pos="2.15 5.2665 0" euler="0 0 3.1416">
      <geom name="ent12_back" type="box" pos="0 -0.2185 0.425" size="0.2805 0.015 0.425" rgba="0.6134 0.5475 0.3464 1"/>
      <geom name="ent12_left" type="box" pos="-0.2655 0 0.425" size="0.015 0.2335 0.425" rgba="0.6134 0.5475 0.3464 1"/>
      <geom name="ent12_right" type="box" pos="0.2655 0 0.425" size="0.015 0.2335 0.425" rgba="0.6134 0.5475 0.3464 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.2505 0.2035 0.015" rgba="0.6134 0.5475 0.3464 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.2505 0.2035 0.015" rgba="0.6134 0.5475 0.3464 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.2805 0.2335 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.2805 0.2335 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.2805 0.015 0.425" size="0.2805 0.015 0.425" rgba="0.5214 0.4653 0.2944 1"/>
      </body>
    </body>
    <body name="ent13" pos="4.738 1.95 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.247 0.35" size="0.2885 0.015 0.35" rgba="0.6226 0.4001 0.3107 1"/>
      <geom name="ent13_left" type="box" pos="-0.2735 0 0.35" size="0.015 0.262 0.35" rgba="0.6226 0.4001 0.3107 1"/>
      <geom name="ent13_right" type="box" pos="0.2735 0 0.35" size="0.015 0.262 0.35" rgba="0.6226 0.4001 0.3107 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2585 0.232 0.015" rgba="0.6226 0.4001 0.3107 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2585 0.232 0.015" rgba="0.6226 0.4001 0.3107 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2885 0.262 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.277 0.35" size="0.2885 0.015 0.35" rgba="0.5292 0.3401 0.2641 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2285 0.232 0.015" rgba="0.4358 0.2801 0.2175 1"/>
      </body>
    </body>
    <body name="ent14" pos="2.15 0.2355 0" euler="0 0 0">
      <geom name="ent14_back" type="box" pos="0 -0.2205 0.35" size="0.259 0.015 0.35" rgba="0.5648 0.4708 0.2271 1"/>
      <geom name="ent14_left" type="box" pos="-0.244 0 0.35" size="0.015 0.2355 0.35" rgba="0.5648 0.4708 0.2271 1"/>
      <geom name="ent14_right" type="box" pos="0.244 0 0.35" size="0.015 0.2355 0.35" rgba="0.5648 0.4708 0.2271 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.229 0.2055 0.015" rgba="0.5648 0.4708 0.2271 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.229 0.2055 0.015" rgba="0.5648 0.4708 0.2271 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.259 0.2355 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.2505 0.35" size="0.259 0.015 0.35" rgba="0.4801 0.4002 0.1931 1"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.199 0.2055 0.015" rgba="0.3953 0.3296 0.159 1"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="0.5265 5.38 0.9635" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0435 0.109 0.1635" rgba="0.8208 0.8119 0.7624 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0435 0.109 0.1635" rgba="0.8208 0.8119 0.7624 1"/>
    </body>
    <body name="ent16" mocap="true" pos="4.5595 0.587 0.9635" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.0435 0.0435 0.0435" rgba="0.7755 0.1792 0.0617 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.0435 0.0435 0.0435" rgba="0.7755 0.1792 0.0617 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.449 3.8 0.9545" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.0885 0.0885 0.0345" rgba="0.3348 0.5581 0.8092 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.0885 0.0885 0.0345" rgba="0.3348 0.5581 0.8092 1"/>
    </body>
    <body name="ent18" mocap="true" pos="4.05 5.258 1.26" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0545 0.0545 0.06" rgba="0.9398 0.9307 0.8838 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0545 0.0545 0.06" rgba="0.9398 0.9307 0.8838 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.12 4.753 0.9295" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.1425 0.019 0.0095" rgba="0.7705 0.6203 0.7865 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.1425 0.019 0.0095" rgba="0.7705 0.6203 0.7865 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.705 5.258 1.233" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.047 0.033 0.033" rgba="0.5479 0.3895 0.2244 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.047 0.033 0.033" rgba="0.5479 0.3895 0.2244 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.705 5.38 1.2145" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.12 0.12 0.0145" rgba="0.9384 0.9037 0.8888 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.12 0.12 0.0145" rgba="0.9384 0.9037 0.8888 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.12 3.8 0.9485" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0235 0.0235 0.0285" rgba="0.8927 0.9716 0.7763 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0235 0.0235 0.0285" rgba="0.8927 0.9716 0.7763 1"/>
    </body>
    <body name="ent23" mocap="true" pos="4.88 4.1905 0.9685" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.1435 0.1435 0.0285" rgba="0.1112 0.1293 0.1856 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.1435 0.1435 0.0285" rgba="0.1112 0.1293 0.1856 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.2805 5.183 0.063" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0855 0.0855 0.033" rgba="0.3502 0.496 0.9172 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0855 0.0855 0.033" rgba="0.3502 0.496 0.9172 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.511 2.35 0.776" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.133 0.133 0.016" rgba="0.8938 0.98 0.9523 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.133 0.133 0.016" rgba="0.8938 0.98 0.9523 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.65 0.587 0.969" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0245 0.0245 0.049" rgba="0.0915 0.0797 0.1468 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0245 0.0245 0.049" rgba="0.0915 0.0797 0.1468 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.511 2.866 0.817" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.119 0.057 0.057" rgba="0.9191 0.6778 0.3073 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.119 0.057 0.057" rgba="0.9191 0.6778 0.3073 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.7405 0.12 0.929" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.083 0.014 0.009" rgba="0.7427 0.642 0.7431 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.083 0.014 0.009" rgba="0.7427 0.642 0.7431 1"/>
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
    <text name="lacma.room_type" data="kitchen"/>
    <text name="lacma.seed" data="7"/>
    <text name="lacma.size" data="5 5.5"/>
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
    <text name="lacma.ent16" data="Apple on=ent03 spot=2"/>
    <text name="lacma.ent17" data="Bowl on=ent00 spot=0"/>
    <text name="lacma.ent18" data="Mug on=ent06 spot=0"/>
    <text name="lacma.ent19" data="Knife on=ent00 spot=4"/>
    <text name="lacma.ent20" data="Potato on=ent06 spot=2"/>
    <text name="lacma.ent21" data="Plate on=ent06 spot=5"/>
    <text name="lacma.ent22" data="Egg on=ent00 spot=3"/>
    <text name="lacma.ent23" data="Pan on=ent02 spot=4"/>
    <text name="lacma.ent24" data="Bowl on=ent12 spot=1"/>
    <text name="lacma.ent25" data="Plate on=ent04 spot=0"/>
    <text name="lacma.ent26" data="PepperShaker on=ent03 spot=0"/>
    <text name="lacma.ent27" data="Bread on=ent04 spot=2"/>
    <text name="lacma.ent28" data="Fork on=ent03 spot=4"/>
  </custom>
  <keyframe>
    <key name="start" qpos="3.25 5 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
