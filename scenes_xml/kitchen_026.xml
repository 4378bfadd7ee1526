<mujoco model="kitchen_026">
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
    <light name="sun" directional="true" pos="2.375 2.375 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.375 2.375 0" size="0 0 0.05" rgba="0.6922 0.6338 0.5962 1"/>
    <geom name="wall_s" type="box" pos="2.375 -0.05 1.3" size="2.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.9111 0.8022 0.8086 1"/>
    <geom name="wall_n" type="box" pos="2.375 4.8 1.3" size="2.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.9111 0.8022 0.8086 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.375 1.3" size="0.05 2.375 1.3" contype="0" conaffinity="1" rgba="0.9111 0.8022 0.8086 1"/>
    <geom name="wall_e" type="box" pos="4.8 2.375 1.3" size="0.05 2.375 1.3" contype="0" conaffinity="1" rgba="0.9111 0.8022 0.8086 1"/>
    <geom name="ceiling" type="box" pos="2.375 2.375 2.65" size="2.475 2.475 0.05" group="1" rgba="0.9567 0.8423 0.849 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="4.411 2.5 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="0.704 0.339 0.44" rgba="0.7263 0.8089 0.6417 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="0.704 0.339 0.02" rgba="0.581 0.6472 0.5134 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="0.704 0.339 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.3335 1.5 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.484 0.3335 0.4" rgba="0.8299 0.8413 0.9746 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2735 0.46" size="0.484 0.06 0.46" rgba="0.6639 0.673 0.7797 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.484 0.3335 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.348 3.5 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.4495 0.348 0.45" rgba="0.2797 0.1736 0.2015 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.4195 0.318 0.01" rgba="0.2238 0.1389 0.1612 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.4495 0.348 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="1.35 0.2915 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.6335 0.2915 0.44" rgba="0.8574 0.7403 0.688 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.6335 0.2915 0.02" rgba="0.6859 0.5922 0.5504 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.6335 0.2915 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.65 2.5 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.6025 0.3875 0.025" rgba="0.629 0.4246 0.1847 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.3615 0.2325 0.355" rgba="0.5032 0.3397 0.1477 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.6025 0.3875 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="2.65 4.5615 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1885 0.1885 0.26" rgba="0.3105 0.2976 0.3023 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1696 0.1696 0.015" rgba="0.2484 0.2381 0.2419 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1885 0.1885 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="1.2 4.56 0" euler="0 0 3.1416">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.4885 0.19 0.58" rgba="0.7102 0.569 0.3845 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.4885 0.19 0.02" rgba="0.5681 0.4552 0.3076 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.4885 0.19 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="4.391 3.9 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.344 0.9" size="0.3985 0.015 0.9" rgba="0.8975 0.9598 0.9638 1"/>
      <geom name="ent10_left" type="box" pos="-0.3835 0 0.9" size="0.015 0.359 0.9" rgba="0.8975 0.9598 0.9638 1"/>
      <geom name="ent10_right" type="box" pos="0.3835 0 0.9" size="0.015 0.359 0.9" rgba="0.8975 0.9598 0.9638 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.3685 0.329 0.015" rgba="0.8975 0.9598 0.9638 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.3685 0.329 0.015" rgba="0.8975 0.9598 0.9638 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.3985 0.359 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3985 0.359 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="44.03" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3985 0.015 0.9" size="0.3985 0.015 0.9" rgba="0.7628 0.8158 0.8192 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="4.5535 2.914 0.92" euler="0 0 1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.1815 0.16" size="0.27 0.015 0.16" rgba="0.0825 0.1927 0.1806 1"/>
      <geom name="ent11_left" type="box" pos="-0.255 0 0.16" size="0.015 0.1965 0.16" rgba="0.0825 0.1927 0.1806 1"/>
      <geom name="ent11_right" type="box" pos="0.255 0 0.16" size="0.015 0.1965 0.16" rgba="0.0825 0.1927 0.1806 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.24 0.1665 0.015" rgba="0.0825 0.1927 0.1806 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.24 0.1665 0.015" rgba="0.0825 0.1927 0.1806 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.27 0.1965 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.27 0.1965 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.9" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.27 0.015 0.16" size="0.27 0.015 0.16" rgba="0.0701 0.1638 0.1535 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="4 0.2425 0" euler="0 0 0">
      <geom name="ent12_back" type="box" pos="0 -0.2275 0.425" size="0.291 0.015 0.425" rgba="0.5964 0.5141 0.3227 1"/>
      <geom name="ent12_left" type="box" pos="-0.276 0 0.425" size="0.015 0.2425 0.425" rgba="0.5964 0.5141 0.3227 1"/>
      <geom name="ent12_right" type="box" pos="0.276 0 0.425" size="0.015 0.2425 0.425" rgba="0.5964 0.5141 0.3227 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.261 0.2125 0.015" rgba="0.5964 0.5141 0.3227 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.261 0.2125 0.015" rgba="0.5964 0.5141 0.3227 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.291 0.2425 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.291 0.2425 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="42.2" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.291 0.015 0.425" size="0.291 0.015 0.425" rgba="0.507 0.437 0.2743 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="0.2735 2.6 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2585 0.35" size="0.301 0.015 0.35" rgba="0.488 0.4647 0.3029 1"/>
      <geom name="ent13_left" type="box" pos="-0.286 0 0.35" size="0.015 0.2735 0.35" rgba="0.488 0.4647 0.3029 1"/>
      <geom name="ent13_right" type="box" pos="0.286 0 0.35" size="0.015 0.2735 0.35" rgba="0.488 0.4647 0.3029 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.271 0.2435 0.015" rgba="0.488 0.4647 0.3029 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.271 0.2435 0.015" rgba="0.488 0.4647 0.3029 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.301 0.2735 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2885 0.35" size="0.301 0.015 0.35" rgba="0.4148 0.395 0.2574 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.241 0.2435 0.015" rgba="0.3416 0.3253 0.212 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.5303 1.1773 0.949" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0395 0.099 0.149" rgba="0.7047 0.8002 0.8705 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0395 0.099 0.149" rgba="0.7047 0.8002 0.8705 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.2 4.655 1.244" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.044 0.044 0.044" rgba="0.8405 0.0456 0.1642 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.044 0.044 0.044" rgba="0.8405 0.0456 0.1642 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.7723 0.4373 0.954" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.088 0.088 0.034" rgba="0.266 0.443 0.8128 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.088 0.088 0.034" rgba="0.266 0.443 0.8128 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.4563 2.9017 0.813" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0485 0.0485 0.053" rgba="0.8673 0.8797 0.9294 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0485 0.0485 0.053" rgba="0.8673 0.8797 0.9294 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.8437 2.0983 0.77" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.1485 0.02 0.01" rgba="0.7502 0.6566 0.7871 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.1485 0.02 0.01" rgba="0.7502 0.6566 0.7871 1"/>
    </body>
    <body name="ent20" mocap="true" pos="4.2415 2.5 0.954" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0485 0.034 0.034" rgba="0.5582 0.3951 0.2807 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0485 0.034 0.034" rgba="0.5582 0.3951 0.2807 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.4563 2.0983 0.7755" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.1285 0.1285 0.0155" rgba="0.9538 0.9796 0.9583 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.1285 0.1285 0.0155" rgba="0.9538 0.9796 0.9583 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.8437 2.5 0.79" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.025 0.025 0.03" rgba="0.9041 0.956 0.9293 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.025 0.025 0.03" rgba="0.9041 0.956 0.9293 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.8743 4.465 1.232" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0455 0.032 0.032" rgba="0.6162 0.389 0.2308 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0455 0.032 0.032" rgba="0.6162 0.389 0.2308 1"/>
    </body>
    <body name="ent24" mocap="true" pos="4.5805 2.0307 0.9305" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0925 0.0155 0.0105" rgba="0.7235 0.6863 0.8186 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0925 0.0155 0.0105" rgba="0.7235 0.6863 0.8186 1"/>
    </body>
    <body name="ent25" mocap="true" pos="1.2 4.465 1.211" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.163 0.0435 0.011" rgba="0.2034 0.1727 0.1304 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.163 0.0435 0.011" rgba="0.2034 0.1727 0.1304 1"/>
    </body>
    <body name="ent26" mocap="true" pos="1.7723 0.1457 0.93" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.1525 0.0405 0.01" rgba="0.1985 0.248 0.195 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.1525 0.0405 0.01" rgba="0.1985 0.248 0.195 1"/>
    </body>
    <body name="ent27" mocap="true" pos="4.2415 2.0307 0.93" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.088 0.0145 0.01" rgba="0.745 0.6402 0.7296 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.088 0.0145 0.01" rgba="0.745 0.6402 0.7296 1"/>
    </body>
    <body name="ent28" mocap="true" pos="1.5257 4.465 1.2375" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0535 0.0375 0.0375" rgba="0.6482 0.4708 0.2922 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0535 0.0375 0.0375" rgba="0.6482 0.4708 0.2922 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0 0 -50" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0 0 -50" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0 0 -50" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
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
    <text name="lacma.room_type" data="kitchen"/>
    <text name="lacma.seed" data="26"/>
    <text name="lacma.size" data="4.75 4.75"/>
    <text name="lacma.ent00" data="CounterTop"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="StoveBurner"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="DiningTable"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="Shelf"/>
    <text name="lacma.ent10" data="Fridge"/>
    <text name="lacma.ent11" data="Microwave"/>
    <text name="lacma.ent12" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=2"/>
    <text name="lacma.ent16" data="Apple on=ent06 spot=3"/>
    <text name="lacma.ent17" data="Bowl on=ent03 spot=2"/>
    <text name="lacma.ent18" data="Mug on=ent04 spot=2"/>
    <text name="lacma.ent19" data="Knife on=ent04 spot=4"/>
    <text name="lacma.ent20" data="Potato on=ent00 spot=0"/>
    <text name="lacma.ent21" data="Plate on=ent04 spot=1"/>
    <text name="lacma.ent22" data="Egg on=ent04 spot=3"/>
    <text name="lacma.ent23" data="Potato on=ent06 spot=2"/>
    <text name="lacma.ent24" data="Fork on=ent00 spot=4"/>
    <text name="lacma.ent25" data="Spatula on=ent06 spot=0"/>
    <text name="lacma.ent26" data="Spatula on=ent03 spot=5"/>
    <text name="lacma.ent27" data="Fork on=ent00 spot=1"/>
    <text name="lacma.ent28" data="Potato on=ent06 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.5 3.75 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
