<mujoco model="kitchen_036">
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
    <light name="sun" directional="true" pos="2.875 2.5 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.875 2.5 0" size="0 0 0.05" rgba="0.6505 0.6873 0.6602 1"/>
    <geom name="wall_s" type="box" pos="2.875 -0.05 1.3" size="2.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8246 0.8855 0.7764 1"/>
    <geom name="wall_n" type="box" pos="2.875 5.05 1.3" size="2.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8246 0.8855 0.7764 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.5 1.3" size="0.05 2.5 1.3" contype="0" conaffinity="1" rgba="0.8246 0.8855 0.7764 1"/>
    <geom name="wall_e" type="box" pos="5.8 2.5 1.3" size="0.05 2.5 1.3" contype="0" conaffinity="1" rgba="0.8246 0.8855 0.7764 1"/>
    <geom name="ceiling" type="box" pos="2.875 2.5 2.65" size="2.975 2.6 0.05" group="1" rgba="0.8658 0.9297 0.8152 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="5.4725 3.25 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="1.0825 0.2775 0.44" rgba="0.797 0.7074 0.7465 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="1.0825 0.2775 0.02" rgba="0.6376 0.5659 0.5972 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="1.0825 0.2775 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.85 4.6495 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.5085 0.3505 0.4" rgba="0.8793 0.8438 0.8784 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2905 0.46" size="0.5085 0.06 0.46" rgba="0.7035 0.675 0.7027 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.5085 0.3505 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.65 0.3335 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.46" size="0.4305 0.3335 0.46" rgba="0.2564 0.1508 0.224 1"/>
      <geom name="ent02_v1" type="box" pos="0 0.05 0.93" size="0.3013 0.2001 0.01" rgba="0.2051 0.1207 0.1792 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.4305 0.3335 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="3.85 0.289 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.0605 0.289 0.44" rgba="0.7448 0.8199 0.7248 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.0605 0.289 0.02" rgba="0.5958 0.6559 0.5798 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.0605 0.289 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.05 2.35 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.5995 0.385 0.025" rgba="0.5623 0.302 0.2117 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.3597 0.231 0.355" rgba="0.4498 0.2416 0.1694 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.5995 0.385 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="1.65 0.185 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.185 0.185 0.26" rgba="0.3268 0.3177 0.3405 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1665 0.1665 0.015" rgba="0.2615 0.2542 0.2724 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.185 0.185 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.385 1.65 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.37 0.9" size="0.428 0.015 0.9" rgba="0.9075 0.9191 0.98 1"/>
      <geom name="ent10_left" type="box" pos="-0.413 0 0.9" size="0.015 0.385 0.9" rgba="0.9075 0.9191 0.98 1"/>
      <geom name="ent10_right" type="box" pos="0.413 0 0.9" size="0.015 0.385 0.9" rgba="0.9075 0.9191 0.98 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.398 0.355 0.015" rgba="0.9075 0.9191 0.98 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.398 0.355 0.015" rgba="0.9075 0.9191 0.98 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.428 0.385 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.428 0.385 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.428 0.015 0.9" size="0.428 0.015 0.9" rgba="0.7713 0.7812 0.833 1"/>
      </body>
    </body>
    <body name="ent11" pos="5.5725 4.0685 0.92" euler="0 0 1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.1625 0.16" size="0.244 0.015 0.16" rgba="0.1142 0.1974 0.103 1"/>
      <geom name="ent11_left" type="box" pos="-0.229 0 0.16" size="0.015 0.1775 0.16" rgba="0.1142 0.1974 0.103 1"/>
      <geom name="ent11_right" type="box" pos="0.229 0 0.16" size="0.015 0.1775 0.16" rgba="0.1142 0.1974 0.103 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.214 0.1475 0.015" rgba="0.1142 0.1974 0.103 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.214 0.1475 0.015" rgba="0.1142 0.1974 0.103 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.244 0.1775 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.244 0.1775 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.244 0.015 0.16" size="0.244 0.015 0.16" rgba="0.0971 0.1678 0.0876 1"/>
      </body>
    </body>
    <body name="ent12" pos="0.2615 2.9 0" euler="0 0 -1.5708">
      <geom name="ent12_back" type="box" pos="0 -0.2465 0.425" size="0.3135 0.015 0.425" rgba="0.6849 0.5272 0.3215 1"/>
      <geom name="ent12_left" type="box" pos="-0.2985 0 0.425" size="0.015 0.2615 0.425" rgba="0.6849 0.5272 0.3215 1"/>
      <geom name="ent12_right" type="box" pos="0.2985 0 0.425" size="0.015 0.2615 0.425" rgba="0.6849 0.5272 0.3215 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.2835 0.2315 0.015" rgba="0.6849 0.5272 0.3215 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.2835 0.2315 0.015" rgba="0.6849 0.5272 0.3215 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.3135 0.2615 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.3135 0.2615 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.3135 0.015 0.425" size="0.3135 0.015 0.425" rgba="0.5821 0.4481 0.2733 1"/>
      </body>
    </body>
    <body name="ent13" pos="4.95 4.734 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.251 0.35" size="0.293 0.015 0.35" rgba="0.6271 0.4442 0.357 1"/>
      <geom name="ent13_left" type="box" pos="-0.278 0 0.35" size="0.015 0.266 0.35" rgba="0.6271 0.4442 0.357 1"/>
      <geom name="ent13_right" type="box" pos="0.278 0 0.35" size="0.015 0.266 0.35" rgba="0.6271 0.4442 0.357 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.263 0.236 0.015" rgba="0.6271 0.4442 0.357 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.263 0.236 0.015" rgba="0.6271 0.4442 0.357 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.293 0.266 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.281 0.35" size="0.293 0.015 0.35" rgba="0.533 0.3775 0.3035 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.233 0.236 0.015" rgba="0.4389 0.3109 0.2499 1"/>
      </body>
    </body>
    <body name="ent14" pos="2.65 4.744 0" euler="0 0 3.1416">
      <geom name="ent14_back" type="box" pos="0 -0.241 0.35" size="0.2815 0.015 0.35" rgba="0.4859 0.3691 0.3425 1"/>
      <geom name="ent14_left" type="box" pos="-0.2665 0 0.35" size="0.015 0.256 0.35" rgba="0.4859 0.3691 0.3425 1"/>
      <geom name="ent14_right" type="box" pos="0.2665 0 0.35" size="0.015 0.256 0.35" rgba="0.4859 0.3691 0.3425 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.2515 0.226 0.015" rgba="0.4859 0.3691 0.3425 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.2515 0.226 0.015" rgba="0.4859 0.3691 0.3425 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.2815 0.256 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.271 0.35" size="0.2815 0.015 0.35" rgba="0.413 0.3138 0.2911 1"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.2215 0.226 0.015" rgba="0.3401 0.2584 0.2398 1"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="0.85 4.88 0.946" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.039 0.0975 0.146" rgba="0.6832 0.7308 0.8043 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.039 0.0975 0.146" rgba="0.6832 0.7308 0.8043 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.785 2.35 0.8015" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.0415 0.0415 0.0415" rgba="0.8178 0.1674 0.1235 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.0415 0.0415 0.0415" rgba="0.8178 0.1674 0.1235 1"/>
    </body>
    <body name="ent17" mocap="true" pos="4.7905 0.12 0.952" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.082 0.082 0.032" rgba="0.3781 0.4286 0.911 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.082 0.082 0.032" rgba="0.3781 0.4286 0.911 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.85 0.458 0.971" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0465 0.0465 0.051" rgba="0.9152 0.8564 0.8079 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0465 0.0465 0.051" rgba="0.9152 0.8564 0.8079 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.65 4.638 0.1005" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.156 0.021 0.0105" rgba="0.7774 0.7738 0.7807 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.156 0.021 0.0105" rgba="0.7774 0.7738 0.7807 1"/>
    </body>
    <body name="ent20" mocap="true" pos="2.315 2.35 0.795" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.05 0.035 0.035" rgba="0.5714 0.4246 0.2352 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.05 0.035 0.035" rgba="0.5714 0.4246 0.2352 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.315 1.8705 0.774" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.1165 0.1165 0.014" rgba="0.9692 0.98 0.98 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.1165 0.1165 0.014" rgba="0.9692 0.98 0.98 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.85 0.12 0.9485" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0235 0.0235 0.0285" rgba="0.9563 0.8774 0.7815 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0235 0.0235 0.0285" rgba="0.9563 0.8774 0.7815 1"/>
    </body>
    <body name="ent23" mocap="true" pos="5.315 3.25 0.9355" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.131 0.131 0.0155" rgba="0.98 0.897 0.8808 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.131 0.131 0.0155" rgba="0.98 0.897 0.8808 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.9095 0.458 1.062" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.038 0.038 0.142" rgba="0.1434 0.4785 0.2273 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.038 0.038 0.142" rgba="0.1434 0.4785 0.2273 1"/>
    </body>
    <body name="ent25" mocap="true" pos="5.315 4.2125 1.005" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.1225 0.1225 0.085" rgba="0.5641 0.4764 0.5787 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.1225 0.1225 0.085" rgba="0.5641 0.4764 0.5787 1"/>
    </body>
    <body name="ent26" mocap="true" pos="1.785 2.8295 0.799" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.039 0.039 0.039" rgba="0.7731 0.0874 0.0792 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.039 0.039 0.039" rgba="0.7731 0.0874 0.0792 1"/>
    </body>
    <body name="ent27" mocap="true" pos="5.63 3.25 0.9505" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.1515 0.0405 0.0305" rgba="0.2475 0.2346 0.3371 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.1515 0.0405 0.0305" rgba="0.2475 0.2346 0.3371 1"/>
    </body>
    <body name="ent28" mocap="true" pos="1.785 1.8705 0.797" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.037 0.037 0.037" rgba="0.8603 0.1566 0.1355 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.037" rgba="0.8603 0.1566 0.1355 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.15 1.372 0.1855" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.0415 0.0415 0.1555" rgba="0.2119 0.3708 0.239 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.0415 0.0415 0.1555" rgba="0.2119 0.3708 0.239 1"/>
    </body>
    <body name="ent30" mocap="true" pos="2.315 2.8295 0.8155" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.1155 0.0555 0.0555" rgba="0.8883 0.6901 0.3432 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.1155 0.0555 0.0555" rgba="0.8883 0.6901 0.3432 1"/>
    </body>
    <body name="ent31" mocap="true" pos="2.5485 4.85 0.097" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.0945 0.014 0.007" rgba="0.879 0.7983 0.8274 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.0945 0.014 0.007" rgba="0.879 0.7983 0.8274 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.373 2.7365 0.044" euler="0 0 -1.5708">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.1155 0.1155 0.014" rgba="0.889 0.98 0.8744 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.1155 0.1155 0.014" rgba="0.889 0.98 0.8744 1"/>
    </body>
    <body name="ent33" mocap="true" pos="0.373 2.9 0.0435" euler="0 0 -1.5708">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.113 0.113 0.0135" rgba="0.98 0.9472 0.9668 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.113 0.113 0.0135" rgba="0.98 0.9472 0.9668 1"/>
    </body>
    <body name="ent34" mocap="true" pos="2.9095 0.12 0.9295" euler="0 0 0">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.1455 0.0195 0.0095" rgba="0.6631 0.6552 0.7128 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.1455 0.0195 0.0095" rgba="0.6631 0.6552 0.7128 1"/>
    </body>
    <body name="ent35" mocap="true" pos="5.315 2.2875 1.0235" euler="0 0 1.5708">
      <geom name="ent35_box" type="box" pos="0 0 -50" size="0.0945 0.0755 0.1035" rgba="0.5872 0.6298 0.7087 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 0" size="0.0945 0.0755 0.1035" rgba="0.5872 0.6298 0.7087 1"/>
    </body>
    <body name="ent36" mocap="true" pos="4.7905 0.458 1.0075" euler="0 0 0">
      <geom name="ent36_box" type="box" pos="0 0 -50" size="0.034 0.034 0.0875" rgba="0.3873 0.6435 0.4785 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 0" size="0.034 0.034 0.0875" rgba="0.3873 0.6435 0.4785 1"/>
    </body>
    <body name="ent37" mocap="true" pos="0.65 0.12 1.0595" euler="0 0 0">
      <geom name="ent37_box" type="box" pos="0 0 -50" size="0.1085 0.087 0.1195" rgba="0.5835 0.5782 0.6927 1"/>
      <geom name="ent37_ell" type="ellipsoid" pos="0 0 0" size="0.1085 0.087 0.1195" rgba="0.5835 0.5782 0.6927 1"/>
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
    <text name="lacma.seed" data="36"/>
    <text name="lacma.size" data="5.75 5"/>
    <text name="lacma.ent00" data="CounterTop"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="StoveBurner"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="DiningTable"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent10" data="Fridge"/>
    <text name="lacma.ent11" data="Microwave"/>
    <text name="lacma.ent12" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=3"/>
    <text name="lacma.ent16" data="Apple on=ent04 spot=0"/>
    <text name="lacma.ent17" data="Bowl on=ent03 spot=5"/>
    <text name="lacma.ent18" data="Mug on=ent03 spot=0"/>
    <text name="lacma.ent19" data="Knife on=ent14 spot=0"/>
    <text name="lacma.ent20" data="Potato on=ent04 spot=3"/>
    <text name="lacma.ent21" data="Plate on=ent04 spot=4"/>
    <text name="lacma.ent22" data="Egg on=ent03 spot=3"/>
    <text name="lacma.ent23" data="Plate on=ent00 spot=0"/>
    <text name="lacma.ent24" data="WineBottle on=ent03 spot=1"/>
    <text name="lacma.ent25" data="Pot on=ent00 spot=2"/>
    <text name="lacma.ent26" data="Apple on=ent04 spot=2"/>
    <text name="lacma.ent27" data="Ladle on=ent00 spot=3"/>
    <text name="lacma.ent28" data="Apple on=ent04 spot=1"/>
    <text name="lacma.ent29" data="WineBottle on=ent10 spot=5"/>
    <text name="lacma.ent30" data="Bread on=ent04 spot=5"/>
    <text name="lacma.ent31" data="ButterKnife on=ent14 spot=5"/>
    <text name="lacma.ent32" data="Plate on=ent12 spot=2"/>
    <text name="lacma.ent33" data="Plate on=ent12 spot=0"/>
    <text name="lacma.ent34" data="Knife on=ent03 spot=4"/>
    <text name="lacma.ent35" data="Kettle on=ent00 spot=1"/>
    <text name="lacma.ent36" data="SoapBottle on=ent03 spot=2"/>
    <text name="lacma.ent37" data="Kettle on=ent02 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="0.5 3.75 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
