<mujoco model="kitchen_009">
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
    <geom name="floor" type="plane" pos="3 2.625 0" size="0 0 0.05" rgba="0.7556 0.7267 0.6544 1"/>
    <geom name="wall_s" type="box" pos="3 -0.05 1.3" size="3.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8442 0.8316 0.7566 1"/>
    <geom name="wall_n" type="box" pos="3 5.3 1.3" size="3.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8442 0.8316 0.7566 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.625 1.3" size="0.05 2.625 1.3" contype="0" conaffinity="1" rgba="0.8442 0.8316 0.7566 1"/>
    <geom name="wall_e" type="box" pos="6.05 2.625 1.3" size="0.05 2.625 1.3" contype="0" conaffinity="1" rgba="0.8442 0.8316 0.7566 1"/>
    <geom name="ceiling" type="box" pos="3 2.625 2.65" size="3.1 2.725 0.05" group="1" rgba="0.8864 0.8731 0.7944 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.9 4.959 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="0.619 0.291 0.44" rgba="0.7758 0.8125 0.7852 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="0.619 0.291 0.02" rgba="0.6206 0.65 0.6281 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="0.619 0.291 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="1.1 0.309 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.449 0.309 0.4" rgba="0.8045 0.889 0.8607 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.249 0.46" size="0.449 0.06 0.46" rgba="0.6436 0.7112 0.6886 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.449 0.309 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="5.6645 2.35 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.433 0.3355 0.45" rgba="0.138 0.2384 0.2103 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.403 0.3055 0.01" rgba="0.1104 0.1907 0.1682 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.433 0.3355 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="4.25 0.2875 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.935 0.2875 0.44" rgba="0.7169 0.76 0.6926 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.935 0.2875 0.02" rgba="0.5735 0.608 0.5541 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.935 0.2875 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.3 2.9 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.615 0.3955 0.025" rgba="0.6269 0.3132 0.2033 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.369 0.2373 0.355" rgba="0.5015 0.2506 0.1626 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.615 0.3955 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="5.829 0.5 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.171 0.171 0.26" rgba="0.248 0.2707 0.3397 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1539 0.1539 0.015" rgba="0.1984 0.2166 0.2718 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.171 0.171 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.1765 1.5 0" euler="0 0 -1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.454 0.1765 0.58" rgba="0.5957 0.5416 0.3868 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.454 0.1765 0.02" rgba="0.4766 0.4333 0.3095 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.454 0.1765 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="2.4 0.407 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.392 0.9" size="0.452 0.015 0.9" rgba="0.938 0.9515 0.8671 1"/>
      <geom name="ent10_left" type="box" pos="-0.437 0 0.9" size="0.015 0.407 0.9" rgba="0.938 0.9515 0.8671 1"/>
      <geom name="ent10_right" type="box" pos="0.437 0 0.9" size="0.015 0.407 0.9" rgba="0.938 0.9515 0.8671 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.422 0.377 0.015" rgba="0.938 0.9515 0.8671 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.422 0.377 0.015" rgba="0.938 0.9515 0.8671 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.452 0.407 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.452 0.407 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="45.12" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.452 0.015 0.9" size="0.452 0.015 0.9" rgba="0.7973 0.8087 0.737 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="3.613 5.023 0.92" euler="0 0 3.1416">
      <geom name="ent11_back" type="box" pos="0 -0.212 0.16" size="0.312 0.015 0.16" rgba="0.2025 0.1427 0.1023 1"/>
      <geom name="ent11_left" type="box" pos="-0.297 0 0.16" size="0.015 0.227 0.16" rgba="0.2025 0.1427 0.1023 1"/>
      <geom name="ent11_right" type="box" pos="0.297 0 0.16" size="0.015 0.227 0.16" rgba="0.2025 0.1427 0.1023 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.282 0.197 0.015" rgba="0.2025 0.1427 0.1023 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.282 0.197 0.015" rgba="0.2025 0.1427 0.1023 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.312 0.227 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.312 0.227 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="42.52" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.312 0.015 0.16" size="0.312 0.015 0.16" rgba="0.1721 0.1213 0.0869 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="5.7735 1.15 0" euler="0 0 1.5708">
      <geom name="ent12_back" type="box" pos="0 -0.2115 0.425" size="0.2715 0.015 0.425" rgba="0.5472 0.4304 0.3076 1"/>
      <geom name="ent12_left" type="box" pos="-0.2565 0 0.425" size="0.015 0.2265 0.425" rgba="0.5472 0.4304 0.3076 1"/>
      <geom name="ent12_right" type="box" pos="0.2565 0 0.425" size="0.015 0.2265 0.425" rgba="0.5472 0.4304 0.3076 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.2415 0.1965 0.015" rgba="0.5472 0.4304 0.3076 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.2415 0.1965 0.015" rgba="0.5472 0.4304 0.3076 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.2715 0.2265 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.2715 0.2265 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="41.92" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.2715 0.015 0.425" size="0.2715 0.015 0.425" rgba="0.4651 0.3658 0.2614 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="0.2365 3.1 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2215 0.35" size="0.26 0.015 0.35" rgba="0.5113 0.4743 0.2373 1"/>
      <geom name="ent13_left" type="box" pos="-0.245 0 0.35" size="0.015 0.2365 0.35" rgba="0.5113 0.4743 0.2373 1"/>
      <geom name="ent13_right" type="box" pos="0.245 0 0.35" size="0.015 0.2365 0.35" rgba="0.5113 0.4743 0.2373 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.23 0.2065 0.015" rgba="0.5113 0.4743 0.2373 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.23 0.2065 0.015" rgba="0.5113 0.4743 0.2373 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.26 0.2365 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2515 0.35" size="0.26 0.015 0.35" rgba="0.4346 0.4031 0.2017 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2 0.2065 0.015" rgba="0.3579 0.332 0.1661 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="1.95 5.0295 0" euler="0 0 3.1416">
      <geom name="ent14_back" type="box" pos="0 -0.2055 0.35" size="0.2425 0.015 0.35" rgba="0.481 0.4183 0.3603 1"/>
      <geom name="ent14_left" type="box" pos="-0.2275 0 0.35" size="0.015 0.2205 0.35" rgba="0.481 0.4183 0.3603 1"/>
      <geom name="ent14_right" type="box" pos="0.2275 0 0.35" size="0.015 0.2205 0.35" rgba="0.481 0.4183 0.3603 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.2125 0.1905 0.015" rgba="0.481 0.4183 0.3603 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.2125 0.1905 0.015" rgba="0.481 0.4183 0.3603 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.2425 0.2205 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.2355 0.35" size="0.2425 0.015 0.35" rgba="0.4089 0.3556 0.3062 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.1825 0.1905 0.015" rgba="0.3367 0.2928 0.2522 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="1.1 0.4935 0.95" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.04 0.1 0.15" rgba="0.7739 0.7711 0.8567 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.04 0.1 0.15" rgba="0.7739 0.7711 0.8567 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.4 0.5955 0.894" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.044 0.044 0.044" rgba="0.7741 0.0822 0.1744 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.044 0.044 0.044" rgba="0.7741 0.0822 0.1744 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.71 3.0978 0.794" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.0875 0.0875 0.034" rgba="0.2962 0.4934 0.7755 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.0875 0.0875 0.034" rgba="0.2962 0.4934 0.7755 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.3 3.0978 0.8175" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.052 0.052 0.0575" rgba="0.957 0.8236 0.88 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.052 0.052 0.0575" rgba="0.957 0.8236 0.88 1"/>
    </body>
    <body name="ent19" mocap="true" pos="4.3127 4.8135 0.93" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.153 0.0205 0.01" rgba="0.7729 0.6648 0.6933 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.153 0.0205 0.01" rgba="0.7729 0.6648 0.6933 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.7825 0.2875 0.954" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.049 0.034 0.034" rgba="0.6349 0.5215 0.173 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.049 0.034 0.034" rgba="0.6349 0.5215 0.173 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.3 2.7022 0.7745" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.123 0.123 0.0145" rgba="0.8739 0.98 0.906 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.123 0.123 0.0145" rgba="0.8739 0.98 0.906 1"/>
    </body>
    <body name="ent22" mocap="true" pos="4.0942 0.2875 0.949" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0245 0.0245 0.029" rgba="0.9681 0.98 0.7899 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0245 0.0245 0.029" rgba="0.9681 0.98 0.7899 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.0883 1.1973 1.2495" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.045 0.045 0.0495" rgba="0.9306 0.9366 0.8936 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.045 0.045 0.0495" rgba="0.9306 0.9366 0.8936 1"/>
    </body>
    <body name="ent24" mocap="true" pos="3.4708 0.2875 1.015" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.137 0.137 0.095" rgba="0.5401 0.4896 0.486 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.137 0.137 0.095" rgba="0.5401 0.4896 0.486 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.0883 1.5 1.252" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.026 0.026 0.052" rgba="0.9099 0.9221 0.875 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.026 0.026 0.052" rgba="0.9099 0.9221 0.875 1"/>
    </body>
    <body name="ent26" mocap="true" pos="4.7175 0.2875 0.9855" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.044 0.044 0.0655" rgba="0.7517 0.7742 0.8944 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.044 0.044 0.0655" rgba="0.7517 0.7742 0.8944 1"/>
    </body>
    <body name="ent27" mocap="true" pos="1.3993 0.4935 0.8195" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.048 0.0335 0.0195" rgba="0.9492 0.8215 0.2252 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.048 0.0335 0.0195" rgba="0.9492 0.8215 0.2252 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.0883 1.8027 1.208" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.104 0.0155 0.008" rgba="0.7889 0.7486 0.7666 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.104 0.0155 0.008" rgba="0.7889 0.7486 0.7666 1"/>
    </body>
    <body name="ent29" mocap="true" pos="5.0292 0.2875 0.9565" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.0415 0.0415 0.0365" rgba="0.9347 0.1519 0.0573 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.0415 0.0415 0.0365" rgba="0.9347 0.1519 0.0573 1"/>
    </body>
    <body name="ent30" mocap="true" pos="1.89 2.7022 0.7745" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.1195 0.1195 0.0145" rgba="0.9192 0.98 0.9068 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.1195 0.1195 0.0145" rgba="0.9192 0.98 0.9068 1"/>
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
    <text name="lacma.room_type" data="kitchen"/>
    <text name="lacma.seed" data="9"/>
    <text name="lacma.size" data="6 5.25"/>
    <text name="lacma.ent00" data="CounterTop"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="StoveBurner"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="DiningTable"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="Shelf"/>
    <text name="lacma.ent10" data="Fridge"/>
    <text name="lacma.ent11" data="Microwave"/>
    <text name="lacma.ent12" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=0"/>
    <text name="lacma.ent16" data="Apple on=ent10 spot=0"/>
    <text name="lacma.ent17" data="Bowl on=ent04 spot=2"/>
    <text name="lacma.ent18" data="Mug on=ent04 spot=0"/>
    <text name="lacma.ent19" data="Knife on=ent00 spot=1"/>
    <text name="lacma.ent20" data="Potato on=ent03 spot=2"/>
    <text name="lacma.ent21" data="Plate on=ent04 spot=3"/>
    <text name="lacma.ent22" data="Egg on=ent03 spot=0"/>
    <text name="lacma.ent23" data="Mug on=ent06 spot=5"/>
    <text name="lacma.ent24" data="Pot on=ent03 spot=4"/>
    <text name="lacma.ent25" data="SaltShaker on=ent06 spot=3"/>
    <text name="lacma.ent26" data="Cup on=ent03 spot=3"/>
    <text name="lacma.ent27" data="DishSponge on=ent01 spot=2"/>
    <text name="lacma.ent28" data="ButterKnife on=ent06 spot=4"/>
    <text name="lacma.ent29" data="Tomato on=ent03 spot=5"/>
    <text name="lacma.ent30" data="Plate on=ent04 spot=4"/>
  </custom>
  <keyframe>
    <key name="start" qpos="5.25 5 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
