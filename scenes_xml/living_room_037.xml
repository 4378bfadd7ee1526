<mujoco model="living_room_037">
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
    <light name="sun" directional="true" pos="3.625 3.125 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.625 3.125 0" size="0 0 0.05" rgba="0.6019 0.3838 0.3582 1"/>
    <geom name="wall_s" type="box" pos="3.625 -0.05 1.3" size="3.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8645 0.8846 0.8438 1"/>
    <geom name="wall_n" type="box" pos="3.625 6.3 1.3" size="3.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8645 0.8846 0.8438 1"/>
    <geom name="wall_w" type="box" pos="-0.05 3.125 1.3" size="0.05 3.125 1.3" contype="0" conaffinity="1" rgba="0.8645 0.8846 0.8438 1"/>
    <geom name="wall_e" type="box" pos="7.3 3.125 1.3" size="0.05 3.125 1.3" contype="0" conaffinity="1" rgba="0.8645 0.8846 0.8438 1"/>
    <geom name="ceiling" type="box" pos="3.625 3.125 2.65" size="3.725 3.225 0.05" group="1" rgba="0.9078 0.9288 0.886 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.411 2.65 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="0.914 0.311 0.225" rgba="0.2526 0.4575 0.5937 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.311 0.4" size="0.914 0.1 0.4" rgba="0.2021 0.366 0.475 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="0.914 0.411 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="7.05 5.45 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.623 0.2 0.255" rgba="0.3068 0.2703 0.3139 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.623 0.2 0.02" rgba="0.2455 0.2163 0.2511 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.623 0.2 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="4.15 4.4 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.5345 0.3205 0.025" rgba="0.4729 0.2327 0.2387 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.3207 0.1923 0.2" rgba="0.3784 0.1862 0.1909 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.5345 0.3205 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="6.99 3.05 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.26 0.26 0.025" rgba="0.6323 0.4047 0.2767 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.156 0.156 0.275" rgba="0.5058 0.3238 0.2213 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.26 0.26 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="7.056 1.1 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.499 0.194 0.58" rgba="0.7029 0.5756 0.3744 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.499 0.194 0.02" rgba="0.5623 0.4605 0.2995 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.499 0.194 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.65 6.074 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.176 0.176 0.26" rgba="0.2246 0.3189 0.2244 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1584 0.1584 0.015" rgba="0.1797 0.2551 0.1795 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.176 0.176 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="3.35 0.2205 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.575" size="0.2205 0.2205 0.025" rgba="0.529 0.4608 0.3075 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.275" size="0.1323 0.1323 0.275" rgba="0.4232 0.3686 0.246 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.3" size="0.2205 0.2205 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3.05 5.9935 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.2415 0.425" size="0.3075 0.015 0.425" rgba="0.6054 0.5044 0.328 1"/>
      <geom name="ent10_left" type="box" pos="-0.2925 0 0.425" size="0.015 0.2565 0.425" rgba="0.6054 0.5044 0.328 1"/>
      <geom name="ent10_right" type="box" pos="0.2925 0 0.425" size="0.015 0.2565 0.425" rgba="0.6054 0.5044 0.328 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2775 0.2265 0.015" rgba="0.6054 0.5044 0.328 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2775 0.2265 0.015" rgba="0.6054 0.5044 0.328 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.3075 0.2565 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3075 0.2565 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3075 0.015 0.425" size="0.3075 0.015 0.425" rgba="0.5146 0.4288 0.2788 1"/>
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
    <body name="ent13" pos="0.2835 5.25 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2685 0.35" size="0.312 0.015 0.35" rgba="0.6034 0.3558 0.2583 1"/>
      <geom name="ent13_left" type="box" pos="-0.297 0 0.35" size="0.015 0.2835 0.35" rgba="0.6034 0.3558 0.2583 1"/>
      <geom name="ent13_right" type="box" pos="0.297 0 0.35" size="0.015 0.2835 0.35" rgba="0.6034 0.3558 0.2583 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.282 0.2535 0.015" rgba="0.6034 0.3558 0.2583 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.282 0.2535 0.015" rgba="0.6034 0.3558 0.2583 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.312 0.2835 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2985 0.35" size="0.312 0.015 0.35" rgba="0.5129 0.3024 0.2196 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.252 0.2535 0.015" rgba="0.4224 0.249 0.1808 1"/>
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
    <body name="ent15" mocap="true" pos="0.2505 0.2505 0.8265" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1805 0.1805 0.8265" rgba="0.9166 0.7222 0.6792 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1805 0.1805 0.8265" rgba="0.9166 0.7222 0.6792 1"/>
    </body>
    <body name="ent16" mocap="true" pos="4.15 4.6005 0.577" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.178 0.1525 0.127" rgba="0.8197 0.5684 0.3825 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.178 0.1525 0.127" rgba="0.8197 0.5684 0.3825 1"/>
    </body>
    <body name="ent17" mocap="true" pos="7.13 5.953 0.562" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.024 0.0865 0.012" rgba="0.1233 0.0574 0.1253 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.024 0.0865 0.012" rgba="0.1233 0.0574 0.1253 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.2495 0.12 0.61" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0345 0.0195 0.01" rgba="0.7774 0.7589 0.361 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0345 0.0195 0.01" rgba="0.7774 0.7589 0.361 1"/>
    </body>
    <body name="ent19" mocap="true" pos="4.5645 4.6005 0.4545" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.04 0.026 0.0045" rgba="0.2654 0.44 0.8788 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.04 0.026 0.0045" rgba="0.2654 0.44 0.8788 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.7355 4.6005 0.5945" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0725 0.0725 0.1445" rgba="0.2439 0.5794 0.6371 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0725 0.0725 0.1445" rgba="0.2439 0.5794 0.6371 1"/>
    </body>
    <body name="ent21" mocap="true" pos="6.85 2.91 0.739" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0695 0.0695 0.139" rgba="0.2431 0.6303 0.5351 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0695 0.0695 0.139" rgba="0.2431 0.6303 0.5351 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.7355 4.1995 0.509" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.054 0.054 0.059" rgba="0.9731 0.837 0.9222 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.054 0.054 0.059" rgba="0.9731 0.837 0.9222 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.35 0.321 0.747" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0735 0.0735 0.147" rgba="0.2645 0.613 0.5373 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0735 0.0735 0.147" rgba="0.2645 0.613 0.5373 1"/>
    </body>
    <body name="ent24" mocap="true" pos="4.5645 4.1995 0.4655" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.173 0.122 0.0155" rgba="0.3606 0.3802 0.3537 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.173 0.122 0.0155" rgba="0.3606 0.3802 0.3537 1"/>
    </body>
    <body name="ent25" mocap="true" pos="4.15 4.1995 0.5105" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.055 0.055 0.0605" rgba="0.9769 0.8996 0.8587 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.055 0.055 0.0605" rgba="0.9769 0.8996 0.8587 1"/>
    </body>
    <body name="ent26" mocap="true" pos="7.13 1.1 1.2055" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.0465 0.03 0.0055" rgba="0.1363 0.4692 0.7422 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.0465 0.03 0.0055" rgba="0.1363 0.4692 0.7422 1"/>
    </body>
    <body name="ent27" mocap="true" pos="6.97 4.947 0.555" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.042 0.027 0.005" rgba="0.2665 0.5477 0.826 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.042 0.027 0.005" rgba="0.2665 0.5477 0.826 1"/>
    </body>
    <body name="ent28" mocap="true" pos="7.13 3.19 0.649" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0985 0.059 0.049" rgba="0.6239 0.7674 0.7924 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0985 0.059 0.049" rgba="0.6239 0.7674 0.7924 1"/>
    </body>
    <body name="ent29" mocap="true" pos="6.982 0.721 1.2055" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.07 0.0055 0.0055" rgba="0.1209 0.218 0.702 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.07 0.0055 0.0055" rgba="0.1209 0.218 0.702 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.2495 0.321 0.733" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.064 0.064 0.133" rgba="0.7429 0.7553 0.5976 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.064 0.064 0.133" rgba="0.7429 0.7553 0.5976 1"/>
    </body>
    <body name="ent31" mocap="true" pos="3.4505 0.321 0.6065" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.079 0.0065 0.0065" rgba="0.0366 0.2236 0.6782 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.079 0.0065 0.0065" rgba="0.0366 0.2236 0.6782 1"/>
    </body>
    <body name="ent32" mocap="true" pos="6.97 5.953 0.702" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.076 0.076 0.152" rgba="0.3579 0.6036 0.6103 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.076 0.076 0.152" rgba="0.3579 0.6036 0.6103 1"/>
    </body>
    <body name="ent33" mocap="true" pos="0.22 2.65 0.51" euler="0 0 -1.5708">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.2255 0.1755 0.06" rgba="0.9377 0.7857 0.5818 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.2255 0.1755 0.06" rgba="0.9377 0.7857 0.5818 1"/>
    </body>
    <body name="ent34" mocap="true" pos="6.982 1.1 1.25" euler="0 0 1.5708">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.0455 0.0455 0.05" rgba="0.9256 0.8693 0.9043 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.0455 0.0455 0.05" rgba="0.9256 0.8693 0.9043 1"/>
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
    <text name="lacma.seed" data="37"/>
    <text name="lacma.size" data="7.25 6.25"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="SideTable"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent02 spot=0"/>
    <text name="lacma.ent17" data="RemoteControl on=ent01 spot=5"/>
    <text name="lacma.ent18" data="KeyChain on=ent06 spot=4"/>
    <text name="lacma.ent19" data="CreditCard on=ent02 spot=2"/>
    <text name="lacma.ent20" data="Vase on=ent02 spot=1"/>
    <text name="lacma.ent21" data="Vase on=ent03 spot=1"/>
    <text name="lacma.ent22" data="Mug on=ent02 spot=4"/>
    <text name="lacma.ent23" data="Vase on=ent06 spot=0"/>
    <text name="lacma.ent24" data="Laptop on=ent02 spot=5"/>
    <text name="lacma.ent25" data="Mug on=ent02 spot=3"/>
    <text name="lacma.ent26" data="CreditCard on=ent04 spot=3"/>
    <text name="lacma.ent27" data="CreditCard on=ent01 spot=1"/>
    <text name="lacma.ent28" data="TissueBox on=ent03 spot=5"/>
    <text name="lacma.ent29" data="Pen on=ent04 spot=1"/>
    <text name="lacma.ent30" data="Statue on=ent06 spot=1"/>
    <text name="lacma.ent31" data="Pen on=ent06 spot=2"/>
    <text name="lacma.ent32" data="Vase on=ent01 spot=2"/>
    <text name="lacma.ent33" data="Pillow on=ent00 spot=3"/>
    <text name="lacma.ent34" data="Mug on=ent04 spot=0"/>
  </custom>
  <keyframe>
    <key name="start" qpos="3.75 2.25 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
