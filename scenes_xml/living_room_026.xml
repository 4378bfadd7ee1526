<mujoco model="living_room_026">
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
    <light name="sun" directional="true" pos="3 2.625 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3 2.625 0" size="0 0 0.05" rgba="0.6033 0.3795 0.3527 1"/>
    <geom name="wall_s" type="box" pos="3 -0.05 1.3" size="3.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8593 0.849 0.7687 1"/>
    <geom name="wall_n" type="box" pos="3 5.3 1.3" size="3.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8593 0.849 0.7687 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.625 1.3" size="0.05 2.625 1.3" contype="0" conaffinity="1" rgba="0.8593 0.849 0.7687 1"/>
    <geom name="wall_e" type="box" pos="6.05 2.625 1.3" size="0.05 2.625 1.3" contype="0" conaffinity="1" rgba="0.8593 0.849 0.7687 1"/>
    <geom name="ceiling" type="box" pos="3 2.625 2.65" size="3.1 2.725 0.05" group="1" rgba="0.9023 0.8914 0.8071 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="5.509 2.6 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="1.0915 0.391 0.225" rgba="0.3575 0.4226 0.5764 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.391 0.4" size="1.0915 0.1 0.4" rgba="0.286 0.338 0.4611 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="1.0915 0.491 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="1 0.2065 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.642 0.2065 0.255" rgba="0.228 0.3083 0.2163 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.642 0.2065 0.02" rgba="0.1824 0.2467 0.173 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.642 0.2065 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.05 2.1 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.571 0.3425 0.025" rgba="0.4238 0.3276 0.1867 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.3426 0.2055 0.2" rgba="0.339 0.2621 0.1493 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.571 0.3425 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="5.35 0.2355 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2355 0.2355 0.025" rgba="0.6063 0.4444 0.3699 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1413 0.1413 0.275" rgba="0.4851 0.3555 0.296 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2355 0.2355 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.261 1.45 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.43" size="0.574 0.261 0.43" rgba="0.3709 0.3252 0.1106 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.88" size="0.574 0.261 0.02" rgba="0.2967 0.2602 0.0885 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.45" size="0.574 0.261 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="1.8 5.0605 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1895 0.1895 0.26" rgba="0.2791 0.4099 0.3482 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1706 0.1706 0.015" rgba="0.2233 0.3279 0.2786 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1895 0.1895 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="3.2 0.276 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.575" size="0.276 0.276 0.025" rgba="0.5563 0.4761 0.2782 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.275" size="0.1656 0.1656 0.275" rgba="0.445 0.3809 0.2225 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.3" size="0.276 0.276 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="1.85 3.7 0" euler="0 0 0">
      <geom name="ent07_v0" type="box" pos="0 0 0.19" size="0.2615 0.2615 0.19" rgba="0.5383 0.4531 0.5397 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.4" size="0.2615 0.2615 0.02" rgba="0.4306 0.3625 0.4317 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.21" size="0.2615 0.2615 0.21" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.2415 3.2 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.2265 0.425" size="0.2895 0.015 0.425" rgba="0.5794 0.4635 0.417 1"/>
      <geom name="ent10_left" type="box" pos="-0.2745 0 0.425" size="0.015 0.2415 0.425" rgba="0.5794 0.4635 0.417 1"/>
      <geom name="ent10_right" type="box" pos="0.2745 0 0.425" size="0.015 0.2415 0.425" rgba="0.5794 0.4635 0.417 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2595 0.2115 0.015" rgba="0.5794 0.4635 0.417 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2595 0.2115 0.015" rgba="0.5794 0.4635 0.417 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.2895 0.2415 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2895 0.2415 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.18" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2895 0.015 0.425" size="0.2895 0.015 0.425" rgba="0.4925 0.394 0.3545 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="4.15 4.995 0" euler="0 0 3.1416">
      <geom name="ent11_back" type="box" pos="0 -0.24 0.275" size="0.255 0.015 0.275" rgba="0.3038 0.3873 0.4055 1"/>
      <geom name="ent11_left" type="box" pos="-0.24 0 0.275" size="0.015 0.255 0.275" rgba="0.3038 0.3873 0.4055 1"/>
      <geom name="ent11_right" type="box" pos="0.24 0 0.275" size="0.015 0.255 0.275" rgba="0.3038 0.3873 0.4055 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.535" size="0.225 0.225 0.015" rgba="0.3038 0.3873 0.4055 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.225 0.225 0.015" rgba="0.3038 0.3873 0.4055 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.275" size="0.255 0.255 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.255 0.255 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.7" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.255 0.015 0.275" size="0.255 0.015 0.275" rgba="0.2582 0.3292 0.3446 1" mass="1"/>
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
    <body name="ent13" pos="4.1 0.247 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.232 0.35" size="0.2715 0.015 0.35" rgba="0.5969 0.4911 0.3603 1"/>
      <geom name="ent13_left" type="box" pos="-0.2565 0 0.35" size="0.015 0.247 0.35" rgba="0.5969 0.4911 0.3603 1"/>
      <geom name="ent13_right" type="box" pos="0.2565 0 0.35" size="0.015 0.247 0.35" rgba="0.5969 0.4911 0.3603 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2415 0.217 0.015" rgba="0.5969 0.4911 0.3603 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2415 0.217 0.015" rgba="0.5969 0.4911 0.3603 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2715 0.247 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.262 0.35" size="0.2715 0.015 0.35" rgba="0.5074 0.4175 0.3063 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2115 0.217 0.015" rgba="0.4178 0.3438 0.2522 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="5.758 5.008 0.7855" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.172 0.172 0.7855" rgba="0.9016 0.8193 0.6622 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.172 0.172 0.7855" rgba="0.9016 0.8193 0.6622 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.6693 2.2713 0.5665" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.163 0.14 0.1165" rgba="0.735 0.6542 0.3582 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.163 0.14 0.1165" rgba="0.735 0.6542 0.3582 1"/>
    </body>
    <body name="ent17" mocap="true" pos="3.384 0.138 0.6125" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.025 0.0905 0.0125" rgba="0.1683 0.1297 0.1229 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.025 0.0905 0.0125" rgba="0.1683 0.1297 0.1229 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.535 0.2065 0.5605" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0365 0.021 0.0105" rgba="0.7817 0.6933 0.3738 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0365 0.021 0.0105" rgba="0.7817 0.6933 0.3738 1"/>
    </body>
    <body name="ent19" mocap="true" pos="5.193 0.3532 0.605" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0435 0.0285 0.005" rgba="0.186 0.4239 0.767 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0435 0.0285 0.005" rgba="0.186 0.4239 0.767 1"/>
    </body>
    <body name="ent20" mocap="true" pos="1.107 0.2065 0.6975" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0735 0.0735 0.1475" rgba="0.2346 0.5401 0.6773 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0735 0.0735 0.1475" rgba="0.2346 0.5401 0.6773 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.2 0.414 0.6525" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.105 0.063 0.0525" rgba="0.6374 0.7521 0.8048 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.105 0.063 0.0525" rgba="0.6374 0.7521 0.8048 1"/>
    </body>
    <body name="ent22" mocap="true" pos="5.6045 3.3277 0.564" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.1595 0.1365 0.114" rgba="0.8164 0.5739 0.433 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.1595 0.1365 0.114" rgba="0.8164 0.5739 0.433 1"/>
    </body>
    <body name="ent23" mocap="true" pos="5.2135 1.8723 0.458" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.0435 0.0815 0.008" rgba="0.1031 0.0789 0.1931 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.0435 0.0815 0.008" rgba="0.1031 0.0789 0.1931 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.3915 1.45 0.9185" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.103 0.075 0.0185" rgba="0.6091 0.1782 0.1906 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.103 0.075 0.0185" rgba="0.6091 0.1782 0.1906 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.893 0.2065 0.5615" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.023 0.0825 0.0115" rgba="0.0662 0.0787 0.2088 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.023 0.0825 0.0115" rgba="0.0662 0.0787 0.2088 1"/>
    </body>
    <body name="ent26" mocap="true" pos="5.35 0.1178 0.608" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.0435 0.0815 0.008" rgba="0.0994 0.106 0.1542 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.0435 0.0815 0.008" rgba="0.0994 0.106 0.1542 1"/>
    </body>
    <body name="ent27" mocap="true" pos="3.2 0.138 0.6685" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.034 0.034 0.0685" rgba="0.9122 0.9045 0.7979 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.034 0.034 0.0685" rgba="0.9122 0.9045 0.7979 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.3915 1.8327 0.9545" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.1085 0.065 0.0545" rgba="0.6082 0.7649 0.7961 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.1085 0.065 0.0545" rgba="0.6082 0.7649 0.7961 1"/>
    </body>
    <body name="ent29" mocap="true" pos="5.6045 1.8723 0.508" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.217 0.169 0.058" rgba="0.9557 0.7955 0.5487 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.217 0.169 0.058" rgba="0.9557 0.7955 0.5487 1"/>
    </body>
    <body name="ent30" mocap="true" pos="1.6693 1.9287 0.518" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.034 0.034 0.068" rgba="0.9642 0.9497 0.7358 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.034 0.034 0.068" rgba="0.9642 0.9497 0.7358 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.1305 1.8327 0.946" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.0915 0.055 0.046" rgba="0.6572 0.6952 0.8974 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.0915 0.055 0.046" rgba="0.6572 0.6952 0.8974 1"/>
    </body>
    <body name="ent32" mocap="true" pos="3.016 0.138 0.734" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.067 0.067 0.134" rgba="0.27 0.6495 0.5306 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.067 0.067 0.134" rgba="0.27 0.6495 0.5306 1"/>
    </body>
    <body name="ent33" mocap="true" pos="5.2135 3.3277 0.5815" euler="0 0 1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.184 0.158 0.1315" rgba="0.7093 0.594 0.3432 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.184 0.158 0.1315" rgba="0.7093 0.594 0.3432 1"/>
    </body>
    <body name="ent34" mocap="true" pos="1.321 0.2065 0.559" euler="0 0 0">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.0325 0.0185 0.009" rgba="0.8219 0.6956 0.2224 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.0325 0.0185 0.009" rgba="0.8219 0.6956 0.2224 1"/>
    </body>
    <body name="ent35" mocap="true" pos="2.05 1.9287 0.4595" euler="0 0 0">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.1455 0.097 0.0095" rgba="0.9038 0.8396 0.8838 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.1455 0.097 0.0095" rgba="0.9038 0.8396 0.8838 1"/>
    </body>
    <body name="ent36" mocap="true" pos="5.193 0.1178 0.6735" euler="0 0 0">
      <geom name="ent36_box" type="box" pos="0 0 -50" size="0.0365 0.0365 0.0735" rgba="0.9232 0.9516 0.7204 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 0" size="0.0365 0.0365 0.0735" rgba="0.9232 0.9516 0.7204 1"/>
    </body>
    <body name="ent37" mocap="true" pos="5.35 0.3532 0.605" euler="0 0 0">
      <geom name="ent37_box" type="box" pos="0 0 0" size="0.085 0.005 0.005" rgba="0.957 0.8533 0.1795 1"/>
      <geom name="ent37_ell" type="ellipsoid" pos="0 0 -50" size="0.085 0.005 0.005" rgba="0.957 0.8533 0.1795 1"/>
    </body>
    <body name="ent38" mocap="true" pos="0.465 0.2065 0.562" euler="0 0 0">
      <geom name="ent38_box" type="box" pos="0 0 0" size="0.024 0.0865 0.012" rgba="0.1714 0.1903 0.2024 1"/>
      <geom name="ent38_ell" type="ellipsoid" pos="0 0 -50" size="0.024 0.0865 0.012" rgba="0.1714 0.1903 0.2024 1"/>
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
    <text name="lacma.seed" data="26"/>
    <text name="lacma.size" data="6 5.25"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Dresser"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="SideTable"/>
    <text name="lacma.ent07" data="Ottoman"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent11" data="Safe"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent02 spot=1"/>
    <text name="lacma.ent17" data="RemoteControl on=ent06 spot=5"/>
    <text name="lacma.ent18" data="KeyChain on=ent01 spot=5"/>
    <text name="lacma.ent19" data="CreditCard on=ent03 spot=1"/>
    <text name="lacma.ent20" data="Vase on=ent01 spot=1"/>
    <text name="lacma.ent21" data="TissueBox on=ent06 spot=0"/>
    <text name="lacma.ent22" data="Box on=ent00 spot=5"/>
    <text name="lacma.ent23" data="CellPhone on=ent00 spot=1"/>
    <text name="lacma.ent24" data="Book on=ent04 spot=0"/>
    <text name="lacma.ent25" data="RemoteControl on=ent01 spot=0"/>
    <text name="lacma.ent26" data="CellPhone on=ent03 spot=3"/>
    <text name="lacma.ent27" data="Candle on=ent06 spot=3"/>
    <text name="lacma.ent28" data="TissueBox on=ent04 spot=1"/>
    <text name="lacma.ent29" data="Pillow on=ent00 spot=4"/>
    <text name="lacma.ent30" data="Candle on=ent02 spot=4"/>
    <text name="lacma.ent31" data="TissueBox on=ent04 spot=4"/>
    <text name="lacma.ent32" data="Vase on=ent06 spot=4"/>
    <text name="lacma.ent33" data="Box on=ent00 spot=2"/>
    <text name="lacma.ent34" data="KeyChain on=ent01 spot=3"/>
    <text name="lacma.ent35" data="Newspaper on=ent02 spot=3"/>
    <text name="lacma.ent36" data="Candle on=ent03 spot=4"/>
    <text name="lacma.ent37" data="Pencil on=ent03 spot=0"/>
    <text name="lacma.ent38" data="RemoteControl on=ent01 spot=4"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.5 1 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
