<mujoco model="bathroom_042">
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
    <light name="sun" directional="true" pos="1.875 1.875 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.875 1.875 0" size="0 0 0.05" rgba="0.7898 0.769 0.7955 1"/>
    <geom name="wall_s" type="box" pos="1.875 -0.05 1.3" size="1.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.9074 0.7932 0.8188 1"/>
    <geom name="wall_n" type="box" pos="1.875 3.8 1.3" size="1.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.9074 0.7932 0.8188 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.9074 0.7932 0.8188 1"/>
    <geom name="wall_e" type="box" pos="3.8 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.9074 0.7932 0.8188 1"/>
    <geom name="ceiling" type="box" pos="1.875 1.875 2.65" size="1.975 1.975 0.05" group="1" rgba="0.9527 0.8329 0.8597 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.1 3.3775 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1437 0.2725 0.21" rgba="0.98 0.98 0.9428 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.2725 0.375" size="0.2395 0.1 0.375" rgba="0.784 0.784 0.7543 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.2395 0.3725 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="1.75 0.2965 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4305 0.2965 0.4" rgba="0.9042 0.9135 0.8873 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2365 0.46" size="0.4305 0.06 0.46" rgba="0.7234 0.7308 0.7098 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4305 0.2965 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3.298 2.25 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.904 0.452 0.075" rgba="0.8734 0.9016 0.9349 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.402 0.275" size="0.904 0.05 0.275" rgba="0.6987 0.7213 0.7479 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.904 0.452 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.274 1.2 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.8395 0.274 0.44" rgba="0.8524 0.7457 0.7438 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.8395 0.274 0.02" rgba="0.6819 0.5966 0.5951 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.8395 0.274 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.55 3.5995 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1505 0.1505 0.26" rgba="0.2788 0.3873 0.3784 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1354 0.1354 0.015" rgba="0.223 0.3098 0.3027 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1505 0.1505 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="3.695 0.95 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 -0.035 0.85" size="0.184 0.02 0.25" rgba="0.7372 0.643 0.651 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.184 0.055 0.02" rgba="0.5897 0.5144 0.5208 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.184 0.055 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="2.7 0.234 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.219 0.425" size="0.281 0.015 0.425" rgba="0.576 0.5342 0.2946 1"/>
      <geom name="ent10_left" type="box" pos="-0.266 0 0.425" size="0.015 0.234 0.425" rgba="0.576 0.5342 0.2946 1"/>
      <geom name="ent10_right" type="box" pos="0.266 0 0.425" size="0.015 0.234 0.425" rgba="0.576 0.5342 0.2946 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.251 0.204 0.015" rgba="0.576 0.5342 0.2946 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.251 0.204 0.015" rgba="0.576 0.5342 0.2946 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.281 0.234 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.281 0.234 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.05" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.281 0.015 0.425" size="0.281 0.015 0.425" rgba="0.4896 0.4541 0.2504 1" mass="1"/>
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
    <body name="ent13" pos="0.278 2.5 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.263 0.35" size="0.306 0.015 0.35" rgba="0.6031 0.4184 0.2988 1"/>
      <geom name="ent13_left" type="box" pos="-0.291 0 0.35" size="0.015 0.278 0.35" rgba="0.6031 0.4184 0.2988 1"/>
      <geom name="ent13_right" type="box" pos="0.291 0 0.35" size="0.015 0.278 0.35" rgba="0.6031 0.4184 0.2988 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.276 0.248 0.015" rgba="0.6031 0.4184 0.2988 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.276 0.248 0.015" rgba="0.6031 0.4184 0.2988 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.306 0.278 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.293 0.35" size="0.306 0.015 0.35" rgba="0.5126 0.3556 0.254 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.246 0.248 0.015" rgba="0.4221 0.2929 0.2091 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="2.037 0.4747 0.9625" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0435 0.1085 0.1625" rgba="0.8174 0.8028 0.8647 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0435 0.1085 0.1625" rgba="0.8174 0.8028 0.8647 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.274 0.7802 0.934" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.0425 0.0285 0.014" rgba="0.9561 0.6212 0.8699 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.0425 0.0285 0.014" rgba="0.9561 0.6212 0.8699 1"/>
    </body>
    <body name="ent17" mocap="true" pos="3.047 2.8527 0.1605" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.1285 0.1285 0.0105" rgba="0.542 0.2442 0.5436 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.1285 0.1285 0.0105" rgba="0.542 0.2442 0.5436 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.1719 3.0958 0.476" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.056 0.056 0.056" rgba="0.98 0.98 0.9464 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.056 0.056 0.056" rgba="0.98 0.98 0.9464 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.1719 3.2775 0.54" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.0385 0.0385 0.12" rgba="0.2398 0.5788 0.9199 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.0385 0.0385 0.12" rgba="0.2398 0.5788 0.9199 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.695 0.9193 1.259" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.1415 0.0235 0.189" rgba="0.3363 0.6141 0.8445 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.1415 0.0235 0.189" rgba="0.3363 0.6141 0.8445 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.274 1.3399 0.93" euler="0 0 -1.5708">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.1235 0.1235 0.01" rgba="0.5508 0.3702 0.5505 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.1235 0.1235 0.01" rgba="0.5508 0.3702 0.5505 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.274 1.6198 1.0085" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0345 0.0345 0.0885" rgba="0.4322 0.7262 0.4686 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0345 0.0345 0.0885" rgba="0.4322 0.7262 0.4686 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.274 1.8996 1.0725" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.061 0.061 0.1525" rgba="0.2517 0.5839 0.2717 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.061 0.061 0.1525" rgba="0.2517 0.5839 0.2717 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.1719 3.4592 0.556" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0435 0.0435 0.136" rgba="0.2181 0.5747 0.856 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0435 0.0435 0.136" rgba="0.2181 0.5747 0.856 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.274 1.0601 1.038" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0375 0.0375 0.118" rgba="0.1493 0.5181 0.8712 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0375 0.0375 0.118" rgba="0.1493 0.5181 0.8712 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.047 1.6473 0.2145" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0325 0.0325 0.0645" rgba="0.8796 0.9699 0.7994 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0325 0.0325 0.0645" rgba="0.8796 0.9699 0.7994 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.274 0.5004 1.0375" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0375 0.0375 0.1175" rgba="0.1633 0.481 0.9592 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0375 0.0375 0.1175" rgba="0.1633 0.481 0.9592 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.0281 3.0958 0.5505" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0415 0.0415 0.1305" rgba="0.1376 0.5082 0.8845 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0415 0.0415 0.1305" rgba="0.1376 0.5082 0.8845 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2.0281 3.4592 0.539" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.038 0.038 0.119" rgba="0.248 0.4339 0.9262 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.038 0.038 0.119" rgba="0.248 0.4339 0.9262 1"/>
    </body>
    <body name="ent30" mocap="true" pos="1.75 0.2383 0.8205" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0515 0.036 0.0205" rgba="0.9471 0.8972 0.2062 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0515 0.036 0.0205" rgba="0.9471 0.8972 0.2062 1"/>
    </body>
    <body name="ent31" mocap="true" pos="3.449 2.8527 0.3555" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.0685 0.0685 0.2055" rgba="0.571 0.1372 0.0317 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.0685 0.0685 0.2055" rgba="0.571 0.1372 0.0317 1"/>
    </body>
    <body name="ent32" mocap="true" pos="2.0281 3.2775 0.576" euler="0 0 3.1416">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.0625 0.0625 0.156" rgba="0.1543 0.5222 0.3606 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.0625 0.0625 0.156" rgba="0.1543 0.5222 0.3606 1"/>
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
    <text name="lacma.seed" data="42"/>
    <text name="lacma.size" data="3.75 3.75"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=2"/>
    <text name="lacma.ent16" data="SoapBar on=ent03 spot=3"/>
    <text name="lacma.ent17" data="Cloth on=ent02 spot=2"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent00 spot=0"/>
    <text name="lacma.ent19" data="SprayBottle on=ent00 spot=2"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=0"/>
    <text name="lacma.ent21" data="Cloth on=ent03 spot=0"/>
    <text name="lacma.ent22" data="SoapBottle on=ent03 spot=2"/>
    <text name="lacma.ent23" data="ScrubBrush on=ent03 spot=4"/>
    <text name="lacma.ent24" data="SprayBottle on=ent00 spot=4"/>
    <text name="lacma.ent25" data="SprayBottle on=ent03 spot=1"/>
    <text name="lacma.ent26" data="Candle on=ent02 spot=1"/>
    <text name="lacma.ent27" data="SprayBottle on=ent03 spot=5"/>
    <text name="lacma.ent28" data="SprayBottle on=ent00 spot=1"/>
    <text name="lacma.ent29" data="SprayBottle on=ent00 spot=5"/>
    <text name="lacma.ent30" data="DishSponge on=ent01 spot=3"/>
    <text name="lacma.ent31" data="Plunger on=ent02 spot=5"/>
    <text name="lacma.ent32" data="ScrubBrush on=ent00 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="0.75 3 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
