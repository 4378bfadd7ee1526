<mujoco model="bedroom_040">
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
    <light name="sun" directional="true" pos="2 2.125 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2 2.125 0" size="0 0 0.05" rgba="0.5515 0.4217 0.316 1"/>
    <geom name="wall_s" type="box" pos="2 -0.05 1.3" size="2.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.9091 0.8803 0.7458 1"/>
    <geom name="wall_n" type="box" pos="2 4.3 1.3" size="2.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.9091 0.8803 0.7458 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.125 1.3" size="0.05 2.125 1.3" contype="0" conaffinity="1" rgba="0.9091 0.8803 0.7458 1"/>
    <geom name="wall_e" type="box" pos="4.05 2.125 1.3" size="0.05 2.125 1.3" contype="0" conaffinity="1" rgba="0.9091 0.8803 0.7458 1"/>
    <geom name="ceiling" type="box" pos="2 2.125 2.65" size="2.1 2.225 0.05" group="1" rgba="0.9546 0.9243 0.7831 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="1.0825 1 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.866 1.0325 0.3" rgba="0.7844 0.7948 0.8884 1"/>
      <geom name="ent00_v1" type="box" pos="0 -1.0325 0.5" size="0.866 0.05 0.5" rgba="0.6275 0.6358 0.7108 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.866 1.0825 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="3.3 0.2765 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.553 0.2765 0.025" rgba="0.4601 0.3269 0.244 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.3318 0.1659 0.35" rgba="0.3681 0.2615 0.1952 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.553 0.2765 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3.776 2.85 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.493 0.224 0.43" rgba="0.4107 0.2931 0.2455 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.493 0.224 0.02" rgba="0.3286 0.2344 0.1964 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.493 0.224 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2.9 3.983 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.267 0.267 0.025" rgba="0.6337 0.3804 0.2872 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1602 0.1602 0.275" rgba="0.5069 0.3043 0.2298 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.267 0.267 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.1665 3 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1665 0.1665 0.26" rgba="0.2441 0.2756 0.2969 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1499 0.1499 0.015" rgba="0.1953 0.2205 0.2375 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1665 0.1665 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0 0 -50" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 0 0.13" size="0.15 0.15 0.13" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.28" size="0.15 0.15 0.02" rgba="0.4 0.4 0.4 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.15" size="0.15 0.15 0.15" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="2.2 4.0105 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.2245 0.275" size="0.2395 0.015 0.275" rgba="0.3648 0.4134 0.3658 1"/>
      <geom name="ent10_left" type="box" pos="-0.2245 0 0.275" size="0.015 0.2395 0.275" rgba="0.3648 0.4134 0.3658 1"/>
      <geom name="ent10_right" type="box" pos="0.2245 0 0.275" size="0.015 0.2395 0.275" rgba="0.3648 0.4134 0.3658 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.535" size="0.2095 0.2095 0.015" rgba="0.3648 0.4134 0.3658 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2095 0.2095 0.015" rgba="0.3648 0.4134 0.3658 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.275" size="0.2395 0.2395 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2395 0.2395 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.5" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2395 0.015 0.275" size="0.2395 0.015 0.275" rgba="0.3101 0.3514 0.311 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="0.223 3.6 0" euler="0 0 -1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.208 0.425" size="0.2675 0.015 0.425" rgba="0.611 0.5648 0.4207 1"/>
      <geom name="ent11_left" type="box" pos="-0.2525 0 0.425" size="0.015 0.223 0.425" rgba="0.611 0.5648 0.4207 1"/>
      <geom name="ent11_right" type="box" pos="0.2525 0 0.425" size="0.015 0.223 0.425" rgba="0.611 0.5648 0.4207 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.835" size="0.2375 0.193 0.015" rgba="0.611 0.5648 0.4207 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2375 0.193 0.015" rgba="0.611 0.5648 0.4207 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.425" size="0.2675 0.223 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2675 0.223 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.86" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2675 0.015 0.425" size="0.2675 0.015 0.425" rgba="0.5193 0.4801 0.3576 1" mass="1"/>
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
    <body name="ent13" pos="3.769 1.75 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.216 0.35" size="0.254 0.015 0.35" rgba="0.5062 0.3827 0.2322 1"/>
      <geom name="ent13_left" type="box" pos="-0.239 0 0.35" size="0.015 0.231 0.35" rgba="0.5062 0.3827 0.2322 1"/>
      <geom name="ent13_right" type="box" pos="0.239 0 0.35" size="0.015 0.231 0.35" rgba="0.5062 0.3827 0.2322 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.224 0.201 0.015" rgba="0.5062 0.3827 0.2322 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.224 0.201 0.015" rgba="0.5062 0.3827 0.2322 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.254 0.231 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.246 0.35" size="0.254 0.015 0.35" rgba="0.4303 0.3253 0.1974 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.194 0.201 0.015" rgba="0.3543 0.2679 0.1626 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="3.6687 0.1383 0.9945" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1195 0.1195 0.2445" rgba="0.9067 0.9021 0.5241 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1195 0.1195 0.2445" rgba="0.9067 0.9021 0.5241 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.8208 0.567 0.6205" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1135 0.0825 0.0205" rgba="0.5423 0.1325 0.2918 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1135 0.0825 0.0205" rgba="0.5423 0.1325 0.2918 1"/>
    </body>
    <body name="ent17" mocap="true" pos="3.078 4.1165 0.608" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.042 0.0785 0.008" rgba="0.164 0.123 0.0795 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.042 0.0785 0.008" rgba="0.164 0.123 0.0795 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.9313 0.1383 0.803" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.048 0.048 0.053" rgba="0.9725 0.8762 0.8687 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.048 0.048 0.053" rgba="0.9725 0.8762 0.8687 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.9313 0.4147 0.7955" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0545 0.0315 0.0455" rgba="0.8715 0.3193 0.1236 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0545 0.0315 0.0455" rgba="0.8715 0.3193 0.1236 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.3 0.4147 0.7545" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.079 0.0045 0.0045" rgba="0.98 0.817 0.0985 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.079 0.0045 0.0045" rgba="0.98 0.817 0.0985 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.769 1.847 0.0945" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.055 0.055 0.0045" rgba="0.9196 0.7912 0.8716 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.055 0.055 0.0045" rgba="0.9196 0.7912 0.8716 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.903 1.653 0.097" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0235 0.0235 0.007" rgba="0.6806 0.6702 0.1801 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0235 0.0235 0.007" rgba="0.6806 0.6702 0.1801 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.888 3.1787 0.9345" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.088 0.088 0.0345" rgba="0.3589 0.5393 0.7946 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.088 0.088 0.0345" rgba="0.3589 0.5393 0.7946 1"/>
    </body>
    <body name="ent24" mocap="true" pos="3.078 3.8495 0.6065" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0795 0.0065 0.0065" rgba="0.1013 0.2429 0.6843 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0795 0.0065 0.0065" rgba="0.1013 0.2429 0.6843 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.9 3.8495 0.747" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0735 0.0735 0.147" rgba="0.3282 0.6083 0.6152 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0735 0.0735 0.147" rgba="0.3282 0.6083 0.6152 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.3 0.1383 0.8055" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.0505 0.0505 0.0555" rgba="0.9451 0.9653 0.8524 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.0505 0.0505 0.0555" rgba="0.9451 0.9653 0.8524 1"/>
    </body>
    <body name="ent27" mocap="true" pos="3.888 2.5213 0.936" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.092 0.092 0.036" rgba="0.3693 0.5492 0.8494 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.092 0.092 0.036" rgba="0.3693 0.5492 0.8494 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.722 3.8495 0.606" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0775 0.006 0.006" rgba="0.0596 0.1379 0.7774 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0775 0.006 0.006" rgba="0.0596 0.1379 0.7774 1"/>
    </body>
    <body name="ent29" mocap="true" pos="1.8208 1.433 0.619" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.1055 0.0765 0.019" rgba="0.6236 0.1868 0.2543 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.1055 0.0765 0.019" rgba="0.6236 0.1868 0.2543 1"/>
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
    <text name="lacma.room_type" data="bedroom"/>
    <text name="lacma.seed" data="40"/>
    <text name="lacma.size" data="4 4.25"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent10" data="Safe"/>
    <text name="lacma.ent11" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent01 spot=5"/>
    <text name="lacma.ent16" data="Book on=ent00 spot=1"/>
    <text name="lacma.ent17" data="CellPhone on=ent03 spot=4"/>
    <text name="lacma.ent18" data="Mug on=ent01 spot=4"/>
    <text name="lacma.ent19" data="AlarmClock on=ent01 spot=1"/>
    <text name="lacma.ent20" data="Pencil on=ent01 spot=0"/>
    <text name="lacma.ent21" data="CD on=ent13 spot=3"/>
    <text name="lacma.ent22" data="Watch on=ent13 spot=4"/>
    <text name="lacma.ent23" data="Bowl on=ent02 spot=5"/>
    <text name="lacma.ent24" data="Pen on=ent03 spot=1"/>
    <text name="lacma.ent25" data="Vase on=ent03 spot=0"/>
    <text name="lacma.ent26" data="Mug on=ent01 spot=3"/>
    <text name="lacma.ent27" data="Bowl on=ent02 spot=4"/>
    <text name="lacma.ent28" data="Pen on=ent03 spot=2"/>
    <text name="lacma.ent29" data="Book on=ent00 spot=0"/>
  </custom>
  <keyframe>
    <key name="start" qpos="3.75 1 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
