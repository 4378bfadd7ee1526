<mujoco model="bedroom_036">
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
    <light name="sun" directional="true" pos="2.75 2.625 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.75 2.625 0" size="0 0 0.05" rgba="0.6023 0.4265 0.4015 1"/>
    <geom name="wall_s" type="box" pos="2.75 -0.05 1.3" size="2.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8029 0.79 0.7847 1"/>
    <geom name="wall_n" type="box" pos="2.75 5.3 1.3" size="2.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8029 0.79 0.7847 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.625 1.3" size="0.05 2.625 1.3" contype="0" conaffinity="1" rgba="0.8029 0.79 0.7847 1"/>
    <geom name="wall_e" type="box" pos="5.55 2.625 1.3" size="0.05 2.625 1.3" contype="0" conaffinity="1" rgba="0.8029 0.79 0.7847 1"/>
    <geom name="ceiling" type="box" pos="2.75 2.625 2.65" size="2.85 2.725 0.05" group="1" rgba="0.843 0.8295 0.824 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.2 1.074 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.8595 1.024 0.3" rgba="0.8934 0.781 0.9768 1"/>
      <geom name="ent00_v1" type="box" pos="0 -1.024 0.5" size="0.8595 0.05 0.5" rgba="0.7147 0.6248 0.7814 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.8595 1.074 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="3.1 4.9375 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.625 0.3125 0.025" rgba="0.4662 0.4451 0.2841 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.375 0.1875 0.35" rgba="0.373 0.3561 0.2273 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.625 0.3125 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="5.2805 1.35 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.483 0.2195 0.43" rgba="0.433 0.326 0.1104 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.483 0.2195 0.02" rgba="0.3464 0.2608 0.0883 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.483 0.2195 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="5.2715 0.55 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2285 0.2285 0.025" rgba="0.6648 0.4539 0.2993 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1371 0.1371 0.275" rgba="0.5318 0.3631 0.2395 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2285 0.2285 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="5.326 2.55 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.174 0.174 0.26" rgba="0.3796 0.4089 0.3402 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1566 0.1566 0.015" rgba="0.3037 0.3271 0.2721 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.174 0.174 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="1.75 5.021 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.214 0.275" size="0.229 0.015 0.275" rgba="0.3753 0.3107 0.3414 1"/>
      <geom name="ent10_left" type="box" pos="-0.214 0 0.275" size="0.015 0.229 0.275" rgba="0.3753 0.3107 0.3414 1"/>
      <geom name="ent10_right" type="box" pos="0.214 0 0.275" size="0.015 0.229 0.275" rgba="0.3753 0.3107 0.3414 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.535" size="0.199 0.199 0.015" rgba="0.3753 0.3107 0.3414 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.199 0.199 0.015" rgba="0.3753 0.3107 0.3414 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.275" size="0.229 0.229 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.229 0.229 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.37" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.229 0.015 0.275" size="0.229 0.015 0.275" rgba="0.319 0.2641 0.2902 1" mass="1"/>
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
    <body name="ent13" pos="3.6 0.264 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.249 0.35" size="0.2905 0.015 0.35" rgba="0.596 0.4595 0.2461 1"/>
      <geom name="ent13_left" type="box" pos="-0.2755 0 0.35" size="0.015 0.264 0.35" rgba="0.596 0.4595 0.2461 1"/>
      <geom name="ent13_right" type="box" pos="0.2755 0 0.35" size="0.015 0.264 0.35" rgba="0.596 0.4595 0.2461 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2605 0.234 0.015" rgba="0.596 0.4595 0.2461 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2605 0.234 0.015" rgba="0.596 0.4595 0.2461 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2905 0.264 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.279 0.35" size="0.2905 0.015 0.35" rgba="0.5066 0.3906 0.2092 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2305 0.234 0.015" rgba="0.4172 0.3216 0.1723 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="3.5167 5.0938 0.977" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.111 0.111 0.227" rgba="0.8336 0.9042 0.6323 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.111 0.111 0.227" rgba="0.8336 0.9042 0.6323 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.5167 4.7812 0.772" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1205 0.0875 0.022" rgba="0.5456 0.2029 0.1773 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1205 0.0875 0.022" rgba="0.5456 0.2029 0.1773 1"/>
    </body>
    <body name="ent17" mocap="true" pos="3.1 4.7812 0.758" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0435 0.082 0.008" rgba="0.1221 0.122 0.0566 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0435 0.082 0.008" rgba="0.1221 0.122 0.0566 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.6833 5.0938 0.802" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.047 0.047 0.052" rgba="0.8246 0.9542 0.8746 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.047 0.047 0.052" rgba="0.8246 0.9542 0.8746 1"/>
    </body>
    <body name="ent19" mocap="true" pos="5.3903 1.672 0.9505" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0605 0.0355 0.0505" rgba="0.8055 0.2877 0.2089 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0605 0.0355 0.0505" rgba="0.8055 0.2877 0.2089 1"/>
    </body>
    <body name="ent20" mocap="true" pos="2.6833 4.7812 0.755" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.0815 0.005 0.005" rgba="0.9432 0.868 0.1669 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.0815 0.005 0.005" rgba="0.9432 0.868 0.1669 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.7152 0.42 0.095" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0605 0.0605 0.005" rgba="0.7846 0.8692 0.8437 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0605 0.0605 0.005" rgba="0.7846 0.8692 0.8437 1"/>
    </body>
    <body name="ent22" mocap="true" pos="1.7703 1.8067 0.608" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.043 0.081 0.008" rgba="0.0439 0.1246 0.1072 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.043 0.081 0.008" rgba="0.0439 0.1246 0.1072 1"/>
    </body>
    <body name="ent23" mocap="true" pos="5.1573 0.55 0.6045" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.0395 0.0255 0.0045" rgba="0.227 0.5614 0.8711 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.0395 0.0255 0.0045" rgba="0.227 0.5614 0.8711 1"/>
    </body>
    <body name="ent24" mocap="true" pos="5.3857 0.3977 0.6545" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0495 0.0495 0.0545" rgba="0.8454 0.9723 0.8212 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0495 0.0495 0.0545" rgba="0.8454 0.9723 0.8212 1"/>
    </body>
    <body name="ent25" mocap="true" pos="1.7703 0.4413 0.608" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0415 0.0775 0.008" rgba="0.1341 0.083 0.1769 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0415 0.0775 0.008" rgba="0.1341 0.083 0.1769 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.1 5.0938 0.755" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.087 0.005 0.005" rgba="0.9212 0.7525 0.1309 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.087 0.005 0.005" rgba="0.9212 0.7525 0.1309 1"/>
    </body>
    <body name="ent27" mocap="true" pos="5.3903 1.028 0.932" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0825 0.0825 0.032" rgba="0.2427 0.5729 0.8939 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0825 0.0825 0.032" rgba="0.2427 0.5729 0.8939 1"/>
    </body>
    <body name="ent28" mocap="true" pos="1.7703 1.124 0.6145" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.1645 0.116 0.0145" rgba="0.2772 0.3632 0.4374 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.1645 0.116 0.0145" rgba="0.2772 0.3632 0.4374 1"/>
    </body>
    <body name="ent29" mocap="true" pos="5.3857 0.55 0.6555" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0505 0.0505 0.0555" rgba="0.8685 0.8684 0.8659 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0505 0.0505 0.0555" rgba="0.8685 0.8684 0.8659 1"/>
    </body>
    <body name="ent30" mocap="true" pos="5.1707 1.028 0.938" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.097 0.097 0.038" rgba="0.2663 0.4803 0.9057 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.097 0.097 0.038" rgba="0.2663 0.4803 0.9057 1"/>
    </body>
    <body name="ent31" mocap="true" pos="5.1707 1.672 0.9505" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.0605 0.0355 0.0505" rgba="0.7449 0.3356 0.1373 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.0605 0.0355 0.0505" rgba="0.7449 0.3356 0.1373 1"/>
    </body>
    <body name="ent32" mocap="true" pos="5.1707 1.35 0.947" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.0565 0.033 0.047" rgba="0.8756 0.2412 0.2166 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.0565 0.033 0.047" rgba="0.8756 0.2412 0.2166 1"/>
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
    <text name="lacma.room_type" data="bedroom"/>
    <text name="lacma.seed" data="36"/>
    <text name="lacma.size" data="5.5 5.25"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent10" data="Safe"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent01 spot=4"/>
    <text name="lacma.ent16" data="Book on=ent01 spot=1"/>
    <text name="lacma.ent17" data="CellPhone on=ent01 spot=0"/>
    <text name="lacma.ent18" data="Mug on=ent01 spot=5"/>
    <text name="lacma.ent19" data="AlarmClock on=ent02 spot=5"/>
    <text name="lacma.ent20" data="Pencil on=ent01 spot=2"/>
    <text name="lacma.ent21" data="CD on=ent13 spot=1"/>
    <text name="lacma.ent22" data="CellPhone on=ent00 spot=0"/>
    <text name="lacma.ent23" data="CreditCard on=ent03 spot=0"/>
    <text name="lacma.ent24" data="Mug on=ent03 spot=4"/>
    <text name="lacma.ent25" data="CellPhone on=ent00 spot=4"/>
    <text name="lacma.ent26" data="Pencil on=ent01 spot=3"/>
    <text name="lacma.ent27" data="Bowl on=ent02 spot=4"/>
    <text name="lacma.ent28" data="Laptop on=ent00 spot=2"/>
    <text name="lacma.ent29" data="Mug on=ent03 spot=3"/>
    <text name="lacma.ent30" data="Bowl on=ent02 spot=1"/>
    <text name="lacma.ent31" data="AlarmClock on=ent02 spot=2"/>
    <text name="lacma.ent32" data="AlarmClock on=ent02 spot=0"/>
  </custom>
  <keyframe>
    <key name="start" qpos="4 3.25 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
