<mujoco model="living_room_006">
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
    <light name="sun" directional="true" pos="3.75 2.5 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.75 2.5 0" size="0 0 0.05" rgba="0.5452 0.3714 0.2663 1"/>
    <geom name="wall_s" type="box" pos="3.75 -0.05 1.3" size="3.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8479 0.89 0.7928 1"/>
    <geom name="wall_n" type="box" pos="3.75 5.05 1.3" size="3.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8479 0.89 0.7928 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.5 1.3" size="0.05 2.5 1.3" contype="0" conaffinity="1" rgba="0.8479 0.89 0.7928 1"/>
    <geom name="wall_e" type="box" pos="7.55 2.5 1.3" size="0.05 2.5 1.3" contype="0" conaffinity="1" rgba="0.8479 0.89 0.7928 1"/>
    <geom name="ceiling" type="box" pos="3.75 2.5 2.65" size="3.85 2.6 0.05" group="1" rgba="0.8903 0.9345 0.8324 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="5.1 0.471 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="1.046 0.371 0.225" rgba="0.3077 0.3291 0.636 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.371 0.4" size="1.046 0.1 0.4" rgba="0.2462 0.2633 0.5088 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="1.046 0.471 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.224 3.5 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.697 0.224 0.255" rgba="0.183 0.2074 0.2512 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.697 0.224 0.02" rgba="0.1464 0.166 0.2009 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.697 0.224 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.55 3 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.465 0.279 0.025" rgba="0.5188 0.2557 0.2399 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.279 0.1674 0.2" rgba="0.415 0.2046 0.1919 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.465 0.279 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.228 1.15 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.228 0.228 0.025" rgba="0.6301 0.4188 0.2585 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1368 0.1368 0.275" rgba="0.5041 0.335 0.2068 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.228 0.228 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.5 0.4615 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0.1 0.225" size="0.4615 0.3615 0.225" rgba="0.6011 0.3065 0.2842 1"/>
      <geom name="ent04_v1" type="box" pos="0 -0.3615 0.4" size="0.4615 0.1 0.4" rgba="0.4809 0.2452 0.2274 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.4" size="0.4615 0.4615 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="7.3265 2.1 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.58" size="0.446 0.1735 0.58" rgba="0.7226 0.61 0.4441 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.18" size="0.446 0.1735 0.02" rgba="0.5781 0.488 0.3553 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.6" size="0.446 0.1735 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="2.95 4.758 0" euler="0 0 3.1416">
      <geom name="ent06_v0" type="box" pos="0 0 0.43" size="0.5325 0.242 0.43" rgba="0.3972 0.2302 0.1656 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.88" size="0.5325 0.242 0.02" rgba="0.3177 0.1842 0.1325 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.45" size="0.5325 0.242 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="7.25 4.8275 0" euler="0 0 3.1416">
      <geom name="ent07_v0" type="box" pos="0 0 0.26" size="0.1725 0.1725 0.26" rgba="0.3335 0.2809 0.296 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.535" size="0.1552 0.1552 0.015" rgba="0.2668 0.2247 0.2368 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.275" size="0.1725 0.1725 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent08" pos="1.6 0.2215 0" euler="0 0 0">
      <geom name="ent08_v0" type="box" pos="0 0 0.575" size="0.2215 0.2215 0.025" rgba="0.6593 0.5039 0.3323 1"/>
      <geom name="ent08_v1" type="box" pos="0 0 0.275" size="0.1329 0.1329 0.275" rgba="0.5275 0.4031 0.2658 1"/>
      <geom name="ent08_col" type="box" pos="0 0 0.3" size="0.2215 0.2215 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent09" pos="0 0 -50" euler="0 0 0">
      <geom name="ent09_v0" type="box" pos="0 0 0.13" size="0.15 0.15 0.13" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent09_v1" type="box" pos="0 0 0.28" size="0.15 0.15 0.02" rgba="0.4 0.4 0.4 1"/>
      <geom name="ent09_col" type="box" pos="0 0 0.15" size="0.15 0.15 0.15" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent10" pos="1.35 4.7185 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.2665 0.425" size="0.338 0.015 0.425" rgba="0.5524 0.4377 0.2991 1"/>
      <geom name="ent10_left" type="box" pos="-0.323 0 0.425" size="0.015 0.2815 0.425" rgba="0.5524 0.4377 0.2991 1"/>
      <geom name="ent10_right" type="box" pos="0.323 0 0.425" size="0.015 0.2815 0.425" rgba="0.5524 0.4377 0.2991 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.308 0.2515 0.015" rgba="0.5524 0.4377 0.2991 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.308 0.2515 0.015" rgba="0.5524 0.4377 0.2991 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.338 0.2815 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.338 0.2815 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.94" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.338 0.015 0.425" size="0.338 0.015 0.425" rgba="0.4696 0.372 0.2542 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="7.2605 1.15 0" euler="0 0 1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.2245 0.275" size="0.2395 0.015 0.275" rgba="0.3164 0.395 0.4694 1"/>
      <geom name="ent11_left" type="box" pos="-0.2245 0 0.275" size="0.015 0.2395 0.275" rgba="0.3164 0.395 0.4694 1"/>
      <geom name="ent11_right" type="box" pos="0.2245 0 0.275" size="0.015 0.2395 0.275" rgba="0.3164 0.395 0.4694 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.535" size="0.2095 0.2095 0.015" rgba="0.3164 0.395 0.4694 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2095 0.2095 0.015" rgba="0.3164 0.395 0.4694 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.275" size="0.2395 0.2395 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2395 0.2395 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.5" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2395 0.015 0.275" size="0.2395 0.015 0.275" rgba="0.269 0.3357 0.399 1" mass="1"/>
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
    <body name="ent13" pos="0.4 0.236 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.221 0.35" size="0.2595 0.015 0.35" rgba="0.5199 0.353 0.337 1"/>
      <geom name="ent13_left" type="box" pos="-0.2445 0 0.35" size="0.015 0.236 0.35" rgba="0.5199 0.353 0.337 1"/>
      <geom name="ent13_right" type="box" pos="0.2445 0 0.35" size="0.015 0.236 0.35" rgba="0.5199 0.353 0.337 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2295 0.206 0.015" rgba="0.5199 0.353 0.337 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2295 0.206 0.015" rgba="0.5199 0.353 0.337 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2595 0.236 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.251 0.35" size="0.2595 0.015 0.35" rgba="0.4419 0.3001 0.2864 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.1995 0.206 0.015" rgba="0.3639 0.2471 0.2359 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="7.245 0.255 0.845" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.185 0.185 0.845" rgba="0.9182 0.7399 0.63 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.185 0.185 0.845" rgba="0.9182 0.7399 0.63 1"/>
    </body>
    <body name="ent16" mocap="true" pos="5.1 0.3855 0.5865" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.191 0.164 0.1365" rgba="0.7088 0.6687 0.3522 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.191 0.164 0.1365" rgba="0.7088 0.6687 0.3522 1"/>
    </body>
    <body name="ent17" mocap="true" pos="3.8077 0.7423 0.4625" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0255 0.0915 0.0125" rgba="0.1341 0.0432 0.2147 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0255 0.0915 0.0125" rgba="0.1341 0.0432 0.2147 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.24 3.1395 0.4595" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.033 0.019 0.0095" rgba="0.8735 0.7386 0.2643 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.033 0.019 0.0095" rgba="0.8735 0.7386 0.2643 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.38 1.036 0.605" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.043 0.028 0.005" rgba="0.2111 0.5668 0.7237 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.043 0.028 0.005" rgba="0.2111 0.5668 0.7237 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.224 3.1515 0.676" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.063 0.063 0.126" rgba="0.2858 0.5373 0.5869 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.063 0.063 0.126" rgba="0.2858 0.5373 0.5869 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.5 0.3808 0.4635" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.0265 0.0955 0.0135" rgba="0.0747 0.085 0.1135 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.0265 0.0955 0.0135" rgba="0.0747 0.085 0.1135 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.595 4.879 0.9075" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.024 0.024 0.0075" rgba="0.7099 0.5267 0.2349 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.024 0.024 0.0075" rgba="0.7099 0.5267 0.2349 1"/>
    </body>
    <body name="ent23" mocap="true" pos="7.4133 2.3973 1.207" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.037 0.0695 0.007" rgba="0.0906 0.1228 0.1051 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.037 0.0695 0.007" rgba="0.0906 0.1228 0.1051 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.228 1.036 0.6045" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.077 0.0045 0.0045" rgba="0.8938 0.7726 0.1789 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.077 0.0045 0.0045" rgba="0.8938 0.7726 0.1789 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.55 3.1395 0.604" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.077 0.077 0.154" rgba="0.3628 0.5382 0.6719 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.077 0.077 0.154" rgba="0.3628 0.5382 0.6719 1"/>
    </body>
    <body name="ent26" mocap="true" pos="1.4893 0.2215 0.607" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.024 0.024 0.007" rgba="0.7244 0.5379 0.1675 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.024 0.024 0.007" rgba="0.7244 0.5379 0.1675 1"/>
    </body>
    <body name="ent27" mocap="true" pos="7.4133 1.8027 1.232" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.083 0.083 0.032" rgba="0.2691 0.5711 0.8436 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.083 0.083 0.032" rgba="0.2691 0.5711 0.8436 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.24 2.8605 0.482" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0825 0.0825 0.032" rgba="0.2452 0.4563 0.9286 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0825 0.0825 0.032" rgba="0.2452 0.4563 0.9286 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.224 3.3838 0.555" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.043 0.028 0.005" rgba="0.2741 0.5641 0.8551 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.043 0.028 0.005" rgba="0.2741 0.5641 0.8551 1"/>
    </body>
    <body name="ent30" mocap="true" pos="2.86 2.8605 0.4605" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.037 0.021 0.0105" rgba="0.7876 0.8101 0.3515 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.037 0.021 0.0105" rgba="0.7876 0.8101 0.3515 1"/>
    </body>
    <body name="ent31" mocap="true" pos="1.7107 0.3692 0.6045" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.08 0.0045 0.0045" rgba="0.98 0.877 0.1105 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.08 0.0045 0.0045" rgba="0.98 0.877 0.1105 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.224 4.0808 0.5635" euler="0 0 -1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.027 0.0965 0.0135" rgba="0.0513 0.1831 0.0822 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.027 0.0965 0.0135" rgba="0.0513 0.1831 0.0822 1"/>
    </body>
    <body name="ent33" mocap="true" pos="5.7973 0.7565 0.512" euler="0 0 0">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.233 0.1815 0.062" rgba="0.9631 0.8701 0.6079 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.233 0.1815 0.062" rgba="0.9631 0.8701 0.6079 1"/>
    </body>
    <body name="ent34" mocap="true" pos="0.224 2.9192 0.5555" euler="0 0 -1.5708">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.0465 0.03 0.0055" rgba="0.2184 0.4649 0.8249 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.0465 0.03 0.0055" rgba="0.2184 0.4649 0.8249 1"/>
    </body>
    <body name="ent35" mocap="true" pos="3.305 4.637 0.908" euler="0 0 3.1416">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.0425 0.0795 0.008" rgba="0.0883 0.0244 0.1262 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.0425 0.0795 0.008" rgba="0.0883 0.0244 0.1262 1"/>
    </body>
    <body name="ent36" mocap="true" pos="2.55 2.8605 0.4605" euler="0 0 0">
      <geom name="ent36_box" type="box" pos="0 0 0" size="0.161 0.1075 0.0105" rgba="0.8772 0.9183 0.886 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 -50" size="0.161 0.1075 0.0105" rgba="0.8772 0.9183 0.886 1"/>
    </body>
    <body name="ent37" mocap="true" pos="0.224 3.6162 0.559" euler="0 0 -1.5708">
      <geom name="ent37_box" type="box" pos="0 0 0" size="0.032 0.0185 0.009" rgba="0.8481 0.7068 0.2688 1"/>
      <geom name="ent37_ell" type="ellipsoid" pos="0 0 -50" size="0.032 0.0185 0.009" rgba="0.8481 0.7068 0.2688 1"/>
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
    <text name="lacma.room_type" data="living_room"/>
    <text name="lacma.seed" data="6"/>
    <text name="lacma.size" data="7.5 5"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="ArmChair"/>
    <text name="lacma.ent05" data="Shelf"/>
    <text name="lacma.ent06" data="Dresser"/>
    <text name="lacma.ent07" data="GarbageCan"/>
    <text name="lacma.ent08" data="SideTable"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent11" data="Safe"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent00 spot=3"/>
    <text name="lacma.ent17" data="RemoteControl on=ent04 spot=2"/>
    <text name="lacma.ent18" data="KeyChain on=ent02 spot=1"/>
    <text name="lacma.ent19" data="CreditCard on=ent03 spot=1"/>
    <text name="lacma.ent20" data="Vase on=ent01 spot=3"/>
    <text name="lacma.ent21" data="RemoteControl on=ent04 spot=3"/>
    <text name="lacma.ent22" data="Watch on=ent06 spot=5"/>
    <text name="lacma.ent23" data="CellPhone on=ent05 spot=5"/>
    <text name="lacma.ent24" data="Pencil on=ent03 spot=3"/>
    <text name="lacma.ent25" data="Vase on=ent02 spot=0"/>
    <text name="lacma.ent26" data="Watch on=ent08 spot=2"/>
    <text name="lacma.ent27" data="Bowl on=ent05 spot=4"/>
    <text name="lacma.ent28" data="Bowl on=ent02 spot=4"/>
    <text name="lacma.ent29" data="CreditCard on=ent01 spot=1"/>
    <text name="lacma.ent30" data="KeyChain on=ent02 spot=5"/>
    <text name="lacma.ent31" data="Pencil on=ent08 spot=1"/>
    <text name="lacma.ent32" data="RemoteControl on=ent01 spot=4"/>
    <text name="lacma.ent33" data="Pillow on=ent00 spot=2"/>
    <text name="lacma.ent34" data="CreditCard on=ent01 spot=5"/>
    <text name="lacma.ent35" data="CellPhone on=ent06 spot=1"/>
    <text name="lacma.ent36" data="Newspaper on=ent02 spot=3"/>
    <text name="lacma.ent37" data="KeyChain on=ent01 spot=0"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.5 2 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
