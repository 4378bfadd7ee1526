<mujoco model="bathroom_018">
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
    <light name="sun" directional="true" pos="1.75 1.75 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.75 1.75 0" size="0 0 0.05" rgba="0.7793 0.845 0.7668 1"/>
    <geom name="wall_s" type="box" pos="1.75 -0.05 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8979 0.8881 0.7641 1"/>
    <geom name="wall_n" type="box" pos="1.75 3.55 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8979 0.8881 0.7641 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.75 1.3" size="0.05 1.75 1.3" contype="0" conaffinity="1" rgba="0.8979 0.8881 0.7641 1"/>
    <geom name="wall_e" type="box" pos="3.55 1.75 1.3" size="0.05 1.75 1.3" contype="0" conaffinity="1" rgba="0.8979 0.8881 0.7641 1"/>
    <geom name="ceiling" type="box" pos="1.75 1.75 2.65" size="1.85 1.85 0.05" group="1" rgba="0.9428 0.9325 0.8023 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.3415 3.15 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1317 0.2415 0.21" rgba="0.9402 0.9203 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.2415 0.375" size="0.2195 0.1 0.375" rgba="0.7522 0.7362 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.2195 0.3415 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.334 1.6 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4845 0.334 0.4" rgba="0.9193 0.8338 0.8661 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.274 0.46" size="0.4845 0.06 0.46" rgba="0.7354 0.6671 0.6929 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4845 0.334 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3.059 2.4 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.8825 0.441 0.075" rgba="0.8523 0.98 0.98 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.391 0.275" size="0.8825 0.05 0.275" rgba="0.6818 0.784 0.784 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.8825 0.441 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="1.4 0.355 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.364 0.355 0.44" rgba="0.7838 0.8187 0.776 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.364 0.355 0.02" rgba="0.627 0.655 0.6208 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.364 0.355 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.35 3.313 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.187 0.187 0.26" rgba="0.3105 0.3976 0.2302 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1683 0.1683 0.015" rgba="0.2484 0.3181 0.1841 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.187 0.187 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="1 3.437 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 -0.043 0.85" size="0.2095 0.02 0.25" rgba="0.704 0.6233 0.6971 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.2095 0.063 0.02" rgba="0.5632 0.4987 0.5577 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.2095 0.063 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3.15 0.2195 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.2045 0.425" size="0.2635 0.015 0.425" rgba="0.6335 0.4403 0.4 1"/>
      <geom name="ent10_left" type="box" pos="-0.2485 0 0.425" size="0.015 0.2195 0.425" rgba="0.6335 0.4403 0.4 1"/>
      <geom name="ent10_right" type="box" pos="0.2485 0 0.425" size="0.015 0.2195 0.425" rgba="0.6335 0.4403 0.4 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2335 0.1895 0.015" rgba="0.6335 0.4403 0.4 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2335 0.1895 0.015" rgba="0.6335 0.4403 0.4 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.2635 0.2195 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2635 0.2195 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.81" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2635 0.015 0.425" size="0.2635 0.015 0.425" rgba="0.5385 0.3743 0.34 1" mass="1"/>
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
    <body name="ent13" pos="1.5 3.287 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.198 0.35" size="0.2345 0.015 0.35" rgba="0.5642 0.4709 0.3556 1"/>
      <geom name="ent13_left" type="box" pos="-0.2195 0 0.35" size="0.015 0.213 0.35" rgba="0.5642 0.4709 0.3556 1"/>
      <geom name="ent13_right" type="box" pos="0.2195 0 0.35" size="0.015 0.213 0.35" rgba="0.5642 0.4709 0.3556 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2045 0.183 0.015" rgba="0.5642 0.4709 0.3556 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2045 0.183 0.015" rgba="0.5642 0.4709 0.3556 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2345 0.213 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.228 0.35" size="0.2345 0.015 0.35" rgba="0.4796 0.4003 0.3022 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.1745 0.183 0.015" rgba="0.395 0.3297 0.2489 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.531 1.6 0.9495" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.04 0.0995 0.1495" rgba="0.688 0.784 0.8168 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.04 0.0995 0.1495" rgba="0.688 0.784 0.8168 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.5367 0.355 0.936" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.0475 0.0315 0.016" rgba="0.8932 0.6624 0.7363 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.0475 0.0315 0.016" rgba="0.8932 0.6624 0.7363 1"/>
    </body>
    <body name="ent17" mocap="true" pos="3.2045 1.8117 0.1595" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.12 0.12 0.0095" rgba="0.6212 0.3287 0.5397 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.12 0.12 0.0095" rgba="0.6212 0.3287 0.5397 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.2805 3.0842 0.478" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.058 0.058 0.058" rgba="0.98 0.98 0.98 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.058 0.058 0.058" rgba="0.98 0.98 0.98 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.082 0.355 1.034" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.0365 0.0365 0.114" rgba="0.24 0.5161 0.8381 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.0365 0.0365 0.114" rgba="0.24 0.5161 0.8381 1"/>
    </body>
    <body name="ent20" mocap="true" pos="1.0349 3.437 1.2865" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.1625 0.027 0.2165" rgba="0.2548 0.5902 0.9276 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.1625 0.027 0.2165" rgba="0.2548 0.5902 0.9276 1"/>
    </body>
    <body name="ent21" mocap="true" pos="1.6273 0.355 1.0075" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.034 0.034 0.0875" rgba="0.3754 0.7536 0.3382 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.034 0.034 0.0875" rgba="0.3754 0.7536 0.3382 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.8135 2.9883 0.375" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.075 0.075 0.225" rgba="0.4445 0.2613 0.1244 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.075 0.075 0.225" rgba="0.4445 0.2613 0.1244 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.718 0.355 0.941" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.052 0.0365 0.021" rgba="0.9627 0.8883 0.2419 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.052 0.0365 0.021" rgba="0.9627 0.8883 0.2419 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.6025 3.2158 0.534" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0365 0.0365 0.114" rgba="0.1748 0.5265 0.9689 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0365 0.0365 0.114" rgba="0.1748 0.5265 0.9689 1"/>
    </body>
    <body name="ent25" mocap="true" pos="1.1727 0.355 0.9855" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.033 0.033 0.0655" rgba="0.888 0.8235 0.7879 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.033 0.033 0.0655" rgba="0.888 0.8235 0.7879 1"/>
    </body>
    <body name="ent26" mocap="true" pos="2.8135 2.4 0.1595" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.116 0.116 0.0095" rgba="0.5823 0.3312 0.6131 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.116 0.116 0.0095" rgba="0.5823 0.3312 0.6131 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.4415 3.2158 0.5145" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0365 0.0365 0.0945" rgba="0.4026 0.6868 0.4158 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0365 0.0365 0.0945" rgba="0.4026 0.6868 0.4158 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.2805 3.2158 0.5495" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0415 0.0415 0.1295" rgba="0.1658 0.5016 0.8696 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0415 0.0415 0.1295" rgba="0.1658 0.5016 0.8696 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.2633 0.355 0.935" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0455 0.0305 0.015" rgba="0.98 0.7694 0.7663 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0455 0.0305 0.015" rgba="0.98 0.7694 0.7663 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.4415 3.0842 0.436" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.048 0.032 0.016" rgba="0.8847 0.6977 0.8323 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.048 0.032 0.016" rgba="0.8847 0.6977 0.8323 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.6025 3.0842 0.515" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.037 0.037 0.095" rgba="0.3554 0.6366 0.4589 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.095" rgba="0.3554 0.6366 0.4589 1"/>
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
    <text name="lacma.seed" data="18"/>
    <text name="lacma.size" data="3.5 3.5"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=0"/>
    <text name="lacma.ent16" data="SoapBar on=ent03 spot=5"/>
    <text name="lacma.ent17" data="Cloth on=ent02 spot=4"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent00 spot=5"/>
    <text name="lacma.ent19" data="SprayBottle on=ent03 spot=3"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=0"/>
    <text name="lacma.ent21" data="SoapBottle on=ent03 spot=1"/>
    <text name="lacma.ent22" data="Plunger on=ent02 spot=2"/>
    <text name="lacma.ent23" data="DishSponge on=ent03 spot=2"/>
    <text name="lacma.ent24" data="SprayBottle on=ent00 spot=0"/>
    <text name="lacma.ent25" data="Candle on=ent03 spot=0"/>
    <text name="lacma.ent26" data="Cloth on=ent02 spot=0"/>
    <text name="lacma.ent27" data="SoapBottle on=ent00 spot=2"/>
    <text name="lacma.ent28" data="SprayBottle on=ent00 spot=4"/>
    <text name="lacma.ent29" data="SoapBar on=ent03 spot=4"/>
    <text name="lacma.ent30" data="SoapBar on=ent00 spot=3"/>
    <text name="lacma.ent31" data="SoapBottle on=ent00 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2 2 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
