<mujoco model="bedroom_009">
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
    <light name="sun" directional="true" pos="3.25 2.375 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.25 2.375 0" size="0 0 0.05" rgba="0.5402 0.4989 0.3635 1"/>
    <geom name="wall_s" type="box" pos="3.25 -0.05 1.3" size="3.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.9151 0.8957 0.7782 1"/>
    <geom name="wall_n" type="box" pos="3.25 4.8 1.3" size="3.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.9151 0.8957 0.7782 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.375 1.3" size="0.05 2.375 1.3" contype="0" conaffinity="1" rgba="0.9151 0.8957 0.7782 1"/>
    <geom name="wall_e" type="box" pos="6.55 2.375 1.3" size="0.05 2.375 1.3" contype="0" conaffinity="1" rgba="0.9151 0.8957 0.7782 1"/>
    <geom name="ceiling" type="box" pos="3.25 2.375 2.65" size="3.35 2.475 0.05" group="1" rgba="0.9609 0.9405 0.8171 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="1.0125 1.8 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.81 0.9625 0.3" rgba="0.9299 0.7883 0.9316 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.9625 0.5" size="0.81 0.05 0.5" rgba="0.7439 0.6307 0.7453 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.81 1.0125 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="6.1325 3.6 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.7355 0.3675 0.025" rgba="0.5029 0.3296 0.2691 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.4413 0.2205 0.35" rgba="0.4023 0.2637 0.2153 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.7355 0.3675 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.15 4.534 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.4755 0.216 0.43" rgba="0.4606 0.247 0.2512 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.4755 0.216 0.02" rgba="0.3685 0.1976 0.2009 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.4755 0.216 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="5 4.485 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.265 0.265 0.025" rgba="0.5268 0.4598 0.2219 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.159 0.159 0.275" rgba="0.4215 0.3678 0.1775 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.265 0.265 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.75 0.1775 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.4565 0.1775 0.58" rgba="0.6839 0.6228 0.4296 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.4565 0.1775 0.02" rgba="0.5471 0.4983 0.3436 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.4565 0.1775 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="6.25 0.1655 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1655 0.1655 0.26" rgba="0.2216 0.4264 0.2342 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1489 0.1489 0.015" rgba="0.1772 0.3411 0.1874 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1655 0.1655 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="6.275 2.4 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.21 0.275" size="0.225 0.015 0.275" rgba="0.4206 0.3409 0.3378 1"/>
      <geom name="ent10_left" type="box" pos="-0.21 0 0.275" size="0.015 0.225 0.275" rgba="0.4206 0.3409 0.3378 1"/>
      <geom name="ent10_right" type="box" pos="0.21 0 0.275" size="0.015 0.225 0.275" rgba="0.4206 0.3409 0.3378 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.535" size="0.195 0.195 0.015" rgba="0.4206 0.3409 0.3378 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.195 0.195 0.015" rgba="0.4206 0.3409 0.3378 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.275" size="0.225 0.225 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.225 0.225 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.33" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.225 0.015 0.275" size="0.225 0.015 0.275" rgba="0.3575 0.2898 0.2871 1" mass="1"/>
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
    <body name="ent13" pos="2.85 0.269 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.254 0.35" size="0.296 0.015 0.35" rgba="0.6049 0.3875 0.2809 1"/>
      <geom name="ent13_left" type="box" pos="-0.281 0 0.35" size="0.015 0.269 0.35" rgba="0.6049 0.3875 0.2809 1"/>
      <geom name="ent13_right" type="box" pos="0.281 0 0.35" size="0.015 0.269 0.35" rgba="0.6049 0.3875 0.2809 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.266 0.239 0.015" rgba="0.6049 0.3875 0.2809 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.266 0.239 0.015" rgba="0.6049 0.3875 0.2809 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.296 0.269 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.284 0.35" size="0.296 0.015 0.35" rgba="0.5142 0.3294 0.2387 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.236 0.239 0.015" rgba="0.4235 0.2713 0.1966 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="1.467 4.426 1.1055" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1005 0.1005 0.2055" rgba="0.8898 0.927 0.6612 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1005 0.1005 0.2055" rgba="0.8898 0.927 0.6612 1"/>
    </body>
    <body name="ent16" mocap="true" pos="5.9487 3.6 0.7715" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1185 0.086 0.0215" rgba="0.535 0.2175 0.2874 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1185 0.086 0.0215" rgba="0.535 0.2175 0.2874 1"/>
    </body>
    <body name="ent17" mocap="true" pos="4.8675 4.3083 0.607" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.037 0.069 0.007" rgba="0.0502 0.1594 0.0725 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.037 0.069 0.007" rgba="0.0502 0.1594 0.0725 1"/>
    </body>
    <body name="ent18" mocap="true" pos="5.1325 4.485 0.6585" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.053 0.053 0.0585" rgba="0.8553 0.8454 0.9279 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.053 0.053 0.0585" rgba="0.8553 0.8454 0.9279 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.833 4.642 0.951" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0615 0.036 0.051" rgba="0.7544 0.2233 0.2038 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0615 0.036 0.051" rgba="0.7544 0.2233 0.2038 1"/>
    </body>
    <body name="ent20" mocap="true" pos="6.3163 3.6 0.7555" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.0915 0.0055 0.0055" rgba="0.98 0.7864 0.0879 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.0915 0.0055 0.0055" rgba="0.98 0.7864 0.0879 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.732 0.269 0.0955" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.065 0.065 0.0055" rgba="0.7928 0.8719 0.8467 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.065 0.065 0.0055" rgba="0.7928 0.8719 0.8467 1"/>
    </body>
    <body name="ent22" mocap="true" pos="5.9487 4.0903 0.766" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.184 0.13 0.016" rgba="0.4176 0.3804 0.3671 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.184 0.13 0.016" rgba="0.4176 0.3804 0.3671 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.4457 0.2662 1.348" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.074 0.074 0.148" rgba="0.3639 0.5441 0.6296 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.074 0.074 0.148" rgba="0.3639 0.5441 0.6296 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.732 0.1097 0.099" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0325 0.0185 0.009" rgba="0.8958 0.7387 0.2318 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0325 0.0185 0.009" rgba="0.8958 0.7387 0.2318 1"/>
    </body>
    <body name="ent25" mocap="true" pos="1.0625 2.205 0.6615" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.231 0.18 0.0615" rgba="0.9701 0.8308 0.5666 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.231 0.18 0.0615" rgba="0.9701 0.8308 0.5666 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.75 0.2662 1.2055" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0635 0.0635 0.0055" rgba="0.9046 0.8796 0.953 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0635 0.0635 0.0055" rgba="0.9046 0.8796 0.953 1"/>
    </body>
    <body name="ent27" mocap="true" pos="4.0543 0.0888 1.2475" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.095 0.057 0.0475" rgba="0.5849 0.7274 0.8039 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.095 0.057 0.0475" rgba="0.5849 0.7274 0.8039 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.968 0.4283 0.0975" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.026 0.026 0.0075" rgba="0.6204 0.6015 0.1212 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.026 0.026 0.0075" rgba="0.6204 0.6015 0.1212 1"/>
    </body>
    <body name="ent29" mocap="true" pos="5.1325 4.6617 0.6075" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0395 0.074 0.0075" rgba="0.1197 0.1391 0.0851 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0395 0.074 0.0075" rgba="0.1197 0.1391 0.0851 1"/>
    </body>
    <body name="ent30" mocap="true" pos="4.8675 4.6617 0.6075" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.025 0.025 0.0075" rgba="0.7025 0.6376 0.1774 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.025 0.025 0.0075" rgba="0.7025 0.6376 0.1774 1"/>
    </body>
    <body name="ent31" mocap="true" pos="3.75 0.0888 1.205" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.0415 0.027 0.005" rgba="0.1857 0.4623 0.7932 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.0415 0.027 0.005" rgba="0.1857 0.4623 0.7932 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.4208 2.205 0.607" euler="0 0 -1.5708">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.023 0.023 0.007" rgba="0.7395 0.561 0.2476 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.023 0.023 0.007" rgba="0.7395 0.561 0.2476 1"/>
    </body>
    <body name="ent33" mocap="true" pos="6.3163 4.0903 0.797" euler="0 0 1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.056 0.0325 0.047" rgba="0.8146 0.3741 0.2527 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.056 0.0325 0.047" rgba="0.8146 0.3741 0.2527 1"/>
    </body>
    <body name="ent34" mocap="true" pos="0.833 4.426 1.0145" euler="0 0 3.1416">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.055 0.055 0.1145" rgba="0.7041 0.7079 0.6166 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.055 0.055 0.1145" rgba="0.7041 0.7079 0.6166 1"/>
    </body>
    <body name="ent35" mocap="true" pos="6.3163 3.1097 0.788" euler="0 0 1.5708">
      <geom name="ent35_box" type="box" pos="0 0 -50" size="0.0975 0.0975 0.038" rgba="0.3536 0.5645 0.8253 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 0" size="0.0975 0.0975 0.038" rgba="0.3536 0.5645 0.8253 1"/>
    </body>
    <body name="ent36" mocap="true" pos="4.0543 0.2662 1.205" euler="0 0 0">
      <geom name="ent36_box" type="box" pos="0 0 0" size="0.088 0.005 0.005" rgba="0.8759 0.8093 0.1014 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 -50" size="0.088 0.005 0.005" rgba="0.8759 0.8093 0.1014 1"/>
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
    <text name="lacma.room_type" data="bedroom"/>
    <text name="lacma.seed" data="9"/>
    <text name="lacma.size" data="6.5 4.75"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent10" data="Safe"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent02 spot=1"/>
    <text name="lacma.ent16" data="Book on=ent01 spot=0"/>
    <text name="lacma.ent17" data="CellPhone on=ent03 spot=1"/>
    <text name="lacma.ent18" data="Mug on=ent03 spot=2"/>
    <text name="lacma.ent19" data="AlarmClock on=ent02 spot=5"/>
    <text name="lacma.ent20" data="Pencil on=ent01 spot=3"/>
    <text name="lacma.ent21" data="CD on=ent13 spot=2"/>
    <text name="lacma.ent22" data="Laptop on=ent01 spot=2"/>
    <text name="lacma.ent23" data="Vase on=ent04 spot=1"/>
    <text name="lacma.ent24" data="KeyChain on=ent13 spot=4"/>
    <text name="lacma.ent25" data="Pillow on=ent00 spot=2"/>
    <text name="lacma.ent26" data="CD on=ent04 spot=0"/>
    <text name="lacma.ent27" data="TissueBox on=ent04 spot=5"/>
    <text name="lacma.ent28" data="Watch on=ent13 spot=1"/>
    <text name="lacma.ent29" data="CellPhone on=ent03 spot=4"/>
    <text name="lacma.ent30" data="Watch on=ent03 spot=5"/>
    <text name="lacma.ent31" data="CreditCard on=ent04 spot=3"/>
    <text name="lacma.ent32" data="Watch on=ent00 spot=4"/>
    <text name="lacma.ent33" data="AlarmClock on=ent01 spot=5"/>
    <text name="lacma.ent34" data="Statue on=ent02 spot=2"/>
    <text name="lacma.ent35" data="Bowl on=ent01 spot=4"/>
    <text name="lacma.ent36" data="Pencil on=ent04 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="5 0.25 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
