<mujoco model="living_room_012">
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
    <light name="sun" directional="true" pos="3.625 2 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.625 2 0" size="0 0 0.05" rgba="0.5947 0.4167 0.2736 1"/>
    <geom name="wall_s" type="box" pos="3.625 -0.05 1.3" size="3.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8558 0.8785 0.8191 1"/>
    <geom name="wall_n" type="box" pos="3.625 4.05 1.3" size="3.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8558 0.8785 0.8191 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2 1.3" size="0.05 2 1.3" contype="0" conaffinity="1" rgba="0.8558 0.8785 0.8191 1"/>
    <geom name="wall_e" type="box" pos="7.3 2 1.3" size="0.05 2 1.3" contype="0" conaffinity="1" rgba="0.8558 0.8785 0.8191 1"/>
    <geom name="ceiling" type="box" pos="3.625 2 2.65" size="3.725 2.1 0.05" group="1" rgba="0.8985 0.9224 0.86 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.4055 2.95 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="0.9015 0.3055 0.225" rgba="0.3196 0.3486 0.6409 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.3055 0.4" size="0.9015 0.1 0.4" rgba="0.2557 0.2789 0.5127 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="0.9015 0.4055 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="1.65 3.751 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.775 0.249 0.255" rgba="0.2768 0.2686 0.3253 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.775 0.249 0.02" rgba="0.2214 0.2149 0.2603 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.775 0.249 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="4.75 1.95 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.481 0.2885 0.025" rgba="0.4554 0.2416 0.114 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.2886 0.1731 0.2" rgba="0.3643 0.1933 0.0912 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.481 0.2885 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.2535 0.3 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2535 0.2535 0.025" rgba="0.632 0.3901 0.3053 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1521 0.1521 0.275" rgba="0.5056 0.312 0.2443 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2535 0.2535 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="6.9755 2.65 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.43" size="0.6035 0.2745 0.43" rgba="0.3528 0.237 0.1209 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.88" size="0.6035 0.2745 0.02" rgba="0.2822 0.1896 0.0967 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.45" size="0.6035 0.2745 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="7.049 3.7 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.201 0.201 0.26" rgba="0.2436 0.2832 0.3624 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1809 0.1809 0.015" rgba="0.1948 0.2265 0.2899 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.201 0.201 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="1.8 0.213 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.575" size="0.213 0.213 0.025" rgba="0.6736 0.4123 0.3456 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.275" size="0.1278 0.1278 0.275" rgba="0.5389 0.3298 0.2765 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.3" size="0.213 0.213 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="5.95 0.257 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.242 0.425" size="0.3085 0.015 0.425" rgba="0.6727 0.5175 0.3173 1"/>
      <geom name="ent10_left" type="box" pos="-0.2935 0 0.425" size="0.015 0.257 0.425" rgba="0.6727 0.5175 0.3173 1"/>
      <geom name="ent10_right" type="box" pos="0.2935 0 0.425" size="0.015 0.257 0.425" rgba="0.6727 0.5175 0.3173 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2785 0.227 0.015" rgba="0.6727 0.5175 0.3173 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2785 0.227 0.015" rgba="0.6727 0.5175 0.3173 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.3085 0.257 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3085 0.257 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.46" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3085 0.015 0.425" size="0.3085 0.015 0.425" rgba="0.5718 0.4399 0.2697 1" mass="1"/>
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
    <body name="ent13" pos="7.0005 1.5 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2345 0.35" size="0.274 0.015 0.35" rgba="0.5581 0.4779 0.3247 1"/>
      <geom name="ent13_left" type="box" pos="-0.259 0 0.35" size="0.015 0.2495 0.35" rgba="0.5581 0.4779 0.3247 1"/>
      <geom name="ent13_right" type="box" pos="0.259 0 0.35" size="0.015 0.2495 0.35" rgba="0.5581 0.4779 0.3247 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.244 0.2195 0.015" rgba="0.5581 0.4779 0.3247 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.244 0.2195 0.015" rgba="0.5581 0.4779 0.3247 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.274 0.2495 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2645 0.35" size="0.274 0.015 0.35" rgba="0.4744 0.4062 0.276 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.214 0.2195 0.015" rgba="0.3907 0.3345 0.2273 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="7.002 0.248 0.813" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.178 0.178 0.813" rgba="0.8983 0.7698 0.7259 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.178 0.178 0.813" rgba="0.8983 0.7698 0.7259 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.3528 2.349 0.57" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.168 0.144 0.12" rgba="0.6711 0.6016 0.351 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.168 0.144 0.12" rgba="0.6711 0.6016 0.351 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.1267 0.469 0.613" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.026 0.094 0.013" rgba="0.1014 0.1625 0.1065 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.026 0.094 0.013" rgba="0.1014 0.1625 0.1065 1"/>
    </body>
    <body name="ent18" mocap="true" pos="7.0005 1.607 0.1005" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0365 0.021 0.0105" rgba="0.8637 0.6986 0.3052 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0365 0.021 0.0105" rgba="0.8637 0.6986 0.3052 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.0375 3.751 0.5555" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.045 0.029 0.0055" rgba="0.2028 0.5711 0.736 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.045 0.029 0.0055" rgba="0.2028 0.5711 0.736 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.1267 0.3 0.7335" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.067 0.067 0.1335" rgba="0.3242 0.5844 0.5994 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.067 0.067 0.1335" rgba="0.3242 0.5844 0.5994 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.2958 3.751 0.5685" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.102 0.074 0.0185" rgba="0.5736 0.2142 0.3127 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.102 0.074 0.0185" rgba="0.5736 0.2142 0.3127 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.3803 0.131 0.613" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0255 0.0925 0.013" rgba="0.0765 0.1848 0.1173 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0255 0.0925 0.013" rgba="0.0765 0.1848 0.1173 1"/>
    </body>
    <body name="ent23" mocap="true" pos="7.1128 3.0523 0.908" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.0415 0.0775 0.008" rgba="0.1258 0.1652 0.1573 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.0415 0.0775 0.008" rgba="0.1258 0.1652 0.1573 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.6583 2.95 0.46" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.1465 0.0975 0.01" rgba="0.7707 0.9019 0.7479 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.1465 0.0975 0.01" rgba="0.7707 0.9019 0.7479 1"/>
    </body>
    <body name="ent25" mocap="true" pos="4.4293 1.8057 0.462" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0245 0.0875 0.012" rgba="0.085 0.1689 0.1017 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0245 0.0875 0.012" rgba="0.085 0.1689 0.1017 1"/>
    </body>
    <body name="ent26" mocap="true" pos="6.8382 2.65 0.947" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.094 0.0565 0.047" rgba="0.6404 0.6842 0.8116 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.094 0.0565 0.047" rgba="0.6404 0.6842 0.8116 1"/>
    </body>
    <body name="ent27" mocap="true" pos="6.8542 1.607 0.0975" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.025 0.025 0.0075" rgba="0.6681 0.6044 0.1999 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.025 0.025 0.0075" rgba="0.6681 0.6044 0.1999 1"/>
    </body>
    <body name="ent28" mocap="true" pos="4.75 1.8057 0.4705" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.113 0.082 0.0205" rgba="0.6079 0.1281 0.3073 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.113 0.082 0.0205" rgba="0.6079 0.1281 0.3073 1"/>
    </body>
    <body name="ent29" mocap="true" pos="1.0042 3.751 0.571" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.116 0.0845 0.021" rgba="0.6388 0.2112 0.3258 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.116 0.0845 0.021" rgba="0.6388 0.2112 0.3258 1"/>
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
    <text name="lacma.room_type" data="living_room"/>
    <text name="lacma.seed" data="12"/>
    <text name="lacma.size" data="7.25 4"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Dresser"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="SideTable"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent00 spot=5"/>
    <text name="lacma.ent17" data="RemoteControl on=ent03 spot=4"/>
    <text name="lacma.ent18" data="KeyChain on=ent13 spot=3"/>
    <text name="lacma.ent19" data="CreditCard on=ent01 spot=2"/>
    <text name="lacma.ent20" data="Vase on=ent03 spot=3"/>
    <text name="lacma.ent21" data="Book on=ent01 spot=4"/>
    <text name="lacma.ent22" data="RemoteControl on=ent03 spot=2"/>
    <text name="lacma.ent23" data="CellPhone on=ent04 spot=5"/>
    <text name="lacma.ent24" data="Newspaper on=ent00 spot=0"/>
    <text name="lacma.ent25" data="RemoteControl on=ent02 spot=4"/>
    <text name="lacma.ent26" data="TissueBox on=ent04 spot=0"/>
    <text name="lacma.ent27" data="Watch on=ent13 spot=1"/>
    <text name="lacma.ent28" data="Book on=ent02 spot=3"/>
    <text name="lacma.ent29" data="Book on=ent01 spot=5"/>
  </custom>
  <keyframe>
    <key name="start" qpos="6 1.5 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
