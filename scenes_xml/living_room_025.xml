<mujoco model="living_room_025">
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
    <light name="sun" directional="true" pos="3.5 3.125 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.5 3.125 0" size="0 0 0.05" rgba="0.4999 0.4485 0.3352 1"/>
    <geom name="wall_s" type="box" pos="3.5 -0.05 1.3" size="3.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8398 0.8051 0.7742 1"/>
    <geom name="wall_n" type="box" pos="3.5 6.3 1.3" size="3.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8398 0.8051 0.7742 1"/>
    <geom name="wall_w" type="box" pos="-0.05 3.125 1.3" size="0.05 3.125 1.3" contype="0" conaffinity="1" rgba="0.8398 0.8051 0.7742 1"/>
    <geom name="wall_e" type="box" pos="7.05 3.125 1.3" size="0.05 3.125 1.3" contype="0" conaffinity="1" rgba="0.8398 0.8051 0.7742 1"/>
    <geom name="ceiling" type="box" pos="3.5 3.125 2.65" size="3.6 3.225 0.05" group="1" rgba="0.8818 0.8454 0.8129 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.416 2.2 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="0.9245 0.316 0.225" rgba="0.3749 0.3869 0.6203 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.316 0.4" size="0.9245 0.1 0.4" rgba="0.3 0.3095 0.4962 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="0.9245 0.416 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.252 4.3 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.784 0.252 0.255" rgba="0.1741 0.2812 0.2062 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.784 0.252 0.02" rgba="0.1392 0.2249 0.165 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.784 0.252 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3.3 1.9 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.532 0.319 0.025" rgba="0.5132 0.2975 0.1937 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.3192 0.1914 0.2" rgba="0.4106 0.238 0.1549 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.532 0.319 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="6.727 0.55 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.273 0.273 0.025" rgba="0.5924 0.4286 0.3039 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1638 0.1638 0.275" rgba="0.4739 0.3429 0.2432 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.273 0.273 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="6.4 6.0945 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.399 0.1555 0.58" rgba="0.7297 0.5407 0.42 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.399 0.1555 0.02" rgba="0.5837 0.4326 0.336 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.399 0.1555 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="1.45 0.198 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.198 0.198 0.26" rgba="0.2815 0.33 0.3416 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1782 0.1782 0.015" rgba="0.2252 0.264 0.2732 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.198 0.198 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="5.1 2.6 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.19" size="0.27 0.27 0.19" rgba="0.5086 0.4601 0.5146 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.4" size="0.27 0.27 0.02" rgba="0.4069 0.3681 0.4117 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.21" size="0.27 0.27 0.21" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="6.7465 5.35 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.2385 0.425" size="0.3045 0.015 0.425" rgba="0.6944 0.5222 0.3062 1"/>
      <geom name="ent10_left" type="box" pos="-0.2895 0 0.425" size="0.015 0.2535 0.425" rgba="0.6944 0.5222 0.3062 1"/>
      <geom name="ent10_right" type="box" pos="0.2895 0 0.425" size="0.015 0.2535 0.425" rgba="0.6944 0.5222 0.3062 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2745 0.2235 0.015" rgba="0.6944 0.5222 0.3062 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2745 0.2235 0.015" rgba="0.6944 0.5222 0.3062 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.3045 0.2535 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3045 0.2535 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.4" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3045 0.015 0.425" size="0.3045 0.015 0.425" rgba="0.5902 0.4438 0.2603 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="0.5 0.279 0" euler="0 0 0">
      <geom name="ent11_back" type="box" pos="0 -0.264 0.275" size="0.279 0.015 0.275" rgba="0.2909 0.3718 0.3834 1"/>
      <geom name="ent11_left" type="box" pos="-0.264 0 0.275" size="0.015 0.279 0.275" rgba="0.2909 0.3718 0.3834 1"/>
      <geom name="ent11_right" type="box" pos="0.264 0 0.275" size="0.015 0.279 0.275" rgba="0.2909 0.3718 0.3834 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.535" size="0.249 0.249 0.015" rgba="0.2909 0.3718 0.3834 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.249 0.249 0.015" rgba="0.2909 0.3718 0.3834 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.275" size="0.279 0.279 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.279 0.279 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="42.02" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.279 0.015 0.275" size="0.279 0.015 0.275" rgba="0.2473 0.316 0.3259 1" mass="1"/>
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
    <body name="ent13" pos="1 6.0345 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.2005 0.35" size="0.237 0.015 0.35" rgba="0.63 0.3986 0.3115 1"/>
      <geom name="ent13_left" type="box" pos="-0.222 0 0.35" size="0.015 0.2155 0.35" rgba="0.63 0.3986 0.3115 1"/>
      <geom name="ent13_right" type="box" pos="0.222 0 0.35" size="0.015 0.2155 0.35" rgba="0.63 0.3986 0.3115 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.207 0.1855 0.015" rgba="0.63 0.3986 0.3115 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.207 0.1855 0.015" rgba="0.63 0.3986 0.3115 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.237 0.2155 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2305 0.35" size="0.237 0.015 0.35" rgba="0.5355 0.3389 0.2647 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.177 0.1855 0.015" rgba="0.441 0.2791 0.218 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.2405 6.0095 0.7795" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1705 0.1705 0.7795" rgba="0.8999 0.7695 0.5843 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1705 0.1705 0.7795" rgba="0.8999 0.7695 0.5843 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.674 2.2 0.5725" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1715 0.147 0.1225" rgba="0.722 0.6701 0.418 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1715 0.147 0.1225" rgba="0.722 0.6701 0.418 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.252 4.4307 0.563" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.026 0.093 0.013" rgba="0.0794 0.127 0.1378 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.026 0.093 0.013" rgba="0.0794 0.127 0.1378 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.9115 5.9108 0.1005" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.037 0.0215 0.0105" rgba="0.8241 0.7916 0.277 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.037 0.0215 0.0105" rgba="0.8241 0.7916 0.277 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.252 3.6467 0.555" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0445 0.0285 0.005" rgba="0.1644 0.5018 0.8351 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0445 0.0285 0.005" rgba="0.1644 0.5018 0.8351 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.252 3.908 0.685" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0675 0.0675 0.135" rgba="0.3748 0.6504 0.5248 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0675 0.0675 0.135" rgba="0.3748 0.6504 0.5248 1"/>
    </body>
    <body name="ent21" mocap="true" pos="6.4 6.1722 1.2075" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0245 0.0245 0.0075" rgba="0.6453 0.6087 0.2083 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0245 0.0245 0.0075" rgba="0.6453 0.6087 0.2083 1"/>
    </body>
    <body name="ent22" mocap="true" pos="6.5905 0.732 0.613" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.026 0.094 0.013" rgba="0.1836 0.1743 0.2035 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.026 0.094 0.013" rgba="0.1836 0.1743 0.2035 1"/>
    </body>
    <body name="ent23" mocap="true" pos="6.8635 0.732 0.608" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.026 0.026 0.008" rgba="0.647 0.5351 0.2075 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.026 0.026 0.008" rgba="0.647 0.5351 0.2075 1"/>
    </body>
    <body name="ent24" mocap="true" pos="3.1405 1.5453 0.4865" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0935 0.0935 0.0365" rgba="0.2607 0.4824 0.8079 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0935 0.0935 0.0365" rgba="0.2607 0.4824 0.8079 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.358 1.5837 0.461" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.1645 0.1095 0.011" rgba="0.8125 0.9088 0.7587 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.1645 0.1095 0.011" rgba="0.8125 0.9088 0.7587 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.4595 1.9 0.5705" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.1685 0.1445 0.1205" rgba="0.7983 0.6098 0.3863 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.1685 0.1445 0.1205" rgba="0.7983 0.6098 0.3863 1"/>
    </body>
    <body name="ent27" mocap="true" pos="6.5905 0.55 0.7335" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0665 0.0665 0.1335" rgba="0.2897 0.5438 0.5352 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0665 0.0665 0.1335" rgba="0.2897 0.5438 0.5352 1"/>
    </body>
    <body name="ent28" mocap="true" pos="6.134 6.0168 1.3155" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0555 0.0555 0.1155" rgba="0.744 0.6275 0.5923 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0555 0.0555 0.1155" rgba="0.744 0.6275 0.5923 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0 0 -50" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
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
    <text name="lacma.room_type" data="living_room"/>
    <text name="lacma.seed" data="25"/>
    <text name="lacma.size" data="7 6.25"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="Ottoman"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent11" data="Safe"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent00 spot=0"/>
    <text name="lacma.ent17" data="RemoteControl on=ent01 spot=0"/>
    <text name="lacma.ent18" data="KeyChain on=ent13 spot=1"/>
    <text name="lacma.ent19" data="CreditCard on=ent01 spot=5"/>
    <text name="lacma.ent20" data="Vase on=ent01 spot=3"/>
    <text name="lacma.ent21" data="Watch on=ent04 spot=3"/>
    <text name="lacma.ent22" data="RemoteControl on=ent03 spot=2"/>
    <text name="lacma.ent23" data="Watch on=ent03 spot=5"/>
    <text name="lacma.ent24" data="Bowl on=ent02 spot=1"/>
    <text name="lacma.ent25" data="Newspaper on=ent00 spot=5"/>
    <text name="lacma.ent26" data="Box on=ent02 spot=3"/>
    <text name="lacma.ent27" data="Vase on=ent03 spot=0"/>
    <text name="lacma.ent28" data="Statue on=ent04 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="4.75 3.75 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
