<mujoco model="bathroom_002">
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
    <light name="sun" directional="true" pos="1.75 1.375 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.75 1.375 0" size="0 0 0.05" rgba="0.8358 0.7504 0.8177 1"/>
    <geom name="wall_s" type="box" pos="1.75 -0.05 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.9148 0.8308 0.8219 1"/>
    <geom name="wall_n" type="box" pos="1.75 2.8 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.9148 0.8308 0.8219 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.375 1.3" size="0.05 1.375 1.3" contype="0" conaffinity="1" rgba="0.9148 0.8308 0.8219 1"/>
    <geom name="wall_e" type="box" pos="3.55 1.375 1.3" size="0.05 1.375 1.3" contype="0" conaffinity="1" rgba="0.9148 0.8308 0.8219 1"/>
    <geom name="ceiling" type="box" pos="1.75 1.375 2.65" size="1.85 1.475 0.05" group="1" rgba="0.9606 0.8723 0.863 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.3945 1.8 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1521 0.2945 0.21" rgba="0.9063 0.8731 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.2945 0.375" size="0.2535 0.1 0.375" rgba="0.7251 0.6985 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.2535 0.3945 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="3.195 0.65 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.443 0.305 0.4" rgba="0.8587 0.8664 0.888 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.245 0.46" size="0.443 0.06 0.46" rgba="0.6869 0.6931 0.7104 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.443 0.305 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.45 0.4385 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.877 0.4385 0.075" rgba="0.98 0.8774 0.98 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.3885 0.275" size="0.877 0.05 0.275" rgba="0.784 0.7019 0.784 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.877 0.4385 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2.05 2.4425 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.005 0.3075 0.44" rgba="0.8013 0.7225 0.7051 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.005 0.3075 0.02" rgba="0.641 0.578 0.5641 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.005 0.3075 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.3 0.1855 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1855 0.1855 0.26" rgba="0.223 0.3358 0.3112 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.167 0.167 0.015" rgba="0.1784 0.2687 0.249 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1855 0.1855 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="3.433 2.45 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 -0.047 0.85" size="0.2225 0.02 0.25" rgba="0.6304 0.7465 0.7101 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.2225 0.067 0.02" rgba="0.5044 0.5972 0.5681 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.2225 0.067 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.1675 1.05 0" euler="0 0 -1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.431 0.1675 0.58" rgba="0.6549 0.5019 0.4118 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.431 0.1675 0.02" rgba="0.5239 0.4015 0.3294 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.431 0.1675 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3.265 1.75 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.22 0.425" size="0.282 0.015 0.425" rgba="0.6627 0.4306 0.303 1"/>
      <geom name="ent10_left" type="box" pos="-0.267 0 0.425" size="0.015 0.235 0.425" rgba="0.6627 0.4306 0.303 1"/>
      <geom name="ent10_right" type="box" pos="0.267 0 0.425" size="0.015 0.235 0.425" rgba="0.6627 0.4306 0.303 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.252 0.205 0.015" rgba="0.6627 0.4306 0.303 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.252 0.205 0.015" rgba="0.6627 0.4306 0.303 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.282 0.235 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.282 0.235 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.282 0.015 0.425" size="0.282 0.015 0.425" rgba="0.5633 0.366 0.2576 1"/>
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
    <body name="ent13" pos="0.65 2.5025 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.2325 0.35" size="0.2725 0.015 0.35" rgba="0.5026 0.4498 0.2845 1"/>
      <geom name="ent13_left" type="box" pos="-0.2575 0 0.35" size="0.015 0.2475 0.35" rgba="0.5026 0.4498 0.2845 1"/>
      <geom name="ent13_right" type="box" pos="0.2575 0 0.35" size="0.015 0.2475 0.35" rgba="0.5026 0.4498 0.2845 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2425 0.2175 0.015" rgba="0.5026 0.4498 0.2845 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2425 0.2175 0.015" rgba="0.5026 0.4498 0.2845 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2725 0.2475 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2625 0.35" size="0.2725 0.015 0.35" rgba="0.4272 0.3823 0.2418 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2125 0.2175 0.015" rgba="0.3518 0.3149 0.1991 1"/>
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
    <body name="ent15" mocap="true" pos="3.01 0.973 0.9545" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.041 0.103 0.1545" rgba="0.8105 0.6721 0.8349 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.041 0.103 0.1545" rgba="0.8105 0.6721 0.8349 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.165 2.255 0.9345" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.0435 0.029 0.0145" rgba="0.8747 0.6222 0.7239 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.0435 0.029 0.0145" rgba="0.8747 0.6222 0.7239 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.693 0.757 0.1595" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.121 0.121 0.0095" rgba="0.5628 0.2573 0.551 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.121 0.121 0.0095" rgba="0.5628 0.2573 0.551 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.22 1.7679 0.477" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.057 0.057 0.057" rgba="0.9741 0.9151 0.9211 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.057 0.057 0.057" rgba="0.9741 0.9151 0.9211 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.05 2.63 1.052" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.042 0.042 0.132" rgba="0.2692 0.5473 0.8419 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.042 0.042 0.132" rgba="0.2692 0.5473 0.8419 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.416 2.45 1.267" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.1475 0.0245 0.197" rgba="0.2971 0.6394 0.7941 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.1475 0.0245 0.197" rgba="0.2971 0.6394 0.7941 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.569 1.7679 0.434" euler="0 0 -1.5708">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.0415 0.0275 0.014" rgba="0.98 0.7147 0.7672 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.0415 0.0275 0.014" rgba="0.98 0.7147 0.7672 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.935 2.255 0.986" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.033 0.033 0.066" rgba="0.9365 0.8909 0.7673 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.033 0.033 0.066" rgba="0.9365 0.8909 0.7673 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.215 0.739 1.255" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.11 0.066 0.055" rgba="0.6092 0.7263 0.8685 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.11 0.066 0.055" rgba="0.6092 0.7263 0.8685 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.165 2.63 0.9835" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0315 0.0315 0.0635" rgba="0.9744 0.8715 0.7861 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0315 0.0315 0.0635" rgba="0.9744 0.8715 0.7861 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.207 0.12 0.16" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.1275 0.1275 0.01" rgba="0.5142 0.2977 0.5921 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.1275 0.1275 0.01" rgba="0.5142 0.2977 0.5921 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.22 1.8321 0.515" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.037 0.037 0.095" rgba="0.4704 0.7522 0.4127 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.095" rgba="0.4704 0.7522 0.4127 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.935 2.63 1.0035" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0325 0.0325 0.0835" rgba="0.3626 0.7178 0.4551 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0325 0.0325 0.0835" rgba="0.3626 0.7178 0.4551 1"/>
    </body>
    <body name="ent28" mocap="true" pos="3.38 0.65 0.8185" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0465 0.0325 0.0185" rgba="0.98 0.8798 0.2332 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0465 0.0325 0.0185" rgba="0.98 0.8798 0.2332 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.569 1.8321 0.5755" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.062 0.062 0.1555" rgba="0.2472 0.5887 0.3624 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.062 0.062 0.1555" rgba="0.2472 0.5887 0.3624 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.12 0.739 1.259" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.059 0.059 0.059" rgba="0.9299 0.98 0.98 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.059 0.059 0.059" rgba="0.9299 0.98 0.98 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.215 1.05 1.2105" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.1295 0.1295 0.0105" rgba="0.4876 0.3157 0.548 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.1295 0.1295 0.0105" rgba="0.4876 0.3157 0.548 1"/>
    </body>
    <body name="ent32" mocap="true" pos="3.38 0.327 0.816" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.0485 0.032 0.016" rgba="0.98 0.6554 0.7478 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.0485 0.032 0.016" rgba="0.98 0.6554 0.7478 1"/>
    </body>
    <body name="ent33" mocap="true" pos="0.569 1.8 0.582" euler="0 0 -1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.065 0.065 0.162" rgba="0.2027 0.6458 0.3643 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.065 0.065 0.162" rgba="0.2027 0.6458 0.3643 1"/>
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
    <text name="lacma.seed" data="2"/>
    <text name="lacma.size" data="3.5 2.75"/>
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
    <text name="lacma.ent16" data="SoapBar on=ent03 spot=2"/>
    <text name="lacma.ent17" data="Cloth on=ent02 spot=1"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent00 spot=5"/>
    <text name="lacma.ent19" data="SprayBottle on=ent03 spot=3"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=0"/>
    <text name="lacma.ent21" data="SoapBar on=ent00 spot=2"/>
    <text name="lacma.ent22" data="Candle on=ent03 spot=1"/>
    <text name="lacma.ent23" data="TissueBox on=ent06 spot=2"/>
    <text name="lacma.ent24" data="Candle on=ent03 spot=5"/>
    <text name="lacma.ent25" data="Cloth on=ent02 spot=5"/>
    <text name="lacma.ent26" data="SoapBottle on=ent00 spot=4"/>
    <text name="lacma.ent27" data="SoapBottle on=ent03 spot=4"/>
    <text name="lacma.ent28" data="DishSponge on=ent01 spot=3"/>
    <text name="lacma.ent29" data="ScrubBrush on=ent00 spot=1"/>
    <text name="lacma.ent30" data="ToiletPaper on=ent06 spot=5"/>
    <text name="lacma.ent31" data="Cloth on=ent06 spot=0"/>
    <text name="lacma.ent32" data="SoapBar on=ent01 spot=4"/>
    <text name="lacma.ent33" data="ScrubBrush on=ent00 spot=0"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.25 1.75 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
