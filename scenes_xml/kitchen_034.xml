<mujoco model="kitchen_034">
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
    <light name="sun" directional="true" pos="3 2.75 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3 2.75 0" size="0 0 0.05" rgba="0.6976 0.665 0.6126 1"/>
    <geom name="wall_s" type="box" pos="3 -0.05 1.3" size="3.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.9001 0.8129 0.7777 1"/>
    <geom name="wall_n" type="box" pos="3 5.55 1.3" size="3.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.9001 0.8129 0.7777 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.75 1.3" size="0.05 2.75 1.3" contype="0" conaffinity="1" rgba="0.9001 0.8129 0.7777 1"/>
    <geom name="wall_e" type="box" pos="6.05 2.75 1.3" size="0.05 2.75 1.3" contype="0" conaffinity="1" rgba="0.9001 0.8129 0.7777 1"/>
    <geom name="ceiling" type="box" pos="3 2.75 2.65" size="3.1 2.85 0.05" group="1" rgba="0.9451 0.8536 0.8166 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="4.05 5.1965 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="0.873 0.3035 0.44" rgba="0.7435 0.6834 0.7952 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="0.873 0.3035 0.02" rgba="0.5948 0.5467 0.6362 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="0.873 0.3035 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.55 5.231 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.3905 0.269 0.4" rgba="0.8616 0.7926 0.8544 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.209 0.46" size="0.3905 0.06 0.46" rgba="0.6893 0.6341 0.6835 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.3905 0.269 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="5.6855 2 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.4055 0.3145 0.45" rgba="0.1535 0.1951 0.173 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.3755 0.2845 0.01" rgba="0.1228 0.1561 0.1384 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.4055 0.3145 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="1.25 0.283 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.7545 0.283 0.44" rgba="0.7549 0.8149 0.7278 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.7545 0.283 0.02" rgba="0.604 0.6519 0.5822 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.7545 0.283 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2 2.65 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.685 0.4405 0.025" rgba="0.5834 0.4392 0.1514 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.411 0.2643 0.355" rgba="0.4667 0.3513 0.1211 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.685 0.4405 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="5.845 4.1 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.155 0.155 0.26" rgba="0.3246 0.4139 0.2276 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1395 0.1395 0.015" rgba="0.2597 0.3311 0.1821 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.155 0.155 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="4.25 0.1565 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.403 0.1565 0.58" rgba="0.7233 0.5416 0.4247 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.403 0.1565 0.02" rgba="0.5786 0.4332 0.3398 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.403 0.1565 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.401 1.25 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.386 0.9" size="0.4455 0.015 0.9" rgba="0.9095 0.8279 0.8561 1"/>
      <geom name="ent10_left" type="box" pos="-0.4305 0 0.9" size="0.015 0.401 0.9" rgba="0.9095 0.8279 0.8561 1"/>
      <geom name="ent10_right" type="box" pos="0.4305 0 0.9" size="0.015 0.401 0.9" rgba="0.9095 0.8279 0.8561 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.4155 0.371 0.015" rgba="0.9095 0.8279 0.8561 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.4155 0.371 0.015" rgba="0.9095 0.8279 0.8561 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.4455 0.401 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.4455 0.401 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="44.98" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.4455 0.015 0.9" size="0.4455 0.015 0.9" rgba="0.773 0.7037 0.7277 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="3.4415 5.322 0.92" euler="0 0 3.1416">
      <geom name="ent11_back" type="box" pos="0 -0.163 0.16" size="0.2445 0.015 0.16" rgba="0.2184 0.0827 0.1082 1"/>
      <geom name="ent11_left" type="box" pos="-0.2295 0 0.16" size="0.015 0.178 0.16" rgba="0.2184 0.0827 0.1082 1"/>
      <geom name="ent11_right" type="box" pos="0.2295 0 0.16" size="0.015 0.178 0.16" rgba="0.2184 0.0827 0.1082 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.2145 0.148 0.015" rgba="0.2184 0.0827 0.1082 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2145 0.148 0.015" rgba="0.2184 0.0827 0.1082 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.2445 0.178 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2445 0.178 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.56" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2445 0.015 0.16" size="0.2445 0.015 0.16" rgba="0.1856 0.0703 0.092 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="3.15 0.227 0" euler="0 0 0">
      <geom name="ent12_back" type="box" pos="0 -0.212 0.425" size="0.272 0.015 0.425" rgba="0.641 0.4356 0.3585 1"/>
      <geom name="ent12_left" type="box" pos="-0.257 0 0.425" size="0.015 0.227 0.425" rgba="0.641 0.4356 0.3585 1"/>
      <geom name="ent12_right" type="box" pos="0.257 0 0.425" size="0.015 0.227 0.425" rgba="0.641 0.4356 0.3585 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.242 0.197 0.015" rgba="0.641 0.4356 0.3585 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.242 0.197 0.015" rgba="0.641 0.4356 0.3585 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.272 0.227 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.272 0.227 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="41.93" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.272 0.015 0.425" size="0.272 0.015 0.425" rgba="0.5448 0.3703 0.3048 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="0.238 3.35 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.223 0.35" size="0.262 0.015 0.35" rgba="0.4767 0.3651 0.3147 1"/>
      <geom name="ent13_left" type="box" pos="-0.247 0 0.35" size="0.015 0.238 0.35" rgba="0.4767 0.3651 0.3147 1"/>
      <geom name="ent13_right" type="box" pos="0.247 0 0.35" size="0.015 0.238 0.35" rgba="0.4767 0.3651 0.3147 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.232 0.208 0.015" rgba="0.4767 0.3651 0.3147 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.232 0.208 0.015" rgba="0.4767 0.3651 0.3147 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.262 0.238 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.253 0.35" size="0.262 0.015 0.35" rgba="0.4052 0.3104 0.2675 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.202 0.208 0.015" rgba="0.3337 0.2556 0.2203 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="2.3 5.2535 0" euler="0 0 3.1416">
      <geom name="ent14_back" type="box" pos="0 -0.2315 0.35" size="0.271 0.015 0.35" rgba="0.5664 0.3556 0.3378 1"/>
      <geom name="ent14_left" type="box" pos="-0.256 0 0.35" size="0.015 0.2465 0.35" rgba="0.5664 0.3556 0.3378 1"/>
      <geom name="ent14_right" type="box" pos="0.256 0 0.35" size="0.015 0.2465 0.35" rgba="0.5664 0.3556 0.3378 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.241 0.2165 0.015" rgba="0.5664 0.3556 0.3378 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.241 0.2165 0.015" rgba="0.5664 0.3556 0.3378 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.271 0.2465 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.2615 0.35" size="0.271 0.015 0.35" rgba="0.4814 0.3023 0.2871 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.211 0.2165 0.015" rgba="0.3965 0.2489 0.2365 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="0.2897 5.2755 0.9415" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.038 0.0945 0.1415" rgba="0.672 0.7757 0.7423 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.038 0.0945 0.1415" rgba="0.672 0.7757 0.7423 1"/>
    </body>
    <body name="ent16" mocap="true" pos="4.632 5.0448 0.9595" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.0395 0.0395 0.0395" rgba="0.7651 0.0813 0.0991 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.0395 0.0395 0.0395" rgba="0.7651 0.0813 0.0991 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.753 0.4245 0.9545" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.089 0.089 0.0345" rgba="0.3482 0.46 0.8016 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.089 0.089 0.0345" rgba="0.3482 0.46 0.8016 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.15 0.1285 0.09" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0545 0.0545 0.06" rgba="0.8837 0.82 0.8577 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0545 0.0545 0.06" rgba="0.8837 0.82 0.8577 1"/>
    </body>
    <body name="ent19" mocap="true" pos="4.05 5.3482 0.9305" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.1585 0.021 0.0105" rgba="0.6294 0.6604 0.8092 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.1585 0.021 0.0105" rgba="0.6294 0.6604 0.8092 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.9813 0.0783 1.235" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.05 0.035 0.035" rgba="0.5424 0.4874 0.3067 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.05 0.035 0.035" rgba="0.5424 0.4874 0.3067 1"/>
    </body>
    <body name="ent21" mocap="true" pos="4.632 5.3482 0.9355" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.128 0.128 0.0155" rgba="0.98 0.98 0.98 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.128 0.128 0.0155" rgba="0.98 0.98 0.98 1"/>
    </body>
    <body name="ent22" mocap="true" pos="4.25 0.0783 1.2325" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.027 0.027 0.0325" rgba="0.8993 0.9218 0.7951 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.027 0.027 0.0325" rgba="0.8993 0.9218 0.7951 1"/>
    </body>
    <body name="ent23" mocap="true" pos="4.5187 0.2347 1.2835" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0325 0.0325 0.0835" rgba="0.3714 0.7075 0.3374 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0325 0.0325 0.0835" rgba="0.3714 0.7075 0.3374 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.25 0.4245 0.927" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0925 0.014 0.007" rgba="0.7606 0.8245 0.8143 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0925 0.014 0.007" rgba="0.7606 0.8245 0.8143 1"/>
    </body>
    <body name="ent25" mocap="true" pos="4.5187 0.0783 1.2515" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0255 0.0255 0.0515" rgba="0.9261 0.9755 0.98 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0255 0.0255 0.0515" rgba="0.9261 0.9755 0.98 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.9813 0.2347 1.2855" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0335 0.0335 0.0855" rgba="0.4052 0.7122 0.3546 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0335 0.0335 0.0855" rgba="0.4052 0.7122 0.3546 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.747 0.1415 1.0755" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0415 0.0415 0.1555" rgba="0.1425 0.3836 0.1568 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0415 0.0415 0.1555" rgba="0.1425 0.3836 0.1568 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.2202 3.1067 0.771" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.163 0.0435 0.011" rgba="0.2359 0.1314 0.2404 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.163 0.0435 0.011" rgba="0.2359 0.1314 0.2404 1"/>
    </body>
    <body name="ent29" mocap="true" pos="1.25 0.1415 0.93" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.152 0.0405 0.01" rgba="0.2396 0.1702 0.2111 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.152 0.0405 0.01" rgba="0.2396 0.1702 0.2111 1"/>
    </body>
    <body name="ent30" mocap="true" pos="2.2202 2.1933 0.804" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.044 0.044 0.044" rgba="0.8651 0.1397 0.1502 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.044 0.044 0.044" rgba="0.8651 0.1397 0.1502 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.747 0.4245 0.9585" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.0985 0.0985 0.0385" rgba="0.335 0.5227 0.8069 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.0985 0.0985 0.0385" rgba="0.335 0.5227 0.8069 1"/>
    </body>
    <body name="ent32" mocap="true" pos="4.05 5.0448 0.929" euler="0 0 3.1416">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.081 0.0135 0.009" rgba="0.7326 0.7498 0.7276 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.081 0.0135 0.009" rgba="0.7326 0.7498 0.7276 1"/>
    </body>
    <body name="ent33" mocap="true" pos="2.2202 2.65 0.767" euler="0 0 1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.096 0.0145 0.007" rgba="0.8199 0.7358 0.7997 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.096 0.0145 0.007" rgba="0.8199 0.7358 0.7997 1"/>
    </body>
    <body name="ent34" mocap="true" pos="1.753 0.1415 0.949" euler="0 0 0">
      <geom name="ent34_box" type="box" pos="0 0 -50" size="0.024 0.024 0.029" rgba="0.9286 0.9602 0.8658 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 0" size="0.024 0.024 0.029" rgba="0.9286 0.9602 0.8658 1"/>
    </body>
    <body name="ent35" mocap="true" pos="0.3767 3.249 0.099" euler="0 0 -1.5708">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.081 0.0135 0.009" rgba="0.693 0.7051 0.8488 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.081 0.0135 0.009" rgba="0.693 0.7051 0.8488 1"/>
    </body>
    <body name="ent36" mocap="true" pos="1.7798 3.1067 0.788" euler="0 0 1.5708">
      <geom name="ent36_box" type="box" pos="0 0 0" size="0.14 0.0375 0.028" rgba="0.3236 0.3763 0.3612 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 -50" size="0.14 0.0375 0.028" rgba="0.3236 0.3763 0.3612 1"/>
    </body>
    <body name="ent37" mocap="true" pos="4.25 0.2347 1.2475" euler="0 0 0">
      <geom name="ent37_box" type="box" pos="0 0 -50" size="0.024 0.024 0.0475" rgba="0.8821 0.9389 0.9441 1"/>
      <geom name="ent37_ell" type="ellipsoid" pos="0 0 0" size="0.024 0.024 0.0475" rgba="0.8821 0.9389 0.9441 1"/>
    </body>
    <body name="ent38" mocap="true" pos="1.7798 2.1933 0.805" euler="0 0 1.5708">
      <geom name="ent38_box" type="box" pos="0 0 -50" size="0.0225 0.0225 0.045" rgba="0.9113 0.9546 0.98 1"/>
      <geom name="ent38_ell" type="ellipsoid" pos="0 0 0" size="0.0225 0.0225 0.045" rgba="0.9113 0.9546 0.98 1"/>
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
    <text name="lacma.seed" data="34"/>
    <text name="lacma.size" data="6 5.5"/>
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
    <text name="lacma.ent16" data="Apple on=ent00 spot=1"/>
    <text name="lacma.ent17" data="Bowl on=ent03 spot=2"/>
    <text name="lacma.ent18" data="Mug on=ent12 spot=3"/>
    <text name="lacma.ent19" data="Knife on=ent00 spot=3"/>
    <text name="lacma.ent20" data="Potato on=ent06 spot=4"/>
    <text name="lacma.ent21" data="Plate on=ent00 spot=4"/>
    <text name="lacma.ent22" data="Egg on=ent06 spot=3"/>
    <text name="lacma.ent23" data="SoapBottle on=ent06 spot=2"/>
    <text name="lacma.ent24" data="ButterKnife on=ent03 spot=0"/>
    <text name="lacma.ent25" data="SaltShaker on=ent06 spot=5"/>
    <text name="lacma.ent26" data="SoapBottle on=ent06 spot=1"/>
    <text name="lacma.ent27" data="WineBottle on=ent03 spot=4"/>
    <text name="lacma.ent28" data="Spatula on=ent04 spot=5"/>
    <text name="lacma.ent29" data="Spatula on=ent03 spot=3"/>
    <text name="lacma.ent30" data="Apple on=ent04 spot=4"/>
    <text name="lacma.ent31" data="Bowl on=ent03 spot=1"/>
    <text name="lacma.ent32" data="Fork on=ent00 spot=0"/>
    <text name="lacma.ent33" data="ButterKnife on=ent04 spot=3"/>
    <text name="lacma.ent34" data="Egg on=ent03 spot=5"/>
    <text name="lacma.ent35" data="Fork on=ent13 spot=1"/>
    <text name="lacma.ent36" data="Ladle on=ent04 spot=2"/>
    <text name="lacma.ent37" data="SaltShaker on=ent06 spot=0"/>
    <text name="lacma.ent38" data="SaltShaker on=ent04 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="5.5 1.25 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
