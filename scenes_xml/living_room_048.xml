<mujoco model="living_room_048">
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
    <light name="sun" directional="true" pos="3.375 2.625 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.375 2.625 0" size="0 0 0.05" rgba="0.54 0.4515 0.2654 1"/>
    <geom name="wall_s" type="box" pos="3.375 -0.05 1.3" size="3.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.8149 0.8119 0.7534 1"/>
    <geom name="wall_n" type="box" pos="3.375 5.3 1.3" size="3.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.8149 0.8119 0.7534 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.625 1.3" size="0.05 2.625 1.3" contype="0" conaffinity="1" rgba="0.8149 0.8119 0.7534 1"/>
    <geom name="wall_e" type="box" pos="6.8 2.625 1.3" size="0.05 2.625 1.3" contype="0" conaffinity="1" rgba="0.8149 0.8119 0.7534 1"/>
    <geom name="ceiling" type="box" pos="3.375 2.625 2.65" size="3.475 2.725 0.05" group="1" rgba="0.8556 0.8525 0.7911 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="4.65 4.7915 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="1.0185 0.3585 0.225" rgba="0.3027 0.3266 0.6345 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.3585 0.4" size="1.0185 0.1 0.4" rgba="0.2421 0.2612 0.5076 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="1.0185 0.4585 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="6.514 4.35 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.7345 0.236 0.255" rgba="0.2325 0.2605 0.2752 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.7345 0.236 0.02" rgba="0.186 0.2084 0.2202 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.7345 0.236 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.15 2.6 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.546 0.3275 0.025" rgba="0.4649 0.3713 0.1644 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.3276 0.1965 0.2" rgba="0.3719 0.2971 0.1315 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.546 0.3275 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.235 1.5 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.235 0.235 0.025" rgba="0.5788 0.4767 0.2751 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.141 0.141 0.275" rgba="0.463 0.3814 0.2201 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.235 0.235 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.25 4.8325 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0.1 0.225" size="0.4175 0.3175 0.225" rgba="0.564 0.3464 0.352 1"/>
      <geom name="ent04_v1" type="box" pos="0 -0.3175 0.4" size="0.4175 0.1 0.4" rgba="0.4512 0.2772 0.2816 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.4" size="0.4175 0.4175 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="6.5505 1.7 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.58" size="0.5125 0.1995 0.58" rgba="0.6708 0.5493 0.4221 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.18" size="0.5125 0.1995 0.02" rgba="0.5366 0.4394 0.3377 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.6" size="0.5125 0.1995 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.55 0.1525 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.26" size="0.1525 0.1525 0.26" rgba="0.312 0.3031 0.3589 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.535" size="0.1373 0.1373 0.015" rgba="0.2496 0.2425 0.2871 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.275" size="0.1525 0.1525 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="4.85 2.05 0" euler="0 0 0">
      <geom name="ent07_v0" type="box" pos="0 0 0.19" size="0.2915 0.2915 0.19" rgba="0.5622 0.339 0.5419 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.4" size="0.2915 0.2915 0.02" rgba="0.4498 0.2712 0.4335 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.21" size="0.2915 0.2915 0.21" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.233 2.75 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.218 0.425" size="0.2795 0.015 0.425" rgba="0.5657 0.4497 0.4361 1"/>
      <geom name="ent10_left" type="box" pos="-0.2645 0 0.425" size="0.015 0.233 0.425" rgba="0.5657 0.4497 0.4361 1"/>
      <geom name="ent10_right" type="box" pos="0.2645 0 0.425" size="0.015 0.233 0.425" rgba="0.5657 0.4497 0.4361 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2495 0.203 0.015" rgba="0.5657 0.4497 0.4361 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2495 0.203 0.015" rgba="0.5657 0.4497 0.4361 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.2795 0.233 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2795 0.233 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.03" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2795 0.015 0.425" size="0.2795 0.015 0.425" rgba="0.4809 0.3823 0.3707 1" mass="1"/>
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
    <body name="ent13" pos="3.9 0.272 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.257 0.35" size="0.2995 0.015 0.35" rgba="0.5443 0.3937 0.3246 1"/>
      <geom name="ent13_left" type="box" pos="-0.2845 0 0.35" size="0.015 0.272 0.35" rgba="0.5443 0.3937 0.3246 1"/>
      <geom name="ent13_right" type="box" pos="0.2845 0 0.35" size="0.015 0.272 0.35" rgba="0.5443 0.3937 0.3246 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2695 0.242 0.015" rgba="0.5443 0.3937 0.3246 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2695 0.242 0.015" rgba="0.5443 0.3937 0.3246 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2995 0.272 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.287 0.35" size="0.2995 0.015 0.35" rgba="0.4626 0.3346 0.2759 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2395 0.242 0.015" rgba="0.381 0.2756 0.2272 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="6.506 0.244 0.7945" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.174 0.174 0.7945" rgba="0.8671 0.8209 0.6286 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.174 0.174 0.7945" rgba="0.8671 0.8209 0.6286 1"/>
    </body>
    <body name="ent16" mocap="true" pos="4.65 4.5123 0.5845" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.188 0.161 0.1345" rgba="0.7855 0.5379 0.3672 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.188 0.161 0.1345" rgba="0.7855 0.5379 0.3672 1"/>
    </body>
    <body name="ent17" mocap="true" pos="3.971 4.5123 0.463" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.026 0.0945 0.013" rgba="0.0486 0.1918 0.1391 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.026 0.0945 0.013" rgba="0.0486 0.1918 0.1391 1"/>
    </body>
    <body name="ent18" mocap="true" pos="6.514 4.7172 0.56" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.036 0.0205 0.01" rgba="0.7801 0.8217 0.3685 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.036 0.0205 0.01" rgba="0.7801 0.8217 0.3685 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.15 2.7637 0.455" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.044 0.0285 0.005" rgba="0.2625 0.4389 0.8127 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.044 0.0285 0.005" rgba="0.2625 0.4389 0.8127 1"/>
    </body>
    <body name="ent20" mocap="true" pos="1.786 2.4363 0.589" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0695 0.0695 0.139" rgba="0.3033 0.6557 0.6118 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0695 0.0695 0.139" rgba="0.3033 0.6557 0.6118 1"/>
    </body>
    <body name="ent21" mocap="true" pos="6.4508 1.7 1.205" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.0835 0.005 0.005" rgba="0.98 0.7549 0.1752 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.0835 0.005 0.005" rgba="0.98 0.7549 0.1752 1"/>
    </body>
    <body name="ent22" mocap="true" pos="6.6502 2.0417 1.235" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0905 0.0905 0.035" rgba="0.2745 0.4757 0.7716 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0905 0.0905 0.035" rgba="0.2745 0.4757 0.7716 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.0783 1.3825 0.6075" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0255 0.0255 0.0075" rgba="0.6772 0.5374 0.1705 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0255 0.0255 0.0075" rgba="0.6772 0.5374 0.1705 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.25 4.5738 0.463" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.026 0.094 0.013" rgba="0.0696 0.1645 0.1325 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.026 0.094 0.013" rgba="0.0696 0.1645 0.1325 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.514 2.7637 0.458" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0425 0.08 0.008" rgba="0.0944 0.1395 0.0971 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0425 0.08 0.008" rgba="0.0944 0.1395 0.0971 1"/>
    </body>
    <body name="ent26" mocap="true" pos="6.514 3.7379 0.557" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0235 0.0235 0.007" rgba="0.6338 0.5342 0.1751 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0235 0.0235 0.007" rgba="0.6338 0.5342 0.1751 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.0783 1.6175 0.7205" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.0575 0.0575 0.1205" rgba="0.7007 0.7359 0.6411 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.0575 0.0575 0.1205" rgba="0.7007 0.7359 0.6411 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.514 2.4363 0.461" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.038 0.0215 0.011" rgba="0.8813 0.778 0.3433 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.038 0.0215 0.011" rgba="0.8813 0.778 0.3433 1"/>
    </body>
    <body name="ent29" mocap="true" pos="6.514 4.2276 0.557" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.036 0.0675 0.007" rgba="0.0253 0.1253 0.1177 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.036 0.0675 0.007" rgba="0.0253 0.1253 0.1177 1"/>
    </body>
    <body name="ent30" mocap="true" pos="6.6502 1.7 1.251" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.046 0.046 0.051" rgba="0.945 0.8262 0.8587 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.046 0.046 0.051" rgba="0.945 0.8262 0.8587 1"/>
    </body>
    <body name="ent31" mocap="true" pos="2.15 2.4363 0.4575" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.039 0.0725 0.0075" rgba="0.0841 0.1467 0.1325 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.039 0.0725 0.0075" rgba="0.0841 0.1467 0.1325 1"/>
    </body>
    <body name="ent32" mocap="true" pos="1.786 2.7637 0.5645" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.16 0.137 0.1145" rgba="0.7629 0.5217 0.3747 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.16 0.137 0.1145" rgba="0.7629 0.5217 0.3747 1"/>
    </body>
    <body name="ent33" mocap="true" pos="0.235 1.6175 0.6465" euler="0 0 -1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.093 0.0555 0.0465" rgba="0.5805 0.7937 0.7926 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.093 0.0555 0.0465" rgba="0.5805 0.7937 0.7926 1"/>
    </body>
    <body name="ent34" mocap="true" pos="6.6502 1.3583 1.2075" euler="0 0 1.5708">
      <geom name="ent34_box" type="box" pos="0 0 -50" size="0.025 0.025 0.0075" rgba="0.7405 0.5864 0.135 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 0" size="0.025 0.025 0.0075" rgba="0.7405 0.5864 0.135 1"/>
    </body>
    <body name="ent35" mocap="true" pos="0.3917 1.6175 0.6575" euler="0 0 -1.5708">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.052 0.052 0.0575" rgba="0.8784 0.9391 0.8226 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.052 0.052 0.0575" rgba="0.8784 0.9391 0.8226 1"/>
    </body>
    <body name="ent36" mocap="true" pos="5.329 4.5123 0.508" euler="0 0 3.1416">
      <geom name="ent36_box" type="box" pos="0 0 -50" size="0.218 0.1695 0.058" rgba="0.9673 0.7884 0.6028 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 0" size="0.218 0.1695 0.058" rgba="0.9673 0.7884 0.6028 1"/>
    </body>
    <body name="ent37" mocap="true" pos="6.4508 2.0417 1.207" euler="0 0 1.5708">
      <geom name="ent37_box" type="box" pos="0 0 -50" size="0.024 0.024 0.007" rgba="0.7514 0.5415 0.1415 1"/>
      <geom name="ent37_ell" type="ellipsoid" pos="0 0 0" size="0.024 0.024 0.007" rgba="0.7514 0.5415 0.1415 1"/>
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
    <text name="lacma.seed" data="48"/>
    <text name="lacma.size" data="6.75 5.25"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="ArmChair"/>
    <text name="lacma.ent05" data="Shelf"/>
    <text name="lacma.ent06" data="GarbageCan"/>
    <text name="lacma.ent07" data="Ottoman"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent00 spot=0"/>
    <text name="lacma.ent17" data="RemoteControl on=ent00 spot=2"/>
    <text name="lacma.ent18" data="KeyChain on=ent01 spot=3"/>
    <text name="lacma.ent19" data="CreditCard on=ent02 spot=0"/>
    <text name="lacma.ent20" data="Vase on=ent02 spot=4"/>
    <text name="lacma.ent21" data="Pencil on=ent05 spot=0"/>
    <text name="lacma.ent22" data="Bowl on=ent05 spot=5"/>
    <text name="lacma.ent23" data="Watch on=ent03 spot=5"/>
    <text name="lacma.ent24" data="RemoteControl on=ent04 spot=0"/>
    <text name="lacma.ent25" data="CellPhone on=ent02 spot=2"/>
    <text name="lacma.ent26" data="Watch on=ent01 spot=4"/>
    <text name="lacma.ent27" data="Statue on=ent03 spot=4"/>
    <text name="lacma.ent28" data="KeyChain on=ent02 spot=5"/>
    <text name="lacma.ent29" data="CellPhone on=ent01 spot=0"/>
    <text name="lacma.ent30" data="Mug on=ent05 spot=3"/>
    <text name="lacma.ent31" data="CellPhone on=ent02 spot=3"/>
    <text name="lacma.ent32" data="Box on=ent02 spot=1"/>
    <text name="lacma.ent33" data="TissueBox on=ent03 spot=2"/>
    <text name="lacma.ent34" data="Watch on=ent05 spot=4"/>
    <text name="lacma.ent35" data="Mug on=ent03 spot=0"/>
    <text name="lacma.ent36" data="Pillow on=ent00 spot=1"/>
    <text name="lacma.ent37" data="Watch on=ent05 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2 1.25 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
