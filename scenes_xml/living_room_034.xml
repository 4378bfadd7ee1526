<mujoco model="living_room_034">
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
    <light name="sun" directional="true" pos="4 2.625 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="4 2.625 0" size="0 0 0.05" rgba="0.6085 0.3862 0.2833 1"/>
    <geom name="wall_s" type="box" pos="4 -0.05 1.3" size="4.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8618 0.8078 0.7981 1"/>
    <geom name="wall_n" type="box" pos="4 5.3 1.3" size="4.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8618 0.8078 0.7981 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.625 1.3" size="0.05 2.625 1.3" contype="0" conaffinity="1" rgba="0.8618 0.8078 0.7981 1"/>
    <geom name="wall_e" type="box" pos="8.05 2.625 1.3" size="0.05 2.625 1.3" contype="0" conaffinity="1" rgba="0.8618 0.8078 0.7981 1"/>
    <geom name="ceiling" type="box" pos="4 2.625 2.65" size="4.1 2.725 0.05" group="1" rgba="0.9049 0.8482 0.838 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.4445 3.7 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="0.988 0.3445 0.225" rgba="0.275 0.4282 0.5512 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.3445 0.4" size="0.988 0.1 0.4" rgba="0.22 0.3426 0.441 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="0.988 0.4445 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="5.5 0.2025 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.6305 0.2025 0.255" rgba="0.2574 0.17 0.3424 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.6305 0.2025 0.02" rgba="0.2059 0.136 0.2739 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.6305 0.2025 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="4.85 1.9 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.451 0.2705 0.025" rgba="0.5161 0.3545 0.2208 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.2706 0.1623 0.2" rgba="0.4129 0.2836 0.1766 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.451 0.2705 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="1.35 5.0335 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2165 0.2165 0.025" rgba="0.6691 0.4652 0.2403 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1299 0.1299 0.275" rgba="0.5353 0.3722 0.1923 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2165 0.2165 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.6 4.7765 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0.1 0.225" size="0.4735 0.3735 0.225" rgba="0.6018 0.2519 0.363 1"/>
      <geom name="ent04_v1" type="box" pos="0 -0.3735 0.4" size="0.4735 0.1 0.4" rgba="0.4815 0.2015 0.2904 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.4" size="0.4735 0.4735 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="3.45 0.201 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.201 0.201 0.26" rgba="0.3763 0.414 0.3443 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1809 0.1809 0.015" rgba="0.3011 0.3312 0.2754 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.201 0.201 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.237 2.1 0" euler="0 0 -1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.575" size="0.237 0.237 0.025" rgba="0.528 0.429 0.2234 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.275" size="0.1422 0.1422 0.275" rgba="0.4224 0.3432 0.1787 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.3" size="0.237 0.237 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.65 0.2815 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.2665 0.425" size="0.3375 0.015 0.425" rgba="0.6646 0.5738 0.2914 1"/>
      <geom name="ent10_left" type="box" pos="-0.3225 0 0.425" size="0.015 0.2815 0.425" rgba="0.6646 0.5738 0.2914 1"/>
      <geom name="ent10_right" type="box" pos="0.3225 0 0.425" size="0.015 0.2815 0.425" rgba="0.6646 0.5738 0.2914 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.3075 0.2515 0.015" rgba="0.6646 0.5738 0.2914 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.3075 0.2515 0.015" rgba="0.6646 0.5738 0.2914 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.3375 0.2815 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3375 0.2815 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.93" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3375 0.015 0.425" size="0.3375 0.015 0.425" rgba="0.5649 0.4878 0.2477 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="5.4 4.9855 0" euler="0 0 3.1416">
      <geom name="ent11_back" type="box" pos="0 -0.2495 0.275" size="0.2645 0.015 0.275" rgba="0.3608 0.3773 0.456 1"/>
      <geom name="ent11_left" type="box" pos="-0.2495 0 0.275" size="0.015 0.2645 0.275" rgba="0.3608 0.3773 0.456 1"/>
      <geom name="ent11_right" type="box" pos="0.2495 0 0.275" size="0.015 0.2645 0.275" rgba="0.3608 0.3773 0.456 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.535" size="0.2345 0.2345 0.015" rgba="0.3608 0.3773 0.456 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2345 0.2345 0.015" rgba="0.3608 0.3773 0.456 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.275" size="0.2645 0.2645 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2645 0.2645 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.82" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2645 0.015 0.275" size="0.2645 0.015 0.275" rgba="0.3067 0.3207 0.3876 1" mass="1"/>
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
    <body name="ent13" pos="7.7215 1.65 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2635 0.35" size="0.3065 0.015 0.35" rgba="0.5876 0.4527 0.3338 1"/>
      <geom name="ent13_left" type="box" pos="-0.2915 0 0.35" size="0.015 0.2785 0.35" rgba="0.5876 0.4527 0.3338 1"/>
      <geom name="ent13_right" type="box" pos="0.2915 0 0.35" size="0.015 0.2785 0.35" rgba="0.5876 0.4527 0.3338 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2765 0.2485 0.015" rgba="0.5876 0.4527 0.3338 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2765 0.2485 0.015" rgba="0.5876 0.4527 0.3338 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.3065 0.2785 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2935 0.35" size="0.3065 0.015 0.35" rgba="0.4995 0.3848 0.2837 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2465 0.2485 0.015" rgba="0.4113 0.3169 0.2337 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="7.7505 5.0005 0.8215" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1795 0.1795 0.8215" rgba="0.8194 0.8206 0.63 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1795 0.1795 0.8215" rgba="0.8194 0.8206 0.63 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.7167 3.7 0.57" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.168 0.144 0.12" rgba="0.824 0.632 0.354 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.168 0.144 0.12" rgba="0.824 0.632 0.354 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.1185 1.942 0.6125" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.025 0.0905 0.0125" rgba="0.0704 0.1854 0.0908 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.025 0.0905 0.0125" rgba="0.0704 0.1854 0.0908 1"/>
    </body>
    <body name="ent18" mocap="true" pos="4.9853 1.9 0.4605" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0365 0.0205 0.0105" rgba="0.8738 0.7034 0.2807 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0365 0.0205 0.0105" rgba="0.8738 0.7034 0.2807 1"/>
    </body>
    <body name="ent19" mocap="true" pos="4.9853 1.5993 0.455" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0405 0.026 0.005" rgba="0.2146 0.561 0.8249 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0405 0.026 0.005" rgba="0.2146 0.561 0.8249 1"/>
    </body>
    <body name="ent20" mocap="true" pos="4.7147 2.2007 0.578" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.064 0.064 0.128" rgba="0.3393 0.5641 0.5813 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.064 0.064 0.128" rgba="0.3393 0.5641 0.5813 1"/>
    </body>
    <body name="ent21" mocap="true" pos="1.2057 5.1417 0.6715" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0355 0.0355 0.0715" rgba="0.98 0.8744 0.7848 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0355 0.0355 0.0715" rgba="0.98 0.8744 0.7848 1"/>
    </body>
    <body name="ent22" mocap="true" pos="1.4943 5.1417 0.6055" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.069 0.0055 0.0055" rgba="0.0501 0.1901 0.7763 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.069 0.0055 0.0055" rgba="0.0501 0.1901 0.7763 1"/>
    </body>
    <body name="ent23" mocap="true" pos="1.35 4.9253 0.649" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.098 0.0585 0.049" rgba="0.6274 0.8284 0.8634 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.098 0.0585 0.049" rgba="0.6274 0.8284 0.8634 1"/>
    </body>
    <body name="ent24" mocap="true" pos="4.7147 1.5993 0.4575" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0395 0.074 0.0075" rgba="0.1777 0.1149 0.1284 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0395 0.074 0.0075" rgba="0.1777 0.1149 0.1284 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.855 0.4073 0.064" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.087 0.087 0.034" rgba="0.2647 0.5572 0.8145 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.087 0.087 0.034" rgba="0.2647 0.5572 0.8145 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.1185 2.1 0.608" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.027 0.027 0.008" rgba="0.6221 0.567 0.2294 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.027 0.027 0.008" rgba="0.6221 0.567 0.2294 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.3722 4.3587 0.46" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.1495 0.0995 0.01" rgba="0.8004 0.7937 0.7467 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.1495 0.0995 0.01" rgba="0.8004 0.7937 0.7467 1"/>
    </body>
    <body name="ent28" mocap="true" pos="4.7147 1.9 0.519" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0345 0.0345 0.069" rgba="0.8729 0.8625 0.7923 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0345 0.0345 0.069" rgba="0.8729 0.8625 0.7923 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.3555 2.1 0.6055" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.091 0.0055 0.0055" rgba="0.8834 0.7898 0.0817 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.091 0.0055 0.0055" rgba="0.8834 0.7898 0.0817 1"/>
    </body>
    <body name="ent30" mocap="true" pos="5.1847 0.2025 0.571" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.116 0.084 0.021" rgba="0.5824 0.2108 0.2536 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.116 0.084 0.021" rgba="0.5824 0.2108 0.2536 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.1185 2.258 0.6055" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.046 0.03 0.0055" rgba="0.1583 0.4789 0.7242 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.046 0.03 0.0055" rgba="0.1583 0.4789 0.7242 1"/>
    </body>
    <body name="ent32" mocap="true" pos="1.35 5.1417 0.61" euler="0 0 3.1416">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.035 0.02 0.01" rgba="0.8694 0.7247 0.2449 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.035 0.02 0.01" rgba="0.8694 0.7247 0.2449 1"/>
    </body>
    <body name="ent33" mocap="true" pos="5.6051 0.2025 0.6875" euler="0 0 0">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.066 0.066 0.1375" rgba="0.7536 0.6779 0.6614 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.066 0.066 0.1375" rgba="0.7536 0.6779 0.6614 1"/>
    </body>
    <body name="ent34" mocap="true" pos="4.9853 2.2007 0.471" euler="0 0 1.5708">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.1165 0.085 0.021" rgba="0.6354 0.2131 0.2883 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.1165 0.085 0.021" rgba="0.6354 0.2131 0.2883 1"/>
    </body>
    <body name="ent35" mocap="true" pos="5.3949 0.2025 0.6985" euler="0 0 0">
      <geom name="ent35_box" type="box" pos="0 0 -50" size="0.0745 0.0745 0.1485" rgba="0.2457 0.6768 0.6502 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 0" size="0.0745 0.0745 0.1485" rgba="0.2457 0.6768 0.6502 1"/>
    </body>
    <body name="ent36" mocap="true" pos="5.8153 0.2025 0.57" euler="0 0 0">
      <geom name="ent36_box" type="box" pos="0 0 0" size="0.11 0.08 0.02" rgba="0.5374 0.2479 0.3128 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 -50" size="0.11 0.08 0.02" rgba="0.5374 0.2479 0.3128 1"/>
    </body>
    <body name="ent37" mocap="true" pos="0.855 0.1557 0.0665" euler="0 0 0">
      <geom name="ent37_box" type="box" pos="0 0 -50" size="0.0935 0.0935 0.0365" rgba="0.3268 0.4348 0.8889 1"/>
      <geom name="ent37_ell" type="ellipsoid" pos="0 0 0" size="0.0935 0.0935 0.0365" rgba="0.3268 0.4348 0.8889 1"/>
    </body>
    <body name="ent38" mocap="true" pos="0.3722 3.7 0.5795" euler="0 0 -1.5708">
      <geom name="ent38_box" type="box" pos="0 0 0" size="0.181 0.1555 0.1295" rgba="0.6834 0.6016 0.4264 1"/>
      <geom name="ent38_ell" type="ellipsoid" pos="0 0 -50" size="0.181 0.1555 0.1295" rgba="0.6834 0.6016 0.4264 1"/>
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
    <text name="lacma.seed" data="34"/>
    <text name="lacma.size" data="8 5.25"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="ArmChair"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="SideTable"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent11" data="Safe"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent00 spot=0"/>
    <text name="lacma.ent17" data="RemoteControl on=ent06 spot=5"/>
    <text name="lacma.ent18" data="KeyChain on=ent02 spot=3"/>
    <text name="lacma.ent19" data="CreditCard on=ent02 spot=4"/>
    <text name="lacma.ent20" data="Vase on=ent02 spot=2"/>
    <text name="lacma.ent21" data="Candle on=ent03 spot=5"/>
    <text name="lacma.ent22" data="Pen on=ent03 spot=4"/>
    <text name="lacma.ent23" data="TissueBox on=ent03 spot=0"/>
    <text name="lacma.ent24" data="CellPhone on=ent02 spot=1"/>
    <text name="lacma.ent25" data="Bowl on=ent10 spot=2"/>
    <text name="lacma.ent26" data="Watch on=ent06 spot=3"/>
    <text name="lacma.ent27" data="Newspaper on=ent00 spot=4"/>
    <text name="lacma.ent28" data="Candle on=ent02 spot=0"/>
    <text name="lacma.ent29" data="Pencil on=ent06 spot=0"/>
    <text name="lacma.ent30" data="Book on=ent01 spot=2"/>
    <text name="lacma.ent31" data="CreditCard on=ent06 spot=4"/>
    <text name="lacma.ent32" data="KeyChain on=ent03 spot=3"/>
    <text name="lacma.ent33" data="Statue on=ent01 spot=1"/>
    <text name="lacma.ent34" data="Book on=ent02 spot=5"/>
    <text name="lacma.ent35" data="Vase on=ent01 spot=0"/>
    <text name="lacma.ent36" data="Book on=ent01 spot=3"/>
    <text name="lacma.ent37" data="Bowl on=ent10 spot=5"/>
    <text name="lacma.ent38" data="Box on=ent00 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="6 0.75 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
