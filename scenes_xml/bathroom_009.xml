<mujoco model="bathroom_009">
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
    <light name="sun" directional="true" pos="1.625 1.75 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.625 1.75 0" size="0 0 0.05" rgba="0.7406 0.8291 0.8458 1"/>
    <geom name="wall_s" type="box" pos="1.625 -0.05 1.3" size="1.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8371 0.8901 0.754 1"/>
    <geom name="wall_n" type="box" pos="1.625 3.55 1.3" size="1.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8371 0.8901 0.754 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.75 1.3" size="0.05 1.75 1.3" contype="0" conaffinity="1" rgba="0.8371 0.8901 0.754 1"/>
    <geom name="wall_e" type="box" pos="3.3 1.75 1.3" size="0.05 1.75 1.3" contype="0" conaffinity="1" rgba="0.8371 0.8901 0.754 1"/>
    <geom name="ceiling" type="box" pos="1.625 1.75 2.65" size="1.725 1.85 0.05" group="1" rgba="0.8789 0.9346 0.7917 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.328 3.05 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1266 0.228 0.21" rgba="0.9141 0.933 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.228 0.375" size="0.211 0.1 0.375" rgba="0.7313 0.7464 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.211 0.328 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="2.05 3.1485 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.5105 0.3515 0.4" rgba="0.7756 0.8052 0.9146 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2915 0.46" size="0.5105 0.06 0.46" rgba="0.6205 0.6441 0.7317 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.5105 0.3515 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.8655 1.95 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.7685 0.3845 0.075" rgba="0.8525 0.9223 0.98 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.3345 0.275" size="0.7685 0.05 0.275" rgba="0.682 0.7378 0.784 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.7685 0.3845 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2 0.272 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.8745 0.272 0.44" rgba="0.7212 0.7211 0.7851 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.8745 0.272 0.02" rgba="0.577 0.5768 0.6281 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.8745 0.272 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.194 1.55 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.194 0.194 0.26" rgba="0.3504 0.2918 0.305 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1746 0.1746 0.015" rgba="0.2803 0.2335 0.244 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.194 0.194 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="3.182 0.55 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 -0.048 0.85" size="0.2265 0.02 0.25" rgba="0.7684 0.7265 0.7883 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.2265 0.068 0.02" rgba="0.6147 0.5812 0.6306 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.2265 0.068 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.7 0.218 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.203 0.425" size="0.2615 0.015 0.425" rgba="0.5992 0.4358 0.2848 1"/>
      <geom name="ent10_left" type="box" pos="-0.2465 0 0.425" size="0.015 0.218 0.425" rgba="0.5992 0.4358 0.2848 1"/>
      <geom name="ent10_right" type="box" pos="0.2465 0 0.425" size="0.015 0.218 0.425" rgba="0.5992 0.4358 0.2848 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2315 0.188 0.015" rgba="0.5992 0.4358 0.2848 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2315 0.188 0.015" rgba="0.5992 0.4358 0.2848 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.2615 0.218 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2615 0.218 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2615 0.015 0.425" size="0.2615 0.015 0.425" rgba="0.5093 0.3705 0.242 1"/>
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
    <body name="ent13" pos="0.2205 0.85 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2055 0.35" size="0.2425 0.015 0.35" rgba="0.5163 0.4457 0.2694 1"/>
      <geom name="ent13_left" type="box" pos="-0.2275 0 0.35" size="0.015 0.2205 0.35" rgba="0.5163 0.4457 0.2694 1"/>
      <geom name="ent13_right" type="box" pos="0.2275 0 0.35" size="0.015 0.2205 0.35" rgba="0.5163 0.4457 0.2694 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2125 0.1905 0.015" rgba="0.5163 0.4457 0.2694 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2125 0.1905 0.015" rgba="0.5163 0.4457 0.2694 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2425 0.2205 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2355 0.35" size="0.2425 0.015 0.35" rgba="0.4389 0.3789 0.229 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.1825 0.1905 0.015" rgba="0.3614 0.312 0.1886 1"/>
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
    <body name="ent15" mocap="true" pos="2.4405 2.917 0.965" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.044 0.11 0.165" rgba="0.7616 0.8067 0.7937 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.044 0.11 0.165" rgba="0.7616 0.8067 0.7937 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.13 2.5985 0.1645" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.044 0.029 0.0145" rgba="0.9033 0.779 0.861 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.044 0.029 0.0145" rgba="0.9033 0.779 0.861 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.15 3.1266 0.429" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.113 0.113 0.009" rgba="0.5704 0.2961 0.6075 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.113 0.113 0.009" rgba="0.5704 0.2961 0.6075 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.7545 0.424 0.977" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.057 0.057 0.057" rgba="0.9624 0.98 0.8948 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.057 0.057 0.057" rgba="0.9624 0.98 0.8948 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.15 3.05 0.5565" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.0435 0.0435 0.1365" rgba="0.2796 0.512 0.8266 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.0435 0.0435 0.1365" rgba="0.2796 0.512 0.8266 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.2 0.3735 1.27" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.15 0.025 0.2" rgba="0.3613 0.5494 0.8676 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.15 0.025 0.2" rgba="0.3613 0.5494 0.8676 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2 0.12 0.967" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.094 0.0565 0.047" rgba="0.6459 0.7827 0.8261 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.094 0.0565 0.047" rgba="0.6459 0.7827 0.8261 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.506 3.1266 0.43" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.123 0.123 0.01" rgba="0.5245 0.2512 0.6742 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.123 0.123 0.01" rgba="0.5245 0.2512 0.6742 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.164 0.55 1.262" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.144 0.024 0.192" rgba="0.3106 0.5414 0.8365 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.144 0.024 0.192" rgba="0.3106 0.5414 0.8365 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.15 2.9734 0.47" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.05 0.05 0.05" rgba="0.8916 0.9259 0.9739 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.05 0.05 0.05" rgba="0.8916 0.9259 0.9739 1"/>
    </body>
    <body name="ent25" mocap="true" pos="1.6595 3.38 0.8215" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0535 0.0375 0.0215" rgba="0.8841 0.807 0.2653 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0535 0.0375 0.0215" rgba="0.8841 0.807 0.2653 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.506 3.05 0.43" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.123 0.123 0.01" rgba="0.5743 0.2613 0.5604 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.123 0.123 0.01" rgba="0.5743 0.2613 0.5604 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.601 2.5985 0.3895" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.08 0.08 0.2395" rgba="0.5134 0.1224 0.0867 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.08 0.08 0.2395" rgba="0.5134 0.1224 0.0867 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.4405 3.38 0.8205" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.051 0.036 0.0205" rgba="0.8952 0.9201 0.246 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.051 0.036 0.0205" rgba="0.8952 0.9201 0.246 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2 0.424 0.941" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0525 0.037 0.021" rgba="0.9742 0.8945 0.2254 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0525 0.037 0.021" rgba="0.9742 0.8945 0.2254 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.13 1.95 0.355" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.0685 0.0685 0.205" rgba="0.4257 0.1524 0.1457 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.0685 0.0685 0.205" rgba="0.4257 0.1524 0.1457 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.506 2.9734 0.578" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.063 0.063 0.158" rgba="0.2513 0.6035 0.2815 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.063 0.063 0.158" rgba="0.2513 0.6035 0.2815 1"/>
    </body>
    <body name="ent32" mocap="true" pos="1.2455 0.424 1.036" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.037 0.037 0.116" rgba="0.2138 0.494 0.878 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.116" rgba="0.2138 0.494 0.878 1"/>
    </body>
    <body name="ent33" mocap="true" pos="2.601 1.3015 0.3855" euler="0 0 1.5708">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.0785 0.0785 0.2355" rgba="0.5314 0.1708 0.0504 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.0785 0.0785 0.2355" rgba="0.5314 0.1708 0.0504 1"/>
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
    <text name="lacma.seed" data="9"/>
    <text name="lacma.size" data="3.25 3.5"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=1"/>
    <text name="lacma.ent16" data="SoapBar on=ent02 spot=5"/>
    <text name="lacma.ent17" data="Cloth on=ent00 spot=4"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent03 spot=2"/>
    <text name="lacma.ent19" data="SprayBottle on=ent00 spot=3"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=4"/>
    <text name="lacma.ent21" data="TissueBox on=ent03 spot=3"/>
    <text name="lacma.ent22" data="Cloth on=ent00 spot=1"/>
    <text name="lacma.ent23" data="HandTowel on=ent05 spot=0"/>
    <text name="lacma.ent24" data="ToiletPaper on=ent00 spot=5"/>
    <text name="lacma.ent25" data="DishSponge on=ent01 spot=5"/>
    <text name="lacma.ent26" data="Cloth on=ent00 spot=0"/>
    <text name="lacma.ent27" data="Plunger on=ent02 spot=2"/>
    <text name="lacma.ent28" data="DishSponge on=ent01 spot=4"/>
    <text name="lacma.ent29" data="DishSponge on=ent03 spot=0"/>
    <text name="lacma.ent30" data="Plunger on=ent02 spot=3"/>
    <text name="lacma.ent31" data="ScrubBrush on=ent00 spot=2"/>
    <text name="lacma.ent32" data="SprayBottle on=ent03 spot=1"/>
    <text name="lacma.ent33" data="Plunger on=ent02 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1 2 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
