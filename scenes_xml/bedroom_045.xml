<mujoco model="bedroom_045">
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
    <light name="sun" directional="true" pos="2.875 1.875 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.875 1.875 0" size="0 0 0.05" rgba="0.5477 0.444 0.3838 1"/>
    <geom name="wall_s" type="box" pos="2.875 -0.05 1.3" size="2.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8044 0.8065 0.7562 1"/>
    <geom name="wall_n" type="box" pos="2.875 3.8 1.3" size="2.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8044 0.8065 0.7562 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.8044 0.8065 0.7562 1"/>
    <geom name="wall_e" type="box" pos="5.8 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.8044 0.8065 0.7562 1"/>
    <geom name="ceiling" type="box" pos="2.875 1.875 2.65" size="2.975 1.975 0.05" group="1" rgba="0.8446 0.8468 0.794 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.55 1.0895 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.8715 1.0395 0.3" rgba="0.8052 0.856 0.9403 1"/>
      <geom name="ent00_v1" type="box" pos="0 -1.0395 0.5" size="0.8715 0.05 0.5" rgba="0.6442 0.6848 0.7522 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.8715 1.0895 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.3265 2.45 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.653 0.3265 0.025" rgba="0.4771 0.3423 0.339 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.3918 0.1959 0.35" rgba="0.3817 0.2739 0.2712 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.653 0.3265 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="5.508 1.55 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.5325 0.242 0.43" rgba="0.4286 0.357 0.1346 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.5325 0.242 0.02" rgba="0.3429 0.2856 0.1076 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.5325 0.242 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="5.4 3.51 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.24 0.24 0.025" rgba="0.635 0.4943 0.2282 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.144 0.144 0.275" rgba="0.508 0.3955 0.1826 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.24 0.24 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.2 3.5815 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1685 0.1685 0.26" rgba="0.2387 0.318 0.3146 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1517 0.1517 0.015" rgba="0.191 0.2544 0.2517 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1685 0.1685 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="5.05 0.452 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 0.1 0.225" size="0.452 0.352 0.225" rgba="0.6601 0.2341 0.3799 1"/>
      <geom name="ent05_v1" type="box" pos="0 -0.352 0.4" size="0.452 0.1 0.4" rgba="0.5281 0.1873 0.3039 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.4" size="0.452 0.452 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="3.9 3.4935 0" euler="0 0 3.1416">
      <geom name="ent06_v0" type="box" pos="0 0 0.575" size="0.2565 0.2565 0.025" rgba="0.6387 0.5207 0.3221 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.275" size="0.1539 0.1539 0.275" rgba="0.511 0.4166 0.2577 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.3" size="0.2565 0.2565 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="5.4975 2.65 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.2375 0.425" size="0.303 0.015 0.425" rgba="0.5815 0.574 0.3714 1"/>
      <geom name="ent10_left" type="box" pos="-0.288 0 0.425" size="0.015 0.2525 0.425" rgba="0.5815 0.574 0.3714 1"/>
      <geom name="ent10_right" type="box" pos="0.288 0 0.425" size="0.015 0.2525 0.425" rgba="0.5815 0.574 0.3714 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.273 0.2225 0.015" rgba="0.5815 0.574 0.3714 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.273 0.2225 0.015" rgba="0.5815 0.574 0.3714 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.303 0.2525 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.303 0.2525 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.38" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.303 0.015 0.425" size="0.303 0.015 0.425" rgba="0.4943 0.4879 0.3157 1" mass="1"/>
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
    <body name="ent13" pos="4 0.224 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.209 0.35" size="0.2465 0.015 0.35" rgba="0.6255 0.3893 0.2206 1"/>
      <geom name="ent13_left" type="box" pos="-0.2315 0 0.35" size="0.015 0.224 0.35" rgba="0.6255 0.3893 0.2206 1"/>
      <geom name="ent13_right" type="box" pos="0.2315 0 0.35" size="0.015 0.224 0.35" rgba="0.6255 0.3893 0.2206 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2165 0.194 0.015" rgba="0.6255 0.3893 0.2206 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2165 0.194 0.015" rgba="0.6255 0.3893 0.2206 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2465 0.224 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.239 0.35" size="0.2465 0.015 0.35" rgba="0.5317 0.3309 0.1875 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.1865 0.194 0.015" rgba="0.4379 0.2725 0.1544 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="0.275 0.55 0" euler="0 0 -1.5708">
      <geom name="ent14_back" type="box" pos="0 -0.26 0.35" size="0.3025 0.015 0.35" rgba="0.5208 0.4104 0.2382 1"/>
      <geom name="ent14_left" type="box" pos="-0.2875 0 0.35" size="0.015 0.275 0.35" rgba="0.5208 0.4104 0.2382 1"/>
      <geom name="ent14_right" type="box" pos="0.2875 0 0.35" size="0.015 0.275 0.35" rgba="0.5208 0.4104 0.2382 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.2725 0.245 0.015" rgba="0.5208 0.4104 0.2382 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.2725 0.245 0.015" rgba="0.5208 0.4104 0.2382 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.3025 0.275 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.29 0.35" size="0.3025 0.015 0.35" rgba="0.4427 0.3488 0.2025 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.2425 0.245 0.015" rgba="0.3645 0.2873 0.1667 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="5.629 1.905 1.135" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.115 0.115 0.235" rgba="0.8838 0.8838 0.6183 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.115 0.115 0.235" rgba="0.8838 0.8838 0.6183 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.9858 0.4465 0.62" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1105 0.0805 0.02" rgba="0.5971 0.1308 0.2521 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1105 0.0805 0.02" rgba="0.5971 0.1308 0.2521 1"/>
    </body>
    <body name="ent17" mocap="true" pos="5.56 3.39 0.6075" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0405 0.076 0.0075" rgba="0.1097 0.055 0.1852 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0405 0.076 0.0075" rgba="0.1097 0.055 0.1852 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.1633 2.45 0.7995" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.045 0.045 0.0495" rgba="0.9153 0.9202 0.8026 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.045 0.045 0.0495" rgba="0.9153 0.9202 0.8026 1"/>
    </body>
    <body name="ent19" mocap="true" pos="5.387 1.195 0.947" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.056 0.0325 0.047" rgba="0.8109 0.2291 0.1573 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.056 0.0325 0.047" rgba="0.8109 0.2291 0.1573 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.1633 2.0147 0.755" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.0885 0.005 0.005" rgba="0.9054 0.7661 0.0532 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.0885 0.005 0.005" rgba="0.9054 0.7661 0.0532 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.9068 0.224 0.095" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.057 0.057 0.005" rgba="0.8763 0.7756 0.8829 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.057 0.057 0.005" rgba="0.8763 0.7756 0.8829 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.1633 2.8853 0.755" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0855 0.005 0.005" rgba="0.98 0.7315 0.0909 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0855 0.005 0.005" rgba="0.98 0.7315 0.0909 1"/>
    </body>
    <body name="ent23" mocap="true" pos="5.629 1.195 0.9505" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.101 0.0605 0.0505" rgba="0.6433 0.7985 0.8144 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.101 0.0605 0.0505" rgba="0.6433 0.7985 0.8144 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.1142 1.1395 0.6625" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.235 0.183 0.0625" rgba="0.9621 0.8582 0.6189 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.235 0.183 0.0625" rgba="0.9621 0.8582 0.6189 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.4897 2.8853 0.8045" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0495 0.0495 0.0545" rgba="0.9672 0.8294 0.8567 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0495 0.0495 0.0545" rgba="0.9672 0.8294 0.8567 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.4897 2.0147 0.8625" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.1575 0.135 0.1125" rgba="0.7518 0.5472 0.3442 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.1575 0.135 0.1125" rgba="0.7518 0.5472 0.3442 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.9858 1.8325 0.665" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.244 0.1895 0.065" rgba="0.9264 0.7705 0.5708 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.244 0.1895 0.065" rgba="0.9264 0.7705 0.5708 1"/>
    </body>
    <body name="ent28" mocap="true" pos="5.387 1.55 0.932" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0815 0.0815 0.032" rgba="0.3779 0.4371 0.9012 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0815 0.0815 0.032" rgba="0.3779 0.4371 0.9012 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2.9858 1.1395 0.6585" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.2195 0.1705 0.0585" rgba="0.8247 0.8066 0.5482 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.2195 0.1705 0.0585" rgba="0.8247 0.8066 0.5482 1"/>
    </body>
    <body name="ent30" mocap="true" pos="2.1142 1.8325 0.6145" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.1625 0.115 0.0145" rgba="0.423 0.3613 0.406 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.1625 0.115 0.0145" rgba="0.423 0.3613 0.406 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.4897 2.45 0.8655" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.1615 0.1385 0.1155" rgba="0.7327 0.6428 0.3423 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.1615 0.1385 0.1155" rgba="0.7327 0.6428 0.3423 1"/>
    </body>
    <body name="ent32" mocap="true" pos="3.729 3.6218 0.6055" euler="0 0 3.1416">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.068 0.0055 0.0055" rgba="0.1094 0.1744 0.667 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.068 0.0055 0.0055" rgba="0.1094 0.1744 0.667 1"/>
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
    <text name="lacma.seed" data="45"/>
    <text name="lacma.size" data="5.75 3.75"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="ArmChair"/>
    <text name="lacma.ent06" data="SideTable"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent02 spot=5"/>
    <text name="lacma.ent16" data="Book on=ent00 spot=5"/>
    <text name="lacma.ent17" data="CellPhone on=ent03 spot=1"/>
    <text name="lacma.ent18" data="Mug on=ent01 spot=3"/>
    <text name="lacma.ent19" data="AlarmClock on=ent02 spot=1"/>
    <text name="lacma.ent20" data="Pencil on=ent01 spot=5"/>
    <text name="lacma.ent21" data="CD on=ent13 spot=2"/>
    <text name="lacma.ent22" data="Pencil on=ent01 spot=4"/>
    <text name="lacma.ent23" data="TissueBox on=ent02 spot=4"/>
    <text name="lacma.ent24" data="Pillow on=ent00 spot=2"/>
    <text name="lacma.ent25" data="Mug on=ent01 spot=1"/>
    <text name="lacma.ent26" data="Box on=ent01 spot=2"/>
    <text name="lacma.ent27" data="Pillow on=ent00 spot=1"/>
    <text name="lacma.ent28" data="Bowl on=ent02 spot=0"/>
    <text name="lacma.ent29" data="Pillow on=ent00 spot=3"/>
    <text name="lacma.ent30" data="Laptop on=ent00 spot=0"/>
    <text name="lacma.ent31" data="Box on=ent01 spot=0"/>
    <text name="lacma.ent32" data="Pen on=ent06 spot=5"/>
  </custom>
  <keyframe>
    <key name="start" qpos="4.25 2 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
