<mujoco model="living_room_027">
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
    <light name="sun" directional="true" pos="3.625 2.875 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.625 2.875 0" size="0 0 0.05" rgba="0.6002 0.4519 0.2483 1"/>
    <geom name="wall_s" type="box" pos="3.625 -0.05 1.3" size="3.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.904 0.8865 0.7505 1"/>
    <geom name="wall_n" type="box" pos="3.625 5.8 1.3" size="3.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.904 0.8865 0.7505 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.875 1.3" size="0.05 2.875 1.3" contype="0" conaffinity="1" rgba="0.904 0.8865 0.7505 1"/>
    <geom name="wall_e" type="box" pos="7.3 2.875 1.3" size="0.05 2.875 1.3" contype="0" conaffinity="1" rgba="0.904 0.8865 0.7505 1"/>
    <geom name="ceiling" type="box" pos="3.625 2.875 2.65" size="3.725 2.975 0.05" group="1" rgba="0.9492 0.9308 0.788 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.65 5.3205 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="0.954 0.3295 0.225" rgba="0.3676 0.4709 0.5762 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.3295 0.4" size="0.954 0.1 0.4" rgba="0.2941 0.3767 0.461 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="0.954 0.4295 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="3.45 0.25 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.778 0.25 0.255" rgba="0.2683 0.1976 0.3579 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.778 0.25 0.02" rgba="0.2146 0.1581 0.2863 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.778 0.25 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="4.75 3.1 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.548 0.329 0.025" rgba="0.3881 0.2351 0.2027 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.3288 0.1974 0.2" rgba="0.3104 0.1881 0.1622 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.548 0.329 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="6.993 2.45 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.257 0.257 0.025" rgba="0.5408 0.4642 0.3145 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1542 0.1542 0.275" rgba="0.4326 0.3714 0.2516 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.257 0.257 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.469 3.7 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0.1 0.225" size="0.469 0.369 0.225" rgba="0.5812 0.2694 0.272 1"/>
      <geom name="ent04_v1" type="box" pos="0 -0.369 0.4" size="0.469 0.1 0.4" rgba="0.465 0.2155 0.2176 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.4" size="0.469 0.469 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="7.0715 4.85 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.58" size="0.4595 0.1785 0.58" rgba="0.702 0.5433 0.4601 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.18" size="0.4595 0.1785 0.02" rgba="0.5616 0.4346 0.3681 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.6" size="0.4595 0.1785 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="4.6 0.1905 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.26" size="0.1905 0.1905 0.26" rgba="0.2622 0.3011 0.2303 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.535" size="0.1715 0.1715 0.015" rgba="0.2097 0.2409 0.1842 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.275" size="0.1905 0.1905 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="6.984 0.7 0" euler="0 0 1.5708">
      <geom name="ent07_v0" type="box" pos="0 0 0.575" size="0.266 0.266 0.025" rgba="0.5229 0.4299 0.2208 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.275" size="0.1596 0.1596 0.275" rgba="0.4183 0.344 0.1766 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.3" size="0.266 0.266 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent08" pos="3.05 1.95 0" euler="0 0 1.5708">
      <geom name="ent08_v0" type="box" pos="0 0 0.19" size="0.256 0.256 0.19" rgba="0.5609 0.3439 0.4957 1"/>
      <geom name="ent08_v1" type="box" pos="0 0 0.4" size="0.256 0.256 0.02" rgba="0.4487 0.2751 0.3965 1"/>
      <geom name="ent08_col" type="box" pos="0 0 0.21" size="0.256 0.256 0.21" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent09" pos="0 0 -50" euler="0 0 0">
      <geom name="ent09_v0" type="box" pos="0 0 0.13" size="0.15 0.15 0.13" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent09_v1" type="box" pos="0 0 0.28" size="0.15 0.15 0.02" rgba="0.4 0.4 0.4 1"/>
      <geom name="ent09_col" type="box" pos="0 0 0.15" size="0.15 0.15 0.15" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent10" pos="0.2175 2.15 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.2025 0.425" size="0.261 0.015 0.425" rgba="0.5639 0.4789 0.339 1"/>
      <geom name="ent10_left" type="box" pos="-0.246 0 0.425" size="0.015 0.2175 0.425" rgba="0.5639 0.4789 0.339 1"/>
      <geom name="ent10_right" type="box" pos="0.246 0 0.425" size="0.015 0.2175 0.425" rgba="0.5639 0.4789 0.339 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.231 0.1875 0.015" rgba="0.5639 0.4789 0.339 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.231 0.1875 0.015" rgba="0.5639 0.4789 0.339 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.261 0.2175 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.261 0.2175 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.78" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.261 0.015 0.425" size="0.261 0.015 0.425" rgba="0.4793 0.407 0.2881 1" mass="1"/>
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
    <body name="ent13" pos="7.032 3.4 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.203 0.35" size="0.24 0.015 0.35" rgba="0.4931 0.3907 0.3031 1"/>
      <geom name="ent13_left" type="box" pos="-0.225 0 0.35" size="0.015 0.218 0.35" rgba="0.4931 0.3907 0.3031 1"/>
      <geom name="ent13_right" type="box" pos="0.225 0 0.35" size="0.015 0.218 0.35" rgba="0.4931 0.3907 0.3031 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.21 0.188 0.015" rgba="0.4931 0.3907 0.3031 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.21 0.188 0.015" rgba="0.4931 0.3907 0.3031 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.24 0.218 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.233 0.35" size="0.24 0.015 0.35" rgba="0.4191 0.3321 0.2576 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.18 0.188 0.015" rgba="0.3452 0.2735 0.2122 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.239 5.511 0.773" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.169 0.169 0.773" rgba="0.7912 0.8403 0.6373 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.169 0.169 0.773" rgba="0.7912 0.8403 0.6373 1"/>
    </body>
    <body name="ent16" mocap="true" pos="5.1153 2.9355 0.5785" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.18 0.154 0.1285" rgba="0.7163 0.5642 0.3957 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.18 0.154 0.1285" rgba="0.7163 0.5642 0.3957 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.65 5.0557 0.4625" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.025 0.0905 0.0125" rgba="0.1602 0.1519 0.0838 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.025 0.0905 0.0125" rgba="0.1602 0.1519 0.0838 1"/>
    </body>
    <body name="ent18" mocap="true" pos="6.8217 2.3215 0.61" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.035 0.02 0.01" rgba="0.8803 0.7161 0.3723 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.035 0.02 0.01" rgba="0.8803 0.7161 0.3723 1"/>
    </body>
    <body name="ent19" mocap="true" pos="6.9823 5.1563 1.205" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.043 0.0275 0.005" rgba="0.2429 0.512 0.7664 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.043 0.0275 0.005" rgba="0.2429 0.512 0.7664 1"/>
    </body>
    <body name="ent20" mocap="true" pos="2.8017 0.25 0.6975" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.074 0.074 0.1475" rgba="0.3564 0.6655 0.6294 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.074 0.074 0.1475" rgba="0.3564 0.6655 0.6294 1"/>
    </body>
    <body name="ent21" mocap="true" pos="7.1643 2.5785 0.608" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0265 0.0265 0.008" rgba="0.7628 0.6634 0.1379 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0265 0.0265 0.008" rgba="0.7628 0.6634 0.1379 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.286 5.0557 0.46" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.1475 0.098 0.01" rgba="0.8165 0.8881 0.7407 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.1475 0.098 0.01" rgba="0.8165 0.8881 0.7407 1"/>
    </body>
    <body name="ent23" mocap="true" pos="4.75 3.2645 0.577" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.061 0.061 0.127" rgba="0.8101 0.7773 0.6368 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.061 0.061 0.127" rgba="0.8101 0.7773 0.6368 1"/>
    </body>
    <body name="ent24" mocap="true" pos="6.8067 0.567 0.6095" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.033 0.019 0.0095" rgba="0.867 0.8016 0.251 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.033 0.019 0.0095" rgba="0.867 0.8016 0.251 1"/>
    </body>
    <body name="ent25" mocap="true" pos="4.75 2.9355 0.4605" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.16 0.107 0.0105" rgba="0.8602 0.9261 0.8888 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.16 0.107 0.0105" rgba="0.8602 0.9261 0.8888 1"/>
    </body>
    <body name="ent26" mocap="true" pos="7.1607 4.85 1.25" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.0455 0.0455 0.05" rgba="0.9548 0.8273 0.9275 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.0455 0.0455 0.05" rgba="0.9548 0.8273 0.9275 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.3113 2.15 0.064" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0875 0.0875 0.034" rgba="0.2775 0.494 0.8722 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0875 0.0875 0.034" rgba="0.2775 0.494 0.8722 1"/>
    </body>
    <body name="ent28" mocap="true" pos="6.8067 0.833 0.6495" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.045 0.045 0.0495" rgba="0.8721 0.9145 0.8181 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.045 0.045 0.0495" rgba="0.8721 0.9145 0.8181 1"/>
    </body>
    <body name="ent29" mocap="true" pos="6.984 0.567 0.6685" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.034 0.034 0.0685" rgba="0.98 0.9477 0.7131 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.034 0.034 0.0685" rgba="0.98 0.9477 0.7131 1"/>
    </body>
    <body name="ent30" mocap="true" pos="6.9823 4.85 1.205" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0825 0.005 0.005" rgba="0.9737 0.855 0.1578 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0825 0.005 0.005" rgba="0.9737 0.855 0.1578 1"/>
    </body>
    <body name="ent31" mocap="true" pos="7.1613 0.833 0.607" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.0235 0.0235 0.007" rgba="0.6224 0.6697 0.1617 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.0235 0.0235 0.007" rgba="0.6224 0.6697 0.1617 1"/>
    </body>
    <body name="ent32" mocap="true" pos="6.993 2.5785 0.652" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.1045 0.0625 0.052" rgba="0.62 0.7873 0.8507 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.1045 0.0625 0.052" rgba="0.62 0.7873 0.8507 1"/>
    </body>
    <body name="ent33" mocap="true" pos="7.1613 0.567 0.618" euler="0 0 1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.0995 0.0725 0.018" rgba="0.63 0.1272 0.2303 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.0995 0.0725 0.018" rgba="0.63 0.1272 0.2303 1"/>
    </body>
    <body name="ent34" mocap="true" pos="2.014 5.0557 0.574" euler="0 0 3.1416">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.174 0.149 0.124" rgba="0.703 0.5695 0.3293 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.174 0.149 0.124" rgba="0.703 0.5695 0.3293 1"/>
    </body>
    <body name="ent35" mocap="true" pos="5.1153 3.2645 0.501" euler="0 0 0">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.0465 0.0465 0.051" rgba="0.9107 0.9785 0.7862 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.0465 0.0465 0.051" rgba="0.9107 0.9785 0.7862 1"/>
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
    <text name="lacma.seed" data="27"/>
    <text name="lacma.size" data="7.25 5.75"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="ArmChair"/>
    <text name="lacma.ent05" data="Shelf"/>
    <text name="lacma.ent06" data="GarbageCan"/>
    <text name="lacma.ent07" data="SideTable"/>
    <text name="lacma.ent08" data="Ottoman"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent02 spot=5"/>
    <text name="lacma.ent17" data="RemoteControl on=ent00 spot=0"/>
    <text name="lacma.ent18" data="KeyChain on=ent03 spot=0"/>
    <text name="lacma.ent19" data="CreditCard on=ent05 spot=2"/>
    <text name="lacma.ent20" data="Vase on=ent01 spot=4"/>
    <text name="lacma.ent21" data="Watch on=ent03 spot=5"/>
    <text name="lacma.ent22" data="Newspaper on=ent00 spot=1"/>
    <text name="lacma.ent23" data="Statue on=ent02 spot=0"/>
    <text name="lacma.ent24" data="KeyChain on=ent07 spot=0"/>
    <text name="lacma.ent25" data="Newspaper on=ent02 spot=3"/>
    <text name="lacma.ent26" data="Mug on=ent05 spot=3"/>
    <text name="lacma.ent27" data="Bowl on=ent10 spot=0"/>
    <text name="lacma.ent28" data="Mug on=ent07 spot=1"/>
    <text name="lacma.ent29" data="Candle on=ent07 spot=2"/>
    <text name="lacma.ent30" data="Pencil on=ent05 spot=0"/>
    <text name="lacma.ent31" data="Watch on=ent07 spot=5"/>
    <text name="lacma.ent32" data="TissueBox on=ent03 spot=3"/>
    <text name="lacma.ent33" data="Book on=ent07 spot=4"/>
    <text name="lacma.ent34" data="Box on=ent00 spot=2"/>
    <text name="lacma.ent35" data="Mug on=ent02 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="4.25 5.5 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
