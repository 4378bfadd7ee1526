<mujoco model="bedroom_002">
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
    <light name="sun" directional="true" pos="1.875 2.75 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.875 2.75 0" size="0 0 0.05" rgba="0.5455 0.475 0.3382 1"/>
    <geom name="wall_s" type="box" pos="1.875 -0.05 1.3" size="1.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8976 0.7951 0.74 1"/>
    <geom name="wall_n" type="box" pos="1.875 5.55 1.3" size="1.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8976 0.7951 0.74 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.75 1.3" size="0.05 2.75 1.3" contype="0" conaffinity="1" rgba="0.8976 0.7951 0.74 1"/>
    <geom name="wall_e" type="box" pos="3.8 2.75 1.3" size="0.05 2.75 1.3" contype="0" conaffinity="1" rgba="0.8976 0.7951 0.74 1"/>
    <geom name="ceiling" type="box" pos="1.875 2.75 2.65" size="1.975 2.85 0.05" group="1" rgba="0.9425 0.8349 0.777 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="1.002 3.55 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.8015 0.952 0.3" rgba="0.8753 0.8132 0.8792 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.952 0.5" size="0.8015 0.05 0.5" rgba="0.7002 0.6506 0.7034 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.8015 1.002 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="3.4345 4.05 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.631 0.3155 0.025" rgba="0.4227 0.3533 0.2003 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.3786 0.1893 0.35" rgba="0.3382 0.2827 0.1602 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.631 0.3155 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.2685 1.2 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.591 0.2685 0.43" rgba="0.3673 0.2252 0.1533 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.591 0.2685 0.02" rgba="0.2939 0.1801 0.1226 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.591 0.2685 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2.25 5.266 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.234 0.234 0.025" rgba="0.544 0.4174 0.3106 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1404 0.1404 0.275" rgba="0.4352 0.3339 0.2485 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.234 0.234 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.5735 1.55 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1765 0.1765 0.26" rgba="0.371 0.2898 0.3285 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1588 0.1588 0.015" rgba="0.2968 0.2318 0.2628 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1765 0.1765 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="3.481 2.1 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.575" size="0.269 0.269 0.025" rgba="0.5895 0.4921 0.2587 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.275" size="0.1614 0.1614 0.275" rgba="0.4716 0.3937 0.207 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.3" size="0.269 0.269 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3.4 0.226 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.211 0.275" size="0.226 0.015 0.275" rgba="0.3163 0.3712 0.4427 1"/>
      <geom name="ent10_left" type="box" pos="-0.211 0 0.275" size="0.015 0.226 0.275" rgba="0.3163 0.3712 0.4427 1"/>
      <geom name="ent10_right" type="box" pos="0.211 0 0.275" size="0.015 0.226 0.275" rgba="0.3163 0.3712 0.4427 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.535" size="0.196 0.196 0.015" rgba="0.3163 0.3712 0.4427 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.196 0.196 0.015" rgba="0.3163 0.3712 0.4427 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.275" size="0.226 0.226 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.226 0.226 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.34" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.226 0.015 0.275" size="0.226 0.015 0.275" rgba="0.2688 0.3155 0.3763 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="1.5 0.232 0" euler="0 0 0">
      <geom name="ent11_back" type="box" pos="0 -0.217 0.425" size="0.278 0.015 0.425" rgba="0.6683 0.4215 0.3234 1"/>
      <geom name="ent11_left" type="box" pos="-0.263 0 0.425" size="0.015 0.232 0.425" rgba="0.6683 0.4215 0.3234 1"/>
      <geom name="ent11_right" type="box" pos="0.263 0 0.425" size="0.015 0.232 0.425" rgba="0.6683 0.4215 0.3234 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.835" size="0.248 0.202 0.015" rgba="0.6683 0.4215 0.3234 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.248 0.202 0.015" rgba="0.6683 0.4215 0.3234 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.425" size="0.278 0.232 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.278 0.232 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="42.01" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.278 0.015 0.425" size="0.278 0.015 0.425" rgba="0.5681 0.3583 0.2749 1" mass="1"/>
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
    <body name="ent13" pos="1.3 5.238 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.247 0.35" size="0.2885 0.015 0.35" rgba="0.5992 0.4397 0.362 1"/>
      <geom name="ent13_left" type="box" pos="-0.2735 0 0.35" size="0.015 0.262 0.35" rgba="0.5992 0.4397 0.362 1"/>
      <geom name="ent13_right" type="box" pos="0.2735 0 0.35" size="0.015 0.262 0.35" rgba="0.5992 0.4397 0.362 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2585 0.232 0.015" rgba="0.5992 0.4397 0.362 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2585 0.232 0.015" rgba="0.5992 0.4397 0.362 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2885 0.262 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.277 0.35" size="0.2885 0.015 0.35" rgba="0.5093 0.3738 0.3077 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2285 0.232 0.015" rgba="0.4194 0.3078 0.2534 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="3.2768 4.05 0.9895" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.117 0.117 0.2395" rgba="0.8847 0.775 0.5906 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.117 0.117 0.2395" rgba="0.8847 0.775 0.5906 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.367 5.422 0.619" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.104 0.0755 0.019" rgba="0.6082 0.2423 0.21 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.104 0.0755 0.019" rgba="0.6082 0.2423 0.21 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.4028 1.2 0.908" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0425 0.0795 0.008" rgba="0.1421 0.0585 0.1634 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0425 0.0795 0.008" rgba="0.1421 0.0585 0.1634 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.481 2.2345 0.6535" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0485 0.0485 0.0535" rgba="0.9392 0.906 0.9229 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0485 0.0485 0.0535" rgba="0.9392 0.906 0.9229 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.1342 0.806 0.9545" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.065 0.038 0.0545" rgba="0.8678 0.2657 0.2167 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.065 0.038 0.0545" rgba="0.8678 0.2657 0.2167 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.2768 3.6293 0.755" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.0835 0.005 0.005" rgba="0.8745 0.7281 0.0858 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.0835 0.005 0.005" rgba="0.8745 0.7281 0.0858 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.5922 4.4707 0.755" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0595 0.0595 0.005" rgba="0.827 0.9021 0.8339 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0595 0.0595 0.005" rgba="0.827 0.9021 0.8339 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.6603 1.9655 0.737" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0685 0.0685 0.137" rgba="0.3699 0.6267 0.5597 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0685 0.0685 0.137" rgba="0.3699 0.6267 0.5597 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.133 5.422 0.7185" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.057 0.057 0.1185" rgba="0.7812 0.6723 0.6045 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.057 0.057 0.1185" rgba="0.7812 0.6723 0.6045 1"/>
    </body>
    <body name="ent24" mocap="true" pos="3.3017 2.2345 0.6105" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0375 0.0215 0.0105" rgba="0.886 0.8248 0.3389 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0375 0.0215 0.0105" rgba="0.886 0.8248 0.3389 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.4173 3.9508 0.723" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.059 0.059 0.123" rgba="0.7036 0.749 0.5335 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.059 0.059 0.123" rgba="0.7036 0.749 0.5335 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.3017 1.9655 0.6065" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.08 0.0065 0.0065" rgba="0.0545 0.1404 0.7367 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.08 0.0065 0.0065" rgba="0.0545 0.1404 0.7367 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.133 5.11 0.608" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.027 0.027 0.008" rgba="0.7632 0.5462 0.2738 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.027 0.027 0.008" rgba="0.7632 0.5462 0.2738 1"/>
    </body>
    <body name="ent28" mocap="true" pos="3.5922 4.05 0.7555" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0685 0.0055 0.0055" rgba="0.1442 0.2051 0.7395 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0685 0.0055 0.0055" rgba="0.1442 0.2051 0.7395 1"/>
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
    <text name="lacma.room_type" data="bedroom"/>
    <text name="lacma.seed" data="2"/>
    <text name="lacma.size" data="3.75 5.5"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="SideTable"/>
    <text name="lacma.ent10" data="Safe"/>
    <text name="lacma.ent11" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent01 spot=0"/>
    <text name="lacma.ent16" data="Book on=ent03 spot=4"/>
    <text name="lacma.ent17" data="CellPhone on=ent02 spot=0"/>
    <text name="lacma.ent18" data="Mug on=ent05 spot=3"/>
    <text name="lacma.ent19" data="AlarmClock on=ent02 spot=5"/>
    <text name="lacma.ent20" data="Pencil on=ent01 spot=1"/>
    <text name="lacma.ent21" data="CD on=ent01 spot=5"/>
    <text name="lacma.ent22" data="Vase on=ent05 spot=4"/>
    <text name="lacma.ent23" data="Statue on=ent03 spot=5"/>
    <text name="lacma.ent24" data="KeyChain on=ent05 spot=1"/>
    <text name="lacma.ent25" data="Statue on=ent00 spot=4"/>
    <text name="lacma.ent26" data="Pen on=ent05 spot=0"/>
    <text name="lacma.ent27" data="Watch on=ent03 spot=1"/>
    <text name="lacma.ent28" data="Pen on=ent01 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.25 3.75 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
