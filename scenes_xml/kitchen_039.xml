<mujoco model="kitchen_039">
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
    <light name="sun" directional="true" pos="2.875 2.875 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.875 2.875 0" size="0 0 0.05" rgba="0.6776 0.6494 0.6602 1"/>
    <geom name="wall_s" type="box" pos="2.875 -0.05 1.3" size="2.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8107 0.8665 0.8037 1"/>
    <geom name="wall_n" type="box" pos="2.875 5.8 1.3" size="2.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8107 0.8665 0.8037 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.875 1.3" size="0.05 2.875 1.3" contype="0" conaffinity="1" rgba="0.8107 0.8665 0.8037 1"/>
    <geom name="wall_e" type="box" pos="5.8 2.875 1.3" size="0.05 2.875 1.3" contype="0" conaffinity="1" rgba="0.8107 0.8665 0.8037 1"/>
    <geom name="ceiling" type="box" pos="2.875 2.875 2.65" size="2.975 2.975 0.05" group="1" rgba="0.8513 0.9099 0.8439 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="5 0.268 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="0.621 0.268 0.44" rgba="0.8521 0.7034 0.743 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="0.621 0.268 0.02" rgba="0.6817 0.5627 0.5944 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="0.621 0.268 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.322 4.85 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.467 0.322 0.4" rgba="0.8662 0.8027 0.8357 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.262 0.46" size="0.467 0.06 0.46" rgba="0.6929 0.6422 0.6686 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.467 0.322 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="5.4385 1.4 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.402 0.3115 0.45" rgba="0.1935 0.162 0.1788 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.372 0.2815 0.01" rgba="0.1548 0.1296 0.1431 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.402 0.3115 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2.1 0.328 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.1695 0.328 0.44" rgba="0.7682 0.8172 0.6671 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.1695 0.328 0.02" rgba="0.6146 0.6537 0.5337 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.1695 0.328 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.9 3.1 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.723 0.465 0.025" rgba="0.5498 0.2858 0.1472 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.4338 0.279 0.355" rgba="0.4398 0.2287 0.1178 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.723 0.465 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="5.45 5.5975 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1525 0.1525 0.26" rgba="0.3195 0.2838 0.2878 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1373 0.1373 0.015" rgba="0.2556 0.227 0.2302 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1525 0.1525 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.1675 1.65 0" euler="0 0 -1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.4305 0.1675 0.58" rgba="0.7179 0.5076 0.437 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.4305 0.1675 0.02" rgba="0.5743 0.4061 0.3496 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.4305 0.1675 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3.85 0.334 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.319 0.9" size="0.371 0.015 0.9" rgba="0.9408 0.9068 0.8513 1"/>
      <geom name="ent10_left" type="box" pos="-0.356 0 0.9" size="0.015 0.334 0.9" rgba="0.9408 0.9068 0.8513 1"/>
      <geom name="ent10_right" type="box" pos="0.356 0 0.9" size="0.015 0.334 0.9" rgba="0.9408 0.9068 0.8513 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.341 0.304 0.015" rgba="0.9408 0.9068 0.8513 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.341 0.304 0.015" rgba="0.9408 0.9068 0.8513 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.371 0.334 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.371 0.334 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="43.52" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.371 0.015 0.9" size="0.371 0.015 0.9" rgba="0.7997 0.7708 0.7236 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="5.3605 0.175 0.92" euler="0 0 0">
      <geom name="ent11_back" type="box" pos="0 -0.16 0.16" size="0.2405 0.015 0.16" rgba="0.1925 0.1635 0.2055 1"/>
      <geom name="ent11_left" type="box" pos="-0.2255 0 0.16" size="0.015 0.175 0.16" rgba="0.1925 0.1635 0.2055 1"/>
      <geom name="ent11_right" type="box" pos="0.2255 0 0.16" size="0.015 0.175 0.16" rgba="0.1925 0.1635 0.2055 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.2105 0.145 0.015" rgba="0.1925 0.1635 0.2055 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2105 0.145 0.015" rgba="0.1925 0.1635 0.2055 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.2405 0.175 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2405 0.175 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.51" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2405 0.015 0.16" size="0.2405 0.015 0.16" rgba="0.1636 0.139 0.1747 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="5.507 2.8 0" euler="0 0 1.5708">
      <geom name="ent12_back" type="box" pos="0 -0.228 0.425" size="0.2915 0.015 0.425" rgba="0.5796 0.4767 0.3859 1"/>
      <geom name="ent12_left" type="box" pos="-0.2765 0 0.425" size="0.015 0.243 0.425" rgba="0.5796 0.4767 0.3859 1"/>
      <geom name="ent12_right" type="box" pos="0.2765 0 0.425" size="0.015 0.243 0.425" rgba="0.5796 0.4767 0.3859 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.2615 0.213 0.015" rgba="0.5796 0.4767 0.3859 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.2615 0.213 0.015" rgba="0.5796 0.4767 0.3859 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.2915 0.243 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.2915 0.243 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="42.21" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.2915 0.015 0.425" size="0.2915 0.015 0.425" rgba="0.4926 0.4052 0.328 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="4.1 5.5055 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.2295 0.35" size="0.269 0.015 0.35" rgba="0.5825 0.4789 0.3329 1"/>
      <geom name="ent13_left" type="box" pos="-0.254 0 0.35" size="0.015 0.2445 0.35" rgba="0.5825 0.4789 0.3329 1"/>
      <geom name="ent13_right" type="box" pos="0.254 0 0.35" size="0.015 0.2445 0.35" rgba="0.5825 0.4789 0.3329 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.239 0.2145 0.015" rgba="0.5825 0.4789 0.3329 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.239 0.2145 0.015" rgba="0.5825 0.4789 0.3329 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.269 0.2445 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2595 0.35" size="0.269 0.015 0.35" rgba="0.4951 0.4071 0.283 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.209 0.2145 0.015" rgba="0.4077 0.3352 0.2331 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="4.8 5.5355 0" euler="0 0 3.1416">
      <geom name="ent14_back" type="box" pos="0 -0.1995 0.35" size="0.236 0.015 0.35" rgba="0.5968 0.352 0.3621 1"/>
      <geom name="ent14_left" type="box" pos="-0.221 0 0.35" size="0.015 0.2145 0.35" rgba="0.5968 0.352 0.3621 1"/>
      <geom name="ent14_right" type="box" pos="0.221 0 0.35" size="0.015 0.2145 0.35" rgba="0.5968 0.352 0.3621 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.206 0.1845 0.015" rgba="0.5968 0.352 0.3621 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.206 0.1845 0.015" rgba="0.5968 0.352 0.3621 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.236 0.2145 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.2295 0.35" size="0.236 0.015 0.35" rgba="0.5073 0.2992 0.3078 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.176 0.1845 0.015" rgba="0.4178 0.2464 0.2535 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="0.251 4.85 0.949" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0395 0.0995 0.149" rgba="0.7364 0.7692 0.7478 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0395 0.0995 0.149" rgba="0.7364 0.7692 0.7478 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.9 3.3325 0.801" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.041 0.041 0.041" rgba="0.8146 0.103 0.0678 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.041 0.041 0.041" rgba="0.8146 0.103 0.0678 1"/>
    </body>
    <body name="ent17" mocap="true" pos="3.382 3.3325 0.792" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.0825 0.0825 0.032" rgba="0.2882 0.5777 0.8988 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.0825 0.0825 0.032" rgba="0.2882 0.5777 0.8988 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.2513 1.363 1.2565" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0515 0.0515 0.0565" rgba="0.8939 0.9581 0.8148 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0515 0.0515 0.0565" rgba="0.8939 0.9581 0.8148 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.382 2.8675 0.77" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.1495 0.02 0.01" rgba="0.6585 0.7586 0.773 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.1495 0.02 0.01" rgba="0.6585 0.7586 0.773 1"/>
    </body>
    <body name="ent20" mocap="true" pos="2.418 3.3325 0.7945" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.049 0.0345 0.0345" rgba="0.6179 0.4794 0.2895 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.049 0.0345 0.0345" rgba="0.6179 0.4794 0.2895 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.418 2.8675 0.775" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.1265 0.1265 0.015" rgba="0.98 0.9698 0.9159 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.1265 0.1265 0.015" rgba="0.98 0.9698 0.9159 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.0746 0.328 0.9495" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0245 0.0245 0.0295" rgba="0.9356 0.9627 0.8003 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0245 0.0245 0.0295" rgba="0.9356 0.9627 0.8003 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.2513 1.65 1.245" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0225 0.0225 0.045" rgba="0.1338 0.0833 0.0223 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0225 0.0225 0.045" rgba="0.1338 0.0833 0.0223 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.9051 0.328 0.9765" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0375 0.0375 0.0565" rgba="0.7397 0.9007 0.9286 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0375 0.0375 0.0565" rgba="0.7397 0.9007 0.9286 1"/>
    </body>
    <body name="ent25" mocap="true" pos="4.586 0.134 0.934" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.1185 0.1185 0.014" rgba="0.98 0.9567 0.9221 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.1185 0.1185 0.014" rgba="0.98 0.9567 0.9221 1"/>
    </body>
    <body name="ent26" mocap="true" pos="4.888 5.4125 0.1" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.084 0.02 0.01" rgba="0.777 0.7655 0.7817 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.084 0.02 0.01" rgba="0.777 0.7655 0.7817 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.2949 0.328 1.032" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.1015 0.0815 0.112" rgba="0.5354 0.5637 0.7277 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.1015 0.0815 0.112" rgba="0.5354 0.5637 0.7277 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.6847 0.328 0.934" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.118 0.118 0.014" rgba="0.98 0.9101 0.98 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.118 0.118 0.014" rgba="0.98 0.9101 0.98 1"/>
    </body>
    <body name="ent29" mocap="true" pos="1.1254 0.328 0.9305" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.09 0.021 0.0105" rgba="0.6978 0.7149 0.7631 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.09 0.021 0.0105" rgba="0.6978 0.7149 0.7631 1"/>
    </body>
    <body name="ent30" mocap="true" pos="5 0.402 1.001" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.0315 0.0315 0.081" rgba="0.3987 0.7744 0.3419 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.0315 0.0315 0.081" rgba="0.3987 0.7744 0.3419 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.0837 1.937 1.2095" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.142 0.038 0.0095" rgba="0.232 0.2592 0.2493 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.142 0.038 0.0095" rgba="0.232 0.2592 0.2493 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.0837 1.363 1.245" euler="0 0 -1.5708">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.0225 0.0225 0.045" rgba="0.9672 0.9732 0.98 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.0225 0.0225 0.045" rgba="0.9672 0.9732 0.98 1"/>
    </body>
    <body name="ent33" mocap="true" pos="4.586 0.402 0.935" euler="0 0 0">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.127 0.127 0.015" rgba="0.98 0.9282 0.9362 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.127 0.127 0.015" rgba="0.98 0.9282 0.9362 1"/>
    </body>
    <body name="ent34" mocap="true" pos="2.9 2.8675 0.771" euler="0 0 0">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.162 0.0215 0.011" rgba="0.6564 0.6929 0.7494 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.162 0.0215 0.011" rgba="0.6564 0.6929 0.7494 1"/>
    </body>
    <body name="ent35" mocap="true" pos="0.2513 1.937 1.2295" euler="0 0 -1.5708">
      <geom name="ent35_box" type="box" pos="0 0 -50" size="0.0245 0.0245 0.0295" rgba="0.8849 0.9748 0.8544 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 0" size="0.0245 0.0245 0.0295" rgba="0.8849 0.9748 0.8544 1"/>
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
    <text name="lacma.seed" data="39"/>
    <text name="lacma.size" data="5.75 5.75"/>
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
    <text name="lacma.ent16" data="Apple on=ent04 spot=0"/>
    <text name="lacma.ent17" data="Bowl on=ent04 spot=2"/>
    <text name="lacma.ent18" data="Mug on=ent06 spot=2"/>
    <text name="lacma.ent19" data="Knife on=ent04 spot=5"/>
    <text name="lacma.ent20" data="Potato on=ent04 spot=1"/>
    <text name="lacma.ent21" data="Plate on=ent04 spot=4"/>
    <text name="lacma.ent22" data="Egg on=ent03 spot=5"/>
    <text name="lacma.ent23" data="PepperShaker on=ent06 spot=0"/>
    <text name="lacma.ent24" data="Cup on=ent03 spot=0"/>
    <text name="lacma.ent25" data="Plate on=ent00 spot=4"/>
    <text name="lacma.ent26" data="Spoon on=ent14 spot=0"/>
    <text name="lacma.ent27" data="Kettle on=ent03 spot=1"/>
    <text name="lacma.ent28" data="Plate on=ent03 spot=3"/>
    <text name="lacma.ent29" data="Spoon on=ent03 spot=4"/>
    <text name="lacma.ent30" data="SoapBottle on=ent00 spot=0"/>
    <text name="lacma.ent31" data="Spatula on=ent06 spot=4"/>
    <text name="lacma.ent32" data="SaltShaker on=ent06 spot=5"/>
    <text name="lacma.ent33" data="Plate on=ent00 spot=1"/>
    <text name="lacma.ent34" data="Knife on=ent04 spot=3"/>
    <text name="lacma.ent35" data="Egg on=ent06 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="4.75 1.25 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
