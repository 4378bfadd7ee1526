<mujoco model="bedroom_004">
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
    <light name="sun" directional="true" pos="3.125 2.375 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.125 2.375 0" size="0 0 0.05" rgba="0.6255 0.4414 0.3947 1"/>
    <geom name="wall_s" type="box" pos="3.125 -0.05 1.3" size="3.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.8141 0.7924 0.8013 1"/>
    <geom name="wall_n" type="box" pos="3.125 4.8 1.3" size="3.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.8141 0.7924 0.8013 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.375 1.3" size="0.05 2.375 1.3" contype="0" conaffinity="1" rgba="0.8141 0.7924 0.8013 1"/>
    <geom name="wall_e" type="box" pos="6.3 2.375 1.3" size="0.05 2.375 1.3" contype="0" conaffinity="1" rgba="0.8141 0.7924 0.8013 1"/>
    <geom name="ceiling" type="box" pos="3.125 2.375 2.65" size="3.225 2.475 0.05" group="1" rgba="0.8548 0.832 0.8414 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="1.7 3.7245 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.8205 0.9755 0.3" rgba="0.9263 0.8188 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.9755 0.5" size="0.8205 0.05 0.5" rgba="0.741 0.6551 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.8205 1.0255 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="5.8985 1.05 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.7025 0.3515 0.025" rgba="0.4534 0.3204 0.2653 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.4215 0.2109 0.35" rgba="0.3627 0.2563 0.2122 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.7025 0.3515 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="5.3 4.475 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.6045 0.275 0.43" rgba="0.4428 0.2998 0.1626 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.6045 0.275 0.02" rgba="0.3542 0.2399 0.1301 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.6045 0.275 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="5.9895 3 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2605 0.2605 0.025" rgba="0.6541 0.4976 0.2787 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1563 0.1563 0.275" rgba="0.5233 0.3981 0.223 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2605 0.2605 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.188 0.8 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.188 0.188 0.26" rgba="0.3171 0.3428 0.2228 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1692 0.1692 0.015" rgba="0.2537 0.2742 0.1783 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.188 0.188 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0 0 -50" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 0 0.13" size="0.15 0.15 0.13" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.28" size="0.15 0.15 0.02" rgba="0.4 0.4 0.4 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.15" size="0.15 0.15 0.15" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0 0 -50" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.135 0.15" size="0.15 0.015 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent10_left" type="box" pos="-0.135 0 0.15" size="0.015 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent10_right" type="box" pos="0.135 0 0.15" size="0.015 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.285" size="0.12 0.12 0.015" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.12 0.12 0.015" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.15" size="0.15 0.15 0.15" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.15 0.15 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.6" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.15 0.015 0.15" size="0.15 0.015 0.15" rgba="0.425 0.425 0.425 1" mass="1"/>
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
    <body name="ent13" pos="3.1 4.4865 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.2485 0.35" size="0.29 0.015 0.35" rgba="0.486 0.4942 0.2869 1"/>
      <geom name="ent13_left" type="box" pos="-0.275 0 0.35" size="0.015 0.2635 0.35" rgba="0.486 0.4942 0.2869 1"/>
      <geom name="ent13_right" type="box" pos="0.275 0 0.35" size="0.015 0.2635 0.35" rgba="0.486 0.4942 0.2869 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.26 0.2335 0.015" rgba="0.486 0.4942 0.2869 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.26 0.2335 0.015" rgba="0.486 0.4942 0.2869 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.29 0.2635 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2785 0.35" size="0.29 0.015 0.35" rgba="0.4131 0.42 0.2439 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.23 0.2335 0.015" rgba="0.3402 0.3459 0.2008 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="6.0743 1.5183 0.9595" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1025 0.1025 0.2095" rgba="0.8874 0.8972 0.635 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1025 0.1025 0.2095" rgba="0.8874 0.8972 0.635 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.2897 3.6745 0.6185" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1005 0.0735 0.0185" rgba="0.6573 0.1555 0.2254 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1005 0.0735 0.0185" rgba="0.6573 0.1555 0.2254 1"/>
    </body>
    <body name="ent17" mocap="true" pos="4.897 4.6125 0.907" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.038 0.071 0.007" rgba="0.1135 0.0213 0.1284 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.038 0.071 0.007" rgba="0.1135 0.0213 0.1284 1"/>
    </body>
    <body name="ent18" mocap="true" pos="6.1632 3.1303 0.656" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.051 0.051 0.056" rgba="0.9459 0.8353 0.8596 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.051 0.051 0.056" rgba="0.9459 0.8353 0.8596 1"/>
    </body>
    <body name="ent19" mocap="true" pos="5.703 4.6125 0.9525" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.063 0.037 0.0525" rgba="0.8035 0.3455 0.2522 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.063 0.037 0.0525" rgba="0.8035 0.3455 0.2522 1"/>
    </body>
    <body name="ent20" mocap="true" pos="5.8158 2.8697 0.605" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.089 0.005 0.005" rgba="0.98 0.7274 0.054 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.089 0.005 0.005" rgba="0.98 0.7274 0.054 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.215 4.3308 0.095" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.059 0.059 0.005" rgba="0.9076 0.796 0.8915 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.059 0.059 0.005" rgba="0.9076 0.796 0.8915 1"/>
    </body>
    <body name="ent22" mocap="true" pos="5.9895 3.1303 0.6535" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0485 0.0485 0.0535" rgba="0.8891 0.8782 0.8865 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0485 0.0485 0.0535" rgba="0.8891 0.8782 0.8865 1"/>
    </body>
    <body name="ent23" mocap="true" pos="6.0743 0.5817 0.755" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0595 0.0595 0.005" rgba="0.8672 0.8281 0.8227 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0595 0.0595 0.005" rgba="0.8672 0.8281 0.8227 1"/>
    </body>
    <body name="ent24" mocap="true" pos="5.7227 1.05 0.8765" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.1775 0.152 0.1265" rgba="0.7902 0.653 0.333 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.1775 0.152 0.1265" rgba="0.7902 0.653 0.333 1"/>
    </body>
    <body name="ent25" mocap="true" pos="6.0743 1.05 0.76" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0345 0.0195 0.01" rgba="0.9066 0.722 0.3592 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0345 0.0195 0.01" rgba="0.9066 0.722 0.3592 1"/>
    </body>
    <body name="ent26" mocap="true" pos="5.7227 1.5183 0.8" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.0455 0.0455 0.05" rgba="0.8627 0.8891 0.9088 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.0455 0.0455 0.05" rgba="0.8627 0.8891 0.9088 1"/>
    </body>
    <body name="ent27" mocap="true" pos="5.703 4.3375 0.9315" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0815 0.0815 0.0315" rgba="0.2244 0.4737 0.836 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0815 0.0815 0.0315" rgba="0.2244 0.4737 0.836 1"/>
    </body>
    <body name="ent28" mocap="true" pos="6.1632 2.8697 0.6495" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.045 0.045 0.0495" rgba="0.8941 0.8388 0.839 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.045 0.045 0.0495" rgba="0.8941 0.8388 0.839 1"/>
    </body>
    <body name="ent29" mocap="true" pos="4.897 4.3375 0.9195" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.1085 0.079 0.0195" rgba="0.6136 0.1931 0.1812 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.1085 0.079 0.0195" rgba="0.6136 0.1931 0.1812 1"/>
    </body>
    <body name="ent30" mocap="true" pos="5.8158 3.1303 0.605" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.087 0.005 0.005" rgba="0.921 0.7771 0.1646 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.087 0.005 0.005" rgba="0.921 0.7771 0.1646 1"/>
    </body>
    <body name="ent31" mocap="true" pos="5.3 4.6125 0.9535" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.0645 0.0375 0.0535" rgba="0.779 0.2861 0.1222 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.0645 0.0375 0.0535" rgba="0.779 0.2861 0.1222 1"/>
    </body>
    <body name="ent32" mocap="true" pos="5.9895 2.8697 0.6055" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.0925 0.0055 0.0055" rgba="0.9413 0.844 0.1315 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.0925 0.0055 0.0055" rgba="0.9413 0.844 0.1315 1"/>
    </body>
    <body name="ent33" mocap="true" pos="2.1103 3.6745 0.607" euler="0 0 3.1416">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.0235 0.0235 0.007" rgba="0.6219 0.5778 0.1935 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.0235 0.0235 0.007" rgba="0.6219 0.5778 0.1935 1"/>
    </body>
    <body name="ent34" mocap="true" pos="2.985 4.4865 0.0945" euler="0 0 3.1416">
      <geom name="ent34_box" type="box" pos="0 0 -50" size="0.0555 0.0555 0.0045" rgba="0.8159 0.8707 0.8246 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 0" size="0.0555 0.0555 0.0045" rgba="0.8159 0.8707 0.8246 1"/>
    </body>
    <body name="ent35" mocap="true" pos="2.1103 3.0242 0.7265" euler="0 0 3.1416">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.061 0.061 0.1265" rgba="0.6846 0.766 0.6768 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.061 0.061 0.1265" rgba="0.6846 0.766 0.6768 1"/>
    </body>
    <body name="ent36" mocap="true" pos="1.2897 4.3248 0.607" euler="0 0 3.1416">
      <geom name="ent36_box" type="box" pos="0 0 -50" size="0.023 0.023 0.007" rgba="0.7645 0.6295 0.2654 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 0" size="0.023 0.023 0.007" rgba="0.7645 0.6295 0.2654 1"/>
    </body>
    <body name="ent37" mocap="true" pos="1.2897 3.0242 0.608" euler="0 0 3.1416">
      <geom name="ent37_box" type="box" pos="0 0 -50" size="0.0265 0.0265 0.008" rgba="0.667 0.5698 0.124 1"/>
      <geom name="ent37_ell" type="ellipsoid" pos="0 0 0" size="0.0265 0.0265 0.008" rgba="0.667 0.5698 0.124 1"/>
    </body>
    <body name="ent38" mocap="true" pos="5.7227 0.5817 0.7545" euler="0 0 1.5708">
      <geom name="ent38_box" type="box" pos="0 0 0" size="0.0765 0.0045 0.0045" rgba="0.9679 0.7574 0.1485 1"/>
      <geom name="ent38_ell" type="ellipsoid" pos="0 0 -50" size="0.0765 0.0045 0.0045" rgba="0.9679 0.7574 0.1485 1"/>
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
    <text name="lacma.seed" data="4"/>
    <text name="lacma.size" data="6.25 4.75"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent01 spot=5"/>
    <text name="lacma.ent16" data="Book on=ent00 spot=3"/>
    <text name="lacma.ent17" data="CellPhone on=ent02 spot=5"/>
    <text name="lacma.ent18" data="Mug on=ent03 spot=5"/>
    <text name="lacma.ent19" data="AlarmClock on=ent02 spot=4"/>
    <text name="lacma.ent20" data="Pencil on=ent03 spot=0"/>
    <text name="lacma.ent21" data="CD on=ent13 spot=0"/>
    <text name="lacma.ent22" data="Mug on=ent03 spot=3"/>
    <text name="lacma.ent23" data="CD on=ent01 spot=4"/>
    <text name="lacma.ent24" data="Box on=ent01 spot=0"/>
    <text name="lacma.ent25" data="KeyChain on=ent01 spot=3"/>
    <text name="lacma.ent26" data="Mug on=ent01 spot=2"/>
    <text name="lacma.ent27" data="Bowl on=ent02 spot=1"/>
    <text name="lacma.ent28" data="Mug on=ent03 spot=4"/>
    <text name="lacma.ent29" data="Book on=ent02 spot=2"/>
    <text name="lacma.ent30" data="Pencil on=ent03 spot=1"/>
    <text name="lacma.ent31" data="AlarmClock on=ent02 spot=3"/>
    <text name="lacma.ent32" data="Pencil on=ent03 spot=2"/>
    <text name="lacma.ent33" data="Watch on=ent00 spot=2"/>
    <text name="lacma.ent34" data="CD on=ent13 spot=3"/>
    <text name="lacma.ent35" data="Statue on=ent00 spot=0"/>
    <text name="lacma.ent36" data="Watch on=ent00 spot=5"/>
    <text name="lacma.ent37" data="Watch on=ent00 spot=1"/>
    <text name="lacma.ent38" data="Pencil on=ent01 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.25 2 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
