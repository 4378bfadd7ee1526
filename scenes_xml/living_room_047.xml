<mujoco model="living_room_047">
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
    <light name="sun" directional="true" pos="3.375 3.25 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.375 3.25 0" size="0 0 0.05" rgba="0.5551 0.4116 0.3511 1"/>
    <geom name="wall_s" type="box" pos="3.375 -0.05 1.3" size="3.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.834 0.8703 0.7844 1"/>
    <geom name="wall_n" type="box" pos="3.375 6.55 1.3" size="3.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.834 0.8703 0.7844 1"/>
    <geom name="wall_w" type="box" pos="-0.05 3.25 1.3" size="0.05 3.25 1.3" contype="0" conaffinity="1" rgba="0.834 0.8703 0.7844 1"/>
    <geom name="wall_e" type="box" pos="6.8 3.25 1.3" size="0.05 3.25 1.3" contype="0" conaffinity="1" rgba="0.834 0.8703 0.7844 1"/>
    <geom name="ceiling" type="box" pos="3.375 3.25 2.65" size="3.475 3.35 0.05" group="1" rgba="0.8757 0.9138 0.8236 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="1.7 6.0865 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="0.919 0.3135 0.225" rgba="0.238 0.4725 0.5528 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.3135 0.4" size="0.919 0.1 0.4" rgba="0.1904 0.378 0.4422 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="0.919 0.4135 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="4.75 0.2155 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.67 0.2155 0.255" rgba="0.2152 0.2753 0.34 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.67 0.2155 0.02" rgba="0.1721 0.2202 0.272 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.67 0.2155 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.4 2.65 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.5265 0.316 0.025" rgba="0.4805 0.2596 0.1829 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.3159 0.1896 0.2" rgba="0.3844 0.2077 0.1463 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.5265 0.316 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="6.488 5.35 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.262 0.262 0.025" rgba="0.5977 0.5192 0.2299 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1572 0.1572 0.275" rgba="0.4782 0.4153 0.1839 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.262 0.262 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="6.559 0.9 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.4905 0.191 0.58" rgba="0.6048 0.4778 0.3634 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.4905 0.191 0.02" rgba="0.4838 0.3822 0.2907 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.4905 0.191 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.2705 2.55 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.43" size="0.5945 0.2705 0.43" rgba="0.4425 0.3446 0.2088 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.88" size="0.5945 0.2705 0.02" rgba="0.354 0.2756 0.1671 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.45" size="0.5945 0.2705 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="2.9 0.1825 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.26" size="0.1825 0.1825 0.26" rgba="0.2594 0.2939 0.2275 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.535" size="0.1643 0.1643 0.015" rgba="0.2075 0.2351 0.182 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.275" size="0.1825 0.1825 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="5.3 6.2675 0" euler="0 0 3.1416">
      <geom name="ent07_v0" type="box" pos="0 0 0.575" size="0.2325 0.2325 0.025" rgba="0.5836 0.4909 0.2591 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.275" size="0.1395 0.1395 0.275" rgba="0.4669 0.3927 0.2073 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.3" size="0.2325 0.2325 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.8 0.2425 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.2275 0.425" size="0.291 0.015 0.425" rgba="0.5575 0.5364 0.3327 1"/>
      <geom name="ent10_left" type="box" pos="-0.276 0 0.425" size="0.015 0.2425 0.425" rgba="0.5575 0.5364 0.3327 1"/>
      <geom name="ent10_right" type="box" pos="0.276 0 0.425" size="0.015 0.2425 0.425" rgba="0.5575 0.5364 0.3327 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.261 0.2125 0.015" rgba="0.5575 0.5364 0.3327 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.261 0.2125 0.015" rgba="0.5575 0.5364 0.3327 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.291 0.2425 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.291 0.2425 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.2" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.291 0.015 0.425" size="0.291 0.015 0.425" rgba="0.4739 0.456 0.2828 1" mass="1"/>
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
    <body name="ent13" pos="6.52 4.35 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.215 0.35" size="0.253 0.015 0.35" rgba="0.5598 0.3916 0.2929 1"/>
      <geom name="ent13_left" type="box" pos="-0.238 0 0.35" size="0.015 0.23 0.35" rgba="0.5598 0.3916 0.2929 1"/>
      <geom name="ent13_right" type="box" pos="0.238 0 0.35" size="0.015 0.23 0.35" rgba="0.5598 0.3916 0.2929 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.223 0.2 0.015" rgba="0.5598 0.3916 0.2929 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.223 0.2 0.015" rgba="0.5598 0.3916 0.2929 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.253 0.23 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.245 0.35" size="0.253 0.015 0.35" rgba="0.4758 0.3328 0.249 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.193 0.2 0.015" rgba="0.3919 0.2741 0.2051 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.2325 0.2325 0.7425" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1625 0.1625 0.7425" rgba="0.8004 0.8662 0.6405 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1625 0.1625 0.7425" rgba="0.8004 0.8662 0.6405 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.242 3.001 0.5685" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.166 0.1425 0.1185" rgba="0.6908 0.6588 0.4398 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.166 0.1425 0.1185" rgba="0.6908 0.6588 0.4398 1"/>
    </body>
    <body name="ent17" mocap="true" pos="6.488 5.481 0.6115" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.023 0.082 0.0115" rgba="0.0759 0.057 0.173 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.023 0.082 0.0115" rgba="0.0759 0.057 0.173 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.558 2.299 0.4605" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.037 0.021 0.0105" rgba="0.9184 0.8025 0.3253 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.037 0.021 0.0105" rgba="0.9184 0.8025 0.3253 1"/>
    </body>
    <body name="ent19" mocap="true" pos="5.085 0.2155 0.5555" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0445 0.029 0.0055" rgba="0.2604 0.5237 0.7255 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0445 0.029 0.0055" rgba="0.2604 0.5237 0.7255 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.1352 2.1537 1.0375" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0685 0.0685 0.1375" rgba="0.2519 0.5616 0.6482 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0685 0.0685 0.1375" rgba="0.2519 0.5616 0.6482 1"/>
    </body>
    <body name="ent21" mocap="true" pos="5.1837 6.1125 0.6575" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.0525 0.0525 0.0575" rgba="0.8408 0.8995 0.7957 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.0525 0.0525 0.0575" rgba="0.8408 0.8995 0.7957 1"/>
    </body>
    <body name="ent22" mocap="true" pos="5.4163 6.4225 0.73" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0625 0.0625 0.13" rgba="0.7805 0.621 0.613 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0625 0.0625 0.13" rgba="0.7805 0.621 0.613 1"/>
    </body>
    <body name="ent23" mocap="true" pos="1.558 3.001 0.465" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.1675 0.1185 0.015" rgba="0.3933 0.3746 0.4429 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.1675 0.1185 0.015" rgba="0.3933 0.3746 0.4429 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.242 2.65 0.5255" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0375 0.0375 0.0755" rgba="0.98 0.8804 0.6915 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0375 0.0375 0.0755" rgba="0.98 0.8804 0.6915 1"/>
    </body>
    <body name="ent25" mocap="true" pos="6.4635 0.573 1.2365" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.094 0.094 0.0365" rgba="0.3208 0.468 0.9258 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.094 0.094 0.0365" rgba="0.3208 0.468 0.9258 1"/>
    </body>
    <body name="ent26" mocap="true" pos="6.488 5.219 0.6185" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.1005 0.073 0.0185" rgba="0.6077 0.2388 0.2804 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.1005 0.073 0.0185" rgba="0.6077 0.2388 0.2804 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.1352 2.9463 0.9345" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0885 0.0885 0.0345" rgba="0.2209 0.4863 0.8084 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0885 0.0885 0.0345" rgba="0.2209 0.4863 0.8084 1"/>
    </body>
    <body name="ent28" mocap="true" pos="4.8617 0.2155 0.562" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0235 0.0845 0.012" rgba="0.0687 0.0844 0.1351 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0235 0.0845 0.012" rgba="0.0687 0.0844 0.1351 1"/>
    </body>
    <body name="ent29" mocap="true" pos="6.4635 0.9 1.2075" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.039 0.073 0.0075" rgba="0.1111 0.0232 0.1234 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.039 0.073 0.0075" rgba="0.1111 0.0232 0.1234 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0 0 -50" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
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
    <text name="lacma.seed" data="47"/>
    <text name="lacma.size" data="6.75 6.5"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="Dresser"/>
    <text name="lacma.ent06" data="GarbageCan"/>
    <text name="lacma.ent07" data="SideTable"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent02 spot=2"/>
    <text name="lacma.ent17" data="RemoteControl on=ent03 spot=3"/>
    <text name="lacma.ent18" data="KeyChain on=ent02 spot=4"/>
    <text name="lacma.ent19" data="CreditCard on=ent01 spot=3"/>
    <text name="lacma.ent20" data="Vase on=ent05 spot=5"/>
    <text name="lacma.ent21" data="Mug on=ent07 spot=1"/>
    <text name="lacma.ent22" data="Statue on=ent07 spot=4"/>
    <text name="lacma.ent23" data="Laptop on=ent02 spot=5"/>
    <text name="lacma.ent24" data="Candle on=ent02 spot=0"/>
    <text name="lacma.ent25" data="Bowl on=ent04 spot=1"/>
    <text name="lacma.ent26" data="Book on=ent03 spot=2"/>
    <text name="lacma.ent27" data="Bowl on=ent05 spot=4"/>
    <text name="lacma.ent28" data="RemoteControl on=ent01 spot=1"/>
    <text name="lacma.ent29" data="CellPhone on=ent04 spot=0"/>
  </custom>
  <keyframe>
    <key name="start" qpos="5.75 5 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
