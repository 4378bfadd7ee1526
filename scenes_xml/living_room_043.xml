<mujoco model="living_room_043">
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
    <light name="sun" directional="true" pos="3.875 3.5 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.875 3.5 0" size="0 0 0.05" rgba="0.5665 0.469 0.3365 1"/>
    <geom name="wall_s" type="box" pos="3.875 -0.05 1.3" size="3.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8462 0.8905 0.7877 1"/>
    <geom name="wall_n" type="box" pos="3.875 7.05 1.3" size="3.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8462 0.8905 0.7877 1"/>
    <geom name="wall_w" type="box" pos="-0.05 3.5 1.3" size="0.05 3.5 1.3" contype="0" conaffinity="1" rgba="0.8462 0.8905 0.7877 1"/>
    <geom name="wall_e" type="box" pos="7.8 3.5 1.3" size="0.05 3.5 1.3" contype="0" conaffinity="1" rgba="0.8462 0.8905 0.7877 1"/>
    <geom name="ceiling" type="box" pos="3.875 3.5 2.65" size="3.975 3.6 0.05" group="1" rgba="0.8885 0.935 0.8271 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.462 5.2 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="1.027 0.362 0.225" rgba="0.2688 0.4609 0.5525 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.362 0.4" size="1.027 0.1 0.4" rgba="0.215 0.3687 0.442 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="1.027 0.462 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="4.35 0.255 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.794 0.255 0.255" rgba="0.2886 0.1786 0.2355 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.794 0.255 0.02" rgba="0.2309 0.1429 0.1884 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.794 0.255 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2 3.2 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.45 0.27 0.025" rgba="0.4725 0.3691 0.1493 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.27 0.162 0.2" rgba="0.378 0.2953 0.1194 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.45 0.27 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="7.05 6.761 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.239 0.239 0.025" rgba="0.6601 0.5237 0.3245 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1434 0.1434 0.275" rgba="0.5281 0.419 0.2596 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.239 0.239 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="7.5685 1.45 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.467 0.1815 0.58" rgba="0.6022 0.5234 0.405 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.467 0.1815 0.02" rgba="0.4818 0.4187 0.324 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.467 0.1815 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="2.85 0.1585 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1585 0.1585 0.26" rgba="0.3297 0.3628 0.3637 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1426 0.1426 0.015" rgba="0.2638 0.2903 0.291 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1585 0.1585 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="7.5225 5.05 0" euler="0 0 1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.575" size="0.2275 0.2275 0.025" rgba="0.5723 0.3873 0.2826 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.275" size="0.1365 0.1365 0.275" rgba="0.4578 0.3099 0.226 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.3" size="0.2275 0.2275 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="5.8 3.75 0" euler="0 0 0">
      <geom name="ent07_v0" type="box" pos="0 0 0.19" size="0.284 0.284 0.19" rgba="0.5094 0.471 0.6278 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.4" size="0.284 0.284 0.02" rgba="0.4075 0.3768 0.5022 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.21" size="0.284 0.284 0.21" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="7.517 0.6 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.218 0.425" size="0.2795 0.015 0.425" rgba="0.6988 0.5327 0.4004 1"/>
      <geom name="ent10_left" type="box" pos="-0.2645 0 0.425" size="0.015 0.233 0.425" rgba="0.6988 0.5327 0.4004 1"/>
      <geom name="ent10_right" type="box" pos="0.2645 0 0.425" size="0.015 0.233 0.425" rgba="0.6988 0.5327 0.4004 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2495 0.203 0.015" rgba="0.6988 0.5327 0.4004 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2495 0.203 0.015" rgba="0.6988 0.5327 0.4004 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.2795 0.233 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2795 0.233 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.03" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2795 0.015 0.425" size="0.2795 0.015 0.425" rgba="0.594 0.4528 0.3403 1" mass="1"/>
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
    <body name="ent13" pos="0.6 0.222 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.207 0.35" size="0.244 0.015 0.35" rgba="0.4928 0.4922 0.2992 1"/>
      <geom name="ent13_left" type="box" pos="-0.229 0 0.35" size="0.015 0.222 0.35" rgba="0.4928 0.4922 0.2992 1"/>
      <geom name="ent13_right" type="box" pos="0.229 0 0.35" size="0.015 0.222 0.35" rgba="0.4928 0.4922 0.2992 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.214 0.192 0.015" rgba="0.4928 0.4922 0.2992 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.214 0.192 0.015" rgba="0.4928 0.4922 0.2992 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.244 0.222 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.237 0.35" size="0.244 0.015 0.35" rgba="0.4189 0.4184 0.2543 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.184 0.192 0.015" rgba="0.345 0.3446 0.2095 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.259 6.741 0.8645" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.189 0.189 0.8645" rgba="0.8622 0.7976 0.6671 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.189 0.189 0.8645" rgba="0.8622 0.7976 0.6671 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.381 4.5153 0.567" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1635 0.1405 0.117" rgba="0.7342 0.5375 0.3347 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1635 0.1405 0.117" rgba="0.7342 0.5375 0.3347 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.865 3.2 0.4635" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.027 0.097 0.0135" rgba="0.104 0.1999 0.1111 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.027 0.097 0.0135" rgba="0.104 0.1999 0.1111 1"/>
    </body>
    <body name="ent18" mocap="true" pos="7.6593 1.7613 1.21" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0345 0.0195 0.01" rgba="0.923 0.7667 0.3127 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0345 0.0195 0.01" rgba="0.923 0.7667 0.3127 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.508 0.35 0.0955" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.045 0.029 0.0055" rgba="0.2684 0.5267 0.8694 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.045 0.029 0.0055" rgba="0.2684 0.5267 0.8694 1"/>
    </body>
    <body name="ent20" mocap="true" pos="7.1695 6.6017 0.737" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0685 0.0685 0.137" rgba="0.3439 0.5321 0.5686 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0685 0.0685 0.137" rgba="0.3439 0.5321 0.5686 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.743 5.8847 0.46" euler="0 0 -1.5708">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.151 0.1005 0.01" rgba="0.8509 0.9296 0.868 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.151 0.1005 0.01" rgba="0.8509 0.9296 0.868 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.135 3.2 0.4665" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.185 0.1305 0.0165" rgba="0.3805 0.4203 0.3361 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.185 0.1305 0.0165" rgba="0.3805 0.4203 0.3361 1"/>
    </body>
    <body name="ent23" mocap="true" pos="7.4155 0.6 0.068" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0975 0.0975 0.038" rgba="0.2886 0.5228 0.8247 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0975 0.0975 0.038" rgba="0.2886 0.5228 0.8247 1"/>
    </body>
    <body name="ent24" mocap="true" pos="7.3708 5.1638 0.608" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0275 0.0275 0.008" rgba="0.6505 0.6595 0.2019 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0275 0.0275 0.008" rgba="0.6505 0.6595 0.2019 1"/>
    </body>
    <body name="ent25" mocap="true" pos="7.4777 1.7613 1.2045" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.077 0.0045 0.0045" rgba="0.98 0.797 0.158 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.077 0.0045 0.0045" rgba="0.98 0.797 0.158 1"/>
    </body>
    <body name="ent26" mocap="true" pos="7.1695 6.761 0.6455" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.0905 0.0545 0.0455" rgba="0.545 0.7372 0.9162 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.0905 0.0545 0.0455" rgba="0.545 0.7372 0.9162 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.743 5.2 0.5755" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.1755 0.1505 0.1255" rgba="0.6806 0.6551 0.4796 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.1755 0.1505 0.1255" rgba="0.6806 0.6551 0.4796 1"/>
    </body>
    <body name="ent28" mocap="true" pos="7.4777 1.45 1.251" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0465 0.0465 0.051" rgba="0.971 0.8606 0.8434 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0465 0.0465 0.051" rgba="0.971 0.8606 0.8434 1"/>
    </body>
    <body name="ent29" mocap="true" pos="6.9305 6.761 0.605" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0855 0.005 0.005" rgba="0.9345 0.8736 0.1765 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0855 0.005 0.005" rgba="0.9345 0.8736 0.1765 1"/>
    </body>
    <body name="ent30" mocap="true" pos="4.747 0.255 0.5555" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0455 0.0295 0.0055" rgba="0.2262 0.544 0.8121 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0455 0.0295 0.0055" rgba="0.2262 0.544 0.8121 1"/>
    </body>
    <body name="ent31" mocap="true" pos="7.5225 5.1638 0.664" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.032 0.032 0.064" rgba="0.98 0.9242 0.681 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.032 0.032 0.064" rgba="0.98 0.9242 0.681 1"/>
    </body>
    <body name="ent32" mocap="true" pos="7.6593 1.45 1.2195" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.107 0.078 0.0195" rgba="0.6159 0.279 0.235 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.107 0.078 0.0195" rgba="0.6159 0.279 0.235 1"/>
    </body>
    <body name="ent33" mocap="true" pos="6.9305 6.9203 0.6065" euler="0 0 3.1416">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.082 0.0065 0.0065" rgba="0.1386 0.194 0.6712 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.082 0.0065 0.0065" rgba="0.1386 0.194 0.6712 1"/>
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
    <text name="lacma.seed" data="43"/>
    <text name="lacma.size" data="7.75 7"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="SideTable"/>
    <text name="lacma.ent07" data="Ottoman"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent00 spot=5"/>
    <text name="lacma.ent17" data="RemoteControl on=ent02 spot=0"/>
    <text name="lacma.ent18" data="KeyChain on=ent04 spot=5"/>
    <text name="lacma.ent19" data="CreditCard on=ent13 spot=0"/>
    <text name="lacma.ent20" data="Vase on=ent03 spot=0"/>
    <text name="lacma.ent21" data="Newspaper on=ent00 spot=1"/>
    <text name="lacma.ent22" data="Laptop on=ent02 spot=3"/>
    <text name="lacma.ent23" data="Bowl on=ent10 spot=0"/>
    <text name="lacma.ent24" data="Watch on=ent06 spot=1"/>
    <text name="lacma.ent25" data="Pencil on=ent04 spot=2"/>
    <text name="lacma.ent26" data="TissueBox on=ent03 spot=2"/>
    <text name="lacma.ent27" data="Box on=ent00 spot=0"/>
    <text name="lacma.ent28" data="Mug on=ent04 spot=0"/>
    <text name="lacma.ent29" data="Pencil on=ent03 spot=3"/>
    <text name="lacma.ent30" data="CreditCard on=ent01 spot=3"/>
    <text name="lacma.ent31" data="Candle on=ent06 spot=3"/>
    <text name="lacma.ent32" data="Book on=ent04 spot=3"/>
    <text name="lacma.ent33" data="Pen on=ent03 spot=5"/>
  </custom>
  <keyframe>
    <key name="start" qpos="5 4.25 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
