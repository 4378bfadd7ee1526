<mujoco model="bathroom_039">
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
    <light name="sun" directional="true" pos="1.5 1.625 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.5 1.625 0" size="0 0 0.05" rgba="0.8151 0.7472 0.8287 1"/>
    <geom name="wall_s" type="box" pos="1.5 -0.05 1.3" size="1.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.811 0.8702 0.7868 1"/>
    <geom name="wall_n" type="box" pos="1.5 3.3 1.3" size="1.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.811 0.8702 0.7868 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.625 1.3" size="0.05 1.625 1.3" contype="0" conaffinity="1" rgba="0.811 0.8702 0.7868 1"/>
    <geom name="wall_e" type="box" pos="3.05 1.625 1.3" size="0.05 1.625 1.3" contype="0" conaffinity="1" rgba="0.811 0.8702 0.7868 1"/>
    <geom name="ceiling" type="box" pos="1.5 1.625 2.65" size="1.6 1.725 0.05" group="1" rgba="0.8515 0.9137 0.8262 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="1.35 2.856 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1518 0.294 0.21" rgba="0.98 0.9266 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.294 0.375" size="0.253 0.1 0.375" rgba="0.784 0.7413 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.253 0.394 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.345 1 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.501 0.345 0.4" rgba="0.8399 0.9424 0.9358 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.285 0.46" size="0.501 0.06 0.46" rgba="0.6719 0.7539 0.7486 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.501 0.345 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.6115 1.35 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.777 0.3885 0.075" rgba="0.8884 0.98 0.98 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.3385 0.275" size="0.777 0.05 0.275" rgba="0.7107 0.784 0.784 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.777 0.3885 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.2835 2.45 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.721 0.2835 0.44" rgba="0.708 0.8119 0.6995 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.721 0.2835 0.02" rgba="0.5664 0.6495 0.5596 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.721 0.2835 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.8 3.0915 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1585 0.1585 0.26" rgba="0.3229 0.2853 0.2744 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1426 0.1426 0.015" rgba="0.2583 0.2282 0.2196 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1585 0.1585 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.65 0.058 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 -0.038 0.85" size="0.194 0.02 0.25" rgba="0.6453 0.7337 0.7281 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.194 0.058 0.02" rgba="0.5163 0.587 0.5825 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.194 0.058 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="2.8175 2.65 0" euler="0 0 1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.469 0.1825 0.58" rgba="0.6883 0.6043 0.3967 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.469 0.1825 0.02" rgba="0.5507 0.4834 0.3174 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.469 0.1825 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="2.25 0.2425 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.2275 0.425" size="0.291 0.015 0.425" rgba="0.5483 0.4715 0.3244 1"/>
      <geom name="ent10_left" type="box" pos="-0.276 0 0.425" size="0.015 0.2425 0.425" rgba="0.5483 0.4715 0.3244 1"/>
      <geom name="ent10_right" type="box" pos="0.276 0 0.425" size="0.015 0.2425 0.425" rgba="0.5483 0.4715 0.3244 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.261 0.2125 0.015" rgba="0.5483 0.4715 0.3244 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.261 0.2125 0.015" rgba="0.5483 0.4715 0.3244 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.291 0.2425 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.291 0.2425 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.291 0.015 0.425" size="0.291 0.015 0.425" rgba="0.4661 0.4008 0.2758 1"/>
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
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.15 0.015 0.15" size="0.15 0.015 0.15" rgba="0.425 0.425 0.425 1"/>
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
    <body name="ent13" pos="2.25 3.0085 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.2265 0.35" size="0.2655 0.015 0.35" rgba="0.5738 0.4955 0.2987 1"/>
      <geom name="ent13_left" type="box" pos="-0.2505 0 0.35" size="0.015 0.2415 0.35" rgba="0.5738 0.4955 0.2987 1"/>
      <geom name="ent13_right" type="box" pos="0.2505 0 0.35" size="0.015 0.2415 0.35" rgba="0.5738 0.4955 0.2987 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2355 0.2115 0.015" rgba="0.5738 0.4955 0.2987 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2355 0.2115 0.015" rgba="0.5738 0.4955 0.2987 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2655 0.2415 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2565 0.35" size="0.2655 0.015 0.35" rgba="0.4877 0.4212 0.2539 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2055 0.2115 0.015" rgba="0.4016 0.3469 0.2091 1"/>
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
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.165 0.15" size="0.15 0.015 0.15" rgba="0.425 0.425 0.425 1"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.09 0.12 0.015" rgba="0.35 0.35 0.35 1"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="0.57 1.381 0.964" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0435 0.1095 0.164" rgba="0.7321 0.8211 0.8421 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0435 0.1095 0.164" rgba="0.7321 0.8211 0.8421 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.3818 3.03 0.4365" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.049 0.0325 0.0165" rgba="0.9529 0.7548 0.853 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.049 0.0325 0.0165" rgba="0.9529 0.7548 0.853 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.3182 3.03 0.4305" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.132 0.132 0.0105" rgba="0.6083 0.2628 0.575 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.132 0.132 0.0105" rgba="0.6083 0.2628 0.575 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.12 3.051 0.9705" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.0505 0.0505 0.0505" rgba="0.9217 0.98 0.98 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.0505 0.0505 0.0505" rgba="0.9217 0.98 0.98 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.12 1.849 1.041" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.039 0.039 0.121" rgba="0.1777 0.5652 0.9378 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.039 0.039 0.121" rgba="0.1777 0.5652 0.9378 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.65 0.05 1.2725" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.1515 0.0255 0.2025" rgba="0.2642 0.5728 0.7738 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.1515 0.0255 0.2025" rgba="0.2642 0.5728 0.7738 1"/>
    </body>
    <body name="ent21" mocap="true" pos="1.35 3.03 0.55" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0415 0.0415 0.13" rgba="0.1373 0.435 0.8277 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0415 0.0415 0.13" rgba="0.1373 0.435 0.8277 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.343 2.007 0.1595" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.12 0.12 0.0095" rgba="0.544 0.2797 0.5501 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.12 0.12 0.0095" rgba="0.544 0.2797 0.5501 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.755 2.65 1.294" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0365 0.0365 0.094" rgba="0.4772 0.6419 0.3746 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0365 0.0365 0.094" rgba="0.4772 0.6419 0.3746 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.343 0.693 0.392" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0805 0.0805 0.242" rgba="0.4302 0.1217 0.0615 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0805 0.0805 0.242" rgba="0.4302 0.1217 0.0615 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.88 1.35 0.358" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0695 0.0695 0.208" rgba="0.5084 0.1442 0.1549 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0695 0.0695 0.208" rgba="0.5084 0.1442 0.1549 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.447 2.45 0.9355" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.046 0.0305 0.0155" rgba="0.98 0.7177 0.7835 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.046 0.0305 0.0155" rgba="0.98 0.7177 0.7835 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.447 3.051 0.9875" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0335 0.0335 0.0675" rgba="0.8736 0.8649 0.8149 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0335 0.0335 0.0675" rgba="0.8736 0.8649 0.8149 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.12 2.45 0.9755" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0555 0.0555 0.0555" rgba="0.98 0.9348 0.895 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0555 0.0555 0.0555" rgba="0.98 0.9348 0.895 1"/>
    </body>
    <body name="ent29" mocap="true" pos="1.3182 2.682 0.4715" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.0515 0.0515 0.0515" rgba="0.98 0.98 0.98 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.0515 0.0515 0.0515" rgba="0.98 0.98 0.98 1"/>
    </body>
    <body name="ent30" mocap="true" pos="2.343 1.35 0.1605" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.1295 0.1295 0.0105" rgba="0.5369 0.344 0.6325 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.1295 0.1295 0.0105" rgba="0.5369 0.344 0.6325 1"/>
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
    <text name="lacma.room_type" data="bathroom"/>
    <text name="lacma.seed" data="39"/>
    <text name="lacma.size" data="3 3.25"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent06" data="Shelf"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=1"/>
    <text name="lacma.ent16" data="SoapBar on=ent00 spot=4"/>
    <text name="lacma.ent17" data="Cloth on=ent00 spot=5"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent03 spot=4"/>
    <text name="lacma.ent19" data="SprayBottle on=ent03 spot=5"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=3"/>
    <text name="lacma.ent21" data="SprayBottle on=ent00 spot=3"/>
    <text name="lacma.ent22" data="Cloth on=ent02 spot=2"/>
    <text name="lacma.ent23" data="SoapBottle on=ent06 spot=0"/>
    <text name="lacma.ent24" data="Plunger on=ent02 spot=1"/>
    <text name="lacma.ent25" data="Plunger on=ent02 spot=3"/>
    <text name="lacma.ent26" data="SoapBar on=ent03 spot=0"/>
    <text name="lacma.ent27" data="Candle on=ent03 spot=1"/>
    <text name="lacma.ent28" data="ToiletPaper on=ent03 spot=3"/>
    <text name="lacma.ent29" data="ToiletPaper on=ent00 spot=2"/>
    <text name="lacma.ent30" data="Cloth on=ent02 spot=0"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.75 1.25 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
