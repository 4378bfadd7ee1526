<mujoco model="living_room_009">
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
    <light name="sun" directional="true" pos="3.125 2.625 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.125 2.625 0" size="0 0 0.05" rgba="0.5159 0.4432 0.2544 1"/>
    <geom name="wall_s" type="box" pos="3.125 -0.05 1.3" size="3.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.8309 0.8747 0.762 1"/>
    <geom name="wall_n" type="box" pos="3.125 5.3 1.3" size="3.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.8309 0.8747 0.762 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.625 1.3" size="0.05 2.625 1.3" contype="0" conaffinity="1" rgba="0.8309 0.8747 0.762 1"/>
    <geom name="wall_e" type="box" pos="6.3 2.625 1.3" size="0.05 2.625 1.3" contype="0" conaffinity="1" rgba="0.8309 0.8747 0.762 1"/>
    <geom name="ceiling" type="box" pos="3.125 2.625 2.65" size="3.225 2.725 0.05" group="1" rgba="0.8725 0.9184 0.8001 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.4 4.7835 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="1.0365 0.3665 0.225" rgba="0.2754 0.355 0.6491 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.3665 0.4" size="1.0365 0.1 0.4" rgba="0.2204 0.284 0.5193 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="1.0365 0.4665 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="1.5 0.227 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.707 0.227 0.255" rgba="0.2204 0.2365 0.3342 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.707 0.227 0.02" rgba="0.1763 0.1892 0.2674 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.707 0.227 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="4 1.8 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.517 0.3105 0.025" rgba="0.518 0.2625 0.2287 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.3102 0.1863 0.2" rgba="0.4144 0.21 0.1829 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.517 0.3105 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="5.9955 4.75 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2545 0.2545 0.025" rgba="0.5954 0.4974 0.322 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1527 0.1527 0.275" rgba="0.4763 0.3979 0.2576 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2545 0.2545 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="4.65 0.1885 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.485 0.1885 0.58" rgba="0.709 0.4909 0.3939 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.485 0.1885 0.02" rgba="0.5672 0.3928 0.3151 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.485 0.1885 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="1.55 5.091 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.159 0.159 0.26" rgba="0.3579 0.3123 0.3406 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1431 0.1431 0.015" rgba="0.2863 0.2499 0.2725 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.159 0.159 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="1.95 2.1 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.19" size="0.277 0.277 0.19" rgba="0.5766 0.3349 0.6216 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.4" size="0.277 0.277 0.02" rgba="0.4613 0.2679 0.4973 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.21" size="0.277 0.277 0.21" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3.8 0.2385 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.2235 0.425" size="0.286 0.015 0.425" rgba="0.5485 0.4913 0.4204 1"/>
      <geom name="ent10_left" type="box" pos="-0.271 0 0.425" size="0.015 0.2385 0.425" rgba="0.5485 0.4913 0.4204 1"/>
      <geom name="ent10_right" type="box" pos="0.271 0 0.425" size="0.015 0.2385 0.425" rgba="0.5485 0.4913 0.4204 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.256 0.2085 0.015" rgba="0.5485 0.4913 0.4204 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.256 0.2085 0.015" rgba="0.5485 0.4913 0.4204 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.286 0.2385 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.286 0.2385 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.12" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.286 0.015 0.425" size="0.286 0.015 0.425" rgba="0.4663 0.4176 0.3574 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="6.0035 2.8 0" euler="0 0 1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.2315 0.275" size="0.2465 0.015 0.275" rgba="0.3251 0.3047 0.4096 1"/>
      <geom name="ent11_left" type="box" pos="-0.2315 0 0.275" size="0.015 0.2465 0.275" rgba="0.3251 0.3047 0.4096 1"/>
      <geom name="ent11_right" type="box" pos="0.2315 0 0.275" size="0.015 0.2465 0.275" rgba="0.3251 0.3047 0.4096 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.535" size="0.2165 0.2165 0.015" rgba="0.3251 0.3047 0.4096 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2165 0.2165 0.015" rgba="0.3251 0.3047 0.4096 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.275" size="0.2465 0.2465 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2465 0.2465 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.59" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2465 0.015 0.275" size="0.2465 0.015 0.275" rgba="0.2763 0.259 0.3482 1" mass="1"/>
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
    <body name="ent13" pos="0.2795 2.1 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2645 0.35" size="0.3075 0.015 0.35" rgba="0.4855 0.382 0.2882 1"/>
      <geom name="ent13_left" type="box" pos="-0.2925 0 0.35" size="0.015 0.2795 0.35" rgba="0.4855 0.382 0.2882 1"/>
      <geom name="ent13_right" type="box" pos="0.2925 0 0.35" size="0.015 0.2795 0.35" rgba="0.4855 0.382 0.2882 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2775 0.2495 0.015" rgba="0.4855 0.382 0.2882 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2775 0.2495 0.015" rgba="0.4855 0.382 0.2882 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.3075 0.2795 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2945 0.35" size="0.3075 0.015 0.35" rgba="0.4127 0.3247 0.245 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2475 0.2495 0.015" rgba="0.3399 0.2674 0.2018 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.2575 4.9925 0.8585" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1875 0.1875 0.8585" rgba="0.7756 0.811 0.6301 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1875 0.1875 0.8585" rgba="0.7756 0.811 0.6301 1"/>
    </body>
    <body name="ent16" mocap="true" pos="4.091 4.8667 0.585" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.189 0.162 0.135" rgba="0.6845 0.6542 0.4604 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.189 0.162 0.135" rgba="0.6845 0.6542 0.4604 1"/>
    </body>
    <body name="ent17" mocap="true" pos="5.9955 4.8773 0.6125" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0255 0.0915 0.0125" rgba="0.132 0.1793 0.0734 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0255 0.0915 0.0125" rgba="0.132 0.1793 0.0734 1"/>
    </body>
    <body name="ent18" mocap="true" pos="4.3267 0.0942 1.21" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0355 0.02 0.01" rgba="0.8638 0.77 0.2827 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0355 0.02 0.01" rgba="0.8638 0.77 0.2827 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.9108 0.227 0.555" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0435 0.028 0.005" rgba="0.2591 0.4629 0.8512 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0435 0.028 0.005" rgba="0.2591 0.4629 0.8512 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.6553 1.9552 0.588" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.069 0.069 0.138" rgba="0.2928 0.5213 0.5788 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.069 0.069 0.138" rgba="0.2928 0.5213 0.5788 1"/>
    </body>
    <body name="ent21" mocap="true" pos="1.1465 0.227 0.571" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.116 0.0845 0.021" rgba="0.6063 0.173 0.2391 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.116 0.0845 0.021" rgba="0.6063 0.173 0.2391 1"/>
    </body>
    <body name="ent22" mocap="true" pos="5.8258 4.8773 0.6045" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0395 0.0255 0.0045" rgba="0.2797 0.5506 0.7647 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0395 0.0255 0.0045" rgba="0.2797 0.5506 0.7647 1"/>
    </body>
    <body name="ent23" mocap="true" pos="4.3267 0.2828 1.208" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0265 0.0265 0.008" rgba="0.7119 0.6398 0.2009 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0265 0.0265 0.008" rgba="0.7119 0.6398 0.2009 1"/>
    </body>
    <body name="ent24" mocap="true" pos="3.6553 1.6448 0.583" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.064 0.064 0.133" rgba="0.6963 0.7344 0.657 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.064 0.064 0.133" rgba="0.6963 0.7344 0.657 1"/>
    </body>
    <body name="ent25" mocap="true" pos="5.9955 4.6227 0.653" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.048 0.048 0.053" rgba="0.9758 0.8841 0.8838 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.048 0.048 0.053" rgba="0.9758 0.8841 0.8838 1"/>
    </body>
    <body name="ent26" mocap="true" pos="6.1652 4.8773 0.646" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.092 0.055 0.046" rgba="0.5944 0.7626 0.7802 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.092 0.055 0.046" rgba="0.5944 0.7626 0.7802 1"/>
    </body>
    <body name="ent27" mocap="true" pos="4.3447 1.6448 0.464" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.1595 0.1125 0.014" rgba="0.281 0.3087 0.3141 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.1595 0.1125 0.014" rgba="0.281 0.3087 0.3141 1"/>
    </body>
    <body name="ent28" mocap="true" pos="1.3822 0.227 0.557" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0375 0.0705 0.007" rgba="0.1499 0.0957 0.1262 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0375 0.0705 0.007" rgba="0.1499 0.0957 0.1262 1"/>
    </body>
    <body name="ent29" mocap="true" pos="4 1.9552 0.5755" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0605 0.0605 0.1255" rgba="0.81 0.6811 0.5546 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0605 0.0605 0.1255" rgba="0.81 0.6811 0.5546 1"/>
    </body>
    <body name="ent30" mocap="true" pos="4.65 0.2828 1.206" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0745 0.006 0.006" rgba="0.0431 0.2341 0.667 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0745 0.006 0.006" rgba="0.0431 0.2341 0.667 1"/>
    </body>
    <body name="ent31" mocap="true" pos="4.3447 1.9552 0.5" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.0455 0.0455 0.05" rgba="0.8429 0.9717 0.8291 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.0455 0.0455 0.05" rgba="0.8429 0.9717 0.8291 1"/>
    </body>
    <body name="ent32" mocap="true" pos="4.9733 0.2828 1.2365" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.094 0.094 0.0365" rgba="0.3326 0.5672 0.921 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.094 0.094 0.0365" rgba="0.3326 0.5672 0.921 1"/>
    </body>
    <body name="ent33" mocap="true" pos="6.1652 4.6227 0.605" euler="0 0 1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.085 0.005 0.005" rgba="0.98 0.7727 0.1073 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.085 0.005 0.005" rgba="0.98 0.7727 0.1073 1"/>
    </body>
    <body name="ent34" mocap="true" pos="0.2795 1.9762 0.0995" euler="0 0 -1.5708">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.0325 0.0185 0.0095" rgba="0.8854 0.7481 0.3326 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.0325 0.0185 0.0095" rgba="0.8854 0.7481 0.3326 1"/>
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
    <text name="lacma.seed" data="9"/>
    <text name="lacma.size" data="6.25 5.25"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="Ottoman"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent11" data="Safe"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent00 spot=4"/>
    <text name="lacma.ent17" data="RemoteControl on=ent03 spot=3"/>
    <text name="lacma.ent18" data="KeyChain on=ent04 spot=4"/>
    <text name="lacma.ent19" data="CreditCard on=ent01 spot=4"/>
    <text name="lacma.ent20" data="Vase on=ent02 spot=1"/>
    <text name="lacma.ent21" data="Book on=ent01 spot=2"/>
    <text name="lacma.ent22" data="CreditCard on=ent03 spot=1"/>
    <text name="lacma.ent23" data="Watch on=ent04 spot=1"/>
    <text name="lacma.ent24" data="Statue on=ent02 spot=4"/>
    <text name="lacma.ent25" data="Mug on=ent03 spot=2"/>
    <text name="lacma.ent26" data="TissueBox on=ent03 spot=5"/>
    <text name="lacma.ent27" data="Laptop on=ent02 spot=5"/>
    <text name="lacma.ent28" data="CellPhone on=ent01 spot=0"/>
    <text name="lacma.ent29" data="Statue on=ent02 spot=0"/>
    <text name="lacma.ent30" data="Pen on=ent04 spot=0"/>
    <text name="lacma.ent31" data="Mug on=ent02 spot=2"/>
    <text name="lacma.ent32" data="Bowl on=ent04 spot=2"/>
    <text name="lacma.ent33" data="Pencil on=ent03 spot=4"/>
    <text name="lacma.ent34" data="KeyChain on=ent13 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="3 3.5 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
