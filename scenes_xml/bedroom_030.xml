<mujoco model="bedroom_030">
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
    <light name="sun" directional="true" pos="3 2.75 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3 2.75 0" size="0 0 0.05" rgba="0.5674 0.5173 0.412 1"/>
    <geom name="wall_s" type="box" pos="3 -0.05 1.3" size="3.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8541 0.8174 0.8412 1"/>
    <geom name="wall_n" type="box" pos="3 5.55 1.3" size="3.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8541 0.8174 0.8412 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.75 1.3" size="0.05 2.75 1.3" contype="0" conaffinity="1" rgba="0.8541 0.8174 0.8412 1"/>
    <geom name="wall_e" type="box" pos="6.05 2.75 1.3" size="0.05 2.75 1.3" contype="0" conaffinity="1" rgba="0.8541 0.8174 0.8412 1"/>
    <geom name="ceiling" type="box" pos="3 2.75 2.65" size="3.1 2.85 0.05" group="1" rgba="0.8968 0.8583 0.8832 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="5.1015 4.45 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.719 0.8485 0.3" rgba="0.8892 0.8385 0.8831 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.8485 0.5" size="0.719 0.05 0.5" rgba="0.7114 0.6708 0.7064 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.719 0.8985 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="5.15 0.2805 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.5605 0.2805 0.025" rgba="0.5041 0.3845 0.2598 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.3363 0.1683 0.35" rgba="0.4033 0.3076 0.2078 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.5605 0.2805 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.2235 1.5 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.4915 0.2235 0.43" rgba="0.4001 0.3192 0.169 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.4915 0.2235 0.02" rgba="0.3201 0.2554 0.1352 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.4915 0.2235 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.232 2.65 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.232 0.232 0.025" rgba="0.5705 0.4886 0.2515 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1392 0.1392 0.275" rgba="0.4564 0.3908 0.2012 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.232 0.232 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.15 4.8 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.15 0.15 0.26" rgba="0.2923 0.3707 0.2875 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.135 0.135 0.015" rgba="0.2339 0.2966 0.23 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.15 0.15 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.457 3.5 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 0.1 0.225" size="0.457 0.357 0.225" rgba="0.6064 0.2362 0.339 1"/>
      <geom name="ent05_v1" type="box" pos="0 -0.357 0.4" size="0.457 0.1 0.4" rgba="0.4851 0.1889 0.2712 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.4" size="0.457 0.457 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="2.6 0.218 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.575" size="0.218 0.218 0.025" rgba="0.619 0.5024 0.2632 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.275" size="0.1308 0.1308 0.275" rgba="0.4952 0.4019 0.2105 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.3" size="0.218 0.218 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="1.75 5.2185 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.2665 0.425" size="0.338 0.015 0.425" rgba="0.6711 0.4571 0.2983 1"/>
      <geom name="ent10_left" type="box" pos="-0.323 0 0.425" size="0.015 0.2815 0.425" rgba="0.6711 0.4571 0.2983 1"/>
      <geom name="ent10_right" type="box" pos="0.323 0 0.425" size="0.015 0.2815 0.425" rgba="0.6711 0.4571 0.2983 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.308 0.2515 0.015" rgba="0.6711 0.4571 0.2983 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.308 0.2515 0.015" rgba="0.6711 0.4571 0.2983 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.338 0.2815 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.338 0.2815 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.94" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.338 0.015 0.425" size="0.338 0.015 0.425" rgba="0.5704 0.3885 0.2536 1" mass="1"/>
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
    <body name="ent13" pos="3.2 0.233 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.218 0.35" size="0.2565 0.015 0.35" rgba="0.6229 0.4152 0.3759 1"/>
      <geom name="ent13_left" type="box" pos="-0.2415 0 0.35" size="0.015 0.233 0.35" rgba="0.6229 0.4152 0.3759 1"/>
      <geom name="ent13_right" type="box" pos="0.2415 0 0.35" size="0.015 0.233 0.35" rgba="0.6229 0.4152 0.3759 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2265 0.203 0.015" rgba="0.6229 0.4152 0.3759 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2265 0.203 0.015" rgba="0.6229 0.4152 0.3759 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2565 0.233 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.248 0.35" size="0.2565 0.015 0.35" rgba="0.5295 0.353 0.3196 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.1965 0.203 0.015" rgba="0.436 0.2907 0.2632 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="2.6 0.109 0.807" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.101 0.101 0.207" rgba="0.8552 0.8938 0.5514 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.101 0.101 0.207" rgba="0.8552 0.8938 0.5514 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.3352 1.1723 0.921" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.116 0.0845 0.021" rgba="0.6711 0.2611 0.2031 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.116 0.0845 0.021" rgba="0.6711 0.2611 0.2031 1"/>
    </body>
    <body name="ent17" mocap="true" pos="5.5237 0.4207 0.758" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.044 0.082 0.008" rgba="0.0622 0.0916 0.0878 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.044 0.082 0.008" rgba="0.0622 0.0916 0.0878 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.232 2.534 0.6535" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.049 0.049 0.0535" rgba="0.9075 0.8495 0.7715 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.049 0.049 0.0535" rgba="0.9075 0.8495 0.7715 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.6 0.327 0.651" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.061 0.0355 0.051" rgba="0.7444 0.2885 0.1782 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.061 0.0355 0.051" rgba="0.7444 0.2885 0.1782 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.3867 2.534 0.6055" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.0925 0.0055 0.0055" rgba="0.8723 0.7346 0.1795 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.0925 0.0055 0.0055" rgba="0.8723 0.7346 0.1795 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.2983 0.3683 0.095" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.061 0.061 0.005" rgba="0.8703 0.8252 0.8559 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.061 0.061 0.005" rgba="0.8703 0.8252 0.8559 1"/>
    </body>
    <body name="ent22" mocap="true" pos="5.15 0.1403 0.7555" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0645 0.0645 0.0055" rgba="0.7962 0.8643 0.8333 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0645 0.0645 0.0055" rgba="0.7962 0.8643 0.8333 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.232 2.766 0.6055" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.0925 0.0055 0.0055" rgba="0.98 0.743 0.1329 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.0925 0.0055 0.0055" rgba="0.98 0.743 0.1329 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.4547 0.327 0.6105" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0375 0.0215 0.0105" rgba="0.9019 0.69 0.3636 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0375 0.0215 0.0105" rgba="0.9019 0.69 0.3636 1"/>
    </body>
    <body name="ent25" mocap="true" pos="4.7763 0.4207 0.866" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.1625 0.139 0.116" rgba="0.7064 0.6709 0.4533 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.1625 0.139 0.116" rgba="0.7064 0.6709 0.4533 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.3867 2.766 0.607" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.0365 0.068 0.007" rgba="0.1546 0.115 0.0873 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.0365 0.068 0.007" rgba="0.1546 0.115 0.0873 1"/>
    </body>
    <body name="ent27" mocap="true" pos="5.0515 4.0905 0.607" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0235 0.0235 0.007" rgba="0.6306 0.6335 0.1889 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0235 0.0235 0.007" rgba="0.6306 0.6335 0.1889 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.0773 2.766 0.6465" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.093 0.0555 0.0465" rgba="0.5517 0.821 0.9034 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.093 0.0555 0.0465" rgba="0.5517 0.821 0.9034 1"/>
    </body>
    <body name="ent29" mocap="true" pos="1.5447 5.3443 0.0865" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.051 0.051 0.0565" rgba="0.8866 0.9683 0.877 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.051 0.051 0.0565" rgba="0.8866 0.9683 0.877 1"/>
    </body>
    <body name="ent30" mocap="true" pos="5.5237 0.1403 0.755" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.041 0.0265 0.005" rgba="0.1216 0.5226 0.7344 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.041 0.0265 0.005" rgba="0.1216 0.5226 0.7344 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.1118 1.1723 0.9055" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.046 0.0295 0.0055" rgba="0.2359 0.453 0.8538 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.046 0.0295 0.0055" rgba="0.2359 0.453 0.8538 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.1118 1.5 0.908" euler="0 0 -1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.042 0.079 0.008" rgba="0.0469 0.0836 0.0687 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.042 0.079 0.008" rgba="0.0469 0.0836 0.0687 1"/>
    </body>
    <body name="ent33" mocap="true" pos="0.0773 2.534 0.655" euler="0 0 -1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.05 0.05 0.055" rgba="0.9616 0.8951 0.812 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.05 0.05 0.055" rgba="0.9616 0.8951 0.812 1"/>
    </body>
    <body name="ent34" mocap="true" pos="3.1017 0.233 0.095" euler="0 0 0">
      <geom name="ent34_box" type="box" pos="0 0 -50" size="0.058 0.058 0.005" rgba="0.8882 0.7738 0.866 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 0" size="0.058 0.058 0.005" rgba="0.8882 0.7738 0.866 1"/>
    </body>
    <body name="ent35" mocap="true" pos="1.9553 5.3443 0.089" euler="0 0 3.1416">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.0535 0.0535 0.059" rgba="0.8234 0.9018 0.8479 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.0535 0.0535 0.059" rgba="0.8234 0.9018 0.8479 1"/>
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
    <text name="lacma.seed" data="30"/>
    <text name="lacma.size" data="6 5.5"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="ArmChair"/>
    <text name="lacma.ent06" data="SideTable"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent06 spot=3"/>
    <text name="lacma.ent16" data="Book on=ent02 spot=2"/>
    <text name="lacma.ent17" data="CellPhone on=ent01 spot=2"/>
    <text name="lacma.ent18" data="Mug on=ent03 spot=3"/>
    <text name="lacma.ent19" data="AlarmClock on=ent06 spot=0"/>
    <text name="lacma.ent20" data="Pencil on=ent03 spot=1"/>
    <text name="lacma.ent21" data="CD on=ent13 spot=1"/>
    <text name="lacma.ent22" data="CD on=ent01 spot=3"/>
    <text name="lacma.ent23" data="Pencil on=ent03 spot=2"/>
    <text name="lacma.ent24" data="KeyChain on=ent06 spot=1"/>
    <text name="lacma.ent25" data="Box on=ent01 spot=1"/>
    <text name="lacma.ent26" data="CellPhone on=ent03 spot=0"/>
    <text name="lacma.ent27" data="Watch on=ent00 spot=2"/>
    <text name="lacma.ent28" data="TissueBox on=ent03 spot=4"/>
    <text name="lacma.ent29" data="Mug on=ent10 spot=5"/>
    <text name="lacma.ent30" data="CreditCard on=ent01 spot=5"/>
    <text name="lacma.ent31" data="CreditCard on=ent02 spot=5"/>
    <text name="lacma.ent32" data="CellPhone on=ent02 spot=3"/>
    <text name="lacma.ent33" data="Mug on=ent03 spot=5"/>
    <text name="lacma.ent34" data="CD on=ent13 spot=2"/>
    <text name="lacma.ent35" data="Mug on=ent10 spot=4"/>
  </custom>
  <keyframe>
    <key name="start" qpos="5.75 3.5 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
