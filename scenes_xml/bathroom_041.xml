<mujoco model="bathroom_041">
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
    <light name="sun" directional="true" pos="1.75 1.625 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.75 1.625 0" size="0 0 0.05" rgba="0.8267 0.8313 0.8485 1"/>
    <geom name="wall_s" type="box" pos="1.75 -0.05 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8123 0.8046 0.7868 1"/>
    <geom name="wall_n" type="box" pos="1.75 3.3 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8123 0.8046 0.7868 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.625 1.3" size="0.05 1.625 1.3" contype="0" conaffinity="1" rgba="0.8123 0.8046 0.7868 1"/>
    <geom name="wall_e" type="box" pos="3.55 1.625 1.3" size="0.05 1.625 1.3" contype="0" conaffinity="1" rgba="0.8123 0.8046 0.7868 1"/>
    <geom name="ceiling" type="box" pos="1.75 1.625 2.65" size="1.85 1.725 0.05" group="1" rgba="0.8529 0.8449 0.8261 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.45 2.8915 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1383 0.2585 0.21" rgba="0.8858 0.9057 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.2585 0.375" size="0.2305 0.1 0.375" rgba="0.7086 0.7246 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.2305 0.3585 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="2.8 0.302 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4385 0.302 0.4" rgba="0.8217 0.7935 0.8318 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.242 0.46" size="0.4385 0.06 0.46" rgba="0.6574 0.6348 0.6655 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4385 0.302 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3.14 2.2 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.7205 0.36 0.075" rgba="0.98 0.9636 0.9529 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.31 0.275" size="0.7205 0.05 0.275" rgba="0.784 0.7709 0.7624 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.7205 0.36 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.2655 1.55 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.8245 0.2655 0.44" rgba="0.729 0.7455 0.7468 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.8245 0.2655 0.02" rgba="0.5832 0.5964 0.5974 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.8245 0.2655 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="1 3.094 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.156 0.156 0.26" rgba="0.3299 0.2863 0.2291 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1404 0.1404 0.015" rgba="0.2639 0.2291 0.1833 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.156 0.156 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="1.8 3.1885 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 -0.0415 0.85" size="0.205 0.02 0.25" rgba="0.632 0.7052 0.7911 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.205 0.0615 0.02" rgba="0.5056 0.5641 0.6328 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.205 0.0615 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="1.55 0.2265 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.2115 0.425" size="0.272 0.015 0.425" rgba="0.6311 0.5427 0.4201 1"/>
      <geom name="ent10_left" type="box" pos="-0.257 0 0.425" size="0.015 0.2265 0.425" rgba="0.6311 0.5427 0.4201 1"/>
      <geom name="ent10_right" type="box" pos="0.257 0 0.425" size="0.015 0.2265 0.425" rgba="0.6311 0.5427 0.4201 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.242 0.1965 0.015" rgba="0.6311 0.5427 0.4201 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.242 0.1965 0.015" rgba="0.6311 0.5427 0.4201 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.272 0.2265 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.272 0.2265 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.93" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.272 0.015 0.425" size="0.272 0.015 0.425" rgba="0.5364 0.4613 0.3571 1" mass="1"/>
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
    <body name="ent13" pos="3.2175 1 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2675 0.35" size="0.3105 0.015 0.35" rgba="0.5342 0.4204 0.2381 1"/>
      <geom name="ent13_left" type="box" pos="-0.2955 0 0.35" size="0.015 0.2825 0.35" rgba="0.5342 0.4204 0.2381 1"/>
      <geom name="ent13_right" type="box" pos="0.2955 0 0.35" size="0.015 0.2825 0.35" rgba="0.5342 0.4204 0.2381 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2805 0.2525 0.015" rgba="0.5342 0.4204 0.2381 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2805 0.2525 0.015" rgba="0.5342 0.4204 0.2381 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.3105 0.2825 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2975 0.35" size="0.3105 0.015 0.35" rgba="0.4541 0.3574 0.2024 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2505 0.2525 0.015" rgba="0.3739 0.2943 0.1667 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="3.0923 0.483 0.953" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.041 0.102 0.153" rgba="0.7462 0.8284 0.7353 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.041 0.102 0.153" rgba="0.7462 0.8284 0.7353 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.3808 2.9638 0.436" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.048 0.032 0.016" rgba="0.98 0.7536 0.8521 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.048 0.032 0.016" rgba="0.98 0.7536 0.8521 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.935 2.2 0.161" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.1355 0.1355 0.011" rgba="0.4965 0.2214 0.6448 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.1355 0.1355 0.011" rgba="0.4965 0.2214 0.6448 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.2655 1.9623 0.976" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.056 0.056 0.056" rgba="0.9341 0.9354 0.98 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.056 0.056 0.056" rgba="0.9341 0.9354 0.98 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.2655 0.8629 1.0575" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.044 0.044 0.1375" rgba="0.1281 0.484 0.8928 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.044 0.044 0.1375" rgba="0.1281 0.484 0.8928 1"/>
    </body>
    <body name="ent20" mocap="true" pos="1.7658 3.1885 1.2875" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.163 0.027 0.2175" rgba="0.245 0.6432 0.8485 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.163 0.027 0.2175" rgba="0.245 0.6432 0.8485 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.8 0.241 0.8215" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.0535 0.0375 0.0215" rgba="0.98 0.8866 0.1308 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.0535 0.0375 0.0215" rgba="0.98 0.8866 0.1308 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.2655 1.4126 0.931" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.1345 0.1345 0.011" rgba="0.5764 0.2964 0.6022 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.1345 0.1345 0.011" rgba="0.5764 0.2964 0.6022 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.5077 0.483 0.814" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.042 0.028 0.014" rgba="0.8845 0.7103 0.8036 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.042 0.028 0.014" rgba="0.8845 0.7103 0.8036 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.2655 2.2371 1.034" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0365 0.0365 0.114" rgba="0.1881 0.4491 0.9605 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0365 0.0365 0.114" rgba="0.1881 0.4491 0.9605 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.3808 2.7915 0.567" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.059 0.059 0.147" rgba="0.247 0.5461 0.2933 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.059 0.059 0.147" rgba="0.247 0.5461 0.2933 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.2655 1.1377 0.938" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.045 0.0315 0.018" rgba="0.9199 0.9166 0.1899 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.045 0.0315 0.018" rgba="0.9199 0.9166 0.1899 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.935 2.6803 0.2235" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0365 0.0365 0.0735" rgba="0.9667 0.872 0.7547 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0365 0.0365 0.0735" rgba="0.9667 0.872 0.7547 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.5192 2.9638 0.54" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0385 0.0385 0.12" rgba="0.1465 0.4469 0.8573 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0385 0.0385 0.12" rgba="0.1465 0.4469 0.8573 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2.5077 0.241 0.8185" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.046 0.0325 0.0185" rgba="0.8861 0.8178 0.163 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.046 0.0325 0.0185" rgba="0.8861 0.8178 0.163 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.2655 1.6874 0.938" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0455 0.032 0.018" rgba="0.98 0.7898 0.132 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0455 0.032 0.018" rgba="0.98 0.7898 0.132 1"/>
    </body>
    <body name="ent31" mocap="true" pos="3.245 2.6803 0.365" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.0715 0.0715 0.215" rgba="0.4213 0.1588 0.1014 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.0715 0.0715 0.215" rgba="0.4213 0.1588 0.1014 1"/>
    </body>
    <body name="ent32" mocap="true" pos="3.245 1.7197 0.3895" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.08 0.08 0.2395" rgba="0.499 0.1554 0.0555 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.08 0.08 0.2395" rgba="0.499 0.1554 0.0555 1"/>
    </body>
    <body name="ent33" mocap="true" pos="2.935 1.7197 0.161" euler="0 0 1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.1355 0.1355 0.011" rgba="0.5042 0.3023 0.5248 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.1355 0.1355 0.011" rgba="0.5042 0.3023 0.5248 1"/>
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
    <text name="lacma.seed" data="41"/>
    <text name="lacma.size" data="3.5 3.25"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=2"/>
    <text name="lacma.ent16" data="SoapBar on=ent00 spot=5"/>
    <text name="lacma.ent17" data="Cloth on=ent02 spot=0"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent03 spot=2"/>
    <text name="lacma.ent19" data="SprayBottle on=ent03 spot=5"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=1"/>
    <text name="lacma.ent21" data="DishSponge on=ent01 spot=3"/>
    <text name="lacma.ent22" data="Cloth on=ent03 spot=1"/>
    <text name="lacma.ent23" data="SoapBar on=ent01 spot=1"/>
    <text name="lacma.ent24" data="SprayBottle on=ent03 spot=4"/>
    <text name="lacma.ent25" data="ScrubBrush on=ent00 spot=3"/>
    <text name="lacma.ent26" data="DishSponge on=ent03 spot=3"/>
    <text name="lacma.ent27" data="Candle on=ent02 spot=2"/>
    <text name="lacma.ent28" data="SprayBottle on=ent00 spot=4"/>
    <text name="lacma.ent29" data="DishSponge on=ent01 spot=4"/>
    <text name="lacma.ent30" data="DishSponge on=ent03 spot=0"/>
    <text name="lacma.ent31" data="Plunger on=ent02 spot=5"/>
    <text name="lacma.ent32" data="Plunger on=ent02 spot=4"/>
    <text name="lacma.ent33" data="Cloth on=ent02 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.25 1.75 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
