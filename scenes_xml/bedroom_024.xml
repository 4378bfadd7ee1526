<mujoco model="bedroom_024">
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
    <light name="sun" directional="true" pos="2.5 2.875 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.5 2.875 0" size="0 0 0.05" rgba="0.5647 0.4574 0.4081 1"/>
    <geom name="wall_s" type="box" pos="2.5 -0.05 1.3" size="2.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8465 0.7979 0.7923 1"/>
    <geom name="wall_n" type="box" pos="2.5 5.8 1.3" size="2.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8465 0.7979 0.7923 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.875 1.3" size="0.05 2.875 1.3" contype="0" conaffinity="1" rgba="0.8465 0.7979 0.7923 1"/>
    <geom name="wall_e" type="box" pos="5.05 2.875 1.3" size="0.05 2.875 1.3" contype="0" conaffinity="1" rgba="0.8465 0.7979 0.7923 1"/>
    <geom name="ceiling" type="box" pos="2.5 2.875 2.65" size="2.6 2.975 0.05" group="1" rgba="0.8888 0.8378 0.8319 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.9035 3.8 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.877 1.0465 0.3" rgba="0.784 0.9238 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -1.0465 0.5" size="0.877 0.05 0.5" rgba="0.6272 0.739 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.877 1.0965 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="3.7 0.3615 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.723 0.3615 0.025" rgba="0.5183 0.3405 0.3182 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.4338 0.2169 0.35" rgba="0.4147 0.2724 0.2545 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.723 0.3615 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.2865 4.75 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.63 0.2865 0.43" rgba="0.4455 0.305 0.2292 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.63 0.2865 0.02" rgba="0.3564 0.244 0.1834 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.63 0.2865 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="4.7405 2.6 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2595 0.2595 0.025" rgba="0.6254 0.4179 0.2216 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1557 0.1557 0.275" rgba="0.5003 0.3344 0.1773 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2595 0.2595 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.55 5.5895 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.413 0.1605 0.58" rgba="0.6557 0.5389 0.4482 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.413 0.1605 0.02" rgba="0.5246 0.4311 0.3586 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.413 0.1605 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="4.55 5.592 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.158 0.158 0.26" rgba="0.3732 0.3533 0.3428 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1422 0.1422 0.015" rgba="0.2986 0.2826 0.2742 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.158 0.158 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="3.45 5.504 0" euler="0 0 3.1416">
      <geom name="ent06_v0" type="box" pos="0 0 0.575" size="0.246 0.246 0.025" rgba="0.6504 0.4556 0.3331 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.275" size="0.1476 0.1476 0.275" rgba="0.5203 0.3645 0.2665 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.3" size="0.246 0.246 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="4 5.501 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.234 0.275" size="0.249 0.015 0.275" rgba="0.3357 0.3257 0.4437 1"/>
      <geom name="ent10_left" type="box" pos="-0.234 0 0.275" size="0.015 0.249 0.275" rgba="0.3357 0.3257 0.4437 1"/>
      <geom name="ent10_right" type="box" pos="0.234 0 0.275" size="0.015 0.249 0.275" rgba="0.3357 0.3257 0.4437 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.535" size="0.219 0.219 0.015" rgba="0.3357 0.3257 0.4437 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.219 0.219 0.015" rgba="0.3357 0.3257 0.4437 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.275" size="0.249 0.249 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.249 0.249 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.62" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.249 0.015 0.275" size="0.249 0.015 0.275" rgba="0.2854 0.2768 0.3772 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="4.787 1.5 0" euler="0 0 1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.198 0.425" size="0.2555 0.015 0.425" rgba="0.5634 0.5517 0.3481 1"/>
      <geom name="ent11_left" type="box" pos="-0.2405 0 0.425" size="0.015 0.213 0.425" rgba="0.5634 0.5517 0.3481 1"/>
      <geom name="ent11_right" type="box" pos="0.2405 0 0.425" size="0.015 0.213 0.425" rgba="0.5634 0.5517 0.3481 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.835" size="0.2255 0.183 0.015" rgba="0.5634 0.5517 0.3481 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2255 0.183 0.015" rgba="0.5634 0.5517 0.3481 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.425" size="0.2555 0.213 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2555 0.213 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.7" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2555 0.015 0.425" size="0.2555 0.015 0.425" rgba="0.4789 0.469 0.2959 1" mass="1"/>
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
    <body name="ent13" pos="1.5 5.4885 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.2465 0.35" size="0.288 0.015 0.35" rgba="0.626 0.4116 0.3155 1"/>
      <geom name="ent13_left" type="box" pos="-0.273 0 0.35" size="0.015 0.2615 0.35" rgba="0.626 0.4116 0.3155 1"/>
      <geom name="ent13_right" type="box" pos="0.273 0 0.35" size="0.015 0.2615 0.35" rgba="0.626 0.4116 0.3155 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.258 0.2315 0.015" rgba="0.626 0.4116 0.3155 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.258 0.2315 0.015" rgba="0.626 0.4116 0.3155 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.288 0.2615 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2765 0.35" size="0.288 0.015 0.35" rgba="0.5321 0.3498 0.2682 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.228 0.2315 0.015" rgba="0.4382 0.2881 0.2209 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.1432 4.33 1.1095" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1025 0.1025 0.2095" rgba="0.9655 0.8995 0.5204 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1025 0.1025 0.2095" rgba="0.9655 0.8995 0.5204 1"/>
    </body>
    <body name="ent16" mocap="true" pos="4.6108 2.6 0.6195" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.107 0.078 0.0195" rgba="0.6131 0.1636 0.308 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.107 0.078 0.0195" rgba="0.6131 0.1636 0.308 1"/>
    </body>
    <body name="ent17" mocap="true" pos="4.6108 2.427 0.6075" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0395 0.0745 0.0075" rgba="0.0668 0.0285 0.0617 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0395 0.0745 0.0075" rgba="0.0668 0.0285 0.0617 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.2747 5.6698 1.2525" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.048 0.048 0.0525" rgba="0.8591 0.9024 0.8934 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.048 0.048 0.0525" rgba="0.8591 0.9024 0.8934 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.45 5.627 0.6505" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0605 0.035 0.0505" rgba="0.721 0.3446 0.1617 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0605 0.035 0.0505" rgba="0.721 0.3446 0.1617 1"/>
    </body>
    <body name="ent20" mocap="true" pos="2.2747 5.5092 1.205" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.087 0.005 0.005" rgba="0.8712 0.8217 0.1083 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.087 0.005 0.005" rgba="0.8712 0.8217 0.1083 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.8253 5.6698 1.205" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.059 0.059 0.005" rgba="0.8309 0.8636 0.9513 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.059 0.059 0.005" rgba="0.8309 0.8636 0.9513 1"/>
    </body>
    <body name="ent22" mocap="true" pos="4.8702 2.427 0.608" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.042 0.079 0.008" rgba="0.0767 0.0307 0.1083 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.042 0.079 0.008" rgba="0.0767 0.0307 0.1083 1"/>
    </body>
    <body name="ent23" mocap="true" pos="1.386 5.3342 0.0995" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.0325 0.0185 0.0095" rgba="0.9075 0.7272 0.2306 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.0325 0.0185 0.0095" rgba="0.9075 0.7272 0.2306 1"/>
    </body>
    <body name="ent24" mocap="true" pos="3.7 0.1808 0.872" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.171 0.1465 0.122" rgba="0.7665 0.6576 0.4187 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.171 0.1465 0.122" rgba="0.7665 0.6576 0.4187 1"/>
    </body>
    <body name="ent25" mocap="true" pos="4.182 0.5422 0.784" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0875 0.0875 0.034" rgba="0.3226 0.4738 0.8488 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0875 0.0875 0.034" rgba="0.3226 0.4738 0.8488 1"/>
    </body>
    <body name="ent26" mocap="true" pos="4.5512 4.2385 0.66" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.2245 0.1745 0.06" rgba="0.8621 0.8703 0.5984 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.2245 0.1745 0.06" rgba="0.8621 0.8703 0.5984 1"/>
    </body>
    <body name="ent27" mocap="true" pos="4.182 0.1808 0.7555" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.0905 0.0055 0.0055" rgba="0.98 0.7524 0.1388 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.0905 0.0055 0.0055" rgba="0.98 0.7524 0.1388 1"/>
    </body>
    <body name="ent28" mocap="true" pos="3.218 0.1808 0.755" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.083 0.005 0.005" rgba="0.9646 0.8349 0.1281 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.083 0.005 0.005" rgba="0.9646 0.8349 0.1281 1"/>
    </body>
    <body name="ent29" mocap="true" pos="3.614 5.381 0.718" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0565 0.0565 0.118" rgba="0.7248 0.6206 0.5817 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0565 0.0565 0.118" rgba="0.7248 0.6206 0.5817 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.7 0.5422 0.7545" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.0565 0.0565 0.0045" rgba="0.9273 0.9257 0.9357 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.0565 0.0565 0.0045" rgba="0.9273 0.9257 0.9357 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.4298 4.33 0.9515" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.062 0.036 0.0515" rgba="0.7903 0.2962 0.1385 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.062 0.036 0.0515" rgba="0.7903 0.2962 0.1385 1"/>
    </body>
    <body name="ent32" mocap="true" pos="4.5512 3.3615 0.616" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.179 0.1265 0.016" rgba="0.3147 0.3643 0.4104 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.179 0.1265 0.016" rgba="0.3147 0.3643 0.4104 1"/>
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
    <text name="lacma.seed" data="24"/>
    <text name="lacma.size" data="5 5.75"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="SideTable"/>
    <text name="lacma.ent10" data="Safe"/>
    <text name="lacma.ent11" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent02 spot=5"/>
    <text name="lacma.ent16" data="Book on=ent03 spot=0"/>
    <text name="lacma.ent17" data="CellPhone on=ent03 spot=1"/>
    <text name="lacma.ent18" data="Mug on=ent04 spot=5"/>
    <text name="lacma.ent19" data="AlarmClock on=ent06 spot=3"/>
    <text name="lacma.ent20" data="Pencil on=ent04 spot=2"/>
    <text name="lacma.ent21" data="CD on=ent04 spot=4"/>
    <text name="lacma.ent22" data="CellPhone on=ent03 spot=4"/>
    <text name="lacma.ent23" data="KeyChain on=ent13 spot=1"/>
    <text name="lacma.ent24" data="Box on=ent01 spot=3"/>
    <text name="lacma.ent25" data="Bowl on=ent01 spot=2"/>
    <text name="lacma.ent26" data="Pillow on=ent00 spot=5"/>
    <text name="lacma.ent27" data="Pencil on=ent01 spot=5"/>
    <text name="lacma.ent28" data="Pencil on=ent01 spot=4"/>
    <text name="lacma.ent29" data="Statue on=ent06 spot=1"/>
    <text name="lacma.ent30" data="CD on=ent01 spot=0"/>
    <text name="lacma.ent31" data="AlarmClock on=ent02 spot=2"/>
    <text name="lacma.ent32" data="Laptop on=ent00 spot=4"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.5 0.75 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
