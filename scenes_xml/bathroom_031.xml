<mujoco model="bathroom_031">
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
    <geom name="floor" type="plane" pos="1.75 1.625 0" size="0 0 0.05" rgba="0.77 0.8438 0.7775 1"/>
    <geom name="wall_s" type="box" pos="1.75 -0.05 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.812 0.8533 0.8297 1"/>
    <geom name="wall_n" type="box" pos="1.75 3.3 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.812 0.8533 0.8297 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.625 1.3" size="0.05 1.625 1.3" contype="0" conaffinity="1" rgba="0.812 0.8533 0.8297 1"/>
    <geom name="wall_e" type="box" pos="3.55 1.625 1.3" size="0.05 1.625 1.3" contype="0" conaffinity="1" rgba="0.812 0.8533 0.8297 1"/>
    <geom name="ceiling" type="box" pos="1.75 1.625 2.65" size="1.85 1.725 0.05" group="1" rgba="0.8526 0.8959 0.8712 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.199 1.3 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1161 0.201 0.21" rgba="0.98 0.9248 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.201 0.375" size="0.1935 0.1 0.375" rgba="0.784 0.7399 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.1935 0.301 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="2.35 0.313 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4545 0.313 0.4" rgba="0.846 0.9008 0.9161 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.253 0.46" size="0.4545 0.06 0.46" rgba="0.6768 0.7206 0.7329 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4545 0.313 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.452 1 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.904 0.452 0.075" rgba="0.8602 0.98 0.9441 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.402 0.275" size="0.904 0.05 0.275" rgba="0.6881 0.784 0.7553 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.904 0.452 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2.25 2.93 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.192 0.32 0.44" rgba="0.7137 0.7215 0.6551 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.192 0.32 0.02" rgba="0.571 0.5772 0.5241 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.192 0.32 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="1.4 0.18 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.18 0.18 0.26" rgba="0.2959 0.3663 0.247 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.162 0.162 0.015" rgba="0.2368 0.293 0.1976 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.18 0.18 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.064 2.75 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 -0.044 0.85" size="0.213 0.02 0.25" rgba="0.6925 0.6268 0.7561 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.213 0.064 0.02" rgba="0.554 0.5014 0.6049 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.213 0.064 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3.28 2.05 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.205 0.425" size="0.2645 0.015 0.425" rgba="0.5535 0.5168 0.4368 1"/>
      <geom name="ent10_left" type="box" pos="-0.2495 0 0.425" size="0.015 0.22 0.425" rgba="0.5535 0.5168 0.4368 1"/>
      <geom name="ent10_right" type="box" pos="0.2495 0 0.425" size="0.015 0.22 0.425" rgba="0.5535 0.5168 0.4368 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2345 0.19 0.015" rgba="0.5535 0.5168 0.4368 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2345 0.19 0.015" rgba="0.5535 0.5168 0.4368 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.2645 0.22 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2645 0.22 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.82" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2645 0.015 0.425" size="0.2645 0.015 0.425" rgba="0.4704 0.4393 0.3713 1" mass="1"/>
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
    <body name="ent13" pos="0.55 2.991 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.244 0.35" size="0.285 0.015 0.35" rgba="0.6064 0.492 0.3756 1"/>
      <geom name="ent13_left" type="box" pos="-0.27 0 0.35" size="0.015 0.259 0.35" rgba="0.6064 0.492 0.3756 1"/>
      <geom name="ent13_right" type="box" pos="0.27 0 0.35" size="0.015 0.259 0.35" rgba="0.6064 0.492 0.3756 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.255 0.229 0.015" rgba="0.6064 0.492 0.3756 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.255 0.229 0.015" rgba="0.6064 0.492 0.3756 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.285 0.259 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.274 0.35" size="0.285 0.015 0.35" rgba="0.5154 0.4182 0.3193 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.225 0.229 0.015" rgba="0.4245 0.3444 0.2629 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="2.35 0.2465 0.9455" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.039 0.097 0.1455" rgba="0.7833 0.6905 0.7859 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.039 0.097 0.1455" rgba="0.7833 0.6905 0.7859 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.233 1.242 0.4355" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.046 0.0305 0.0155" rgba="0.9136 0.7571 0.8196 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.046 0.0305 0.0155" rgba="0.9136 0.7571 0.8196 1"/>
    </body>
    <body name="ent17" mocap="true" pos="3.2433 2.93 0.93" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.126 0.126 0.01" rgba="0.4916 0.2626 0.5945 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.126 0.126 0.01" rgba="0.4916 0.2626 0.5945 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.4487 2.93 0.97" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.05 0.05 0.05" rgba="0.9456 0.98 0.8903 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.05 0.05 0.05" rgba="0.9456 0.98 0.8903 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.099 1.358 0.5545" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.043 0.043 0.1345" rgba="0.2115 0.4279 0.8379 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.043 0.043 0.1345" rgba="0.2115 0.4279 0.8379 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.064 2.7855 1.2565" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.14 0.0235 0.1865" rgba="0.3171 0.6455 0.7893 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.14 0.0235 0.1865" rgba="0.3171 0.6455 0.7893 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.846 2.93 0.984" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.032 0.032 0.064" rgba="0.8868 0.9387 0.7288 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.032 0.032 0.064" rgba="0.8868 0.9387 0.7288 1"/>
    </body>
    <body name="ent22" mocap="true" pos="1.654 2.93 1.0775" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.063 0.063 0.1575" rgba="0.2555 0.653 0.3197 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.063 0.063 0.1575" rgba="0.2555 0.653 0.3197 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.653 0.2465 0.814" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.0415 0.0275 0.014" rgba="0.9744 0.7356 0.795 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.0415 0.0275 0.014" rgba="0.9744 0.7356 0.795 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.703 0.3973 0.1655" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0465 0.031 0.0155" rgba="0.98 0.7119 0.8051 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0465 0.031 0.0155" rgba="0.98 0.7119 0.8051 1"/>
    </body>
    <body name="ent25" mocap="true" pos="3.099 1.242 0.54" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0385 0.0385 0.12" rgba="0.1428 0.4964 0.9566 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0385 0.0385 0.12" rgba="0.1428 0.4964 0.9566 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.233 1.358 0.476" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.056 0.056 0.056" rgba="0.9134 0.98 0.918 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.056 0.056 0.056" rgba="0.9134 0.98 0.918 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.703 1 0.1605" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.1305 0.1305 0.0105" rgba="0.4972 0.2637 0.5812 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.1305 0.1305 0.0105" rgba="0.4972 0.2637 0.5812 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.965 1.242 0.5385" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.038 0.038 0.1185" rgba="0.2692 0.5265 0.9171 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.038 0.038 0.1185" rgba="0.2692 0.5265 0.9171 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0 0 -50" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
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
    <text name="lacma.room_type" data="bathroom"/>
    <text name="lacma.seed" data="31"/>
    <text name="lacma.size" data="3.5 3.25"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=3"/>
    <text name="lacma.ent16" data="SoapBar on=ent00 spot=4"/>
    <text name="lacma.ent17" data="Cloth on=ent03 spot=4"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent03 spot=0"/>
    <text name="lacma.ent19" data="SprayBottle on=ent00 spot=3"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=0"/>
    <text name="lacma.ent21" data="Candle on=ent03 spot=2"/>
    <text name="lacma.ent22" data="ScrubBrush on=ent03 spot=3"/>
    <text name="lacma.ent23" data="SoapBar on=ent01 spot=5"/>
    <text name="lacma.ent24" data="SoapBar on=ent02 spot=2"/>
    <text name="lacma.ent25" data="SprayBottle on=ent00 spot=2"/>
    <text name="lacma.ent26" data="ToiletPaper on=ent00 spot=5"/>
    <text name="lacma.ent27" data="Cloth on=ent02 spot=0"/>
    <text name="lacma.ent28" data="SprayBottle on=ent00 spot=0"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.25 1.5 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
