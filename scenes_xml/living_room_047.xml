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
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.291 0.015 0.425" size="0.291 0.015 0.425" rgba="0.4739 0.456 0.2828 1"/>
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
    <body name="ent13" pos="6.52 4.35 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.215 0.35" size="0.253 0.015 0.35" rgba="0.5598 0.3916 0.2929 1"/>
      <geom name="ent13_left" type="box" pos="-0.238 0 0.35" size="0.015 0.23 0.35" rgba="0.5598 0.3916 0.2929 1"/>
      <geom name="ent13_right" type="box" pos="0.238 0 0.35" size="0.015 0.23 0.35" rgba="0.5598 0.3916 0.2929 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.223 0.2 0.015" rgba="0.5598 0.3916 0.2929 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.223 0.2 0.015" rgba="0.5598 0.3916 0.2929 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.253 0.23 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.245 0.35" size="0.253 0.015 0.35" rgba="0.4758 0.3328 0.249 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.193 0.2 0.015" rgba="0.3919 0.2741 0.2051 1"/>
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
    <body name="ent15" mocap="true" pos="0.2325 0.2325 0.7425" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1625 0.1625 0.7425" rgba="0.9162 0.7905 0.6099 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1625 0.1625 0.7425" rgba="0.9162 0.7905 0.6099 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.7 6.28 0.583" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.186 0.1595 0.133" rgba="0.8088 0.6398 0.3288 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.186 0.1595 0.133" rgba="0.8088 0.6398 0.3288 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.499 6.28 0.462" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0235 0.085 0.012" rgba="0.057 0.153 0.19 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0235 0.085 0.012" rgba="0.057 0.153 0.19 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.204 3.0565 0.4595" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.033 0.019 0.0095" rgba="0.9025 0.7753 0.3405 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.033 0.019 0.0095" rgba="0.9025 0.7753 0.3405 1"/>
    </body>
    <body name="ent19" mocap="true" pos="5.3 6.38 0.6055" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0455 0.0295 0.0055" rgba="0.2237 0.4255 0.7845 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0455 0.0295 0.0055" rgba="0.2237 0.4255 0.7845 1"/>
    </body>
    <body name="ent20" mocap="true" pos="5.3 0.311 0.6995" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0745 0.0745 0.1495" rgba="0.2616 0.6482 0.6389 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0745 0.0745 0.1495" rgba="0.2616 0.6482 0.6389 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.941 0.15 0.081" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.0465 0.0465 0.051" rgba="0.8995 0.8457 0.8824 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.0465 0.0465 0.051" rgba="0.8995 0.8457 0.8824 1"/>
    </body>
    <body name="ent22" mocap="true" pos="6.346 5.35 0.7345" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0645 0.0645 0.1345" rgba="0.671 0.713 0.5893 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0645 0.0645 0.1345" rgba="0.671 0.713 0.5893 1"/>
    </body>
    <body name="ent23" mocap="true" pos="1.596 2.2435 0.466" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.179 0.1265 0.016" rgba="0.3746 0.4129 0.4414 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.179 0.1265 0.016" rgba="0.3746 0.4129 0.4414 1"/>
    </body>
    <body name="ent24" mocap="true" pos="6.488 0.9 1.2675" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.034 0.034 0.0675" rgba="0.9304 0.8415 0.7842 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.034 0.034 0.0675" rgba="0.9304 0.8415 0.7842 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.12 2.0755 0.936" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0925 0.0925 0.036" rgba="0.268 0.5758 0.7803 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0925 0.0925 0.036" rgba="0.268 0.5758 0.7803 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.421 2.55 0.922" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.1205 0.0875 0.022" rgba="0.6388 0.2304 0.2373 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.1205 0.0875 0.022" rgba="0.6388 0.2304 0.2373 1"/>
    </body>
    <body name="ent27" mocap="true" pos="6.488 0.5295 1.2315" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.081 0.081 0.0315" rgba="0.2863 0.4584 0.8025 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.081 0.081 0.0315" rgba="0.2863 0.4584 0.8025 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.901 6.28 0.4625" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0255 0.091 0.0125" rgba="0.0844 0.1151 0.1177 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0255 0.091 0.0125" rgba="0.0844 0.1151 0.1177 1"/>
    </body>
    <body name="ent29" mocap="true" pos="4.75 0.12 0.5575" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0405 0.076 0.0075" rgba="0.0232 0.1034 0.1367 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0405 0.076 0.0075" rgba="0.0232 0.1034 0.1367 1"/>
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
    <text name="lacma.ent16" data="Box on=ent00 spot=3"/>
    <text name="lacma.ent17" data="RemoteControl on=ent00 spot=4"/>
    <text name="lacma.ent18" data="KeyChain on=ent02 spot=2"/>
    <text name="lacma.ent19" data="CreditCard on=ent07 spot=3"/>
    <text name="lacma.ent20" data="Vase on=ent01 spot=2"/>
    <text name="lacma.ent21" data="Mug on=ent10 spot=5"/>
    <text name="lacma.ent22" data="Statue on=ent03 spot=0"/>
    <text name="lacma.ent23" data="Laptop on=ent02 spot=4"/>
    <text name="lacma.ent24" data="Candle on=ent04 spot=0"/>
    <text name="lacma.ent25" data="Bowl on=ent05 spot=5"/>
    <text name="lacma.ent26" data="Book on=ent05 spot=0"/>
    <text name="lacma.ent27" data="Bowl on=ent04 spot=1"/>
    <text name="lacma.ent28" data="RemoteControl on=ent00 spot=5"/>
    <text name="lacma.ent29" data="CellPhone on=ent01 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="3.5 0.25 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
