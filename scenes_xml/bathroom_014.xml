<mujoco model="bathroom_014">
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
    <light name="sun" directional="true" pos="1.875 1.5 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.875 1.5 0" size="0 0 0.05" rgba="0.8486 0.779 0.8096 1"/>
    <geom name="wall_s" type="box" pos="1.875 -0.05 1.3" size="1.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8291 0.8084 0.8309 1"/>
    <geom name="wall_n" type="box" pos="1.875 3.05 1.3" size="1.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8291 0.8084 0.8309 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.5 1.3" size="0.05 1.5 1.3" contype="0" conaffinity="1" rgba="0.8291 0.8084 0.8309 1"/>
    <geom name="wall_e" type="box" pos="3.8 1.5 1.3" size="0.05 1.5 1.3" contype="0" conaffinity="1" rgba="0.8291 0.8084 0.8309 1"/>
    <geom name="ceiling" type="box" pos="1.875 1.5 2.65" size="1.975 1.6 0.05" group="1" rgba="0.8705 0.8489 0.8725 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.7 2.6375 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1398 0.2625 0.21" rgba="0.9192 0.929 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.2625 0.375" size="0.233 0.1 0.375" rgba="0.7354 0.7432 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.233 0.3625 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.2935 1.55 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.426 0.2935 0.4" rgba="0.828 0.9047 0.8467 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2335 0.46" size="0.426 0.06 0.46" rgba="0.6624 0.7238 0.6773 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.426 0.2935 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.4 2.5415 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.9175 0.4585 0.075" rgba="0.9659 0.8511 0.968 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.4085 0.275" size="0.9175 0.05 0.275" rgba="0.7727 0.6809 0.7744 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.9175 0.4585 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="1.75 0.276 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.584 0.276 0.44" rgba="0.7356 0.7895 0.7248 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.584 0.276 0.02" rgba="0.5885 0.6316 0.5798 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.584 0.276 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.557 1.55 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.193 0.193 0.26" rgba="0.28 0.2966 0.3248 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1737 0.1737 0.015" rgba="0.224 0.2373 0.2599 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.193 0.193 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.8 0.0685 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 -0.0485 0.85" size="0.229 0.02 0.25" rgba="0.6219 0.6494 0.7065 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.229 0.0685 0.02" rgba="0.4975 0.5195 0.5652 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.229 0.0685 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="3.562 2.4 0" euler="0 0 1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.484 0.188 0.58" rgba="0.6672 0.4715 0.4458 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.484 0.188 0.02" rgba="0.5338 0.3772 0.3567 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.484 0.188 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3.463 0.45 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.272 0.425" size="0.3445 0.015 0.425" rgba="0.6518 0.5541 0.3191 1"/>
      <geom name="ent10_left" type="box" pos="-0.3295 0 0.425" size="0.015 0.287 0.425" rgba="0.6518 0.5541 0.3191 1"/>
      <geom name="ent10_right" type="box" pos="0.3295 0 0.425" size="0.015 0.287 0.425" rgba="0.6518 0.5541 0.3191 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.3145 0.257 0.015" rgba="0.6518 0.5541 0.3191 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.3145 0.257 0.015" rgba="0.6518 0.5541 0.3191 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.3445 0.287 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3445 0.287 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="43.05" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3445 0.015 0.425" size="0.3445 0.015 0.425" rgba="0.554 0.471 0.2713 1" mass="1"/>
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
    <body name="ent13" pos="0.28 0.6 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.265 0.35" size="0.308 0.015 0.35" rgba="0.5466 0.4403 0.2515 1"/>
      <geom name="ent13_left" type="box" pos="-0.293 0 0.35" size="0.015 0.28 0.35" rgba="0.5466 0.4403 0.2515 1"/>
      <geom name="ent13_right" type="box" pos="0.293 0 0.35" size="0.015 0.28 0.35" rgba="0.5466 0.4403 0.2515 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.278 0.25 0.015" rgba="0.5466 0.4403 0.2515 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.278 0.25 0.015" rgba="0.5466 0.4403 0.2515 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.308 0.28 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.295 0.35" size="0.308 0.015 0.35" rgba="0.4646 0.3743 0.2137 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.248 0.25 0.015" rgba="0.3826 0.3082 0.176 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.4703 1.266 0.955" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0415 0.1035 0.155" rgba="0.7377 0.7702 0.8034 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0415 0.1035 0.155" rgba="0.7377 0.7702 0.8034 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.7699 2.3625 0.4355" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.047 0.031 0.0155" rgba="0.98 0.686 0.7563 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.047 0.031 0.0155" rgba="0.98 0.686 0.7563 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.7883 2.2873 0.159" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.113 0.113 0.009" rgba="0.5168 0.2563 0.5422 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.113 0.113 0.009" rgba="0.5168 0.2563 0.5422 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.6301 2.7125 0.475" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.055 0.055 0.055" rgba="0.9712 0.98 0.8915 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.055 0.055 0.055" rgba="0.9712 0.98 0.8915 1"/>
    </body>
    <body name="ent19" mocap="true" pos="1.75 0.414 1.0505" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.042 0.042 0.1305" rgba="0.1382 0.4666 0.8452 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.042 0.042 0.1305" rgba="0.1382 0.4666 0.8452 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.8382 0.0685 1.283" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.16 0.0265 0.213" rgba="0.2713 0.6212 0.9236 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.16 0.0265 0.213" rgba="0.2713 0.6212 0.9236 1"/>
    </body>
    <body name="ent21" mocap="true" pos="1.7883 2.6957 0.214" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.032 0.032 0.064" rgba="0.8848 0.964 0.7082 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.032 0.032 0.064" rgba="0.8848 0.964 0.7082 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.468 2.7227 1.282" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.032 0.032 0.082" rgba="0.3744 0.7638 0.3954 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.032 0.032 0.082" rgba="0.3744 0.7638 0.3954 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.468 2.4 1.2895" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.035 0.035 0.0895" rgba="0.4582 0.7694 0.3759 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.035 0.035 0.0895" rgba="0.4582 0.7694 0.3759 1"/>
    </body>
    <body name="ent24" mocap="true" pos="3.656 2.0773 1.2915" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0355 0.0355 0.0915" rgba="0.3897 0.7196 0.4401 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0355 0.0355 0.0915" rgba="0.3897 0.7196 0.4401 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.4 2.2873 0.1645" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.043 0.0285 0.0145" rgba="0.98 0.7148 0.7974 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.043 0.0285 0.0145" rgba="0.98 0.7148 0.7974 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.7699 2.5375 0.5105" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.035 0.035 0.0905" rgba="0.3825 0.7084 0.3632 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.035 0.035 0.0905" rgba="0.3825 0.7084 0.3632 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.4703 1.834 0.8215" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.0545 0.038 0.0215" rgba="0.9769 0.9049 0.1981 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.0545 0.038 0.0215" rgba="0.9769 0.9049 0.1981 1"/>
    </body>
    <body name="ent28" mocap="true" pos="1.3607 0.414 0.9305" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.131 0.131 0.0105" rgba="0.5678 0.3418 0.5393 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.131 0.131 0.0105" rgba="0.5678 0.3418 0.5393 1"/>
    </body>
    <body name="ent29" mocap="true" pos="3.656 2.7227 1.2745" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.0375 0.0375 0.0745" rgba="0.9335 0.9618 0.8197 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.0375 0.0375 0.0745" rgba="0.9335 0.9618 0.8197 1"/>
    </body>
    <body name="ent30" mocap="true" pos="1.3607 0.138 1.046" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.0405 0.0405 0.126" rgba="0.2637 0.5207 0.8503 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.0405 0.0405 0.126" rgba="0.2637 0.5207 0.8503 1"/>
    </body>
    <body name="ent31" mocap="true" pos="1.75 0.138 0.9745" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.0545 0.0545 0.0545" rgba="0.98 0.98 0.8991 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.0545 0.0545 0.0545" rgba="0.98 0.98 0.8991 1"/>
    </body>
    <body name="ent32" mocap="true" pos="2.1393 0.414 1.0105" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.035 0.035 0.0905" rgba="0.4097 0.6828 0.3316 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.035 0.035 0.0905" rgba="0.4097 0.6828 0.3316 1"/>
    </body>
    <body name="ent33" mocap="true" pos="2.1393 0.138 0.995" euler="0 0 0">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.0375 0.0375 0.075" rgba="0.8869 0.977 0.6826 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.0375 0.0375 0.075" rgba="0.8869 0.977 0.6826 1"/>
    </body>
    <body name="ent34" mocap="true" pos="3.0117 2.2873 0.215" euler="0 0 3.1416">
      <geom name="ent34_box" type="box" pos="0 0 -50" size="0.0325 0.0325 0.065" rgba="0.971 0.9569 0.725 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 0" size="0.0325 0.0325 0.065" rgba="0.971 0.9569 0.725 1"/>
    </body>
    <body name="ent35" mocap="true" pos="0.4703 1.55 0.82" euler="0 0 -1.5708">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.0505 0.035 0.02" rgba="0.9558 0.9099 0.1216 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.0505 0.035 0.02" rgba="0.9558 0.9099 0.1216 1"/>
    </body>
    <body name="ent36" mocap="true" pos="3.656 2.4 1.2705" euler="0 0 1.5708">
      <geom name="ent36_box" type="box" pos="0 0 -50" size="0.035 0.035 0.0705" rgba="0.98 0.9662 0.7678 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 0" size="0.035 0.035 0.0705" rgba="0.98 0.9662 0.7678 1"/>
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
    <text name="lacma.seed" data="14"/>
    <text name="lacma.size" data="3.75 3"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent06" data="Shelf"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=2"/>
    <text name="lacma.ent16" data="SoapBar on=ent00 spot=0"/>
    <text name="lacma.ent17" data="Cloth on=ent02 spot=2"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent00 spot=5"/>
    <text name="lacma.ent19" data="SprayBottle on=ent03 spot=0"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=1"/>
    <text name="lacma.ent21" data="Candle on=ent02 spot=5"/>
    <text name="lacma.ent22" data="SoapBottle on=ent06 spot=2"/>
    <text name="lacma.ent23" data="SoapBottle on=ent06 spot=0"/>
    <text name="lacma.ent24" data="SoapBottle on=ent06 spot=4"/>
    <text name="lacma.ent25" data="SoapBar on=ent02 spot=0"/>
    <text name="lacma.ent26" data="SoapBottle on=ent00 spot=2"/>
    <text name="lacma.ent27" data="DishSponge on=ent01 spot=1"/>
    <text name="lacma.ent28" data="Cloth on=ent03 spot=1"/>
    <text name="lacma.ent29" data="Candle on=ent06 spot=5"/>
    <text name="lacma.ent30" data="SprayBottle on=ent03 spot=4"/>
    <text name="lacma.ent31" data="ToiletPaper on=ent03 spot=3"/>
    <text name="lacma.ent32" data="SoapBottle on=ent03 spot=2"/>
    <text name="lacma.ent33" data="Candle on=ent03 spot=5"/>
    <text name="lacma.ent34" data="Candle on=ent02 spot=1"/>
    <text name="lacma.ent35" data="DishSponge on=ent01 spot=0"/>
    <text name="lacma.ent36" data="Candle on=ent06 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2 1.5 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
