<mujoco model="bedroom_013">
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
    <light name="sun" directional="true" pos="2.5 2.125 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.5 2.125 0" size="0 0 0.05" rgba="0.5477 0.5123 0.3814 1"/>
    <geom name="wall_s" type="box" pos="2.5 -0.05 1.3" size="2.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8636 0.8588 0.7762 1"/>
    <geom name="wall_n" type="box" pos="2.5 4.3 1.3" size="2.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8636 0.8588 0.7762 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.125 1.3" size="0.05 2.125 1.3" contype="0" conaffinity="1" rgba="0.8636 0.8588 0.7762 1"/>
    <geom name="wall_e" type="box" pos="5.05 2.125 1.3" size="0.05 2.125 1.3" contype="0" conaffinity="1" rgba="0.8636 0.8588 0.7762 1"/>
    <geom name="ceiling" type="box" pos="2.5 2.125 2.65" size="2.6 2.225 0.05" group="1" rgba="0.9067 0.9017 0.815 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.2 0.9105 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.7285 0.8605 0.3" rgba="0.8125 0.8684 0.9297 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.8605 0.5" size="0.7285 0.05 0.5" rgba="0.65 0.6947 0.7438 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.7285 0.9105 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="2.15 3.944 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.6115 0.306 0.025" rgba="0.5435 0.3355 0.215 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.3669 0.1836 0.35" rgba="0.4348 0.2684 0.172 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.6115 0.306 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.255 0.95 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.5605 0.255 0.43" rgba="0.3549 0.2609 0.1454 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.5605 0.255 0.02" rgba="0.284 0.2087 0.1163 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.5605 0.255 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="4.7765 2.85 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2235 0.2235 0.025" rgba="0.5942 0.4473 0.3123 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1341 0.1341 0.275" rgba="0.4754 0.3578 0.2499 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2235 0.2235 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.75 0.185 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.185 0.185 0.26" rgba="0.2646 0.3508 0.2478 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1665 0.1665 0.015" rgba="0.2117 0.2806 0.1982 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.185 0.185 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="1.1 4.001 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.575" size="0.249 0.249 0.025" rgba="0.5848 0.3933 0.3509 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.275" size="0.1494 0.1494 0.275" rgba="0.4678 0.3147 0.2807 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.3" size="0.249 0.249 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="4.728 3.6 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.257 0.275" size="0.272 0.015 0.275" rgba="0.3975 0.4306 0.4063 1"/>
      <geom name="ent10_left" type="box" pos="-0.257 0 0.275" size="0.015 0.272 0.275" rgba="0.3975 0.4306 0.4063 1"/>
      <geom name="ent10_right" type="box" pos="0.257 0 0.275" size="0.015 0.272 0.275" rgba="0.3975 0.4306 0.4063 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.535" size="0.242 0.242 0.015" rgba="0.3975 0.4306 0.4063 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.242 0.242 0.015" rgba="0.3975 0.4306 0.4063 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.275" size="0.272 0.272 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.272 0.272 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.93" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.272 0.015 0.275" size="0.272 0.015 0.275" rgba="0.3379 0.366 0.3454 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="0.272 3.35 0" euler="0 0 -1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.257 0.425" size="0.3265 0.015 0.425" rgba="0.6521 0.5617 0.4101 1"/>
      <geom name="ent11_left" type="box" pos="-0.3115 0 0.425" size="0.015 0.272 0.425" rgba="0.6521 0.5617 0.4101 1"/>
      <geom name="ent11_right" type="box" pos="0.3115 0 0.425" size="0.015 0.272 0.425" rgba="0.6521 0.5617 0.4101 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.835" size="0.2965 0.242 0.015" rgba="0.6521 0.5617 0.4101 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2965 0.242 0.015" rgba="0.6521 0.5617 0.4101 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.425" size="0.3265 0.272 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.3265 0.272 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="42.75" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.3265 0.015 0.425" size="0.3265 0.015 0.425" rgba="0.5543 0.4774 0.3486 1" mass="1"/>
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
    <body name="ent13" pos="0.2785 2.3 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2635 0.35" size="0.306 0.015 0.35" rgba="0.5458 0.3652 0.2448 1"/>
      <geom name="ent13_left" type="box" pos="-0.291 0 0.35" size="0.015 0.2785 0.35" rgba="0.5458 0.3652 0.2448 1"/>
      <geom name="ent13_right" type="box" pos="0.291 0 0.35" size="0.015 0.2785 0.35" rgba="0.5458 0.3652 0.2448 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.276 0.2485 0.015" rgba="0.5458 0.3652 0.2448 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.276 0.2485 0.015" rgba="0.5458 0.3652 0.2448 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.306 0.2785 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2935 0.35" size="0.306 0.015 0.35" rgba="0.4639 0.3104 0.2081 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.246 0.2485 0.015" rgba="0.382 0.2556 0.1714 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="4.722 2.2 0" euler="0 0 1.5708">
      <geom name="ent14_back" type="box" pos="0 -0.263 0.35" size="0.306 0.015 0.35" rgba="0.5765 0.4043 0.3529 1"/>
      <geom name="ent14_left" type="box" pos="-0.291 0 0.35" size="0.015 0.278 0.35" rgba="0.5765 0.4043 0.3529 1"/>
      <geom name="ent14_right" type="box" pos="0.291 0 0.35" size="0.015 0.278 0.35" rgba="0.5765 0.4043 0.3529 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.276 0.248 0.015" rgba="0.5765 0.4043 0.3529 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.276 0.248 0.015" rgba="0.5765 0.4043 0.3529 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.306 0.278 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.293 0.35" size="0.306 0.015 0.35" rgba="0.49 0.3436 0.2999 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.246 0.248 0.015" rgba="0.4035 0.283 0.247 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="1.1 4.1255 0.826" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1105 0.1105 0.226" rgba="0.9343 0.9054 0.5413 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1105 0.1105 0.226" rgba="0.9343 0.9054 0.5413 1"/>
    </body>
    <body name="ent16" mocap="true" pos="4.7765 2.9617 0.62" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1105 0.0805 0.02" rgba="0.6572 0.2685 0.2071 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1105 0.0805 0.02" rgba="0.6572 0.2685 0.2071 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.8357 0.3868 0.607" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.037 0.069 0.007" rgba="0.096 0.1664 0.0777 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.037 0.069 0.007" rgba="0.096 0.1664 0.0777 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.5577 4.097 0.81" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0545 0.0545 0.06" rgba="0.8376 0.976 0.8305 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0545 0.0545 0.06" rgba="0.8376 0.976 0.8305 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.934 3.8765 0.6525" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.063 0.037 0.0525" rgba="0.8468 0.3099 0.2573 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.063 0.037 0.0525" rgba="0.8468 0.3099 0.2573 1"/>
    </body>
    <body name="ent20" mocap="true" pos="1.1 3.8765 0.6055" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.092 0.0055 0.0055" rgba="0.8849 0.8713 0.1714 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.092 0.0055 0.0055" rgba="0.8849 0.8713 0.1714 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.4442 2.423 0.095" euler="0 0 -1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0625 0.0625 0.005" rgba="0.7739 0.808 0.9301 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0625 0.0625 0.005" rgba="0.7739 0.808 0.9301 1"/>
    </body>
    <body name="ent22" mocap="true" pos="4.6275 2.7383 0.611" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.038 0.0215 0.011" rgba="0.8703 0.7762 0.2712 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.038 0.0215 0.011" rgba="0.8703 0.7762 0.2712 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.15 3.791 0.8755" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.06 0.06 0.1255" rgba="0.7315 0.656 0.6385 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.06 0.06 0.1255" rgba="0.7315 0.656 0.6385 1"/>
    </body>
    <body name="ent24" mocap="true" pos="4.7765 2.7383 0.728" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0615 0.0615 0.128" rgba="0.7527 0.7205 0.6115 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0615 0.0615 0.128" rgba="0.7527 0.7205 0.6115 1"/>
    </body>
    <body name="ent25" mocap="true" pos="1.8357 0.9605 0.6555" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.2085 0.162 0.0555" rgba="0.9716 0.7772 0.6034 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.2085 0.162 0.0555" rgba="0.9716 0.7772 0.6034 1"/>
    </body>
    <body name="ent26" mocap="true" pos="1.266 3.8765 0.6515" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.062 0.036 0.0515" rgba="0.8093 0.3174 0.2625 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.062 0.036 0.0515" rgba="0.8093 0.3174 0.2625 1"/>
    </body>
    <body name="ent27" mocap="true" pos="1.7423 4.097 0.7555" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0645 0.0645 0.0055" rgba="0.8 0.9083 0.8423 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0645 0.0645 0.0055" rgba="0.8 0.9083 0.8423 1"/>
    </body>
    <body name="ent28" mocap="true" pos="4.6275 2.9617 0.6055" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.07 0.0055 0.0055" rgba="0.1564 0.2304 0.6974 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.07 0.0055 0.0055" rgba="0.1564 0.2304 0.6974 1"/>
    </body>
    <body name="ent29" mocap="true" pos="4.9255 2.7383 0.6055" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0455 0.0295 0.0055" rgba="0.1955 0.5367 0.789 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0455 0.0295 0.0055" rgba="0.1955 0.5367 0.789 1"/>
    </body>
    <body name="ent30" mocap="true" pos="2.5577 3.791 0.7565" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0795 0.0065 0.0065" rgba="0.0528 0.1424 0.7508 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0795 0.0065 0.0065" rgba="0.0528 0.1424 0.7508 1"/>
    </body>
    <body name="ent31" mocap="true" pos="4.9255 2.9617 0.6055" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.0705 0.0055 0.0055" rgba="0.1109 0.2329 0.6591 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.0705 0.0055 0.0055" rgba="0.1109 0.2329 0.6591 1"/>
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
    <text name="lacma.room_type" data="bedroom"/>
    <text name="lacma.seed" data="13"/>
    <text name="lacma.size" data="5 4.25"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="SideTable"/>
    <text name="lacma.ent10" data="Safe"/>
    <text name="lacma.ent11" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent05 spot=3"/>
    <text name="lacma.ent16" data="Book on=ent03 spot=3"/>
    <text name="lacma.ent17" data="CellPhone on=ent00 spot=4"/>
    <text name="lacma.ent18" data="Mug on=ent01 spot=4"/>
    <text name="lacma.ent19" data="AlarmClock on=ent05 spot=2"/>
    <text name="lacma.ent20" data="Pencil on=ent05 spot=0"/>
    <text name="lacma.ent21" data="CD on=ent13 spot=0"/>
    <text name="lacma.ent22" data="KeyChain on=ent03 spot=0"/>
    <text name="lacma.ent23" data="Statue on=ent01 spot=0"/>
    <text name="lacma.ent24" data="Statue on=ent03 spot=2"/>
    <text name="lacma.ent25" data="Pillow on=ent00 spot=2"/>
    <text name="lacma.ent26" data="AlarmClock on=ent05 spot=1"/>
    <text name="lacma.ent27" data="CD on=ent01 spot=5"/>
    <text name="lacma.ent28" data="Pen on=ent03 spot=1"/>
    <text name="lacma.ent29" data="CreditCard on=ent03 spot=4"/>
    <text name="lacma.ent30" data="Pen on=ent01 spot=1"/>
    <text name="lacma.ent31" data="Pen on=ent03 spot=5"/>
  </custom>
  <keyframe>
    <key name="start" qpos="3.25 2.25 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
