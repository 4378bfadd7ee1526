<mujoco model="bathroom_019">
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
    <light name="sun" directional="true" pos="1.625 1.875 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.625 1.875 0" size="0 0 0.05" rgba="0.7847 0.8163 0.8603 1"/>
    <geom name="wall_s" type="box" pos="1.625 -0.05 1.3" size="1.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8043 0.7894 0.8553 1"/>
    <geom name="wall_n" type="box" pos="1.625 3.8 1.3" size="1.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8043 0.7894 0.8553 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.8043 0.7894 0.8553 1"/>
    <geom name="wall_e" type="box" pos="3.3 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.8043 0.7894 0.8553 1"/>
    <geom name="ceiling" type="box" pos="1.625 1.875 2.65" size="1.725 1.975 0.05" group="1" rgba="0.8445 0.8289 0.8981 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="1 3.3775 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1437 0.2725 0.21" rgba="0.9619 0.9188 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.2725 0.375" size="0.2395 0.1 0.375" rgba="0.7695 0.735 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.2395 0.3725 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.272 3 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.395 0.272 0.4" rgba="0.7714 0.8892 0.9178 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.212 0.46" size="0.395 0.06 0.46" rgba="0.6172 0.7114 0.7342 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.395 0.272 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.1 0.4315 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.863 0.4315 0.075" rgba="0.98 0.8984 0.98 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.3815 0.275" size="0.863 0.05 0.275" rgba="0.784 0.7188 0.784 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.863 0.4315 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2.2 3.4255 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.807 0.3245 0.44" rgba="0.7121 0.756 0.7537 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.807 0.3245 0.02" rgba="0.5697 0.6048 0.603 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.807 0.3245 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.1995 1.55 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1995 0.1995 0.26" rgba="0.363 0.3162 0.2363 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1796 0.1796 0.015" rgba="0.2904 0.2529 0.1891 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1995 0.1995 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.066 2.1 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 -0.046 0.85" size="0.2195 0.02 0.25" rgba="0.7096 0.7718 0.7232 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.2195 0.066 0.02" rgba="0.5677 0.6175 0.5785 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.2195 0.066 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="2.85 0.241 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.226 0.425" size="0.289 0.015 0.425" rgba="0.5967 0.4259 0.3485 1"/>
      <geom name="ent10_left" type="box" pos="-0.274 0 0.425" size="0.015 0.241 0.425" rgba="0.5967 0.4259 0.3485 1"/>
      <geom name="ent10_right" type="box" pos="0.274 0 0.425" size="0.015 0.241 0.425" rgba="0.5967 0.4259 0.3485 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.259 0.211 0.015" rgba="0.5967 0.4259 0.3485 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.259 0.211 0.015" rgba="0.5967 0.4259 0.3485 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.289 0.241 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.289 0.241 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.17" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.289 0.015 0.425" size="0.289 0.015 0.425" rgba="0.5072 0.3621 0.2962 1" mass="1"/>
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
    <body name="ent13" pos="2.994 2.25 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.241 0.35" size="0.282 0.015 0.35" rgba="0.4956 0.3719 0.3584 1"/>
      <geom name="ent13_left" type="box" pos="-0.267 0 0.35" size="0.015 0.256 0.35" rgba="0.4956 0.3719 0.3584 1"/>
      <geom name="ent13_right" type="box" pos="0.267 0 0.35" size="0.015 0.256 0.35" rgba="0.4956 0.3719 0.3584 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.252 0.226 0.015" rgba="0.4956 0.3719 0.3584 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.252 0.226 0.015" rgba="0.4956 0.3719 0.3584 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.282 0.256 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.271 0.35" size="0.282 0.015 0.35" rgba="0.4213 0.3161 0.3046 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.222 0.226 0.015" rgba="0.3469 0.2603 0.2509 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.226 3.2633 0.9525" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0405 0.1015 0.1525" rgba="0.7848 0.8282 0.7225 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0405 0.1015 0.1525" rgba="0.7848 0.8282 0.7225 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.438 2.7367 0.815" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.0445 0.0295 0.015" rgba="0.9455 0.7689 0.8283 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.0445 0.0295 0.015" rgba="0.9455 0.7689 0.8283 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.5247 0.6722 0.1605" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.1285 0.1285 0.0105" rgba="0.5993 0.3667 0.6469 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.1285 0.1285 0.0105" rgba="0.5993 0.3667 0.6469 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.738 3.5877 0.97" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.05 0.05 0.05" rgba="0.8911 0.9537 0.98 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.05 0.05 0.05" rgba="0.8911 0.9537 0.98 1"/>
    </body>
    <body name="ent19" mocap="true" pos="1.0719 3.4592 0.551" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.042 0.042 0.131" rgba="0.1318 0.4586 0.9738 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.042 0.042 0.131" rgba="0.1318 0.4586 0.9738 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.066 2.1366 1.2735" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.1525 0.0255 0.2035" rgba="0.2902 0.6366 0.8506 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.1525 0.0255 0.2035" rgba="0.2902 0.6366 0.8506 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.2 3.2633 0.984" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.032 0.032 0.064" rgba="0.98 0.9278 0.7307 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.032 0.032 0.064" rgba="0.98 0.9278 0.7307 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.738 3.2633 0.9945" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0375 0.0375 0.0745" rgba="0.98 0.8206 0.7505 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0375 0.0375 0.0745" rgba="0.98 0.8206 0.7505 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.2 3.5877 0.971" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.1015 0.061 0.051" rgba="0.5847 0.8151 0.871 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.1015 0.061 0.051" rgba="0.5847 0.8151 0.871 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.6753 0.6722 0.1595" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.1165 0.1165 0.0095" rgba="0.5594 0.3454 0.6314 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.1165 0.1165 0.0095" rgba="0.5594 0.3454 0.6314 1"/>
    </body>
    <body name="ent25" mocap="true" pos="1.1 0.2907 0.376" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0755 0.0755 0.226" rgba="0.5793 0.2328 0.026 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0755 0.0755 0.226" rgba="0.5793 0.2328 0.026 1"/>
    </body>
    <body name="ent26" mocap="true" pos="1.662 3.2633 0.971" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.102 0.061 0.051" rgba="0.6712 0.7001 0.8818 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.102 0.061 0.051" rgba="0.6712 0.7001 0.8818 1"/>
    </body>
    <body name="ent27" mocap="true" pos="1.0719 3.2775 0.55" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0415 0.0415 0.13" rgba="0.1507 0.4327 0.9787 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0415 0.0415 0.13" rgba="0.1507 0.4327 0.9787 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.9281 3.4592 0.533" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.036 0.036 0.113" rgba="0.1871 0.4275 0.9021 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.036 0.036 0.113" rgba="0.1871 0.4275 0.9021 1"/>
    </body>
    <body name="ent29" mocap="true" pos="1.6753 0.2907 0.396" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.082 0.082 0.246" rgba="0.458 0.2752 0.0607 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.082 0.082 0.246" rgba="0.458 0.2752 0.0607 1"/>
    </body>
    <body name="ent30" mocap="true" pos="1.0719 3.0958 0.5075" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.034 0.034 0.0875" rgba="0.4783 0.6784 0.3509 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.034 0.034 0.0875" rgba="0.4783 0.6784 0.3509 1"/>
    </body>
    <body name="ent31" mocap="true" pos="1.662 3.5877 1.0105" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.035 0.035 0.0905" rgba="0.3417 0.694 0.4422 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.035 0.035 0.0905" rgba="0.3417 0.694 0.4422 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.9281 3.0958 0.5155" euler="0 0 3.1416">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.037 0.037 0.0955" rgba="0.3356 0.723 0.3708 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.0955" rgba="0.3356 0.723 0.3708 1"/>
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
    <text name="lacma.seed" data="19"/>
    <text name="lacma.size" data="3.25 3.75"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=4"/>
    <text name="lacma.ent16" data="SoapBar on=ent01 spot=2"/>
    <text name="lacma.ent17" data="Cloth on=ent02 spot=1"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent03 spot=4"/>
    <text name="lacma.ent19" data="SprayBottle on=ent00 spot=4"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=0"/>
    <text name="lacma.ent21" data="Candle on=ent03 spot=0"/>
    <text name="lacma.ent22" data="Candle on=ent03 spot=1"/>
    <text name="lacma.ent23" data="TissueBox on=ent03 spot=3"/>
    <text name="lacma.ent24" data="Cloth on=ent02 spot=2"/>
    <text name="lacma.ent25" data="Plunger on=ent02 spot=3"/>
    <text name="lacma.ent26" data="TissueBox on=ent03 spot=2"/>
    <text name="lacma.ent27" data="SprayBottle on=ent00 spot=2"/>
    <text name="lacma.ent28" data="SprayBottle on=ent00 spot=5"/>
    <text name="lacma.ent29" data="Plunger on=ent02 spot=5"/>
    <text name="lacma.ent30" data="SoapBottle on=ent00 spot=0"/>
    <text name="lacma.ent31" data="SoapBottle on=ent03 spot=5"/>
    <text name="lacma.ent32" data="SoapBottle on=ent00 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.25 1.75 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
