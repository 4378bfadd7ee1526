<mujoco model="living_room_014">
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
    <light name="sun" directional="true" pos="2.25 3.125 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.25 3.125 0" size="0 0 0.05" rgba="0.5559 0.4304 0.2768 1"/>
    <geom name="wall_s" type="box" pos="2.25 -0.05 1.3" size="2.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.8842 0.8914 0.8449 1"/>
    <geom name="wall_n" type="box" pos="2.25 6.3 1.3" size="2.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.8842 0.8914 0.8449 1"/>
    <geom name="wall_w" type="box" pos="-0.05 3.125 1.3" size="0.05 3.125 1.3" contype="0" conaffinity="1" rgba="0.8842 0.8914 0.8449 1"/>
    <geom name="wall_e" type="box" pos="4.55 3.125 1.3" size="0.05 3.125 1.3" contype="0" conaffinity="1" rgba="0.8842 0.8914 0.8449 1"/>
    <geom name="ceiling" type="box" pos="2.25 3.125 2.65" size="2.35 3.225 0.05" group="1" rgba="0.9284 0.936 0.8871 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.7 0.5055 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="1.1235 0.4055 0.225" rgba="0.354 0.4522 0.6394 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.4055 0.4" size="1.1235 0.1 0.4" rgba="0.2832 0.3618 0.5115 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="1.1235 0.5055 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="1.7 6.0065 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.757 0.2435 0.255" rgba="0.2138 0.1956 0.2583 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.757 0.2435 0.02" rgba="0.1711 0.1565 0.2066 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.757 0.2435 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.5 3.1 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.535 0.321 0.025" rgba="0.4244 0.2234 0.116 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.321 0.1926 0.2" rgba="0.3395 0.1787 0.0928 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.535 0.321 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="4.2545 4.05 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2455 0.2455 0.025" rgba="0.5558 0.527 0.294 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1473 0.1473 0.275" rgba="0.4447 0.4216 0.2352 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2455 0.2455 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.1535 2.9 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.395 0.1535 0.58" rgba="0.6524 0.5123 0.395 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.395 0.1535 0.02" rgba="0.5219 0.4099 0.316 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.395 0.1535 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="4.3025 2.75 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1975 0.1975 0.26" rgba="0.3485 0.3671 0.2731 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1778 0.1778 0.015" rgba="0.2788 0.2937 0.2185 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1975 0.1975 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.2145 4.75 0" euler="0 0 -1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.575" size="0.2145 0.2145 0.025" rgba="0.6518 0.4306 0.2277 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.275" size="0.1287 0.1287 0.275" rgba="0.5214 0.3445 0.1822 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.3" size="0.2145 0.2145 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.2705 0.45 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.2555 0.425" size="0.3245 0.015 0.425" rgba="0.5454 0.4378 0.395 1"/>
      <geom name="ent10_left" type="box" pos="-0.3095 0 0.425" size="0.015 0.2705 0.425" rgba="0.5454 0.4378 0.395 1"/>
      <geom name="ent10_right" type="box" pos="0.3095 0 0.425" size="0.015 0.2705 0.425" rgba="0.5454 0.4378 0.395 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2945 0.2405 0.015" rgba="0.5454 0.4378 0.395 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2945 0.2405 0.015" rgba="0.5454 0.4378 0.395 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.3245 0.2705 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3245 0.2705 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.72" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3245 0.015 0.425" size="0.3245 0.015 0.425" rgba="0.4636 0.3721 0.3357 1" mass="1"/>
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
    <body name="ent13" pos="2.9 6.0255 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.2095 0.35" size="0.247 0.015 0.35" rgba="0.5212 0.3552 0.2596 1"/>
      <geom name="ent13_left" type="box" pos="-0.232 0 0.35" size="0.015 0.2245 0.35" rgba="0.5212 0.3552 0.2596 1"/>
      <geom name="ent13_right" type="box" pos="0.232 0 0.35" size="0.015 0.2245 0.35" rgba="0.5212 0.3552 0.2596 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.217 0.1945 0.015" rgba="0.5212 0.3552 0.2596 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.217 0.1945 0.015" rgba="0.5212 0.3552 0.2596 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.247 0.2245 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2395 0.35" size="0.247 0.015 0.35" rgba="0.443 0.3019 0.2207 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.187 0.1945 0.015" rgba="0.3648 0.2486 0.1817 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="4.2605 0.2395 0.774" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1695 0.1695 0.774" rgba="0.8845 0.8379 0.6115 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1695 0.1695 0.774" rgba="0.8845 0.8379 0.6115 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.3395 3.1 0.5735" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.173 0.1485 0.1235" rgba="0.6981 0.5272 0.4291 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.173 0.1485 0.1235" rgba="0.6981 0.5272 0.4291 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.6605 3.1 0.4615" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.023 0.0835 0.0115" rgba="0.1981 0.1939 0.2045 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.023 0.0835 0.0115" rgba="0.1981 0.1939 0.2045 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.2303 3.1633 1.21" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.035 0.02 0.01" rgba="0.7871 0.8178 0.3024 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.035 0.02 0.01" rgba="0.7871 0.8178 0.3024 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.9935 6.0255 0.095" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0425 0.0275 0.005" rgba="0.2435 0.5084 0.834 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0425 0.0275 0.005" rgba="0.2435 0.5084 0.834 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.0767 2.9 1.327" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0635 0.0635 0.127" rgba="0.3185 0.5694 0.5822 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0635 0.0635 0.127" rgba="0.3185 0.5694 0.5822 1"/>
    </body>
    <body name="ent21" mocap="true" pos="1.0692 6.0065 0.6685" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.057 0.057 0.1185" rgba="0.7283 0.6247 0.6718 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.057 0.057 0.1185" rgba="0.7283 0.6247 0.6718 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.2145 4.8572 0.664" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.032 0.032 0.064" rgba="0.9255 0.8947 0.7471 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.032 0.032 0.064" rgba="0.9255 0.8947 0.7471 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.7 0.4028 0.4615" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.0225 0.0815 0.0115" rgba="0.136 0.0506 0.1252 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.0225 0.0815 0.0115" rgba="0.136 0.0506 0.1252 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.951 0.8082 0.4605" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.156 0.104 0.0105" rgba="0.8205 0.8056 0.7623 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.156 0.104 0.0105" rgba="0.8205 0.8056 0.7623 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.3575 4.6428 0.6485" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0965 0.058 0.0485" rgba="0.6634 0.7031 0.8574 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0965 0.058 0.0485" rgba="0.6634 0.7031 0.8574 1"/>
    </body>
    <body name="ent26" mocap="true" pos="2.0785 6.0065 0.687" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0685 0.0685 0.137" rgba="0.2266 0.5943 0.6123 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0685 0.0685 0.137" rgba="0.2266 0.5943 0.6123 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.2145 4.6428 0.605" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.0875 0.005 0.005" rgba="0.9484 0.8046 0.0792 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.0875 0.005 0.005" rgba="0.9484 0.8046 0.0792 1"/>
    </body>
    <body name="ent28" mocap="true" pos="3.449 0.4028 0.457" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.038 0.0715 0.007" rgba="0.1148 0.0888 0.084 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.038 0.0715 0.007" rgba="0.1148 0.0888 0.084 1"/>
    </body>
    <body name="ent29" mocap="true" pos="4.0908 3.9273 0.671" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.0355 0.0355 0.071" rgba="0.9314 0.9489 0.7367 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.0355 0.0355 0.071" rgba="0.9314 0.9489 0.7367 1"/>
    </body>
    <body name="ent30" mocap="true" pos="1.6605 2.7433 0.457" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0375 0.07 0.007" rgba="0.0764 0.1011 0.1467 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0375 0.07 0.007" rgba="0.0764 0.1011 0.1467 1"/>
    </body>
    <body name="ent31" mocap="true" pos="1.3395 3.4567 0.5035" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.0485 0.0485 0.0535" rgba="0.8914 0.9039 0.9077 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.0485 0.0485 0.0535" rgba="0.8914 0.9039 0.9077 1"/>
    </body>
    <body name="ent32" mocap="true" pos="1.8262 6.0065 0.5575" euler="0 0 3.1416">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.0255 0.0255 0.0075" rgba="0.7752 0.5387 0.1239 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.0255 0.0255 0.0075" rgba="0.7752 0.5387 0.1239 1"/>
    </body>
    <body name="ent33" mocap="true" pos="4.4182 4.1727 0.61" euler="0 0 1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.035 0.02 0.01" rgba="0.833 0.7751 0.3771 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.035 0.02 0.01" rgba="0.833 0.7751 0.3771 1"/>
    </body>
    <body name="ent34" mocap="true" pos="3.449 0.8082 0.586" euler="0 0 0">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.1905 0.163 0.136" rgba="0.6737 0.5638 0.4047 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.1905 0.163 0.136" rgba="0.6737 0.5638 0.4047 1"/>
    </body>
    <body name="ent35" mocap="true" pos="0.0715 4.8572 0.607" euler="0 0 -1.5708">
      <geom name="ent35_box" type="box" pos="0 0 -50" size="0.023 0.023 0.007" rgba="0.6899 0.659 0.2777 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 0" size="0.023 0.023 0.007" rgba="0.6899 0.659 0.2777 1"/>
    </body>
    <body name="ent36" mocap="true" pos="2.7 0.8082 0.514" euler="0 0 0">
      <geom name="ent36_box" type="box" pos="0 0 -50" size="0.2395 0.1865 0.064" rgba="0.9535 0.7796 0.6237 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 0" size="0.2395 0.1865 0.064" rgba="0.9535 0.7796 0.6237 1"/>
    </body>
    <body name="ent37" mocap="true" pos="1.6605 3.4567 0.488" euler="0 0 1.5708">
      <geom name="ent37_box" type="box" pos="0 0 -50" size="0.098 0.098 0.038" rgba="0.2903 0.4865 0.9294 1"/>
      <geom name="ent37_ell" type="ellipsoid" pos="0 0 0" size="0.098 0.098 0.038" rgba="0.2903 0.4865 0.9294 1"/>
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
    <text name="lacma.seed" data="14"/>
    <text name="lacma.size" data="4.5 6.25"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="SideTable"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent02 spot=0"/>
    <text name="lacma.ent17" data="RemoteControl on=ent02 spot=3"/>
    <text name="lacma.ent18" data="KeyChain on=ent04 spot=1"/>
    <text name="lacma.ent19" data="CreditCard on=ent13 spot=2"/>
    <text name="lacma.ent20" data="Vase on=ent04 spot=3"/>
    <text name="lacma.ent21" data="Statue on=ent01 spot=5"/>
    <text name="lacma.ent22" data="Candle on=ent06 spot=2"/>
    <text name="lacma.ent23" data="RemoteControl on=ent00 spot=3"/>
    <text name="lacma.ent24" data="Newspaper on=ent00 spot=1"/>
    <text name="lacma.ent25" data="TissueBox on=ent06 spot=1"/>
    <text name="lacma.ent26" data="Vase on=ent01 spot=2"/>
    <text name="lacma.ent27" data="Pencil on=ent06 spot=3"/>
    <text name="lacma.ent28" data="CellPhone on=ent00 spot=5"/>
    <text name="lacma.ent29" data="Candle on=ent03 spot=0"/>
    <text name="lacma.ent30" data="CellPhone on=ent02 spot=4"/>
    <text name="lacma.ent31" data="Mug on=ent02 spot=2"/>
    <text name="lacma.ent32" data="Watch on=ent01 spot=0"/>
    <text name="lacma.ent33" data="KeyChain on=ent03 spot=5"/>
    <text name="lacma.ent34" data="Box on=ent00 spot=2"/>
    <text name="lacma.ent35" data="Watch on=ent06 spot=4"/>
    <text name="lacma.ent36" data="Pillow on=ent00 spot=0"/>
    <text name="lacma.ent37" data="Bowl on=ent02 spot=5"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.25 5.5 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
