<mujoco model="living_room_010">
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
    <light name="sun" directional="true" pos="3.75 2 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.75 2 0" size="0 0 0.05" rgba="0.593 0.4509 0.2834 1"/>
    <geom name="wall_s" type="box" pos="3.75 -0.05 1.3" size="3.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8489 0.8883 0.7717 1"/>
    <geom name="wall_n" type="box" pos="3.75 4.05 1.3" size="3.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8489 0.8883 0.7717 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2 1.3" size="0.05 2 1.3" contype="0" conaffinity="1" rgba="0.8489 0.8883 0.7717 1"/>
    <geom name="wall_e" type="box" pos="7.55 2 1.3" size="0.05 2 1.3" contype="0" conaffinity="1" rgba="0.8489 0.8883 0.7717 1"/>
    <geom name="ceiling" type="box" pos="3.75 2 2.65" size="3.85 2.1 0.05" group="1" rgba="0.8913 0.9327 0.8103 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.4625 1.2 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="1.0275 0.3625 0.225" rgba="0.2456 0.3889 0.6022 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.3625 0.4" size="1.0275 0.1 0.4" rgba="0.1965 0.3111 0.4818 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="1.0275 0.4625 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="7.301 2.3 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.6195 0.199 0.255" rgba="0.2207 0.2164 0.2954 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.6195 0.199 0.02" rgba="0.1766 0.1731 0.2363 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.6195 0.199 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.75 1.55 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.4965 0.298 0.025" rgba="0.4987 0.3202 0.2446 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.2979 0.1788 0.2" rgba="0.3989 0.2561 0.1957 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.4965 0.298 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="7.269 1.15 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.231 0.231 0.025" rgba="0.6509 0.38 0.3757 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1386 0.1386 0.275" rgba="0.5207 0.304 0.3006 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.231 0.231 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.465 3.1 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0.1 0.225" size="0.465 0.365 0.225" rgba="0.5585 0.2988 0.3781 1"/>
      <geom name="ent04_v1" type="box" pos="0 -0.365 0.4" size="0.465 0.1 0.4" rgba="0.4468 0.239 0.3025 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.4" size="0.465 0.465 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="5 3.804 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.58" size="0.504 0.196 0.58" rgba="0.5982 0.574 0.3714 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.18" size="0.504 0.196 0.02" rgba="0.4785 0.4592 0.2971 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.6" size="0.504 0.196 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="4.15 0.2825 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.43" size="0.6215 0.2825 0.43" rgba="0.3873 0.3198 0.1934 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.88" size="0.6215 0.2825 0.02" rgba="0.3099 0.2558 0.1547 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.45" size="0.6215 0.2825 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="0.85 3.832 0" euler="0 0 3.1416">
      <geom name="ent07_v0" type="box" pos="0 0 0.26" size="0.168 0.168 0.26" rgba="0.2509 0.3218 0.2862 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.535" size="0.1512 0.1512 0.015" rgba="0.2007 0.2574 0.229 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.275" size="0.168 0.168 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="5.45 0.2145 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.1995 0.425" size="0.2575 0.015 0.425" rgba="0.6764 0.4839 0.3296 1"/>
      <geom name="ent10_left" type="box" pos="-0.2425 0 0.425" size="0.015 0.2145 0.425" rgba="0.6764 0.4839 0.3296 1"/>
      <geom name="ent10_right" type="box" pos="0.2425 0 0.425" size="0.015 0.2145 0.425" rgba="0.6764 0.4839 0.3296 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2275 0.1845 0.015" rgba="0.6764 0.4839 0.3296 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2275 0.1845 0.015" rgba="0.6764 0.4839 0.3296 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.2575 0.2145 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2575 0.2145 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.73" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2575 0.015 0.425" size="0.2575 0.015 0.425" rgba="0.575 0.4113 0.2802 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="7.252 0.35 0" euler="0 0 1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.233 0.275" size="0.248 0.015 0.275" rgba="0.3001 0.332 0.4727 1"/>
      <geom name="ent11_left" type="box" pos="-0.233 0 0.275" size="0.015 0.248 0.275" rgba="0.3001 0.332 0.4727 1"/>
      <geom name="ent11_right" type="box" pos="0.233 0 0.275" size="0.015 0.248 0.275" rgba="0.3001 0.332 0.4727 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.535" size="0.218 0.218 0.015" rgba="0.3001 0.332 0.4727 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.218 0.218 0.015" rgba="0.3001 0.332 0.4727 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.275" size="0.248 0.248 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.248 0.248 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.61" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.248 0.015 0.275" size="0.248 0.015 0.275" rgba="0.2551 0.2822 0.4018 1" mass="1"/>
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
    <body name="ent13" pos="6.35 3.721 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.264 0.35" size="0.3065 0.015 0.35" rgba="0.5879 0.3775 0.3175 1"/>
      <geom name="ent13_left" type="box" pos="-0.2915 0 0.35" size="0.015 0.279 0.35" rgba="0.5879 0.3775 0.3175 1"/>
      <geom name="ent13_right" type="box" pos="0.2915 0 0.35" size="0.015 0.279 0.35" rgba="0.5879 0.3775 0.3175 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2765 0.249 0.015" rgba="0.5879 0.3775 0.3175 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2765 0.249 0.015" rgba="0.5879 0.3775 0.3175 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.3065 0.279 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.294 0.35" size="0.3065 0.015 0.35" rgba="0.4997 0.3209 0.2698 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2465 0.249 0.015" rgba="0.4115 0.2643 0.2222 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="7.251 3.751 0.817" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.179 0.179 0.817" rgba="0.9079 0.7302 0.6247 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.179 0.179 0.817" rgba="0.9079 0.7302 0.6247 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.3812 1.885 0.5785" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1795 0.154 0.1285" rgba="0.6983 0.6667 0.3752 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1795 0.154 0.1285" rgba="0.6983 0.6667 0.3752 1"/>
    </body>
    <body name="ent17" mocap="true" pos="7.269 1.0345 0.612" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0245 0.088 0.012" rgba="0.1269 0.1672 0.1955 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0245 0.088 0.012" rgba="0.1269 0.1672 0.1955 1"/>
    </body>
    <body name="ent18" mocap="true" pos="7.301 2.4032 0.559" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.032 0.018 0.009" rgba="0.8092 0.7391 0.2929 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.032 0.018 0.009" rgba="0.8092 0.7391 0.2929 1"/>
    </body>
    <body name="ent19" mocap="true" pos="5 3.902 1.205" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0435 0.0285 0.005" rgba="0.2662 0.5687 0.8193 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0435 0.0285 0.005" rgba="0.2662 0.5687 0.8193 1"/>
    </body>
    <body name="ent20" mocap="true" pos="7.301 2.1968 0.694" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.072 0.072 0.144" rgba="0.3456 0.5962 0.6233 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.072 0.072 0.144" rgba="0.3456 0.5962 0.6233 1"/>
    </body>
    <body name="ent21" mocap="true" pos="7.115 1.0345 0.605" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.086 0.005 0.005" rgba="0.9526 0.8488 0.061 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.086 0.005 0.005" rgba="0.9526 0.8488 0.061 1"/>
    </body>
    <body name="ent22" mocap="true" pos="5.336 3.902 1.317" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.056 0.056 0.117" rgba="0.6855 0.6426 0.5835 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.056 0.056 0.117" rgba="0.6855 0.6426 0.5835 1"/>
    </body>
    <body name="ent23" mocap="true" pos="4.5643 0.1413 0.954" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.108 0.065 0.054" rgba="0.6258 0.7918 0.8191 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.108 0.065 0.054" rgba="0.6258 0.7918 0.8191 1"/>
    </body>
    <body name="ent24" mocap="true" pos="4.15 0.1413 0.9195" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.1085 0.079 0.0195" rgba="0.6274 0.1768 0.2112 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.1085 0.079 0.0195" rgba="0.6274 0.1768 0.2112 1"/>
    </body>
    <body name="ent25" mocap="true" pos="3.7357 0.4237 0.908" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0265 0.0265 0.008" rgba="0.7142 0.6352 0.1402 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0265 0.0265 0.008" rgba="0.7142 0.6352 0.1402 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.3812 1.2 0.5665" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.1635 0.14 0.1165" rgba="0.8171 0.6694 0.442 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.1635 0.14 0.1165" rgba="0.8171 0.6694 0.442 1"/>
    </body>
    <body name="ent27" mocap="true" pos="7.115 1.2655 0.6065" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.081 0.0065 0.0065" rgba="0.0994 0.1201 0.7354 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.081 0.0065 0.0065" rgba="0.0994 0.1201 0.7354 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.75 1.699 0.4595" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.141 0.094 0.0095" rgba="0.7848 0.79 0.8828 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.141 0.094 0.0095" rgba="0.7848 0.79 0.8828 1"/>
    </body>
    <body name="ent29" mocap="true" pos="7.423 1.0345 0.6065" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0815 0.0065 0.0065" rgba="0.0439 0.1268 0.7057 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0815 0.0065 0.0065" rgba="0.0439 0.1268 0.7057 1"/>
    </body>
    <body name="ent30" mocap="true" pos="2.419 1.401 0.46" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.1495 0.1 0.01" rgba="0.8805 0.8376 0.7957 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.1495 0.1 0.01" rgba="0.8805 0.8376 0.7957 1"/>
    </body>
    <body name="ent31" mocap="true" pos="5.6017 0.3067 0.08" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.0455 0.0455 0.05" rgba="0.9588 0.9119 0.8839 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.0455 0.0455 0.05" rgba="0.9588 0.9119 0.8839 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.7438 1.2 0.46" euler="0 0 -1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.1495 0.1 0.01" rgba="0.8606 0.7736 0.7865 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.1495 0.1 0.01" rgba="0.8606 0.7736 0.7865 1"/>
    </body>
    <body name="ent33" mocap="true" pos="5 3.706 1.2055" euler="0 0 3.1416">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.0465 0.03 0.0055" rgba="0.2133 0.5368 0.8437 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.0465 0.03 0.0055" rgba="0.2133 0.5368 0.8437 1"/>
    </body>
    <body name="ent34" mocap="true" pos="6.2267 3.555 0.097" euler="0 0 3.1416">
      <geom name="ent34_box" type="box" pos="0 0 -50" size="0.0235 0.0235 0.007" rgba="0.6534 0.6088 0.2477 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 0" size="0.0235 0.0235 0.007" rgba="0.6534 0.6088 0.2477 1"/>
    </body>
    <body name="ent35" mocap="true" pos="0.3812 0.515 0.46" euler="0 0 -1.5708">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.1515 0.101 0.01" rgba="0.9017 0.7877 0.768 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.1515 0.101 0.01" rgba="0.9017 0.7877 0.768 1"/>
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
    <text name="lacma.seed" data="10"/>
    <text name="lacma.size" data="7.5 4"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="ArmChair"/>
    <text name="lacma.ent05" data="Shelf"/>
    <text name="lacma.ent06" data="Dresser"/>
    <text name="lacma.ent07" data="GarbageCan"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent11" data="Safe"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent00 spot=4"/>
    <text name="lacma.ent17" data="RemoteControl on=ent03 spot=2"/>
    <text name="lacma.ent18" data="KeyChain on=ent01 spot=1"/>
    <text name="lacma.ent19" data="CreditCard on=ent05 spot=3"/>
    <text name="lacma.ent20" data="Vase on=ent01 spot=0"/>
    <text name="lacma.ent21" data="Pencil on=ent03 spot=0"/>
    <text name="lacma.ent22" data="Statue on=ent05 spot=4"/>
    <text name="lacma.ent23" data="TissueBox on=ent06 spot=5"/>
    <text name="lacma.ent24" data="Book on=ent06 spot=3"/>
    <text name="lacma.ent25" data="Watch on=ent06 spot=1"/>
    <text name="lacma.ent26" data="Box on=ent00 spot=3"/>
    <text name="lacma.ent27" data="Pen on=ent03 spot=1"/>
    <text name="lacma.ent28" data="Newspaper on=ent02 spot=0"/>
    <text name="lacma.ent29" data="Pen on=ent03 spot=4"/>
    <text name="lacma.ent30" data="Newspaper on=ent02 spot=4"/>
    <text name="lacma.ent31" data="Mug on=ent10 spot=2"/>
    <text name="lacma.ent32" data="Newspaper on=ent00 spot=0"/>
    <text name="lacma.ent33" data="CreditCard on=ent05 spot=0"/>
    <text name="lacma.ent34" data="Watch on=ent13 spot=1"/>
    <text name="lacma.ent35" data="Newspaper on=ent00 spot=5"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2 2 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
