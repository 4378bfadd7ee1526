<mujoco model="bathroom_043">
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
    <light name="sun" directional="true" pos="1.875 1.75 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.875 1.75 0" size="0 0 0.05" rgba="0.768 0.8262 0.8199 1"/>
    <geom name="wall_s" type="box" pos="1.875 -0.05 1.3" size="1.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8753 0.8583 0.815 1"/>
    <geom name="wall_n" type="box" pos="1.875 3.55 1.3" size="1.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8753 0.8583 0.815 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.75 1.3" size="0.05 1.75 1.3" contype="0" conaffinity="1" rgba="0.8753 0.8583 0.815 1"/>
    <geom name="wall_e" type="box" pos="3.8 1.75 1.3" size="0.05 1.75 1.3" contype="0" conaffinity="1" rgba="0.8753 0.8583 0.815 1"/>
    <geom name="ceiling" type="box" pos="1.875 1.75 2.65" size="1.975 1.85 0.05" group="1" rgba="0.9191 0.9012 0.8558 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.31 1.05 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1197 0.21 0.21" rgba="0.9096 0.98 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.21 0.375" size="0.1995 0.1 0.375" rgba="0.7276 0.784 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.1995 0.31 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="3.4835 0.6 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.387 0.2665 0.4" rgba="0.7754 0.823 0.8252 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2065 0.46" size="0.387 0.06 0.46" rgba="0.6203 0.6584 0.6602 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.387 0.2665 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3.3085 2.05 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.883 0.4415 0.075" rgba="0.98 0.98 0.9493 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.3915 0.275" size="0.883 0.05 0.275" rgba="0.784 0.784 0.7594 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.883 0.4415 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="1.65 0.3545 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.2345 0.3545 0.44" rgba="0.7251 0.7794 0.6789 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.2345 0.3545 0.02" rgba="0.5801 0.6235 0.5432 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.2345 0.3545 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.1 3.345 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.155 0.155 0.26" rgba="0.3558 0.299 0.2368 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1395 0.1395 0.015" rgba="0.2846 0.2392 0.1894 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.155 0.155 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="1.85 3.433 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 -0.047 0.85" size="0.224 0.02 0.25" rgba="0.6311 0.7184 0.6523 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.224 0.067 0.02" rgba="0.5049 0.5747 0.5218 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.224 0.067 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.6 3.2435 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.2415 0.425" size="0.308 0.015 0.425" rgba="0.596 0.5144 0.3305 1"/>
      <geom name="ent10_left" type="box" pos="-0.293 0 0.425" size="0.015 0.2565 0.425" rgba="0.596 0.5144 0.3305 1"/>
      <geom name="ent10_right" type="box" pos="0.293 0 0.425" size="0.015 0.2565 0.425" rgba="0.596 0.5144 0.3305 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.278 0.2265 0.015" rgba="0.596 0.5144 0.3305 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.278 0.2265 0.015" rgba="0.596 0.5144 0.3305 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.308 0.2565 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.308 0.2565 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.45" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.308 0.015 0.425" size="0.308 0.015 0.425" rgba="0.5066 0.4372 0.281 1" mass="1"/>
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
    <body name="ent13" pos="2.4 3.276 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.209 0.35" size="0.2465 0.015 0.35" rgba="0.5973 0.3714 0.3414 1"/>
      <geom name="ent13_left" type="box" pos="-0.2315 0 0.35" size="0.015 0.224 0.35" rgba="0.5973 0.3714 0.3414 1"/>
      <geom name="ent13_right" type="box" pos="0.2315 0 0.35" size="0.015 0.224 0.35" rgba="0.5973 0.3714 0.3414 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2165 0.194 0.015" rgba="0.5973 0.3714 0.3414 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2165 0.194 0.015" rgba="0.5973 0.3714 0.3414 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2465 0.224 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.239 0.35" size="0.2465 0.015 0.35" rgba="0.5077 0.3157 0.2902 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.1865 0.194 0.015" rgba="0.4181 0.26 0.239 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="3.3203 0.858 0.9395" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.037 0.093 0.1395" rgba="0.7221 0.8103 0.7666 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.037 0.093 0.1395" rgba="0.7221 0.8103 0.7666 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.8558 0.3545 0.934" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.0425 0.0285 0.014" rgba="0.9387 0.6764 0.8534 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.0425 0.0285 0.014" rgba="0.9387 0.6764 0.8534 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.6213 0.3545 0.9305" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.1305 0.1305 0.0105" rgba="0.5631 0.2308 0.5304 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.1305 0.1305 0.0105" rgba="0.5631 0.2308 0.5304 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.4442 0.3545 0.9735" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.0535 0.0535 0.0535" rgba="0.98 0.959 0.9607 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.0535 0.0535 0.0535" rgba="0.98 0.959 0.9607 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.55 1.1098 0.541" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.039 0.039 0.121" rgba="0.1241 0.5788 0.8706 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.039 0.039 0.121" rgba="0.1241 0.5788 0.8706 1"/>
    </body>
    <body name="ent20" mocap="true" pos="1.8873 3.433 1.272" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.1515 0.0255 0.202" rgba="0.3217 0.6149 0.9004 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.1515 0.0255 0.202" rgba="0.3217 0.6149 0.9004 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.2673 0.3545 0.971" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.102 0.061 0.051" rgba="0.5848 0.737 0.9021 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.102 0.061 0.051" rgba="0.5848 0.737 0.9021 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.6787 0.3545 1.073" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.061 0.061 0.153" rgba="0.1515 0.5978 0.3292 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.061 0.061 0.153" rgba="0.1515 0.5978 0.3292 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.27 0.9902 0.4755" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0555 0.0555 0.0555" rgba="0.9057 0.9003 0.9196 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0555 0.0555 0.0555" rgba="0.9057 0.9003 0.9196 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.27 1.1098 0.473" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.053 0.053 0.053" rgba="0.9653 0.98 0.9641 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.053 0.053 0.053" rgba="0.9653 0.98 0.9641 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.41 1.1098 0.556" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0435 0.0435 0.136" rgba="0.2328 0.529 0.8241 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0435 0.0435 0.136" rgba="0.2328 0.529 0.8241 1"/>
    </body>
    <body name="ent26" mocap="true" pos="1.0327 0.3545 1.076" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.0625 0.0625 0.156" rgba="0.239 0.6587 0.3118 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.0625 0.0625 0.156" rgba="0.239 0.6587 0.3118 1"/>
    </body>
    <body name="ent27" mocap="true" pos="3.0628 2.6387 0.1595" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.1205 0.1205 0.0095" rgba="0.6159 0.313 0.6107 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.1205 0.1205 0.0095" rgba="0.6159 0.313 0.6107 1"/>
    </body>
    <body name="ent28" mocap="true" pos="3.3203 0.342 0.819" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.047 0.033 0.019" rgba="0.9 0.9045 0.1527 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.047 0.033 0.019" rgba="0.9 0.9045 0.1527 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.55 0.9902 0.4755" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.0555 0.0555 0.0555" rgba="0.9188 0.9309 0.9175 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.0555 0.0555 0.0555" rgba="0.9188 0.9309 0.9175 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.0628 1.4613 0.161" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.1375 0.1375 0.011" rgba="0.5216 0.3629 0.6635 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.1375 0.1375 0.011" rgba="0.5216 0.3629 0.6635 1"/>
    </body>
    <body name="ent31" mocap="true" pos="3.5267 0.6 0.8215" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.054 0.0375 0.0215" rgba="0.9492 0.8591 0.2297 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.054 0.0375 0.0215" rgba="0.9492 0.8591 0.2297 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.41 0.9902 0.547" euler="0 0 -1.5708">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.0405 0.0405 0.127" rgba="0.1452 0.5097 0.9039 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.0405 0.0405 0.127" rgba="0.1452 0.5097 0.9039 1"/>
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
    <text name="lacma.seed" data="43"/>
    <text name="lacma.size" data="3.75 3.5"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=2"/>
    <text name="lacma.ent16" data="SoapBar on=ent03 spot=1"/>
    <text name="lacma.ent17" data="Cloth on=ent03 spot=4"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent03 spot=0"/>
    <text name="lacma.ent19" data="SprayBottle on=ent00 spot=0"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=0"/>
    <text name="lacma.ent21" data="TissueBox on=ent03 spot=3"/>
    <text name="lacma.ent22" data="ScrubBrush on=ent03 spot=5"/>
    <text name="lacma.ent23" data="ToiletPaper on=ent00 spot=5"/>
    <text name="lacma.ent24" data="ToiletPaper on=ent00 spot=4"/>
    <text name="lacma.ent25" data="SprayBottle on=ent00 spot=2"/>
    <text name="lacma.ent26" data="ScrubBrush on=ent03 spot=2"/>
    <text name="lacma.ent27" data="Cloth on=ent02 spot=2"/>
    <text name="lacma.ent28" data="DishSponge on=ent01 spot=1"/>
    <text name="lacma.ent29" data="ToiletPaper on=ent00 spot=1"/>
    <text name="lacma.ent30" data="Cloth on=ent02 spot=1"/>
    <text name="lacma.ent31" data="DishSponge on=ent01 spot=3"/>
    <text name="lacma.ent32" data="SprayBottle on=ent00 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2 2.25 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
