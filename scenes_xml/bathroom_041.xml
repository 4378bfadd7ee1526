<mujoco model="bathroom_041">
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
    <light name="sun" directional="true" pos="1.75 1.625 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.75 1.625 0" size="0 0 0.05" rgba="0.8267 0.8313 0.8485 1"/>
    <geom name="wall_s" type="box" pos="1.75 -0.05 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8123 0.8046 0.7868 1"/>
    <geom name="wall_n" type="box" pos="1.75 3.3 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8123 0.8046 0.7868 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.625 1.3" size="0.05 1.625 1.3" contype="0" conaffinity="1" rgba="0.8123 0.8046 0.7868 1"/>
    <geom name="wall_e" type="box" pos="3.55 1.625 1.3" size="0.05 1.625 1.3" contype="0" conaffinity="1" rgba="0.8123 0.8046 0.7868 1"/>
    <geom name="ceiling" type="box" pos="1.75 1.625 2.65" size="1.85 1.725 0.05" group="1" rgba="0.8529 0.8449 0.8261 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.45 0.3585 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1383 0.2585 0.21" rgba="0.8796 0.8858 0.9257 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.2585 0.375" size="0.2305 0.1 0.375" rgba="0.7037 0.7086 0.7406 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.2305 0.3585 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="1.55 2.9125 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.49 0.3375 0.4" rgba="0.9235 0.9375 0.8717 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2775 0.46" size="0.49 0.06 0.46" rgba="0.7388 0.75 0.6974 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.49 0.3375 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.3425 1.15 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.685 0.3425 0.075" rgba="0.8954 0.9252 0.98 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.2925 0.275" size="0.685 0.05 0.275" rgba="0.7163 0.7402 0.784 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.685 0.3425 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="3.193 2.45 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.6545 0.307 0.44" rgba="0.7145 0.8169 0.6847 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.6545 0.307 0.02" rgba="0.5716 0.6535 0.5478 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.6545 0.307 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.8 0.1775 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1775 0.1775 0.26" rgba="0.2855 0.3768 0.2428 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1598 0.1598 0.015" rgba="0.2284 0.3014 0.1943 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1775 0.1775 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.0675 2.8 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 -0.0475 0.85" size="0.2245 0.02 0.25" rgba="0.7672 0.7065 0.7678 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.2245 0.0675 0.02" rgba="0.6138 0.5652 0.6143 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.2245 0.0675 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="1.55 0.2265 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.2115 0.425" size="0.272 0.015 0.425" rgba="0.6311 0.5427 0.4201 1"/>
      <geom name="ent10_left" type="box" pos="-0.257 0 0.425" size="0.015 0.2265 0.425" rgba="0.6311 0.5427 0.4201 1"/>
      <geom name="ent10_right" type="box" pos="0.257 0 0.425" size="0.015 0.2265 0.425" rgba="0.6311 0.5427 0.4201 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.242 0.1965 0.015" rgba="0.6311 0.5427 0.4201 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.242 0.1965 0.015" rgba="0.6311 0.5427 0.4201 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.272 0.2265 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.272 0.2265 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.272 0.015 0.425" size="0.272 0.015 0.425" rgba="0.5364 0.4613 0.3571 1"/>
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
    <body name="ent13" pos="3.2175 1 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2675 0.35" size="0.3105 0.015 0.35" rgba="0.5342 0.4204 0.2381 1"/>
      <geom name="ent13_left" type="box" pos="-0.2955 0 0.35" size="0.015 0.2825 0.35" rgba="0.5342 0.4204 0.2381 1"/>
      <geom name="ent13_right" type="box" pos="0.2955 0 0.35" size="0.015 0.2825 0.35" rgba="0.5342 0.4204 0.2381 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2805 0.2525 0.015" rgba="0.5342 0.4204 0.2381 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2805 0.2525 0.015" rgba="0.5342 0.4204 0.2381 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.3105 0.2825 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2975 0.35" size="0.3105 0.015 0.35" rgba="0.4541 0.3574 0.2024 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2505 0.2525 0.015" rgba="0.3739 0.2943 0.1667 1"/>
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
    <body name="ent15" mocap="true" pos="1.92 3.13 0.9435" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0385 0.0955 0.1435" rgba="0.7155 0.8256 0.8456 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0385 0.0955 0.1435" rgba="0.7155 0.8256 0.8456 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.45 0.567 0.434" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.0425 0.0285 0.014" rgba="0.98 0.6636 0.7769 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.0425 0.0285 0.014" rgba="0.98 0.6636 0.7769 1"/>
    </body>
    <body name="ent17" mocap="true" pos="3.006 2.45 0.931" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.1345 0.1345 0.011" rgba="0.617 0.2678 0.6324 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.1345 0.1345 0.011" rgba="0.617 0.2678 0.6324 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.3617 0.15 0.4735" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.0535 0.0535 0.0535" rgba="0.9474 0.98 0.8939 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.0535 0.0535 0.0535" rgba="0.9474 0.98 0.8939 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.38 1.9155 1.047" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.0405 0.0405 0.127" rgba="0.2089 0.4286 0.9259 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.0405 0.0405 0.127" rgba="0.2089 0.4286 0.9259 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.085 2.6255 1.269" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.149 0.025 0.199" rgba="0.3564 0.6723 0.9114 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.149 0.025 0.199" rgba="0.3564 0.6723 0.9114 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.45 0.15 0.47" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.05 0.05 0.05" rgba="0.98 0.98 0.98 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.05 0.05 0.05" rgba="0.98 0.98 0.98 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.5383 0.15 0.6335" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.071 0.071 0.2135" rgba="0.5607 0.1698 0.0755 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.071 0.071 0.2135" rgba="0.5607 0.1698 0.0755 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.38 2.45 0.929" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.113 0.113 0.009" rgba="0.596 0.3724 0.5657 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.113 0.113 0.009" rgba="0.596 0.3724 0.5657 1"/>
    </body>
    <body name="ent24" mocap="true" pos="3.006 2.9845 0.9745" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.1095 0.0655 0.0545" rgba="0.548 0.7485 0.8711 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.1095 0.0655 0.0545" rgba="0.548 0.7485 0.8711 1"/>
    </body>
    <body name="ent25" mocap="true" pos="3.006 1.9155 1.0815" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0645 0.0645 0.1615" rgba="0.2617 0.5675 0.3468 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0645 0.0645 0.1615" rgba="0.2617 0.5675 0.3468 1"/>
    </body>
    <body name="ent26" mocap="true" pos="1.55 2.695 0.8205" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.0515 0.036 0.0205" rgba="0.98 0.9081 0.1313 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.0515 0.036 0.0205" rgba="0.98 0.9081 0.1313 1"/>
    </body>
    <body name="ent27" mocap="true" pos="3.38 2.9845 0.972" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.1045 0.0625 0.052" rgba="0.5929 0.8052 0.8473 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.1045 0.0625 0.052" rgba="0.5929 0.8052 0.8473 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.3617 0.567 0.629" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0695 0.0695 0.209" rgba="0.4241 0.2251 0.0493 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0695 0.0695 0.209" rgba="0.4241 0.2251 0.0493 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2.5383 0.567 0.473" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.053 0.053 0.053" rgba="0.8918 0.9299 0.9033 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.053 0.053 0.053" rgba="0.8918 0.9299 0.9033 1"/>
    </body>
    <body name="ent30" mocap="true" pos="1.55 3.13 0.8215" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.054 0.038 0.0215" rgba="0.9046 0.8761 0.2034 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.054 0.038 0.0215" rgba="0.9046 0.8761 0.2034 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.12 1.715 0.1595" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.12 0.12 0.0095" rgba="0.6156 0.2862 0.545 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.12 0.12 0.0095" rgba="0.6156 0.2862 0.545 1"/>
    </body>
    <body name="ent32" mocap="true" pos="1.92 2.695 0.8205" euler="0 0 3.1416">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.051 0.036 0.0205" rgba="0.9579 0.8651 0.2099 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.051 0.036 0.0205" rgba="0.9579 0.8651 0.2099 1"/>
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
    <text name="lacma.seed" data="41"/>
    <text name="lacma.size" data="3.5 3.25"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=4"/>
    <text name="lacma.ent16" data="SoapBar on=ent00 spot=0"/>
    <text name="lacma.ent17" data="Cloth on=ent03 spot=0"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent00 spot=4"/>
    <text name="lacma.ent19" data="SprayBottle on=ent03 spot=4"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=2"/>
    <text name="lacma.ent21" data="ToiletPaper on=ent00 spot=3"/>
    <text name="lacma.ent22" data="Plunger on=ent00 spot=5"/>
    <text name="lacma.ent23" data="Cloth on=ent03 spot=3"/>
    <text name="lacma.ent24" data="TissueBox on=ent03 spot=2"/>
    <text name="lacma.ent25" data="ScrubBrush on=ent03 spot=1"/>
    <text name="lacma.ent26" data="DishSponge on=ent01 spot=0"/>
    <text name="lacma.ent27" data="TissueBox on=ent03 spot=5"/>
    <text name="lacma.ent28" data="Plunger on=ent00 spot=1"/>
    <text name="lacma.ent29" data="ToiletPaper on=ent00 spot=2"/>
    <text name="lacma.ent30" data="DishSponge on=ent01 spot=3"/>
    <text name="lacma.ent31" data="Cloth on=ent02 spot=4"/>
    <text name="lacma.ent32" data="DishSponge on=ent01 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="0.5 2.75 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
