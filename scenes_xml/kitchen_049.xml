<mujoco model="kitchen_049">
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
    <light name="sun" directional="true" pos="2.5 2.375 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.5 2.375 0" size="0 0 0.05" rgba="0.6751 0.671 0.5933 1"/>
    <geom name="wall_s" type="box" pos="2.5 -0.05 1.3" size="2.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8872 0.8116 0.7457 1"/>
    <geom name="wall_n" type="box" pos="2.5 4.8 1.3" size="2.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8872 0.8116 0.7457 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.375 1.3" size="0.05 2.375 1.3" contype="0" conaffinity="1" rgba="0.8872 0.8116 0.7457 1"/>
    <geom name="wall_e" type="box" pos="5.05 2.375 1.3" size="0.05 2.375 1.3" contype="0" conaffinity="1" rgba="0.8872 0.8116 0.7457 1"/>
    <geom name="ceiling" type="box" pos="2.5 2.375 2.65" size="2.6 2.475 0.05" group="1" rgba="0.9316 0.8522 0.783 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="4.7 1.15 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="0.89 0.3 0.44" rgba="0.8005 0.6986 0.735 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="0.89 0.3 0.02" rgba="0.6404 0.5589 0.588 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="0.89 0.3 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="3.45 4.397 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.5125 0.353 0.4" rgba="0.7952 0.833 0.9516 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.293 0.46" size="0.5125 0.06 0.46" rgba="0.6361 0.6664 0.7613 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.5125 0.353 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.318 0.6 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.4105 0.318 0.45" rgba="0.278 0.1586 0.2572 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.3805 0.288 0.01" rgba="0.2224 0.1269 0.2058 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.4105 0.318 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2.05 0.309 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.798 0.309 0.44" rgba="0.7156 0.7637 0.6471 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.798 0.309 0.02" rgba="0.5725 0.611 0.5177 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.798 0.309 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3 2.4 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.7315 0.47 0.025" rgba="0.5018 0.3223 0.1285 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.4389 0.282 0.355" rgba="0.4015 0.2578 0.1028 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.7315 0.47 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="1.2 4.571 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.179 0.179 0.26" rgba="0.2684 0.2895 0.3524 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1611 0.1611 0.015" rgba="0.2147 0.2316 0.2819 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.179 0.179 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="2.35 4.555 0" euler="0 0 3.1416">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.501 0.195 0.58" rgba="0.7018 0.5169 0.4976 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.501 0.195 0.02" rgba="0.5615 0.4135 0.3981 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.501 0.195 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.406 1.6 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.391 0.9" size="0.451 0.015 0.9" rgba="0.9391 0.8361 0.98 1"/>
      <geom name="ent10_left" type="box" pos="-0.436 0 0.9" size="0.015 0.406 0.9" rgba="0.9391 0.8361 0.98 1"/>
      <geom name="ent10_right" type="box" pos="0.436 0 0.9" size="0.015 0.406 0.9" rgba="0.9391 0.8361 0.98 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.421 0.376 0.015" rgba="0.9391 0.8361 0.98 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.421 0.376 0.015" rgba="0.9391 0.8361 0.98 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.451 0.406 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.451 0.406 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="45.1" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.451 0.015 0.9" size="0.451 0.015 0.9" rgba="0.7982 0.7107 0.833 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="2.5935 0.1705 0.92" euler="0 0 0">
      <geom name="ent11_back" type="box" pos="0 -0.1555 0.16" size="0.2345 0.015 0.16" rgba="0.0999 0.0996 0.1804 1"/>
      <geom name="ent11_left" type="box" pos="-0.2195 0 0.16" size="0.015 0.1705 0.16" rgba="0.0999 0.0996 0.1804 1"/>
      <geom name="ent11_right" type="box" pos="0.2195 0 0.16" size="0.015 0.1705 0.16" rgba="0.0999 0.0996 0.1804 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.2045 0.1405 0.015" rgba="0.0999 0.0996 0.1804 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2045 0.1405 0.015" rgba="0.0999 0.0996 0.1804 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.2345 0.1705 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2345 0.1705 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.44" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2345 0.015 0.16" size="0.2345 0.015 0.16" rgba="0.0849 0.0847 0.1533 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="3.35 0.217 0" euler="0 0 0">
      <geom name="ent12_back" type="box" pos="0 -0.202 0.425" size="0.2605 0.015 0.425" rgba="0.6948 0.4969 0.3577 1"/>
      <geom name="ent12_left" type="box" pos="-0.2455 0 0.425" size="0.015 0.217 0.425" rgba="0.6948 0.4969 0.3577 1"/>
      <geom name="ent12_right" type="box" pos="0.2455 0 0.425" size="0.015 0.217 0.425" rgba="0.6948 0.4969 0.3577 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.2305 0.187 0.015" rgba="0.6948 0.4969 0.3577 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.2305 0.187 0.015" rgba="0.6948 0.4969 0.3577 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.2605 0.217 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.2605 0.217 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="41.77" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.2605 0.015 0.425" size="0.2605 0.015 0.425" rgba="0.5906 0.4223 0.304 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="0.222 3.8 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.207 0.35" size="0.2445 0.015 0.35" rgba="0.6183 0.3415 0.2448 1"/>
      <geom name="ent13_left" type="box" pos="-0.2295 0 0.35" size="0.015 0.222 0.35" rgba="0.6183 0.3415 0.2448 1"/>
      <geom name="ent13_right" type="box" pos="0.2295 0 0.35" size="0.015 0.222 0.35" rgba="0.6183 0.3415 0.2448 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2145 0.192 0.015" rgba="0.6183 0.3415 0.2448 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2145 0.192 0.015" rgba="0.6183 0.3415 0.2448 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2445 0.222 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.237 0.35" size="0.2445 0.015 0.35" rgba="0.5256 0.2903 0.2081 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.1845 0.192 0.015" rgba="0.4328 0.2391 0.1714 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="4.7845 3.8 0" euler="0 0 1.5708">
      <geom name="ent14_back" type="box" pos="0 -0.2005 0.35" size="0.237 0.015 0.35" rgba="0.545 0.3921 0.2941 1"/>
      <geom name="ent14_left" type="box" pos="-0.222 0 0.35" size="0.015 0.2155 0.35" rgba="0.545 0.3921 0.2941 1"/>
      <geom name="ent14_right" type="box" pos="0.222 0 0.35" size="0.015 0.2155 0.35" rgba="0.545 0.3921 0.2941 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.207 0.1855 0.015" rgba="0.545 0.3921 0.2941 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.207 0.1855 0.015" rgba="0.545 0.3921 0.2941 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.237 0.2155 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.2305 0.35" size="0.237 0.015 0.35" rgba="0.4632 0.3333 0.25 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.177 0.1855 0.015" rgba="0.3815 0.2745 0.2059 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="3.7917 4.1905 0.9605" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.043 0.107 0.1605" rgba="0.7441 0.673 0.8281 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.043 0.107 0.1605" rgba="0.7441 0.673 0.8281 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.016 4.4575 1.242" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.042 0.042 0.042" rgba="0.8278 0.1138 0.1617 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.042 0.042 0.042" rgba="0.8278 0.1138 0.1617 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.35 4.6525 1.234" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.087 0.087 0.034" rgba="0.2702 0.423 0.828 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.087 0.087 0.034" rgba="0.2702 0.423 0.828 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.235 2.8877 0.8135" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0485 0.0485 0.0535" rgba="0.9625 0.8964 0.8738 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0485 0.0485 0.0535" rgba="0.9625 0.8964 0.8738 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.235 1.9123 0.7695" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.139 0.0185 0.0095" rgba="0.646 0.6919 0.6804 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.139 0.0185 0.0095" rgba="0.646 0.6919 0.6804 1"/>
    </body>
    <body name="ent20" mocap="true" pos="4.55 1.7433 0.9575" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0535 0.0375 0.0375" rgba="0.5561 0.4025 0.2119 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0535 0.0375 0.0375" rgba="0.5561 0.4025 0.2119 1"/>
    </body>
    <body name="ent21" mocap="true" pos="4.85 1.15 0.935" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.124 0.124 0.015" rgba="0.98 0.98 0.98 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.124 0.124 0.015" rgba="0.98 0.98 0.98 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.765 1.9123 0.789" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.024 0.024 0.029" rgba="0.98 0.8651 0.9106 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.024 0.024 0.029" rgba="0.98 0.8651 0.9106 1"/>
    </body>
    <body name="ent23" mocap="true" pos="4.85 0.5567 1.002" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.1185 0.1185 0.082" rgba="0.4821 0.5213 0.5923 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.1185 0.1185 0.082" rgba="0.4821 0.5213 0.5923 1"/>
    </body>
    <body name="ent24" mocap="true" pos="3.235 2.4 0.813" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.048 0.048 0.053" rgba="0.9602 0.83 0.832 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.048 0.048 0.053" rgba="0.9602 0.83 0.832 1"/>
    </body>
    <body name="ent25" mocap="true" pos="1.518 0.1545 0.948" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.1405 0.0375 0.028" rgba="0.3191 0.2219 0.3424 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.1405 0.0375 0.028" rgba="0.3191 0.2219 0.3424 1"/>
    </body>
    <body name="ent26" mocap="true" pos="2.684 4.4575 1.21" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.1485 0.02 0.01" rgba="0.6529 0.7793 0.789 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.1485 0.02 0.01" rgba="0.6529 0.7793 0.789 1"/>
    </body>
    <body name="ent27" mocap="true" pos="4.85 1.7433 0.9295" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.143 0.038 0.0095" rgba="0.2504 0.2485 0.1914 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.143 0.038 0.0095" rgba="0.2504 0.2485 0.1914 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.016 4.6525 1.209" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.136 0.018 0.009" rgba="0.6493 0.756 0.7065 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.136 0.018 0.009" rgba="0.6493 0.756 0.7065 1"/>
    </body>
    <body name="ent29" mocap="true" pos="4.55 0.5567 1.073" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.041 0.041 0.153" rgba="0.1533 0.4002 0.1522 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.041 0.041 0.153" rgba="0.1533 0.4002 0.1522 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.594 1.3193 0.919" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.0785 0.0785 0.069" rgba="0.4341 0.7904 0.3695 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.0785 0.0785 0.069" rgba="0.4341 0.7904 0.3695 1"/>
    </body>
    <body name="ent31" mocap="true" pos="2.35 4.4575 1.207" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.094 0.014 0.007" rgba="0.8559 0.7774 0.8528 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.094 0.014 0.007" rgba="0.8559 0.7774 0.8528 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.218 1.6 0.9215" euler="0 0 -1.5708">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.082 0.082 0.0715" rgba="0.3768 0.7201 0.3019 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.082 0.082 0.0715" rgba="0.3768 0.7201 0.3019 1"/>
    </body>
    <body name="ent33" mocap="true" pos="2.05 0.4635 1.009" euler="0 0 0">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.0345 0.0345 0.089" rgba="0.4459 0.6991 0.4334 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.0345 0.0345 0.089" rgba="0.4459 0.6991 0.4334 1"/>
    </body>
    <body name="ent34" mocap="true" pos="2.765 2.8877 0.771" euler="0 0 1.5708">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.1645 0.022 0.011" rgba="0.6221 0.7757 0.7101 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.1645 0.022 0.011" rgba="0.6221 0.7757 0.7101 1"/>
    </body>
    <body name="ent35" mocap="true" pos="3.1083 4.4835 0.8195" euler="0 0 3.1416">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.049 0.0345 0.0195" rgba="0.9757 0.8721 0.1861 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.049 0.0345 0.0195" rgba="0.9757 0.8721 0.1861 1"/>
    </body>
    <body name="ent36" mocap="true" pos="2.765 2.4 0.8355" euler="0 0 1.5708">
      <geom name="ent36_box" type="box" pos="0 0 -50" size="0.086 0.086 0.0755" rgba="0.3954 0.7919 0.2668 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 0" size="0.086 0.086 0.0755" rgba="0.3954 0.7919 0.2668 1"/>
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
    <text name="lacma.seed" data="49"/>
    <text name="lacma.size" data="5 4.75"/>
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
    <text name="lacma.ent15" data="Faucet on=ent01 spot=1"/>
    <text name="lacma.ent16" data="Apple on=ent06 spot=2"/>
    <text name="lacma.ent17" data="Bowl on=ent06 spot=3"/>
    <text name="lacma.ent18" data="Mug on=ent04 spot=5"/>
    <text name="lacma.ent19" data="Knife on=ent04 spot=4"/>
    <text name="lacma.ent20" data="Potato on=ent00 spot=2"/>
    <text name="lacma.ent21" data="Plate on=ent00 spot=3"/>
    <text name="lacma.ent22" data="Egg on=ent04 spot=1"/>
    <text name="lacma.ent23" data="Pot on=ent00 spot=4"/>
    <text name="lacma.ent24" data="Mug on=ent04 spot=3"/>
    <text name="lacma.ent25" data="Ladle on=ent03 spot=4"/>
    <text name="lacma.ent26" data="Knife on=ent06 spot=1"/>
    <text name="lacma.ent27" data="Spatula on=ent00 spot=5"/>
    <text name="lacma.ent28" data="Knife on=ent06 spot=5"/>
    <text name="lacma.ent29" data="WineBottle on=ent00 spot=1"/>
    <text name="lacma.ent30" data="Lettuce on=ent10 spot=2"/>
    <text name="lacma.ent31" data="ButterKnife on=ent06 spot=0"/>
    <text name="lacma.ent32" data="Lettuce on=ent10 spot=3"/>
    <text name="lacma.ent33" data="SoapBottle on=ent03 spot=0"/>
    <text name="lacma.ent34" data="Knife on=ent04 spot=2"/>
    <text name="lacma.ent35" data="DishSponge on=ent01 spot=5"/>
    <text name="lacma.ent36" data="Lettuce on=ent04 spot=0"/>
  </custom>
  <keyframe>
    <key name="start" qpos="0.5 3.25 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
