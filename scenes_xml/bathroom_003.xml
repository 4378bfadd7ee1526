<mujoco model="bathroom_003">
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
    <light name="sun" directional="true" pos="1.75 1.5 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.75 1.5 0" size="0 0 0.05" rgba="0.8238 0.8533 0.8506 1"/>
    <geom name="wall_s" type="box" pos="1.75 -0.05 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8163 0.827 0.8138 1"/>
    <geom name="wall_n" type="box" pos="1.75 3.05 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8163 0.827 0.8138 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.5 1.3" size="0.05 1.5 1.3" contype="0" conaffinity="1" rgba="0.8163 0.827 0.8138 1"/>
    <geom name="wall_e" type="box" pos="3.55 1.5 1.3" size="0.05 1.5 1.3" contype="0" conaffinity="1" rgba="0.8163 0.827 0.8138 1"/>
    <geom name="ceiling" type="box" pos="1.75 1.5 2.65" size="1.85 1.6 0.05" group="1" rgba="0.8571 0.8684 0.8545 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.3845 1.35 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1482 0.2845 0.21" rgba="0.98 0.9418 0.9128 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.2845 0.375" size="0.247 0.1 0.375" rgba="0.784 0.7534 0.7302 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.247 0.3845 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="3.1915 0.75 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.448 0.3085 0.4" rgba="0.8584 0.8255 0.8583 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2485 0.46" size="0.448 0.06 0.46" rgba="0.6867 0.6604 0.6867 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.448 0.3085 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.85 2.6055 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.789 0.3945 0.075" rgba="0.98 0.9583 0.98 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.3445 0.275" size="0.789 0.05 0.275" rgba="0.784 0.7666 0.784 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.789 0.3945 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="1.15 0.313 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.886 0.313 0.44" rgba="0.7037 0.7226 0.7018 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.886 0.313 0.02" rgba="0.563 0.5781 0.5615 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.886 0.313 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.3305 2.55 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1695 0.1695 0.26" rgba="0.2678 0.4115 0.2221 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1526 0.1526 0.015" rgba="0.2142 0.3292 0.1777 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1695 0.1695 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="2.9 2.943 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 -0.037 0.85" size="0.1895 0.02 0.25" rgba="0.6416 0.6876 0.7262 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.1895 0.057 0.02" rgba="0.5133 0.5501 0.5809 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.1895 0.057 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="2.45 0.271 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.256 0.425" size="0.3255 0.015 0.425" rgba="0.6004 0.4788 0.3486 1"/>
      <geom name="ent10_left" type="box" pos="-0.3105 0 0.425" size="0.015 0.271 0.425" rgba="0.6004 0.4788 0.3486 1"/>
      <geom name="ent10_right" type="box" pos="0.3105 0 0.425" size="0.015 0.271 0.425" rgba="0.6004 0.4788 0.3486 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2955 0.241 0.015" rgba="0.6004 0.4788 0.3486 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2955 0.241 0.015" rgba="0.6004 0.4788 0.3486 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.3255 0.271 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3255 0.271 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.73" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3255 0.015 0.425" size="0.3255 0.015 0.425" rgba="0.5103 0.407 0.2963 1" mass="1"/>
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
    <body name="ent13" pos="2.1 2.7135 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.2715 0.35" size="0.315 0.015 0.35" rgba="0.4815 0.4688 0.315 1"/>
      <geom name="ent13_left" type="box" pos="-0.3 0 0.35" size="0.015 0.2865 0.35" rgba="0.4815 0.4688 0.315 1"/>
      <geom name="ent13_right" type="box" pos="0.3 0 0.35" size="0.015 0.2865 0.35" rgba="0.4815 0.4688 0.315 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.285 0.2565 0.015" rgba="0.4815 0.4688 0.315 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.285 0.2565 0.015" rgba="0.4815 0.4688 0.315 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.315 0.2865 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.3015 0.35" size="0.315 0.015 0.35" rgba="0.4093 0.3985 0.2678 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.255 0.2565 0.015" rgba="0.337 0.3282 0.2205 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="3.2558 0.4513 0.9385" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.037 0.0925 0.1385" rgba="0.7834 0.7995 0.8645 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.037 0.0925 0.1385" rgba="0.7834 0.7995 0.8645 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.85 2.3833 0.166" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.0485 0.0325 0.016" rgba="0.98 0.7532 0.8668 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.0485 0.0325 0.016" rgba="0.98 0.7532 0.8668 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.5593 0.1565 0.9295" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.1165 0.1165 0.0095" rgba="0.511 0.2538 0.6383 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.1165 0.1165 0.0095" rgba="0.511 0.2538 0.6383 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.15 0.1565 0.9695" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.0495 0.0495 0.0495" rgba="0.9556 0.9639 0.98 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.0495 0.0495 0.0495" rgba="0.9556 0.9639 0.98 1"/>
    </body>
    <body name="ent19" mocap="true" pos="1.15 0.4695 1.0415" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.039 0.039 0.1215" rgba="0.1499 0.5568 0.833 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.039 0.039 0.1215" rgba="0.1499 0.5568 0.833 1"/>
    </body>
    <body name="ent20" mocap="true" pos="2.9316 2.943 1.2635" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.145 0.024 0.1935" rgba="0.3617 0.5973 0.8378 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.145 0.024 0.1935" rgba="0.3617 0.5973 0.8378 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.4845 1.4241 0.4345" euler="0 0 -1.5708">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.044 0.029 0.0145" rgba="0.98 0.7723 0.8522 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.044 0.029 0.0145" rgba="0.98 0.7723 0.8522 1"/>
    </body>
    <body name="ent22" mocap="true" pos="1.376 2.7278 0.3705" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0735 0.0735 0.2205" rgba="0.451 0.1321 0.1109 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0735 0.0735 0.2205" rgba="0.451 0.1321 0.1109 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.6742 1.4241 0.556" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0435 0.0435 0.136" rgba="0.254 0.4639 0.8395 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0435 0.0435 0.136" rgba="0.254 0.4639 0.8395 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.4845 1.2759 0.5465" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0405 0.0405 0.1265" rgba="0.1301 0.5422 0.8769 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0405 0.0405 0.1265" rgba="0.1301 0.5422 0.8769 1"/>
    </body>
    <body name="ent25" mocap="true" pos="1.7407 0.4695 0.939" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.048 0.0335 0.019" rgba="0.9127 0.7972 0.1751 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.048 0.0335 0.019" rgba="0.9127 0.7972 0.1751 1"/>
    </body>
    <body name="ent26" mocap="true" pos="1.7407 0.1565 1.045" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.04 0.04 0.125" rgba="0.1344 0.5722 0.956 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.04 0.04 0.125" rgba="0.1344 0.5722 0.956 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.2948 1.4241 0.567" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.059 0.059 0.147" rgba="0.1931 0.5767 0.3457 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.059 0.059 0.147" rgba="0.1931 0.5767 0.3457 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.5593 0.4695 0.978" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.058 0.058 0.058" rgba="0.9006 0.98 0.9291 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.058 0.058 0.058" rgba="0.9006 0.98 0.9291 1"/>
    </body>
    <body name="ent29" mocap="true" pos="3.2558 0.75 0.8155" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0465 0.031 0.0155" rgba="0.98 0.64 0.8167 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0465 0.031 0.0155" rgba="0.98 0.64 0.8167 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.6742 1.2759 0.4725" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.0525 0.0525 0.0525" rgba="0.98 0.98 0.9557 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.0525 0.0525 0.0525" rgba="0.98 0.98 0.9557 1"/>
    </body>
    <body name="ent31" mocap="true" pos="1.376 2.3833 0.2195" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.0345 0.0345 0.0695" rgba="0.9671 0.9691 0.7712 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.0345 0.0345 0.0695" rgba="0.9671 0.9691 0.7712 1"/>
    </body>
    <body name="ent32" mocap="true" pos="3.2558 1.0487 0.8185" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.046 0.032 0.0185" rgba="0.98 0.7963 0.2538 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.046 0.032 0.0185" rgba="0.98 0.7963 0.2538 1"/>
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
    <text name="lacma.seed" data="3"/>
    <text name="lacma.size" data="3.5 3"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=4"/>
    <text name="lacma.ent16" data="SoapBar on=ent02 spot=0"/>
    <text name="lacma.ent17" data="Cloth on=ent03 spot=4"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent03 spot=3"/>
    <text name="lacma.ent19" data="SprayBottle on=ent03 spot=0"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=0"/>
    <text name="lacma.ent21" data="SoapBar on=ent00 spot=2"/>
    <text name="lacma.ent22" data="Plunger on=ent02 spot=4"/>
    <text name="lacma.ent23" data="SprayBottle on=ent00 spot=0"/>
    <text name="lacma.ent24" data="SprayBottle on=ent00 spot=3"/>
    <text name="lacma.ent25" data="DishSponge on=ent03 spot=2"/>
    <text name="lacma.ent26" data="SprayBottle on=ent03 spot=5"/>
    <text name="lacma.ent27" data="ScrubBrush on=ent00 spot=4"/>
    <text name="lacma.ent28" data="ToiletPaper on=ent03 spot=1"/>
    <text name="lacma.ent29" data="SoapBar on=ent01 spot=3"/>
    <text name="lacma.ent30" data="ToiletPaper on=ent00 spot=1"/>
    <text name="lacma.ent31" data="Candle on=ent02 spot=1"/>
    <text name="lacma.ent32" data="DishSponge on=ent01 spot=5"/>
  </custom>
  <keyframe>
    <key name="start" qpos="3 1.5 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
