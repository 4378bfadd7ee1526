<mujoco model="living_room_017">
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
    <light name="sun" directional="true" pos="3.375 3.5 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.375 3.5 0" size="0 0 0.05" rgba="0.4953 0.4183 0.2401 1"/>
    <geom name="wall_s" type="box" pos="3.375 -0.05 1.3" size="3.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.8952 0.8877 0.7746 1"/>
    <geom name="wall_n" type="box" pos="3.375 7.05 1.3" size="3.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.8952 0.8877 0.7746 1"/>
    <geom name="wall_w" type="box" pos="-0.05 3.5 1.3" size="0.05 3.5 1.3" contype="0" conaffinity="1" rgba="0.8952 0.8877 0.7746 1"/>
    <geom name="wall_e" type="box" pos="6.8 3.5 1.3" size="0.05 3.5 1.3" contype="0" conaffinity="1" rgba="0.8952 0.8877 0.7746 1"/>
    <geom name="ceiling" type="box" pos="3.375 3.5 2.65" size="3.475 3.6 0.05" group="1" rgba="0.94 0.9321 0.8133 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="6.247 5.45 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="1.1175 0.403 0.225" rgba="0.2724 0.3251 0.5263 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.403 0.4" size="1.1175 0.1 0.4" rgba="0.2179 0.2601 0.421 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="1.1175 0.503 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.202 3.55 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.6285 0.202 0.255" rgba="0.2299 0.1806 0.2509 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.6285 0.202 0.02" rgba="0.1839 0.1445 0.2007 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.6285 0.202 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3.75 4.35 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.5405 0.3245 0.025" rgba="0.4461 0.2913 0.2503 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.3243 0.1947 0.2" rgba="0.3569 0.233 0.2002 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.5405 0.3245 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.266 2.6 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.266 0.266 0.025" rgba="0.5676 0.4176 0.3277 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1596 0.1596 0.275" rgba="0.4541 0.3341 0.2621 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.266 0.266 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="6.332 0.85 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0.1 0.225" size="0.418 0.318 0.225" rgba="0.6638 0.3302 0.3347 1"/>
      <geom name="ent04_v1" type="box" pos="0 -0.318 0.4" size="0.418 0.1 0.4" rgba="0.5311 0.2641 0.2678 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.4" size="0.418 0.418 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="5.7 0.153 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.153 0.153 0.26" rgba="0.2886 0.3524 0.2308 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1377 0.1377 0.015" rgba="0.2309 0.282 0.1846 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.153 0.153 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="4.3 6.75 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.235 0.425" size="0.3 0.015 0.425" rgba="0.6276 0.5613 0.3331 1"/>
      <geom name="ent10_left" type="box" pos="-0.285 0 0.425" size="0.015 0.25 0.425" rgba="0.6276 0.5613 0.3331 1"/>
      <geom name="ent10_right" type="box" pos="0.285 0 0.425" size="0.015 0.25 0.425" rgba="0.6276 0.5613 0.3331 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.27 0.22 0.015" rgba="0.6276 0.5613 0.3331 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.27 0.22 0.015" rgba="0.6276 0.5613 0.3331 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.3 0.25 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3 0.25 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.33" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3 0.015 0.425" size="0.3 0.015 0.425" rgba="0.5335 0.4771 0.2831 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="0.282 4.6 0" euler="0 0 -1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.267 0.275" size="0.282 0.015 0.275" rgba="0.3898 0.3227 0.4747 1"/>
      <geom name="ent11_left" type="box" pos="-0.267 0 0.275" size="0.015 0.282 0.275" rgba="0.3898 0.3227 0.4747 1"/>
      <geom name="ent11_right" type="box" pos="0.267 0 0.275" size="0.015 0.282 0.275" rgba="0.3898 0.3227 0.4747 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.535" size="0.252 0.252 0.015" rgba="0.3898 0.3227 0.4747 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.252 0.252 0.015" rgba="0.3898 0.3227 0.4747 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.275" size="0.282 0.282 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.282 0.282 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="42.07" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.282 0.015 0.275" size="0.282 0.015 0.275" rgba="0.3313 0.2743 0.4035 1" mass="1"/>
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
    <body name="ent13" pos="0.2485 0.55 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2335 0.35" size="0.2735 0.015 0.35" rgba="0.5174 0.4242 0.293 1"/>
      <geom name="ent13_left" type="box" pos="-0.2585 0 0.35" size="0.015 0.2485 0.35" rgba="0.5174 0.4242 0.293 1"/>
      <geom name="ent13_right" type="box" pos="0.2585 0 0.35" size="0.015 0.2485 0.35" rgba="0.5174 0.4242 0.293 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2435 0.2185 0.015" rgba="0.5174 0.4242 0.293 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2435 0.2185 0.015" rgba="0.5174 0.4242 0.293 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2735 0.2485 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2635 0.35" size="0.2735 0.015 0.35" rgba="0.4398 0.3606 0.249 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2135 0.2185 0.015" rgba="0.3622 0.2969 0.2051 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.2445 6.7555 0.799" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1745 0.1745 0.799" rgba="0.7951 0.79 0.5928 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1745 0.1745 0.799" rgba="0.7951 0.79 0.5928 1"/>
    </body>
    <body name="ent16" mocap="true" pos="5.9455 4.705 0.5725" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1715 0.147 0.1225" rgba="0.7707 0.6096 0.4152 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1715 0.147 0.1225" rgba="0.7707 0.6096 0.4152 1"/>
    </body>
    <body name="ent17" mocap="true" pos="6.073 1.1287 0.463" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.026 0.0945 0.013" rgba="0.0946 0.1727 0.1507 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.026 0.0945 0.013" rgba="0.0946 0.1727 0.1507 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.3942 0.6567 0.1005" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0375 0.0215 0.0105" rgba="0.8614 0.7088 0.3754 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0375 0.0215 0.0105" rgba="0.8614 0.7088 0.3754 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.5878 3.9897 0.455" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0435 0.0285 0.005" rgba="0.2767 0.4503 0.7263 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0435 0.0285 0.005" rgba="0.2767 0.4503 0.7263 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.9122 4.7103 0.5985" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.074 0.074 0.1485" rgba="0.3202 0.6171 0.5346 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.074 0.074 0.1485" rgba="0.3202 0.6171 0.5346 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.4433 2.467 0.6055" euler="0 0 -1.5708">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.0925 0.0055 0.0055" rgba="0.98 0.7992 0.0438 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.0925 0.0055 0.0055" rgba="0.98 0.7992 0.0438 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.0887 2.733 0.6495" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0985 0.059 0.0495" rgba="0.6488 0.8198 0.8757 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0985 0.059 0.0495" rgba="0.6488 0.8198 0.8757 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.202 3.6547 0.571" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.1165 0.0845 0.021" rgba="0.59 0.1727 0.2641 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.1165 0.0845 0.021" rgba="0.59 0.1727 0.2641 1"/>
    </body>
    <body name="ent24" mocap="true" pos="5.9455 6.195 0.509" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.221 0.1715 0.059" rgba="0.8454 0.8445 0.6046 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.221 0.1715 0.059" rgba="0.8454 0.8445 0.6046 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.266 2.733 0.6465" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.093 0.0555 0.0465" rgba="0.5327 0.7019 0.904 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.093 0.0555 0.0465" rgba="0.5327 0.7019 0.904 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.266 2.467 0.6045" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.0765 0.0045 0.0045" rgba="0.9315 0.8481 0.149 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.0765 0.0045 0.0045" rgba="0.9315 0.8481 0.149 1"/>
    </body>
    <body name="ent27" mocap="true" pos="6.3485 6.195 0.505" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.206 0.1605 0.055" rgba="0.8808 0.8317 0.5926 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.206 0.1605 0.055" rgba="0.8808 0.8317 0.5926 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.0887 2.467 0.62" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.1095 0.0795 0.02" rgba="0.5349 0.1319 0.2417 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.1095 0.0795 0.02" rgba="0.5349 0.1319 0.2417 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.4433 2.733 0.6065" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0795 0.0065 0.0065" rgba="0.17 0.2034 0.6834 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0795 0.0065 0.0065" rgba="0.17 0.2034 0.6834 1"/>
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
    <text name="lacma.room_type" data="living_room"/>
    <text name="lacma.seed" data="17"/>
    <text name="lacma.size" data="6.75 7"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="ArmChair"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent11" data="Safe"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent00 spot=1"/>
    <text name="lacma.ent17" data="RemoteControl on=ent04 spot=2"/>
    <text name="lacma.ent18" data="KeyChain on=ent13 spot=0"/>
    <text name="lacma.ent19" data="CreditCard on=ent02 spot=1"/>
    <text name="lacma.ent20" data="Vase on=ent02 spot=5"/>
    <text name="lacma.ent21" data="Pencil on=ent03 spot=1"/>
    <text name="lacma.ent22" data="TissueBox on=ent03 spot=4"/>
    <text name="lacma.ent23" data="Book on=ent01 spot=0"/>
    <text name="lacma.ent24" data="Pillow on=ent00 spot=2"/>
    <text name="lacma.ent25" data="TissueBox on=ent03 spot=2"/>
    <text name="lacma.ent26" data="Pencil on=ent03 spot=3"/>
    <text name="lacma.ent27" data="Pillow on=ent00 spot=5"/>
    <text name="lacma.ent28" data="Book on=ent03 spot=5"/>
    <text name="lacma.ent29" data="Pen on=ent03 spot=0"/>
  </custom>
  <keyframe>
    <key name="start" qpos="5.25 1 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
