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
      <geom name="ent02_v0" type="box" pos="0 0 0.46" size="0.387 0.3 0.46" rgba="0.1437 0.1281 0.221 1"/>
      <geom name="ent02_v1" type="box" pos="0 0.05 0.93" size="0.2709 0.18 0.01" rgba="0.1149 0.1025 0.1768 1"/>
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
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.344 0.3065 0.015" rgba="0.849 0.935 0.98 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.374 0.3365 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.374 0.3365 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.374 0.015 0.9" size="0.374 0.015 0.9" rgba="0.7216 0.7947 0.833 1"/>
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
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2985 0.015 0.16" size="0.2985 0.015 0.16" rgba="0.1355 0.0776 0.195 1"/>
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
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.3145 0.015 0.425" size="0.3145 0.015 0.425" rgba="0.5523 0.4558 0.3473 1"/>
      </body>
    </body>
    <body name="ent13" pos="6 0.237 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.222 0.35" size="0.2605 0.015 0.35" rgba="0.5579 0.4686 0.283 1"/>
      <geom name="ent13_left" type="box" pos="-0.2455 0 0.35" size="0.015 0.237 0.35" rgba="0.5579 0.4686 0.283 1"/>
      <geom name="ent13_right" type="box" pos="0.2455 0 0.35" size="0.015 0.237 0.35" rgba="0.5579 0.4686 0.283 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2305 0.207 0.015" rgba="0.5579 0.4686 0.283 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2305 0.207 0.015" rgba="0.5579 0.4686 0.283 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2605 0.237 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.252 0.35" size="0.2605 0.015 0.35" rgba="0.4742 0.3983 0.2406 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2005 0.207 0.015" rgba="0.3905 0.328 0.1981 1"/>
      </body>
    </body>
    <body name="ent14" pos="6.2615 2.6 0" euler="0 0 1.5708">
      <geom name="ent14_back" type="box" pos="0 -0.2235 0.35" size="0.2625 0.015 0.35" rgba="0.5594 0.4857 0.2496 1"/>
      <geom name="ent14_left" type="box" pos="-0.2475 0 0.35" size="0.015 0.2385 0.35" rgba="0.5594 0.4857 0.2496 1"/>
      <geom name="ent14_right" type="box" pos="0.2475 0 0.35" size="0.015 0.2385 0.35" rgba="0.5594 0.4857 0.2496 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.2325 0.2085 0.015" rgba="0.5594 0.4857 0.2496 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.2325 0.2085 0.015" rgba="0.5594 0.4857 0.2496 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.2625 0.2385 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.2535 0.35" size="0.2625 0.015 0.35" rgba="0.4755 0.4128 0.2121 1"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.2025 0.2085 0.015" rgba="0.3916 0.34 0.1747 1"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="0.12 1.2 0.937" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0365 0.0915 0.137" rgba="0.8286 0.8222 0.769 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0365 0.0915 0.137" rgba="0.8286 0.8222 0.769 1"/>
    </body>
    <body name="ent16" mocap="true" pos="5.977 0.9 0.0725" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.0425 0.0425 0.0425" rgba="0.7361 0.0865 0.0634 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.0425 0.0425 0.0425" rgba="0.7361 0.0865 0.0634 1"/>
    </body>
    <body name="ent17" mocap="true" pos="5 2.8685 0.7935" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.0865 0.0865 0.0335" rgba="0.3612 0.4841 0.8531 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.0865 0.0865 0.0335" rgba="0.3612 0.4841 0.8531 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.374 3.1355 0.08" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0455 0.0455 0.05" rgba="0.9434 0.8747 0.7873 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0455 0.0455 0.05" rgba="0.9434 0.8747 0.7873 1"/>
    </body>
    <body name="ent19" mocap="true" pos="4.249 4.38 0.9295" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.1435 0.019 0.0095" rgba="0.7406 0.7217 0.7654 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.1435 0.019 0.0095" rgba="0.7406 0.7217 0.7654 1"/>
    </body>
    <body name="ent20" mocap="true" pos="4.249 4.058 0.9565" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0525 0.0365 0.0365" rgba="0.6011 0.4873 0.2442 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0525 0.0365 0.0365" rgba="0.6011 0.4873 0.2442 1"/>
    </body>
    <body name="ent21" mocap="true" pos="1.15 4.38 1.2155" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.1305 0.1305 0.0155" rgba="0.9456 0.98 0.9141 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.1305 0.1305 0.0155" rgba="0.9456 0.98 0.9141 1"/>
    </body>
    <body name="ent22" mocap="true" pos="1.15 4.253 1.2315" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.026 0.026 0.0315" rgba="0.9146 0.8965 0.9187 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.026 0.026 0.0315" rgba="0.9146 0.8965 0.9187 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.48 2.45 0.9675" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.1365 0.1365 0.0275" rgba="0.1454 0.1603 0.1687 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.1365 0.1365 0.0275" rgba="0.1454 0.1603 0.1687 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.502 4.38 1.2605" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.126 0.0605 0.0605" rgba="0.8323 0.6994 0.3229 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.126 0.0605 0.0605" rgba="0.8323 0.6994 0.3229 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.9965 0.12 0.972" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.026 0.026 0.052" rgba="0.9296 0.9593 0.9772 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.026 0.026 0.052" rgba="0.9296 0.9593 0.9772 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.4 4.38 0.9585" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.055 0.0385 0.0385" rgba="0.5661 0.5286 0.3182 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.055 0.0385 0.0385" rgba="0.5661 0.5286 0.3182 1"/>
    </body>
    <body name="ent27" mocap="true" pos="6.173 2.6 0.101" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.1615 0.0215 0.011" rgba="0.6228 0.7548 0.7989 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.1615 0.0215 0.011" rgba="0.6228 0.7548 0.7989 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.798 4.253 1.2375" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.096 0.096 0.0375" rgba="0.2236 0.4799 0.8885 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.096 0.096 0.0375" rgba="0.2236 0.4799 0.8885 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2.9965 0.579 0.952" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.082 0.082 0.032" rgba="0.3649 0.5775 0.9165 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.082 0.082 0.032" rgba="0.3649 0.5775 0.9165 1"/>
    </body>
    <body name="ent30" mocap="true" pos="5.977 0.676 0.18" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.04 0.04 0.15" rgba="0.2483 0.3833 0.1748 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.04 0.04 0.15" rgba="0.2483 0.3833 0.1748 1"/>
    </body>
    <body name="ent31" mocap="true" pos="1.502 4.253 1.235" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.05 0.035 0.035" rgba="0.6399 0.4065 0.3094 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.05 0.035 0.035" rgba="0.6399 0.4065 0.3094 1"/>
    </body>
    <body name="ent32" mocap="true" pos="5.5625 2.2315 0.8205" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.1255 0.0605 0.0605" rgba="0.8796 0.6815 0.3114 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.1255 0.0605 0.0605" rgba="0.8796 0.6815 0.3114 1"/>
    </body>
    <body name="ent33" mocap="true" pos="0.12 2.183 0.9675" euler="0 0 -1.5708">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.1365 0.1365 0.0275" rgba="0.1976 0.1908 0.1952 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.1365 0.1365 0.0275" rgba="0.1976 0.1908 0.1952 1"/>
    </body>
    <body name="ent34" mocap="true" pos="5.9195 0.324 0.1" euler="0 0 0">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.086 0.0205 0.01" rgba="0.6954 0.7563 0.8025 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.086 0.0205 0.01" rgba="0.6954 0.7563 0.8025 1"/>
    </body>
    <body name="ent35" mocap="true" pos="3.6 0.12 1.008" euler="0 0 0">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.1275 0.1275 0.088" rgba="0.4876 0.445 0.5767 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.1275 0.1275 0.088" rgba="0.4876 0.445 0.5767 1"/>
    </body>
    <body name="ent36" mocap="true" pos="3.4 4.058 0.93" euler="0 0 3.1416">
      <geom name="ent36_box" type="box" pos="0 0 0" size="0.1525 0.0405 0.01" rgba="0.2289 0.196 0.2755 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 -50" size="0.1525 0.0405 0.01" rgba="0.2289 0.196 0.2755 1"/>
    </body>
    <body name="ent37" mocap="true" pos="4.2035 0.579 0.978" euler="0 0 0">
      <geom name="ent37_box" type="box" pos="0 0 -50" size="0.0385 0.0385 0.058" rgba="0.6537 0.8073 0.885 1"/>
      <geom name="ent37_ell" type="ellipsoid" pos="0 0 0" size="0.0385 0.0385 0.058" rgba="0.6537 0.8073 0.885 1"/>
    </body>
    <body name="ent38" mocap="true" pos="0.798 4.38 1.2545" euler="0 0 3.1416">
      <geom name="ent38_box" type="box" pos="0 0 0" size="0.0495 0.0495 0.0545" rgba="0.9626 0.9064 0.9052 1"/>
      <geom name="ent38_ell" type="ellipsoid" pos="0 0 -50" size="0.0495 0.0495 0.0545" rgba="0.9626 0.9064 0.9052 1"/>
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
    <text name="lacma.ent16" data="Apple on=ent10 spot=0"/>
    <text name="lacma.ent17" data="Bowl on=ent04 spot=0"/>
    <text name="lacma.ent18" data="Mug on=ent12 spot=2"/>
    <text name="lacma.ent19" data="Knife on=ent03 spot=4"/>
    <text name="lacma.ent20" data="Potato on=ent03 spot=1"/>
    <text name="lacma.ent21" data="Plate on=ent06 spot=3"/>
    <text name="lacma.ent22" data="Egg on=ent06 spot=0"/>
    <text name="lacma.ent23" data="Pan on=ent02 spot=0"/>
    <text name="lacma.ent24" data="Bread on=ent06 spot=4"/>
    <text name="lacma.ent25" data="SaltShaker on=ent00 spot=4"/>
    <text name="lacma.ent26" data="Potato on=ent03 spot=3"/>
    <text name="lacma.ent27" data="Knife on=ent14 spot=0"/>
    <text name="lacma.ent28" data="Bowl on=ent06 spot=2"/>
    <text name="lacma.ent29" data="Bowl on=ent00 spot=1"/>
    <text name="lacma.ent30" data="WineBottle on=ent10 spot=1"/>
    <text name="lacma.ent31" data="Potato on=ent06 spot=1"/>
    <text name="lacma.ent32" data="Bread on=ent04 spot=5"/>
    <text name="lacma.ent33" data="Pan on=ent02 spot=5"/>
    <text name="lacma.ent34" data="Spoon on=ent13 spot=1"/>
    <text name="lacma.ent35" data="Pot on=ent00 spot=3"/>
    <text name="lacma.ent36" data="Spatula on=ent03 spot=0"/>
    <text name="lacma.ent37" data="Cup on=ent00 spot=2"/>
    <text name="lacma.ent38" data="Mug on=ent06 spot=5"/>
  </custom>
  <keyframe>
    <key name="start" qpos="3 1.25 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
