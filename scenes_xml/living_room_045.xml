<mujoco model="living_room_045">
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
    <light name="sun" directional="true" pos="3.375 2.25 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.375 2.25 0" size="0 0 0.05" rgba="0.5876 0.4697 0.2498 1"/>
    <geom name="wall_s" type="box" pos="3.375 -0.05 1.3" size="3.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.8253 0.8922 0.8161 1"/>
    <geom name="wall_n" type="box" pos="3.375 4.55 1.3" size="3.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.8253 0.8922 0.8161 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.25 1.3" size="0.05 2.25 1.3" contype="0" conaffinity="1" rgba="0.8253 0.8922 0.8161 1"/>
    <geom name="wall_e" type="box" pos="6.8 2.25 1.3" size="0.05 2.25 1.3" contype="0" conaffinity="1" rgba="0.8253 0.8922 0.8161 1"/>
    <geom name="ceiling" type="box" pos="3.375 2.25 2.65" size="3.475 2.35 0.05" group="1" rgba="0.8666 0.9368 0.857 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.3 0.4315 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="0.959 0.3315 0.225" rgba="0.2712 0.4074 0.6202 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.3315 0.4" size="0.959 0.1 0.4" rgba="0.217 0.3259 0.4962 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="0.959 0.4315 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="5.25 0.2255 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.7015 0.2255 0.255" rgba="0.2618 0.2757 0.2043 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.7015 0.2255 0.02" rgba="0.2095 0.2206 0.1634 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.7015 0.2255 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.35 3.15 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.4845 0.291 0.025" rgba="0.3974 0.3724 0.1156 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.2907 0.1746 0.2" rgba="0.3179 0.2979 0.0925 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.4845 0.291 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.231 3.75 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.231 0.231 0.025" rgba="0.6257 0.4992 0.2763 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1386 0.1386 0.275" rgba="0.5006 0.3994 0.221 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.231 0.231 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="4.65 4.0685 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0.1 0.225" size="0.4315 0.3315 0.225" rgba="0.5974 0.3049 0.3128 1"/>
      <geom name="ent04_v1" type="box" pos="0 -0.3315 0.4" size="0.4315 0.1 0.4" rgba="0.4779 0.244 0.2503 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.4" size="0.4315 0.4315 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="6.5575 3.15 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.58" size="0.495 0.1925 0.58" rgba="0.6008 0.5738 0.4619 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.18" size="0.495 0.1925 0.02" rgba="0.4807 0.459 0.3695 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.6" size="0.495 0.1925 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.2795 2.85 0" euler="0 0 -1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.43" size="0.615 0.2795 0.43" rgba="0.4667 0.2768 0.1173 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.88" size="0.615 0.2795 0.02" rgba="0.3734 0.2215 0.0939 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.45" size="0.615 0.2795 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="6.55 1.4 0" euler="0 0 1.5708">
      <geom name="ent07_v0" type="box" pos="0 0 0.26" size="0.2 0.2 0.26" rgba="0.2299 0.3525 0.3066 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.535" size="0.18 0.18 0.015" rgba="0.1839 0.282 0.2452 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.275" size="0.2 0.2 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent08" pos="4.95 2.05 0" euler="0 0 0">
      <geom name="ent08_v0" type="box" pos="0 0 0.19" size="0.3155 0.3155 0.19" rgba="0.4797 0.4647 0.5746 1"/>
      <geom name="ent08_v1" type="box" pos="0 0 0.4" size="0.3155 0.3155 0.02" rgba="0.3838 0.3718 0.4597 1"/>
      <geom name="ent08_col" type="box" pos="0 0 0.21" size="0.3155 0.3155 0.21" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent09" pos="0 0 -50" euler="0 0 0">
      <geom name="ent09_v0" type="box" pos="0 0 0.13" size="0.15 0.15 0.13" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent09_v1" type="box" pos="0 0 0.28" size="0.15 0.15 0.02" rgba="0.4 0.4 0.4 1"/>
      <geom name="ent09_col" type="box" pos="0 0 0.15" size="0.15 0.15 0.15" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent10" pos="0.2625 1.4 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.2475 0.425" size="0.315 0.015 0.425" rgba="0.6483 0.5767 0.3691 1"/>
      <geom name="ent10_left" type="box" pos="-0.3 0 0.425" size="0.015 0.2625 0.425" rgba="0.6483 0.5767 0.3691 1"/>
      <geom name="ent10_right" type="box" pos="0.3 0 0.425" size="0.015 0.2625 0.425" rgba="0.6483 0.5767 0.3691 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.285 0.2325 0.015" rgba="0.6483 0.5767 0.3691 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.285 0.2325 0.015" rgba="0.6483 0.5767 0.3691 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.315 0.2625 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.315 0.2625 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.56" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.315 0.015 0.425" size="0.315 0.015 0.425" rgba="0.551 0.4902 0.3137 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="0.6 0.268 0" euler="0 0 0">
      <geom name="ent11_back" type="box" pos="0 -0.253 0.275" size="0.268 0.015 0.275" rgba="0.3502 0.4238 0.3731 1"/>
      <geom name="ent11_left" type="box" pos="-0.253 0 0.275" size="0.015 0.268 0.275" rgba="0.3502 0.4238 0.3731 1"/>
      <geom name="ent11_right" type="box" pos="0.253 0 0.275" size="0.015 0.268 0.275" rgba="0.3502 0.4238 0.3731 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.535" size="0.238 0.238 0.015" rgba="0.3502 0.4238 0.3731 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.238 0.238 0.015" rgba="0.3502 0.4238 0.3731 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.275" size="0.268 0.268 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.268 0.268 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.87" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.268 0.015 0.275" size="0.268 0.015 0.275" rgba="0.2977 0.3603 0.3172 1" mass="1"/>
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
    <body name="ent13" pos="6.48 4.05 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.255 0.35" size="0.2975 0.015 0.35" rgba="0.5256 0.4361 0.2823 1"/>
      <geom name="ent13_left" type="box" pos="-0.2825 0 0.35" size="0.015 0.27 0.35" rgba="0.5256 0.4361 0.2823 1"/>
      <geom name="ent13_right" type="box" pos="0.2825 0 0.35" size="0.015 0.27 0.35" rgba="0.5256 0.4361 0.2823 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2675 0.24 0.015" rgba="0.5256 0.4361 0.2823 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2675 0.24 0.015" rgba="0.5256 0.4361 0.2823 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2975 0.27 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.285 0.35" size="0.2975 0.015 0.35" rgba="0.4468 0.3706 0.24 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2375 0.24 0.015" rgba="0.3679 0.3052 0.1976 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="6.5185 0.2315 0.7375" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1615 0.1615 0.7375" rgba="0.8469 0.8175 0.6399 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1615 0.1615 0.7375" rgba="0.8469 0.8175 0.6399 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.9393 0.6972 0.5865" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.191 0.164 0.1365" rgba="0.8233 0.6168 0.473 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.191 0.164 0.1365" rgba="0.8233 0.6168 0.473 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.9393 0.3658 0.4615" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0235 0.084 0.0115" rgba="0.1887 0.1183 0.1822 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0235 0.084 0.0115" rgba="0.1887 0.1183 0.1822 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.385 3.6345 0.6105" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.037 0.021 0.0105" rgba="0.9056 0.6831 0.2603 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.037 0.021 0.0105" rgba="0.9056 0.6831 0.2603 1"/>
    </body>
    <body name="ent19" mocap="true" pos="6.4613 3.15 1.205" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0435 0.028 0.005" rgba="0.1971 0.5768 0.8384 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0435 0.028 0.005" rgba="0.1971 0.5768 0.8384 1"/>
    </body>
    <body name="ent20" mocap="true" pos="5.1331 0.2255 0.689" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0695 0.0695 0.139" rgba="0.362 0.6611 0.5502 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0695 0.0695 0.139" rgba="0.362 0.6611 0.5502 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.3 0.3658 0.4605" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.1605 0.107 0.0105" rgba="0.8806 0.9062 0.7811 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.1605 0.107 0.0105" rgba="0.8806 0.9062 0.7811 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.077 3.6345 0.6045" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0395 0.0255 0.0045" rgba="0.2538 0.5484 0.8743 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0395 0.0255 0.0045" rgba="0.2538 0.5484 0.8743 1"/>
    </body>
    <body name="ent23" mocap="true" pos="6.4613 2.82 1.2075" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.041 0.0765 0.0075" rgba="0.0344 0.1583 0.0511 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.041 0.0765 0.0075" rgba="0.0344 0.1583 0.0511 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.3 0.6972 0.4605" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.157 0.105 0.0105" rgba="0.7784 0.879 0.8201 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.157 0.105 0.0105" rgba="0.7784 0.879 0.8201 1"/>
    </body>
    <body name="ent25" mocap="true" pos="4.8993 0.2255 0.677" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0635 0.0635 0.127" rgba="0.25 0.6226 0.6795 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0635 0.0635 0.127" rgba="0.25 0.6226 0.6795 1"/>
    </body>
    <body name="ent26" mocap="true" pos="1.673 3.0045 0.4685" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.1005 0.073 0.0185" rgba="0.557 0.1707 0.2757 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.1005 0.073 0.0185" rgba="0.557 0.1707 0.2757 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.231 3.6345 0.6115" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.0225 0.0815 0.0115" rgba="0.1304 0.0739 0.1061 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.0225 0.0815 0.0115" rgba="0.1304 0.0739 0.1061 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.385 3.8655 0.6495" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.099 0.0595 0.0495" rgba="0.567 0.7876 0.8643 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.099 0.0595 0.0495" rgba="0.567 0.7876 0.8643 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.1397 3.26 0.908" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0425 0.08 0.008" rgba="0.055 0.0678 0.125 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0425 0.08 0.008" rgba="0.055 0.0678 0.125 1"/>
    </body>
    <body name="ent30" mocap="true" pos="6.6537 3.48 1.206" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.073 0.006 0.006" rgba="0.0615 0.2254 0.6268 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.073 0.006 0.006" rgba="0.0615 0.2254 0.6268 1"/>
    </body>
    <body name="ent31" mocap="true" pos="1.35 3.0045 0.4655" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.1765 0.1245 0.0155" rgba="0.2743 0.3166 0.4176 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.1765 0.1245 0.0155" rgba="0.2743 0.3166 0.4176 1"/>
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
    <text name="lacma.seed" data="45"/>
    <text name="lacma.size" data="6.75 4.5"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="ArmChair"/>
    <text name="lacma.ent05" data="Shelf"/>
    <text name="lacma.ent06" data="Dresser"/>
    <text name="lacma.ent07" data="GarbageCan"/>
    <text name="lacma.ent08" data="Ottoman"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent11" data="Safe"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent00 spot=2"/>
    <text name="lacma.ent17" data="RemoteControl on=ent00 spot=5"/>
    <text name="lacma.ent18" data="KeyChain on=ent03 spot=1"/>
    <text name="lacma.ent19" data="CreditCard on=ent05 spot=0"/>
    <text name="lacma.ent20" data="Vase on=ent01 spot=0"/>
    <text name="lacma.ent21" data="Newspaper on=ent00 spot=3"/>
    <text name="lacma.ent22" data="CreditCard on=ent03 spot=5"/>
    <text name="lacma.ent23" data="CellPhone on=ent05 spot=1"/>
    <text name="lacma.ent24" data="Newspaper on=ent00 spot=0"/>
    <text name="lacma.ent25" data="Vase on=ent01 spot=2"/>
    <text name="lacma.ent26" data="Book on=ent02 spot=5"/>
    <text name="lacma.ent27" data="RemoteControl on=ent03 spot=3"/>
    <text name="lacma.ent28" data="TissueBox on=ent03 spot=0"/>
    <text name="lacma.ent29" data="CellPhone on=ent06 spot=4"/>
    <text name="lacma.ent30" data="Pen on=ent05 spot=5"/>
    <text name="lacma.ent31" data="Laptop on=ent02 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="4.5 1.5 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
