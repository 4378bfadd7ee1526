<mujoco model="bedroom_033">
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
    <light name="sun" directional="true" pos="2.75 1.875 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.75 1.875 0" size="0 0 0.05" rgba="0.5906 0.4578 0.402 1"/>
    <geom name="wall_s" type="box" pos="2.75 -0.05 1.3" size="2.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8697 0.8781 0.7444 1"/>
    <geom name="wall_n" type="box" pos="2.75 3.8 1.3" size="2.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8697 0.8781 0.7444 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.8697 0.8781 0.7444 1"/>
    <geom name="wall_e" type="box" pos="5.55 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.8697 0.8781 0.7444 1"/>
    <geom name="ceiling" type="box" pos="2.75 1.875 2.65" size="2.85 1.975 0.05" group="1" rgba="0.9132 0.922 0.7816 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.1 2.689 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.8485 1.011 0.3" rgba="0.802 0.8468 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -1.011 0.5" size="0.8485 0.05 0.5" rgba="0.6416 0.6774 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.8485 1.061 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="5.1525 0.85 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.695 0.3475 0.025" rgba="0.5281 0.38 0.2592 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.417 0.2085 0.35" rgba="0.4225 0.304 0.2073 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.695 0.3475 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.28 2.7 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.6165 0.28 0.43" rgba="0.3673 0.2463 0.2078 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.6165 0.28 0.02" rgba="0.2938 0.197 0.1662 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.6165 0.28 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2.85 0.2355 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2355 0.2355 0.025" rgba="0.532 0.3935 0.3219 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1413 0.1413 0.275" rgba="0.4256 0.3148 0.2575 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2355 0.2355 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.55 0.1945 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1945 0.1945 0.26" rgba="0.332 0.2788 0.3051 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1751 0.1751 0.015" rgba="0.2656 0.2231 0.244 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1945 0.1945 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="5.039 2.8 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 0.1 0.225" size="0.461 0.361 0.225" rgba="0.6617 0.3257 0.3567 1"/>
      <geom name="ent05_v1" type="box" pos="0 -0.361 0.4" size="0.461 0.1 0.4" rgba="0.5293 0.2606 0.2853 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.4" size="0.461 0.461 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3.95 3.479 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.256 0.275" size="0.271 0.015 0.275" rgba="0.4118 0.3307 0.413 1"/>
      <geom name="ent10_left" type="box" pos="-0.256 0 0.275" size="0.015 0.271 0.275" rgba="0.4118 0.3307 0.413 1"/>
      <geom name="ent10_right" type="box" pos="0.256 0 0.275" size="0.015 0.271 0.275" rgba="0.4118 0.3307 0.413 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.535" size="0.241 0.241 0.015" rgba="0.4118 0.3307 0.413 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.241 0.241 0.015" rgba="0.4118 0.3307 0.413 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.275" size="0.271 0.271 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.271 0.271 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.271 0.015 0.275" size="0.271 0.015 0.275" rgba="0.35 0.2811 0.3511 1"/>
      </body>
    </body>
    <body name="ent11" pos="1.75 0.2165 0" euler="0 0 0">
      <geom name="ent11_back" type="box" pos="0 -0.2015 0.425" size="0.26 0.015 0.425" rgba="0.5517 0.4316 0.3661 1"/>
      <geom name="ent11_left" type="box" pos="-0.245 0 0.425" size="0.015 0.2165 0.425" rgba="0.5517 0.4316 0.3661 1"/>
      <geom name="ent11_right" type="box" pos="0.245 0 0.425" size="0.015 0.2165 0.425" rgba="0.5517 0.4316 0.3661 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.835" size="0.23 0.1865 0.015" rgba="0.5517 0.4316 0.3661 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.23 0.1865 0.015" rgba="0.5517 0.4316 0.3661 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.425" size="0.26 0.2165 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.26 0.2165 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.26 0.015 0.425" size="0.26 0.015 0.425" rgba="0.4689 0.3669 0.3112 1"/>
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
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.15 0.015 0.15" size="0.15 0.015 0.15" rgba="0.425 0.425 0.425 1"/>
      </body>
    </body>
    <body name="ent13" pos="0.283 1.1 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.268 0.35" size="0.3115 0.015 0.35" rgba="0.5356 0.3424 0.2644 1"/>
      <geom name="ent13_left" type="box" pos="-0.2965 0 0.35" size="0.015 0.283 0.35" rgba="0.5356 0.3424 0.2644 1"/>
      <geom name="ent13_right" type="box" pos="0.2965 0 0.35" size="0.015 0.283 0.35" rgba="0.5356 0.3424 0.2644 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2815 0.253 0.015" rgba="0.5356 0.3424 0.2644 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2815 0.253 0.015" rgba="0.5356 0.3424 0.2644 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.3115 0.283 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.298 0.35" size="0.3115 0.015 0.35" rgba="0.4553 0.2911 0.2247 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2515 0.253 0.015" rgba="0.3749 0.2397 0.185 1"/>
      </body>
    </body>
    <body name="ent14" pos="3.95 0.214 0" euler="0 0 0">
      <geom name="ent14_back" type="box" pos="0 -0.199 0.35" size="0.235 0.015 0.35" rgba="0.6298 0.4786 0.2431 1"/>
      <geom name="ent14_left" type="box" pos="-0.22 0 0.35" size="0.015 0.214 0.35" rgba="0.6298 0.4786 0.2431 1"/>
      <geom name="ent14_right" type="box" pos="0.22 0 0.35" size="0.015 0.214 0.35" rgba="0.6298 0.4786 0.2431 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.205 0.184 0.015" rgba="0.6298 0.4786 0.2431 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.205 0.184 0.015" rgba="0.6298 0.4786 0.2431 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.235 0.214 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.229 0.35" size="0.235 0.015 0.35" rgba="0.5353 0.4068 0.2066 1"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.175 0.184 0.015" rgba="0.4408 0.335 0.1702 1"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="2.85 0.12 0.8395" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.117 0.117 0.2395" rgba="0.9273 0.821 0.62 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.117 0.117 0.2395" rgba="0.9273 0.821 0.62 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.85 0.351 0.621" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1145 0.0835 0.021" rgba="0.6709 0.1627 0.2312 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1145 0.0835 0.021" rgba="0.6709 0.1627 0.2312 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.9655 0.12 0.607" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0385 0.072 0.007" rgba="0.1196 0.0997 0.1635 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0385 0.072 0.007" rgba="0.1196 0.0997 0.1635 1"/>
    </body>
    <body name="ent18" mocap="true" pos="5.38 0.85 0.805" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.05 0.05 0.055" rgba="0.8986 0.9657 0.9148 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.05 0.05 0.055" rgba="0.8986 0.9657 0.9148 1"/>
    </body>
    <body name="ent19" mocap="true" pos="4.925 1.425 0.8015" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.062 0.036 0.0515" rgba="0.7864 0.3783 0.1722 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.062 0.036 0.0515" rgba="0.7864 0.3783 0.1722 1"/>
    </body>
    <body name="ent20" mocap="true" pos="5.38 0.275 0.755" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.089 0.005 0.005" rgba="0.8775 0.8714 0.0778 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.089 0.005 0.005" rgba="0.8775 0.8714 0.0778 1"/>
    </body>
    <body name="ent21" mocap="true" pos="4.925 0.85 0.755" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0615 0.0615 0.005" rgba="0.9208 0.8323 0.928 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0615 0.0615 0.005" rgba="0.9208 0.8323 0.928 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.44 3.1965 1.0265" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.177 0.1515 0.1265" rgba="0.7999 0.5668 0.3598 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.177 0.1515 0.1265" rgba="0.7999 0.5668 0.3598 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.12 3.1965 0.905" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.043 0.0275 0.005" rgba="0.2477 0.4272 0.7362 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.043 0.0275 0.005" rgba="0.2477 0.4272 0.7362 1"/>
    </body>
    <body name="ent24" mocap="true" pos="4.925 0.275 0.7565" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.082 0.0065 0.0065" rgba="0.1535 0.2583 0.7656 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.082 0.0065 0.0065" rgba="0.1535 0.2583 0.7656 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.44 2.7 1.0235" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.1725 0.148 0.1235" rgba="0.6912 0.6434 0.3948 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.1725 0.148 0.1235" rgba="0.6912 0.6434 0.3948 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.15 1.2315 0.097" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0225 0.0225 0.007" rgba="0.7121 0.6695 0.2465 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0225 0.0225 0.007" rgba="0.7121 0.6695 0.2465 1"/>
    </body>
    <body name="ent27" mocap="true" pos="5.38 1.425 0.756" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.077 0.006 0.006" rgba="0.0332 0.1456 0.7511 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.077 0.006 0.006" rgba="0.0332 0.1456 0.7511 1"/>
    </body>
    <body name="ent28" mocap="true" pos="1.64 0.15 0.0625" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.084 0.084 0.0325" rgba="0.3754 0.5387 0.8327 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.084 0.084 0.0325" rgba="0.3754 0.5387 0.8327 1"/>
    </body>
    <body name="ent29" mocap="true" pos="3.95 0.278 0.099" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.032 0.0185 0.009" rgba="0.8197 0.8079 0.3338 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.032 0.0185 0.009" rgba="0.8197 0.8079 0.3338 1"/>
    </body>
    <body name="ent30" mocap="true" pos="2.1 1.798 0.607" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0385 0.072 0.007" rgba="0.1289 0.0215 0.1402 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0385 0.072 0.007" rgba="0.1289 0.0215 0.1402 1"/>
    </body>
    <body name="ent31" mocap="true" pos="2.7345 0.351 0.6045" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.0805 0.0045 0.0045" rgba="0.98 0.7927 0.0238 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.0805 0.0045 0.0045" rgba="0.98 0.7927 0.0238 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.12 2.2035 1.033" euler="0 0 -1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.186 0.1595 0.133" rgba="0.6719 0.5748 0.4721 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.186 0.1595 0.133" rgba="0.6719 0.5748 0.4721 1"/>
    </body>
    <body name="ent33" mocap="true" pos="2.7345 0.12 0.6495" euler="0 0 0">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.0995 0.0595 0.0495" rgba="0.6226 0.7867 0.8671 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.0995 0.0595 0.0495" rgba="0.6226 0.7867 0.8671 1"/>
    </body>
    <body name="ent34" mocap="true" pos="2.9655 0.351 0.605" euler="0 0 0">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.082 0.005 0.005" rgba="0.9016 0.783 0.0328 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.082 0.005 0.005" rgba="0.9016 0.783 0.0328 1"/>
    </body>
    <body name="ent35" mocap="true" pos="3.95 0.15 0.095" euler="0 0 0">
      <geom name="ent35_box" type="box" pos="0 0 -50" size="0.059 0.059 0.005" rgba="0.8106 0.9099 0.9204 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 0" size="0.059 0.059 0.005" rgba="0.8106 0.9099 0.9204 1"/>
    </body>
    <body name="ent36" mocap="true" pos="2.8285 3.58 0.616" euler="0 0 3.1416">
      <geom name="ent36_box" type="box" pos="0 0 0" size="0.182 0.1285 0.016" rgba="0.3814 0.3172 0.3635 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 -50" size="0.182 0.1285 0.016" rgba="0.3814 0.3172 0.3635 1"/>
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
    <text name="lacma.seed" data="33"/>
    <text name="lacma.size" data="5.5 3.75"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="ArmChair"/>
    <text name="lacma.ent10" data="Safe"/>
    <text name="lacma.ent11" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent03 spot=3"/>
    <text name="lacma.ent16" data="Book on=ent03 spot=0"/>
    <text name="lacma.ent17" data="CellPhone on=ent03 spot=5"/>
    <text name="lacma.ent18" data="Mug on=ent01 spot=3"/>
    <text name="lacma.ent19" data="AlarmClock on=ent01 spot=2"/>
    <text name="lacma.ent20" data="Pencil on=ent01 spot=4"/>
    <text name="lacma.ent21" data="CD on=ent01 spot=0"/>
    <text name="lacma.ent22" data="Box on=ent02 spot=1"/>
    <text name="lacma.ent23" data="CreditCard on=ent02 spot=4"/>
    <text name="lacma.ent24" data="Pen on=ent01 spot=1"/>
    <text name="lacma.ent25" data="Box on=ent02 spot=0"/>
    <text name="lacma.ent26" data="Watch on=ent13 spot=4"/>
    <text name="lacma.ent27" data="Pen on=ent01 spot=5"/>
    <text name="lacma.ent28" data="Bowl on=ent11 spot=4"/>
    <text name="lacma.ent29" data="KeyChain on=ent14 spot=0"/>
    <text name="lacma.ent30" data="CellPhone on=ent00 spot=0"/>
    <text name="lacma.ent31" data="Pencil on=ent03 spot=1"/>
    <text name="lacma.ent32" data="Box on=ent02 spot=5"/>
    <text name="lacma.ent33" data="TissueBox on=ent03 spot=4"/>
    <text name="lacma.ent34" data="Pencil on=ent03 spot=2"/>
    <text name="lacma.ent35" data="CD on=ent14 spot=3"/>
    <text name="lacma.ent36" data="Laptop on=ent00 spot=4"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.5 1.25 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
