<mujoco model="kitchen_037">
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
    <light name="sun" directional="true" pos="3.125 2.75 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.125 2.75 0" size="0 0 0.05" rgba="0.6676 0.7097 0.6295 1"/>
    <geom name="wall_s" type="box" pos="3.125 -0.05 1.3" size="3.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.8361 0.7903 0.8239 1"/>
    <geom name="wall_n" type="box" pos="3.125 5.55 1.3" size="3.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.8361 0.7903 0.8239 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.75 1.3" size="0.05 2.75 1.3" contype="0" conaffinity="1" rgba="0.8361 0.7903 0.8239 1"/>
    <geom name="wall_e" type="box" pos="6.3 2.75 1.3" size="0.05 2.75 1.3" contype="0" conaffinity="1" rgba="0.8361 0.7903 0.8239 1"/>
    <geom name="ceiling" type="box" pos="3.125 2.75 2.65" size="3.225 2.85 0.05" group="1" rgba="0.8779 0.8298 0.8651 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="5.9055 1.5 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="1.1815 0.3445 0.44" rgba="0.7974 0.7884 0.6719 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="1.1815 0.3445 0.02" rgba="0.6379 0.6307 0.5375 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="1.1815 0.3445 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="4.7 5.1465 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.5135 0.3535 0.4" rgba="0.9007 0.9364 0.9219 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2935 0.46" size="0.5135 0.06 0.46" rgba="0.7205 0.7491 0.7375 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.5135 0.3535 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.28 1.45 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.361 0.28 0.45" rgba="0.2178 0.1205 0.1827 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.331 0.25 0.01" rgba="0.1742 0.0964 0.1461 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.361 0.28 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="3.85 0.291 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.8075 0.291 0.44" rgba="0.7597 0.7278 0.6623 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.8075 0.291 0.02" rgba="0.6077 0.5822 0.5298 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.8075 0.291 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.15 2.7 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.7605 0.489 0.025" rgba="0.571 0.2888 0.2621 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.4563 0.2934 0.355" rgba="0.4568 0.2311 0.2096 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.7605 0.489 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.164 4.8 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.164 0.164 0.26" rgba="0.2741 0.4028 0.3064 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1476 0.1476 0.015" rgba="0.2193 0.3222 0.2451 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.164 0.164 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.3715 3.9 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.3565 0.9" size="0.413 0.015 0.9" rgba="0.852 0.8892 0.8867 1"/>
      <geom name="ent10_left" type="box" pos="-0.398 0 0.9" size="0.015 0.3715 0.9" rgba="0.852 0.8892 0.8867 1"/>
      <geom name="ent10_right" type="box" pos="0.398 0 0.9" size="0.015 0.3715 0.9" rgba="0.852 0.8892 0.8867 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.383 0.3415 0.015" rgba="0.852 0.8892 0.8867 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.383 0.3415 0.015" rgba="0.852 0.8892 0.8867 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.413 0.3715 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.413 0.3715 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="44.32" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.413 0.015 0.9" size="0.413 0.015 0.9" rgba="0.7242 0.7558 0.7537 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="4.3465 0.2115 0.92" euler="0 0 0">
      <geom name="ent11_back" type="box" pos="0 -0.1965 0.16" size="0.291 0.015 0.16" rgba="0.1745 0.0836 0.1287 1"/>
      <geom name="ent11_left" type="box" pos="-0.276 0 0.16" size="0.015 0.2115 0.16" rgba="0.1745 0.0836 0.1287 1"/>
      <geom name="ent11_right" type="box" pos="0.276 0 0.16" size="0.015 0.2115 0.16" rgba="0.1745 0.0836 0.1287 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.261 0.1815 0.015" rgba="0.1745 0.0836 0.1287 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.261 0.1815 0.015" rgba="0.1745 0.0836 0.1287 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.291 0.2115 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.291 0.2115 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="42.2" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.291 0.015 0.16" size="0.291 0.015 0.16" rgba="0.1483 0.071 0.1094 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="0.268 2.9 0" euler="0 0 -1.5708">
      <geom name="ent12_back" type="box" pos="0 -0.253 0.425" size="0.3215 0.015 0.425" rgba="0.619 0.561 0.4284 1"/>
      <geom name="ent12_left" type="box" pos="-0.3065 0 0.425" size="0.015 0.268 0.425" rgba="0.619 0.561 0.4284 1"/>
      <geom name="ent12_right" type="box" pos="0.3065 0 0.425" size="0.015 0.268 0.425" rgba="0.619 0.561 0.4284 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.2915 0.238 0.015" rgba="0.619 0.561 0.4284 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.2915 0.238 0.015" rgba="0.619 0.561 0.4284 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.3215 0.268 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.3215 0.268 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="42.67" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.3215 0.015 0.425" size="0.3215 0.015 0.425" rgba="0.5261 0.4769 0.3641 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="1.15 0.277 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.262 0.35" size="0.3045 0.015 0.35" rgba="0.5985 0.3706 0.3662 1"/>
      <geom name="ent13_left" type="box" pos="-0.2895 0 0.35" size="0.015 0.277 0.35" rgba="0.5985 0.3706 0.3662 1"/>
      <geom name="ent13_right" type="box" pos="0.2895 0 0.35" size="0.015 0.277 0.35" rgba="0.5985 0.3706 0.3662 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2745 0.247 0.015" rgba="0.5985 0.3706 0.3662 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2745 0.247 0.015" rgba="0.5985 0.3706 0.3662 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.3045 0.277 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.292 0.35" size="0.3045 0.015 0.35" rgba="0.5087 0.315 0.3113 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2445 0.247 0.015" rgba="0.419 0.2594 0.2563 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="2.65 5.219 0" euler="0 0 3.1416">
      <geom name="ent14_back" type="box" pos="0 -0.266 0.35" size="0.309 0.015 0.35" rgba="0.614 0.4149 0.3134 1"/>
      <geom name="ent14_left" type="box" pos="-0.294 0 0.35" size="0.015 0.281 0.35" rgba="0.614 0.4149 0.3134 1"/>
      <geom name="ent14_right" type="box" pos="0.294 0 0.35" size="0.015 0.281 0.35" rgba="0.614 0.4149 0.3134 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.279 0.251 0.015" rgba="0.614 0.4149 0.3134 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.279 0.251 0.015" rgba="0.614 0.4149 0.3134 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.309 0.281 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.296 0.35" size="0.309 0.015 0.35" rgba="0.5219 0.3526 0.2664 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.249 0.251 0.015" rgba="0.4298 0.2904 0.2194 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="4.3577 4.9397 0.95" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.04 0.1 0.15" rgba="0.6939 0.7469 0.7863 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.04 0.1 0.15" rgba="0.6939 0.7469 0.7863 1"/>
    </body>
    <body name="ent16" mocap="true" pos="5.9055 2.4846 0.9595" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.0395 0.0395 0.0395" rgba="0.734 0.1625 0.1647 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.0395 0.0395 0.0395" rgba="0.734 0.1625 0.1647 1"/>
    </body>
    <body name="ent17" mocap="true" pos="3.3945 2.193 0.792" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.0825 0.0825 0.032" rgba="0.3624 0.4833 0.8642 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.0825 0.0825 0.032" rgba="0.3624 0.4833 0.8642 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.85 0.4365 0.971" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0465 0.0465 0.051" rgba="0.8966 0.8906 0.7946 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0465 0.0465 0.051" rgba="0.8966 0.8906 0.7946 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.9055 2.7 0.7705" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.1555 0.0205 0.0105" rgba="0.77 0.6397 0.8216 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.1555 0.0205 0.0105" rgba="0.77 0.6397 0.8216 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.85 0.1455 0.9565" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.052 0.0365 0.0365" rgba="0.6221 0.4884 0.2251 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.052 0.0365 0.0365" rgba="0.6221 0.4884 0.2251 1"/>
    </body>
    <body name="ent21" mocap="true" pos="5.9055 0.9093 0.934" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.117 0.117 0.014" rgba="0.9696 0.8997 0.98 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.117 0.117 0.014" rgba="0.9696 0.8997 0.98 1"/>
    </body>
    <body name="ent22" mocap="true" pos="5.9055 2.0907 0.952" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0265 0.0265 0.032" rgba="0.9329 0.9386 0.9261 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0265 0.0265 0.032" rgba="0.9329 0.9386 0.9261 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.3945 3.207 0.8055" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0225 0.0225 0.0455" rgba="0.9173 0.98 0.9613 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0225 0.0225 0.0455" rgba="0.9173 0.98 0.9613 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.2007 3.9 0.918" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.078 0.078 0.068" rgba="0.4184 0.6867 0.2324 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.078 0.078 0.068" rgba="0.4184 0.6867 0.2324 1"/>
    </body>
    <body name="ent25" mocap="true" pos="5.0423 4.9397 0.8195" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.049 0.0345 0.0195" rgba="0.98 0.8305 0.2492 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.049 0.0345 0.0195" rgba="0.98 0.8305 0.2492 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.5423 3.6447 0.9235" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.084 0.084 0.0735" rgba="0.4166 0.7431 0.3108 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.084 0.084 0.0735" rgba="0.4166 0.7431 0.3108 1"/>
    </body>
    <body name="ent27" mocap="true" pos="5.9055 1.6969 0.9295" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.141 0.0375 0.0095" rgba="0.1678 0.1581 0.2791 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.141 0.0375 0.0095" rgba="0.1678 0.1581 0.2791 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.9055 3.207 0.7695" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.146 0.0195 0.0095" rgba="0.77 0.7685 0.8039 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.146 0.0195 0.0095" rgba="0.77 0.7685 0.8039 1"/>
    </body>
    <body name="ent29" mocap="true" pos="5.9055 1.3031 0.9305" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.158 0.042 0.0105" rgba="0.1702 0.1222 0.2733 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.158 0.042 0.0105" rgba="0.1702 0.1222 0.2733 1"/>
    </body>
    <body name="ent30" mocap="true" pos="5.9055 0.5154 0.9505" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.0255 0.0255 0.0305" rgba="0.98 0.8924 0.8787 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.0255 0.0255 0.0305" rgba="0.98 0.8924 0.8787 1"/>
    </body>
    <body name="ent31" mocap="true" pos="3.3117 0.4365 0.988" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.0775 0.0775 0.068" rgba="0.379 0.702 0.2444 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.0775 0.0775 0.068" rgba="0.379 0.702 0.2444 1"/>
    </body>
    <body name="ent32" mocap="true" pos="3.3945 2.7 0.7705" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.1605 0.0215 0.0105" rgba="0.6745 0.7296 0.6706 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.1605 0.0215 0.0105" rgba="0.6745 0.7296 0.6706 1"/>
    </body>
    <body name="ent33" mocap="true" pos="1.2722 0.277 0.1005" euler="0 0 0">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.0935 0.0155 0.0105" rgba="0.7184 0.7564 0.7908 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.0935 0.0155 0.0105" rgba="0.7184 0.7564 0.7908 1"/>
    </body>
    <body name="ent34" mocap="true" pos="3.3117 0.1455 0.952" euler="0 0 0">
      <geom name="ent34_box" type="box" pos="0 0 -50" size="0.082 0.082 0.032" rgba="0.3481 0.4461 0.7901 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 0" size="0.082 0.082 0.032" rgba="0.3481 0.4461 0.7901 1"/>
    </body>
    <body name="ent35" mocap="true" pos="5.0423 5.2333 0.821" euler="0 0 3.1416">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.053 0.037 0.021" rgba="0.959 0.8911 0.2466 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.053 0.037 0.021" rgba="0.959 0.8911 0.2466 1"/>
    </body>
    <body name="ent36" mocap="true" pos="2.9055 2.193 0.8065" euler="0 0 1.5708">
      <geom name="ent36_box" type="box" pos="0 0 -50" size="0.023 0.023 0.0465" rgba="0.0863 0.0449 0.0488 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 0" size="0.023 0.023 0.0465" rgba="0.0863 0.0449 0.0488 1"/>
    </body>
    <body name="ent37" mocap="true" pos="0.387 2.7057 0.0625" euler="0 0 -1.5708">
      <geom name="ent37_box" type="box" pos="0 0 -50" size="0.084 0.084 0.0325" rgba="0.2883 0.4725 0.8189 1"/>
      <geom name="ent37_ell" type="ellipsoid" pos="0 0 0" size="0.084 0.084 0.0325" rgba="0.2883 0.4725 0.8189 1"/>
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
    <text name="lacma.seed" data="37"/>
    <text name="lacma.size" data="6.25 5.5"/>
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
    <text name="lacma.ent15" data="Faucet on=ent01 spot=2"/>
    <text name="lacma.ent16" data="Apple on=ent00 spot=5"/>
    <text name="lacma.ent17" data="Bowl on=ent04 spot=4"/>
    <text name="lacma.ent18" data="Mug on=ent03 spot=0"/>
    <text name="lacma.ent19" data="Knife on=ent04 spot=0"/>
    <text name="lacma.ent20" data="Potato on=ent03 spot=3"/>
    <text name="lacma.ent21" data="Plate on=ent00 spot=2"/>
    <text name="lacma.ent22" data="Egg on=ent00 spot=3"/>
    <text name="lacma.ent23" data="SaltShaker on=ent04 spot=5"/>
    <text name="lacma.ent24" data="Lettuce on=ent10 spot=3"/>
    <text name="lacma.ent25" data="DishSponge on=ent01 spot=1"/>
    <text name="lacma.ent26" data="Lettuce on=ent10 spot=2"/>
    <text name="lacma.ent27" data="Spatula on=ent00 spot=1"/>
    <text name="lacma.ent28" data="Knife on=ent04 spot=2"/>
    <text name="lacma.ent29" data="Spatula on=ent00 spot=0"/>
    <text name="lacma.ent30" data="Egg on=ent00 spot=4"/>
    <text name="lacma.ent31" data="Lettuce on=ent03 spot=1"/>
    <text name="lacma.ent32" data="Knife on=ent04 spot=3"/>
    <text name="lacma.ent33" data="Fork on=ent13 spot=3"/>
    <text name="lacma.ent34" data="Bowl on=ent03 spot=4"/>
    <text name="lacma.ent35" data="DishSponge on=ent01 spot=4"/>
    <text name="lacma.ent36" data="PepperShaker on=ent04 spot=1"/>
    <text name="lacma.ent37" data="Bowl on=ent12 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2 1.75 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
