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
    <body name="ent01" pos="1.35 3.944 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.6115 0.306 0.025" rgba="0.4644 0.3698 0.2456 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.3669 0.1836 0.35" rgba="0.3715 0.2959 0.1965 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.6115 0.306 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.2705 1.3 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.595 0.2705 0.43" rgba="0.4303 0.2232 0.1191 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.595 0.2705 0.02" rgba="0.3442 0.1786 0.0953 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.595 0.2705 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="4.7805 0.8 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2195 0.2195 0.025" rgba="0.5662 0.452 0.2965 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1317 0.1317 0.275" rgba="0.453 0.3616 0.2372 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2195 0.2195 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.85 4.071 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.4605 0.179 0.58" rgba="0.6495 0.6088 0.419 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.4605 0.179 0.02" rgba="0.5196 0.4871 0.3352 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.4605 0.179 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="2.85 4.0645 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1855 0.1855 0.26" rgba="0.3374 0.381 0.2337 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.167 0.167 0.015" rgba="0.27 0.3048 0.187 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1855 0.1855 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="3.7 0.376 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0.1 0.225" size="0.376 0.276 0.225" rgba="0.6099 0.3573 0.3677 1"/>
      <geom name="ent06_v1" type="box" pos="0 -0.276 0.4" size="0.376 0.1 0.4" rgba="0.488 0.2859 0.2942 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.4" size="0.376 0.376 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="4.7805 2.9 0" euler="0 0 1.5708">
      <geom name="ent07_v0" type="box" pos="0 0 0.575" size="0.2195 0.2195 0.025" rgba="0.5239 0.408 0.3301 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.275" size="0.1317 0.1317 0.275" rgba="0.4191 0.3264 0.2641 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.3" size="0.2195 0.2195 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.272 0.015 0.275" size="0.272 0.015 0.275" rgba="0.3379 0.366 0.3454 1"/>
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
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.3265 0.015 0.425" size="0.3265 0.015 0.425" rgba="0.5543 0.4774 0.3486 1"/>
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
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.15 0.015 0.15" size="0.15 0.015 0.15" rgba="0.425 0.425 0.425 1"/>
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
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2935 0.35" size="0.306 0.015 0.35" rgba="0.4639 0.3104 0.2081 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.246 0.2485 0.015" rgba="0.382 0.2556 0.1714 1"/>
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
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.293 0.35" size="0.306 0.015 0.35" rgba="0.49 0.3436 0.2999 1"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.246 0.248 0.015" rgba="0.4035 0.283 0.247 1"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="4.88 0.8995 0.83" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1125 0.1125 0.23" rgba="0.9064 0.8527 0.6205 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1125 0.1125 0.23" rgba="0.9064 0.8527 0.6205 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.8415 4.13 0.7705" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1115 0.081 0.0205" rgba="0.6716 0.1772 0.2534 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1115 0.081 0.0205" rgba="0.6716 0.1772 0.2534 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.5915 0.17 0.608" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0415 0.0775 0.008" rgba="0.1648 0.1093 0.1374 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0415 0.0775 0.008" rgba="0.1648 0.1093 0.1374 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.394 3.1735 0.0895" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.054 0.054 0.0595" rgba="0.85 0.9583 0.7923 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.054 0.054 0.0595" rgba="0.85 0.9583 0.7923 1"/>
    </body>
    <body name="ent19" mocap="true" pos="4.681 2.9995 0.6465" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.056 0.0325 0.0465" rgba="0.8646 0.3564 0.2304 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.056 0.0325 0.0465" rgba="0.8646 0.3564 0.2304 1"/>
    </body>
    <body name="ent20" mocap="true" pos="4.681 0.7005 0.605" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.0845 0.005 0.005" rgba="0.9455 0.8367 0.089 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.0845 0.005 0.005" rgba="0.9455 0.8367 0.089 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.5095 4.012 1.2055" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0635 0.0635 0.0055" rgba="0.8874 0.8028 0.8424 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0635 0.0635 0.0055" rgba="0.8874 0.8028 0.8424 1"/>
    </body>
    <body name="ent22" mocap="true" pos="1.35 4.13 0.7555" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.064 0.064 0.0055" rgba="0.8609 0.8829 0.8591 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.064 0.064 0.0055" rgba="0.8609 0.8829 0.8591 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.15 2.3 0.0955" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.063 0.063 0.0055" rgba="0.9023 0.8891 0.9604 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.063 0.063 0.0055" rgba="0.9023 0.8891 0.9604 1"/>
    </body>
    <body name="ent24" mocap="true" pos="4.1905 4.13 1.3335" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.064 0.064 0.1335" rgba="0.7186 0.6371 0.6588 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.064 0.064 0.1335" rgba="0.7186 0.6371 0.6588 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.12 1.775 0.91" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.034 0.0195 0.01" rgba="0.7834 0.8162 0.2677 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.034 0.0195 0.01" rgba="0.7834 0.8162 0.2677 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.421 1.3 0.9485" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.058 0.034 0.0485" rgba="0.7962 0.3222 0.2496 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.058 0.034 0.0485" rgba="0.7962 0.3222 0.2496 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.421 0.825 1.0305" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.065 0.065 0.1305" rgba="0.3218 0.5402 0.5717 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.065 0.065 0.1305" rgba="0.3218 0.5402 0.5717 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.8585 4.13 0.866" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.1625 0.139 0.116" rgba="0.7472 0.5303 0.3564 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.1625 0.139 0.116" rgba="0.7472 0.5303 0.3564 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.8585 3.758 0.866" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.162 0.139 0.116" rgba="0.7805 0.5666 0.4402 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.162 0.139 0.116" rgba="0.7805 0.5666 0.4402 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.444 0.22 0.516" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.2465 0.192 0.066" rgba="0.8984 0.8506 0.5928 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.2465 0.192 0.066" rgba="0.8984 0.8506 0.5928 1"/>
    </body>
    <body name="ent31" mocap="true" pos="4.85 3.722 0.041" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.038 0.022 0.011" rgba="0.9036 0.7645 0.3183 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.038 0.022 0.011" rgba="0.9036 0.7645 0.3183 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.421 1.775 1.017" euler="0 0 -1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.1635 0.1405 0.117" rgba="0.7573 0.5894 0.4104 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.1635 0.1405 0.117" rgba="0.7573 0.5894 0.4104 1"/>
    </body>
    <body name="ent33" mocap="true" pos="4.681 2.8005 0.6045" euler="0 0 1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.08 0.0045 0.0045" rgba="0.9041 0.8458 0.135 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.08 0.0045 0.0045" rgba="0.9041 0.8458 0.135 1"/>
    </body>
    <body name="ent34" mocap="true" pos="0.12 0.825 0.9545" euler="0 0 -1.5708">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.0655 0.038 0.0545" rgba="0.8696 0.2758 0.1404 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.0655 0.038 0.0545" rgba="0.8696 0.2758 0.1404 1"/>
    </body>
    <body name="ent35" mocap="true" pos="2.2 0.17 0.664" euler="0 0 0">
      <geom name="ent35_box" type="box" pos="0 0 -50" size="0.24 0.1865 0.064" rgba="0.9059 0.7981 0.5214 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 0" size="0.24 0.1865 0.064" rgba="0.9059 0.7981 0.5214 1"/>
    </body>
    <body name="ent36" mocap="true" pos="3.444 0.532 0.5105" euler="0 0 0">
      <geom name="ent36_box" type="box" pos="0 0 -50" size="0.2275 0.177 0.0605" rgba="0.8786 0.8596 0.678 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 0" size="0.2275 0.177 0.0605" rgba="0.8786 0.8596 0.678 1"/>
    </body>
    <body name="ent37" mocap="true" pos="4.681 2.9 0.607" euler="0 0 1.5708">
      <geom name="ent37_box" type="box" pos="0 0 0" size="0.0385 0.072 0.007" rgba="0.0562 0.0816 0.1714 1"/>
      <geom name="ent37_ell" type="ellipsoid" pos="0 0 -50" size="0.0385 0.072 0.007" rgba="0.0562 0.0816 0.1714 1"/>
    </body>
    <body name="ent38" mocap="true" pos="1.35 3.758 0.7965" euler="0 0 3.1416">
      <geom name="ent38_box" type="box" pos="0 0 0" size="0.056 0.0325 0.0465" rgba="0.7766 0.3261 0.2544 1"/>
      <geom name="ent38_ell" type="ellipsoid" pos="0 0 -50" size="0.056 0.0325 0.0465" rgba="0.7766 0.3261 0.2544 1"/>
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
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="ArmChair"/>
    <text name="lacma.ent07" data="SideTable"/>
    <text name="lacma.ent10" data="Safe"/>
    <text name="lacma.ent11" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent03 spot=5"/>
    <text name="lacma.ent16" data="Book on=ent01 spot=4"/>
    <text name="lacma.ent17" data="CellPhone on=ent00 spot=4"/>
    <text name="lacma.ent18" data="Mug on=ent11 spot=2"/>
    <text name="lacma.ent19" data="AlarmClock on=ent07 spot=2"/>
    <text name="lacma.ent20" data="Pencil on=ent03 spot=1"/>
    <text name="lacma.ent21" data="CD on=ent04 spot=2"/>
    <text name="lacma.ent22" data="CD on=ent01 spot=3"/>
    <text name="lacma.ent23" data="CD on=ent13 spot=3"/>
    <text name="lacma.ent24" data="Statue on=ent04 spot=4"/>
    <text name="lacma.ent25" data="KeyChain on=ent02 spot=4"/>
    <text name="lacma.ent26" data="AlarmClock on=ent02 spot=0"/>
    <text name="lacma.ent27" data="Vase on=ent02 spot=2"/>
    <text name="lacma.ent28" data="Box on=ent01 spot=5"/>
    <text name="lacma.ent29" data="Box on=ent01 spot=2"/>
    <text name="lacma.ent30" data="Pillow on=ent06 spot=4"/>
    <text name="lacma.ent31" data="KeyChain on=ent10 spot=5"/>
    <text name="lacma.ent32" data="Box on=ent02 spot=1"/>
    <text name="lacma.ent33" data="Pencil on=ent07 spot=1"/>
    <text name="lacma.ent34" data="AlarmClock on=ent02 spot=5"/>
    <text name="lacma.ent35" data="Pillow on=ent00 spot=3"/>
    <text name="lacma.ent36" data="Pillow on=ent06 spot=1"/>
    <text name="lacma.ent37" data="CellPhone on=ent07 spot=0"/>
    <text name="lacma.ent38" data="AlarmClock on=ent01 spot=0"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.25 4 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
