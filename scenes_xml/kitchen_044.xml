<mujoco model="kitchen_044">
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
    <light name="sun" directional="true" pos="3.375 2.5 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.375 2.5 0" size="0 0 0.05" rgba="0.6747 0.6836 0.664 1"/>
    <geom name="wall_s" type="box" pos="3.375 -0.05 1.3" size="3.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.9112 0.8909 0.8198 1"/>
    <geom name="wall_n" type="box" pos="3.375 5.05 1.3" size="3.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.9112 0.8909 0.8198 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.5 1.3" size="0.05 2.5 1.3" contype="0" conaffinity="1" rgba="0.9112 0.8909 0.8198 1"/>
    <geom name="wall_e" type="box" pos="6.8 2.5 1.3" size="0.05 2.5 1.3" contype="0" conaffinity="1" rgba="0.9112 0.8909 0.8198 1"/>
    <geom name="ceiling" type="box" pos="3.375 2.5 2.65" size="3.475 2.6 0.05" group="1" rgba="0.9568 0.9355 0.8608 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.3505 1.8 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="0.747 0.3505 0.44" rgba="0.8065 0.7581 0.7603 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="0.747 0.3505 0.02" rgba="0.6452 0.6065 0.6083 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="0.747 0.3505 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="1.7 4.6725 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.476 0.3275 0.4" rgba="0.8036 0.8705 0.8691 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2675 0.46" size="0.476 0.06 0.46" rgba="0.6429 0.6964 0.6953 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.476 0.3275 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.5 0.2825 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.3645 0.2825 0.45" rgba="0.2069 0.1589 0.2909 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.3345 0.2525 0.01" rgba="0.1656 0.1271 0.2327 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.3645 0.2825 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="4.3 4.698 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.983 0.302 0.44" rgba="0.744 0.7018 0.6759 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.983 0.302 0.02" rgba="0.5952 0.5614 0.5407 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.983 0.302 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.9 2.15 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.783 0.5035 0.025" rgba="0.5863 0.2825 0.2201 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.4698 0.3021 0.355" rgba="0.469 0.226 0.1761 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.783 0.5035 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="6.5635 3.25 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1865 0.1865 0.26" rgba="0.3716 0.4177 0.3457 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1678 0.1678 0.015" rgba="0.2973 0.3341 0.2766 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1865 0.1865 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0 0 -50" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.13" size="0.15 0.15 0.13" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.28" size="0.15 0.15 0.02" rgba="0.4 0.4 0.4 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.15" size="0.15 0.15 0.15" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="4.8 0.3545 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.3395 0.9" size="0.394 0.015 0.9" rgba="0.8657 0.885 0.9074 1"/>
      <geom name="ent10_left" type="box" pos="-0.379 0 0.9" size="0.015 0.3545 0.9" rgba="0.8657 0.885 0.9074 1"/>
      <geom name="ent10_right" type="box" pos="0.379 0 0.9" size="0.015 0.3545 0.9" rgba="0.8657 0.885 0.9074 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.364 0.3245 0.015" rgba="0.8657 0.885 0.9074 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.364 0.3245 0.015" rgba="0.8657 0.885 0.9074 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.394 0.3545 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.394 0.3545 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="43.95" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.394 0.015 0.9" size="0.394 0.015 0.9" rgba="0.7358 0.7522 0.7713 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="3.578 4.8245 0.92" euler="0 0 3.1416">
      <geom name="ent11_back" type="box" pos="0 -0.1605 0.16" size="0.241 0.015 0.16" rgba="0.1589 0.1804 0.2263 1"/>
      <geom name="ent11_left" type="box" pos="-0.226 0 0.16" size="0.015 0.1755 0.16" rgba="0.1589 0.1804 0.2263 1"/>
      <geom name="ent11_right" type="box" pos="0.226 0 0.16" size="0.015 0.1755 0.16" rgba="0.1589 0.1804 0.2263 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.211 0.1455 0.015" rgba="0.1589 0.1804 0.2263 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.211 0.1455 0.015" rgba="0.1589 0.1804 0.2263 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.241 0.1755 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.241 0.1755 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.52" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.241 0.015 0.16" size="0.241 0.015 0.16" rgba="0.135 0.1534 0.1923 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="0.65 4.76 0" euler="0 0 3.1416">
      <geom name="ent12_back" type="box" pos="0 -0.225 0.425" size="0.288 0.015 0.425" rgba="0.5952 0.4442 0.3148 1"/>
      <geom name="ent12_left" type="box" pos="-0.273 0 0.425" size="0.015 0.24 0.425" rgba="0.5952 0.4442 0.3148 1"/>
      <geom name="ent12_right" type="box" pos="0.273 0 0.425" size="0.015 0.24 0.425" rgba="0.5952 0.4442 0.3148 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.258 0.21 0.015" rgba="0.5952 0.4442 0.3148 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.258 0.21 0.015" rgba="0.5952 0.4442 0.3148 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.288 0.24 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.288 0.24 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="42.15" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.288 0.015 0.425" size="0.288 0.015 0.425" rgba="0.5059 0.3776 0.2676 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="6.482 0.95 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.253 0.35" size="0.295 0.015 0.35" rgba="0.5902 0.4163 0.3506 1"/>
      <geom name="ent13_left" type="box" pos="-0.28 0 0.35" size="0.015 0.268 0.35" rgba="0.5902 0.4163 0.3506 1"/>
      <geom name="ent13_right" type="box" pos="0.28 0 0.35" size="0.015 0.268 0.35" rgba="0.5902 0.4163 0.3506 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.265 0.238 0.015" rgba="0.5902 0.4163 0.3506 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.265 0.238 0.015" rgba="0.5902 0.4163 0.3506 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.295 0.268 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.283 0.35" size="0.295 0.015 0.35" rgba="0.5016 0.3538 0.298 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.235 0.238 0.015" rgba="0.4131 0.2914 0.2454 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="1.3827 4.4787 0.9525" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0405 0.1015 0.1525" rgba="0.7432 0.7902 0.818 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0405 0.1015 0.1525" rgba="0.7432 0.7902 0.818 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.378 1.8983 0.797" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.037 0.037 0.037" rgba="0.7855 0.0559 0.0826 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.037" rgba="0.7855 0.0559 0.0826 1"/>
    </body>
    <body name="ent17" mocap="true" pos="4.422 1.8983 0.793" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.085 0.085 0.033" rgba="0.2596 0.5756 0.8164 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.085 0.085 0.033" rgba="0.2596 0.5756 0.8164 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.9 2.4017 0.8105" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.046 0.046 0.0505" rgba="0.9154 0.8874 0.9162 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.046 0.046 0.0505" rgba="0.9154 0.8874 0.9162 1"/>
    </body>
    <body name="ent19" mocap="true" pos="4.1362 4.698 0.9305" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.1595 0.021 0.0105" rgba="0.7483 0.6456 0.681 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.1595 0.021 0.0105" rgba="0.7483 0.6456 0.681 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.5257 1.302 0.9565" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0525 0.0365 0.0365" rgba="0.6093 0.4913 0.257 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0525 0.0365 0.0365" rgba="0.6093 0.4913 0.257 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.1753 1.8 0.936" euler="0 0 -1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.1325 0.1325 0.016" rgba="0.8743 0.8987 0.8786 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.1325 0.1325 0.016" rgba="0.8743 0.8987 0.8786 1"/>
    </body>
    <body name="ent22" mocap="true" pos="4.5573 0.1923 0.882" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.027 0.027 0.032" rgba="0.8969 0.8928 0.8151 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.027 0.027 0.032" rgba="0.8969 0.8928 0.8151 1"/>
    </body>
    <body name="ent23" mocap="true" pos="4.422 2.4017 0.7755" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.1285 0.1285 0.0155" rgba="0.9446 0.98 0.9603 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.1285 0.1285 0.0155" rgba="0.9446 0.98 0.9603 1"/>
    </body>
    <body name="ent24" mocap="true" pos="5.1192 4.698 0.936" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.1355 0.1355 0.016" rgba="0.9275 0.9621 0.98 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.1355 0.1355 0.016" rgba="0.9275 0.9621 0.98 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.5257 2.298 0.969" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0245 0.0245 0.049" rgba="0.9461 0.9177 0.9688 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0245 0.0245 0.049" rgba="0.9461 0.9177 0.9688 1"/>
    </body>
    <body name="ent26" mocap="true" pos="6.482 1.0675 0.1" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.09 0.015 0.01" rgba="0.6971 0.7172 0.7378 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.09 0.015 0.01" rgba="0.6971 0.7172 0.7378 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.822 4.655 0.0915" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.041 0.041 0.0615" rgba="0.7041 0.9054 0.95 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.041 0.041 0.0615" rgba="0.7041 0.9054 0.95 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.822 4.865 0.088" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0525 0.0525 0.058" rgba="0.8824 0.9283 0.8264 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0525 0.0525 0.058" rgba="0.8824 0.9283 0.8264 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.5257 1.8 0.9305" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.155 0.0415 0.0105" rgba="0.1455 0.2226 0.2539 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.155 0.0415 0.0105" rgba="0.1455 0.2226 0.2539 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.277 0.4087 1.0215" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.092 0.0735 0.1015" rgba="0.6476 0.549 0.5908 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.092 0.0735 0.1015" rgba="0.6476 0.549 0.5908 1"/>
    </body>
    <body name="ent31" mocap="true" pos="4.7915 4.698 1.0135" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.0365 0.0365 0.0935" rgba="0.3228 0.6365 0.4434 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.0365 0.0365 0.0935" rgba="0.3228 0.6365 0.4434 1"/>
    </body>
    <body name="ent32" mocap="true" pos="3.378 2.4017 0.819" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.1225 0.059 0.059" rgba="0.7983 0.698 0.2989 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.1225 0.059 0.059" rgba="0.7983 0.698 0.2989 1"/>
    </body>
    <body name="ent33" mocap="true" pos="0.1753 2.298 0.9845" euler="0 0 -1.5708">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.043 0.043 0.0645" rgba="0.6889 0.8302 0.98 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.043 0.043 0.0645" rgba="0.6889 0.8302 0.98 1"/>
    </body>
    <body name="ent34" mocap="true" pos="0.1753 1.302 1.0155" euler="0 0 -1.5708">
      <geom name="ent34_box" type="box" pos="0 0 -50" size="0.037 0.037 0.0955" rgba="0.3342 0.6866 0.3872 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.0955" rgba="0.3342 0.6866 0.3872 1"/>
    </body>
    <body name="ent35" mocap="true" pos="4.8 0.1923 0.8805" euler="0 0 0">
      <geom name="ent35_box" type="box" pos="0 0 -50" size="0.0255 0.0255 0.0305" rgba="0.9611 0.9086 0.8061 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 0" size="0.0255 0.0255 0.0305" rgba="0.9611 0.9086 0.8061 1"/>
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
    <text name="lacma.seed" data="44"/>
    <text name="lacma.size" data="6.75 5"/>
    <text name="lacma.ent00" data="CounterTop"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="StoveBurner"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="DiningTable"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent10" data="Fridge"/>
    <text name="lacma.ent11" data="Microwave"/>
    <text name="lacma.ent12" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=2"/>
    <text name="lacma.ent16" data="Apple on=ent04 spot=4"/>
    <text name="lacma.ent17" data="Bowl on=ent04 spot=5"/>
    <text name="lacma.ent18" data="Mug on=ent04 spot=0"/>
    <text name="lacma.ent19" data="Knife on=ent03 spot=1"/>
    <text name="lacma.ent20" data="Potato on=ent00 spot=2"/>
    <text name="lacma.ent21" data="Plate on=ent00 spot=3"/>
    <text name="lacma.ent22" data="Egg on=ent10 spot=4"/>
    <text name="lacma.ent23" data="Plate on=ent04 spot=2"/>
    <text name="lacma.ent24" data="Plate on=ent03 spot=4"/>
    <text name="lacma.ent25" data="SaltShaker on=ent00 spot=1"/>
    <text name="lacma.ent26" data="Fork on=ent13 spot=3"/>
    <text name="lacma.ent27" data="Cup on=ent12 spot=1"/>
    <text name="lacma.ent28" data="Mug on=ent12 spot=4"/>
    <text name="lacma.ent29" data="Spatula on=ent00 spot=0"/>
    <text name="lacma.ent30" data="Kettle on=ent02 spot=1"/>
    <text name="lacma.ent31" data="SoapBottle on=ent03 spot=2"/>
    <text name="lacma.ent32" data="Bread on=ent04 spot=1"/>
    <text name="lacma.ent33" data="Cup on=ent00 spot=4"/>
    <text name="lacma.ent34" data="SoapBottle on=ent00 spot=5"/>
    <text name="lacma.ent35" data="Egg on=ent10 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="0.5 3.25 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
