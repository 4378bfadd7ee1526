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
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2955 0.015 0.425" size="0.2955 0.015 0.425" rgba="0.5112 0.4687 0.2882 1"/>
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
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.229 0.015 0.275" size="0.229 0.015 0.275" rgba="0.3588 0.2415 0.344 1"/>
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
    <body name="ent13" pos="0.2155 2.3 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2005 0.35" size="0.237 0.015 0.35" rgba="0.5213 0.4607 0.3095 1"/>
      <geom name="ent13_left" type="box" pos="-0.222 0 0.35" size="0.015 0.2155 0.35" rgba="0.5213 0.4607 0.3095 1"/>
      <geom name="ent13_right" type="box" pos="0.222 0 0.35" size="0.015 0.2155 0.35" rgba="0.5213 0.4607 0.3095 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.207 0.1855 0.015" rgba="0.5213 0.4607 0.3095 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.207 0.1855 0.015" rgba="0.5213 0.4607 0.3095 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.237 0.2155 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2305 0.35" size="0.237 0.015 0.35" rgba="0.4431 0.3916 0.2631 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.177 0.1855 0.015" rgba="0.3649 0.3225 0.2167 1"/>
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
    <body name="ent15" mocap="true" pos="0.229 4.521 0.728" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.159 0.159 0.728" rgba="0.9149 0.7862 0.5852 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.159 0.159 0.728" rgba="0.9149 0.7862 0.5852 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.0395 3.394 0.579" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1805 0.1545 0.129" rgba="0.7279 0.6624 0.4092 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1805 0.1545 0.129" rgba="0.7279 0.6624 0.4092 1"/>
    </body>
    <body name="ent17" mocap="true" pos="5.0815 0.22 0.463" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.026 0.094 0.013" rgba="0.0532 0.049 0.207 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.026 0.094 0.013" rgba="0.0532 0.049 0.207 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.281 2.3 0.1" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.035 0.02 0.01" rgba="0.7927 0.823 0.3173 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.035 0.02 0.01" rgba="0.7927 0.823 0.3173 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.3605 3.706 0.4555" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.045 0.029 0.0055" rgba="0.1686 0.5004 0.857 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.045 0.029 0.0055" rgba="0.1686 0.5004 0.857 1"/>
    </body>
    <body name="ent20" mocap="true" pos="5.88 2.0045 0.729" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0645 0.0645 0.129" rgba="0.2759 0.646 0.5947 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0645 0.0645 0.129" rgba="0.2759 0.646 0.5947 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.12 1.5935 0.7255" euler="0 0 -1.5708">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.06 0.06 0.1255" rgba="0.8204 0.6717 0.6358 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.06 0.06 0.1255" rgba="0.8204 0.6717 0.6358 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.0395 3.706 0.578" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.179 0.1535 0.128" rgba="0.6802 0.5501 0.4686 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.179 0.1535 0.128" rgba="0.6802 0.5501 0.4686 1"/>
    </body>
    <body name="ent23" mocap="true" pos="5.589 2.0045 0.621" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.1155 0.084 0.021" rgba="0.5609 0.1924 0.1763 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.1155 0.084 0.021" rgba="0.5609 0.1924 0.1763 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.7 3.394 0.566" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.162 0.139 0.116" rgba="0.7734 0.6414 0.3908 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.162 0.139 0.116" rgba="0.7734 0.6414 0.3908 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.333 1.7 0.676" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.038 0.038 0.076" rgba="0.98 0.9056 0.685 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.038 0.038 0.076" rgba="0.98 0.9056 0.685 1"/>
    </body>
    <body name="ent26" mocap="true" pos="5.88 2.15 0.655" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.1095 0.066 0.055" rgba="0.6211 0.7501 0.8741 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.1095 0.066 0.055" rgba="0.6211 0.7501 0.8741 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.3605 3.394 0.4655" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.1735 0.1225 0.0155" rgba="0.415 0.3036 0.3262 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.1735 0.1225 0.0155" rgba="0.415 0.3036 0.3262 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.12 1.7 0.622" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.1205 0.0875 0.022" rgba="0.5659 0.1661 0.2214 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.1205 0.0875 0.022" rgba="0.5659 0.1661 0.2214 1"/>
    </body>
    <body name="ent29" mocap="true" pos="4.15 0.22 0.516" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.247 0.1925 0.066" rgba="0.825 0.7516 0.5287 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.247 0.1925 0.066" rgba="0.825 0.7516 0.5287 1"/>
    </body>
    <body name="ent30" mocap="true" pos="1.8 0.349 0.5555" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.046 0.03 0.0055" rgba="0.1892 0.5775 0.7585 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.046 0.03 0.0055" rgba="0.1892 0.5775 0.7585 1"/>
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
    <text name="lacma.ent16" data="Box on=ent02 spot=5"/>
    <text name="lacma.ent17" data="RemoteControl on=ent00 spot=5"/>
    <text name="lacma.ent18" data="KeyChain on=ent13 spot=0"/>
    <text name="lacma.ent19" data="CreditCard on=ent02 spot=1"/>
    <text name="lacma.ent20" data="Vase on=ent03 spot=4"/>
    <text name="lacma.ent21" data="Statue on=ent05 spot=5"/>
    <text name="lacma.ent22" data="Box on=ent02 spot=2"/>
    <text name="lacma.ent23" data="Book on=ent03 spot=1"/>
    <text name="lacma.ent24" data="Box on=ent02 spot=3"/>
    <text name="lacma.ent25" data="Candle on=ent05 spot=0"/>
    <text name="lacma.ent26" data="TissueBox on=ent03 spot=3"/>
    <text name="lacma.ent27" data="Laptop on=ent02 spot=4"/>
    <text name="lacma.ent28" data="Book on=ent05 spot=3"/>
    <text name="lacma.ent29" data="Pillow on=ent00 spot=3"/>
    <text name="lacma.ent30" data="CreditCard on=ent01 spot=0"/>
  </custom>
  <keyframe>
    <key name="start" qpos="5.25 3.5 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
