<mujoco model="living_room_011">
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
    <geom name="floor" type="plane" pos="2.625 2.375 0" size="0 0 0.05" rgba="0.4925 0.4399 0.2663 1"/>
    <geom name="wall_s" type="box" pos="2.625 -0.05 1.3" size="2.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8381 0.7868 0.7928 1"/>
    <geom name="wall_n" type="box" pos="2.625 4.8 1.3" size="2.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8381 0.7868 0.7928 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.375 1.3" size="0.05 2.375 1.3" contype="0" conaffinity="1" rgba="0.8381 0.7868 0.7928 1"/>
    <geom name="wall_e" type="box" pos="5.3 2.375 1.3" size="0.05 2.375 1.3" contype="0" conaffinity="1" rgba="0.8381 0.7868 0.7928 1"/>
    <geom name="ceiling" type="box" pos="2.625 2.375 2.65" size="2.725 2.475 0.05" group="1" rgba="0.88 0.8261 0.8324 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2 4.25 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="1.111 0.4 0.225" rgba="0.2474 0.4742 0.5562 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.4 0.4" size="1.111 0.1 0.4" rgba="0.1979 0.3794 0.4449 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="1.111 0.5 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="4.997 1.7 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.7875 0.253 0.255" rgba="0.1865 0.3213 0.2965 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.7875 0.253 0.02" rgba="0.1492 0.2571 0.2372 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.7875 0.253 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.95 2.4 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.543 0.326 0.025" rgba="0.4328 0.3553 0.2051 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.3258 0.1956 0.2" rgba="0.3462 0.2843 0.1641 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.543 0.326 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="3.35 0.2355 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2355 0.2355 0.025" rgba="0.6783 0.4378 0.2995 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1413 0.1413 0.275" rgba="0.5426 0.3503 0.2396 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2355 0.2355 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="4.05 0.3955 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0.1 0.225" size="0.3955 0.2955 0.225" rgba="0.5294 0.334 0.3005 1"/>
      <geom name="ent04_v1" type="box" pos="0 -0.2955 0.4" size="0.3955 0.1 0.4" rgba="0.4236 0.2672 0.2404 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.4" size="0.3955 0.3955 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.152 1.9 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.58" size="0.391 0.152 0.58" rgba="0.7056 0.592 0.3807 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.18" size="0.391 0.152 0.02" rgba="0.5645 0.4736 0.3045 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.6" size="0.391 0.152 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="5.087 3.95 0" euler="0 0 1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.26" size="0.163 0.163 0.26" rgba="0.2484 0.3052 0.3155 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.535" size="0.1467 0.1467 0.015" rgba="0.1988 0.2442 0.2524 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.275" size="0.163 0.163 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="0.271 3.8 0" euler="0 0 -1.5708">
      <geom name="ent07_v0" type="box" pos="0 0 0.575" size="0.271 0.271 0.025" rgba="0.5519 0.462 0.2439 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.275" size="0.1626 0.1626 0.275" rgba="0.4415 0.3696 0.1951 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.3" size="0.271 0.271 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.222 2.75 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.207 0.425" size="0.2665 0.015 0.425" rgba="0.6022 0.5386 0.2972 1"/>
      <geom name="ent10_left" type="box" pos="-0.2515 0 0.425" size="0.015 0.222 0.425" rgba="0.6022 0.5386 0.2972 1"/>
      <geom name="ent10_right" type="box" pos="0.2515 0 0.425" size="0.015 0.222 0.425" rgba="0.6022 0.5386 0.2972 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2365 0.192 0.015" rgba="0.6022 0.5386 0.2972 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2365 0.192 0.015" rgba="0.6022 0.5386 0.2972 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.2665 0.222 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2665 0.222 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2665 0.015 0.425" size="0.2665 0.015 0.425" rgba="0.5119 0.4578 0.2526 1"/>
      </body>
    </body>
    <body name="ent11" pos="4.9845 0.45 0" euler="0 0 1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.2505 0.275" size="0.2655 0.015 0.275" rgba="0.3554 0.425 0.4735 1"/>
      <geom name="ent11_left" type="box" pos="-0.2505 0 0.275" size="0.015 0.2655 0.275" rgba="0.3554 0.425 0.4735 1"/>
      <geom name="ent11_right" type="box" pos="0.2505 0 0.275" size="0.015 0.2655 0.275" rgba="0.3554 0.425 0.4735 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.535" size="0.2355 0.2355 0.015" rgba="0.3554 0.425 0.4735 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2355 0.2355 0.015" rgba="0.3554 0.425 0.4735 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.275" size="0.2655 0.2655 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2655 0.2655 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2655 0.015 0.275" size="0.2655 0.015 0.275" rgba="0.3021 0.3612 0.4025 1"/>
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
    <body name="ent13" pos="0.262 1.15 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.247 0.35" size="0.2885 0.015 0.35" rgba="0.6037 0.4375 0.2615 1"/>
      <geom name="ent13_left" type="box" pos="-0.2735 0 0.35" size="0.015 0.262 0.35" rgba="0.6037 0.4375 0.2615 1"/>
      <geom name="ent13_right" type="box" pos="0.2735 0 0.35" size="0.015 0.262 0.35" rgba="0.6037 0.4375 0.2615 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2585 0.232 0.015" rgba="0.6037 0.4375 0.2615 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2585 0.232 0.015" rgba="0.6037 0.4375 0.2615 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2885 0.262 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.277 0.35" size="0.2885 0.015 0.35" rgba="0.5131 0.3719 0.2223 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2285 0.232 0.015" rgba="0.4226 0.3063 0.183 1"/>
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
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.165 0.15" size="0.15 0.015 0.15" rgba="0.425 0.425 0.425 1"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.09 0.12 0.015" rgba="0.35 0.35 0.35 1"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="0.2515 4.4985 0.8295" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1815 0.1815 0.8295" rgba="0.9284 0.7877 0.7106 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1815 0.1815 0.8295" rgba="0.9284 0.7877 0.7106 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.744 1.977 0.5765" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.177 0.1515 0.1265" rgba="0.6897 0.5214 0.3675 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.177 0.1515 0.1265" rgba="0.6897 0.5214 0.3675 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.991 4.53 0.4615" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.023 0.0835 0.0115" rgba="0.0948 0.1415 0.1926 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.023 0.0835 0.0115" rgba="0.0948 0.1415 0.1926 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.374 1.2585 0.1" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0355 0.02 0.01" rgba="0.8226 0.7292 0.2397 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0355 0.02 0.01" rgba="0.8226 0.7292 0.2397 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.184 1.9 1.2055" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0465 0.03 0.0055" rgba="0.129 0.4659 0.793 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0465 0.03 0.0055" rgba="0.129 0.4659 0.793 1"/>
    </body>
    <body name="ent20" mocap="true" pos="4.864 2.3675 0.69" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.07 0.07 0.14" rgba="0.3423 0.5846 0.5553 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.07 0.07 0.14" rgba="0.3423 0.5846 0.5553 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.156 2.823 0.462" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.024 0.0855 0.012" rgba="0.0672 0.048 0.0929 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.024 0.0855 0.012" rgba="0.0672 0.048 0.0929 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.15 1.0415 0.0945" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0385 0.025 0.0045" rgba="0.2409 0.517 0.7493 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0385 0.025 0.0045" rgba="0.2409 0.517 0.7493 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.12 2.171 1.222" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.1205 0.088 0.022" rgba="0.6534 0.225 0.3202 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.1205 0.088 0.022" rgba="0.6534 0.225 0.3202 1"/>
    </body>
    <body name="ent24" mocap="true" pos="3.2345 0.12 0.6465" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0935 0.056 0.0465" rgba="0.5658 0.753 0.7739 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0935 0.056 0.0465" rgba="0.5658 0.753 0.7739 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.12 1.9 1.2565" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0515 0.0515 0.0565" rgba="0.8335 0.9534 0.8566 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0515 0.0515 0.0565" rgba="0.8335 0.9534 0.8566 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.422 3.8 0.605" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.0425 0.0275 0.005" rgba="0.1301 0.5148 0.7541 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.0425 0.0275 0.005" rgba="0.1301 0.5148 0.7541 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.184 1.629 1.2765" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.038 0.038 0.0765" rgba="0.98 0.9187 0.7235 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.038 0.038 0.0765" rgba="0.98 0.9187 0.7235 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.156 1.977 0.583" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.186 0.1595 0.133" rgba="0.7425 0.6695 0.4517 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.186 0.1595 0.133" rgba="0.7425 0.6695 0.4517 1"/>
    </body>
    <body name="ent29" mocap="true" pos="3.35 0.12 0.607" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.023 0.023 0.007" rgba="0.6374 0.6182 0.1714 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.023 0.023 0.007" rgba="0.6374 0.6182 0.1714 1"/>
    </body>
    <body name="ent30" mocap="true" pos="4.864 1.7 0.563" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.026 0.093 0.013" rgba="0.1684 0.1548 0.1124 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.026 0.093 0.013" rgba="0.1684 0.1548 0.1124 1"/>
    </body>
    <body name="ent31" mocap="true" pos="1.744 2.4 0.4635" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.1545 0.109 0.0135" rgba="0.4145 0.4256 0.3482 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.1545 0.109 0.0135" rgba="0.4145 0.4256 0.3482 1"/>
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
    <text name="lacma.room_type" data="living_room"/>
    <text name="lacma.seed" data="11"/>
    <text name="lacma.size" data="5.25 4.75"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="ArmChair"/>
    <text name="lacma.ent05" data="Shelf"/>
    <text name="lacma.ent06" data="GarbageCan"/>
    <text name="lacma.ent07" data="SideTable"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent11" data="Safe"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent02 spot=1"/>
    <text name="lacma.ent17" data="RemoteControl on=ent00 spot=4"/>
    <text name="lacma.ent18" data="KeyChain on=ent13 spot=1"/>
    <text name="lacma.ent19" data="CreditCard on=ent05 spot=0"/>
    <text name="lacma.ent20" data="Vase on=ent01 spot=2"/>
    <text name="lacma.ent21" data="RemoteControl on=ent02 spot=5"/>
    <text name="lacma.ent22" data="CreditCard on=ent13 spot=5"/>
    <text name="lacma.ent23" data="Book on=ent05 spot=4"/>
    <text name="lacma.ent24" data="TissueBox on=ent03 spot=4"/>
    <text name="lacma.ent25" data="Mug on=ent05 spot=3"/>
    <text name="lacma.ent26" data="CreditCard on=ent07 spot=0"/>
    <text name="lacma.ent27" data="Candle on=ent05 spot=2"/>
    <text name="lacma.ent28" data="Box on=ent02 spot=4"/>
    <text name="lacma.ent29" data="Watch on=ent03 spot=3"/>
    <text name="lacma.ent30" data="RemoteControl on=ent01 spot=0"/>
    <text name="lacma.ent31" data="Laptop on=ent02 spot=0"/>
  </custom>
  <keyframe>
    <key name="start" qpos="3.5 4.5 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
