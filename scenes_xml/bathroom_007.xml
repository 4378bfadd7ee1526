<mujoco model="bathroom_007">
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
    <light name="sun" directional="true" pos="2 1.5 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2 1.5 0" size="0 0 0.05" rgba="0.8144 0.8277 0.8175 1"/>
    <geom name="wall_s" type="box" pos="2 -0.05 1.3" size="2.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8246 0.7919 0.7409 1"/>
    <geom name="wall_n" type="box" pos="2 3.05 1.3" size="2.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8246 0.7919 0.7409 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.5 1.3" size="0.05 1.5 1.3" contype="0" conaffinity="1" rgba="0.8246 0.7919 0.7409 1"/>
    <geom name="wall_e" type="box" pos="4.05 1.5 1.3" size="0.05 1.5 1.3" contype="0" conaffinity="1" rgba="0.8246 0.7919 0.7409 1"/>
    <geom name="ceiling" type="box" pos="2 1.5 2.65" size="2.1 1.6 0.05" group="1" rgba="0.8658 0.8314 0.778 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.3845 0.8 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1482 0.2845 0.21" rgba="0.8711 0.98 0.9587 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.2845 0.375" size="0.247 0.1 0.375" rgba="0.6969 0.784 0.7669 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.247 0.3845 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="2.55 0.287 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4165 0.287 0.4" rgba="0.8396 0.8401 0.8597 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.227 0.46" size="0.4165 0.06 0.46" rgba="0.6717 0.6721 0.6878 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4165 0.287 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.3425 2.1 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.685 0.3425 0.075" rgba="0.888 0.8666 0.98 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.2925 0.275" size="0.685 0.05 0.275" rgba="0.7104 0.6933 0.784 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.685 0.3425 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="1.75 2.7005 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.844 0.2995 0.44" rgba="0.7115 0.7392 0.6552 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.844 0.2995 0.02" rgba="0.5692 0.5914 0.5241 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.844 0.2995 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.8415 0.8 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1585 0.1585 0.26" rgba="0.2225 0.3118 0.273 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1426 0.1426 0.015" rgba="0.178 0.2495 0.2184 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1585 0.1585 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.8 0.069 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 -0.049 0.85" size="0.23 0.02 0.25" rgba="0.6741 0.6531 0.6752 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.23 0.069 0.02" rgba="0.5393 0.5225 0.5401 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.23 0.069 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="3.8235 2.15 0" euler="0 0 1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.4535 0.1765 0.58" rgba="0.6175 0.5514 0.3742 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.4535 0.1765 0.02" rgba="0.494 0.4411 0.2994 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.4535 0.1765 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="2.95 2.7625 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.2225 0.425" size="0.285 0.015 0.425" rgba="0.5972 0.5433 0.3323 1"/>
      <geom name="ent10_left" type="box" pos="-0.27 0 0.425" size="0.015 0.2375 0.425" rgba="0.5972 0.5433 0.3323 1"/>
      <geom name="ent10_right" type="box" pos="0.27 0 0.425" size="0.015 0.2375 0.425" rgba="0.5972 0.5433 0.3323 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.255 0.2075 0.015" rgba="0.5972 0.5433 0.3323 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.255 0.2075 0.015" rgba="0.5972 0.5433 0.3323 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.285 0.2375 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.285 0.2375 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.11" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.285 0.015 0.425" size="0.285 0.015 0.425" rgba="0.5076 0.4618 0.2825 1" mass="1"/>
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
    <body name="ent13" pos="3.749 1.35 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.236 0.35" size="0.276 0.015 0.35" rgba="0.6021 0.4722 0.287 1"/>
      <geom name="ent13_left" type="box" pos="-0.261 0 0.35" size="0.015 0.251 0.35" rgba="0.6021 0.4722 0.287 1"/>
      <geom name="ent13_right" type="box" pos="0.261 0 0.35" size="0.015 0.251 0.35" rgba="0.6021 0.4722 0.287 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.246 0.221 0.015" rgba="0.6021 0.4722 0.287 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.246 0.221 0.015" rgba="0.6021 0.4722 0.287 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.276 0.251 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.266 0.35" size="0.276 0.015 0.35" rgba="0.5118 0.4014 0.244 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.216 0.221 0.015" rgba="0.4215 0.3305 0.2009 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="2.55 0.2335 0.9475" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0395 0.0985 0.1475" rgba="0.7997 0.7682 0.7395 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0395 0.0985 0.1475" rgba="0.7997 0.7682 0.7395 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.8277 0.4605 0.8165" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.0495 0.033 0.0165" rgba="0.8999 0.7625 0.7656 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.0495 0.033 0.0165" rgba="0.8999 0.7625 0.7656 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.5387 2.5567 0.1595" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.1165 0.1165 0.0095" rgba="0.473 0.2394 0.6197 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.1165 0.1165 0.0095" rgba="0.473 0.2394 0.6197 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.1873 2.8502 0.98" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.06 0.06 0.06" rgba="0.9154 0.9304 0.98 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.06 0.06 0.06" rgba="0.9154 0.9304 0.98 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.7353 2.15 1.3225" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.039 0.039 0.1225" rgba="0.1311 0.5575 0.9424 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.039 0.039 0.1225" rgba="0.1311 0.5575 0.9424 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.8383 0.069 1.271" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.1505 0.025 0.201" rgba="0.2702 0.5588 0.8016 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.1505 0.025 0.201" rgba="0.2702 0.5588 0.8016 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.2723 0.4605 0.8155" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.047 0.031 0.0155" rgba="0.98 0.7021 0.79 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.047 0.031 0.0155" rgba="0.98 0.7021 0.79 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.3127 2.8502 0.942" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0545 0.038 0.022" rgba="0.98 0.7978 0.156 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0545 0.038 0.022" rgba="0.98 0.7978 0.156 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.2463 2.5567 0.374" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0745 0.0745 0.224" rgba="0.4394 0.2711 0.0399 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0745 0.0745 0.224" rgba="0.4394 0.2711 0.0399 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.2463 2.1 0.1595" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.1175 0.1175 0.0095" rgba="0.515 0.3758 0.6511 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.1175 0.1175 0.0095" rgba="0.515 0.3758 0.6511 1"/>
    </body>
    <body name="ent25" mocap="true" pos="3.9117 2.4523 1.274" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.037 0.037 0.074" rgba="0.9128 0.837 0.7956 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.074" rgba="0.9128 0.837 0.7956 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.6742 0.7259 0.6375" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0725 0.0725 0.2175" rgba="0.5537 0.187 0.0229 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0725 0.0725 0.2175" rgba="0.5537 0.187 0.0229 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.2948 0.7259 0.435" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.0455 0.0305 0.015" rgba="0.8969 0.7285 0.7479 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.0455 0.0305 0.015" rgba="0.8969 0.7285 0.7479 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.2463 1.6433 0.16" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.125 0.125 0.01" rgba="0.5171 0.3697 0.6163 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.125 0.125 0.01" rgba="0.5171 0.3697 0.6163 1"/>
    </body>
    <body name="ent29" mocap="true" pos="1.75 2.8502 0.969" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.098 0.059 0.049" rgba="0.5959 0.7643 0.784 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.098 0.059 0.049" rgba="0.5959 0.7643 0.784 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.9117 1.8477 1.3305" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.042 0.042 0.1305" rgba="0.1767 0.5182 0.8932 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.042 0.042 0.1305" rgba="0.1767 0.5182 0.8932 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.4845 0.8741 0.502" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.032 0.032 0.082" rgba="0.4051 0.7592 0.359 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.032 0.032 0.082" rgba="0.4051 0.7592 0.359 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.4845 0.7259 0.6365" euler="0 0 -1.5708">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.072 0.072 0.2165" rgba="0.4286 0.1904 0.0733 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.072 0.072 0.2165" rgba="0.4286 0.1904 0.0733 1"/>
    </body>
    <body name="ent33" mocap="true" pos="3.9117 2.15 1.3285" euler="0 0 1.5708">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.041 0.041 0.1285" rgba="0.1425 0.4733 0.8744 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.041 0.041 0.1285" rgba="0.1425 0.4733 0.8744 1"/>
    </body>
    <body name="ent34" mocap="true" pos="3.7353 2.4523 1.2915" euler="0 0 1.5708">
      <geom name="ent34_box" type="box" pos="0 0 -50" size="0.0355 0.0355 0.0915" rgba="0.3938 0.6859 0.3267 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 0" size="0.0355 0.0355 0.0915" rgba="0.3938 0.6859 0.3267 1"/>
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
    <text name="lacma.seed" data="7"/>
    <text name="lacma.size" data="4 3"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent06" data="Shelf"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=3"/>
    <text name="lacma.ent16" data="SoapBar on=ent01 spot=2"/>
    <text name="lacma.ent17" data="Cloth on=ent02 spot=1"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent03 spot=5"/>
    <text name="lacma.ent19" data="SprayBottle on=ent06 spot=0"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=1"/>
    <text name="lacma.ent21" data="SoapBar on=ent01 spot=1"/>
    <text name="lacma.ent22" data="DishSponge on=ent03 spot=4"/>
    <text name="lacma.ent23" data="Plunger on=ent02 spot=4"/>
    <text name="lacma.ent24" data="Cloth on=ent02 spot=3"/>
    <text name="lacma.ent25" data="Candle on=ent06 spot=5"/>
    <text name="lacma.ent26" data="Plunger on=ent00 spot=1"/>
    <text name="lacma.ent27" data="SoapBar on=ent00 spot=5"/>
    <text name="lacma.ent28" data="Cloth on=ent02 spot=5"/>
    <text name="lacma.ent29" data="TissueBox on=ent03 spot=3"/>
    <text name="lacma.ent30" data="SprayBottle on=ent06 spot=4"/>
    <text name="lacma.ent31" data="SoapBottle on=ent00 spot=2"/>
    <text name="lacma.ent32" data="Plunger on=ent00 spot=3"/>
    <text name="lacma.ent33" data="SprayBottle on=ent06 spot=3"/>
    <text name="lacma.ent34" data="SoapBottle on=ent06 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.5 0.75 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
