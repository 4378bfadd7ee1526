<mujoco model="bathroom_002">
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
    <light name="sun" directional="true" pos="1.75 1.375 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.75 1.375 0" size="0 0 0.05" rgba="0.8358 0.7504 0.8177 1"/>
    <geom name="wall_s" type="box" pos="1.75 -0.05 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.9148 0.8308 0.8219 1"/>
    <geom name="wall_n" type="box" pos="1.75 2.8 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.9148 0.8308 0.8219 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.375 1.3" size="0.05 1.375 1.3" contype="0" conaffinity="1" rgba="0.9148 0.8308 0.8219 1"/>
    <geom name="wall_e" type="box" pos="3.55 1.375 1.3" size="0.05 1.375 1.3" contype="0" conaffinity="1" rgba="0.9148 0.8308 0.8219 1"/>
    <geom name="ceiling" type="box" pos="1.75 1.375 2.65" size="1.85 1.475 0.05" group="1" rgba="0.9606 0.8723 0.863 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.1055 0.8 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1521 0.2945 0.21" rgba="0.8731 0.98 0.9617 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.2945 0.375" size="0.2535 0.1 0.375" rgba="0.6985 0.784 0.7694 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.2535 0.3945 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="1.9 0.336 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.488 0.336 0.4" rgba="0.8464 0.858 0.9514 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.276 0.46" size="0.488 0.06 0.46" rgba="0.6771 0.6864 0.7611 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.488 0.336 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.378 1 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.7565 0.378 0.075" rgba="0.979 0.9443 0.9459 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.328 0.275" size="0.7565 0.05 0.275" rgba="0.7832 0.7554 0.7567 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.7565 0.378 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2.15 2.472 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.8455 0.278 0.44" rgba="0.8013 0.7225 0.7051 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.8455 0.278 0.02" rgba="0.641 0.578 0.5641 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.8455 0.278 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.65 0.1855 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1855 0.1855 0.26" rgba="0.2901 0.3428 0.2777 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.167 0.167 0.015" rgba="0.2321 0.2742 0.2222 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1855 0.1855 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.55 0.054 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 -0.034 0.85" size="0.1795 0.02 0.25" rgba="0.6895 0.6794 0.667 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.1795 0.054 0.02" rgba="0.5516 0.5435 0.5336 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.1795 0.054 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3.265 1.75 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.22 0.425" size="0.282 0.015 0.425" rgba="0.6627 0.4306 0.303 1"/>
      <geom name="ent10_left" type="box" pos="-0.267 0 0.425" size="0.015 0.235 0.425" rgba="0.6627 0.4306 0.303 1"/>
      <geom name="ent10_right" type="box" pos="0.267 0 0.425" size="0.015 0.235 0.425" rgba="0.6627 0.4306 0.303 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.252 0.205 0.015" rgba="0.6627 0.4306 0.303 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.252 0.205 0.015" rgba="0.6627 0.4306 0.303 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.282 0.235 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.282 0.235 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.07" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.282 0.015 0.425" size="0.282 0.015 0.425" rgba="0.5633 0.366 0.2576 1" mass="1"/>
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
    <body name="ent13" pos="0.65 2.5025 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.2325 0.35" size="0.2725 0.015 0.35" rgba="0.5026 0.4498 0.2845 1"/>
      <geom name="ent13_left" type="box" pos="-0.2575 0 0.35" size="0.015 0.2475 0.35" rgba="0.5026 0.4498 0.2845 1"/>
      <geom name="ent13_right" type="box" pos="0.2575 0 0.35" size="0.015 0.2475 0.35" rgba="0.5026 0.4498 0.2845 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2425 0.2175 0.015" rgba="0.5026 0.4498 0.2845 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2425 0.2175 0.015" rgba="0.5026 0.4498 0.2845 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2725 0.2475 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2625 0.35" size="0.2725 0.015 0.35" rgba="0.4272 0.3823 0.2418 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2125 0.2175 0.015" rgba="0.3518 0.3149 0.1991 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="1.5747 0.534 0.94" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0375 0.093 0.14" rgba="0.8124 0.7922 0.818 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0375 0.093 0.14" rgba="0.8124 0.7922 0.818 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.2018 0.724 0.436" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.0485 0.0325 0.016" rgba="0.98 0.7006 0.7774 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.0485 0.0325 0.016" rgba="0.98 0.7006 0.7774 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.592 1 0.1605" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.1295 0.1295 0.0105" rgba="0.6205 0.3678 0.5495 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.1295 0.1295 0.0105" rgba="0.6205 0.3678 0.5495 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.8546 2.472 0.97" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.05 0.05 0.05" rgba="0.98 0.9054 0.98 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.05 0.05 0.05" rgba="0.98 0.9054 0.98 1"/>
    </body>
    <body name="ent19" mocap="true" pos="1.7273 2.472 1.0515" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.042 0.042 0.1315" rgba="0.1588 0.4484 0.8965 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.042 0.042 0.1315" rgba="0.1588 0.4484 0.8965 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.5201 0.054 1.253" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.1375 0.023 0.183" rgba="0.2946 0.5688 0.8549 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.1375 0.023 0.183" rgba="0.2946 0.5688 0.8549 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.5727 2.472 1.0045" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.033 0.033 0.0845" rgba="0.3568 0.6608 0.3889 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.033 0.033 0.0845" rgba="0.3568 0.6608 0.3889 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.0091 2.472 0.972" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.1035 0.062 0.052" rgba="0.5738 0.7234 0.8746 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.1035 0.062 0.052" rgba="0.5738 0.7234 0.8746 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.2018 0.876 0.517" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0375 0.0375 0.097" rgba="0.4349 0.6713 0.3735 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0375 0.0375 0.097" rgba="0.4349 0.6713 0.3735 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.592 1.5043 0.2135" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0315 0.0315 0.0635" rgba="0.8722 0.8239 0.7247 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0315 0.0315 0.0635" rgba="0.8722 0.8239 0.7247 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.2909 2.472 0.971" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.1015 0.061 0.051" rgba="0.551 0.7777 0.8419 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.1015 0.061 0.051" rgba="0.551 0.7777 0.8419 1"/>
    </body>
    <body name="ent26" mocap="true" pos="2.8092 0.876 0.571" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.0605 0.0605 0.151" rgba="0.1451 0.5511 0.3445 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.0605 0.0605 0.151" rgba="0.1451 0.5511 0.3445 1"/>
    </body>
    <body name="ent27" mocap="true" pos="3.0055 0.876 0.48" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.06 0.06 0.06" rgba="0.9119 0.9576 0.9072 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.06 0.06 0.06" rgba="0.9119 0.9576 0.9072 1"/>
    </body>
    <body name="ent28" mocap="true" pos="1.4454 2.472 1.0445" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.04 0.04 0.1245" rgba="0.2394 0.4441 0.8346 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.04 0.04 0.1245" rgba="0.2394 0.4441 0.8346 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2.2253 0.534 0.8215" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0545 0.038 0.0215" rgba="0.9172 0.8017 0.2121 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0545 0.038 0.0215" rgba="0.9172 0.8017 0.2121 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.0055 0.724 0.474" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.054 0.054 0.054" rgba="0.9609 0.98 0.98 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.054 0.054 0.054" rgba="0.9609 0.98 0.98 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.264 1.5043 0.221" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.0355 0.0355 0.071" rgba="0.9685 0.8239 0.7517 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.0355 0.0355 0.071" rgba="0.9685 0.8239 0.7517 1"/>
    </body>
    <body name="ent32" mocap="true" pos="1.9 0.258 0.8155" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.0465 0.031 0.0155" rgba="0.9215 0.7361 0.8146 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.0465 0.031 0.0155" rgba="0.9215 0.7361 0.8146 1"/>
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
    <text name="lacma.seed" data="2"/>
    <text name="lacma.size" data="3.5 2.75"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=1"/>
    <text name="lacma.ent16" data="SoapBar on=ent00 spot=4"/>
    <text name="lacma.ent17" data="Cloth on=ent02 spot=0"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent03 spot=4"/>
    <text name="lacma.ent19" data="SprayBottle on=ent03 spot=3"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=0"/>
    <text name="lacma.ent21" data="SoapBottle on=ent03 spot=2"/>
    <text name="lacma.ent22" data="TissueBox on=ent03 spot=1"/>
    <text name="lacma.ent23" data="SoapBottle on=ent00 spot=5"/>
    <text name="lacma.ent24" data="Candle on=ent02 spot=1"/>
    <text name="lacma.ent25" data="TissueBox on=ent03 spot=0"/>
    <text name="lacma.ent26" data="ScrubBrush on=ent00 spot=1"/>
    <text name="lacma.ent27" data="ToiletPaper on=ent00 spot=3"/>
    <text name="lacma.ent28" data="SprayBottle on=ent03 spot=5"/>
    <text name="lacma.ent29" data="DishSponge on=ent01 spot=2"/>
    <text name="lacma.ent30" data="ToiletPaper on=ent00 spot=2"/>
    <text name="lacma.ent31" data="Candle on=ent02 spot=4"/>
    <text name="lacma.ent32" data="SoapBar on=ent01 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1 1.5 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
