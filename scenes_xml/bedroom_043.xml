<mujoco model="bedroom_043">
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
    <light name="sun" directional="true" pos="3.125 2.75 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.125 2.75 0" size="0 0 0.05" rgba="0.6046 0.5006 0.3388 1"/>
    <geom name="wall_s" type="box" pos="3.125 -0.05 1.3" size="3.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.8796 0.805 0.8317 1"/>
    <geom name="wall_n" type="box" pos="3.125 5.55 1.3" size="3.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.8796 0.805 0.8317 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.75 1.3" size="0.05 2.75 1.3" contype="0" conaffinity="1" rgba="0.8796 0.805 0.8317 1"/>
    <geom name="wall_e" type="box" pos="6.3 2.75 1.3" size="0.05 2.75 1.3" contype="0" conaffinity="1" rgba="0.8796 0.805 0.8317 1"/>
    <geom name="ceiling" type="box" pos="3.125 2.75 2.65" size="3.225 2.85 0.05" group="1" rgba="0.9236 0.8453 0.8732 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.8895 4 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.712 0.8395 0.3" rgba="0.8143 0.8164 0.9 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.8395 0.5" size="0.712 0.05 0.5" rgba="0.6514 0.6532 0.72 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.712 0.8895 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="5.8995 3.45 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.701 0.3505 0.025" rgba="0.5588 0.3226 0.2127 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.4206 0.2103 0.35" rgba="0.4471 0.2581 0.1702 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.701 0.3505 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="5.9835 0.85 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.586 0.2665 0.43" rgba="0.4853 0.2001 0.1429 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.586 0.2665 0.02" rgba="0.3883 0.1601 0.1143 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.586 0.2665 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.65 0.219 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.219 0.219 0.025" rgba="0.5266 0.4919 0.2612 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1314 0.1314 0.275" rgba="0.4212 0.3935 0.209 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.219 0.219 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="4.75 5.3025 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.5085 0.1975 0.58" rgba="0.6206 0.5333 0.3486 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.5085 0.1975 0.02" rgba="0.4964 0.4267 0.2789 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.5085 0.1975 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="4.6 0.2005 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.2005 0.2005 0.26" rgba="0.2747 0.34 0.3781 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1805 0.1805 0.015" rgba="0.2197 0.272 0.3025 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.2005 0.2005 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="6.0085 1.9 0" euler="0 0 1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.575" size="0.2415 0.2415 0.025" rgba="0.5472 0.4901 0.2711 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.275" size="0.1449 0.1449 0.275" rgba="0.4377 0.3921 0.2168 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.3" size="0.2415 0.2415 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.2365 1.65 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.2215 0.275" size="0.2365 0.015 0.275" rgba="0.3077 0.2829 0.3537 1"/>
      <geom name="ent10_left" type="box" pos="-0.2215 0 0.275" size="0.015 0.2365 0.275" rgba="0.3077 0.2829 0.3537 1"/>
      <geom name="ent10_right" type="box" pos="0.2215 0 0.275" size="0.015 0.2365 0.275" rgba="0.3077 0.2829 0.3537 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.535" size="0.2065 0.2065 0.015" rgba="0.3077 0.2829 0.3537 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2065 0.2065 0.015" rgba="0.3077 0.2829 0.3537 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.275" size="0.2365 0.2365 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2365 0.2365 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.46" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2365 0.015 0.275" size="0.2365 0.015 0.275" rgba="0.2616 0.2404 0.3006 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="3.45 5.213 0" euler="0 0 3.1416">
      <geom name="ent11_back" type="box" pos="0 -0.272 0.425" size="0.344 0.015 0.425" rgba="0.6984 0.5232 0.3476 1"/>
      <geom name="ent11_left" type="box" pos="-0.329 0 0.425" size="0.015 0.287 0.425" rgba="0.6984 0.5232 0.3476 1"/>
      <geom name="ent11_right" type="box" pos="0.329 0 0.425" size="0.015 0.287 0.425" rgba="0.6984 0.5232 0.3476 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.835" size="0.314 0.257 0.015" rgba="0.6984 0.5232 0.3476 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.314 0.257 0.015" rgba="0.6984 0.5232 0.3476 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.425" size="0.344 0.287 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.344 0.287 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="43.04" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.344 0.015 0.425" size="0.344 0.015 0.425" rgba="0.5937 0.4447 0.2955 1" mass="1"/>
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
    <body name="ent13" pos="1.35 5.285 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.2 0.35" size="0.2365 0.015 0.35" rgba="0.4995 0.4483 0.2717 1"/>
      <geom name="ent13_left" type="box" pos="-0.2215 0 0.35" size="0.015 0.215 0.35" rgba="0.4995 0.4483 0.2717 1"/>
      <geom name="ent13_right" type="box" pos="0.2215 0 0.35" size="0.015 0.215 0.35" rgba="0.4995 0.4483 0.2717 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2065 0.185 0.015" rgba="0.4995 0.4483 0.2717 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2065 0.185 0.015" rgba="0.4995 0.4483 0.2717 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2365 0.215 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.23 0.35" size="0.2365 0.015 0.35" rgba="0.4246 0.3811 0.231 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.1765 0.185 0.015" rgba="0.3497 0.3138 0.1902 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="0.251 2.25 0" euler="0 0 -1.5708">
      <geom name="ent14_back" type="box" pos="0 -0.236 0.35" size="0.276 0.015 0.35" rgba="0.5809 0.37 0.2311 1"/>
      <geom name="ent14_left" type="box" pos="-0.261 0 0.35" size="0.015 0.251 0.35" rgba="0.5809 0.37 0.2311 1"/>
      <geom name="ent14_right" type="box" pos="0.261 0 0.35" size="0.015 0.251 0.35" rgba="0.5809 0.37 0.2311 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.246 0.221 0.015" rgba="0.5809 0.37 0.2311 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.246 0.221 0.015" rgba="0.5809 0.37 0.2311 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.276 0.251 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.266 0.35" size="0.276 0.015 0.35" rgba="0.4938 0.3145 0.1965 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.216 0.221 0.015" rgba="0.4067 0.259 0.1618 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="5.8503 0.85 1.135" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.115 0.115 0.235" rgba="0.9045 0.7865 0.5217 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.115 0.115 0.235" rgba="0.9045 0.7865 0.5217 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.9395 3.644 0.6195" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.108 0.0785 0.0195" rgba="0.5897 0.248 0.3142 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.108 0.0785 0.0195" rgba="0.5897 0.248 0.3142 1"/>
    </body>
    <body name="ent17" mocap="true" pos="6.0747 3.9173 0.757" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.036 0.068 0.007" rgba="0.0608 0.0776 0.1857 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.036 0.068 0.007" rgba="0.0608 0.0776 0.1857 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.45 5.0845 0.08" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0455 0.0455 0.05" rgba="0.8431 0.8202 0.8676 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0455 0.0455 0.05" rgba="0.8431 0.8202 0.8676 1"/>
    </body>
    <body name="ent19" mocap="true" pos="5.8877 1.9 0.654" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0645 0.0375 0.054" rgba="0.7633 0.221 0.1404 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0645 0.0375 0.054" rgba="0.7633 0.221 0.1404 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.7595 0.219 0.6045" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.0785 0.0045 0.0045" rgba="0.9417 0.8632 0.0261 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.0785 0.0045 0.0045" rgba="0.9417 0.8632 0.0261 1"/>
    </body>
    <body name="ent21" mocap="true" pos="6.0747 3.45 0.755" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0605 0.0605 0.005" rgba="0.789 0.928 0.8588 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0605 0.0605 0.005" rgba="0.789 0.928 0.8588 1"/>
    </body>
    <body name="ent22" mocap="true" pos="5.7243 3.45 0.757" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0375 0.0705 0.007" rgba="0.1576 0.0808 0.0682 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0375 0.0705 0.007" rgba="0.1576 0.0808 0.0682 1"/>
    </body>
    <body name="ent23" mocap="true" pos="5.8877 1.739 0.6565" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.0515 0.0515 0.0565" rgba="0.9146 0.8811 0.8773 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.0515 0.0515 0.0565" rgba="0.9146 0.8811 0.8773 1"/>
    </body>
    <body name="ent24" mocap="true" pos="5.8503 0.4593 1.0335" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.064 0.064 0.1335" rgba="0.6922 0.7396 0.6564 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.064 0.064 0.1335" rgba="0.6922 0.7396 0.6564 1"/>
    </body>
    <body name="ent25" mocap="true" pos="5.7243 2.9827 0.7545" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0775 0.0045 0.0045" rgba="0.9462 0.7407 0.092 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0775 0.0045 0.0045" rgba="0.9462 0.7407 0.092 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.2407 5.3415 0.0635" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0855 0.0855 0.0335" rgba="0.2581 0.4844 0.8492 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0855 0.0855 0.0335" rgba="0.2581 0.4844 0.8492 1"/>
    </body>
    <body name="ent27" mocap="true" pos="5.7243 3.9173 0.806" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.0505 0.0505 0.056" rgba="0.8316 0.9712 0.9129 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.0505 0.0505 0.056" rgba="0.8316 0.9712 0.9129 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.5405 0.073 0.61" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0355 0.02 0.01" rgba="0.8089 0.7228 0.3751 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0355 0.02 0.01" rgba="0.8089 0.7228 0.3751 1"/>
    </body>
    <body name="ent29" mocap="true" pos="1.4992 3.644 0.61" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.035 0.02 0.01" rgba="0.8218 0.704 0.3156 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.035 0.02 0.01" rgba="0.8218 0.704 0.3156 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.3798 3.644 0.6155" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.1775 0.125 0.0155" rgba="0.4005 0.4272 0.3802 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.1775 0.125 0.0155" rgba="0.4005 0.4272 0.3802 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.7595 0.073 0.6605" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.055 0.055 0.0605" rgba="0.9544 0.9468 0.9242 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.055 0.055 0.0605" rgba="0.9544 0.9468 0.9242 1"/>
    </body>
    <body name="ent32" mocap="true" pos="4.75 5.2037 1.2535" euler="0 0 3.1416">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.107 0.064 0.0535" rgba="0.6695 0.6916 0.8505 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.107 0.064 0.0535" rgba="0.6695 0.6916 0.8505 1"/>
    </body>
    <body name="ent33" mocap="true" pos="5.089 5.2037 1.205" euler="0 0 3.1416">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.0885 0.005 0.005" rgba="0.98 0.7705 0.0726 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.0885 0.005 0.005" rgba="0.98 0.7705 0.0726 1"/>
    </body>
    <body name="ent34" mocap="true" pos="6.0747 2.9827 0.8645" euler="0 0 1.5708">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.1605 0.1375 0.1145" rgba="0.8153 0.591 0.4204 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.1605 0.1375 0.1145" rgba="0.8153 0.591 0.4204 1"/>
    </body>
    <body name="ent35" mocap="true" pos="4.411 5.4013 1.258" euler="0 0 3.1416">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.053 0.053 0.058" rgba="0.9731 0.9262 0.8665 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.053 0.053 0.058" rgba="0.9731 0.9262 0.8665 1"/>
    </body>
    <body name="ent36" mocap="true" pos="0.251 2.142 0.1005" euler="0 0 -1.5708">
      <geom name="ent36_box" type="box" pos="0 0 0" size="0.0365 0.021 0.0105" rgba="0.8174 0.6756 0.2859 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 -50" size="0.0365 0.021 0.0105" rgba="0.8174 0.6756 0.2859 1"/>
    </body>
    <body name="ent37" mocap="true" pos="4.411 5.2037 1.2355" euler="0 0 3.1416">
      <geom name="ent37_box" type="box" pos="0 0 -50" size="0.091 0.091 0.0355" rgba="0.3181 0.5453 0.7755 1"/>
      <geom name="ent37_ell" type="ellipsoid" pos="0 0 0" size="0.091 0.091 0.0355" rgba="0.3181 0.5453 0.7755 1"/>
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
    <text name="lacma.seed" data="43"/>
    <text name="lacma.size" data="6.25 5.5"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="SideTable"/>
    <text name="lacma.ent10" data="Safe"/>
    <text name="lacma.ent11" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent02 spot=0"/>
    <text name="lacma.ent16" data="Book on=ent00 spot=3"/>
    <text name="lacma.ent17" data="CellPhone on=ent01 spot=5"/>
    <text name="lacma.ent18" data="Mug on=ent11 spot=0"/>
    <text name="lacma.ent19" data="AlarmClock on=ent06 spot=0"/>
    <text name="lacma.ent20" data="Pencil on=ent03 spot=3"/>
    <text name="lacma.ent21" data="CD on=ent01 spot=3"/>
    <text name="lacma.ent22" data="CellPhone on=ent01 spot=0"/>
    <text name="lacma.ent23" data="Mug on=ent06 spot=1"/>
    <text name="lacma.ent24" data="Statue on=ent02 spot=1"/>
    <text name="lacma.ent25" data="Pencil on=ent01 spot=1"/>
    <text name="lacma.ent26" data="Bowl on=ent11 spot=5"/>
    <text name="lacma.ent27" data="Mug on=ent01 spot=2"/>
    <text name="lacma.ent28" data="KeyChain on=ent03 spot=4"/>
    <text name="lacma.ent29" data="KeyChain on=ent00 spot=1"/>
    <text name="lacma.ent30" data="Laptop on=ent00 spot=5"/>
    <text name="lacma.ent31" data="Mug on=ent03 spot=5"/>
    <text name="lacma.ent32" data="TissueBox on=ent04 spot=0"/>
    <text name="lacma.ent33" data="Pencil on=ent04 spot=1"/>
    <text name="lacma.ent34" data="Box on=ent01 spot=4"/>
    <text name="lacma.ent35" data="Mug on=ent04 spot=5"/>
    <text name="lacma.ent36" data="KeyChain on=ent14 spot=3"/>
    <text name="lacma.ent37" data="Bowl on=ent04 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.25 1.25 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
