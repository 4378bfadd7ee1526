<mujoco model="kitchen_047">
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
    <light name="sun" directional="true" pos="2.125 2 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.125 2 0" size="0 0 0.05" rgba="0.7425 0.7025 0.6622 1"/>
    <geom name="wall_s" type="box" pos="2.125 -0.05 1.3" size="2.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.8666 0.7882 0.7515 1"/>
    <geom name="wall_n" type="box" pos="2.125 4.05 1.3" size="2.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.8666 0.7882 0.7515 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2 1.3" size="0.05 2 1.3" contype="0" conaffinity="1" rgba="0.8666 0.7882 0.7515 1"/>
    <geom name="wall_e" type="box" pos="4.3 2 1.3" size="0.05 2 1.3" contype="0" conaffinity="1" rgba="0.8666 0.7882 0.7515 1"/>
    <geom name="ceiling" type="box" pos="2.125 2 2.65" size="2.225 2.1 0.05" group="1" rgba="0.9099 0.8277 0.7891 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.921 2.55 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="1.3485 0.329 0.44" rgba="0.7331 0.6996 0.779 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="1.3485 0.329 0.02" rgba="0.5865 0.5597 0.6232 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="1.3485 0.329 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.2775 2.9 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.403 0.2775 0.4" rgba="0.9204 0.8066 0.878 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2175 0.46" size="0.403 0.06 0.46" rgba="0.7363 0.6453 0.7024 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.403 0.2775 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.2 3.6505 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.451 0.3495 0.45" rgba="0.209 0.1436 0.1621 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.421 0.3195 0.01" rgba="0.1672 0.1149 0.1297 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.451 0.3495 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="1.9 0.2715 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.557 0.2715 0.44" rgba="0.7227 0.7767 0.6984 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.557 0.2715 0.02" rgba="0.5782 0.6213 0.5587 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.557 0.2715 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.05 1.8 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.6925 0.445 0.025" rgba="0.5694 0.3805 0.2049 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.4155 0.267 0.355" rgba="0.4555 0.3044 0.1639 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.6925 0.445 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="3.35 0.1835 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1835 0.1835 0.26" rgba="0.3745 0.3954 0.231 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1651 0.1651 0.015" rgba="0.2996 0.3164 0.1848 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1835 0.1835 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.197 1.35 0" euler="0 0 -1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.506 0.197 0.58" rgba="0.6517 0.4938 0.4492 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.506 0.197 0.02" rgba="0.5213 0.395 0.3594 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.506 0.197 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3 3.683 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.302 0.9" size="0.3525 0.015 0.9" rgba="0.8509 0.9774 0.98 1"/>
      <geom name="ent10_left" type="box" pos="-0.3375 0 0.9" size="0.015 0.317 0.9" rgba="0.8509 0.9774 0.98 1"/>
      <geom name="ent10_right" type="box" pos="0.3375 0 0.9" size="0.015 0.317 0.9" rgba="0.8509 0.9774 0.98 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.3225 0.287 0.015" rgba="0.8509 0.9774 0.98 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.3225 0.287 0.015" rgba="0.8509 0.9774 0.98 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.3525 0.317 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3525 0.317 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="43.19" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3525 0.015 0.9" size="0.3525 0.015 0.9" rgba="0.7233 0.8308 0.833 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="4.049 3.6025 0.92" euler="0 0 1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.186 0.16" size="0.276 0.015 0.16" rgba="0.0952 0.1131 0.1386 1"/>
      <geom name="ent11_left" type="box" pos="-0.261 0 0.16" size="0.015 0.201 0.16" rgba="0.0952 0.1131 0.1386 1"/>
      <geom name="ent11_right" type="box" pos="0.261 0 0.16" size="0.015 0.201 0.16" rgba="0.0952 0.1131 0.1386 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.246 0.171 0.015" rgba="0.0952 0.1131 0.1386 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.246 0.171 0.015" rgba="0.0952 0.1131 0.1386 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.276 0.201 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.276 0.201 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.98" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.276 0.015 0.16" size="0.276 0.015 0.16" rgba="0.0809 0.0961 0.1178 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="4.006 0.85 0" euler="0 0 1.5708">
      <geom name="ent12_back" type="box" pos="0 -0.229 0.425" size="0.293 0.015 0.425" rgba="0.5483 0.4691 0.4391 1"/>
      <geom name="ent12_left" type="box" pos="-0.278 0 0.425" size="0.015 0.244 0.425" rgba="0.5483 0.4691 0.4391 1"/>
      <geom name="ent12_right" type="box" pos="0.278 0 0.425" size="0.015 0.244 0.425" rgba="0.5483 0.4691 0.4391 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.263 0.214 0.015" rgba="0.5483 0.4691 0.4391 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.263 0.214 0.015" rgba="0.5483 0.4691 0.4391 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.293 0.244 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.293 0.244 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="42.23" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.293 0.015 0.425" size="0.293 0.015 0.425" rgba="0.466 0.3987 0.3733 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="0.7 0.2685 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.2535 0.35" size="0.295 0.015 0.35" rgba="0.6122 0.401 0.3432 1"/>
      <geom name="ent13_left" type="box" pos="-0.28 0 0.35" size="0.015 0.2685 0.35" rgba="0.6122 0.401 0.3432 1"/>
      <geom name="ent13_right" type="box" pos="0.28 0 0.35" size="0.015 0.2685 0.35" rgba="0.6122 0.401 0.3432 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.265 0.2385 0.015" rgba="0.6122 0.401 0.3432 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.265 0.2385 0.015" rgba="0.6122 0.401 0.3432 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.295 0.2685 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2835 0.35" size="0.295 0.015 0.35" rgba="0.5203 0.3408 0.2917 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.235 0.2385 0.015" rgba="0.4285 0.2807 0.2403 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="2.2 3.7275 0" euler="0 0 3.1416">
      <geom name="ent14_back" type="box" pos="0 -0.2575 0.35" size="0.2995 0.015 0.35" rgba="0.5756 0.4231 0.3143 1"/>
      <geom name="ent14_left" type="box" pos="-0.2845 0 0.35" size="0.015 0.2725 0.35" rgba="0.5756 0.4231 0.3143 1"/>
      <geom name="ent14_right" type="box" pos="0.2845 0 0.35" size="0.015 0.2725 0.35" rgba="0.5756 0.4231 0.3143 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.2695 0.2425 0.015" rgba="0.5756 0.4231 0.3143 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.2695 0.2425 0.015" rgba="0.5756 0.4231 0.3143 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.2995 0.2725 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.2875 0.35" size="0.2995 0.015 0.35" rgba="0.4893 0.3597 0.2672 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.2395 0.2425 0.015" rgba="0.4029 0.2962 0.22 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="0.2287 2.9 0.9555" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0415 0.1035 0.1555" rgba="0.82 0.7549 0.8552 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0415 0.1035 0.1555" rgba="0.82 0.7549 0.8552 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.5117 1.5775 0.802" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.042 0.042 0.042" rgba="0.8089 0.0752 0.0923 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.042 0.042 0.042" rgba="0.8089 0.0752 0.0923 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.5287 0.4072 0.955" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.0905 0.0905 0.035" rgba="0.2228 0.5321 0.7773 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.0905 0.0905 0.035" rgba="0.2228 0.5321 0.7773 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.899 0.6747 0.0855" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0505 0.0505 0.0555" rgba="0.8264 0.8412 0.8127 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0505 0.0505 0.0555" rgba="0.8264 0.8412 0.8127 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.0985 1.0127 1.21" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.1485 0.02 0.01" rgba="0.7695 0.6204 0.7659 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.1485 0.02 0.01" rgba="0.7695 0.6204 0.7659 1"/>
    </body>
    <body name="ent20" mocap="true" pos="2.05 1.5775 0.7975" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0535 0.0375 0.0375" rgba="0.5726 0.4582 0.2223 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0535 0.0375 0.0375" rgba="0.5726 0.4582 0.2223 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.921 1.4263 0.934" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.1155 0.1155 0.014" rgba="0.9672 0.878 0.8742 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.1155 0.1155 0.014" rgba="0.9672 0.878 0.8742 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.2955 1.35 1.23" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.025 0.025 0.03" rgba="0.98 0.8892 0.8334 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.025 0.025 0.03" rgba="0.98 0.8892 0.8334 1"/>
    </body>
    <body name="ent23" mocap="true" pos="1.5883 1.5775 0.7705" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.1595 0.021 0.0105" rgba="0.6213 0.761 0.7586 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.1595 0.021 0.0105" rgba="0.6213 0.761 0.7586 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.9 0.1358 1.0725" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0405 0.0405 0.1525" rgba="0.2247 0.3466 0.2283 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0405 0.0405 0.1525" rgba="0.2247 0.3466 0.2283 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.5117 2.0225 0.7695" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0795 0.0185 0.0095" rgba="0.6915 0.6803 0.7442 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0795 0.0185 0.0095" rgba="0.6915 0.6803 0.7442 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.215 3.5395 0.894" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.044 0.044 0.044" rgba="0.7732 0.091 0.0892 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.044 0.044 0.044" rgba="0.7732 0.091 0.0892 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.2713 0.1358 0.9405" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.0515 0.036 0.0205" rgba="0.931 0.7983 0.2264 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.0515 0.036 0.0205" rgba="0.931 0.7983 0.2264 1"/>
    </body>
    <body name="ent28" mocap="true" pos="1.5287 0.1358 1.026" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.096 0.077 0.106" rgba="0.5685 0.6143 0.6387 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.096 0.077 0.106" rgba="0.5685 0.6143 0.6387 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2.785 3.8265 0.8825" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.037 0.037 0.0325" rgba="0.9299 0.1525 0.0294 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.0325" rgba="0.9299 0.1525 0.0294 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.0985 1.6873 1.2355" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.091 0.091 0.0355" rgba="0.2319 0.574 0.8684 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.091 0.091 0.0355" rgba="0.2319 0.574 0.8684 1"/>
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
    <text name="lacma.seed" data="47"/>
    <text name="lacma.size" data="4.25 4"/>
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
    <text name="lacma.ent15" data="Faucet on=ent01 spot=3"/>
    <text name="lacma.ent16" data="Apple on=ent04 spot=5"/>
    <text name="lacma.ent17" data="Bowl on=ent03 spot=1"/>
    <text name="lacma.ent18" data="Mug on=ent12 spot=1"/>
    <text name="lacma.ent19" data="Knife on=ent06 spot=5"/>
    <text name="lacma.ent20" data="Potato on=ent04 spot=3"/>
    <text name="lacma.ent21" data="Plate on=ent00 spot=4"/>
    <text name="lacma.ent22" data="Egg on=ent06 spot=0"/>
    <text name="lacma.ent23" data="Knife on=ent04 spot=4"/>
    <text name="lacma.ent24" data="WineBottle on=ent03 spot=3"/>
    <text name="lacma.ent25" data="Spoon on=ent04 spot=2"/>
    <text name="lacma.ent26" data="Apple on=ent10 spot=1"/>
    <text name="lacma.ent27" data="DishSponge on=ent03 spot=5"/>
    <text name="lacma.ent28" data="Kettle on=ent03 spot=4"/>
    <text name="lacma.ent29" data="Tomato on=ent10 spot=5"/>
    <text name="lacma.ent30" data="Bowl on=ent06 spot=4"/>
  </custom>
  <keyframe>
    <key name="start" qpos="3 2.75 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
