<mujoco model="bathroom_037">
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
    <light name="sun" directional="true" pos="2 1.625 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2 1.625 0" size="0 0 0.05" rgba="0.8036 0.7632 0.7965 1"/>
    <geom name="wall_s" type="box" pos="2 -0.05 1.3" size="2.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8171 0.7989 0.745 1"/>
    <geom name="wall_n" type="box" pos="2 3.3 1.3" size="2.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8171 0.7989 0.745 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.625 1.3" size="0.05 1.625 1.3" contype="0" conaffinity="1" rgba="0.8171 0.7989 0.745 1"/>
    <geom name="wall_e" type="box" pos="4.05 1.625 1.3" size="0.05 1.625 1.3" contype="0" conaffinity="1" rgba="0.8171 0.7989 0.745 1"/>
    <geom name="ceiling" type="box" pos="2 1.625 2.65" size="2.1 1.725 0.05" group="1" rgba="0.8579 0.8389 0.7822 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.45 0.339 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1308 0.239 0.21" rgba="0.98 0.9537 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.239 0.375" size="0.218 0.1 0.375" rgba="0.784 0.7629 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.218 0.339 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="3.45 0.269 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.3905 0.269 0.4" rgba="0.7945 0.8098 0.9418 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.209 0.46" size="0.3905 0.06 0.46" rgba="0.6356 0.6478 0.7535 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.3905 0.269 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.1 2.802 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.896 0.448 0.075" rgba="0.98 0.9344 0.9572 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.398 0.275" size="0.896 0.05 0.275" rgba="0.784 0.7475 0.7658 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.896 0.448 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="1.8 0.3005 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.054 0.3005 0.44" rgba="0.7808 0.7717 0.7986 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.054 0.3005 0.02" rgba="0.6247 0.6173 0.6389 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.054 0.3005 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.8295 2.95 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1705 0.1705 0.26" rgba="0.2499 0.2798 0.3037 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1535 0.1535 0.015" rgba="0.1999 0.2239 0.243 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1705 0.1705 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="3.35 3.194 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 -0.036 0.85" size="0.1875 0.02 0.25" rgba="0.777 0.7249 0.7551 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.1875 0.056 0.02" rgba="0.6216 0.5799 0.6041 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.1875 0.056 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.245 1.55 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.23 0.425" size="0.294 0.015 0.425" rgba="0.6837 0.4311 0.4354 1"/>
      <geom name="ent10_left" type="box" pos="-0.279 0 0.425" size="0.015 0.245 0.425" rgba="0.6837 0.4311 0.4354 1"/>
      <geom name="ent10_right" type="box" pos="0.279 0 0.425" size="0.015 0.245 0.425" rgba="0.6837 0.4311 0.4354 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.264 0.215 0.015" rgba="0.6837 0.4311 0.4354 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.264 0.215 0.015" rgba="0.6837 0.4311 0.4354 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.294 0.245 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.294 0.245 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.294 0.015 0.425" size="0.294 0.015 0.425" rgba="0.5812 0.3665 0.3701 1"/>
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
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.15 0.015 0.15" size="0.15 0.015 0.15" rgba="0.425 0.425 0.425 1"/>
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
    <body name="ent13" pos="3.7515 0.9 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2335 0.35" size="0.2735 0.015 0.35" rgba="0.6162 0.4887 0.2624 1"/>
      <geom name="ent13_left" type="box" pos="-0.2585 0 0.35" size="0.015 0.2485 0.35" rgba="0.6162 0.4887 0.2624 1"/>
      <geom name="ent13_right" type="box" pos="0.2585 0 0.35" size="0.015 0.2485 0.35" rgba="0.6162 0.4887 0.2624 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2435 0.2185 0.015" rgba="0.6162 0.4887 0.2624 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2435 0.2185 0.015" rgba="0.6162 0.4887 0.2624 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2735 0.2485 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2635 0.35" size="0.2735 0.015 0.35" rgba="0.5237 0.4154 0.223 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2135 0.2185 0.015" rgba="0.4313 0.3421 0.1836 1"/>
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
    <body name="ent15" mocap="true" pos="3.7205 0.12 0.945" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0385 0.0965 0.145" rgba="0.7106 0.7343 0.8366 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0385 0.0965 0.145" rgba="0.7106 0.7343 0.8366 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.876 2.474 0.164" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.0415 0.0275 0.014" rgba="0.9342 0.7529 0.7447 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.0415 0.0275 0.014" rgba="0.9342 0.7529 0.7447 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.734 0.12 0.929" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.114 0.114 0.009" rgba="0.4729 0.3595 0.5534 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.114 0.114 0.009" rgba="0.4729 0.3595 0.5534 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.45 0.15 0.4785" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.0585 0.0585 0.0585" rgba="0.9211 0.9291 0.98 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.0585 0.0585 0.0585" rgba="0.9211 0.9291 0.98 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.5308 0.528 0.541" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.0385 0.0385 0.121" rgba="0.1392 0.5306 0.904 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.0385 0.0385 0.121" rgba="0.1392 0.5306 0.904 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.2125 3.2 1.2855" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.1615 0.027 0.2155" rgba="0.2905 0.5297 0.8609 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.1615 0.027 0.2155" rgba="0.2905 0.5297 0.8609 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.7205 0.418 0.8195" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.0485 0.034 0.0195" rgba="0.9597 0.8004 0.2345 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.0485 0.034 0.0195" rgba="0.9597 0.8004 0.2345 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.734 0.481 0.993" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0365 0.0365 0.073" rgba="0.98 0.829 0.678 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0365 0.0365 0.073" rgba="0.98 0.829 0.678 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.1 3.13 0.1605" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.129 0.129 0.0105" rgba="0.5413 0.2671 0.5379 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.129 0.129 0.0105" rgba="0.5413 0.2671 0.5379 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.8 0.481 0.9705" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.101 0.0605 0.0505" rgba="0.5409 0.7603 0.8856 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.101 0.0605 0.0505" rgba="0.5409 0.7603 0.8856 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.866 0.481 1.0555" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.054 0.054 0.1355" rgba="0.2744 0.5254 0.3261 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.054 0.054 0.1355" rgba="0.2744 0.5254 0.3261 1"/>
    </body>
    <body name="ent26" mocap="true" pos="1.324 3.13 0.219" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0345 0.0345 0.069" rgba="0.9542 0.8493 0.826 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0345 0.0345 0.069" rgba="0.9542 0.8493 0.826 1"/>
    </body>
    <body name="ent27" mocap="true" pos="3.45 0.12 0.8205" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.051 0.0355 0.0205" rgba="0.98 0.9126 0.1454 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.051 0.0355 0.0205" rgba="0.98 0.9126 0.1454 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.866 0.12 0.975" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.1095 0.0655 0.055" rgba="0.6371 0.6743 0.8128 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.1095 0.0655 0.055" rgba="0.6371 0.6743 0.8128 1"/>
    </body>
    <body name="ent29" mocap="true" pos="3.2125 3.188 1.2735" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.1525 0.0255 0.2035" rgba="0.321 0.549 0.894 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.1525 0.0255 0.2035" rgba="0.321 0.549 0.894 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.1795 0.12 0.8215" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0545 0.038 0.0215" rgba="0.9233 0.8178 0.1845 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0545 0.038 0.0215" rgba="0.9233 0.8178 0.1845 1"/>
    </body>
    <body name="ent31" mocap="true" pos="3.1795 0.418 0.8145" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.0435 0.029 0.0145" rgba="0.9122 0.694 0.789 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.0435 0.029 0.0145" rgba="0.9122 0.694 0.789 1"/>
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
    <text name="lacma.room_type" data="bathroom"/>
    <text name="lacma.seed" data="37"/>
    <text name="lacma.size" data="4 3.25"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=5"/>
    <text name="lacma.ent16" data="SoapBar on=ent02 spot=1"/>
    <text name="lacma.ent17" data="Cloth on=ent03 spot=5"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent00 spot=3"/>
    <text name="lacma.ent19" data="SprayBottle on=ent00 spot=2"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=5"/>
    <text name="lacma.ent21" data="DishSponge on=ent01 spot=2"/>
    <text name="lacma.ent22" data="Candle on=ent03 spot=2"/>
    <text name="lacma.ent23" data="Cloth on=ent02 spot=3"/>
    <text name="lacma.ent24" data="TissueBox on=ent03 spot=0"/>
    <text name="lacma.ent25" data="ScrubBrush on=ent03 spot=1"/>
    <text name="lacma.ent26" data="Candle on=ent02 spot=5"/>
    <text name="lacma.ent27" data="DishSponge on=ent01 spot=3"/>
    <text name="lacma.ent28" data="TissueBox on=ent03 spot=4"/>
    <text name="lacma.ent29" data="HandTowel on=ent05 spot=2"/>
    <text name="lacma.ent30" data="DishSponge on=ent01 spot=4"/>
    <text name="lacma.ent31" data="SoapBar on=ent01 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="0.75 2.75 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
