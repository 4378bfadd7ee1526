<mujoco model="bathroom_009">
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
    <geom name="floor" type="plane" pos="1.625 1.75 0" size="0 0 0.05" rgba="0.7406 0.8291 0.8458 1"/>
    <geom name="wall_s" type="box" pos="1.625 -0.05 1.3" size="1.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8371 0.8901 0.754 1"/>
    <geom name="wall_n" type="box" pos="1.625 3.55 1.3" size="1.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8371 0.8901 0.754 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.75 1.3" size="0.05 1.75 1.3" contype="0" conaffinity="1" rgba="0.8371 0.8901 0.754 1"/>
    <geom name="wall_e" type="box" pos="3.3 1.75 1.3" size="0.05 1.75 1.3" contype="0" conaffinity="1" rgba="0.8371 0.8901 0.754 1"/>
    <geom name="ceiling" type="box" pos="1.625 1.75 2.65" size="1.725 1.85 0.05" group="1" rgba="0.8789 0.9346 0.7917 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="1.05 3.1045 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1524 0.2955 0.21" rgba="0.933 0.98 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.2955 0.375" size="0.254 0.1 0.375" rgba="0.7464 0.784 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.254 0.3955 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="1.8 0.329 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4775 0.329 0.4" rgba="0.8291 0.8527 0.9176 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.269 0.46" size="0.4775 0.06 0.46" rgba="0.6633 0.6822 0.7341 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4775 0.329 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.5 3.158 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.684 0.342 0.075" rgba="0.8945 0.9074 0.98 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.292 0.275" size="0.684 0.05 0.275" rgba="0.7156 0.7259 0.784 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.684 0.342 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.3135 2.25 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.1505 0.3135 0.44" rgba="0.8374 0.7355 0.7419 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.1505 0.3135 0.02" rgba="0.6699 0.5884 0.5935 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.1505 0.3135 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="1.55 3.32 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.18 0.18 0.26" rgba="0.2335 0.4184 0.3265 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.162 0.162 0.015" rgba="0.1868 0.3347 0.2612 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.18 0.18 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="3.1825 1.4 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 -0.0475 0.85" size="0.2255 0.02 0.25" rgba="0.6668 0.6533 0.799 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.2255 0.0675 0.02" rgba="0.5334 0.5226 0.6392 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.2255 0.0675 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.7 0.218 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.203 0.425" size="0.2615 0.015 0.425" rgba="0.5992 0.4358 0.2848 1"/>
      <geom name="ent10_left" type="box" pos="-0.2465 0 0.425" size="0.015 0.218 0.425" rgba="0.5992 0.4358 0.2848 1"/>
      <geom name="ent10_right" type="box" pos="0.2465 0 0.425" size="0.015 0.218 0.425" rgba="0.5992 0.4358 0.2848 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2315 0.188 0.015" rgba="0.5992 0.4358 0.2848 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2315 0.188 0.015" rgba="0.5992 0.4358 0.2848 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.2615 0.218 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2615 0.218 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.78" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2615 0.015 0.425" size="0.2615 0.015 0.425" rgba="0.5093 0.3705 0.242 1" mass="1"/>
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
    <body name="ent13" pos="3.0295 2.2 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2055 0.35" size="0.2425 0.015 0.35" rgba="0.5194 0.3865 0.2854 1"/>
      <geom name="ent13_left" type="box" pos="-0.2275 0 0.35" size="0.015 0.2205 0.35" rgba="0.5194 0.3865 0.2854 1"/>
      <geom name="ent13_right" type="box" pos="0.2275 0 0.35" size="0.015 0.2205 0.35" rgba="0.5194 0.3865 0.2854 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2125 0.1905 0.015" rgba="0.5194 0.3865 0.2854 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2125 0.1905 0.015" rgba="0.5194 0.3865 0.2854 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2425 0.2205 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2355 0.35" size="0.2425 0.015 0.35" rgba="0.4415 0.3285 0.2426 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.1825 0.1905 0.015" rgba="0.3636 0.2705 0.1998 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="2.1183 0.5235 0.936" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.036 0.0905 0.136" rgba="0.8296 0.762 0.7266 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.036 0.0905 0.136" rgba="0.8296 0.762 0.7266 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.3135 1.2912 0.935" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.045 0.03 0.015" rgba="0.9568 0.7613 0.7494 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.045 0.03 0.015" rgba="0.9568 0.7613 0.7494 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.3135 2.4418 0.93" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.1275 0.1275 0.01" rgba="0.5959 0.3327 0.5761 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.1275 0.1275 0.01" rgba="0.5959 0.3327 0.5761 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.9738 2.8075 0.474" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.054 0.054 0.054" rgba="0.8945 0.9445 0.9212 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.054 0.054 0.054" rgba="0.8945 0.9445 0.9212 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.9738 3.0045 0.5565" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.0435 0.0435 0.1365" rgba="0.2106 0.4414 0.8865 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.0435 0.0435 0.1365" rgba="0.2106 0.4414 0.8865 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.1825 1.3624 1.2515" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.136 0.0225 0.1815" rgba="0.3075 0.5216 0.8059 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.136 0.0225 0.1815" rgba="0.3075 0.5216 0.8059 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.1183 0.2545 0.82" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.05 0.035 0.02" rgba="0.8841 0.807 0.2653 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.05 0.035 0.02" rgba="0.8841 0.807 0.2653 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.3135 1.6747 0.93" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.123 0.123 0.01" rgba="0.5673 0.3243 0.5613 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.123 0.123 0.01" rgba="0.5673 0.3243 0.5613 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.956 3.254 0.3895" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.08 0.08 0.2395" rgba="0.4224 0.1867 0.1185 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.08 0.08 0.2395" rgba="0.4224 0.1867 0.1185 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.044 3.254 0.16" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.125 0.125 0.01" rgba="0.4952 0.3701 0.646 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.125 0.125 0.01" rgba="0.4952 0.3701 0.646 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.3135 2.0582 0.9305" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.1315 0.1315 0.0105" rgba="0.5945 0.3254 0.529 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.1315 0.1315 0.0105" rgba="0.5945 0.3254 0.529 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.9738 3.2015 0.5335" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0365 0.0365 0.1135" rgba="0.1524 0.5457 0.9429 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0365 0.0365 0.1135" rgba="0.1524 0.5457 0.9429 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.3135 2.8253 0.9785" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0585 0.0585 0.0585" rgba="0.9515 0.9109 0.9739 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0585 0.0585 0.0585" rgba="0.9515 0.9109 0.9739 1"/>
    </body>
    <body name="ent28" mocap="true" pos="1.1262 3.2015 0.476" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.056 0.056 0.056" rgba="0.964 0.948 0.98 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.056 0.056 0.056" rgba="0.964 0.948 0.98 1"/>
    </body>
    <body name="ent29" mocap="true" pos="1.1262 2.8075 0.5135" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.0365 0.0365 0.0935" rgba="0.3504 0.6532 0.3552 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.0365 0.0365 0.0935" rgba="0.3504 0.6532 0.3552 1"/>
    </body>
    <body name="ent30" mocap="true" pos="1.1262 3.0045 0.5785" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0635 0.0635 0.1585" rgba="0.2221 0.6347 0.2897 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0635 0.0635 0.1585" rgba="0.2221 0.6347 0.2897 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.3135 3.2088 1.0135" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.0365 0.0365 0.0935" rgba="0.3656 0.7046 0.469 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.0365 0.0365 0.0935" rgba="0.3656 0.7046 0.469 1"/>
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
    <text name="lacma.seed" data="9"/>
    <text name="lacma.size" data="3.25 3.5"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=2"/>
    <text name="lacma.ent16" data="SoapBar on=ent03 spot=5"/>
    <text name="lacma.ent17" data="Cloth on=ent03 spot=0"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent00 spot=1"/>
    <text name="lacma.ent19" data="SprayBottle on=ent00 spot=3"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=0"/>
    <text name="lacma.ent21" data="DishSponge on=ent01 spot=5"/>
    <text name="lacma.ent22" data="Cloth on=ent03 spot=3"/>
    <text name="lacma.ent23" data="Plunger on=ent02 spot=4"/>
    <text name="lacma.ent24" data="Cloth on=ent02 spot=5"/>
    <text name="lacma.ent25" data="Cloth on=ent03 spot=1"/>
    <text name="lacma.ent26" data="SprayBottle on=ent00 spot=5"/>
    <text name="lacma.ent27" data="ToiletPaper on=ent03 spot=2"/>
    <text name="lacma.ent28" data="ToiletPaper on=ent00 spot=4"/>
    <text name="lacma.ent29" data="SoapBottle on=ent00 spot=0"/>
    <text name="lacma.ent30" data="ScrubBrush on=ent00 spot=2"/>
    <text name="lacma.ent31" data="SoapBottle on=ent03 spot=4"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.25 2.5 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
