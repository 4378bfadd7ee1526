<mujoco model="kitchen_003">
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
    <light name="sun" directional="true" pos="2.375 2.875 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.375 2.875 0" size="0 0 0.05" rgba="0.7246 0.6443 0.5847 1"/>
    <geom name="wall_s" type="box" pos="2.375 -0.05 1.3" size="2.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.8302 0.8528 0.8581 1"/>
    <geom name="wall_n" type="box" pos="2.375 5.8 1.3" size="2.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.8302 0.8528 0.8581 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.875 1.3" size="0.05 2.875 1.3" contype="0" conaffinity="1" rgba="0.8302 0.8528 0.8581 1"/>
    <geom name="wall_e" type="box" pos="4.8 2.875 1.3" size="0.05 2.875 1.3" contype="0" conaffinity="1" rgba="0.8302 0.8528 0.8581 1"/>
    <geom name="ceiling" type="box" pos="2.375 2.875 2.65" size="2.475 2.975 0.05" group="1" rgba="0.8717 0.8954 0.901 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="4.463 1.5 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="0.618 0.287 0.44" rgba="0.7801 0.7373 0.7486 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="0.618 0.287 0.02" rgba="0.6241 0.5899 0.5989 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="0.618 0.287 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.28 3 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4065 0.28 0.4" rgba="0.7754 0.7988 0.9378 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.22 0.46" size="0.4065 0.06 0.46" rgba="0.6203 0.6391 0.7502 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4065 0.28 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.75 0.2815 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.363 0.2815 0.45" rgba="0.1708 0.2763 0.1951 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.333 0.2515 0.01" rgba="0.1366 0.221 0.1561 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.363 0.2815 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="1.5 5.397 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.179 0.353 0.44" rgba="0.8507 0.8196 0.6439 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.179 0.353 0.02" rgba="0.6806 0.6557 0.5151 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.179 0.353 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.2 3.25 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.7515 0.483 0.025" rgba="0.6267 0.3901 0.2343 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.4509 0.2898 0.355" rgba="0.5013 0.3121 0.1874 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.7515 0.483 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.192 1.05 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.192 0.192 0.26" rgba="0.3211 0.3769 0.3157 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1728 0.1728 0.015" rgba="0.2569 0.3015 0.2526 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.192 0.192 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="3.75 0.1625 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.418 0.1625 0.58" rgba="0.6792 0.5337 0.422 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.418 0.1625 0.02" rgba="0.5433 0.4269 0.3376 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.418 0.1625 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="2.85 0.345 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.33 0.9" size="0.3835 0.015 0.9" rgba="0.9388 0.8953 0.9497 1"/>
      <geom name="ent10_left" type="box" pos="-0.3685 0 0.9" size="0.015 0.345 0.9" rgba="0.9388 0.8953 0.9497 1"/>
      <geom name="ent10_right" type="box" pos="0.3685 0 0.9" size="0.015 0.345 0.9" rgba="0.9388 0.8953 0.9497 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.3535 0.315 0.015" rgba="0.9388 0.8953 0.9497 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.3535 0.315 0.015" rgba="0.9388 0.8953 0.9497 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.3835 0.345 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3835 0.345 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="43.75" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3835 0.015 0.9" size="0.3835 0.015 0.9" rgba="0.798 0.761 0.8073 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="0.5985 5.563 0.92" euler="0 0 3.1416">
      <geom name="ent11_back" type="box" pos="0 -0.172 0.16" size="0.2575 0.015 0.16" rgba="0.0826 0.0778 0.1124 1"/>
      <geom name="ent11_left" type="box" pos="-0.2425 0 0.16" size="0.015 0.187 0.16" rgba="0.0826 0.0778 0.1124 1"/>
      <geom name="ent11_right" type="box" pos="0.2425 0 0.16" size="0.015 0.187 0.16" rgba="0.0826 0.0778 0.1124 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.2275 0.157 0.015" rgba="0.0826 0.0778 0.1124 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2275 0.157 0.015" rgba="0.0826 0.0778 0.1124 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.2575 0.187 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2575 0.187 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.73" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2575 0.015 0.16" size="0.2575 0.015 0.16" rgba="0.0702 0.0661 0.0955 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="4.465 4.9 0" euler="0 0 1.5708">
      <geom name="ent12_back" type="box" pos="0 -0.27 0.425" size="0.342 0.015 0.425" rgba="0.6202 0.5034 0.3507 1"/>
      <geom name="ent12_left" type="box" pos="-0.327 0 0.425" size="0.015 0.285 0.425" rgba="0.6202 0.5034 0.3507 1"/>
      <geom name="ent12_right" type="box" pos="0.327 0 0.425" size="0.015 0.285 0.425" rgba="0.6202 0.5034 0.3507 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.312 0.255 0.015" rgba="0.6202 0.5034 0.3507 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.312 0.255 0.015" rgba="0.6202 0.5034 0.3507 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.342 0.285 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.342 0.285 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="43.01" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.342 0.015 0.425" size="0.342 0.015 0.425" rgba="0.5272 0.4278 0.2981 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="4.4925 3.6 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2425 0.35" size="0.2835 0.015 0.35" rgba="0.4868 0.4036 0.3394 1"/>
      <geom name="ent13_left" type="box" pos="-0.2685 0 0.35" size="0.015 0.2575 0.35" rgba="0.4868 0.4036 0.3394 1"/>
      <geom name="ent13_right" type="box" pos="0.2685 0 0.35" size="0.015 0.2575 0.35" rgba="0.4868 0.4036 0.3394 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2535 0.2275 0.015" rgba="0.4868 0.4036 0.3394 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2535 0.2275 0.015" rgba="0.4868 0.4036 0.3394 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2835 0.2575 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2725 0.35" size="0.2835 0.015 0.35" rgba="0.4138 0.3431 0.2885 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2235 0.2275 0.015" rgba="0.3408 0.2825 0.2376 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="0.2825 4.25 0" euler="0 0 -1.5708">
      <geom name="ent14_back" type="box" pos="0 -0.2675 0.35" size="0.3105 0.015 0.35" rgba="0.4961 0.4852 0.259 1"/>
      <geom name="ent14_left" type="box" pos="-0.2955 0 0.35" size="0.015 0.2825 0.35" rgba="0.4961 0.4852 0.259 1"/>
      <geom name="ent14_right" type="box" pos="0.2955 0 0.35" size="0.015 0.2825 0.35" rgba="0.4961 0.4852 0.259 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.2805 0.2525 0.015" rgba="0.4961 0.4852 0.259 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.2805 0.2525 0.015" rgba="0.4961 0.4852 0.259 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.3105 0.2825 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.2975 0.35" size="0.3105 0.015 0.35" rgba="0.4217 0.4124 0.2201 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.2505 0.2525 0.015" rgba="0.3473 0.3396 0.1813 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="0.23 2.729 0.9635" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0435 0.109 0.1635" rgba="0.757 0.7988 0.8572 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0435 0.109 0.1635" rgba="0.757 0.7988 0.8572 1"/>
    </body>
    <body name="ent16" mocap="true" pos="4.3195 1.088 0.9595" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.0395 0.0395 0.0395" rgba="0.8101 0.175 0.097 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.0395 0.0395 0.0395" rgba="0.8101 0.175 0.097 1"/>
    </body>
    <body name="ent17" mocap="true" pos="4.6065 1.912 0.955" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.09 0.09 0.035" rgba="0.3537 0.5455 0.9043 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.09 0.09 0.035" rgba="0.3537 0.5455 0.9043 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.0895 5.397 0.9705" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0455 0.0455 0.0505" rgba="0.9046 0.9723 0.7989 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0455 0.0455 0.0505" rgba="0.9046 0.9723 0.7989 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.4415 3.25 0.7705" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.158 0.021 0.0105" rgba="0.663 0.7123 0.7828 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.158 0.021 0.0105" rgba="0.663 0.7123 0.7828 1"/>
    </body>
    <body name="ent20" mocap="true" pos="4.0287 0.0813 1.232" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0455 0.032 0.032" rgba="0.6234 0.4719 0.2677 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0455 0.032 0.032" rgba="0.6234 0.4719 0.2677 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.4415 2.749 0.774" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.1185 0.1185 0.014" rgba="0.9164 0.935 0.9576 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.1185 0.1185 0.014" rgba="0.9164 0.935 0.9576 1"/>
    </body>
    <body name="ent22" mocap="true" pos="4.0287 0.2437 1.2305" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0255 0.0255 0.0305" rgba="0.8835 0.9492 0.7902 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0255 0.0255 0.0305" rgba="0.8835 0.9492 0.7902 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.85 0.5025 0.8815" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0265 0.0265 0.0315" rgba="0.8701 0.9467 0.9223 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0265 0.0265 0.0315" rgba="0.8701 0.9467 0.9223 1"/>
    </body>
    <body name="ent24" mocap="true" pos="4.3195 1.912 0.9355" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.1295 0.1295 0.0155" rgba="0.9341 0.8996 0.9063 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.1295 0.1295 0.0155" rgba="0.9341 0.8996 0.9063 1"/>
    </body>
    <body name="ent25" mocap="true" pos="4.6065 1.5 0.958" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.038 0.038 0.038" rgba="0.7678 0.033 0.0867 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.038 0.038 0.038" rgba="0.7678 0.033 0.0867 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.4713 0.2437 1.251" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.046 0.046 0.051" rgba="0.9575 0.9241 0.7753 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.046 0.046 0.051" rgba="0.9575 0.9241 0.7753 1"/>
    </body>
    <body name="ent27" mocap="true" pos="4.3195 1.5 0.9935" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.084 0.084 0.0735" rgba="0.3795 0.8037 0.2567 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.084 0.084 0.0735" rgba="0.3795 0.8037 0.2567 1"/>
    </body>
    <body name="ent28" mocap="true" pos="3.75 0.2437 1.2425" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0425 0.0425 0.0425" rgba="0.8212 0.1353 0.103 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0425 0.0425 0.0425" rgba="0.8212 0.1353 0.103 1"/>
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
    <text name="lacma.room_type" data="kitchen"/>
    <text name="lacma.seed" data="3"/>
    <text name="lacma.size" data="4.75 5.75"/>
    <text name="lacma.ent00" data="CounterTop"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="StoveBurner"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="DiningTable"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="Shelf"/>
    <text name="lacma.ent10" data="Fridge"/>
    <text name="lacma.ent11" data="Microwave"/>
    <text name="lacma.ent12" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=5"/>
    <text name="lacma.ent16" data="Apple on=ent00 spot=1"/>
    <text name="lacma.ent17" data="Bowl on=ent00 spot=5"/>
    <text name="lacma.ent18" data="Mug on=ent03 spot=2"/>
    <text name="lacma.ent19" data="Knife on=ent04 spot=3"/>
    <text name="lacma.ent20" data="Potato on=ent06 spot=5"/>
    <text name="lacma.ent21" data="Plate on=ent04 spot=4"/>
    <text name="lacma.ent22" data="Egg on=ent06 spot=2"/>
    <text name="lacma.ent23" data="Egg on=ent10 spot=0"/>
    <text name="lacma.ent24" data="Plate on=ent00 spot=2"/>
    <text name="lacma.ent25" data="Apple on=ent00 spot=3"/>
    <text name="lacma.ent26" data="Mug on=ent06 spot=1"/>
    <text name="lacma.ent27" data="Lettuce on=ent00 spot=0"/>
    <text name="lacma.ent28" data="Apple on=ent06 spot=0"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.75 1.75 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
