<mujoco model="bathroom_012">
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
    <light name="sun" directional="true" pos="1.875 1.625 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.875 1.625 0" size="0 0 0.05" rgba="0.8349 0.7411 0.7672 1"/>
    <geom name="wall_s" type="box" pos="1.875 -0.05 1.3" size="1.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8385 0.8985 0.8382 1"/>
    <geom name="wall_n" type="box" pos="1.875 3.3 1.3" size="1.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8385 0.8985 0.8382 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.625 1.3" size="0.05 1.625 1.3" contype="0" conaffinity="1" rgba="0.8385 0.8985 0.8382 1"/>
    <geom name="wall_e" type="box" pos="3.8 1.625 1.3" size="0.05 1.625 1.3" contype="0" conaffinity="1" rgba="0.8385 0.8985 0.8382 1"/>
    <geom name="ceiling" type="box" pos="1.875 1.625 2.65" size="1.975 1.725 0.05" group="1" rgba="0.8804 0.9434 0.8802 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.3695 1.5 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1467 0.2805 0.21" rgba="0.9019 0.9629 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.2805 0.375" size="0.2445 0.1 0.375" rgba="0.7215 0.7703 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.2445 0.3805 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.2635 0.95 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.3825 0.2635 0.4" rgba="0.8982 0.8847 0.9584 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2035 0.46" size="0.3825 0.06 0.46" rgba="0.7185 0.7078 0.7667 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.3825 0.2635 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.05 2.894 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.7115 0.356 0.075" rgba="0.9726 0.9514 0.9584 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.306 0.275" size="0.7115 0.05 0.275" rgba="0.7781 0.7611 0.7668 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.7115 0.356 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="1.7 0.3 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.637 0.3 0.44" rgba="0.8442 0.6904 0.7025 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.637 0.3 0.02" rgba="0.6754 0.5523 0.562 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.637 0.3 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.7 0.152 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.152 0.152 0.26" rgba="0.2679 0.4146 0.2487 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1368 0.1368 0.015" rgba="0.2143 0.3317 0.1989 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.152 0.152 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.6 3.194 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 -0.036 0.85" size="0.1865 0.02 0.25" rgba="0.6587 0.6609 0.7756 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.1865 0.056 0.02" rgba="0.527 0.5287 0.6204 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.1865 0.056 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="3.552 0.65 0" euler="0 0 1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.5095 0.198 0.58" rgba="0.6835 0.6271 0.3823 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.5095 0.198 0.02" rgba="0.5468 0.5016 0.3059 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.5095 0.198 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.2525 2.5 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.2375 0.425" size="0.303 0.015 0.425" rgba="0.5796 0.5218 0.4096 1"/>
      <geom name="ent10_left" type="box" pos="-0.288 0 0.425" size="0.015 0.2525 0.425" rgba="0.5796 0.5218 0.4096 1"/>
      <geom name="ent10_right" type="box" pos="0.288 0 0.425" size="0.015 0.2525 0.425" rgba="0.5796 0.5218 0.4096 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.273 0.2225 0.015" rgba="0.5796 0.5218 0.4096 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.273 0.2225 0.015" rgba="0.5796 0.5218 0.4096 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.303 0.2525 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.303 0.2525 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.38" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.303 0.015 0.425" size="0.303 0.015 0.425" rgba="0.4927 0.4435 0.3481 1" mass="1"/>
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
    <body name="ent13" pos="2.9 0.226 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.211 0.35" size="0.2485 0.015 0.35" rgba="0.5096 0.4344 0.2614 1"/>
      <geom name="ent13_left" type="box" pos="-0.2335 0 0.35" size="0.015 0.226 0.35" rgba="0.5096 0.4344 0.2614 1"/>
      <geom name="ent13_right" type="box" pos="0.2335 0 0.35" size="0.015 0.226 0.35" rgba="0.5096 0.4344 0.2614 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2185 0.196 0.015" rgba="0.5096 0.4344 0.2614 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2185 0.196 0.015" rgba="0.5096 0.4344 0.2614 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2485 0.226 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.241 0.35" size="0.2485 0.015 0.35" rgba="0.4331 0.3693 0.2222 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.1885 0.196 0.015" rgba="0.3567 0.3041 0.183 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.2217 0.95 0.9515" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0405 0.101 0.1515" rgba="0.711 0.7792 0.7707 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0405 0.101 0.1515" rgba="0.711 0.7792 0.7707 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.4565 1.4267 0.436" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.0475 0.0315 0.016" rgba="0.98 0.7116 0.8362 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.0475 0.0315 0.016" rgba="0.98 0.7116 0.8362 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.7 0.15 0.929" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.1155 0.1155 0.009" rgba="0.4818 0.2292 0.6068 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.1155 0.1155 0.009" rgba="0.4818 0.2292 0.6068 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.453 0.3103 1.259" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.059 0.059 0.059" rgba="0.98 0.9216 0.9741 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.059 0.059 0.059" rgba="0.98 0.9216 0.9741 1"/>
    </body>
    <body name="ent19" mocap="true" pos="1.2753 0.45 1.0545" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.043 0.043 0.1345" rgba="0.1958 0.5778 0.9445 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.043 0.043 0.1345" rgba="0.1958 0.5778 0.9445 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.5689 3.194 1.271" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.1505 0.025 0.201" rgba="0.38 0.5477 0.8234 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.1505 0.025 0.201" rgba="0.38 0.5477 0.8234 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.1247 0.15 0.996" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.038 0.038 0.076" rgba="0.9165 0.8476 0.7863 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.038 0.038 0.076" rgba="0.9165 0.8476 0.7863 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.4253 0.695 0.816" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0475 0.0315 0.016" rgba="0.98 0.6224 0.7668 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0475 0.0315 0.016" rgba="0.98 0.6224 0.7668 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.453 0.9897 1.2885" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0345 0.0345 0.0885" rgba="0.3881 0.6739 0.4056 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0345 0.0345 0.0885" rgba="0.3881 0.6739 0.4056 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.7 0.45 1.07" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.06 0.06 0.15" rgba="0.1545 0.6407 0.3719 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.06 0.06 0.15" rgba="0.1545 0.6407 0.3719 1"/>
    </body>
    <body name="ent25" mocap="true" pos="1.2753 0.15 1.0445" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.04 0.04 0.1245" rgba="0.2686 0.4563 0.8675 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.04 0.04 0.1245" rgba="0.2686 0.4563 0.8675 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.651 0.65 1.2985" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0385 0.0385 0.0985" rgba="0.3562 0.7075 0.4082 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0385 0.0385 0.0985" rgba="0.3562 0.7075 0.4082 1"/>
    </body>
    <body name="ent27" mocap="true" pos="3.2695 1.4267 0.479" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.059 0.059 0.059" rgba="0.9602 0.9656 0.8941 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.059 0.059 0.059" rgba="0.9602 0.9656 0.8941 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.1247 0.45 1.078" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0635 0.0635 0.158" rgba="0.278 0.6741 0.2422 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0635 0.0635 0.158" rgba="0.278 0.6741 0.2422 1"/>
    </body>
    <body name="ent29" mocap="true" pos="3.4565 1.5733 0.515" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.037 0.037 0.095" rgba="0.4614 0.6759 0.3313 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.095" rgba="0.4614 0.6759 0.3313 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.651 0.9897 1.292" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.036 0.036 0.092" rgba="0.4518 0.7443 0.3258 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.036 0.036 0.092" rgba="0.4518 0.7443 0.3258 1"/>
    </body>
    <body name="ent31" mocap="true" pos="2.5243 2.691 0.3705" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.0735 0.0735 0.2205" rgba="0.4505 0.2694 0.1744 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.0735 0.0735 0.2205" rgba="0.4505 0.2694 0.1744 1"/>
    </body>
    <body name="ent32" mocap="true" pos="2.05 2.691 0.1595" euler="0 0 3.1416">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.1215 0.1215 0.0095" rgba="0.5317 0.3667 0.6221 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.1215 0.1215 0.0095" rgba="0.5317 0.3667 0.6221 1"/>
    </body>
    <body name="ent33" mocap="true" pos="0.2217 0.695 0.8195" euler="0 0 -1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.0485 0.034 0.0195" rgba="0.98 0.8975 0.2013 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.0485 0.034 0.0195" rgba="0.98 0.8975 0.2013 1"/>
    </body>
    <body name="ent34" mocap="true" pos="3.0825 1.5733 0.5015" euler="0 0 1.5708">
      <geom name="ent34_box" type="box" pos="0 0 -50" size="0.0315 0.0315 0.0815" rgba="0.4729 0.6389 0.3208 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 0" size="0.0315 0.0315 0.0815" rgba="0.4729 0.6389 0.3208 1"/>
    </body>
    <body name="ent35" mocap="true" pos="1.5757 2.997 0.376" euler="0 0 3.1416">
      <geom name="ent35_box" type="box" pos="0 0 -50" size="0.0755 0.0755 0.226" rgba="0.5576 0.1417 0.0433 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 0" size="0.0755 0.0755 0.226" rgba="0.5576 0.1417 0.0433 1"/>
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
    <text name="lacma.seed" data="12"/>
    <text name="lacma.size" data="3.75 3.25"/>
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
    <text name="lacma.ent16" data="SoapBar on=ent00 spot=4"/>
    <text name="lacma.ent17" data="Cloth on=ent03 spot=3"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent06 spot=1"/>
    <text name="lacma.ent19" data="SprayBottle on=ent03 spot=1"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=1"/>
    <text name="lacma.ent21" data="Candle on=ent03 spot=5"/>
    <text name="lacma.ent22" data="SoapBar on=ent01 spot=2"/>
    <text name="lacma.ent23" data="SoapBottle on=ent06 spot=2"/>
    <text name="lacma.ent24" data="ScrubBrush on=ent03 spot=0"/>
    <text name="lacma.ent25" data="SprayBottle on=ent03 spot=4"/>
    <text name="lacma.ent26" data="SoapBottle on=ent06 spot=3"/>
    <text name="lacma.ent27" data="ToiletPaper on=ent00 spot=2"/>
    <text name="lacma.ent28" data="ScrubBrush on=ent03 spot=2"/>
    <text name="lacma.ent29" data="SoapBottle on=ent00 spot=5"/>
    <text name="lacma.ent30" data="SoapBottle on=ent06 spot=5"/>
    <text name="lacma.ent31" data="Plunger on=ent02 spot=1"/>
    <text name="lacma.ent32" data="Cloth on=ent02 spot=0"/>
    <text name="lacma.ent33" data="DishSponge on=ent01 spot=5"/>
    <text name="lacma.ent34" data="SoapBottle on=ent00 spot=1"/>
    <text name="lacma.ent35" data="Plunger on=ent02 spot=5"/>
  </custom>
  <keyframe>
    <key name="start" qpos="3 0.75 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
