<mujoco model="bedroom_042">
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
    <light name="sun" directional="true" pos="2.875 2.625 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.875 2.625 0" size="0 0 0.05" rgba="0.5402 0.5174 0.365 1"/>
    <geom name="wall_s" type="box" pos="2.875 -0.05 1.3" size="2.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.9114 0.7968 0.7817 1"/>
    <geom name="wall_n" type="box" pos="2.875 5.3 1.3" size="2.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.9114 0.7968 0.7817 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.625 1.3" size="0.05 2.625 1.3" contype="0" conaffinity="1" rgba="0.9114 0.7968 0.7817 1"/>
    <geom name="wall_e" type="box" pos="5.8 2.625 1.3" size="0.05 2.625 1.3" contype="0" conaffinity="1" rgba="0.9114 0.7968 0.7817 1"/>
    <geom name="ceiling" type="box" pos="2.875 2.625 2.65" size="2.975 2.725 0.05" group="1" rgba="0.9569 0.8366 0.8208 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="1.75 0.8625 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.69 0.8125 0.3" rgba="0.8951 0.925 0.9375 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.8125 0.5" size="0.69 0.05 0.5" rgba="0.7161 0.74 0.75 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.69 0.8625 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="3.1 0.297 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.5935 0.297 0.025" rgba="0.4686 0.3434 0.2607 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.3561 0.1782 0.35" rgba="0.3749 0.2747 0.2085 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.5935 0.297 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="5.477 2.45 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.601 0.273 0.43" rgba="0.4576 0.2844 0.2169 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.601 0.273 0.02" rgba="0.3661 0.2276 0.1735 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.601 0.273 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="1.55 5.028 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.222 0.222 0.025" rgba="0.6663 0.3717 0.2841 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1332 0.1332 0.275" rgba="0.533 0.2973 0.2272 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.222 0.222 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="4.95 0.1775 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.4565 0.1775 0.58" rgba="0.5978 0.478 0.3504 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.4565 0.1775 0.02" rgba="0.4783 0.3824 0.2803 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.4565 0.1775 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.55 5.0585 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1915 0.1915 0.26" rgba="0.3103 0.372 0.2772 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1724 0.1724 0.015" rgba="0.2483 0.2976 0.2217 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1915 0.1915 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="5.267 1.25 0" euler="0 0 1.5708">
      <geom name="ent06_v0" type="box" pos="0 0.1 0.225" size="0.483 0.383 0.225" rgba="0.5756 0.2601 0.2421 1"/>
      <geom name="ent06_v1" type="box" pos="0 -0.383 0.4" size="0.483 0.1 0.4" rgba="0.4605 0.2081 0.1937 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.4" size="0.483 0.483 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="0.27 1.05 0" euler="0 0 -1.5708">
      <geom name="ent07_v0" type="box" pos="0 0 0.575" size="0.27 0.27 0.025" rgba="0.594 0.5006 0.3776 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.275" size="0.162 0.162 0.275" rgba="0.4752 0.4005 0.3021 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.3" size="0.27 0.27 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="4.95 4.987 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.248 0.425" size="0.3155 0.015 0.425" rgba="0.5868 0.532 0.3891 1"/>
      <geom name="ent10_left" type="box" pos="-0.3005 0 0.425" size="0.015 0.263 0.425" rgba="0.5868 0.532 0.3891 1"/>
      <geom name="ent10_right" type="box" pos="0.3005 0 0.425" size="0.015 0.263 0.425" rgba="0.5868 0.532 0.3891 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2855 0.233 0.015" rgba="0.5868 0.532 0.3891 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2855 0.233 0.015" rgba="0.5868 0.532 0.3891 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.3155 0.263 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3155 0.263 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.57" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3155 0.015 0.425" size="0.3155 0.015 0.425" rgba="0.4988 0.4522 0.3308 1" mass="1"/>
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
    <body name="ent13" pos="3.85 5.001 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.234 0.35" size="0.274 0.015 0.35" rgba="0.5206 0.4249 0.3503 1"/>
      <geom name="ent13_left" type="box" pos="-0.259 0 0.35" size="0.015 0.249 0.35" rgba="0.5206 0.4249 0.3503 1"/>
      <geom name="ent13_right" type="box" pos="0.259 0 0.35" size="0.015 0.249 0.35" rgba="0.5206 0.4249 0.3503 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.244 0.219 0.015" rgba="0.5206 0.4249 0.3503 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.244 0.219 0.015" rgba="0.5206 0.4249 0.3503 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.274 0.249 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.264 0.35" size="0.274 0.015 0.35" rgba="0.4425 0.3611 0.2978 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.214 0.219 0.015" rgba="0.3644 0.2974 0.2452 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.405 1.05 0.81" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1025 0.1025 0.21" rgba="0.9064 0.9188 0.5345 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1025 0.1025 0.21" rgba="0.9064 0.9188 0.5345 1"/>
    </body>
    <body name="ent16" mocap="true" pos="5.3405 2.45 0.9195" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1085 0.079 0.0195" rgba="0.5934 0.1978 0.3225 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1085 0.079 0.0195" rgba="0.5934 0.1978 0.3225 1"/>
    </body>
    <body name="ent17" mocap="true" pos="5.6135 2.8507 0.907" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0365 0.069 0.007" rgba="0.1505 0.1785 0.0844 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0365 0.069 0.007" rgba="0.1505 0.1785 0.0844 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.405 1.23 0.653" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.048 0.048 0.053" rgba="0.9422 0.8785 0.8289 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.048 0.048 0.053" rgba="0.9422 0.8785 0.8289 1"/>
    </body>
    <body name="ent19" mocap="true" pos="1.439 4.88 0.652" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0625 0.0365 0.052" rgba="0.7619 0.2233 0.2444 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0625 0.0365 0.052" rgba="0.7619 0.2233 0.2444 1"/>
    </body>
    <body name="ent20" mocap="true" pos="1.661 5.176 0.605" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.0845 0.005 0.005" rgba="0.9512 0.748 0.0273 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.0845 0.005 0.005" rgba="0.9512 0.748 0.0273 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.957 5.001 0.0945" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.057 0.057 0.0045" rgba="0.7786 0.8391 0.9262 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.057 0.057 0.0045" rgba="0.7786 0.8391 0.9262 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.095 1.4542 0.609" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0315 0.018 0.009" rgba="0.7887 0.7193 0.3294 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0315 0.018 0.009" rgba="0.7887 0.7193 0.3294 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.957 4.855 0.099" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.032 0.0185 0.009" rgba="0.8333 0.7641 0.2487 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.032 0.0185 0.009" rgba="0.8333 0.7641 0.2487 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.405 0.87 0.608" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0435 0.0815 0.008" rgba="0.0511 0.0742 0.1672 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0435 0.0815 0.008" rgba="0.0511 0.0742 0.1672 1"/>
    </body>
    <body name="ent25" mocap="true" pos="1.439 5.028 0.607" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0385 0.0725 0.007" rgba="0.0794 0.133 0.136 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0385 0.0725 0.007" rgba="0.0794 0.133 0.136 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.135 0.87 0.732" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.066 0.066 0.132" rgba="0.2571 0.6513 0.6528 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.066 0.066 0.132" rgba="0.2571 0.6513 0.6528 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.095 0.3708 0.6565" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.212 0.165 0.0565" rgba="0.9321 0.8217 0.5498 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.212 0.165 0.0565" rgba="0.9321 0.8217 0.5498 1"/>
    </body>
    <body name="ent28" mocap="true" pos="5.3405 2.0493 1.053" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0765 0.0765 0.153" rgba="0.2543 0.6671 0.6238 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0765 0.0765 0.153" rgba="0.2543 0.6671 0.6238 1"/>
    </body>
    <body name="ent29" mocap="true" pos="4.95 0.2662 1.352" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.076 0.076 0.152" rgba="0.308 0.5965 0.5409 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.076 0.076 0.152" rgba="0.308 0.5965 0.5409 1"/>
    </body>
    <body name="ent30" mocap="true" pos="5.2543 0.0888 1.2215" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.1185 0.086 0.0215" rgba="0.5564 0.1868 0.1708 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.1185 0.086 0.0215" rgba="0.5564 0.1868 0.1708 1"/>
    </body>
    <body name="ent31" mocap="true" pos="1.439 5.176 0.611" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.0385 0.022 0.011" rgba="0.7935 0.6704 0.3566 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.0385 0.022 0.011" rgba="0.7935 0.6704 0.3566 1"/>
    </body>
    <body name="ent32" mocap="true" pos="1.405 0.3708 0.661" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.2295 0.1785 0.061" rgba="0.9637 0.8125 0.5243 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.2295 0.1785 0.061" rgba="0.9637 0.8125 0.5243 1"/>
    </body>
    <body name="ent33" mocap="true" pos="3.1 0.4455 0.758" euler="0 0 0">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.0415 0.078 0.008" rgba="0.1005 0.0323 0.1068 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.0415 0.078 0.008" rgba="0.1005 0.0323 0.1068 1"/>
    </body>
    <body name="ent34" mocap="true" pos="2.7043 0.1485 0.7555" euler="0 0 0">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.0895 0.0055 0.0055" rgba="0.8736 0.8111 0.0509 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.0895 0.0055 0.0055" rgba="0.8736 0.8111 0.0509 1"/>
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
    <text name="lacma.seed" data="42"/>
    <text name="lacma.size" data="5.75 5.25"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="ArmChair"/>
    <text name="lacma.ent07" data="SideTable"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent07 spot=0"/>
    <text name="lacma.ent16" data="Book on=ent02 spot=0"/>
    <text name="lacma.ent17" data="CellPhone on=ent02 spot=5"/>
    <text name="lacma.ent18" data="Mug on=ent07 spot=1"/>
    <text name="lacma.ent19" data="AlarmClock on=ent03 spot=1"/>
    <text name="lacma.ent20" data="Pencil on=ent03 spot=4"/>
    <text name="lacma.ent21" data="CD on=ent13 spot=2"/>
    <text name="lacma.ent22" data="KeyChain on=ent00 spot=1"/>
    <text name="lacma.ent23" data="KeyChain on=ent13 spot=0"/>
    <text name="lacma.ent24" data="CellPhone on=ent07 spot=2"/>
    <text name="lacma.ent25" data="CellPhone on=ent03 spot=3"/>
    <text name="lacma.ent26" data="Vase on=ent07 spot=5"/>
    <text name="lacma.ent27" data="Pillow on=ent00 spot=5"/>
    <text name="lacma.ent28" data="Vase on=ent02 spot=1"/>
    <text name="lacma.ent29" data="Vase on=ent04 spot=0"/>
    <text name="lacma.ent30" data="Book on=ent04 spot=5"/>
    <text name="lacma.ent31" data="KeyChain on=ent03 spot=5"/>
    <text name="lacma.ent32" data="Pillow on=ent00 spot=4"/>
    <text name="lacma.ent33" data="CellPhone on=ent01 spot=0"/>
    <text name="lacma.ent34" data="Pencil on=ent01 spot=4"/>
  </custom>
  <keyframe>
    <key name="start" qpos="3.25 2.25 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
