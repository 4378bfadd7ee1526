<mujoco model="bathroom_030">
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
    <light name="sun" directional="true" pos="1.625 1.75 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.625 1.75 0" size="0 0 0.05" rgba="0.807 0.7571 0.8202 1"/>
    <geom name="wall_s" type="box" pos="1.625 -0.05 1.3" size="1.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8667 0.8915 0.7785 1"/>
    <geom name="wall_n" type="box" pos="1.625 3.55 1.3" size="1.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8667 0.8915 0.7785 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.75 1.3" size="0.05 1.75 1.3" contype="0" conaffinity="1" rgba="0.8667 0.8915 0.7785 1"/>
    <geom name="wall_e" type="box" pos="3.3 1.75 1.3" size="0.05 1.75 1.3" contype="0" conaffinity="1" rgba="0.8667 0.8915 0.7785 1"/>
    <geom name="ceiling" type="box" pos="1.625 1.75 2.65" size="1.725 1.85 0.05" group="1" rgba="0.9101 0.9361 0.8174 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="1.25 0.365 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1407 0.265 0.21" rgba="0.8871 0.9652 0.9052 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.265 0.375" size="0.2345 0.1 0.375" rgba="0.7097 0.7722 0.7241 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.2345 0.365 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="1.35 3.206 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4265 0.294 0.4" rgba="0.9209 0.9096 0.8871 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.234 0.46" size="0.4265 0.06 0.46" rgba="0.7367 0.7276 0.7097 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4265 0.294 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.4555 1.95 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.911 0.4555 0.075" rgba="0.903 0.9119 0.98 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.4055 0.275" size="0.911 0.05 0.275" rgba="0.7224 0.7295 0.784 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.911 0.4555 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2.907 2.5 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.8435 0.343 0.44" rgba="0.8435 0.8354 0.7151 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.8435 0.343 0.02" rgba="0.6748 0.6683 0.572 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.8435 0.343 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.1875 0.35 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1875 0.1875 0.26" rgba="0.3108 0.3968 0.2403 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1688 0.1688 0.015" rgba="0.2486 0.3175 0.1923 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1875 0.1875 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="3.1875 0.4 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 -0.0425 0.85" size="0.2085 0.02 0.25" rgba="0.7494 0.63 0.7287 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.2085 0.0625 0.02" rgba="0.5995 0.504 0.5829 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.2085 0.0625 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="2.6 0.2295 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.2145 0.425" size="0.2755 0.015 0.425" rgba="0.6364 0.5566 0.3409 1"/>
      <geom name="ent10_left" type="box" pos="-0.2605 0 0.425" size="0.015 0.2295 0.425" rgba="0.6364 0.5566 0.3409 1"/>
      <geom name="ent10_right" type="box" pos="0.2605 0 0.425" size="0.015 0.2295 0.425" rgba="0.6364 0.5566 0.3409 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2455 0.1995 0.015" rgba="0.6364 0.5566 0.3409 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2455 0.1995 0.015" rgba="0.6364 0.5566 0.3409 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.2755 0.2295 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2755 0.2295 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.98" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2755 0.015 0.425" size="0.2755 0.015 0.425" rgba="0.541 0.4731 0.2898 1" mass="1"/>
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
    <body name="ent13" pos="3.028 1.35 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.207 0.35" size="0.244 0.015 0.35" rgba="0.6005 0.4394 0.3012 1"/>
      <geom name="ent13_left" type="box" pos="-0.229 0 0.35" size="0.015 0.222 0.35" rgba="0.6005 0.4394 0.3012 1"/>
      <geom name="ent13_right" type="box" pos="0.229 0 0.35" size="0.015 0.222 0.35" rgba="0.6005 0.4394 0.3012 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.214 0.192 0.015" rgba="0.6005 0.4394 0.3012 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.214 0.192 0.015" rgba="0.6005 0.4394 0.3012 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.244 0.222 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.237 0.35" size="0.244 0.015 0.35" rgba="0.5105 0.3735 0.256 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.184 0.192 0.015" rgba="0.4204 0.3076 0.2108 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="1.6343 3.029 0.9475" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0395 0.098 0.1475" rgba="0.8205 0.8088 0.8005 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0395 0.098 0.1475" rgba="0.8205 0.8088 0.8005 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.1797 0.6417 0.434" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.0415 0.028 0.014" rgba="0.954 0.6906 0.8486 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.0415 0.028 0.014" rgba="0.954 0.6906 0.8486 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.7083 1.95 0.1605" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.1345 0.1345 0.0105" rgba="0.5826 0.3726 0.6768 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.1345 0.1345 0.0105" rgba="0.5826 0.3726 0.6768 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.1797 0.465 0.479" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.059 0.059 0.059" rgba="0.98 0.98 0.98 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.059 0.059 0.059" rgba="0.98 0.98 0.98 1"/>
    </body>
    <body name="ent19" mocap="true" pos="1.3203 0.6417 0.536" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.037 0.037 0.116" rgba="0.2406 0.4977 0.966 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.116" rgba="0.2406 0.4977 0.966 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.1875 0.3653 1.2855" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.162 0.027 0.2155" rgba="0.2758 0.664 0.8539 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.162 0.027 0.2155" rgba="0.2758 0.664 0.8539 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.0785 1.9377 0.9795" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0595 0.0595 0.0595" rgba="0.9275 0.98 0.9296 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0595 0.0595 0.0595" rgba="0.9275 0.98 0.9296 1"/>
    </body>
    <body name="ent22" mocap="true" pos="1.35 3.263 0.821" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.053 0.037 0.021" rgba="0.9254 0.7882 0.2439 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.053 0.037 0.021" rgba="0.9254 0.7882 0.2439 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.7083 2.5573 0.2155" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.033 0.033 0.0655" rgba="0.98 0.8716 0.728 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.033 0.033 0.0655" rgba="0.98 0.8716 0.728 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.7355 3.0623 0.983" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0315 0.0315 0.063" rgba="0.98 0.8208 0.7449 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0315 0.0315 0.063" rgba="0.98 0.8208 0.7449 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.7355 1.9377 0.97" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.05 0.05 0.05" rgba="0.98 0.98 0.9551 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.05 0.05 0.05" rgba="0.98 0.98 0.9551 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.3027 2.5573 0.3685" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.073 0.073 0.2185" rgba="0.445 0.2394 0.0501 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.073 0.073 0.2185" rgba="0.445 0.2394 0.0501 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.7083 1.3427 0.1605" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.1295 0.1295 0.0105" rgba="0.5493 0.2721 0.5789 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.1295 0.1295 0.0105" rgba="0.5493 0.2721 0.5789 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.3027 1.95 0.3755" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.075 0.075 0.2255" rgba="0.4267 0.2636 0.0628 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.075 0.075 0.2255" rgba="0.4267 0.2636 0.0628 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2.7355 2.5 1.067" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.059 0.059 0.147" rgba="0.2251 0.5316 0.2638 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.059 0.059 0.147" rgba="0.2251 0.5316 0.2638 1"/>
    </body>
    <body name="ent30" mocap="true" pos="1.3203 0.465 0.5575" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.055 0.055 0.1375" rgba="0.2561 0.6427 0.2772 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.055 0.055 0.1375" rgba="0.2561 0.6427 0.2772 1"/>
    </body>
    <body name="ent31" mocap="true" pos="3.0785 3.0623 0.9935" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.0365 0.0365 0.0735" rgba="0.9418 0.9657 0.8014 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.0365 0.0365 0.0735" rgba="0.9418 0.9657 0.8014 1"/>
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
    <text name="lacma.seed" data="30"/>
    <text name="lacma.size" data="3.25 3.5"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=1"/>
    <text name="lacma.ent16" data="SoapBar on=ent00 spot=0"/>
    <text name="lacma.ent17" data="Cloth on=ent02 spot=0"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent00 spot=2"/>
    <text name="lacma.ent19" data="SprayBottle on=ent00 spot=1"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=0"/>
    <text name="lacma.ent21" data="ToiletPaper on=ent03 spot=4"/>
    <text name="lacma.ent22" data="DishSponge on=ent01 spot=3"/>
    <text name="lacma.ent23" data="Candle on=ent02 spot=1"/>
    <text name="lacma.ent24" data="Candle on=ent03 spot=2"/>
    <text name="lacma.ent25" data="ToiletPaper on=ent03 spot=1"/>
    <text name="lacma.ent26" data="Plunger on=ent02 spot=4"/>
    <text name="lacma.ent27" data="Cloth on=ent02 spot=2"/>
    <text name="lacma.ent28" data="Plunger on=ent02 spot=3"/>
    <text name="lacma.ent29" data="ScrubBrush on=ent03 spot=0"/>
    <text name="lacma.ent30" data="ScrubBrush on=ent00 spot=3"/>
    <text name="lacma.ent31" data="Candle on=ent03 spot=5"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.75 2 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
