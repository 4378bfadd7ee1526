<mujoco model="living_room_049">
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
    <light name="sun" directional="true" pos="3 2.375 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3 2.375 0" size="0 0 0.05" rgba="0.5861 0.367 0.2775 1"/>
    <geom name="wall_s" type="box" pos="3 -0.05 1.3" size="3.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8222 0.8098 0.7403 1"/>
    <geom name="wall_n" type="box" pos="3 4.8 1.3" size="3.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8222 0.8098 0.7403 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.375 1.3" size="0.05 2.375 1.3" contype="0" conaffinity="1" rgba="0.8222 0.8098 0.7403 1"/>
    <geom name="wall_e" type="box" pos="6.05 2.375 1.3" size="0.05 2.375 1.3" contype="0" conaffinity="1" rgba="0.8222 0.8098 0.7403 1"/>
    <geom name="ceiling" type="box" pos="3 2.375 2.65" size="3.1 2.475 0.05" group="1" rgba="0.8633 0.8502 0.7774 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="4.15 0.473 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="1.0515 0.373 0.225" rgba="0.3444 0.388 0.5772 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.373 0.4" size="1.0515 0.1 0.4" rgba="0.2755 0.3104 0.4618 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="1.0515 0.473 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="1.8 0.2345 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.73 0.2345 0.255" rgba="0.2694 0.2484 0.2873 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.73 0.2345 0.02" rgba="0.2155 0.1987 0.2299 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.73 0.2345 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.7 3.55 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.4595 0.276 0.025" rgba="0.4879 0.3617 0.1234 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.2757 0.1656 0.2" rgba="0.3903 0.2894 0.0987 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.4595 0.276 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="5.7345 2.15 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2655 0.2655 0.025" rgba="0.5218 0.3705 0.2926 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1593 0.1593 0.275" rgba="0.4174 0.2964 0.234 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2655 0.2655 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="5.829 2.9 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.171 0.171 0.26" rgba="0.2797 0.3547 0.2992 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1539 0.1539 0.015" rgba="0.2238 0.2837 0.2394 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.171 0.171 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.2265 1.7 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.575" size="0.2265 0.2265 0.025" rgba="0.6497 0.4312 0.2727 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.275" size="0.1359 0.1359 0.275" rgba="0.5198 0.345 0.2181 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.3" size="0.2265 0.2265 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="2.65 2.15 0" euler="0 0 1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.19" size="0.318 0.318 0.19" rgba="0.4998 0.321 0.6103 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.4" size="0.318 0.318 0.02" rgba="0.3998 0.2568 0.4883 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.21" size="0.318 0.318 0.21" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="5.1 4.5035 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.2315 0.425" size="0.2955 0.015 0.425" rgba="0.6015 0.5514 0.3391 1"/>
      <geom name="ent10_left" type="box" pos="-0.2805 0 0.425" size="0.015 0.2465 0.425" rgba="0.6015 0.5514 0.3391 1"/>
      <geom name="ent10_right" type="box" pos="0.2805 0 0.425" size="0.015 0.2465 0.425" rgba="0.6015 0.5514 0.3391 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2655 0.2165 0.015" rgba="0.6015 0.5514 0.3391 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2655 0.2165 0.015" rgba="0.6015 0.5514 0.3391 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.2955 0.2465 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2955 0.2465 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.26" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2955 0.015 0.425" size="0.2955 0.015 0.425" rgba="0.5112 0.4687 0.2882 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="4.3 4.521 0" euler="0 0 3.1416">
      <geom name="ent11_back" type="box" pos="0 -0.214 0.275" size="0.229 0.015 0.275" rgba="0.4221 0.2842 0.4047 1"/>
      <geom name="ent11_left" type="box" pos="-0.214 0 0.275" size="0.015 0.229 0.275" rgba="0.4221 0.2842 0.4047 1"/>
      <geom name="ent11_right" type="box" pos="0.214 0 0.275" size="0.015 0.229 0.275" rgba="0.4221 0.2842 0.4047 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.535" size="0.199 0.199 0.015" rgba="0.4221 0.2842 0.4047 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.199 0.199 0.015" rgba="0.4221 0.2842 0.4047 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.275" size="0.229 0.229 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.229 0.229 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.37" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.229 0.015 0.275" size="0.229 0.015 0.275" rgba="0.3588 0.2415 0.344 1" mass="1"/>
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
    <body name="ent13" pos="0.2155 2.3 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2005 0.35" size="0.237 0.015 0.35" rgba="0.5213 0.4607 0.3095 1"/>
      <geom name="ent13_left" type="box" pos="-0.222 0 0.35" size="0.015 0.2155 0.35" rgba="0.5213 0.4607 0.3095 1"/>
      <geom name="ent13_right" type="box" pos="0.222 0 0.35" size="0.015 0.2155 0.35" rgba="0.5213 0.4607 0.3095 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.207 0.1855 0.015" rgba="0.5213 0.4607 0.3095 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.207 0.1855 0.015" rgba="0.5213 0.4607 0.3095 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.237 0.2155 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2305 0.35" size="0.237 0.015 0.35" rgba="0.4431 0.3916 0.2631 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.177 0.1855 0.015" rgba="0.3649 0.3225 0.2167 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="5.771 4.521 0.728" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.159 0.159 0.728" rgba="0.7852 0.8252 0.6022 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.159 0.159 0.728" rgba="0.7852 0.8252 0.6022 1"/>
    </body>
    <body name="ent16" mocap="true" pos="4.851 0.3865 0.5715" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.17 0.146 0.1215" rgba="0.7592 0.636 0.3332 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.17 0.146 0.1215" rgba="0.7592 0.636 0.3332 1"/>
    </body>
    <body name="ent17" mocap="true" pos="5.8673 2.327 0.6115" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.023 0.082 0.0115" rgba="0.187 0.1174 0.1298 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.023 0.082 0.0115" rgba="0.187 0.1174 0.1298 1"/>
    </body>
    <body name="ent18" mocap="true" pos="5.8673 1.973 0.6095" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0325 0.0185 0.0095" rgba="0.8673 0.7959 0.2686 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0325 0.0185 0.0095" rgba="0.8673 0.7959 0.2686 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.0755 1.8133 0.605" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0425 0.0275 0.005" rgba="0.257 0.4378 0.8786 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0425 0.0275 0.005" rgba="0.257 0.4378 0.8786 1"/>
    </body>
    <body name="ent20" mocap="true" pos="2.4083 0.2345 0.686" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.068 0.068 0.136" rgba="0.2947 0.6023 0.6704 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.068 0.068 0.136" rgba="0.2947 0.6023 0.6704 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.3775 1.8133 0.7205" euler="0 0 -1.5708">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.058 0.058 0.1205" rgba="0.7858 0.7187 0.6048 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.058 0.058 0.1205" rgba="0.7858 0.7187 0.6048 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.7 3.688 0.564" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.1595 0.137 0.114" rgba="0.8186 0.6394 0.3609 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.1595 0.137 0.114" rgba="0.8186 0.6394 0.3609 1"/>
    </body>
    <body name="ent23" mocap="true" pos="1.435 0.2345 0.57" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.109 0.079 0.02" rgba="0.5263 0.1416 0.2672 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.109 0.079 0.02" rgba="0.5263 0.1416 0.2672 1"/>
    </body>
    <body name="ent24" mocap="true" pos="4.15 0.7595 0.5785" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.18 0.1545 0.1285" rgba="0.7408 0.6681 0.476 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.18 0.1545 0.1285" rgba="0.7408 0.6681 0.476 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.3775 1.5867 0.6705" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.035 0.035 0.0705" rgba="0.885 0.9778 0.7905 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.035 0.035 0.0705" rgba="0.885 0.9778 0.7905 1"/>
    </body>
    <body name="ent26" mocap="true" pos="5.8673 2.15 0.6515" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.1025 0.0615 0.0515" rgba="0.6241 0.7663 0.915 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.1025 0.0615 0.0515" rgba="0.6241 0.7663 0.915 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.7 3.412 0.464" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.16 0.113 0.014" rgba="0.2962 0.4247 0.4195 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.16 0.113 0.014" rgba="0.2962 0.4247 0.4195 1"/>
    </body>
    <body name="ent28" mocap="true" pos="3.0063 3.688 0.469" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.1055 0.0765 0.019" rgba="0.5661 0.1714 0.3289 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.1055 0.0765 0.019" rgba="0.5661 0.1714 0.3289 1"/>
    </body>
    <body name="ent29" mocap="true" pos="3.449 0.3865 0.5045" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.204 0.1585 0.0545" rgba="0.8287 0.8685 0.6668 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.204 0.1585 0.0545" rgba="0.8287 0.8685 0.6668 1"/>
    </body>
    <body name="ent30" mocap="true" pos="1.6783 0.2345 0.555" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.042 0.027 0.005" rgba="0.2775 0.4585 0.7688 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.042 0.027 0.005" rgba="0.2775 0.4585 0.7688 1"/>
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
    <text name="lacma.seed" data="49"/>
    <text name="lacma.size" data="6 4.75"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="SideTable"/>
    <text name="lacma.ent06" data="Ottoman"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent11" data="Safe"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent00 spot=5"/>
    <text name="lacma.ent17" data="RemoteControl on=ent03 spot=5"/>
    <text name="lacma.ent18" data="KeyChain on=ent03 spot=4"/>
    <text name="lacma.ent19" data="CreditCard on=ent05 spot=4"/>
    <text name="lacma.ent20" data="Vase on=ent01 spot=5"/>
    <text name="lacma.ent21" data="Statue on=ent05 spot=0"/>
    <text name="lacma.ent22" data="Box on=ent02 spot=0"/>
    <text name="lacma.ent23" data="Book on=ent01 spot=2"/>
    <text name="lacma.ent24" data="Box on=ent00 spot=0"/>
    <text name="lacma.ent25" data="Candle on=ent05 spot=1"/>
    <text name="lacma.ent26" data="TissueBox on=ent03 spot=3"/>
    <text name="lacma.ent27" data="Laptop on=ent02 spot=3"/>
    <text name="lacma.ent28" data="Book on=ent02 spot=2"/>
    <text name="lacma.ent29" data="Pillow on=ent00 spot=4"/>
    <text name="lacma.ent30" data="CreditCard on=ent01 spot=0"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1 1 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
