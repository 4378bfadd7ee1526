<mujoco model="bedroom_027">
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
    <light name="sun" directional="true" pos="3 2.25 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3 2.25 0" size="0 0 0.05" rgba="0.5853 0.5137 0.4004 1"/>
    <geom name="wall_s" type="box" pos="3 -0.05 1.3" size="3.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8851 0.8943 0.7567 1"/>
    <geom name="wall_n" type="box" pos="3 4.55 1.3" size="3.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8851 0.8943 0.7567 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.25 1.3" size="0.05 2.25 1.3" contype="0" conaffinity="1" rgba="0.8851 0.8943 0.7567 1"/>
    <geom name="wall_e" type="box" pos="6.05 2.25 1.3" size="0.05 2.25 1.3" contype="0" conaffinity="1" rgba="0.8851 0.8943 0.7567 1"/>
    <geom name="ceiling" type="box" pos="3 2.25 2.65" size="3.1 2.35 0.05" group="1" rgba="0.9293 0.939 0.7946 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.3 1.0465 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.8375 0.9965 0.3" rgba="0.788 0.8695 0.9573 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.9965 0.5" size="0.8375 0.05 0.5" rgba="0.6304 0.6956 0.7658 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.8375 1.0465 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="4.75 4.169 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.6615 0.331 0.025" rgba="0.5101 0.4386 0.3101 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.3969 0.1986 0.35" rgba="0.4081 0.3509 0.2481 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.6615 0.331 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.2805 0.75 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.617 0.2805 0.43" rgba="0.377 0.2552 0.2319 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.617 0.2805 0.02" rgba="0.3016 0.2042 0.1855 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.617 0.2805 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.2425 3.05 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2425 0.2425 0.025" rgba="0.6226 0.41 0.3547 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1455 0.1455 0.275" rgba="0.4981 0.328 0.2837 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2425 0.2425 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="5.821 0.65 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.179 0.179 0.26" rgba="0.3013 0.3634 0.2218 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1611 0.1611 0.015" rgba="0.241 0.2907 0.1774 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.179 0.179 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="2.8 4.108 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0.1 0.225" size="0.392 0.292 0.225" rgba="0.6104 0.2616 0.2299 1"/>
      <geom name="ent05_v1" type="box" pos="0 -0.292 0.4" size="0.392 0.1 0.4" rgba="0.4883 0.2093 0.1839 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.4" size="0.392 0.392 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="5.77 3.1 0" euler="0 0 1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.575" size="0.23 0.23 0.025" rgba="0.5649 0.5197 0.3709 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.275" size="0.138 0.138 0.275" rgba="0.4519 0.4157 0.2967 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.3" size="0.23 0.23 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="5.7495 2.3 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.2355 0.275" size="0.2505 0.015 0.275" rgba="0.2796 0.4158 0.3292 1"/>
      <geom name="ent10_left" type="box" pos="-0.2355 0 0.275" size="0.015 0.2505 0.275" rgba="0.2796 0.4158 0.3292 1"/>
      <geom name="ent10_right" type="box" pos="0.2355 0 0.275" size="0.015 0.2505 0.275" rgba="0.2796 0.4158 0.3292 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.535" size="0.2205 0.2205 0.015" rgba="0.2796 0.4158 0.3292 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2205 0.2205 0.015" rgba="0.2796 0.4158 0.3292 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.275" size="0.2505 0.2505 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2505 0.2505 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.64" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2505 0.015 0.275" size="0.2505 0.015 0.275" rgba="0.2377 0.3534 0.2798 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="0.257 2.4 0" euler="0 0 -1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.242 0.425" size="0.3085 0.015 0.425" rgba="0.669 0.5049 0.3914 1"/>
      <geom name="ent11_left" type="box" pos="-0.2935 0 0.425" size="0.015 0.257 0.425" rgba="0.669 0.5049 0.3914 1"/>
      <geom name="ent11_right" type="box" pos="0.2935 0 0.425" size="0.015 0.257 0.425" rgba="0.669 0.5049 0.3914 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.835" size="0.2785 0.227 0.015" rgba="0.669 0.5049 0.3914 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2785 0.227 0.015" rgba="0.669 0.5049 0.3914 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.425" size="0.3085 0.257 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.3085 0.257 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="42.46" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.3085 0.015 0.425" size="0.3085 0.015 0.425" rgba="0.5687 0.4292 0.3327 1" mass="1"/>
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
    <body name="ent13" pos="4 0.22 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.205 0.35" size="0.242 0.015 0.35" rgba="0.4834 0.3476 0.2573 1"/>
      <geom name="ent13_left" type="box" pos="-0.227 0 0.35" size="0.015 0.22 0.35" rgba="0.4834 0.3476 0.2573 1"/>
      <geom name="ent13_right" type="box" pos="0.227 0 0.35" size="0.015 0.22 0.35" rgba="0.4834 0.3476 0.2573 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.212 0.19 0.015" rgba="0.4834 0.3476 0.2573 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.212 0.19 0.015" rgba="0.4834 0.3476 0.2573 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.242 0.22 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.235 0.35" size="0.242 0.015 0.35" rgba="0.4109 0.2955 0.2187 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.182 0.19 0.015" rgba="0.3384 0.2433 0.1801 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.2425 2.9287 0.825" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.11 0.11 0.225" rgba="0.8325 0.8458 0.6789 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.11 0.11 0.225" rgba="0.8325 0.8458 0.6789 1"/>
    </body>
    <body name="ent16" mocap="true" pos="4.75 4.0035 0.7715" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.119 0.0865 0.0215" rgba="0.6246 0.1465 0.1751 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.119 0.0865 0.0215" rgba="0.6246 0.1465 0.1751 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.1403 0.3387 0.908" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.044 0.0825 0.008" rgba="0.1225 0.0642 0.1386 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.044 0.0825 0.008" rgba="0.1225 0.0642 0.1386 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.3705 2.2143 0.087" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.052 0.052 0.057" rgba="0.9534 0.9217 0.8236 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.052 0.052 0.057" rgba="0.9534 0.9217 0.8236 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.1403 1.1613 0.9505" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.061 0.0355 0.0505" rgba="0.7883 0.2853 0.2549 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.061 0.0355 0.0505" rgba="0.7883 0.2853 0.2549 1"/>
    </body>
    <body name="ent20" mocap="true" pos="5.191 4.3345 0.7555" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.09 0.0055 0.0055" rgba="0.911 0.7301 0.0252 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.09 0.0055 0.0055" rgba="0.911 0.7301 0.0252 1"/>
    </body>
    <body name="ent21" mocap="true" pos="4.091 0.22 0.0955" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0655 0.0655 0.0055" rgba="0.8284 0.8254 0.9341 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0655 0.0655 0.0055" rgba="0.8284 0.8254 0.9341 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.3705 2.4 0.0635" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.087 0.087 0.0335" rgba="0.3171 0.5556 0.7994 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.087 0.087 0.0335" rgba="0.3171 0.5556 0.7994 1"/>
    </body>
    <body name="ent23" mocap="true" pos="4.309 4.0035 0.783" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0845 0.0845 0.033" rgba="0.3666 0.5019 0.8217 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0845 0.0845 0.033" rgba="0.3666 0.5019 0.8217 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.7187 1.7608 0.607" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0225 0.0225 0.007" rgba="0.7453 0.6509 0.2101 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0225 0.0225 0.007" rgba="0.7453 0.6509 0.2101 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.1403 0.75 1.023" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.059 0.059 0.123" rgba="0.8142 0.7115 0.556 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.059 0.059 0.123" rgba="0.8142 0.7115 0.556 1"/>
    </body>
    <body name="ent26" mocap="true" pos="4.75 4.3345 0.7545" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.078 0.0045 0.0045" rgba="0.8976 0.8599 0.1533 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.078 0.0045 0.0045" rgba="0.8976 0.8599 0.1533 1"/>
    </body>
    <body name="ent27" mocap="true" pos="5.191 4.0035 0.7635" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.1535 0.1085 0.0135" rgba="0.3552 0.322 0.4416 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.1535 0.1085 0.0135" rgba="0.3552 0.322 0.4416 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.0808 3.1713 0.6525" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.105 0.063 0.0525" rgba="0.6135 0.7746 0.8428 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.105 0.063 0.0525" rgba="0.6135 0.7746 0.8428 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.4207 0.75 0.938" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.098 0.098 0.038" rgba="0.2348 0.5347 0.8449 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.098 0.098 0.038" rgba="0.2348 0.5347 0.8449 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.2425 3.1713 0.645" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.09 0.054 0.045" rgba="0.5511 0.8028 0.8834 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.09 0.054 0.045" rgba="0.5511 0.8028 0.8834 1"/>
    </body>
    <body name="ent31" mocap="true" pos="1.8813 1.0965 0.621" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.114 0.083 0.021" rgba="0.582 0.2738 0.1983 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.114 0.083 0.021" rgba="0.582 0.2738 0.1983 1"/>
    </body>
    <body name="ent32" mocap="true" pos="1.8813 1.7608 0.6575" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.216 0.168 0.0575" rgba="0.9784 0.8464 0.6565 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.216 0.168 0.0575" rgba="0.9784 0.8464 0.6565 1"/>
    </body>
    <body name="ent33" mocap="true" pos="3.909 0.0933 0.097" euler="0 0 0">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.0225 0.0225 0.007" rgba="0.6417 0.6786 0.1678 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.0225 0.0225 0.007" rgba="0.6417 0.6786 0.1678 1"/>
    </body>
    <body name="ent34" mocap="true" pos="0.4207 1.1613 0.908" euler="0 0 -1.5708">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.0415 0.078 0.008" rgba="0.0485 0.0923 0.0503 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.0415 0.078 0.008" rgba="0.0485 0.0923 0.0503 1"/>
    </body>
    <body name="ent35" mocap="true" pos="0.4042 3.1713 0.6055" euler="0 0 -1.5708">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.0715 0.0055 0.0055" rgba="0.1153 0.2432 0.7714 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.0715 0.0055 0.0055" rgba="0.1153 0.2432 0.7714 1"/>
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
    <text name="lacma.seed" data="27"/>
    <text name="lacma.size" data="6 4.5"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="ArmChair"/>
    <text name="lacma.ent06" data="SideTable"/>
    <text name="lacma.ent10" data="Safe"/>
    <text name="lacma.ent11" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent03 spot=3"/>
    <text name="lacma.ent16" data="Book on=ent01 spot=0"/>
    <text name="lacma.ent17" data="CellPhone on=ent02 spot=5"/>
    <text name="lacma.ent18" data="Mug on=ent11 spot=2"/>
    <text name="lacma.ent19" data="AlarmClock on=ent02 spot=4"/>
    <text name="lacma.ent20" data="Pencil on=ent01 spot=4"/>
    <text name="lacma.ent21" data="CD on=ent13 spot=3"/>
    <text name="lacma.ent22" data="Bowl on=ent11 spot=0"/>
    <text name="lacma.ent23" data="Bowl on=ent01 spot=2"/>
    <text name="lacma.ent24" data="Watch on=ent00 spot=1"/>
    <text name="lacma.ent25" data="Statue on=ent02 spot=3"/>
    <text name="lacma.ent26" data="Pencil on=ent01 spot=3"/>
    <text name="lacma.ent27" data="Laptop on=ent01 spot=1"/>
    <text name="lacma.ent28" data="TissueBox on=ent03 spot=4"/>
    <text name="lacma.ent29" data="Bowl on=ent02 spot=0"/>
    <text name="lacma.ent30" data="TissueBox on=ent03 spot=2"/>
    <text name="lacma.ent31" data="Book on=ent00 spot=2"/>
    <text name="lacma.ent32" data="Pillow on=ent00 spot=0"/>
    <text name="lacma.ent33" data="Watch on=ent13 spot=4"/>
    <text name="lacma.ent34" data="CellPhone on=ent02 spot=1"/>
    <text name="lacma.ent35" data="Pen on=ent03 spot=0"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.75 2.75 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
