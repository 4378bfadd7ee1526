<mujoco model="bathroom_029">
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
    <light name="sun" directional="true" pos="1.5 1.5 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.5 1.5 0" size="0 0 0.05" rgba="0.8405 0.8235 0.8155 1"/>
    <geom name="wall_s" type="box" pos="1.5 -0.05 1.3" size="1.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.907 0.8323 0.7739 1"/>
    <geom name="wall_n" type="box" pos="1.5 3.05 1.3" size="1.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.907 0.8323 0.7739 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.5 1.3" size="0.05 1.5 1.3" contype="0" conaffinity="1" rgba="0.907 0.8323 0.7739 1"/>
    <geom name="wall_e" type="box" pos="3.05 1.5 1.3" size="0.05 1.5 1.3" contype="0" conaffinity="1" rgba="0.907 0.8323 0.7739 1"/>
    <geom name="ceiling" type="box" pos="1.5 1.5 2.65" size="1.6 1.6 0.05" group="1" rgba="0.9524 0.874 0.8126 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.4 1.95 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1542 0.3 0.21" rgba="0.9001 0.98 0.9337 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.3 0.375" size="0.257 0.1 0.375" rgba="0.7201 0.784 0.7469 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.257 0.4 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.341 1.1 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.495 0.341 0.4" rgba="0.8208 0.805 0.9237 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.281 0.46" size="0.495 0.06 0.46" rgba="0.6567 0.644 0.7389 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.495 0.341 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.577 0.95 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.846 0.423 0.075" rgba="0.9523 0.98 0.9372 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.373 0.275" size="0.846 0.05 0.275" rgba="0.7619 0.784 0.7498 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.846 0.423 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="1.25 2.732 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.726 0.268 0.44" rgba="0.7602 0.7553 0.708 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.726 0.268 0.02" rgba="0.6082 0.6042 0.5664 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.726 0.268 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="1.8 0.19 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.19 0.19 0.26" rgba="0.3136 0.4186 0.3645 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.171 0.171 0.015" rgba="0.2509 0.3348 0.2916 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.19 0.19 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.0645 2.55 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 -0.0445 0.85" size="0.214 0.02 0.25" rgba="0.6529 0.7131 0.699 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.214 0.0645 0.02" rgba="0.5224 0.5705 0.5592 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.214 0.0645 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="2.45 2.759 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.226 0.425" size="0.289 0.015 0.425" rgba="0.565 0.5502 0.4081 1"/>
      <geom name="ent10_left" type="box" pos="-0.274 0 0.425" size="0.015 0.241 0.425" rgba="0.565 0.5502 0.4081 1"/>
      <geom name="ent10_right" type="box" pos="0.274 0 0.425" size="0.015 0.241 0.425" rgba="0.565 0.5502 0.4081 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.259 0.211 0.015" rgba="0.565 0.5502 0.4081 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.259 0.211 0.015" rgba="0.565 0.5502 0.4081 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.289 0.241 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.289 0.241 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.17" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.289 0.015 0.425" size="0.289 0.015 0.425" rgba="0.4803 0.4677 0.3469 1" mass="1"/>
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
    <body name="ent13" pos="1.1 0.237 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.222 0.35" size="0.2605 0.015 0.35" rgba="0.6288 0.4907 0.3795 1"/>
      <geom name="ent13_left" type="box" pos="-0.2455 0 0.35" size="0.015 0.237 0.35" rgba="0.6288 0.4907 0.3795 1"/>
      <geom name="ent13_right" type="box" pos="0.2455 0 0.35" size="0.015 0.237 0.35" rgba="0.6288 0.4907 0.3795 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2305 0.207 0.015" rgba="0.6288 0.4907 0.3795 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2305 0.207 0.015" rgba="0.6288 0.4907 0.3795 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2605 0.237 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.252 0.35" size="0.2605 0.015 0.35" rgba="0.5345 0.4171 0.3226 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2005 0.207 0.015" rgba="0.4402 0.3435 0.2657 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.2605 0.77 0.9615" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.043 0.1075 0.1615" rgba="0.771 0.7774 0.7618 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.043 0.1075 0.1615" rgba="0.771 0.7774 0.7618 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.2605 1.1 0.8155" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.047 0.0315 0.0155" rgba="0.98 0.684 0.8198 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.047 0.0315 0.0155" rgba="0.98 0.684 0.8198 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.3405 0.95 0.1605" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.1305 0.1305 0.0105" rgba="0.4875 0.3145 0.61 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.1305 0.1305 0.0105" rgba="0.4875 0.3145 0.61 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.734 2.866 0.9755" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.0555 0.0555 0.0555" rgba="0.8954 0.9753 0.9042 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.0555 0.0555 0.0555" rgba="0.8954 0.9753 0.9042 1"/>
    </body>
    <body name="ent19" mocap="true" pos="1.25 2.598 1.0535" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.043 0.043 0.1335" rgba="0.2485 0.5689 0.8895 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.043 0.043 0.1335" rgba="0.2485 0.5689 0.8895 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.0645 2.5143 1.2555" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.1395 0.023 0.1855" rgba="0.3347 0.5556 0.9126 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.1395 0.023 0.1855" rgba="0.3347 0.5556 0.9126 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.2605 1.43 0.8205" euler="0 0 -1.5708">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.052 0.0365 0.0205" rgba="0.98 0.8453 0.1356 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.052 0.0365 0.0205" rgba="0.98 0.8453 0.1356 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.766 2.598 0.934" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.042 0.028 0.014" rgba="0.98 0.6496 0.7616 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.042 0.028 0.014" rgba="0.98 0.6496 0.7616 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.7135 1.514 0.3575" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.069 0.069 0.2075" rgba="0.4436 0.2544 0.1184 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.069 0.069 0.2075" rgba="0.4436 0.2544 0.1184 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.25 2.866 0.934" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.042 0.028 0.014" rgba="0.98 0.6447 0.7684 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.042 0.028 0.014" rgba="0.98 0.6447 0.7684 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.3405 1.514 0.1595" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.1205 0.1205 0.0095" rgba="0.4952 0.2637 0.6617 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.1205 0.1205 0.0095" rgba="0.4952 0.2637 0.6617 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.3 2.0271 0.471" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.051 0.051 0.051" rgba="0.9092 0.98 0.9652 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.051 0.051 0.051" rgba="0.9092 0.98 0.9652 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.5415 0.77 0.8145" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.0435 0.029 0.0145" rgba="0.967 0.6799 0.7361 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.0435 0.029 0.0145" rgba="0.967 0.6799 0.7361 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.766 2.866 1.0165" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0375 0.0375 0.0965" rgba="0.352 0.6201 0.3243 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0375 0.0375 0.0965" rgba="0.352 0.6201 0.3243 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2.3405 0.386 0.16" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.1255 0.1255 0.01" rgba="0.533 0.2779 0.5383 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.1255 0.1255 0.01" rgba="0.533 0.2779 0.5383 1"/>
    </body>
    <body name="ent30" mocap="true" pos="2.7135 0.386 0.382" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.0775 0.0775 0.232" rgba="0.5614 0.1206 0.0597 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.0775 0.0775 0.232" rgba="0.5614 0.1206 0.0597 1"/>
    </body>
    <body name="ent31" mocap="true" pos="1.734 2.598 0.929" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.113 0.113 0.009" rgba="0.6171 0.2727 0.5492 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.113 0.113 0.009" rgba="0.6171 0.2727 0.5492 1"/>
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
    <text name="lacma.seed" data="29"/>
    <text name="lacma.size" data="3 3"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=5"/>
    <text name="lacma.ent16" data="SoapBar on=ent01 spot=3"/>
    <text name="lacma.ent17" data="Cloth on=ent02 spot=0"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent03 spot=4"/>
    <text name="lacma.ent19" data="SprayBottle on=ent03 spot=0"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=1"/>
    <text name="lacma.ent21" data="DishSponge on=ent01 spot=4"/>
    <text name="lacma.ent22" data="SoapBar on=ent03 spot=2"/>
    <text name="lacma.ent23" data="Plunger on=ent02 spot=5"/>
    <text name="lacma.ent24" data="SoapBar on=ent03 spot=3"/>
    <text name="lacma.ent25" data="Cloth on=ent02 spot=2"/>
    <text name="lacma.ent26" data="ToiletPaper on=ent00 spot=4"/>
    <text name="lacma.ent27" data="SoapBar on=ent01 spot=2"/>
    <text name="lacma.ent28" data="SoapBottle on=ent03 spot=5"/>
    <text name="lacma.ent29" data="Cloth on=ent02 spot=1"/>
    <text name="lacma.ent30" data="Plunger on=ent02 spot=4"/>
    <text name="lacma.ent31" data="Cloth on=ent03 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2 2 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
