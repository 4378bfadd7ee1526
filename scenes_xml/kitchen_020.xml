<mujoco model="kitchen_020">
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
    <light name="sun" directional="true" pos="2.875 2.25 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.875 2.25 0" size="0 0 0.05" rgba="0.6998 0.6433 0.614 1"/>
    <geom name="wall_s" type="box" pos="2.875 -0.05 1.3" size="2.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8926 0.8949 0.8249 1"/>
    <geom name="wall_n" type="box" pos="2.875 4.55 1.3" size="2.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8926 0.8949 0.8249 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.25 1.3" size="0.05 2.25 1.3" contype="0" conaffinity="1" rgba="0.8926 0.8949 0.8249 1"/>
    <geom name="wall_e" type="box" pos="5.8 2.25 1.3" size="0.05 2.25 1.3" contype="0" conaffinity="1" rgba="0.8926 0.8949 0.8249 1"/>
    <geom name="ceiling" type="box" pos="2.875 2.25 2.65" size="2.975 2.35 0.05" group="1" rgba="0.9373 0.9397 0.8662 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.7 0.282 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="0.618 0.282 0.44" rgba="0.7245 0.6877 0.7343 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="0.618 0.282 0.02" rgba="0.5796 0.5502 0.5874 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="0.618 0.282 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="1.55 0.3265 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.474 0.3265 0.4" rgba="0.9108 0.8759 0.9555 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2665 0.46" size="0.474 0.06 0.46" rgba="0.7287 0.7007 0.7644 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.474 0.3265 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="4.5 4.2 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.46" size="0.3875 0.3 0.46" rgba="0.1782 0.1708 0.2516 1"/>
      <geom name="ent02_v1" type="box" pos="0 0.05 0.93" size="0.2712 0.18 0.01" rgba="0.1425 0.1366 0.2013 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.3875 0.3 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.282 3.1 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.984 0.282 0.44" rgba="0.7266 0.707 0.7728 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.984 0.282 0.02" rgba="0.5813 0.5656 0.6183 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.984 0.282 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.1 2.6 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.7425 0.4775 0.025" rgba="0.6024 0.3025 0.2383 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.4455 0.2865 0.355" rgba="0.4819 0.242 0.1907 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.7425 0.4775 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="2.85 4.3415 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1585 0.1585 0.26" rgba="0.373 0.2899 0.3593 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1426 0.1426 0.015" rgba="0.2984 0.2319 0.2874 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1585 0.1585 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="5.427 0.75 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.308 0.9" size="0.359 0.015 0.9" rgba="0.9537 0.9193 0.98 1"/>
      <geom name="ent10_left" type="box" pos="-0.344 0 0.9" size="0.015 0.323 0.9" rgba="0.9537 0.9193 0.98 1"/>
      <geom name="ent10_right" type="box" pos="0.344 0 0.9" size="0.015 0.323 0.9" rgba="0.9537 0.9193 0.98 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.329 0.293 0.015" rgba="0.9537 0.9193 0.98 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.329 0.293 0.015" rgba="0.9537 0.9193 0.98 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.359 0.323 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.359 0.323 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.359 0.015 0.9" size="0.359 0.015 0.9" rgba="0.8106 0.7814 0.833 1"/>
      </body>
    </body>
    <body name="ent11" pos="0.1735 2.3745 0.92" euler="0 0 -1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.1585 0.16" size="0.2385 0.015 0.16" rgba="0.1779 0.1299 0.1539 1"/>
      <geom name="ent11_left" type="box" pos="-0.2235 0 0.16" size="0.015 0.1735 0.16" rgba="0.1779 0.1299 0.1539 1"/>
      <geom name="ent11_right" type="box" pos="0.2235 0 0.16" size="0.015 0.1735 0.16" rgba="0.1779 0.1299 0.1539 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.2085 0.1435 0.015" rgba="0.1779 0.1299 0.1539 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2085 0.1435 0.015" rgba="0.1779 0.1299 0.1539 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.2385 0.1735 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2385 0.1735 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2385 0.015 0.16" size="0.2385 0.015 0.16" rgba="0.1513 0.1104 0.1308 1"/>
      </body>
    </body>
    <body name="ent12" pos="0.2455 1.65 0" euler="0 0 -1.5708">
      <geom name="ent12_back" type="box" pos="0 -0.2305 0.425" size="0.295 0.015 0.425" rgba="0.5921 0.5602 0.3131 1"/>
      <geom name="ent12_left" type="box" pos="-0.28 0 0.425" size="0.015 0.2455 0.425" rgba="0.5921 0.5602 0.3131 1"/>
      <geom name="ent12_right" type="box" pos="0.28 0 0.425" size="0.015 0.2455 0.425" rgba="0.5921 0.5602 0.3131 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.265 0.2155 0.015" rgba="0.5921 0.5602 0.3131 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.265 0.2155 0.015" rgba="0.5921 0.5602 0.3131 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.295 0.2455 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.295 0.2455 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.295 0.015 0.425" size="0.295 0.015 0.425" rgba="0.5033 0.4762 0.2661 1"/>
      </body>
    </body>
    <body name="ent13" pos="4.15 0.2245 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.2095 0.35" size="0.247 0.015 0.35" rgba="0.5561 0.3567 0.2807 1"/>
      <geom name="ent13_left" type="box" pos="-0.232 0 0.35" size="0.015 0.2245 0.35" rgba="0.5561 0.3567 0.2807 1"/>
      <geom name="ent13_right" type="box" pos="0.232 0 0.35" size="0.015 0.2245 0.35" rgba="0.5561 0.3567 0.2807 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.217 0.1945 0.015" rgba="0.5561 0.3567 0.2807 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.217 0.1945 0.015" rgba="0.5561 0.3567 0.2807 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.247 0.2245 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2395 0.35" size="0.247 0.015 0.35" rgba="0.4727 0.3032 0.2386 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.187 0.1945 0.015" rgba="0.3893 0.2497 0.1965 1"/>
      </body>
    </body>
    <body name="ent14" pos="5.5005 3.25 0" euler="0 0 1.5708">
      <geom name="ent14_back" type="box" pos="0 -0.2345 0.35" size="0.2745 0.015 0.35" rgba="0.481 0.4232 0.3603 1"/>
      <geom name="ent14_left" type="box" pos="-0.2595 0 0.35" size="0.015 0.2495 0.35" rgba="0.481 0.4232 0.3603 1"/>
      <geom name="ent14_right" type="box" pos="0.2595 0 0.35" size="0.015 0.2495 0.35" rgba="0.481 0.4232 0.3603 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.2445 0.2195 0.015" rgba="0.481 0.4232 0.3603 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.2445 0.2195 0.015" rgba="0.481 0.4232 0.3603 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.2745 0.2495 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.2645 0.35" size="0.2745 0.015 0.35" rgba="0.4088 0.3597 0.3062 1"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.2145 0.2195 0.015" rgba="0.3367 0.2962 0.2522 1"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="1.196 0.533 0.946" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.039 0.0975 0.146" rgba="0.7249 0.803 0.7561 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.039 0.0975 0.146" rgba="0.7249 0.803 0.7561 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.7425 1.9775 0.801" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.041 0.041 0.041" rgba="0.7787 0.1605 0.0324 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.041 0.041 0.041" rgba="0.7787 0.1605 0.0324 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.444 3.964 0.955" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.0895 0.0895 0.035" rgba="0.2853 0.5033 0.9282 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.0895 0.0895 0.035" rgba="0.2853 0.5033 0.9282 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.15 1.795 0.0835" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0485 0.0485 0.0535" rgba="0.9241 0.8782 0.8144 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0485 0.0485 0.0535" rgba="0.9241 0.8782 0.8144 1"/>
    </body>
    <body name="ent19" mocap="true" pos="4.083 0.15 0.0995" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.145 0.0195 0.0095" rgba="0.7367 0.6722 0.7712 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.145 0.0195 0.0095" rgba="0.7367 0.6722 0.7712 1"/>
    </body>
    <body name="ent20" mocap="true" pos="2.7 0.444 0.957" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.053 0.037 0.037" rgba="0.5469 0.3903 0.2842 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.053 0.037 0.037" rgba="0.5469 0.3903 0.2842 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.202 0.444 0.934" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.1175 0.1175 0.014" rgba="0.98 0.9167 0.9437 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.1175 0.1175 0.014" rgba="0.98 0.9167 0.9437 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.198 0.444 0.9525" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.027 0.027 0.0325" rgba="0.9626 0.98 0.8471 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.027 0.027 0.0325" rgba="0.9626 0.98 0.8471 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.12 3.964 1.0825" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0435 0.0435 0.1625" rgba="0.2064 0.4045 0.2436 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0435 0.0435 0.1625" rgba="0.2064 0.4045 0.2436 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.4575 2.6 0.7875" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.1385 0.037 0.0275" rgba="0.3049 0.2421 0.3588 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.1385 0.037 0.0275" rgba="0.3049 0.2421 0.3588 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.444 3.1 0.952" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.16 0.0425 0.032" rgba="0.3104 0.3352 0.3203 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.16 0.0425 0.032" rgba="0.3104 0.3352 0.3203 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.12 3.1 0.9655" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.023 0.023 0.0455" rgba="0.92 0.8986 0.98 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.023 0.023 0.0455" rgba="0.92 0.8986 0.98 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.202 0.12 0.9765" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.0515 0.0515 0.0565" rgba="0.8509 0.9096 0.8258 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.0515 0.0515 0.0565" rgba="0.8509 0.9096 0.8258 1"/>
    </body>
    <body name="ent28" mocap="true" pos="3.198 0.12 0.9695" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.045 0.045 0.0495" rgba="0.9253 0.9063 0.9159 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.045 0.045 0.0495" rgba="0.9253 0.9063 0.9159 1"/>
    </body>
    <body name="ent29" mocap="true" pos="1.904 0.533 0.818" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.045 0.0315 0.018" rgba="0.9489 0.7806 0.1236 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.045 0.0315 0.018" rgba="0.9489 0.7806 0.1236 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.444 2.236 0.966" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.023 0.023 0.046" rgba="0.0804 0.0895 0.158 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.023 0.023 0.046" rgba="0.0804 0.0895 0.158 1"/>
    </body>
    <body name="ent31" mocap="true" pos="2.7 0.12 1.0135" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.0365 0.0365 0.0935" rgba="0.3259 0.629 0.3265 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.0365 0.0365 0.0935" rgba="0.3259 0.629 0.3265 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.341 1.65 0.046" euler="0 0 -1.5708">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.134 0.134 0.016" rgba="0.9689 0.8814 0.98 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.134 0.134 0.016" rgba="0.9689 0.8814 0.98 1"/>
    </body>
    <body name="ent33" mocap="true" pos="1.7425 3.2225 0.7975" euler="0 0 1.5708">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.0375 0.0375 0.0375" rgba="0.8054 0.0228 0.0566 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.0375 0.0375 0.0375" rgba="0.8054 0.0228 0.0566 1"/>
    </body>
    <body name="ent34" mocap="true" pos="5.401 3.25 0.098" euler="0 0 1.5708">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.1095 0.0165 0.008" rgba="0.8147 0.7389 0.8871 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.1095 0.0165 0.008" rgba="0.8147 0.7389 0.8871 1"/>
    </body>
    <body name="ent35" mocap="true" pos="2.4575 1.9775 0.8055" euler="0 0 1.5708">
      <geom name="ent35_box" type="box" pos="0 0 -50" size="0.0225 0.0225 0.0455" rgba="0.98 0.886 0.9002 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 0" size="0.0225 0.0225 0.0455" rgba="0.98 0.886 0.9002 1"/>
    </body>
    <body name="ent36" mocap="true" pos="5.254 0.959 0.066" euler="0 0 1.5708">
      <geom name="ent36_box" type="box" pos="0 0 -50" size="0.0415 0.0415 0.036" rgba="0.949 0.1396 0.071 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 0" size="0.0415 0.0415 0.036" rgba="0.949 0.1396 0.071 1"/>
    </body>
    <body name="ent37" mocap="true" pos="4.5 4.02 0.9695" euler="0 0 3.1416">
      <geom name="ent37_box" type="box" pos="0 0 -50" size="0.148 0.148 0.0295" rgba="0.1253 0.1849 0.1586 1"/>
      <geom name="ent37_ell" type="ellipsoid" pos="0 0 0" size="0.148 0.148 0.0295" rgba="0.1253 0.1849 0.1586 1"/>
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
    <text name="lacma.seed" data="20"/>
    <text name="lacma.size" data="5.75 4.5"/>
    <text name="lacma.ent00" data="CounterTop"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="StoveBurner"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="DiningTable"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent10" data="Fridge"/>
    <text name="lacma.ent11" data="Microwave"/>
    <text name="lacma.ent12" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=1"/>
    <text name="lacma.ent16" data="Apple on=ent04 spot=1"/>
    <text name="lacma.ent17" data="Bowl on=ent03 spot=1"/>
    <text name="lacma.ent18" data="Mug on=ent12 spot=4"/>
    <text name="lacma.ent19" data="Knife on=ent13 spot=4"/>
    <text name="lacma.ent20" data="Potato on=ent00 spot=0"/>
    <text name="lacma.ent21" data="Plate on=ent00 spot=1"/>
    <text name="lacma.ent22" data="Egg on=ent00 spot=2"/>
    <text name="lacma.ent23" data="WineBottle on=ent03 spot=4"/>
    <text name="lacma.ent24" data="Ladle on=ent04 spot=3"/>
    <text name="lacma.ent25" data="Ladle on=ent03 spot=0"/>
    <text name="lacma.ent26" data="SaltShaker on=ent03 spot=3"/>
    <text name="lacma.ent27" data="Mug on=ent00 spot=4"/>
    <text name="lacma.ent28" data="Mug on=ent00 spot=5"/>
    <text name="lacma.ent29" data="DishSponge on=ent01 spot=2"/>
    <text name="lacma.ent30" data="PepperShaker on=ent03 spot=2"/>
    <text name="lacma.ent31" data="SoapBottle on=ent00 spot=3"/>
    <text name="lacma.ent32" data="Plate on=ent12 spot=0"/>
    <text name="lacma.ent33" data="Apple on=ent04 spot=2"/>
    <text name="lacma.ent34" data="ButterKnife on=ent14 spot=0"/>
    <text name="lacma.ent35" data="SaltShaker on=ent04 spot=4"/>
    <text name="lacma.ent36" data="Tomato on=ent10 spot=2"/>
    <text name="lacma.ent37" data="Pan on=ent02 spot=0"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.75 3.75 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
