<mujoco model="bedroom_016">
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
    <light name="sun" directional="true" pos="3.125 2.5 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.125 2.5 0" size="0 0 0.05" rgba="0.6517 0.5064 0.3712 1"/>
    <geom name="wall_s" type="box" pos="3.125 -0.05 1.3" size="3.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.8571 0.8415 0.82 1"/>
    <geom name="wall_n" type="box" pos="3.125 5.05 1.3" size="3.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.8571 0.8415 0.82 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.5 1.3" size="0.05 2.5 1.3" contype="0" conaffinity="1" rgba="0.8571 0.8415 0.82 1"/>
    <geom name="wall_e" type="box" pos="6.3 2.5 1.3" size="0.05 2.5 1.3" contype="0" conaffinity="1" rgba="0.8571 0.8415 0.82 1"/>
    <geom name="ceiling" type="box" pos="3.125 2.5 2.65" size="3.225 2.6 0.05" group="1" rgba="0.8999 0.8836 0.861 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="5.248 1.35 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.8015 0.952 0.3" rgba="0.8352 0.8488 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.952 0.5" size="0.8015 0.05 0.5" rgba="0.6681 0.679 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.8015 1.002 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.3165 1.45 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.633 0.3165 0.025" rgba="0.5155 0.4056 0.2173 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.3798 0.1899 0.35" rgba="0.4124 0.3245 0.1738 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.633 0.3165 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.2535 2.8 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.5575 0.2535 0.43" rgba="0.3414 0.323 0.1116 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.5575 0.2535 0.02" rgba="0.2731 0.2584 0.0893 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.5575 0.2535 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2.4 4.7705 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2295 0.2295 0.025" rgba="0.5281 0.4803 0.2241 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1377 0.1377 0.275" rgba="0.4225 0.3843 0.1793 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2295 0.2295 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="4.65 0.1695 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.4355 0.1695 0.58" rgba="0.6825 0.5858 0.3897 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.4355 0.1695 0.02" rgba="0.546 0.4686 0.3118 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.4355 0.1695 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.194 0.5 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.194 0.194 0.26" rgba="0.2724 0.3389 0.2607 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1746 0.1746 0.015" rgba="0.2179 0.2711 0.2085 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.194 0.194 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="1.6 0.2195 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.2045 0.275" size="0.2195 0.015 0.275" rgba="0.4027 0.3162 0.39 1"/>
      <geom name="ent10_left" type="box" pos="-0.2045 0 0.275" size="0.015 0.2195 0.275" rgba="0.4027 0.3162 0.39 1"/>
      <geom name="ent10_right" type="box" pos="0.2045 0 0.275" size="0.015 0.2195 0.275" rgba="0.4027 0.3162 0.39 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.535" size="0.1895 0.1895 0.015" rgba="0.4027 0.3162 0.39 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.1895 0.1895 0.015" rgba="0.4027 0.3162 0.39 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.275" size="0.2195 0.2195 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2195 0.2195 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.26" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2195 0.015 0.275" size="0.2195 0.015 0.275" rgba="0.3423 0.2688 0.3315 1" mass="1"/>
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
    <body name="ent13" pos="1.5 4.723 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.262 0.35" size="0.3045 0.015 0.35" rgba="0.6054 0.4258 0.2536 1"/>
      <geom name="ent13_left" type="box" pos="-0.2895 0 0.35" size="0.015 0.277 0.35" rgba="0.6054 0.4258 0.2536 1"/>
      <geom name="ent13_right" type="box" pos="0.2895 0 0.35" size="0.015 0.277 0.35" rgba="0.6054 0.4258 0.2536 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2745 0.247 0.015" rgba="0.6054 0.4258 0.2536 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2745 0.247 0.015" rgba="0.6054 0.4258 0.2536 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.3045 0.277 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.292 0.35" size="0.3045 0.015 0.35" rgba="0.5146 0.3619 0.2155 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2445 0.247 0.015" rgba="0.4238 0.298 0.1775 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="0.8 4.724 0" euler="0 0 3.1416">
      <geom name="ent14_back" type="box" pos="0 -0.261 0.35" size="0.3035 0.015 0.35" rgba="0.5697 0.4424 0.3276 1"/>
      <geom name="ent14_left" type="box" pos="-0.2885 0 0.35" size="0.015 0.276 0.35" rgba="0.5697 0.4424 0.3276 1"/>
      <geom name="ent14_right" type="box" pos="0.2885 0 0.35" size="0.015 0.276 0.35" rgba="0.5697 0.4424 0.3276 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.2735 0.246 0.015" rgba="0.5697 0.4424 0.3276 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.2735 0.246 0.015" rgba="0.5697 0.4424 0.3276 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.3035 0.276 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.291 0.35" size="0.3035 0.015 0.35" rgba="0.4842 0.376 0.2784 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.2435 0.246 0.015" rgba="0.3988 0.3097 0.2293 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="0.1267 2.4283 1.12" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1075 0.1075 0.22" rgba="0.9427 0.7739 0.6217 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1075 0.1075 0.22" rgba="0.9427 0.7739 0.6217 1"/>
    </body>
    <body name="ent16" mocap="true" pos="4.9403 0.0848 1.219" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1035 0.0755 0.019" rgba="0.6488 0.2681 0.222 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1035 0.0755 0.019" rgba="0.6488 0.2681 0.222 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.1267 3.1717 0.908" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.044 0.0825 0.008" rgba="0.053 0.1279 0.1215 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.044 0.0825 0.008" rgba="0.053 0.1279 0.1215 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.5147 4.9235 0.6515" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.047 0.047 0.0515" rgba="0.837 0.8998 0.8919 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.047 0.047 0.0515" rgba="0.837 0.8998 0.8919 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.4748 1.872 0.799" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.059 0.0345 0.049" rgba="0.8082 0.3452 0.2023 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.059 0.0345 0.049" rgba="0.8082 0.3452 0.2023 1"/>
    </body>
    <body name="ent20" mocap="true" pos="4.9403 0.2542 1.205" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.089 0.005 0.005" rgba="0.98 0.7685 0.0746 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.089 0.005 0.005" rgba="0.98 0.7685 0.0746 1"/>
    </body>
    <body name="ent21" mocap="true" pos="4.65 0.2542 1.2055" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0655 0.0655 0.0055" rgba="0.8088 0.8707 0.8626 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0655 0.0655 0.0055" rgba="0.8088 0.8707 0.8626 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.1582 1.028 0.8675" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.1645 0.141 0.1175" rgba="0.6775 0.6167 0.4096 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.1645 0.141 0.1175" rgba="0.6775 0.6167 0.4096 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.1582 1.45 0.875" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.175 0.15 0.125" rgba="0.7626 0.6667 0.3838 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.175 0.15 0.125" rgba="0.7626 0.6667 0.3838 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.3803 3.1717 0.935" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.09 0.09 0.035" rgba="0.2295 0.4249 0.8223 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.09 0.09 0.035" rgba="0.2295 0.4249 0.8223 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.1267 2.8 1.0475" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0735 0.0735 0.1475" rgba="0.2862 0.551 0.5428 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0735 0.0735 0.1475" rgba="0.2862 0.551 0.5428 1"/>
    </body>
    <body name="ent26" mocap="true" pos="2.2853 4.7705 0.605" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.0865 0.005 0.005" rgba="0.8871 0.7728 0.1732 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.0865 0.005 0.005" rgba="0.8871 0.7728 0.1732 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.4748 1.45 0.801" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.061 0.0355 0.051" rgba="0.8003 0.2242 0.1825 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.061 0.0355 0.051" rgba="0.8003 0.2242 0.1825 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.5147 4.7705 0.6545" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.109 0.0655 0.0545" rgba="0.6548 0.7966 0.8805 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.109 0.0655 0.0545" rgba="0.6548 0.7966 0.8805 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.3803 2.4283 0.934" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.087 0.087 0.034" rgba="0.2309 0.4433 0.9237 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.087 0.087 0.034" rgba="0.2309 0.4433 0.9237 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.3803 2.8 0.9535" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0645 0.0375 0.0535" rgba="0.8573 0.3446 0.2251 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0645 0.0375 0.0535" rgba="0.8573 0.3446 0.2251 1"/>
    </body>
    <body name="ent31" mocap="true" pos="4.5633 1.7508 0.6645" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.242 0.1885 0.0645" rgba="0.9599 0.7555 0.5587 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.242 0.1885 0.0645" rgba="0.9599 0.7555 0.5587 1"/>
    </body>
    <body name="ent32" mocap="true" pos="2.2853 4.9235 0.6065" euler="0 0 3.1416">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.0825 0.0065 0.0065" rgba="0.0277 0.1667 0.6798 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.0825 0.0065 0.0065" rgba="0.0277 0.1667 0.6798 1"/>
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
    <text name="lacma.seed" data="16"/>
    <text name="lacma.size" data="6.25 5"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent10" data="Safe"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent02 spot=5"/>
    <text name="lacma.ent16" data="Book on=ent04 spot=5"/>
    <text name="lacma.ent17" data="CellPhone on=ent02 spot=4"/>
    <text name="lacma.ent18" data="Mug on=ent03 spot=4"/>
    <text name="lacma.ent19" data="AlarmClock on=ent01 spot=1"/>
    <text name="lacma.ent20" data="Pencil on=ent04 spot=2"/>
    <text name="lacma.ent21" data="CD on=ent04 spot=0"/>
    <text name="lacma.ent22" data="Box on=ent01 spot=5"/>
    <text name="lacma.ent23" data="Box on=ent01 spot=3"/>
    <text name="lacma.ent24" data="Bowl on=ent02 spot=1"/>
    <text name="lacma.ent25" data="Vase on=ent02 spot=3"/>
    <text name="lacma.ent26" data="Pencil on=ent03 spot=3"/>
    <text name="lacma.ent27" data="AlarmClock on=ent01 spot=0"/>
    <text name="lacma.ent28" data="TissueBox on=ent03 spot=2"/>
    <text name="lacma.ent29" data="Bowl on=ent02 spot=2"/>
    <text name="lacma.ent30" data="AlarmClock on=ent02 spot=0"/>
    <text name="lacma.ent31" data="Pillow on=ent00 spot=1"/>
    <text name="lacma.ent32" data="Pen on=ent03 spot=5"/>
  </custom>
  <keyframe>
    <key name="start" qpos="0.75 2.75 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
