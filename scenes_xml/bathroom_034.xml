<mujoco model="bathroom_034">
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
    <light name="sun" directional="true" pos="1.75 1.875 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.75 1.875 0" size="0 0 0.05" rgba="0.849 0.7563 0.8656 1"/>
    <geom name="wall_s" type="box" pos="1.75 -0.05 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8397 0.8955 0.8174 1"/>
    <geom name="wall_n" type="box" pos="1.75 3.8 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8397 0.8955 0.8174 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.8397 0.8955 0.8174 1"/>
    <geom name="wall_e" type="box" pos="3.55 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.8397 0.8955 0.8174 1"/>
    <geom name="ceiling" type="box" pos="1.75 1.875 2.65" size="1.85 1.975 0.05" group="1" rgba="0.8817 0.9403 0.8582 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.3865 2.75 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1491 0.2865 0.21" rgba="0.9751 0.8836 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.2865 0.375" size="0.2485 0.1 0.375" rgba="0.7801 0.7069 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.2485 0.3865 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.7 3.4095 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4945 0.3405 0.4" rgba="0.773 0.9201 0.9617 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2805 0.46" size="0.4945 0.06 0.46" rgba="0.6184 0.7361 0.7693 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4945 0.3405 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.4 0.457 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.914 0.457 0.075" rgba="0.8843 0.8986 0.98 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.407 0.275" size="0.914 0.05 0.275" rgba="0.7074 0.7189 0.784 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.914 0.457 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2.5 3.4665 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.77 0.2835 0.44" rgba="0.8394 0.8312 0.7908 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.77 0.2835 0.02" rgba="0.6715 0.6649 0.6327 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.77 0.2835 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.1505 2.2 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1505 0.1505 0.26" rgba="0.3128 0.3364 0.244 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1354 0.1354 0.015" rgba="0.2502 0.2691 0.1952 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1505 0.1505 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="3.437 1.35 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 -0.043 0.85" size="0.21 0.02 0.25" rgba="0.6511 0.6929 0.7337 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.21 0.063 0.02" rgba="0.5208 0.5543 0.587 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.21 0.063 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.238 1.25 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.223 0.425" size="0.2855 0.015 0.425" rgba="0.6675 0.5695 0.4179 1"/>
      <geom name="ent10_left" type="box" pos="-0.2705 0 0.425" size="0.015 0.238 0.425" rgba="0.6675 0.5695 0.4179 1"/>
      <geom name="ent10_right" type="box" pos="0.2705 0 0.425" size="0.015 0.238 0.425" rgba="0.6675 0.5695 0.4179 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2555 0.208 0.015" rgba="0.6675 0.5695 0.4179 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2555 0.208 0.015" rgba="0.6675 0.5695 0.4179 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.2855 0.238 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2855 0.238 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.12" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2855 0.015 0.425" size="0.2855 0.015 0.425" rgba="0.5673 0.4841 0.3552 1" mass="1"/>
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
    <body name="ent13" pos="2.95 0.2865 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.2715 0.35" size="0.3155 0.015 0.35" rgba="0.5649 0.392 0.2284 1"/>
      <geom name="ent13_left" type="box" pos="-0.3005 0 0.35" size="0.015 0.2865 0.35" rgba="0.5649 0.392 0.2284 1"/>
      <geom name="ent13_right" type="box" pos="0.3005 0 0.35" size="0.015 0.2865 0.35" rgba="0.5649 0.392 0.2284 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2855 0.2565 0.015" rgba="0.5649 0.392 0.2284 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2855 0.2565 0.015" rgba="0.5649 0.392 0.2284 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.3155 0.2865 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.3015 0.35" size="0.3155 0.015 0.35" rgba="0.4802 0.3332 0.1941 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2555 0.2565 0.015" rgba="0.3955 0.2744 0.1599 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="1.0297 3.4897 0.9525" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0405 0.102 0.1525" rgba="0.7846 0.7572 0.8443 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0405 0.102 0.1525" rgba="0.7846 0.7572 0.8443 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.0297 3.2093 0.8135" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.041 0.027 0.0135" rgba="0.98 0.7563 0.7589 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.041 0.027 0.0135" rgba="0.98 0.7563 0.7589 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.7907 0.7105 0.1595" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.119 0.119 0.0095" rgba="0.5284 0.2984 0.5319 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.119 0.119 0.0095" rgba="0.5284 0.2984 0.5319 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.9867 3.3248 0.9765" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.0565 0.0565 0.0565" rgba="0.965 0.9043 0.98 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.0565 0.0565 0.0565" rgba="0.965 0.9043 0.98 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.2955 2.6754 0.5455" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.04 0.04 0.1255" rgba="0.1659 0.4868 0.9372 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.04 0.04 0.1255" rgba="0.1659 0.4868 0.9372 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.437 1.385 1.2515" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.136 0.0225 0.1815" rgba="0.2757 0.606 0.8575 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.136 0.0225 0.1815" rgba="0.2757 0.606 0.8575 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.0133 3.6082 0.9685" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.097 0.058 0.0485" rgba="0.5768 0.815 0.9121 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.097 0.058 0.0485" rgba="0.5768 0.815 0.9121 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.7 3.4897 0.82" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.05 0.035 0.02" rgba="0.9713 0.819 0.2754 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.05 0.035 0.02" rgba="0.9713 0.819 0.2754 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.7 3.2093 0.8165" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.049 0.033 0.0165" rgba="0.8764 0.7521 0.8738 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.049 0.033 0.0165" rgba="0.8764 0.7521 0.8738 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.4 0.3035 0.381" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.077 0.077 0.231" rgba="0.5227 0.229 0.1606 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.077 0.077 0.231" rgba="0.5227 0.229 0.1606 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.5 3.6082 1.0325" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.036 0.036 0.1125" rgba="0.1432 0.4327 0.919 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.036 0.036 0.1125" rgba="0.1432 0.4327 0.919 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.6775 2.6754 0.542" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.039 0.039 0.122" rgba="0.2328 0.4957 0.8904 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.039 0.039 0.122" rgba="0.2328 0.4957 0.8904 1"/>
    </body>
    <body name="ent27" mocap="true" pos="1.4 0.7105 0.389" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0795 0.0795 0.239" rgba="0.5304 0.1939 0.1733 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0795 0.0795 0.239" rgba="0.5304 0.1939 0.1733 1"/>
    </body>
    <body name="ent28" mocap="true" pos="3.0133 3.3248 0.9955" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.038 0.038 0.0755" rgba="0.8718 0.9717 0.7783 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.038 0.038 0.0755" rgba="0.8718 0.9717 0.7783 1"/>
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
    <text name="lacma.seed" data="34"/>
    <text name="lacma.size" data="3.5 3.75"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=4"/>
    <text name="lacma.ent16" data="SoapBar on=ent01 spot=1"/>
    <text name="lacma.ent17" data="Cloth on=ent02 spot=1"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent03 spot=2"/>
    <text name="lacma.ent19" data="SprayBottle on=ent00 spot=5"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=1"/>
    <text name="lacma.ent21" data="TissueBox on=ent03 spot=4"/>
    <text name="lacma.ent22" data="DishSponge on=ent01 spot=3"/>
    <text name="lacma.ent23" data="SoapBar on=ent01 spot=0"/>
    <text name="lacma.ent24" data="Plunger on=ent02 spot=3"/>
    <text name="lacma.ent25" data="SprayBottle on=ent03 spot=3"/>
    <text name="lacma.ent26" data="SprayBottle on=ent00 spot=1"/>
    <text name="lacma.ent27" data="Plunger on=ent02 spot=0"/>
    <text name="lacma.ent28" data="Candle on=ent03 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.5 1.75 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
