<mujoco model="kitchen_040">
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
    <light name="sun" directional="true" pos="3 2.375 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3 2.375 0" size="0 0 0.05" rgba="0.6917 0.7124 0.6209 1"/>
    <geom name="wall_s" type="box" pos="3 -0.05 1.3" size="3.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8203 0.8143 0.7823 1"/>
    <geom name="wall_n" type="box" pos="3 4.8 1.3" size="3.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8203 0.8143 0.7823 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.375 1.3" size="0.05 2.375 1.3" contype="0" conaffinity="1" rgba="0.8203 0.8143 0.7823 1"/>
    <geom name="wall_e" type="box" pos="6.05 2.375 1.3" size="0.05 2.375 1.3" contype="0" conaffinity="1" rgba="0.8203 0.8143 0.7823 1"/>
    <geom name="ceiling" type="box" pos="3 2.375 2.65" size="3.1 2.475 0.05" group="1" rgba="0.8613 0.855 0.8215 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.5 0.28 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="1.102 0.28 0.44" rgba="0.763 0.6966 0.6602 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="1.102 0.28 0.02" rgba="0.6104 0.5573 0.5282 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="1.102 0.28 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.3305 1.15 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4795 0.3305 0.4" rgba="0.9258 0.8288 0.9742 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2705 0.46" size="0.4795 0.06 0.46" rgba="0.7406 0.663 0.7794 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4795 0.3305 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="5.6755 3.05 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.4185 0.3245 0.45" rgba="0.2529 0.2069 0.2155 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.3885 0.2945 0.01" rgba="0.2023 0.1656 0.1724 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.4185 0.3245 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="4.2 4.425 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.832 0.325 0.44" rgba="0.7128 0.7809 0.6958 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.832 0.325 0.02" rgba="0.5703 0.6247 0.5567 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.832 0.325 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.45 2.2 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.6195 0.3985 0.025" rgba="0.5176 0.3496 0.1475 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.3717 0.2391 0.355" rgba="0.4141 0.2797 0.118 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.6195 0.3985 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.156 2 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.156 0.156 0.26" rgba="0.2284 0.326 0.2574 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1404 0.1404 0.015" rgba="0.1827 0.2608 0.2059 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.156 0.156 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="1.1 4.599 0" euler="0 0 3.1416">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.388 0.151 0.58" rgba="0.7055 0.5221 0.4798 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.388 0.151 0.02" rgba="0.5644 0.4176 0.3838 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.388 0.151 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="5.683 1.2 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.302 0.9" size="0.352 0.015 0.9" rgba="0.953 0.9335 0.98 1"/>
      <geom name="ent10_left" type="box" pos="-0.337 0 0.9" size="0.015 0.317 0.9" rgba="0.953 0.9335 0.98 1"/>
      <geom name="ent10_right" type="box" pos="0.337 0 0.9" size="0.015 0.317 0.9" rgba="0.953 0.9335 0.98 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.322 0.287 0.015" rgba="0.953 0.9335 0.98 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.322 0.287 0.015" rgba="0.953 0.9335 0.98 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.352 0.317 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.352 0.317 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="43.18" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.352 0.015 0.9" size="0.352 0.015 0.9" rgba="0.8101 0.7935 0.833 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="4.2695 0.2275 0.92" euler="0 0 0">
      <geom name="ent11_back" type="box" pos="0 -0.2125 0.16" size="0.3125 0.015 0.16" rgba="0.1052 0.075 0.1663 1"/>
      <geom name="ent11_left" type="box" pos="-0.2975 0 0.16" size="0.015 0.2275 0.16" rgba="0.1052 0.075 0.1663 1"/>
      <geom name="ent11_right" type="box" pos="0.2975 0 0.16" size="0.015 0.2275 0.16" rgba="0.1052 0.075 0.1663 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.2825 0.1975 0.015" rgba="0.1052 0.075 0.1663 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2825 0.1975 0.015" rgba="0.1052 0.075 0.1663 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.3125 0.2275 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.3125 0.2275 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="42.52" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.3125 0.015 0.16" size="0.3125 0.015 0.16" rgba="0.0894 0.0638 0.1413 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="0.2495 4 0" euler="0 0 -1.5708">
      <geom name="ent12_back" type="box" pos="0 -0.2345 0.425" size="0.2995 0.015 0.425" rgba="0.5845 0.4749 0.3505 1"/>
      <geom name="ent12_left" type="box" pos="-0.2845 0 0.425" size="0.015 0.2495 0.425" rgba="0.5845 0.4749 0.3505 1"/>
      <geom name="ent12_right" type="box" pos="0.2845 0 0.425" size="0.015 0.2495 0.425" rgba="0.5845 0.4749 0.3505 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.2695 0.2195 0.015" rgba="0.5845 0.4749 0.3505 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.2695 0.2195 0.015" rgba="0.5845 0.4749 0.3505 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.2995 0.2495 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.2995 0.2495 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="42.32" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.2995 0.015 0.425" size="0.2995 0.015 0.425" rgba="0.4968 0.4037 0.2979 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="0.2705 2.75 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2555 0.35" size="0.2975 0.015 0.35" rgba="0.593 0.4444 0.2471 1"/>
      <geom name="ent13_left" type="box" pos="-0.2825 0 0.35" size="0.015 0.2705 0.35" rgba="0.593 0.4444 0.2471 1"/>
      <geom name="ent13_right" type="box" pos="0.2825 0 0.35" size="0.015 0.2705 0.35" rgba="0.593 0.4444 0.2471 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2675 0.2405 0.015" rgba="0.593 0.4444 0.2471 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2675 0.2405 0.015" rgba="0.593 0.4444 0.2471 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2975 0.2705 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2855 0.35" size="0.2975 0.015 0.35" rgba="0.5041 0.3777 0.21 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2375 0.2405 0.015" rgba="0.4151 0.3111 0.173 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.2553 1.15 0.9615" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.043 0.108 0.1615" rgba="0.6711 0.6934 0.797 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.043 0.108 0.1615" rgba="0.6711 0.6934 0.797 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.5817 0.28 0.959" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.039 0.039 0.039" rgba="0.825 0.1764 0.1465 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.039 0.039 0.039" rgba="0.825 0.1764 0.1465 1"/>
    </body>
    <body name="ent17" mocap="true" pos="4.2 4.2625 0.957" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.095 0.095 0.037" rgba="0.3667 0.5365 0.8256 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.095 0.095 0.037" rgba="0.3667 0.5365 0.8256 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.1397 3.8203 0.088" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.053 0.053 0.058" rgba="0.9215 0.9342 0.8328 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.053 0.053 0.058" rgba="0.9215 0.9342 0.8328 1"/>
    </body>
    <body name="ent19" mocap="true" pos="4.7547 4.2625 0.9295" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.142 0.019 0.0095" rgba="0.6839 0.7152 0.8297 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.142 0.019 0.0095" rgba="0.6839 0.7152 0.8297 1"/>
    </body>
    <body name="ent20" mocap="true" pos="1.3587 4.6745 1.235" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.05 0.035 0.035" rgba="0.5567 0.4208 0.1834 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.05 0.035 0.035" rgba="0.5567 0.4208 0.1834 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.6453 4.5875 0.9365" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.1375 0.1375 0.0165" rgba="0.8903 0.957 0.98 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.1375 0.1375 0.0165" rgba="0.8903 0.957 0.98 1"/>
    </body>
    <body name="ent22" mocap="true" pos="4.2 4.5875 0.9485" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0235 0.0235 0.0285" rgba="0.8987 0.8777 0.8644 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0235 0.0235 0.0285" rgba="0.8987 0.8777 0.8644 1"/>
    </body>
    <body name="ent23" mocap="true" pos="1.1 4.6745 1.21" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.087 0.0205 0.01" rgba="0.6853 0.8141 0.8178 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.087 0.0205 0.01" rgba="0.6853 0.8141 0.8178 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.45 2.3992 0.813" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.048 0.048 0.053" rgba="0.8755 0.8703 0.782 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.048 0.048 0.053" rgba="0.8755 0.8703 0.782 1"/>
    </body>
    <body name="ent25" mocap="true" pos="5.8227 2.791 1.02" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.091 0.0725 0.1" rgba="0.5921 0.6467 0.7201 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.091 0.0725 0.1" rgba="0.5921 0.6467 0.7201 1"/>
    </body>
    <body name="ent26" mocap="true" pos="2.037 2.0008 0.8365" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0875 0.0875 0.0765" rgba="0.374 0.7752 0.2367 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0875 0.0875 0.0765" rgba="0.374 0.7752 0.2367 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.863 2.0008 0.9035" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.038 0.038 0.1435" rgba="0.2247 0.3351 0.1661 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.038 0.038 0.1435" rgba="0.2247 0.3351 0.1661 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.2553 1.4697 0.8205" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0515 0.036 0.0205" rgba="0.9328 0.8041 0.1485 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0515 0.036 0.0205" rgba="0.9328 0.8041 0.1485 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2.037 2.3992 0.82" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.125 0.06 0.06" rgba="0.922 0.7289 0.353 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.125 0.06 0.06" rgba="0.922 0.7289 0.353 1"/>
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
    <text name="lacma.room_type" data="kitchen"/>
    <text name="lacma.seed" data="40"/>
    <text name="lacma.size" data="6 4.75"/>
    <text name="lacma.ent00" data="CounterTop"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="StoveBurner"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="DiningTable"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="Shelf"/>
    <text name="lacma.ent10" data="Fridge"/>
    <text name="lacma.ent11" data="Microwave"/>
    <text name="lacma.ent12" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=3"/>
    <text name="lacma.ent16" data="Apple on=ent00 spot=4"/>
    <text name="lacma.ent17" data="Bowl on=ent03 spot=0"/>
    <text name="lacma.ent18" data="Mug on=ent12 spot=5"/>
    <text name="lacma.ent19" data="Knife on=ent03 spot=1"/>
    <text name="lacma.ent20" data="Potato on=ent06 spot=4"/>
    <text name="lacma.ent21" data="Plate on=ent03 spot=5"/>
    <text name="lacma.ent22" data="Egg on=ent03 spot=3"/>
    <text name="lacma.ent23" data="Spoon on=ent06 spot=3"/>
    <text name="lacma.ent24" data="Mug on=ent04 spot=0"/>
    <text name="lacma.ent25" data="Kettle on=ent02 spot=4"/>
    <text name="lacma.ent26" data="Lettuce on=ent04 spot=4"/>
    <text name="lacma.ent27" data="WineBottle on=ent04 spot=5"/>
    <text name="lacma.ent28" data="DishSponge on=ent01 spot=4"/>
    <text name="lacma.ent29" data="Bread on=ent04 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1 1.75 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
