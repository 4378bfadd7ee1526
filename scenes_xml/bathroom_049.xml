<mujoco model="bathroom_049">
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
    <light name="sun" directional="true" pos="1.5 1.625 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.5 1.625 0" size="0 0 0.05" rgba="0.819 0.7622 0.7656 1"/>
    <geom name="wall_s" type="box" pos="1.5 -0.05 1.3" size="1.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8062 0.8214 0.8506 1"/>
    <geom name="wall_n" type="box" pos="1.5 3.3 1.3" size="1.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8062 0.8214 0.8506 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.625 1.3" size="0.05 1.625 1.3" contype="0" conaffinity="1" rgba="0.8062 0.8214 0.8506 1"/>
    <geom name="wall_e" type="box" pos="3.05 1.625 1.3" size="0.05 1.625 1.3" contype="0" conaffinity="1" rgba="0.8062 0.8214 0.8506 1"/>
    <geom name="ceiling" type="box" pos="1.5 1.625 2.65" size="1.6 1.725 0.05" group="1" rgba="0.8465 0.8624 0.8931 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.687 1.6 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1206 0.213 0.21" rgba="0.98 0.8872 0.9078 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.213 0.375" size="0.201 0.1 0.375" rgba="0.784 0.7097 0.7262 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.201 0.313 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="1.15 0.2855 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.414 0.2855 0.4" rgba="0.783 0.9313 0.8235 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2255 0.46" size="0.414 0.06 0.46" rgba="0.6264 0.7451 0.6588 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.414 0.2855 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.8 2.882 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.736 0.368 0.075" rgba="0.8606 0.9685 0.9199 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.318 0.275" size="0.736 0.05 0.275" rgba="0.6885 0.7748 0.7359 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.736 0.368 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.3215 1.2 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.117 0.3215 0.44" rgba="0.8155 0.7833 0.6485 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.117 0.3215 0.02" rgba="0.6524 0.6267 0.5188 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.117 0.3215 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="1.8 3.0855 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1645 0.1645 0.26" rgba="0.2834 0.38 0.3251 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1481 0.1481 0.015" rgba="0.2267 0.304 0.2601 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1645 0.1645 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="2.45 0.0515 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 -0.0315 0.85" size="0.171 0.02 0.25" rgba="0.6398 0.6408 0.6827 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.171 0.0515 0.02" rgba="0.5118 0.5127 0.5462 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.171 0.0515 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="2.72 0.65 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.265 0.425" size="0.336 0.015 0.425" rgba="0.6 0.4294 0.3843 1"/>
      <geom name="ent10_left" type="box" pos="-0.321 0 0.425" size="0.015 0.28 0.425" rgba="0.6 0.4294 0.3843 1"/>
      <geom name="ent10_right" type="box" pos="0.321 0 0.425" size="0.015 0.28 0.425" rgba="0.6 0.4294 0.3843 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.306 0.25 0.015" rgba="0.6 0.4294 0.3843 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.306 0.25 0.015" rgba="0.6 0.4294 0.3843 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.336 0.28 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.336 0.28 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.336 0.015 0.425" size="0.336 0.015 0.425" rgba="0.51 0.365 0.3266 1"/>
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
    <body name="ent13" pos="2.45 3.022 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.213 0.35" size="0.251 0.015 0.35" rgba="0.5049 0.4078 0.2591 1"/>
      <geom name="ent13_left" type="box" pos="-0.236 0 0.35" size="0.015 0.228 0.35" rgba="0.5049 0.4078 0.2591 1"/>
      <geom name="ent13_right" type="box" pos="0.236 0 0.35" size="0.015 0.228 0.35" rgba="0.5049 0.4078 0.2591 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.221 0.198 0.015" rgba="0.5049 0.4078 0.2591 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.221 0.198 0.015" rgba="0.5049 0.4078 0.2591 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.251 0.228 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.243 0.35" size="0.251 0.015 0.35" rgba="0.4292 0.3467 0.2203 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.191 0.198 0.015" rgba="0.3534 0.2855 0.1814 1"/>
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
    <body name="ent15" mocap="true" pos="1.15 0.451 0.9495" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.04 0.0995 0.1495" rgba="0.6895 0.8047 0.7544 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.04 0.0995 0.1495" rgba="0.6895 0.8047 0.7544 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.416 3.13 0.1645" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.044 0.0295 0.0145" rgba="0.8815 0.6819 0.8187 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.044 0.0295 0.0145" rgba="0.8815 0.6819 0.8187 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.85 1.6706 0.4295" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.1205 0.1205 0.0095" rgba="0.5027 0.2785 0.539 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.1205 0.1205 0.0095" rgba="0.5027 0.2785 0.539 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.12 2.197 0.9735" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.0535 0.0535 0.0535" rgba="0.9255 0.9475 0.9039 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.0535 0.0535 0.0535" rgba="0.9255 0.9475 0.9039 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.523 1.2 1.046" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.0405 0.0405 0.126" rgba="0.1715 0.4405 0.8787 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.0405 0.0405 0.126" rgba="0.1715 0.4405 0.8787 1"/>
    </body>
    <body name="ent20" mocap="true" pos="2.571 0.05 1.2825" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.1595 0.0265 0.2125" rgba="0.3704 0.5804 0.9121 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.1595 0.0265 0.2125" rgba="0.3704 0.5804 0.9121 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.45 0.05 1.2525" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.137 0.023 0.1825" rgba="0.3635 0.6015 0.8489 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.137 0.023 0.1825" rgba="0.3635 0.6015 0.8489 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.523 0.203 1.012" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.036 0.036 0.092" rgba="0.3637 0.7153 0.4798 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.036 0.036 0.092" rgba="0.3637 0.7153 0.4798 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.45 0.053 1.2505" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.1355 0.0225 0.1805" rgba="0.3395 0.53 0.8283 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.1355 0.0225 0.1805" rgba="0.3395 0.53 0.8283 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.524 1.6 0.541" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0385 0.0385 0.121" rgba="0.1681 0.424 0.9525 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0385 0.0385 0.121" rgba="0.1681 0.424 0.9525 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.524 1.6706 0.474" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.054 0.054 0.054" rgba="0.9641 0.98 0.8947 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.054 0.054 0.054" rgba="0.9641 0.98 0.8947 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.8 3.13 0.1605" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.1285 0.1285 0.0105" rgba="0.5634 0.2289 0.6285 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.1285 0.1285 0.0105" rgba="0.5634 0.2289 0.6285 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.85 1.5294 0.5745" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.062 0.062 0.1545" rgba="0.2197 0.6388 0.3652 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.062 0.062 0.1545" rgba="0.2197 0.6388 0.3652 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.12 0.203 0.9415" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.054 0.038 0.0215" rgba="0.9192 0.8316 0.1532 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.054 0.038 0.0215" rgba="0.9192 0.8316 0.1532 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.523 2.197 0.9745" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.0545 0.0545 0.0545" rgba="0.98 0.9138 0.98 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.0545 0.0545 0.0545" rgba="0.98 0.9138 0.98 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.856 0.12 0.814" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0425 0.0285 0.014" rgba="0.9369 0.7117 0.8381 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0425 0.0285 0.014" rgba="0.9369 0.7117 0.8381 1"/>
    </body>
    <body name="ent31" mocap="true" pos="2.524 1.5294 0.639" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.073 0.073 0.219" rgba="0.5797 0.1551 0.1131 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.073 0.073 0.219" rgba="0.5797 0.1551 0.1131 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.8 2.634 0.16" euler="0 0 3.1416">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.1255 0.1255 0.01" rgba="0.5662 0.2471 0.6224 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.1255 0.1255 0.01" rgba="0.5662 0.2471 0.6224 1"/>
    </body>
    <body name="ent33" mocap="true" pos="0.184 3.13 0.159" euler="0 0 3.1416">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.115 0.115 0.009" rgba="0.5085 0.3504 0.636 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.115 0.115 0.009" rgba="0.5085 0.3504 0.636 1"/>
    </body>
    <body name="ent34" mocap="true" pos="2.329 0.05 1.2815" euler="0 0 0">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.159 0.0265 0.2115" rgba="0.2802 0.595 0.7907 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.159 0.0265 0.2115" rgba="0.2802 0.595 0.7907 1"/>
    </body>
    <body name="ent35" mocap="true" pos="0.12 1.2 0.978" euler="0 0 -1.5708">
      <geom name="ent35_box" type="box" pos="0 0 -50" size="0.058 0.058 0.058" rgba="0.9173 0.9119 0.9181 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 0" size="0.058 0.058 0.058" rgba="0.9173 0.9119 0.9181 1"/>
    </body>
    <body name="ent36" mocap="true" pos="2.329 0.053 1.2515" euler="0 0 0">
      <geom name="ent36_box" type="box" pos="0 0 0" size="0.136 0.0225 0.1815" rgba="0.2612 0.571 0.8884 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 -50" size="0.136 0.0225 0.1815" rgba="0.2612 0.571 0.8884 1"/>
    </body>
    <body name="ent37" mocap="true" pos="2.85 1.6 0.472" euler="0 0 1.5708">
      <geom name="ent37_box" type="box" pos="0 0 -50" size="0.052 0.052 0.052" rgba="0.9076 0.98 0.98 1"/>
      <geom name="ent37_ell" type="ellipsoid" pos="0 0 0" size="0.052 0.052 0.052" rgba="0.9076 0.98 0.98 1"/>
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
    <text name="lacma.seed" data="49"/>
    <text name="lacma.size" data="3 3.25"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=0"/>
    <text name="lacma.ent16" data="SoapBar on=ent02 spot=4"/>
    <text name="lacma.ent17" data="Cloth on=ent00 spot=5"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent03 spot=4"/>
    <text name="lacma.ent19" data="SprayBottle on=ent03 spot=0"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=5"/>
    <text name="lacma.ent21" data="HandTowel on=ent05 spot=3"/>
    <text name="lacma.ent22" data="SoapBottle on=ent03 spot=2"/>
    <text name="lacma.ent23" data="HandTowel on=ent05 spot=0"/>
    <text name="lacma.ent24" data="SprayBottle on=ent00 spot=0"/>
    <text name="lacma.ent25" data="ToiletPaper on=ent00 spot=2"/>
    <text name="lacma.ent26" data="Cloth on=ent02 spot=3"/>
    <text name="lacma.ent27" data="ScrubBrush on=ent00 spot=4"/>
    <text name="lacma.ent28" data="DishSponge on=ent03 spot=5"/>
    <text name="lacma.ent29" data="ToiletPaper on=ent03 spot=1"/>
    <text name="lacma.ent30" data="SoapBar on=ent01 spot=4"/>
    <text name="lacma.ent31" data="Plunger on=ent00 spot=1"/>
    <text name="lacma.ent32" data="Cloth on=ent02 spot=0"/>
    <text name="lacma.ent33" data="Cloth on=ent02 spot=5"/>
    <text name="lacma.ent34" data="HandTowel on=ent05 spot=4"/>
    <text name="lacma.ent35" data="ToiletPaper on=ent03 spot=3"/>
    <text name="lacma.ent36" data="HandTowel on=ent05 spot=1"/>
    <text name="lacma.ent37" data="ToiletPaper on=ent00 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1 1 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
