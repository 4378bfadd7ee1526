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
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.315 0.015 0.425" size="0.315 0.015 0.425" rgba="0.551 0.4902 0.3137 1"/>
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
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.268 0.015 0.275" size="0.268 0.015 0.275" rgba="0.2977 0.3603 0.3172 1"/>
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
    <body name="ent13" pos="6.48 4.05 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.255 0.35" size="0.2975 0.015 0.35" rgba="0.5256 0.4361 0.2823 1"/>
      <geom name="ent13_left" type="box" pos="-0.2825 0 0.35" size="0.015 0.27 0.35" rgba="0.5256 0.4361 0.2823 1"/>
      <geom name="ent13_right" type="box" pos="0.2825 0 0.35" size="0.015 0.27 0.35" rgba="0.5256 0.4361 0.2823 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2675 0.24 0.015" rgba="0.5256 0.4361 0.2823 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2675 0.24 0.015" rgba="0.5256 0.4361 0.2823 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2975 0.27 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.285 0.35" size="0.2975 0.015 0.35" rgba="0.4468 0.3706 0.24 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2375 0.24 0.015" rgba="0.3679 0.3052 0.1976 1"/>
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
    <body name="ent15" mocap="true" pos="0.2315 4.2685 0.7375" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1615 0.1615 0.7375" rgba="0.8412 0.7969 0.6675 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1615 0.1615 0.7375" rgba="0.8412 0.7969 0.6675 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.461 0.643 0.5735" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.173 0.148 0.1235" rgba="0.8242 0.6733 0.4168 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.173 0.148 0.1235" rgba="0.8242 0.6733 0.4168 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.9855 3.321 0.4635" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0275 0.098 0.0135" rgba="0.1129 0.1887 0.1383 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0275 0.098 0.0135" rgba="0.1129 0.1887 0.1383 1"/>
    </body>
    <body name="ent18" mocap="true" pos="6.36 4.05 0.1005" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.037 0.021 0.0105" rgba="0.8971 0.8056 0.2331 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.037 0.021 0.0105" rgba="0.8971 0.8056 0.2331 1"/>
    </body>
    <body name="ent19" mocap="true" pos="6.6 4.05 0.095" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0405 0.026 0.005" rgba="0.1218 0.4971 0.8768 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0405 0.026 0.005" rgba="0.1218 0.4971 0.8768 1"/>
    </body>
    <body name="ent20" mocap="true" pos="6.485 3.15 1.3465" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0735 0.0735 0.1465" rgba="0.2939 0.662 0.6611 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0735 0.0735 0.1465" rgba="0.2939 0.662 0.6611 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.9855 2.979 0.4595" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.1405 0.094 0.0095" rgba="0.8624 0.8806 0.8762 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.1405 0.094 0.0095" rgba="0.8624 0.8806 0.8762 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.439 3.345 0.905" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0405 0.026 0.005" rgba="0.1432 0.5538 0.8484 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0405 0.026 0.005" rgba="0.1432 0.5538 0.8484 1"/>
    </body>
    <body name="ent23" mocap="true" pos="6.63 2.775 1.208" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.0435 0.082 0.008" rgba="0.0241 0.0344 0.1783 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.0435 0.082 0.008" rgba="0.0241 0.0344 0.1783 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.35 3.321 0.459" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.137 0.0915 0.009" rgba="0.8886 0.7784 0.849 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.137 0.0915 0.009" rgba="0.8886 0.7784 0.849 1"/>
    </body>
    <body name="ent25" mocap="true" pos="6.63 3.15 1.34" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.07 0.07 0.14" rgba="0.2854 0.55 0.6226 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.07 0.07 0.14" rgba="0.2854 0.55 0.6226 1"/>
    </body>
    <body name="ent26" mocap="true" pos="2.3 0.643 0.516" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.2475 0.1925 0.066" rgba="0.9526 0.7304 0.557 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.2475 0.1925 0.066" rgba="0.9526 0.7304 0.557 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.439 2.85 0.9195" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.106 0.077 0.0195" rgba="0.5247 0.1244 0.2604 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.106 0.077 0.0195" rgba="0.5247 0.1244 0.2604 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.12 3.75 0.612" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0235 0.085 0.012" rgba="0.0861 0.1113 0.107 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0235 0.085 0.012" rgba="0.0861 0.1113 0.107 1"/>
    </body>
    <body name="ent29" mocap="true" pos="6.485 2.775 1.2525" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.1045 0.063 0.0525" rgba="0.6526 0.819 0.805 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.1045 0.063 0.0525" rgba="0.6526 0.819 0.805 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.342 3.861 0.607" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0385 0.072 0.007" rgba="0.105 0.0803 0.0815 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0385 0.072 0.007" rgba="0.105 0.0803 0.0815 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.342 3.75 0.606" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.0775 0.006 0.006" rgba="0.1296 0.2355 0.6243 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.0775 0.006 0.006" rgba="0.1296 0.2355 0.6243 1"/>
    </body>
    <body name="ent32" mocap="true" pos="1.7145 3.321 0.4645" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.163 0.115 0.0145" rgba="0.3876 0.314 0.4598 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.163 0.115 0.0145" rgba="0.3876 0.314 0.4598 1"/>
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
    <text name="lacma.ent16" data="Box on=ent00 spot=1"/>
    <text name="lacma.ent17" data="RemoteControl on=ent02 spot=1"/>
    <text name="lacma.ent18" data="KeyChain on=ent13 spot=0"/>
    <text name="lacma.ent19" data="CreditCard on=ent13 spot=3"/>
    <text name="lacma.ent20" data="Vase on=ent05 spot=0"/>
    <text name="lacma.ent21" data="Newspaper on=ent02 spot=4"/>
    <text name="lacma.ent22" data="CreditCard on=ent06 spot=1"/>
    <text name="lacma.ent23" data="CellPhone on=ent05 spot=4"/>
    <text name="lacma.ent24" data="Newspaper on=ent02 spot=0"/>
    <text name="lacma.ent25" data="Vase on=ent05 spot=3"/>
    <text name="lacma.ent26" data="Pillow on=ent00 spot=0"/>
    <text name="lacma.ent27" data="Book on=ent06 spot=0"/>
    <text name="lacma.ent28" data="RemoteControl on=ent03 spot=3"/>
    <text name="lacma.ent29" data="TissueBox on=ent05 spot=1"/>
    <text name="lacma.ent30" data="CellPhone on=ent03 spot=1"/>
    <text name="lacma.ent31" data="Pen on=ent03 spot=0"/>
    <text name="lacma.ent32" data="Laptop on=ent02 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1 1.25 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
