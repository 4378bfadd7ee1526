<mujoco model="kitchen_010">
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
    <light name="sun" directional="true" pos="3.25 2.25 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.25 2.25 0" size="0 0 0.05" rgba="0.6757 0.7225 0.5982 1"/>
    <geom name="wall_s" type="box" pos="3.25 -0.05 1.3" size="3.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.8402 0.8234 0.8002 1"/>
    <geom name="wall_n" type="box" pos="3.25 4.55 1.3" size="3.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.8402 0.8234 0.8002 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.25 1.3" size="0.05 2.25 1.3" contype="0" conaffinity="1" rgba="0.8402 0.8234 0.8002 1"/>
    <geom name="wall_e" type="box" pos="6.55 2.25 1.3" size="0.05 2.25 1.3" contype="0" conaffinity="1" rgba="0.8402 0.8234 0.8002 1"/>
    <geom name="ceiling" type="box" pos="3.25 2.25 2.65" size="3.35 2.35 0.05" group="1" rgba="0.8822 0.8646 0.8402 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.6 0.3495 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="0.7235 0.3495 0.44" rgba="0.806 0.8091 0.7404 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="0.7235 0.3495 0.02" rgba="0.6448 0.6473 0.5923 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="0.7235 0.3495 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.3135 1.2 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.455 0.3135 0.4" rgba="0.8704 0.9314 0.8896 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2535 0.46" size="0.455 0.06 0.46" rgba="0.6963 0.7451 0.7117 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.455 0.3135 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.3 2.45 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.387 0.3 0.45" rgba="0.1437 0.1281 0.221 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.357 0.27 0.01" rgba="0.1149 0.1025 0.1768 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.387 0.3 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="3.4 4.219 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.969 0.281 0.44" rgba="0.8246 0.7 0.7438 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.969 0.281 0.02" rgba="0.6597 0.56 0.5951 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.969 0.281 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="5 2.55 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.6825 0.4385 0.025" rgba="0.5121 0.3021 0.2491 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.4095 0.2631 0.355" rgba="0.4097 0.2416 0.1993 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.6825 0.4385 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="6.3445 4.15 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1555 0.1555 0.26" rgba="0.3354 0.3284 0.2623 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1399 0.1399 0.015" rgba="0.2683 0.2627 0.2099 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1555 0.1555 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="1.15 4.3165 0" euler="0 0 3.1416">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.472 0.1835 0.58" rgba="0.6604 0.6155 0.4861 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.472 0.1835 0.02" rgba="0.5283 0.4924 0.3889 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.472 0.1835 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="6.1635 0.9 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.3215 0.9" size="0.374 0.015 0.9" rgba="0.849 0.935 0.98 1"/>
      <geom name="ent10_left" type="box" pos="-0.359 0 0.9" size="0.015 0.3365 0.9" rgba="0.849 0.935 0.98 1"/>
      <geom name="ent10_right" type="box" pos="0.359 0 0.9" size="0.015 0.3365 0.9" rgba="0.849 0.935 0.98 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.344 0.3065 0.015" rgba="0.849 0.935 0.98 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.344 0.3065 0.015" rgba="0.849 0.935 0.98 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.374 0.3365 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.374 0.3365 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="43.57" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.374 0.015 0.9" size="0.374 0.015 0.9" rgba="0.7216 0.7947 0.833 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="2.7495 4.283 0.92" euler="0 0 3.1416">
      <geom name="ent11_back" type="box" pos="0 -0.202 0.16" size="0.2985 0.015 0.16" rgba="0.1594 0.0913 0.2294 1"/>
      <geom name="ent11_left" type="box" pos="-0.2835 0 0.16" size="0.015 0.217 0.16" rgba="0.1594 0.0913 0.2294 1"/>
      <geom name="ent11_right" type="box" pos="0.2835 0 0.16" size="0.015 0.217 0.16" rgba="0.1594 0.0913 0.2294 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.2685 0.187 0.015" rgba="0.1594 0.0913 0.2294 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2685 0.187 0.015" rgba="0.1594 0.0913 0.2294 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.2985 0.217 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2985 0.217 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="42.31" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2985 0.015 0.16" size="0.2985 0.015 0.16" rgba="0.1355 0.0776 0.195 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="0.262 3.3 0" euler="0 0 -1.5708">
      <geom name="ent12_back" type="box" pos="0 -0.247 0.425" size="0.3145 0.015 0.425" rgba="0.6497 0.5363 0.4085 1"/>
      <geom name="ent12_left" type="box" pos="-0.2995 0 0.425" size="0.015 0.262 0.425" rgba="0.6497 0.5363 0.4085 1"/>
      <geom name="ent12_right" type="box" pos="0.2995 0 0.425" size="0.015 0.262 0.425" rgba="0.6497 0.5363 0.4085 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.2845 0.232 0.015" rgba="0.6497 0.5363 0.4085 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.2845 0.232 0.015" rgba="0.6497 0.5363 0.4085 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.3145 0.262 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.3145 0.262 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="42.56" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.3145 0.015 0.425" size="0.3145 0.015 0.425" rgba="0.5523 0.4558 0.3473 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="5.05 0.237 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.222 0.35" size="0.2605 0.015 0.35" rgba="0.533 0.3979 0.2759 1"/>
      <geom name="ent13_left" type="box" pos="-0.2455 0 0.35" size="0.015 0.237 0.35" rgba="0.533 0.3979 0.2759 1"/>
      <geom name="ent13_right" type="box" pos="0.2455 0 0.35" size="0.015 0.237 0.35" rgba="0.533 0.3979 0.2759 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2305 0.207 0.015" rgba="0.533 0.3979 0.2759 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2305 0.207 0.015" rgba="0.533 0.3979 0.2759 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2605 0.237 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.252 0.35" size="0.2605 0.015 0.35" rgba="0.4531 0.3382 0.2345 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2005 0.207 0.015" rgba="0.3731 0.2785 0.1931 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="5 4.2285 0" euler="0 0 3.1416">
      <geom name="ent14_back" type="box" pos="0 -0.2565 0.35" size="0.2985 0.015 0.35" rgba="0.5318 0.3561 0.2865 1"/>
      <geom name="ent14_left" type="box" pos="-0.2835 0 0.35" size="0.015 0.2715 0.35" rgba="0.5318 0.3561 0.2865 1"/>
      <geom name="ent14_right" type="box" pos="0.2835 0 0.35" size="0.015 0.2715 0.35" rgba="0.5318 0.3561 0.2865 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.2685 0.2415 0.015" rgba="0.5318 0.3561 0.2865 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.2685 0.2415 0.015" rgba="0.5318 0.3561 0.2865 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.2985 0.2715 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.2865 0.35" size="0.2985 0.015 0.35" rgba="0.452 0.3027 0.2435 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.2385 0.2415 0.015" rgba="0.3722 0.2493 0.2005 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="0.2467 1.2 0.9365" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0365 0.091 0.1365" rgba="0.7147 0.7934 0.7747 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0365 0.091 0.1365" rgba="0.7147 0.7934 0.7747 1"/>
    </body>
    <body name="ent16" mocap="true" pos="4.545 2.7692 0.797" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.037 0.037 0.037" rgba="0.8406 0.1217 0.1154 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.037" rgba="0.8406 0.1217 0.1154 1"/>
    </body>
    <body name="ent17" mocap="true" pos="4.0823 0.1747 0.9565" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.0945 0.0945 0.0365" rgba="0.3283 0.5011 0.8873 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.0945 0.0945 0.0365" rgba="0.3283 0.5011 0.8873 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.5615 4.219 0.9745" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0495 0.0495 0.0545" rgba="0.8956 0.9587 0.8141 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0495 0.0495 0.0545" rgba="0.8956 0.9587 0.8141 1"/>
    </body>
    <body name="ent19" mocap="true" pos="1.15 4.2247 1.2105" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.1565 0.021 0.0105" rgba="0.6913 0.6646 0.7265 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.1565 0.021 0.0105" rgba="0.6913 0.6646 0.7265 1"/>
    </body>
    <body name="ent20" mocap="true" pos="5 2.3308 0.798" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0545 0.038 0.038" rgba="0.5954 0.4603 0.2687 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0545 0.038 0.038" rgba="0.5954 0.4603 0.2687 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.6 0.5243 0.935" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.126 0.126 0.015" rgba="0.9119 0.9323 0.98 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.126 0.126 0.015" rgba="0.9119 0.9323 0.98 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.6 0.1747 0.949" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.024 0.024 0.029" rgba="0.9296 0.9293 0.8772 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.024 0.024 0.029" rgba="0.9296 0.9293 0.8772 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.8353 4.4083 1.211" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.099 0.0165 0.011" rgba="0.7658 0.6861 0.8586 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.099 0.0165 0.011" rgba="0.7658 0.6861 0.8586 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.378 3.4897 0.0895" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0545 0.0545 0.0595" rgba="0.8228 0.9548 0.8989 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0545 0.0545 0.0595" rgba="0.8228 0.9548 0.8989 1"/>
    </body>
    <body name="ent25" mocap="true" pos="4.545 2.3308 0.776" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.133 0.133 0.016" rgba="0.8817 0.8736 0.9299 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.133 0.133 0.016" rgba="0.8817 0.8736 0.9299 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.8845 4.219 0.983" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.042 0.042 0.063" rgba="0.7649 0.9275 0.98 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.042 0.042 0.063" rgba="0.7649 0.9275 0.98 1"/>
    </body>
    <body name="ent27" mocap="true" pos="3.1177 0.5243 0.935" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.125 0.125 0.015" rgba="0.98 0.98 0.9333 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.125 0.125 0.015" rgba="0.98 0.98 0.9333 1"/>
    </body>
    <body name="ent28" mocap="true" pos="5.455 2.7692 0.8085" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.024 0.024 0.0485" rgba="0.1899 0.0765 0.1594 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.024 0.024 0.0485" rgba="0.1899 0.0765 0.1594 1"/>
    </body>
    <body name="ent29" mocap="true" pos="5.455 2.3308 0.795" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.05 0.035 0.035" rgba="0.6629 0.4796 0.2815 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.05 0.035 0.035" rgba="0.6629 0.4796 0.2815 1"/>
    </body>
    <body name="ent30" mocap="true" pos="4.0823 0.5243 0.9345" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.119 0.119 0.0145" rgba="0.98 0.98 0.98 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.119 0.119 0.0145" rgba="0.98 0.98 0.98 1"/>
    </body>
    <body name="ent31" mocap="true" pos="3.1177 0.1747 1.0315" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.1015 0.081 0.1115" rgba="0.5623 0.5454 0.6563 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.1015 0.081 0.1115" rgba="0.5623 0.5454 0.6563 1"/>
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
    <text name="lacma.seed" data="10"/>
    <text name="lacma.size" data="6.5 4.5"/>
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
    <text name="lacma.ent15" data="Faucet on=ent01 spot=3"/>
    <text name="lacma.ent16" data="Apple on=ent04 spot=1"/>
    <text name="lacma.ent17" data="Bowl on=ent00 spot=5"/>
    <text name="lacma.ent18" data="Mug on=ent03 spot=0"/>
    <text name="lacma.ent19" data="Knife on=ent06 spot=0"/>
    <text name="lacma.ent20" data="Potato on=ent04 spot=3"/>
    <text name="lacma.ent21" data="Plate on=ent00 spot=0"/>
    <text name="lacma.ent22" data="Egg on=ent00 spot=3"/>
    <text name="lacma.ent23" data="Fork on=ent06 spot=5"/>
    <text name="lacma.ent24" data="Mug on=ent12 spot=1"/>
    <text name="lacma.ent25" data="Plate on=ent04 spot=4"/>
    <text name="lacma.ent26" data="Cup on=ent03 spot=2"/>
    <text name="lacma.ent27" data="Plate on=ent00 spot=1"/>
    <text name="lacma.ent28" data="PepperShaker on=ent04 spot=2"/>
    <text name="lacma.ent29" data="Potato on=ent04 spot=5"/>
    <text name="lacma.ent30" data="Plate on=ent00 spot=2"/>
    <text name="lacma.ent31" data="Kettle on=ent00 spot=4"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2 1.25 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
