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
    <body name="ent07" pos="1.05 0.232 0" euler="0 0 0">
      <geom name="ent07_v0" type="box" pos="0 0 0.575" size="0.232 0.232 0.025" rgba="0.6154 0.4309 0.3768 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.275" size="0.1392 0.1392 0.275" rgba="0.4923 0.3447 0.3014 1"/>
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
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2765 0.015 0.425" size="0.2765 0.015 0.425" rgba="0.533 0.3779 0.3171 1"/>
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
    <body name="ent13" pos="0.4 4.2265 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.2585 0.35" size="0.3005 0.015 0.35" rgba="0.5152 0.482 0.2317 1"/>
      <geom name="ent13_left" type="box" pos="-0.2855 0 0.35" size="0.015 0.2735 0.35" rgba="0.5152 0.482 0.2317 1"/>
      <geom name="ent13_right" type="box" pos="0.2855 0 0.35" size="0.015 0.2735 0.35" rgba="0.5152 0.482 0.2317 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2705 0.2435 0.015" rgba="0.5152 0.482 0.2317 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2705 0.2435 0.015" rgba="0.5152 0.482 0.2317 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.3005 0.2735 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2885 0.35" size="0.3005 0.015 0.35" rgba="0.4379 0.4097 0.197 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2405 0.2435 0.015" rgba="0.3607 0.3374 0.1622 1"/>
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
    <body name="ent15" mocap="true" pos="2.965 4.11 0.835" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.115 0.115 0.235" rgba="0.9006 0.8622 0.612 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.115 0.115 0.235" rgba="0.9006 0.8622 0.612 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.993 3.7 1.2205" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.113 0.0825 0.0205" rgba="0.6361 0.1353 0.2471 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.113 0.0825 0.0205" rgba="0.6361 0.1353 0.2471 1"/>
    </body>
    <body name="ent17" mocap="true" pos="4.08 1.4 0.608" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.042 0.079 0.008" rgba="0.0866 0.0772 0.093 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.042 0.079 0.008" rgba="0.0866 0.0772 0.093 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.15 0.3735 0.081" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0465 0.0465 0.051" rgba="0.961 0.8419 0.8406 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0465 0.0465 0.051" rgba="0.961 0.8419 0.8406 1"/>
    </body>
    <body name="ent19" mocap="true" pos="4.13 3.7 1.2495" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0595 0.0345 0.0495" rgba="0.7405 0.2392 0.1243 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0595 0.0345 0.0495" rgba="0.7405 0.2392 0.1243 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.1 4.11 0.605" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.0835 0.005 0.005" rgba="0.9543 0.8091 0.0587 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.0835 0.005 0.005" rgba="0.9543 0.8091 0.0587 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.5205 4.103 0.095" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0615 0.0615 0.005" rgba="0.8551 0.7984 0.8491 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0615 0.0615 0.005" rgba="0.8551 0.7984 0.8491 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.2355 4.16 1.0375" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.1925 0.165 0.1375" rgba="0.7907 0.5839 0.4161 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.1925 0.165 0.1375" rgba="0.7907 0.5839 0.4161 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.965 4.38 0.7325" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0665 0.0665 0.1325" rgba="0.2995 0.5616 0.6182 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0665 0.0665 0.1325" rgba="0.2995 0.5616 0.6182 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.85 4.38 1.0445" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0725 0.0725 0.1445" rgba="0.2892 0.6323 0.5289 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0725 0.0725 0.1445" rgba="0.2892 0.6323 0.5289 1"/>
    </body>
    <body name="ent25" mocap="true" pos="1.162 0.12 0.6535" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0645 0.0375 0.0535" rgba="0.7968 0.2886 0.2768 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0645 0.0375 0.0535" rgba="0.7968 0.2886 0.2768 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.993 4.0645 1.22" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.109 0.079 0.02" rgba="0.5424 0.2304 0.2171 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.109 0.079 0.02" rgba="0.5424 0.2304 0.2171 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.938 0.344 0.608" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0265 0.0265 0.008" rgba="0.7355 0.5519 0.1374 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0265 0.0265 0.008" rgba="0.7355 0.5519 0.1374 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.491 3.1915 0.755" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0415 0.027 0.005" rgba="0.1728 0.4583 0.7753 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0415 0.027 0.005" rgba="0.1728 0.4583 0.7753 1"/>
    </body>
    <body name="ent29" mocap="true" pos="1.05 0.344 0.6075" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.041 0.077 0.0075" rgba="0.1276 0.1162 0.09 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.041 0.077 0.0075" rgba="0.1276 0.1162 0.09 1"/>
    </body>
    <body name="ent30" mocap="true" pos="4.13 4.0645 1.2055" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0715 0.0055 0.0055" rgba="0.1415 0.2411 0.6783 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0715 0.0055 0.0055" rgba="0.1415 0.2411 0.6783 1"/>
    </body>
    <body name="ent31" mocap="true" pos="2.178 0.6235 0.6155" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.1765 0.1245 0.0155" rgba="0.284 0.3884 0.4011 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.1765 0.1245 0.0155" rgba="0.284 0.3884 0.4011 1"/>
    </body>
    <body name="ent32" mocap="true" pos="1.05 0.12 0.653" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.106 0.0635 0.053" rgba="0.5862 0.7073 0.8939 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.106 0.0635 0.053" rgba="0.5862 0.7073 0.8939 1"/>
    </body>
    <body name="ent33" mocap="true" pos="0.5205 4.35 0.098" euler="0 0 3.1416">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.027 0.027 0.008" rgba="0.723 0.6308 0.2462 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.027 0.027 0.008" rgba="0.723 0.6308 0.2462 1"/>
    </body>
    <body name="ent34" mocap="true" pos="0.938 0.12 0.605" euler="0 0 0">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.043 0.028 0.005" rgba="0.2775 0.4725 0.7964 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.043 0.028 0.005" rgba="0.2775 0.4725 0.7964 1"/>
    </body>
    <body name="ent35" mocap="true" pos="3.1 4.38 0.6095" euler="0 0 3.1416">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.033 0.019 0.0095" rgba="0.918 0.8181 0.3534 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.033 0.019 0.0095" rgba="0.918 0.8181 0.3534 1"/>
    </body>
    <body name="ent36" mocap="true" pos="4.13 3.3355 1.208" euler="0 0 1.5708">
      <geom name="ent36_box" type="box" pos="0 0 -50" size="0.026 0.026 0.008" rgba="0.7756 0.6674 0.1423 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 0" size="0.026 0.026 0.008" rgba="0.7756 0.6674 0.1423 1"/>
    </body>
    <body name="ent37" mocap="true" pos="0.15 0.6265 0.0645" euler="0 0 -1.5708">
      <geom name="ent37_box" type="box" pos="0 0 -50" size="0.089 0.089 0.0345" rgba="0.2676 0.4317 0.8813 1"/>
      <geom name="ent37_ell" type="ellipsoid" pos="0 0 0" size="0.089 0.089 0.0345" rgba="0.2676 0.4317 0.8813 1"/>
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
    <text name="lacma.ent15" data="DeskLamp on=ent03 spot=2"/>
    <text name="lacma.ent16" data="Book on=ent04 spot=0"/>
    <text name="lacma.ent17" data="CellPhone on=ent00 spot=3"/>
    <text name="lacma.ent18" data="Mug on=ent10 spot=5"/>
    <text name="lacma.ent19" data="AlarmClock on=ent04 spot=3"/>
    <text name="lacma.ent20" data="Pencil on=ent03 spot=0"/>
    <text name="lacma.ent21" data="CD on=ent13 spot=1"/>
    <text name="lacma.ent22" data="Box on=ent02 spot=1"/>
    <text name="lacma.ent23" data="Vase on=ent03 spot=5"/>
    <text name="lacma.ent24" data="Vase on=ent02 spot=3"/>
    <text name="lacma.ent25" data="AlarmClock on=ent07 spot=5"/>
    <text name="lacma.ent26" data="Book on=ent04 spot=2"/>
    <text name="lacma.ent27" data="Watch on=ent07 spot=1"/>
    <text name="lacma.ent28" data="CreditCard on=ent01 spot=1"/>
    <text name="lacma.ent29" data="CellPhone on=ent07 spot=0"/>
    <text name="lacma.ent30" data="Pen on=ent04 spot=5"/>
    <text name="lacma.ent31" data="Laptop on=ent00 spot=1"/>
    <text name="lacma.ent32" data="TissueBox on=ent07 spot=3"/>
    <text name="lacma.ent33" data="Watch on=ent13 spot=4"/>
    <text name="lacma.ent34" data="CreditCard on=ent07 spot=4"/>
    <text name="lacma.ent35" data="KeyChain on=ent03 spot=3"/>
    <text name="lacma.ent36" data="Watch on=ent04 spot=4"/>
    <text name="lacma.ent37" data="Bowl on=ent10 spot=4"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.5 3.5 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
