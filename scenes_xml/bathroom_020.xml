<mujoco model="bathroom_020">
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
    <light name="sun" directional="true" pos="1.875 1.5 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.875 1.5 0" size="0 0 0.05" rgba="0.7596 0.8059 0.7695 1"/>
    <geom name="wall_s" type="box" pos="1.875 -0.05 1.3" size="1.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8711 0.7997 0.826 1"/>
    <geom name="wall_n" type="box" pos="1.875 3.05 1.3" size="1.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8711 0.7997 0.826 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.5 1.3" size="0.05 1.5 1.3" contype="0" conaffinity="1" rgba="0.8711 0.7997 0.826 1"/>
    <geom name="wall_e" type="box" pos="3.8 1.5 1.3" size="0.05 1.5 1.3" contype="0" conaffinity="1" rgba="0.8711 0.7997 0.826 1"/>
    <geom name="ceiling" type="box" pos="1.875 1.5 2.65" size="1.975 1.6 0.05" group="1" rgba="0.9146 0.8397 0.8673 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.7 2.666 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1287 0.234 0.21" rgba="0.927 0.98 0.949 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.234 0.375" size="0.2145 0.1 0.375" rgba="0.7416 0.784 0.7592 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.2145 0.334 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="3.2 2.7125 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4175 0.2875 0.4" rgba="0.7903 0.9257 0.9774 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2275 0.46" size="0.4175 0.06 0.46" rgba="0.6322 0.7406 0.7819 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4175 0.2875 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.367 1.45 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.734 0.367 0.075" rgba="0.9486 0.98 0.8947 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.317 0.275" size="0.734 0.05 0.275" rgba="0.7589 0.784 0.7158 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.734 0.367 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="1.95 2.655 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.709 0.345 0.44" rgba="0.7101 0.7786 0.6828 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.709 0.345 0.02" rgba="0.5681 0.6229 0.5462 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.709 0.345 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.5635 1 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1865 0.1865 0.26" rgba="0.2799 0.3747 0.3447 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1678 0.1678 0.015" rgba="0.224 0.2997 0.2757 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1865 0.1865 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.35 0.057 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 -0.037 0.85" size="0.1895 0.02 0.25" rgba="0.6725 0.6939 0.7963 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.1895 0.057 0.02" rgba="0.538 0.5552 0.637 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.1895 0.057 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="1.3 0.157 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.4035 0.157 0.58" rgba="0.713 0.5602 0.4616 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.4035 0.157 0.02" rgba="0.5704 0.4482 0.3693 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.4035 0.157 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3.4725 0.4 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.2625 0.425" size="0.333 0.015 0.425" rgba="0.6671 0.4824 0.3524 1"/>
      <geom name="ent10_left" type="box" pos="-0.318 0 0.425" size="0.015 0.2775 0.425" rgba="0.6671 0.4824 0.3524 1"/>
      <geom name="ent10_right" type="box" pos="0.318 0 0.425" size="0.015 0.2775 0.425" rgba="0.6671 0.4824 0.3524 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.303 0.2475 0.015" rgba="0.6671 0.4824 0.3524 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.303 0.2475 0.015" rgba="0.6671 0.4824 0.3524 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.333 0.2775 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.333 0.2775 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.86" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.333 0.015 0.425" size="0.333 0.015 0.425" rgba="0.567 0.4101 0.2995 1" mass="1"/>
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
    <body name="ent13" pos="3.509 1.8 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.226 0.35" size="0.265 0.015 0.35" rgba="0.5161 0.3454 0.2775 1"/>
      <geom name="ent13_left" type="box" pos="-0.25 0 0.35" size="0.015 0.241 0.35" rgba="0.5161 0.3454 0.2775 1"/>
      <geom name="ent13_right" type="box" pos="0.25 0 0.35" size="0.015 0.241 0.35" rgba="0.5161 0.3454 0.2775 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.235 0.211 0.015" rgba="0.5161 0.3454 0.2775 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.235 0.211 0.015" rgba="0.5161 0.3454 0.2775 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.265 0.241 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.256 0.35" size="0.265 0.015 0.35" rgba="0.4387 0.2936 0.2359 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.205 0.211 0.015" rgba="0.3613 0.2418 0.1943 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="3.2 2.5388 0.946" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.039 0.0975 0.146" rgba="0.727 0.7701 0.7216 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.039 0.0975 0.146" rgba="0.727 0.7701 0.7216 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.4773 2.8275 0.9345" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.0435 0.029 0.0145" rgba="0.8777 0.7616 0.7977 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.0435 0.029 0.0145" rgba="0.8777 0.7616 0.7977 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.5755 1.9393 0.1605" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.133 0.133 0.0105" rgba="0.5536 0.3543 0.6518 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.133 0.133 0.0105" rgba="0.5536 0.3543 0.6518 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.7644 2.722 0.477" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.057 0.057 0.057" rgba="0.9381 0.98 0.9383 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.057 0.057 0.057" rgba="0.9381 0.98 0.9383 1"/>
    </body>
    <body name="ent19" mocap="true" pos="1.3 0.2355 1.3365" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.0435 0.0435 0.1365" rgba="0.1693 0.5594 0.8232 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.0435 0.0435 0.1365" rgba="0.1693 0.5594 0.8232 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.3816 0.057 1.266" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.147 0.0245 0.196" rgba="0.3167 0.5433 0.8682 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.147 0.0245 0.196" rgba="0.3167 0.5433 0.8682 1"/>
    </body>
    <body name="ent21" mocap="true" pos="1.4773 2.4825 1.073" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.061 0.061 0.153" rgba="0.2782 0.5851 0.2453 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.061 0.061 0.153" rgba="0.2782 0.5851 0.2453 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.2585 1.45 0.3885" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0795 0.0795 0.2385" rgba="0.467 0.1581 0.1085 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0795 0.0795 0.2385" rgba="0.467 0.1581 0.1085 1"/>
    </body>
    <body name="ent23" mocap="true" pos="1.3 0.0785 1.298" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.038 0.038 0.098" rgba="0.3363 0.7796 0.4285 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.038 0.038 0.098" rgba="0.3363 0.7796 0.4285 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.2585 1.9393 0.369" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.073 0.073 0.219" rgba="0.4829 0.1358 0.1735 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.073 0.073 0.219" rgba="0.4829 0.1358 0.1735 1"/>
    </body>
    <body name="ent25" mocap="true" pos="1.95 2.8275 0.9305" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.13 0.13 0.0105" rgba="0.5081 0.2397 0.5579 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.13 0.13 0.0105" rgba="0.5081 0.2397 0.5579 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.6356 2.566 0.5775" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.063 0.063 0.1575" rgba="0.2231 0.573 0.3238 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.063 0.063 0.1575" rgba="0.2231 0.573 0.3238 1"/>
    </body>
    <body name="ent27" mocap="true" pos="1.569 0.2355 1.3345" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.043 0.043 0.1345" rgba="0.2168 0.4708 0.8322 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.043 0.043 0.1345" rgba="0.2168 0.4708 0.8322 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.7644 2.41 0.4355" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.047 0.0315 0.0155" rgba="0.8933 0.6387 0.7616 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.047 0.0315 0.0155" rgba="0.8933 0.6387 0.7616 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2.4227 2.8275 0.9305" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.128 0.128 0.0105" rgba="0.4801 0.2606 0.6695 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.128 0.128 0.0105" rgba="0.4801 0.2606 0.6695 1"/>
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
    <text name="lacma.seed" data="20"/>
    <text name="lacma.size" data="3.75 3"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent06" data="Shelf"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=0"/>
    <text name="lacma.ent16" data="SoapBar on=ent03 spot=5"/>
    <text name="lacma.ent17" data="Cloth on=ent02 spot=1"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent00 spot=4"/>
    <text name="lacma.ent19" data="SprayBottle on=ent06 spot=0"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=1"/>
    <text name="lacma.ent21" data="ScrubBrush on=ent03 spot=2"/>
    <text name="lacma.ent22" data="Plunger on=ent02 spot=3"/>
    <text name="lacma.ent23" data="SoapBottle on=ent06 spot=3"/>
    <text name="lacma.ent24" data="Plunger on=ent02 spot=4"/>
    <text name="lacma.ent25" data="Cloth on=ent03 spot=3"/>
    <text name="lacma.ent26" data="ScrubBrush on=ent00 spot=3"/>
    <text name="lacma.ent27" data="SprayBottle on=ent06 spot=2"/>
    <text name="lacma.ent28" data="SoapBar on=ent00 spot=0"/>
    <text name="lacma.ent29" data="Cloth on=ent03 spot=4"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.5 0.5 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
