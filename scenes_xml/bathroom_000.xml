<mujoco model="bathroom_000">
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
    <light name="sun" directional="true" pos="1.875 1.75 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.875 1.75 0" size="0 0 0.05" rgba="0.8384 0.8295 0.7911 1"/>
    <geom name="wall_s" type="box" pos="1.875 -0.05 1.3" size="1.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8368 0.8965 0.7924 1"/>
    <geom name="wall_n" type="box" pos="1.875 3.55 1.3" size="1.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8368 0.8965 0.7924 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.75 1.3" size="0.05 1.75 1.3" contype="0" conaffinity="1" rgba="0.8368 0.8965 0.7924 1"/>
    <geom name="wall_e" type="box" pos="3.8 1.75 1.3" size="0.05 1.75 1.3" contype="0" conaffinity="1" rgba="0.8368 0.8965 0.7924 1"/>
    <geom name="ceiling" type="box" pos="1.875 1.75 2.65" size="1.975 1.85 0.05" group="1" rgba="0.8786 0.9414 0.832 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.332 0.95 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1281 0.232 0.21" rgba="0.98 0.9046 0.9451 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.232 0.375" size="0.2135 0.1 0.375" rgba="0.784 0.7237 0.7561 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.2135 0.332 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.298 2.25 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4325 0.298 0.4" rgba="0.8117 0.8533 0.956 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.238 0.46" size="0.4325 0.06 0.46" rgba="0.6494 0.6827 0.7648 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4325 0.298 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.75 3.1155 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.769 0.3845 0.075" rgba="0.9574 0.9002 0.8999 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.3345 0.275" size="0.769 0.05 0.275" rgba="0.7659 0.7202 0.7199 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.769 0.3845 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="3.4585 2.1 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.693 0.2915 0.44" rgba="0.8058 0.8242 0.6774 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.693 0.2915 0.02" rgba="0.6446 0.6594 0.5419 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.693 0.2915 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.25 0.1805 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1805 0.1805 0.26" rgba="0.2458 0.3145 0.2419 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1625 0.1625 0.015" rgba="0.1967 0.2516 0.1935 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1805 0.1805 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="3.25 3.4415 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 -0.0385 0.85" size="0.1945 0.02 0.25" rgba="0.753 0.6588 0.7169 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.1945 0.0585 0.02" rgba="0.6024 0.527 0.5735 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.1945 0.0585 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3.4765 0.85 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.2585 0.425" size="0.328 0.015 0.425" rgba="0.5913 0.5382 0.3264 1"/>
      <geom name="ent10_left" type="box" pos="-0.313 0 0.425" size="0.015 0.2735 0.425" rgba="0.5913 0.5382 0.3264 1"/>
      <geom name="ent10_right" type="box" pos="0.313 0 0.425" size="0.015 0.2735 0.425" rgba="0.5913 0.5382 0.3264 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.298 0.2435 0.015" rgba="0.5913 0.5382 0.3264 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.298 0.2435 0.015" rgba="0.5913 0.5382 0.3264 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.328 0.2735 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.328 0.2735 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.77" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.328 0.015 0.425" size="0.328 0.015 0.425" rgba="0.5026 0.4575 0.2775 1" mass="1"/>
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
    <body name="ent13" pos="2.65 0.227 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.212 0.35" size="0.2495 0.015 0.35" rgba="0.5078 0.4892 0.2561 1"/>
      <geom name="ent13_left" type="box" pos="-0.2345 0 0.35" size="0.015 0.227 0.35" rgba="0.5078 0.4892 0.2561 1"/>
      <geom name="ent13_right" type="box" pos="0.2345 0 0.35" size="0.015 0.227 0.35" rgba="0.5078 0.4892 0.2561 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2195 0.197 0.015" rgba="0.5078 0.4892 0.2561 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2195 0.197 0.015" rgba="0.5078 0.4892 0.2561 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2495 0.227 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.242 0.35" size="0.2495 0.015 0.35" rgba="0.4317 0.4158 0.2177 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.1895 0.197 0.015" rgba="0.3555 0.3424 0.1793 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.477 2.25 0.94" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0375 0.0935 0.14" rgba="0.6927 0.7689 0.8206 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0375 0.0935 0.14" rgba="0.6927 0.7689 0.8206 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.6043 2.1 0.9355" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.046 0.031 0.0155" rgba="0.9009 0.6904 0.8297 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.046 0.031 0.0155" rgba="0.9009 0.6904 0.8297 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.2373 2.8982 0.1605" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.132 0.132 0.0105" rgba="0.5297 0.2847 0.6784 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.132 0.132 0.0105" rgba="0.5297 0.2847 0.6784 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.6043 2.562 0.975" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.055 0.055 0.055" rgba="0.98 0.98 0.98 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.055 0.055 0.055" rgba="0.98 0.98 0.98 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.3127 1.638 1.043" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.0395 0.0395 0.123" rgba="0.2295 0.4995 0.9004 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.0395 0.0395 0.123" rgba="0.2295 0.4995 0.9004 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.2176 3.4415 1.268" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.1485 0.0245 0.198" rgba="0.3277 0.5619 0.8595 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.1485 0.0245 0.198" rgba="0.3277 0.5619 0.8595 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.3127 2.562 0.97" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.1 0.06 0.05" rgba="0.6348 0.8178 0.8068 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.1 0.06 0.05" rgba="0.6348 0.8178 0.8068 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.3127 2.1 0.9755" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0555 0.0555 0.0555" rgba="0.98 0.98 0.98 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0555 0.0555 0.0555" rgba="0.98 0.98 0.98 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.5867 0.886 0.557" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.044 0.044 0.137" rgba="0.1412 0.4446 0.8435 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.044 0.044 0.137" rgba="0.1412 0.4446 0.8435 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.2373 3.2328 0.159" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.1145 0.1145 0.009" rgba="0.5259 0.307 0.6425 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.1145 0.1145 0.009" rgba="0.5259 0.307 0.6425 1"/>
    </body>
    <body name="ent25" mocap="true" pos="1.75 2.8982 0.2225" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.036 0.036 0.0725" rgba="0.9467 0.8332 0.8269 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.036 0.036 0.0725" rgba="0.9467 0.8332 0.8269 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.6043 1.638 1.037" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0375 0.0375 0.117" rgba="0.2153 0.4529 0.8927 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0375 0.0375 0.117" rgba="0.2153 0.4529 0.8927 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.2627 3.2328 0.16" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.1235 0.1235 0.01" rgba="0.5654 0.3128 0.5747 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.1235 0.1235 0.01" rgba="0.5654 0.3128 0.5747 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.239 2.25 0.8155" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0465 0.031 0.0155" rgba="0.8987 0.7117 0.8688 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0465 0.031 0.0155" rgba="0.8987 0.7117 0.8688 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.5867 1.014 0.5635" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0575 0.0575 0.1435" rgba="0.1599 0.6369 0.3779 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0575 0.0575 0.1435" rgba="0.1599 0.6369 0.3779 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.2773 0.886 0.4345" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.044 0.0295 0.0145" rgba="0.8746 0.6994 0.7931 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.044 0.0295 0.0145" rgba="0.8746 0.6994 0.7931 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.432 1.014 0.4775" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.0575 0.0575 0.0575" rgba="0.98 0.98 0.9486 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.0575 0.0575 0.0575" rgba="0.98 0.98 0.9486 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.432 0.886 0.5415" euler="0 0 -1.5708">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.039 0.039 0.1215" rgba="0.1251 0.4643 0.9365 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.039 0.039 0.1215" rgba="0.1251 0.4643 0.9365 1"/>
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
    <text name="lacma.seed" data="0"/>
    <text name="lacma.size" data="3.75 3.5"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=0"/>
    <text name="lacma.ent16" data="SoapBar on=ent03 spot=3"/>
    <text name="lacma.ent17" data="Cloth on=ent02 spot=2"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent03 spot=5"/>
    <text name="lacma.ent19" data="SprayBottle on=ent03 spot=1"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=1"/>
    <text name="lacma.ent21" data="TissueBox on=ent03 spot=2"/>
    <text name="lacma.ent22" data="ToiletPaper on=ent03 spot=0"/>
    <text name="lacma.ent23" data="SprayBottle on=ent00 spot=1"/>
    <text name="lacma.ent24" data="Cloth on=ent02 spot=5"/>
    <text name="lacma.ent25" data="Candle on=ent02 spot=0"/>
    <text name="lacma.ent26" data="SprayBottle on=ent03 spot=4"/>
    <text name="lacma.ent27" data="Cloth on=ent02 spot=4"/>
    <text name="lacma.ent28" data="SoapBar on=ent01 spot=3"/>
    <text name="lacma.ent29" data="ScrubBrush on=ent00 spot=0"/>
    <text name="lacma.ent30" data="SoapBar on=ent00 spot=5"/>
    <text name="lacma.ent31" data="ToiletPaper on=ent00 spot=2"/>
    <text name="lacma.ent32" data="SprayBottle on=ent00 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.75 2.25 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
