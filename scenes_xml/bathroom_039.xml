<mujoco model="bathroom_039">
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
    <light name="sun" directional="true" pos="1.875 1.625 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.875 1.625 0" size="0 0 0.05" rgba="0.7977 0.7641 0.8747 1"/>
    <geom name="wall_s" type="box" pos="1.875 -0.05 1.3" size="1.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8384 0.8757 0.7609 1"/>
    <geom name="wall_n" type="box" pos="1.875 3.3 1.3" size="1.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8384 0.8757 0.7609 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.625 1.3" size="0.05 1.625 1.3" contype="0" conaffinity="1" rgba="0.8384 0.8757 0.7609 1"/>
    <geom name="wall_e" type="box" pos="3.8 1.625 1.3" size="0.05 1.625 1.3" contype="0" conaffinity="1" rgba="0.8384 0.8757 0.7609 1"/>
    <geom name="ceiling" type="box" pos="1.875 1.625 2.65" size="1.975 1.725 0.05" group="1" rgba="0.8803 0.9194 0.799 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="1.2 0.3595 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1386 0.2595 0.21" rgba="0.9021 0.8754 0.9299 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.2595 0.375" size="0.231 0.1 0.375" rgba="0.7217 0.7003 0.7439 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.231 0.3595 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="3.05 2.933 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.46 0.317 0.4" rgba="0.9054 0.9245 0.8332 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.257 0.46" size="0.46 0.06 0.46" rgba="0.7243 0.7396 0.6666 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.46 0.317 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.9 2.9045 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.691 0.3455 0.075" rgba="0.98 0.8943 0.98 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.2955 0.275" size="0.691 0.05 0.275" rgba="0.784 0.7154 0.784 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.691 0.3455 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2.75 0.2665 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.917 0.2665 0.44" rgba="0.8537 0.82 0.7387 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.917 0.2665 0.02" rgba="0.6829 0.656 0.5909 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.917 0.2665 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="1.95 3.0725 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1775 0.1775 0.26" rgba="0.2982 0.3304 0.2648 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1598 0.1598 0.015" rgba="0.2386 0.2643 0.2119 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1775 0.1775 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.068 1.9 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 -0.048 0.85" size="0.227 0.02 0.25" rgba="0.7237 0.6663 0.7527 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.227 0.068 0.02" rgba="0.5789 0.5331 0.6021 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.227 0.068 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.276 1.25 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.261 0.425" size="0.331 0.015 0.425" rgba="0.6041 0.4702 0.3083 1"/>
      <geom name="ent10_left" type="box" pos="-0.316 0 0.425" size="0.015 0.276 0.425" rgba="0.6041 0.4702 0.3083 1"/>
      <geom name="ent10_right" type="box" pos="0.316 0 0.425" size="0.015 0.276 0.425" rgba="0.6041 0.4702 0.3083 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.301 0.246 0.015" rgba="0.6041 0.4702 0.3083 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.301 0.246 0.015" rgba="0.6041 0.4702 0.3083 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.331 0.276 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.331 0.276 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.82" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.331 0.015 0.425" size="0.331 0.015 0.425" rgba="0.5135 0.3997 0.2621 1" mass="1"/>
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
    <body name="ent13" pos="3.5335 1.55 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2015 0.35" size="0.238 0.015 0.35" rgba="0.5596 0.4002 0.2567 1"/>
      <geom name="ent13_left" type="box" pos="-0.223 0 0.35" size="0.015 0.2165 0.35" rgba="0.5596 0.4002 0.2567 1"/>
      <geom name="ent13_right" type="box" pos="0.223 0 0.35" size="0.015 0.2165 0.35" rgba="0.5596 0.4002 0.2567 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.208 0.1865 0.015" rgba="0.5596 0.4002 0.2567 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.208 0.1865 0.015" rgba="0.5596 0.4002 0.2567 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.238 0.2165 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2315 0.35" size="0.238 0.015 0.35" rgba="0.4757 0.3402 0.2182 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.178 0.1865 0.015" rgba="0.3917 0.2802 0.1797 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="3.05 3.0015 0.952" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0405 0.1015 0.152" rgba="0.7639 0.7827 0.7291 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0405 0.1015 0.152" rgba="0.7639 0.7827 0.7291 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.5142 0.2665 0.9355" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.047 0.0315 0.0155" rgba="0.98 0.6979 0.807 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.047 0.0315 0.0155" rgba="0.98 0.6979 0.807 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.3607 3.0023 0.16" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.126 0.126 0.01" rgba="0.6105 0.3469 0.5506 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.126 0.126 0.01" rgba="0.6105 0.3469 0.5506 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.9028 0.2665 0.9795" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.0595 0.0595 0.0595" rgba="0.9218 0.98 0.901 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.0595 0.0595 0.0595" rgba="0.9218 0.98 0.901 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.2085 0.2665 1.054" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.043 0.043 0.134" rgba="0.128 0.4959 0.9434 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.043 0.043 0.134" rgba="0.128 0.4959 0.9434 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.068 1.8622 1.2805" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.158 0.0265 0.2105" rgba="0.2524 0.6006 0.8235 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.158 0.0265 0.2105" rgba="0.2524 0.6006 0.8235 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.9 3.0023 0.3845" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.078 0.078 0.2345" rgba="0.5431 0.1607 0.1448 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.078 0.078 0.2345" rgba="0.5431 0.1607 0.1448 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.5972 0.2665 0.9295" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.117 0.117 0.0095" rgba="0.5973 0.3103 0.68 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.117 0.117 0.0095" rgba="0.5973 0.3103 0.68 1"/>
    </body>
    <body name="ent23" mocap="true" pos="1.9858 0.2665 0.97" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.0995 0.0595 0.05" rgba="0.6083 0.7466 0.8397 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.0995 0.0595 0.05" rgba="0.6083 0.7466 0.8397 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.2915 0.2665 0.9675" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.095 0.057 0.0475" rgba="0.6411 0.7574 0.7956 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.095 0.057 0.0475" rgba="0.6411 0.7574 0.7956 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.9 2.7067 0.3665" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.072 0.072 0.2165" rgba="0.4822 0.2144 0.0798 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.072 0.072 0.2165" rgba="0.4822 0.2144 0.0798 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.4393 3.0023 0.16" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.1255 0.1255 0.01" rgba="0.5282 0.3496 0.6483 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.1255 0.1255 0.01" rgba="0.5282 0.3496 0.6483 1"/>
    </body>
    <body name="ent27" mocap="true" pos="1.1307 0.4595 0.5055" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0335 0.0335 0.0855" rgba="0.4297 0.6738 0.3528 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0335 0.0335 0.0855" rgba="0.4297 0.6738 0.3528 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.4393 2.7067 0.215" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0325 0.0325 0.065" rgba="0.9014 0.9396 0.741 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0325 0.0325 0.065" rgba="0.9014 0.9396 0.741 1"/>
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
    <text name="lacma.room_type" data="bathroom"/>
    <text name="lacma.seed" data="39"/>
    <text name="lacma.size" data="3.75 3.25"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=3"/>
    <text name="lacma.ent16" data="SoapBar on=ent03 spot=5"/>
    <text name="lacma.ent17" data="Cloth on=ent02 spot=4"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent03 spot=1"/>
    <text name="lacma.ent19" data="SprayBottle on=ent03 spot=3"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=1"/>
    <text name="lacma.ent21" data="Plunger on=ent02 spot=3"/>
    <text name="lacma.ent22" data="Cloth on=ent03 spot=0"/>
    <text name="lacma.ent23" data="TissueBox on=ent03 spot=4"/>
    <text name="lacma.ent24" data="TissueBox on=ent03 spot=2"/>
    <text name="lacma.ent25" data="Plunger on=ent02 spot=0"/>
    <text name="lacma.ent26" data="Cloth on=ent02 spot=5"/>
    <text name="lacma.ent27" data="SoapBottle on=ent00 spot=2"/>
    <text name="lacma.ent28" data="Candle on=ent02 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.75 1.5 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
