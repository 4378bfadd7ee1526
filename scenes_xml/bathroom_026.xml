<mujoco model="bathroom_026">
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
    <light name="sun" directional="true" pos="1.625 1.5 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.625 1.5 0" size="0 0 0.05" rgba="0.7756 0.759 0.78 1"/>
    <geom name="wall_s" type="box" pos="1.625 -0.05 1.3" size="1.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.9134 0.8963 0.759 1"/>
    <geom name="wall_n" type="box" pos="1.625 3.05 1.3" size="1.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.9134 0.8963 0.759 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.5 1.3" size="0.05 1.5 1.3" contype="0" conaffinity="1" rgba="0.9134 0.8963 0.759 1"/>
    <geom name="wall_e" type="box" pos="3.3 1.5 1.3" size="0.05 1.5 1.3" contype="0" conaffinity="1" rgba="0.9134 0.8963 0.759 1"/>
    <geom name="ceiling" type="box" pos="1.625 1.5 2.65" size="1.725 1.6 0.05" group="1" rgba="0.959 0.9411 0.7969 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.9 2.633 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1416 0.267 0.21" rgba="0.98 0.9344 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.267 0.375" size="0.236 0.1 0.375" rgba="0.784 0.7475 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.236 0.367 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.2875 2.4 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.417 0.2875 0.4" rgba="0.8774 0.824 0.8943 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2275 0.46" size="0.417 0.06 0.46" rgba="0.7019 0.6592 0.7154 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.417 0.2875 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.5 2.574 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.8525 0.426 0.075" rgba="0.9213 0.924 0.905 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.376 0.275" size="0.8525 0.05 0.275" rgba="0.7371 0.7392 0.724 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.8525 0.426 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2.1 0.289 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.9705 0.289 0.44" rgba="0.7015 0.7415 0.6801 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.9705 0.289 0.02" rgba="0.5612 0.5932 0.5441 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.9705 0.289 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.1895 1.5 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1895 0.1895 0.26" rgba="0.2367 0.3083 0.3487 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1706 0.1706 0.015" rgba="0.1893 0.2466 0.2789 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1895 0.1895 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="3.195 1.85 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 -0.035 0.85" size="0.1825 0.02 0.25" rgba="0.6217 0.6358 0.6474 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.1825 0.055 0.02" rgba="0.4974 0.5086 0.5179 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.1825 0.055 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.65 0.2795 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.2645 0.425" size="0.3355 0.015 0.425" rgba="0.6721 0.5321 0.4115 1"/>
      <geom name="ent10_left" type="box" pos="-0.3205 0 0.425" size="0.015 0.2795 0.425" rgba="0.6721 0.5321 0.4115 1"/>
      <geom name="ent10_right" type="box" pos="0.3205 0 0.425" size="0.015 0.2795 0.425" rgba="0.6721 0.5321 0.4115 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.3055 0.2495 0.015" rgba="0.6721 0.5321 0.4115 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.3055 0.2495 0.015" rgba="0.6721 0.5321 0.4115 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.3355 0.2795 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3355 0.2795 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.9" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3355 0.015 0.425" size="0.3355 0.015 0.425" rgba="0.5713 0.4523 0.3498 1" mass="1"/>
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
    <body name="ent13" pos="2.9685 1.2 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2665 0.35" size="0.3095 0.015 0.35" rgba="0.6295 0.4921 0.2273 1"/>
      <geom name="ent13_left" type="box" pos="-0.2945 0 0.35" size="0.015 0.2815 0.35" rgba="0.6295 0.4921 0.2273 1"/>
      <geom name="ent13_right" type="box" pos="0.2945 0 0.35" size="0.015 0.2815 0.35" rgba="0.6295 0.4921 0.2273 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2795 0.2515 0.015" rgba="0.6295 0.4921 0.2273 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2795 0.2515 0.015" rgba="0.6295 0.4921 0.2273 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.3095 0.2815 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2965 0.35" size="0.3095 0.015 0.35" rgba="0.5351 0.4182 0.1932 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2495 0.2515 0.015" rgba="0.4407 0.3444 0.1591 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.4612 2.4 0.9515" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0405 0.101 0.1515" rgba="0.7629 0.7129 0.7279 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0405 0.101 0.1515" rgba="0.7629 0.7129 0.7279 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.5 2.336 0.165" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.045 0.03 0.015" rgba="0.98 0.6431 0.7805 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.045 0.03 0.015" rgba="0.98 0.6431 0.7805 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.9317 2.336 0.1595" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.119 0.119 0.0095" rgba="0.5167 0.362 0.5449 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.119 0.119 0.0095" rgba="0.5167 0.362 0.5449 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.9708 2.533 0.4775" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.0575 0.0575 0.0575" rgba="0.98 0.98 0.98 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.0575 0.0575 0.0575" rgba="0.98 0.98 0.98 1"/>
    </body>
    <body name="ent19" mocap="true" pos="1.9382 0.289 1.0485" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.041 0.041 0.1285" rgba="0.2084 0.4518 0.879 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.041 0.041 0.1285" rgba="0.2084 0.4518 0.879 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.195 1.8196 1.2715" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.151 0.025 0.2015" rgba="0.3106 0.6075 0.8895 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.151 0.025 0.2015" rgba="0.3106 0.6075 0.8895 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.9087 0.289 0.9675" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.095 0.057 0.0475" rgba="0.6032 0.7945 0.8799 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.095 0.057 0.0475" rgba="0.6032 0.7945 0.8799 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.2618 0.289 0.9295" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.118 0.118 0.0095" rgba="0.498 0.3589 0.651 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.118 0.118 0.0095" rgba="0.498 0.3589 0.651 1"/>
    </body>
    <body name="ent23" mocap="true" pos="1.6148 0.289 0.978" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.058 0.058 0.058" rgba="0.9439 0.98 0.9068 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.058 0.058 0.058" rgba="0.9439 0.98 0.9068 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.9708 2.711 0.434" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0425 0.0285 0.014" rgba="0.8777 0.6259 0.7993 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0425 0.0285 0.014" rgba="0.8777 0.6259 0.7993 1"/>
    </body>
    <body name="ent25" mocap="true" pos="1.2913 0.289 0.93" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.128 0.128 0.01" rgba="0.5031 0.2983 0.6704 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.128 0.128 0.01" rgba="0.5031 0.2983 0.6704 1"/>
    </body>
    <body name="ent26" mocap="true" pos="2.8292 2.533 0.5565" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0435 0.0435 0.1365" rgba="0.179 0.4671 0.9485 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0435 0.0435 0.1365" rgba="0.179 0.4671 0.9485 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.5852 0.289 0.9405" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.0515 0.036 0.0205" rgba="0.9571 0.814 0.216 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.0515 0.036 0.0205" rgba="0.9571 0.814 0.216 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.2337 2.4 0.8145" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.043 0.0285 0.0145" rgba="0.9239 0.6828 0.8144 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.043 0.0285 0.0145" rgba="0.9239 0.6828 0.8144 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2.0683 2.336 0.215" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.0325 0.0325 0.065" rgba="0.8955 0.9595 0.7696 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.0325 0.0325 0.065" rgba="0.8955 0.9595 0.7696 1"/>
    </body>
    <body name="ent30" mocap="true" pos="2.9708 2.355 0.5395" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.038 0.038 0.1195" rgba="0.2298 0.5588 0.8857 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.038 0.038 0.1195" rgba="0.2298 0.5588 0.8857 1"/>
    </body>
    <body name="ent31" mocap="true" pos="2.8292 2.711 0.4725" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.0525 0.0525 0.0525" rgba="0.98 0.9623 0.977 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.0525 0.0525 0.0525" rgba="0.98 0.9623 0.977 1"/>
    </body>
    <body name="ent32" mocap="true" pos="2.8292 2.355 0.4735" euler="0 0 3.1416">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.0535 0.0535 0.0535" rgba="0.98 0.9298 0.9504 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.0535 0.0535 0.0535" rgba="0.98 0.9298 0.9504 1"/>
    </body>
    <body name="ent33" mocap="true" pos="0.2337 2.122 0.8135" euler="0 0 -1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.041 0.0275 0.0135" rgba="0.9465 0.6854 0.7753 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.041 0.0275 0.0135" rgba="0.9465 0.6854 0.7753 1"/>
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
    <text name="lacma.seed" data="26"/>
    <text name="lacma.size" data="3.25 3"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=0"/>
    <text name="lacma.ent16" data="SoapBar on=ent02 spot=0"/>
    <text name="lacma.ent17" data="Cloth on=ent02 spot=2"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent00 spot=2"/>
    <text name="lacma.ent19" data="SprayBottle on=ent03 spot=0"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=0"/>
    <text name="lacma.ent21" data="TissueBox on=ent03 spot=5"/>
    <text name="lacma.ent22" data="Cloth on=ent03 spot=1"/>
    <text name="lacma.ent23" data="ToiletPaper on=ent03 spot=2"/>
    <text name="lacma.ent24" data="SoapBar on=ent00 spot=4"/>
    <text name="lacma.ent25" data="Cloth on=ent03 spot=4"/>
    <text name="lacma.ent26" data="SprayBottle on=ent00 spot=3"/>
    <text name="lacma.ent27" data="DishSponge on=ent03 spot=3"/>
    <text name="lacma.ent28" data="SoapBar on=ent01 spot=3"/>
    <text name="lacma.ent29" data="Candle on=ent02 spot=1"/>
    <text name="lacma.ent30" data="SprayBottle on=ent00 spot=0"/>
    <text name="lacma.ent31" data="ToiletPaper on=ent00 spot=5"/>
    <text name="lacma.ent32" data="ToiletPaper on=ent00 spot=1"/>
    <text name="lacma.ent33" data="SoapBar on=ent01 spot=5"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2 1.5 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
