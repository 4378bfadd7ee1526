<mujoco model="living_room_015">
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
    <light name="sun" directional="true" pos="2.625 2.375 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.625 2.375 0" size="0 0 0.05" rgba="0.5529 0.3839 0.3116 1"/>
    <geom name="wall_s" type="box" pos="2.625 -0.05 1.3" size="2.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.871 0.8181 0.8153 1"/>
    <geom name="wall_n" type="box" pos="2.625 4.8 1.3" size="2.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.871 0.8181 0.8153 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.375 1.3" size="0.05 2.375 1.3" contype="0" conaffinity="1" rgba="0.871 0.8181 0.8153 1"/>
    <geom name="wall_e" type="box" pos="5.3 2.375 1.3" size="0.05 2.375 1.3" contype="0" conaffinity="1" rgba="0.871 0.8181 0.8153 1"/>
    <geom name="ceiling" type="box" pos="2.625 2.375 2.65" size="2.725 2.475 0.05" group="1" rgba="0.9145 0.859 0.8561 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.477 2.75 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="1.06 0.377 0.225" rgba="0.3152 0.3895 0.6225 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.377 0.4" size="1.06 0.1 0.4" rgba="0.2522 0.3116 0.498 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="1.06 0.477 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="5.055 3.8 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.6075 0.195 0.255" rgba="0.1968 0.2724 0.2358 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.6075 0.195 0.02" rgba="0.1574 0.218 0.1886 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.6075 0.195 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.7 1.3 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.525 0.315 0.025" rgba="0.5136 0.2466 0.162 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.315 0.189 0.2" rgba="0.4109 0.1973 0.1296 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.525 0.315 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="4.9635 2.05 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2865 0.2865 0.025" rgba="0.6478 0.3721 0.3343 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1719 0.1719 0.275" rgba="0.5182 0.2977 0.2674 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2865 0.2865 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.55 4.474 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.43" size="0.607 0.276 0.43" rgba="0.4235 0.2628 0.1018 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.88" size="0.607 0.276 0.02" rgba="0.3388 0.2102 0.0814 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.45" size="0.607 0.276 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.178 0.65 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.178 0.178 0.26" rgba="0.3606 0.4119 0.3569 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1602 0.1602 0.015" rgba="0.2884 0.3295 0.2855 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.178 0.178 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="4.25 0.223 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.575" size="0.223 0.223 0.025" rgba="0.5484 0.4614 0.3396 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.275" size="0.1338 0.1338 0.275" rgba="0.4387 0.3691 0.2717 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.3" size="0.223 0.223 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="2.75 3.05 0" euler="0 0 1.5708">
      <geom name="ent07_v0" type="box" pos="0 0 0.19" size="0.3055 0.3055 0.19" rgba="0.4506 0.367 0.5567 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.4" size="0.3055 0.3055 0.02" rgba="0.3605 0.2936 0.4454 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.21" size="0.3055 0.3055 0.21" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3.95 4.4855 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.2495 0.425" size="0.317 0.015 0.425" rgba="0.5958 0.503 0.3659 1"/>
      <geom name="ent10_left" type="box" pos="-0.302 0 0.425" size="0.015 0.2645 0.425" rgba="0.5958 0.503 0.3659 1"/>
      <geom name="ent10_right" type="box" pos="0.302 0 0.425" size="0.015 0.2645 0.425" rgba="0.5958 0.503 0.3659 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.287 0.2345 0.015" rgba="0.5958 0.503 0.3659 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.287 0.2345 0.015" rgba="0.5958 0.503 0.3659 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.317 0.2645 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.317 0.2645 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.317 0.015 0.425" size="0.317 0.015 0.425" rgba="0.5064 0.4275 0.311 1"/>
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
    <body name="ent13" pos="4.9715 0.4 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2635 0.35" size="0.3065 0.015 0.35" rgba="0.5914 0.3757 0.3027 1"/>
      <geom name="ent13_left" type="box" pos="-0.2915 0 0.35" size="0.015 0.2785 0.35" rgba="0.5914 0.3757 0.3027 1"/>
      <geom name="ent13_right" type="box" pos="0.2915 0 0.35" size="0.015 0.2785 0.35" rgba="0.5914 0.3757 0.3027 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2765 0.2485 0.015" rgba="0.5914 0.3757 0.3027 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2765 0.2485 0.015" rgba="0.5914 0.3757 0.3027 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.3065 0.2785 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2935 0.35" size="0.3065 0.015 0.35" rgba="0.5027 0.3193 0.2573 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2465 0.2485 0.015" rgba="0.414 0.263 0.2119 1"/>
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
    <body name="ent15" mocap="true" pos="0.247 4.503 0.8085" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.177 0.177 0.8085" rgba="0.9036 0.7738 0.5936 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.177 0.177 0.8085" rgba="0.9036 0.7738 0.5936 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.734 2.75 0.576" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1765 0.151 0.126" rgba="0.8177 0.6641 0.4722 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1765 0.151 0.126" rgba="0.8177 0.6641 0.4722 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.7 1.105 0.462" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.024 0.087 0.012" rgba="0.1053 0.1867 0.1858 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.024 0.087 0.012" rgba="0.1053 0.1867 0.1858 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.037 4.318 0.909" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0315 0.018 0.009" rgba="0.797 0.8051 0.3714 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0315 0.018 0.009" rgba="0.797 0.8051 0.3714 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.037 4.63 0.905" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.044 0.0285 0.005" rgba="0.2017 0.4584 0.8041 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.044 0.0285 0.005" rgba="0.2017 0.4584 0.8041 1"/>
    </body>
    <body name="ent20" mocap="true" pos="5.13 2.05 0.7285" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0645 0.0645 0.1285" rgba="0.265 0.6794 0.5393 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0645 0.0645 0.1285" rgba="0.265 0.6794 0.5393 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.105 1.495 0.501" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.0465 0.0465 0.051" rgba="0.906 0.8388 0.8949 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.0465 0.0465 0.051" rgba="0.906 0.8388 0.8949 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.22 2.75 0.5155" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.246 0.1915 0.0655" rgba="0.8931 0.8659 0.631 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.246 0.1915 0.0655" rgba="0.8931 0.8659 0.631 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.55 4.63 0.9495" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.0985 0.059 0.0495" rgba="0.6784 0.7506 0.9275 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.0985 0.059 0.0495" rgba="0.6784 0.7506 0.9275 1"/>
    </body>
    <body name="ent24" mocap="true" pos="4.25 0.326 0.6725" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.036 0.036 0.0725" rgba="0.9122 0.8256 0.6984 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.036 0.036 0.0725" rgba="0.9122 0.8256 0.6984 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.22 3.69 0.462" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.024 0.0865 0.012" rgba="0.0909 0.0484 0.1894 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.024 0.0865 0.012" rgba="0.0909 0.0484 0.1894 1"/>
    </body>
    <body name="ent26" mocap="true" pos="4.98 3.8 0.5555" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.045 0.029 0.0055" rgba="0.2406 0.5108 0.7803 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.045 0.029 0.0055" rgba="0.2406 0.5108 0.7803 1"/>
    </body>
    <body name="ent27" mocap="true" pos="4.797 2.2165 0.606" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.077 0.006 0.006" rgba="0.0869 0.2452 0.6597 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.077 0.006 0.006" rgba="0.0869 0.2452 0.6597 1"/>
    </body>
    <body name="ent28" mocap="true" pos="5.13 1.8835 0.6065" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0805 0.0065 0.0065" rgba="0.0596 0.1692 0.7175 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0805 0.0065 0.0065" rgba="0.0596 0.1692 0.7175 1"/>
    </body>
    <body name="ent29" mocap="true" pos="4.147 0.326 0.613" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0265 0.095 0.013" rgba="0.0414 0.161 0.1642 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0265 0.095 0.013" rgba="0.0414 0.161 0.1642 1"/>
    </body>
    <body name="ent30" mocap="true" pos="2.295 1.105 0.577" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.061 0.061 0.127" rgba="0.671 0.6362 0.5804 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.061 0.061 0.127" rgba="0.671 0.6362 0.5804 1"/>
    </body>
    <body name="ent31" mocap="true" pos="2.295 1.495 0.5075" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.052 0.052 0.0575" rgba="0.8422 0.9147 0.8798 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.052 0.052 0.0575" rgba="0.8422 0.9147 0.8798 1"/>
    </body>
    <body name="ent32" mocap="true" pos="2.7 1.495 0.4825" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.0835 0.0835 0.0325" rgba="0.3454 0.4432 0.8029 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.0835 0.0835 0.0325" rgba="0.3454 0.4432 0.8029 1"/>
    </body>
    <body name="ent33" mocap="true" pos="4.98 3.3125 0.5575" euler="0 0 1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.0395 0.0745 0.0075" rgba="0.0374 0.0441 0.1513 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.0395 0.0745 0.0075" rgba="0.0374 0.0441 0.1513 1"/>
    </body>
    <body name="ent34" mocap="true" pos="4.25 0.12 0.6055" euler="0 0 0">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.0715 0.0055 0.0055" rgba="0.0704 0.1861 0.6336 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.0715 0.0055 0.0055" rgba="0.0704 0.1861 0.6336 1"/>
    </body>
    <body name="ent35" mocap="true" pos="4.353 0.12 0.747" euler="0 0 0">
      <geom name="ent35_box" type="box" pos="0 0 -50" size="0.0735 0.0735 0.147" rgba="0.3563 0.6098 0.6405 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 0" size="0.0735 0.0735 0.147" rgba="0.3563 0.6098 0.6405 1"/>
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
    <text name="lacma.seed" data="15"/>
    <text name="lacma.size" data="5.25 4.75"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Dresser"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="SideTable"/>
    <text name="lacma.ent07" data="Ottoman"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent00 spot=0"/>
    <text name="lacma.ent17" data="RemoteControl on=ent02 spot=3"/>
    <text name="lacma.ent18" data="KeyChain on=ent04 spot=1"/>
    <text name="lacma.ent19" data="CreditCard on=ent04 spot=4"/>
    <text name="lacma.ent20" data="Vase on=ent03 spot=3"/>
    <text name="lacma.ent21" data="Mug on=ent02 spot=2"/>
    <text name="lacma.ent22" data="Pillow on=ent00 spot=3"/>
    <text name="lacma.ent23" data="TissueBox on=ent04 spot=3"/>
    <text name="lacma.ent24" data="Candle on=ent06 spot=0"/>
    <text name="lacma.ent25" data="RemoteControl on=ent00 spot=4"/>
    <text name="lacma.ent26" data="CreditCard on=ent01 spot=0"/>
    <text name="lacma.ent27" data="Pen on=ent03 spot=2"/>
    <text name="lacma.ent28" data="Pen on=ent03 spot=4"/>
    <text name="lacma.ent29" data="RemoteControl on=ent06 spot=1"/>
    <text name="lacma.ent30" data="Statue on=ent02 spot=4"/>
    <text name="lacma.ent31" data="Mug on=ent02 spot=1"/>
    <text name="lacma.ent32" data="Bowl on=ent02 spot=0"/>
    <text name="lacma.ent33" data="CellPhone on=ent01 spot=1"/>
    <text name="lacma.ent34" data="Pen on=ent06 spot=3"/>
    <text name="lacma.ent35" data="Vase on=ent06 spot=5"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.5 2.25 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
