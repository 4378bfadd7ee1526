<mujoco model="living_room_007">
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
    <light name="sun" directional="true" pos="2.5 3.125 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.5 3.125 0" size="0 0 0.05" rgba="0.5323 0.3783 0.2554 1"/>
    <geom name="wall_s" type="box" pos="2.5 -0.05 1.3" size="2.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.9087 0.823 0.7726 1"/>
    <geom name="wall_n" type="box" pos="2.5 6.3 1.3" size="2.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.9087 0.823 0.7726 1"/>
    <geom name="wall_w" type="box" pos="-0.05 3.125 1.3" size="0.05 3.125 1.3" contype="0" conaffinity="1" rgba="0.9087 0.823 0.7726 1"/>
    <geom name="wall_e" type="box" pos="5.05 3.125 1.3" size="0.05 3.125 1.3" contype="0" conaffinity="1" rgba="0.9087 0.823 0.7726 1"/>
    <geom name="ceiling" type="box" pos="2.5 3.125 2.65" size="2.6 3.225 0.05" group="1" rgba="0.9541 0.8642 0.8112 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="4.5835 3.65 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="0.9255 0.3165 0.225" rgba="0.3237 0.4064 0.5498 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.3165 0.4" size="0.9255 0.1 0.4" rgba="0.2589 0.3251 0.4398 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="0.9255 0.4165 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="3.55 6.033 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.6755 0.217 0.255" rgba="0.2062 0.2889 0.3265 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.6755 0.217 0.02" rgba="0.165 0.2311 0.2612 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.6755 0.217 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.65 2.5 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.48 0.288 0.025" rgba="0.4134 0.3445 0.1234 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.288 0.1728 0.2" rgba="0.3308 0.2756 0.0987 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.48 0.288 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.23 4.85 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.23 0.23 0.025" rgba="0.6314 0.4352 0.2658 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.138 0.138 0.275" rgba="0.5051 0.3481 0.2127 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.23 0.23 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.4165 2.3 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0.1 0.225" size="0.4165 0.3165 0.225" rgba="0.6406 0.2306 0.3083 1"/>
      <geom name="ent04_v1" type="box" pos="0 -0.3165 0.4" size="0.4165 0.1 0.4" rgba="0.5125 0.1845 0.2466 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.4" size="0.4165 0.4165 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="1.25 0.163 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.163 0.163 0.26" rgba="0.3336 0.3579 0.2886 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1467 0.1467 0.015" rgba="0.2669 0.2863 0.2309 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.163 0.163 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="3.05 3.95 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.19" size="0.2705 0.2705 0.19" rgba="0.4225 0.4099 0.6009 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.4" size="0.2705 0.2705 0.02" rgba="0.338 0.3279 0.4808 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.21" size="0.2705 0.2705 0.21" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="2.7 0.2125 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.1975 0.425" size="0.255 0.015 0.425" rgba="0.6391 0.5258 0.4366 1"/>
      <geom name="ent10_left" type="box" pos="-0.24 0 0.425" size="0.015 0.2125 0.425" rgba="0.6391 0.5258 0.4366 1"/>
      <geom name="ent10_right" type="box" pos="0.24 0 0.425" size="0.015 0.2125 0.425" rgba="0.6391 0.5258 0.4366 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.225 0.1825 0.015" rgba="0.6391 0.5258 0.4366 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.225 0.1825 0.015" rgba="0.6391 0.5258 0.4366 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.255 0.2125 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.255 0.2125 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.7" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.255 0.015 0.425" size="0.255 0.015 0.425" rgba="0.5433 0.447 0.3711 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="4.7415 2.25 0" euler="0 0 1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.2435 0.275" size="0.2585 0.015 0.275" rgba="0.3796 0.3084 0.4509 1"/>
      <geom name="ent11_left" type="box" pos="-0.2435 0 0.275" size="0.015 0.2585 0.275" rgba="0.3796 0.3084 0.4509 1"/>
      <geom name="ent11_right" type="box" pos="0.2435 0 0.275" size="0.015 0.2585 0.275" rgba="0.3796 0.3084 0.4509 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.535" size="0.2285 0.2285 0.015" rgba="0.3796 0.3084 0.4509 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2285 0.2285 0.015" rgba="0.3796 0.3084 0.4509 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.275" size="0.2585 0.2585 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2585 0.2585 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.74" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2585 0.015 0.275" size="0.2585 0.015 0.275" rgba="0.3227 0.2622 0.3832 1" mass="1"/>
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
    <body name="ent13" pos="2.45 6.0025 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.2325 0.35" size="0.272 0.015 0.35" rgba="0.5988 0.3819 0.2867 1"/>
      <geom name="ent13_left" type="box" pos="-0.257 0 0.35" size="0.015 0.2475 0.35" rgba="0.5988 0.3819 0.2867 1"/>
      <geom name="ent13_right" type="box" pos="0.257 0 0.35" size="0.015 0.2475 0.35" rgba="0.5988 0.3819 0.2867 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.242 0.2175 0.015" rgba="0.5988 0.3819 0.2867 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.242 0.2175 0.015" rgba="0.5988 0.3819 0.2867 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.272 0.2475 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2625 0.35" size="0.272 0.015 0.35" rgba="0.509 0.3246 0.2437 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.212 0.2175 0.015" rgba="0.4192 0.2673 0.2007 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.2445 0.2445 0.797" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1745 0.1745 0.797" rgba="0.8975 0.86 0.607 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1745 0.1745 0.797" rgba="0.8975 0.86 0.607 1"/>
    </body>
    <body name="ent16" mocap="true" pos="4.6418 4.267 0.575" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.175 0.15 0.125" rgba="0.7215 0.6128 0.3253 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.175 0.15 0.125" rgba="0.7215 0.6128 0.3253 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.65 2.356 0.4615" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.023 0.0835 0.0115" rgba="0.1678 0.1736 0.17 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.023 0.0835 0.0115" rgba="0.1678 0.1736 0.17 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.33 2.356 0.459" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.032 0.0185 0.009" rgba="0.8803 0.8009 0.3286 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.032 0.0185 0.009" rgba="0.8803 0.8009 0.3286 1"/>
    </body>
    <body name="ent19" mocap="true" pos="1.97 2.644 0.455" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.041 0.0265 0.005" rgba="0.1246 0.5459 0.8011 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.041 0.0265 0.005" rgba="0.1246 0.5459 0.8011 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.345 5.0033 0.7365" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.068 0.068 0.1365" rgba="0.3546 0.5215 0.5693 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.068 0.068 0.1365" rgba="0.3546 0.5215 0.5693 1"/>
    </body>
    <body name="ent21" mocap="true" pos="4.3253 4.267 0.463" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.026 0.094 0.013" rgba="0.1606 0.162 0.0999 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.026 0.094 0.013" rgba="0.1606 0.162 0.0999 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.2123 6.033 0.555" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0405 0.0265 0.005" rgba="0.2124 0.4226 0.8791 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0405 0.0265 0.005" rgba="0.2124 0.4226 0.8791 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.115 4.85 0.6065" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.0795 0.0065 0.0065" rgba="0.1039 0.2356 0.6985 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.0795 0.0065 0.0065" rgba="0.1039 0.2356 0.6985 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.65 2.644 0.521" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0355 0.0355 0.071" rgba="0.98 0.9368 0.7835 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0355 0.0355 0.071" rgba="0.98 0.9368 0.7835 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.345 4.85 0.656" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.051 0.051 0.056" rgba="0.9007 0.9695 0.8021 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.051 0.051 0.056" rgba="0.9007 0.9695 0.8021 1"/>
    </body>
    <body name="ent26" mocap="true" pos="1.97 2.356 0.506" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.051 0.051 0.056" rgba="0.8993 0.9777 0.8691 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.051 0.051 0.056" rgba="0.8993 0.9777 0.8691 1"/>
    </body>
    <body name="ent27" mocap="true" pos="4.6418 3.65 0.4605" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.1565 0.1045 0.0105" rgba="0.8249 0.8094 0.8609 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.1565 0.1045 0.0105" rgba="0.8249 0.8094 0.8609 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.345 4.6967 0.6055" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0685 0.0055 0.0055" rgba="0.0951 0.186 0.6432 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0685 0.0055 0.0055" rgba="0.0951 0.186 0.6432 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.115 5.0033 0.674" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.037 0.037 0.074" rgba="0.98 0.9783 0.7455 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.074" rgba="0.98 0.9783 0.7455 1"/>
    </body>
    <body name="ent30" mocap="true" pos="2.344 6.0025 0.0955" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0465 0.03 0.0055" rgba="0.1488 0.4875 0.7576 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0465 0.03 0.0055" rgba="0.1488 0.4875 0.7576 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.115 4.6967 0.671" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.0355 0.0355 0.071" rgba="0.98 0.8697 0.7819 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.0355 0.0355 0.071" rgba="0.98 0.8697 0.7819 1"/>
    </body>
    <body name="ent32" mocap="true" pos="2.7 0.1212 0.0825" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.048 0.048 0.0525" rgba="0.8555 0.9792 0.841 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.048 0.048 0.0525" rgba="0.8555 0.9792 0.841 1"/>
    </body>
    <body name="ent33" mocap="true" pos="4.3253 3.033 0.571" euler="0 0 1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.169 0.145 0.121" rgba="0.6706 0.6505 0.4607 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.169 0.145 0.121" rgba="0.6706 0.6505 0.4607 1"/>
    </body>
    <body name="ent34" mocap="true" pos="0.6747 2.0223 0.4625" euler="0 0 -1.5708">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.0255 0.0915 0.0125" rgba="0.1375 0.1081 0.2195 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.0255 0.0915 0.0125" rgba="0.1375 0.1081 0.2195 1"/>
    </body>
    <body name="ent35" mocap="true" pos="3.8877 6.033 0.5595" euler="0 0 3.1416">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.033 0.019 0.0095" rgba="0.7898 0.7463 0.2736 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.033 0.019 0.0095" rgba="0.7898 0.7463 0.2736 1"/>
    </body>
    <body name="ent36" mocap="true" pos="3.6626 6.033 0.558" euler="0 0 3.1416">
      <geom name="ent36_box" type="box" pos="0 0 -50" size="0.026 0.026 0.008" rgba="0.7502 0.5468 0.1618 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 0" size="0.026 0.026 0.008" rgba="0.7502 0.5468 0.1618 1"/>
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
    <text name="lacma.seed" data="7"/>
    <text name="lacma.size" data="5 6.25"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="ArmChair"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="Ottoman"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent11" data="Safe"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent00 spot=5"/>
    <text name="lacma.ent17" data="RemoteControl on=ent02 spot=3"/>
    <text name="lacma.ent18" data="KeyChain on=ent02 spot=4"/>
    <text name="lacma.ent19" data="CreditCard on=ent02 spot=2"/>
    <text name="lacma.ent20" data="Vase on=ent03 spot=1"/>
    <text name="lacma.ent21" data="RemoteControl on=ent00 spot=2"/>
    <text name="lacma.ent22" data="CreditCard on=ent01 spot=3"/>
    <text name="lacma.ent23" data="Pen on=ent03 spot=3"/>
    <text name="lacma.ent24" data="Candle on=ent02 spot=0"/>
    <text name="lacma.ent25" data="Mug on=ent03 spot=0"/>
    <text name="lacma.ent26" data="Mug on=ent02 spot=5"/>
    <text name="lacma.ent27" data="Newspaper on=ent00 spot=3"/>
    <text name="lacma.ent28" data="Pen on=ent03 spot=2"/>
    <text name="lacma.ent29" data="Candle on=ent03 spot=4"/>
    <text name="lacma.ent30" data="CreditCard on=ent13 spot=3"/>
    <text name="lacma.ent31" data="Candle on=ent03 spot=5"/>
    <text name="lacma.ent32" data="Mug on=ent10 spot=3"/>
    <text name="lacma.ent33" data="Box on=ent00 spot=1"/>
    <text name="lacma.ent34" data="RemoteControl on=ent04 spot=2"/>
    <text name="lacma.ent35" data="KeyChain on=ent01 spot=2"/>
    <text name="lacma.ent36" data="Watch on=ent01 spot=0"/>
  </custom>
  <keyframe>
    <key name="start" qpos="3.25 1.5 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
