<mujoco model="bedroom_021">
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
    <light name="sun" directional="true" pos="3 2.875 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3 2.875 0" size="0 0 0.05" rgba="0.5401 0.5375 0.3512 1"/>
    <geom name="wall_s" type="box" pos="3 -0.05 1.3" size="3.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8111 0.8303 0.7402 1"/>
    <geom name="wall_n" type="box" pos="3 5.8 1.3" size="3.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8111 0.8303 0.7402 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.875 1.3" size="0.05 2.875 1.3" contype="0" conaffinity="1" rgba="0.8111 0.8303 0.7402 1"/>
    <geom name="wall_e" type="box" pos="6.05 2.875 1.3" size="0.05 2.875 1.3" contype="0" conaffinity="1" rgba="0.8111 0.8303 0.7402 1"/>
    <geom name="ceiling" type="box" pos="3 2.875 2.65" size="3.1 2.975 0.05" group="1" rgba="0.8517 0.8719 0.7772 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.9905 3.05 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.7925 0.9405 0.3" rgba="0.8698 0.8429 0.8873 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.9405 0.5" size="0.7925 0.05 0.5" rgba="0.6958 0.6743 0.7098 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.7925 0.9905 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="5.709 3.1 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.582 0.291 0.025" rgba="0.5556 0.3994 0.3382 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.3492 0.1746 0.35" rgba="0.4445 0.3195 0.2706 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.582 0.291 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.2595 5.1 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.571 0.2595 0.43" rgba="0.3697 0.3585 0.1632 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.571 0.2595 0.02" rgba="0.2958 0.2868 0.1305 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.571 0.2595 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.2845 1.5 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2845 0.2845 0.025" rgba="0.5621 0.4202 0.3724 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1707 0.1707 0.275" rgba="0.4497 0.3362 0.2979 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2845 0.2845 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="5.8025 4.15 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1975 0.1975 0.26" rgba="0.3731 0.3599 0.3458 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1778 0.1778 0.015" rgba="0.2985 0.2879 0.2766 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1975 0.1975 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="4.9 0.45 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 0.1 0.225" size="0.45 0.35 0.225" rgba="0.5343 0.3296 0.23 1"/>
      <geom name="ent05_v1" type="box" pos="0 -0.35 0.4" size="0.45 0.1 0.4" rgba="0.4275 0.2637 0.184 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.4" size="0.45 0.45 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="1.2 0.264 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.575" size="0.264 0.264 0.025" rgba="0.6454 0.505 0.2991 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.275" size="0.1584 0.1584 0.275" rgba="0.5163 0.404 0.2393 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.3" size="0.264 0.264 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0 0 -50" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.135 0.15" size="0.15 0.015 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent10_left" type="box" pos="-0.135 0 0.15" size="0.015 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent10_right" type="box" pos="0.135 0 0.15" size="0.015 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.285" size="0.12 0.12 0.015" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.12 0.12 0.015" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.15" size="0.15 0.15 0.15" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.15 0.15 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.6" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.15 0.015 0.15" size="0.15 0.015 0.15" rgba="0.425 0.425 0.425 1" mass="1"/>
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
    <body name="ent13" pos="1.8 5.5005 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.2345 0.35" size="0.2745 0.015 0.35" rgba="0.594 0.4097 0.2325 1"/>
      <geom name="ent13_left" type="box" pos="-0.2595 0 0.35" size="0.015 0.2495 0.35" rgba="0.594 0.4097 0.2325 1"/>
      <geom name="ent13_right" type="box" pos="0.2595 0 0.35" size="0.015 0.2495 0.35" rgba="0.594 0.4097 0.2325 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2445 0.2195 0.015" rgba="0.594 0.4097 0.2325 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2445 0.2195 0.015" rgba="0.594 0.4097 0.2325 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2745 0.2495 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2645 0.35" size="0.2745 0.015 0.35" rgba="0.5049 0.3483 0.1976 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2145 0.2195 0.015" rgba="0.4158 0.2868 0.1627 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="4.2 5.465 0" euler="0 0 3.1416">
      <geom name="ent14_back" type="box" pos="0 -0.27 0.35" size="0.3135 0.015 0.35" rgba="0.5732 0.4813 0.352 1"/>
      <geom name="ent14_left" type="box" pos="-0.2985 0 0.35" size="0.015 0.285 0.35" rgba="0.5732 0.4813 0.352 1"/>
      <geom name="ent14_right" type="box" pos="0.2985 0 0.35" size="0.015 0.285 0.35" rgba="0.5732 0.4813 0.352 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.2835 0.255 0.015" rgba="0.5732 0.4813 0.352 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.2835 0.255 0.015" rgba="0.5732 0.4813 0.352 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.3135 0.285 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.3 0.35" size="0.3135 0.015 0.35" rgba="0.4873 0.4091 0.2992 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.2535 0.255 0.015" rgba="0.4013 0.3369 0.2464 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="5.8545 2.712 0.9655" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1055 0.1055 0.2155" rgba="0.9151 0.825 0.6543 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1055 0.1055 0.2155" rgba="0.9151 0.825 0.6543 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.2 0.396 0.621" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.116 0.0845 0.021" rgba="0.6791 0.2279 0.2347 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.116 0.0845 0.021" rgba="0.6791 0.2279 0.2347 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.6675 2.6537 0.608" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0425 0.08 0.008" rgba="0.152 0.0942 0.0564 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0425 0.08 0.008" rgba="0.152 0.0942 0.0564 1"/>
    </body>
    <body name="ent18" mocap="true" pos="5.8545 3.488 0.7995" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.045 0.045 0.0495" rgba="0.9043 0.975 0.78 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.045 0.045 0.0495" rgba="0.9043 0.975 0.78 1"/>
    </body>
    <body name="ent19" mocap="true" pos="5.5635 2.712 0.8035" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.064 0.0375 0.0535" rgba="0.7893 0.3233 0.1578 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.064 0.0375 0.0535" rgba="0.7893 0.3233 0.1578 1"/>
    </body>
    <body name="ent20" mocap="true" pos="5.8545 3.1 0.755" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.082 0.005 0.005" rgba="0.9432 0.8003 0.145 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.082 0.005 0.005" rgba="0.9432 0.8003 0.145 1"/>
    </body>
    <body name="ent21" mocap="true" pos="1.9072 5.3542 0.0945" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.056 0.056 0.0045" rgba="0.7848 0.9079 0.9221 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.056 0.056 0.0045" rgba="0.7848 0.9079 0.9221 1"/>
    </body>
    <body name="ent22" mocap="true" pos="1.376 0.396 0.6505" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.046 0.046 0.0505" rgba="0.863 0.9145 0.8891 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.046 0.046 0.0505" rgba="0.863 0.9145 0.8891 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.0948 1.3577 0.7335" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.064 0.064 0.1335" rgba="0.8149 0.713 0.5401 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.064 0.064 0.1335" rgba="0.8149 0.713 0.5401 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.1298 5.4807 0.9195" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.108 0.0785 0.0195" rgba="0.553 0.1866 0.2928 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.108 0.0785 0.0195" rgba="0.553 0.1866 0.2928 1"/>
    </body>
    <body name="ent25" mocap="true" pos="1.0405 3.4463 0.615" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.169 0.1195 0.015" rgba="0.3964 0.3379 0.3169 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.169 0.1195 0.015" rgba="0.3964 0.3379 0.3169 1"/>
    </body>
    <body name="ent26" mocap="true" pos="4.0732 5.295 0.095" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.0435 0.028 0.005" rgba="0.2124 0.4845 0.8354 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.0435 0.028 0.005" rgba="0.2124 0.4845 0.8354 1"/>
    </body>
    <body name="ent27" mocap="true" pos="1.0405 2.6537 0.608" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.042 0.0785 0.008" rgba="0.0843 0.1149 0.1047 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.042 0.0785 0.008" rgba="0.0843 0.1149 0.1047 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.1298 5.1 0.907" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.037 0.069 0.007" rgba="0.1237 0.069 0.0443 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.037 0.069 0.007" rgba="0.1237 0.069 0.0443 1"/>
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
    <text name="lacma.room_type" data="bedroom"/>
    <text name="lacma.seed" data="21"/>
    <text name="lacma.size" data="6 5.75"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="ArmChair"/>
    <text name="lacma.ent06" data="SideTable"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent01 spot=4"/>
    <text name="lacma.ent16" data="Book on=ent06 spot=0"/>
    <text name="lacma.ent17" data="CellPhone on=ent00 spot=1"/>
    <text name="lacma.ent18" data="Mug on=ent01 spot=5"/>
    <text name="lacma.ent19" data="AlarmClock on=ent01 spot=1"/>
    <text name="lacma.ent20" data="Pencil on=ent01 spot=3"/>
    <text name="lacma.ent21" data="CD on=ent13 spot=0"/>
    <text name="lacma.ent22" data="Mug on=ent06 spot=2"/>
    <text name="lacma.ent23" data="Statue on=ent03 spot=5"/>
    <text name="lacma.ent24" data="Book on=ent02 spot=4"/>
    <text name="lacma.ent25" data="Laptop on=ent00 spot=2"/>
    <text name="lacma.ent26" data="CreditCard on=ent14 spot=1"/>
    <text name="lacma.ent27" data="CellPhone on=ent00 spot=3"/>
    <text name="lacma.ent28" data="CellPhone on=ent02 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.25 0.5 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
