<mujoco model="bathroom_000">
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
    <light name="sun" directional="true" pos="2 1.625 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2 1.625 0" size="0 0 0.05" rgba="0.7852 0.8362 0.7809 1"/>
    <geom name="wall_s" type="box" pos="2 -0.05 1.3" size="2.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.9171 0.7897 0.8129 1"/>
    <geom name="wall_n" type="box" pos="2 3.3 1.3" size="2.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.9171 0.7897 0.8129 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.625 1.3" size="0.05 1.625 1.3" contype="0" conaffinity="1" rgba="0.9171 0.7897 0.8129 1"/>
    <geom name="wall_e" type="box" pos="4.05 1.625 1.3" size="0.05 1.625 1.3" contype="0" conaffinity="1" rgba="0.9171 0.7897 0.8129 1"/>
    <geom name="ceiling" type="box" pos="2 1.625 2.65" size="2.1 1.725 0.05" group="1" rgba="0.963 0.8292 0.8535 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.5 2.8885 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1395 0.2615 0.21" rgba="0.9765 0.8913 0.9697 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.2615 0.375" size="0.2325 0.1 0.375" rgba="0.7812 0.7131 0.7757 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.2325 0.3615 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="1.55 2.9405 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.449 0.3095 0.4" rgba="0.8058 0.8735 0.9226 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2495 0.46" size="0.449 0.06 0.46" rgba="0.6446 0.6988 0.7381 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.449 0.3095 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.85 0.4525 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.9055 0.4525 0.075" rgba="0.93 0.98 0.98 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.4025 0.275" size="0.9055 0.05 0.275" rgba="0.744 0.784 0.784 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.9055 0.4525 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="3.708 1.45 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.826 0.292 0.44" rgba="0.777 0.698 0.7468 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.826 0.292 0.02" rgba="0.6216 0.5584 0.5975 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.826 0.292 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.1745 2.85 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1745 0.1745 0.26" rgba="0.3142 0.285 0.2434 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.157 0.157 0.015" rgba="0.2514 0.228 0.1947 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1745 0.1745 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.0635 2 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 -0.0435 0.85" size="0.2115 0.02 0.25" rgba="0.6976 0.6381 0.7835 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.2115 0.0635 0.02" rgba="0.5581 0.5105 0.6268 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.2115 0.0635 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3.3 0.278 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.263 0.425" size="0.3335 0.015 0.425" rgba="0.6163 0.4889 0.4062 1"/>
      <geom name="ent10_left" type="box" pos="-0.3185 0 0.425" size="0.015 0.278 0.425" rgba="0.6163 0.4889 0.4062 1"/>
      <geom name="ent10_right" type="box" pos="0.3185 0 0.425" size="0.015 0.278 0.425" rgba="0.6163 0.4889 0.4062 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.3035 0.248 0.015" rgba="0.6163 0.4889 0.4062 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.3035 0.248 0.015" rgba="0.6163 0.4889 0.4062 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.3335 0.278 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3335 0.278 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3335 0.015 0.425" size="0.3335 0.015 0.425" rgba="0.5239 0.4155 0.3453 1"/>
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
    <body name="ent13" pos="0.2865 1.3 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2715 0.35" size="0.315 0.015 0.35" rgba="0.625 0.4886 0.2484 1"/>
      <geom name="ent13_left" type="box" pos="-0.3 0 0.35" size="0.015 0.2865 0.35" rgba="0.625 0.4886 0.2484 1"/>
      <geom name="ent13_right" type="box" pos="0.3 0 0.35" size="0.015 0.2865 0.35" rgba="0.625 0.4886 0.2484 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.285 0.2565 0.015" rgba="0.625 0.4886 0.2484 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.285 0.2565 0.015" rgba="0.625 0.4886 0.2484 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.315 0.2865 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.3015 0.35" size="0.315 0.015 0.35" rgba="0.5313 0.4153 0.2112 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.255 0.2565 0.015" rgba="0.4375 0.3421 0.1739 1"/>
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
    <body name="ent15" mocap="true" pos="1.221 3.13 0.942" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.038 0.095 0.142" rgba="0.8241 0.7071 0.8057 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.038 0.095 0.142" rgba="0.8241 0.7071 0.8057 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.5 3.1 0.436" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.048 0.032 0.016" rgba="0.98 0.7536 0.7827 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.048 0.032 0.016" rgba="0.98 0.7536 0.7827 1"/>
    </body>
    <body name="ent17" mocap="true" pos="3.88 2.156 0.9305" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.1315 0.1315 0.0105" rgba="0.5315 0.3688 0.6438 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.1315 0.1315 0.0105" rgba="0.5315 0.3688 0.6438 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.4105 3.1 0.4735" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.0535 0.0535 0.0535" rgba="0.9006 0.98 0.98 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.0535 0.0535 0.0535" rgba="0.9006 0.98 0.98 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.88 1.45 1.0405" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.0385 0.0385 0.1205" rgba="0.2235 0.5455 0.9205 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.0385 0.0385 0.1205" rgba="0.2235 0.5455 0.9205 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.077 2.1615 1.2855" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.1615 0.027 0.2155" rgba="0.2712 0.5794 0.8151 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.1615 0.027 0.2155" rgba="0.2712 0.5794 0.8151 1"/>
    </body>
    <body name="ent21" mocap="true" pos="1.85 0.785 0.374" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0745 0.0745 0.224" rgba="0.5412 0.2599 0.1212 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0745 0.0745 0.224" rgba="0.5412 0.2599 0.1212 1"/>
    </body>
    <body name="ent22" mocap="true" pos="1.0645 0.785 0.388" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0795 0.0795 0.238" rgba="0.5256 0.1335 0.1201 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0795 0.0795 0.238" rgba="0.5256 0.1335 0.1201 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.88 0.744 0.9335" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.0405 0.027 0.0135" rgba="0.9784 0.7797 0.7982 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.0405 0.027 0.0135" rgba="0.9784 0.7797 0.7982 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.55 3.13 0.8215" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0545 0.038 0.0215" rgba="0.98 0.7969 0.2543 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0545 0.038 0.0215" rgba="0.98 0.7969 0.2543 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.077 2 1.262" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.144 0.024 0.192" rgba="0.2829 0.5412 0.776 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.144 0.024 0.192" rgba="0.2829 0.5412 0.776 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.536 0.744 1.0775" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.063 0.063 0.1575" rgba="0.1398 0.6196 0.2612 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.063 0.063 0.1575" rgba="0.1398 0.6196 0.2612 1"/>
    </body>
    <body name="ent27" mocap="true" pos="3.536 1.45 1.055" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.043 0.043 0.135" rgba="0.1415 0.514 0.9624 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.043 0.043 0.135" rgba="0.1415 0.514 0.9624 1"/>
    </body>
    <body name="ent28" mocap="true" pos="3.536 2.156 0.9755" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0555 0.0555 0.0555" rgba="0.98 0.98 0.98 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0555 0.0555 0.0555" rgba="0.98 0.98 0.98 1"/>
    </body>
    <body name="ent29" mocap="true" pos="1.221 2.751 0.819" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.047 0.033 0.019" rgba="0.98 0.8506 0.2665 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.047 0.033 0.019" rgba="0.98 0.8506 0.2665 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.5 2.677 0.551" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.042 0.042 0.131" rgba="0.1369 0.5593 0.8668 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.042 0.042 0.131" rgba="0.1369 0.5593 0.8668 1"/>
    </body>
    <body name="ent31" mocap="true" pos="3.5895 3.1 0.516" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.037 0.037 0.096" rgba="0.3558 0.695 0.3423 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.096" rgba="0.3558 0.695 0.3423 1"/>
    </body>
    <body name="ent32" mocap="true" pos="1.879 3.13 0.821" euler="0 0 3.1416">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.053 0.037 0.021" rgba="0.9457 0.8973 0.1794 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.053 0.037 0.021" rgba="0.9457 0.8973 0.1794 1"/>
    </body>
    <body name="ent33" mocap="true" pos="3.5895 2.677 0.479" euler="0 0 3.1416">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.059 0.059 0.059" rgba="0.9717 0.98 0.98 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.059 0.059 0.059" rgba="0.9717 0.98 0.98 1"/>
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
    <text name="lacma.seed" data="0"/>
    <text name="lacma.size" data="4 3.25"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=5"/>
    <text name="lacma.ent16" data="SoapBar on=ent00 spot=3"/>
    <text name="lacma.ent17" data="Cloth on=ent03 spot=5"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent00 spot=5"/>
    <text name="lacma.ent19" data="SprayBottle on=ent03 spot=3"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=1"/>
    <text name="lacma.ent21" data="Plunger on=ent02 spot=0"/>
    <text name="lacma.ent22" data="Plunger on=ent02 spot=1"/>
    <text name="lacma.ent23" data="SoapBar on=ent03 spot=4"/>
    <text name="lacma.ent24" data="DishSponge on=ent01 spot=3"/>
    <text name="lacma.ent25" data="HandTowel on=ent05 spot=0"/>
    <text name="lacma.ent26" data="ScrubBrush on=ent03 spot=1"/>
    <text name="lacma.ent27" data="SprayBottle on=ent03 spot=0"/>
    <text name="lacma.ent28" data="ToiletPaper on=ent03 spot=2"/>
    <text name="lacma.ent29" data="DishSponge on=ent01 spot=2"/>
    <text name="lacma.ent30" data="SprayBottle on=ent00 spot=0"/>
    <text name="lacma.ent31" data="SoapBottle on=ent00 spot=4"/>
    <text name="lacma.ent32" data="DishSponge on=ent01 spot=4"/>
    <text name="lacma.ent33" data="ToiletPaper on=ent00 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.25 1.25 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
