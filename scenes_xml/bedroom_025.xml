<mujoco model="bedroom_025">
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
    <light name="sun" directional="true" pos="2.125 2.25 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.125 2.25 0" size="0 0 0.05" rgba="0.6593 0.516 0.3006 1"/>
    <geom name="wall_s" type="box" pos="2.125 -0.05 1.3" size="2.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.8888 0.8601 0.7504 1"/>
    <geom name="wall_n" type="box" pos="2.125 4.55 1.3" size="2.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.8888 0.8601 0.7504 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.25 1.3" size="0.05 2.25 1.3" contype="0" conaffinity="1" rgba="0.8888 0.8601 0.7504 1"/>
    <geom name="wall_e" type="box" pos="4.3 2.25 1.3" size="0.05 2.25 1.3" contype="0" conaffinity="1" rgba="0.8888 0.8601 0.7504 1"/>
    <geom name="ceiling" type="box" pos="2.125 2.25 2.65" size="2.225 2.35 0.05" group="1" rgba="0.9332 0.9031 0.7879 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.129 1.4 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.8965 1.071 0.3" rgba="0.873 0.8724 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -1.071 0.5" size="0.8965 0.05 0.5" rgba="0.6984 0.6979 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.8965 1.121 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.3055 2.7 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.6115 0.3055 0.025" rgba="0.5384 0.4448 0.2696 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.3669 0.1833 0.35" rgba="0.4308 0.3558 0.2157 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.6115 0.3055 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.85 4.27 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.5055 0.23 0.43" rgba="0.4484 0.2123 0.1533 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.5055 0.23 0.02" rgba="0.3587 0.1698 0.1226 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.5055 0.23 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="3.1 4.245 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.255 0.255 0.025" rgba="0.5662 0.4443 0.2334 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.153 0.153 0.275" rgba="0.453 0.3554 0.1868 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.255 0.255 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="4.0615 3.7 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.4845 0.1885 0.58" rgba="0.5969 0.6127 0.4515 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.4845 0.1885 0.02" rgba="0.4775 0.4901 0.3612 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.4845 0.1885 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="4.0625 2.85 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1875 0.1875 0.26" rgba="0.3173 0.2906 0.3232 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1688 0.1688 0.015" rgba="0.2538 0.2325 0.2585 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1875 0.1875 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.4135 1.55 0" euler="0 0 -1.5708">
      <geom name="ent06_v0" type="box" pos="0 0.1 0.225" size="0.4135 0.3135 0.225" rgba="0.6605 0.3002 0.2444 1"/>
      <geom name="ent06_v1" type="box" pos="0 -0.3135 0.4" size="0.4135 0.1 0.4" rgba="0.5284 0.2402 0.1955 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.4" size="0.4135 0.4135 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="1.25 0.232 0" euler="0 0 0">
      <geom name="ent07_v0" type="box" pos="0 0 0.575" size="0.232 0.232 0.025" rgba="0.6182 0.4761 0.3742 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.275" size="0.1392 0.1392 0.275" rgba="0.4945 0.3809 0.2994 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.3" size="0.232 0.232 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.23 0.5 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.215 0.425" size="0.2765 0.015 0.425" rgba="0.6271 0.4446 0.3731 1"/>
      <geom name="ent10_left" type="box" pos="-0.2615 0 0.425" size="0.015 0.23 0.425" rgba="0.6271 0.4446 0.3731 1"/>
      <geom name="ent10_right" type="box" pos="0.2615 0 0.425" size="0.015 0.23 0.425" rgba="0.6271 0.4446 0.3731 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2465 0.2 0.015" rgba="0.6271 0.4446 0.3731 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2465 0.2 0.015" rgba="0.6271 0.4446 0.3731 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.2765 0.23 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2765 0.23 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.99" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2765 0.015 0.425" size="0.2765 0.015 0.425" rgba="0.533 0.3779 0.3171 1" mass="1"/>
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
    <body name="ent13" pos="0.4 4.2265 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.2585 0.35" size="0.3005 0.015 0.35" rgba="0.5152 0.482 0.2317 1"/>
      <geom name="ent13_left" type="box" pos="-0.2855 0 0.35" size="0.015 0.2735 0.35" rgba="0.5152 0.482 0.2317 1"/>
      <geom name="ent13_right" type="box" pos="0.2855 0 0.35" size="0.015 0.2735 0.35" rgba="0.5152 0.482 0.2317 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2705 0.2435 0.015" rgba="0.5152 0.482 0.2317 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2705 0.2435 0.015" rgba="0.5152 0.482 0.2317 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.3005 0.2735 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2885 0.35" size="0.3005 0.015 0.35" rgba="0.4379 0.4097 0.197 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2405 0.2435 0.015" rgba="0.3607 0.3374 0.1622 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="1.85 4.385 1.109" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.102 0.102 0.209" rgba="0.8671 0.8977 0.6355 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.102 0.102 0.209" rgba="0.8671 0.8977 0.6355 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.9672 4.023 1.219" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1035 0.075 0.019" rgba="0.5374 0.1783 0.306 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1035 0.075 0.019" rgba="0.5374 0.1783 0.306 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.513 4.385 0.907" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0385 0.0725 0.007" rgba="0.0753 0.1203 0.1476 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0385 0.0725 0.007" rgba="0.0753 0.1203 0.1476 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.4583 2.7 0.806" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.051 0.051 0.056" rgba="0.87 0.8637 0.7868 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.051 0.051 0.056" rgba="0.87 0.8637 0.7868 1"/>
    </body>
    <body name="ent19" mocap="true" pos="1.366 0.232 0.6525" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.063 0.037 0.0525" rgba="0.7783 0.3315 0.134 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.063 0.037 0.0525" rgba="0.7783 0.3315 0.134 1"/>
    </body>
    <body name="ent20" mocap="true" pos="1.134 0.3867 0.605" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.089 0.005 0.005" rgba="0.9711 0.8462 0.0421 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.089 0.005 0.005" rgba="0.9711 0.8462 0.0421 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.9672 3.377 1.205" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.059 0.059 0.005" rgba="0.8939 0.9094 0.923 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.059 0.059 0.005" rgba="0.8939 0.9094 0.923 1"/>
    </body>
    <body name="ent22" mocap="true" pos="1.85 4.155 0.952" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0625 0.0365 0.052" rgba="0.8462 0.3123 0.2504 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0625 0.0365 0.052" rgba="0.8462 0.3123 0.2504 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.365 0.9518 0.737" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.066 0.066 0.137" rgba="0.7464 0.6513 0.668 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.066 0.066 0.137" rgba="0.7464 0.6513 0.668 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.4583 2.2923 0.7605" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0375 0.0215 0.0105" rgba="0.8825 0.7172 0.3756 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0375 0.0215 0.0105" rgba="0.8825 0.7172 0.3756 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.33 0.6643 0.0895" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.054 0.054 0.0595" rgba="0.8902 0.8676 0.7817 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.054 0.054 0.0595" rgba="0.8902 0.8676 0.7817 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.1527 2.7 0.755" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.0885 0.005 0.005" rgba="0.9427 0.8412 0.0339 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.0885 0.005 0.005" rgba="0.9427 0.8412 0.0339 1"/>
    </body>
    <body name="ent27" mocap="true" pos="3.793 0.9518 0.6135" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.154 0.1085 0.0135" rgba="0.2914 0.3289 0.3853 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.154 0.1085 0.0135" rgba="0.2914 0.3289 0.3853 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.365 1.8482 0.658" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.218 0.1695 0.058" rgba="0.9767 0.8265 0.6116 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.218 0.1695 0.058" rgba="0.9767 0.8265 0.6116 1"/>
    </body>
    <body name="ent29" mocap="true" pos="4.1558 3.377 1.2055" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0915 0.0055 0.0055" rgba="0.9267 0.8245 0.0568 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0915 0.0055 0.0055" rgba="0.9267 0.8245 0.0568 1"/>
    </body>
    <body name="ent30" mocap="true" pos="1.513 4.155 0.9315" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.0815 0.0815 0.0315" rgba="0.3202 0.4637 0.8515 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.0815 0.0815 0.0315" rgba="0.3202 0.4637 0.8515 1"/>
    </body>
    <body name="ent31" mocap="true" pos="2.187 4.155 0.951" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.061 0.0355 0.051" rgba="0.765 0.3717 0.1631 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.061 0.0355 0.051" rgba="0.765 0.3717 0.1631 1"/>
    </body>
    <body name="ent32" mocap="true" pos="3.9672 3.7 1.206" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.0745 0.006 0.006" rgba="0.0373 0.2166 0.6953 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.0745 0.006 0.006" rgba="0.0373 0.2166 0.6953 1"/>
    </body>
    <body name="ent33" mocap="true" pos="1.366 0.3867 0.647" euler="0 0 0">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.094 0.0565 0.047" rgba="0.5792 0.739 0.8338 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.094 0.0565 0.047" rgba="0.5792 0.739 0.8338 1"/>
    </body>
    <body name="ent34" mocap="true" pos="0.4583 3.1077 0.766" euler="0 0 -1.5708">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.181 0.128 0.016" rgba="0.3947 0.3354 0.4376 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.181 0.128 0.016" rgba="0.3947 0.3354 0.4376 1"/>
    </body>
    <body name="ent35" mocap="true" pos="4.1558 3.7 1.2515" euler="0 0 1.5708">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.062 0.036 0.0515" rgba="0.8041 0.2525 0.2411 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.062 0.036 0.0515" rgba="0.8041 0.2525 0.2411 1"/>
    </body>
    <body name="ent36" mocap="true" pos="0.1527 3.1077 0.8745" euler="0 0 -1.5708">
      <geom name="ent36_box" type="box" pos="0 0 0" size="0.174 0.1495 0.1245" rgba="0.761 0.6102 0.3519 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 -50" size="0.174 0.1495 0.1245" rgba="0.761 0.6102 0.3519 1"/>
    </body>
    <body name="ent37" mocap="true" pos="0.1527 2.2923 0.7545" euler="0 0 -1.5708">
      <geom name="ent37_box" type="box" pos="0 0 -50" size="0.056 0.056 0.0045" rgba="0.8915 0.8953 0.9202 1"/>
      <geom name="ent37_ell" type="ellipsoid" pos="0 0 0" size="0.056 0.056 0.0045" rgba="0.8915 0.8953 0.9202 1"/>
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
    <text name="lacma.seed" data="25"/>
    <text name="lacma.size" data="4.25 4.5"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="ArmChair"/>
    <text name="lacma.ent07" data="SideTable"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent02 spot=3"/>
    <text name="lacma.ent16" data="Book on=ent04 spot=2"/>
    <text name="lacma.ent17" data="CellPhone on=ent02 spot=5"/>
    <text name="lacma.ent18" data="Mug on=ent01 spot=0"/>
    <text name="lacma.ent19" data="AlarmClock on=ent07 spot=3"/>
    <text name="lacma.ent20" data="Pencil on=ent07 spot=0"/>
    <text name="lacma.ent21" data="CD on=ent04 spot=1"/>
    <text name="lacma.ent22" data="AlarmClock on=ent02 spot=0"/>
    <text name="lacma.ent23" data="Statue on=ent00 spot=0"/>
    <text name="lacma.ent24" data="KeyChain on=ent01 spot=2"/>
    <text name="lacma.ent25" data="Mug on=ent10 spot=1"/>
    <text name="lacma.ent26" data="Pencil on=ent01 spot=3"/>
    <text name="lacma.ent27" data="Laptop on=ent00 spot=4"/>
    <text name="lacma.ent28" data="Pillow on=ent00 spot=1"/>
    <text name="lacma.ent29" data="Pencil on=ent04 spot=4"/>
    <text name="lacma.ent30" data="Bowl on=ent02 spot=2"/>
    <text name="lacma.ent31" data="AlarmClock on=ent02 spot=1"/>
    <text name="lacma.ent32" data="Pen on=ent04 spot=0"/>
    <text name="lacma.ent33" data="TissueBox on=ent07 spot=1"/>
    <text name="lacma.ent34" data="Laptop on=ent01 spot=1"/>
    <text name="lacma.ent35" data="AlarmClock on=ent04 spot=3"/>
    <text name="lacma.ent36" data="Box on=ent01 spot=4"/>
    <text name="lacma.ent37" data="CD on=ent01 spot=5"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.5 1.25 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
