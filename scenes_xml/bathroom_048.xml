<mujoco model="bathroom_048">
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
    <light name="sun" directional="true" pos="1.875 1.75 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.875 1.75 0" size="0 0 0.05" rgba="0.8041 0.8328 0.7987 1"/>
    <geom name="wall_s" type="box" pos="1.875 -0.05 1.3" size="1.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8234 0.8033 0.7563 1"/>
    <geom name="wall_n" type="box" pos="1.875 3.55 1.3" size="1.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8234 0.8033 0.7563 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.75 1.3" size="0.05 1.75 1.3" contype="0" conaffinity="1" rgba="0.8234 0.8033 0.7563 1"/>
    <geom name="wall_e" type="box" pos="3.8 1.75 1.3" size="0.05 1.75 1.3" contype="0" conaffinity="1" rgba="0.8234 0.8033 0.7563 1"/>
    <geom name="ceiling" type="box" pos="1.875 1.75 2.65" size="1.975 1.85 0.05" group="1" rgba="0.8646 0.8435 0.7941 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.3865 1.6 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1491 0.2865 0.21" rgba="0.9215 0.8806 0.9001 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.2865 0.375" size="0.2485 0.1 0.375" rgba="0.7372 0.7045 0.7201 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.2485 0.3865 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="2.2 3.219 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.408 0.281 0.4" rgba="0.8478 0.8641 0.9421 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.221 0.46" size="0.408 0.06 0.46" rgba="0.6783 0.6912 0.7536 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.408 0.281 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.7 0.3605 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.7205 0.3605 0.075" rgba="0.9418 0.9406 0.8816 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.3105 0.275" size="0.7205 0.05 0.275" rgba="0.7534 0.7525 0.7053 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.7205 0.3605 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="3.478 2.5 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.9015 0.272 0.44" rgba="0.7862 0.8299 0.7653 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.9015 0.272 0.02" rgba="0.629 0.6639 0.6122 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.9015 0.272 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="1 0.2 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.2 0.2 0.26" rgba="0.302 0.3041 0.3016 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.18 0.18 0.015" rgba="0.2416 0.2433 0.2413 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.2 0.2 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.0525 2.1 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 -0.0325 0.85" size="0.1755 0.02 0.25" rgba="0.6251 0.6432 0.7641 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.1755 0.0525 0.02" rgba="0.5001 0.5145 0.6113 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.1755 0.0525 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.223 3.1 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.208 0.425" size="0.268 0.015 0.425" rgba="0.5609 0.5228 0.4294 1"/>
      <geom name="ent10_left" type="box" pos="-0.253 0 0.425" size="0.015 0.223 0.425" rgba="0.5609 0.5228 0.4294 1"/>
      <geom name="ent10_right" type="box" pos="0.253 0 0.425" size="0.015 0.223 0.425" rgba="0.5609 0.5228 0.4294 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.238 0.193 0.015" rgba="0.5609 0.5228 0.4294 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.238 0.193 0.015" rgba="0.5609 0.5228 0.4294 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.268 0.223 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.268 0.223 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.87" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.268 0.015 0.425" size="0.268 0.015 0.425" rgba="0.4768 0.4443 0.3649 1" mass="1"/>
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
    <body name="ent13" pos="3.516 1.15 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.219 0.35" size="0.2575 0.015 0.35" rgba="0.5751 0.4774 0.2586 1"/>
      <geom name="ent13_left" type="box" pos="-0.2425 0 0.35" size="0.015 0.234 0.35" rgba="0.5751 0.4774 0.2586 1"/>
      <geom name="ent13_right" type="box" pos="0.2425 0 0.35" size="0.015 0.234 0.35" rgba="0.5751 0.4774 0.2586 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2275 0.204 0.015" rgba="0.5751 0.4774 0.2586 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2275 0.204 0.015" rgba="0.5751 0.4774 0.2586 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2575 0.234 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.249 0.35" size="0.2575 0.015 0.35" rgba="0.4889 0.4058 0.2198 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.1975 0.204 0.015" rgba="0.4026 0.3342 0.181 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="2.472 3.0485 0.953" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.041 0.102 0.153" rgba="0.8174 0.8082 0.8501 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.041 0.102 0.153" rgba="0.8174 0.8082 0.8501 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.472 3.2695 0.814" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.0425 0.028 0.014" rgba="0.98 0.6527 0.7866 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.0425 0.028 0.014" rgba="0.98 0.6527 0.7866 1"/>
    </body>
    <body name="ent17" mocap="true" pos="3.478 2.3497 0.93" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.1255 0.1255 0.01" rgba="0.5206 0.3418 0.6025 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.1255 0.1255 0.01" rgba="0.5206 0.3418 0.6025 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.478 2.0493 0.9715" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.0515 0.0515 0.0515" rgba="0.9435 0.98 0.9016 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.0515 0.0515 0.0515" rgba="0.9435 0.98 0.9016 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.478 3.2513 1.0475" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.041 0.041 0.1275" rgba="0.2106 0.4798 0.966 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.041 0.041 0.1275" rgba="0.2106 0.4798 0.966 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.0525 2.0708 1.2535" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.1375 0.023 0.1835" rgba="0.2384 0.6729 0.8606 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.1375 0.023 0.1835" rgba="0.2384 0.6729 0.8606 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.478 2.9507 0.939" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.0475 0.033 0.019" rgba="0.975 0.8373 0.1433 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.0475 0.033 0.019" rgba="0.975 0.8373 0.1433 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.478 2.6503 1.013" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.036 0.036 0.093" rgba="0.4516 0.6983 0.3618 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.036 0.036 0.093" rgba="0.4516 0.6983 0.3618 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.2 3.0485 0.8185" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.046 0.032 0.0185" rgba="0.8969 0.8854 0.1621 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.046 0.032 0.0185" rgba="0.8969 0.8854 0.1621 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.2197 0.2552 0.379" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0765 0.0765 0.229" rgba="0.4541 0.2685 0.1358 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0765 0.0765 0.229" rgba="0.4541 0.2685 0.1358 1"/>
    </body>
    <body name="ent25" mocap="true" pos="3.1803 0.2552 0.16" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.1225 0.1225 0.01" rgba="0.4735 0.2941 0.5341 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.1225 0.1225 0.01" rgba="0.4735 0.2941 0.5341 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.6775 1.6746 0.477" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.057 0.057 0.057" rgba="0.98 0.9226 0.98 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.057 0.057 0.057" rgba="0.98 0.9226 0.98 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.2955 1.5254 0.5645" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.058 0.058 0.1445" rgba="0.1422 0.5314 0.3276 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.058 0.058 0.1445" rgba="0.1422 0.5314 0.3276 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.2197 0.5657 0.38" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0765 0.0765 0.23" rgba="0.4429 0.1445 0.1048 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0765 0.0765 0.23" rgba="0.4429 0.1445 0.1048 1"/>
    </body>
    <body name="ent29" mocap="true" pos="3.478 1.7487 0.974" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.054 0.054 0.054" rgba="0.98 0.92 0.9149 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.054 0.054 0.054" rgba="0.98 0.92 0.9149 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.6775 1.5254 0.556" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0545 0.0545 0.136" rgba="0.1242 0.6535 0.2609 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0545 0.0545 0.136" rgba="0.1242 0.6535 0.2609 1"/>
    </body>
    <body name="ent31" mocap="true" pos="1.928 3.2695 0.8195" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.0495 0.0345 0.0195" rgba="0.98 0.9269 0.1201 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.0495 0.0345 0.0195" rgba="0.98 0.9269 0.1201 1"/>
    </body>
    <body name="ent32" mocap="true" pos="2.2 3.2695 0.8205" euler="0 0 3.1416">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.051 0.0355 0.0205" rgba="0.9688 0.8188 0.1697 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.051 0.0355 0.0205" rgba="0.9688 0.8188 0.1697 1"/>
    </body>
    <body name="ent33" mocap="true" pos="1.928 3.0485 0.818" euler="0 0 3.1416">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.045 0.0315 0.018" rgba="0.98 0.8993 0.1572 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.045 0.0315 0.018" rgba="0.98 0.8993 0.1572 1"/>
    </body>
    <body name="ent34" mocap="true" pos="0.4865 1.5254 0.5845" euler="0 0 -1.5708">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.0655 0.0655 0.1645" rgba="0.1446 0.6227 0.277 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.0655 0.0655 0.1645" rgba="0.1446 0.6227 0.277 1"/>
    </body>
    <body name="ent35" mocap="true" pos="0.4865 1.6746 0.434" euler="0 0 -1.5708">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.0425 0.0285 0.014" rgba="0.98 0.685 0.8791 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.0425 0.0285 0.014" rgba="0.98 0.685 0.8791 1"/>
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
    <text name="lacma.seed" data="48"/>
    <text name="lacma.size" data="3.75 3.5"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=1"/>
    <text name="lacma.ent16" data="SoapBar on=ent01 spot=4"/>
    <text name="lacma.ent17" data="Cloth on=ent03 spot=0"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent03 spot=2"/>
    <text name="lacma.ent19" data="SprayBottle on=ent03 spot=5"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=1"/>
    <text name="lacma.ent21" data="DishSponge on=ent03 spot=3"/>
    <text name="lacma.ent22" data="SoapBottle on=ent03 spot=1"/>
    <text name="lacma.ent23" data="DishSponge on=ent01 spot=0"/>
    <text name="lacma.ent24" data="Plunger on=ent02 spot=4"/>
    <text name="lacma.ent25" data="Cloth on=ent02 spot=5"/>
    <text name="lacma.ent26" data="ToiletPaper on=ent00 spot=0"/>
    <text name="lacma.ent27" data="ScrubBrush on=ent00 spot=5"/>
    <text name="lacma.ent28" data="Plunger on=ent02 spot=1"/>
    <text name="lacma.ent29" data="ToiletPaper on=ent03 spot=4"/>
    <text name="lacma.ent30" data="ScrubBrush on=ent00 spot=1"/>
    <text name="lacma.ent31" data="DishSponge on=ent01 spot=5"/>
    <text name="lacma.ent32" data="DishSponge on=ent01 spot=3"/>
    <text name="lacma.ent33" data="DishSponge on=ent01 spot=2"/>
    <text name="lacma.ent34" data="ScrubBrush on=ent00 spot=3"/>
    <text name="lacma.ent35" data="SoapBar on=ent00 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.5 1 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
