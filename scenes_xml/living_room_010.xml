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
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2575 0.015 0.425" size="0.2575 0.015 0.425" rgba="0.575 0.4113 0.2802 1"/>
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
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.248 0.015 0.275" size="0.248 0.015 0.275" rgba="0.2551 0.2822 0.4018 1"/>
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
    <body name="ent13" pos="6.35 3.721 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.264 0.35" size="0.3065 0.015 0.35" rgba="0.5879 0.3775 0.3175 1"/>
      <geom name="ent13_left" type="box" pos="-0.2915 0 0.35" size="0.015 0.279 0.35" rgba="0.5879 0.3775 0.3175 1"/>
      <geom name="ent13_right" type="box" pos="0.2915 0 0.35" size="0.015 0.279 0.35" rgba="0.5879 0.3775 0.3175 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2765 0.249 0.015" rgba="0.5879 0.3775 0.3175 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2765 0.249 0.015" rgba="0.5879 0.3775 0.3175 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.3065 0.279 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.294 0.35" size="0.3065 0.015 0.35" rgba="0.4997 0.3209 0.2698 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2465 0.249 0.015" rgba="0.4115 0.2643 0.2222 1"/>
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
    <body name="ent15" mocap="true" pos="7.251 3.751 0.817" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.179 0.179 0.817" rgba="0.8254 0.8579 0.5802 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.179 0.179 0.817" rgba="0.8254 0.8579 0.5802 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.75 1.372 0.571" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1695 0.145 0.121" rgba="0.781 0.5483 0.4667 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1695 0.145 0.121" rgba="0.781 0.5483 0.4667 1"/>
    </body>
    <body name="ent17" mocap="true" pos="7.158 1.039 0.612" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.024 0.087 0.012" rgba="0.1031 0.1269 0.1872 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.024 0.087 0.012" rgba="0.1031 0.1269 0.1872 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.6485 0.12 0.9105" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0375 0.0215 0.0105" rgba="0.8854 0.7092 0.2891 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0375 0.0215 0.0105" rgba="0.8854 0.7092 0.2891 1"/>
    </body>
    <body name="ent19" mocap="true" pos="6.4765 3.592 0.095" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.042 0.0275 0.005" rgba="0.223 0.5662 0.8687 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.042 0.0275 0.005" rgba="0.223 0.5662 0.8687 1"/>
    </body>
    <body name="ent20" mocap="true" pos="2.75 1.728 0.5935" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0715 0.0715 0.1435" rgba="0.223 0.6456 0.5962 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0715 0.0715 0.1435" rgba="0.223 0.6456 0.5962 1"/>
    </body>
    <body name="ent21" mocap="true" pos="4.616 3.728 1.205" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.0875 0.005 0.005" rgba="0.9607 0.8026 0.1488 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.0875 0.005 0.005" rgba="0.9607 0.8026 0.1488 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.1265 1.372 0.569" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.057 0.057 0.119" rgba="0.8181 0.6355 0.5426 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.057 0.057 0.119" rgba="0.8181 0.6355 0.5426 1"/>
    </body>
    <body name="ent23" mocap="true" pos="7.38 1.15 0.649" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.098 0.059 0.049" rgba="0.6651 0.7758 0.8918 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.098 0.059 0.049" rgba="0.6651 0.7758 0.8918 1"/>
    </body>
    <body name="ent24" mocap="true" pos="3.6485 0.445 0.919" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.106 0.077 0.019" rgba="0.666 0.2274 0.2268 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.106 0.077 0.019" rgba="0.666 0.2274 0.2268 1"/>
    </body>
    <body name="ent25" mocap="true" pos="7.38 2.3 0.557" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.024 0.024 0.007" rgba="0.7509 0.6142 0.2352 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.024 0.024 0.007" rgba="0.7509 0.6142 0.2352 1"/>
    </body>
    <body name="ent26" mocap="true" pos="4.6515 0.12 1.0155" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.162 0.139 0.1155" rgba="0.6829 0.6671 0.4694 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.162 0.139 0.1155" rgba="0.6829 0.6671 0.4694 1"/>
    </body>
    <body name="ent27" mocap="true" pos="7.158 1.261 0.6065" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.079 0.0065 0.0065" rgba="0.162 0.1994 0.6201 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.079 0.0065 0.0065" rgba="0.162 0.1994 0.6201 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.705 2.1075 0.4605" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.1565 0.1045 0.0105" rgba="0.7935 0.7848 0.76 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.1565 0.1045 0.0105" rgba="0.7935 0.7848 0.76 1"/>
    </body>
    <body name="ent29" mocap="true" pos="7.38 1.039 0.6065" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.081 0.0065 0.0065" rgba="0.1712 0.1439 0.6268 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.081 0.0065 0.0065" rgba="0.1712 0.1439 0.6268 1"/>
    </body>
    <body name="ent30" mocap="true" pos="2.3735 1.372 0.46" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.151 0.1005 0.01" rgba="0.7944 0.8805 0.8076 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.151 0.1005 0.01" rgba="0.7944 0.8805 0.8076 1"/>
    </body>
    <body name="ent31" mocap="true" pos="3.1265 1.728 0.5035" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.0485 0.0485 0.0535" rgba="0.8297 0.9588 0.8619 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.0485 0.0485 0.0535" rgba="0.8297 0.9588 0.8619 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.705 1.2 0.4605" euler="0 0 -1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.1565 0.104 0.0105" rgba="0.8777 0.8606 0.7436 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.1565 0.104 0.0105" rgba="0.8777 0.8606 0.7436 1"/>
    </body>
    <body name="ent33" mocap="true" pos="2.3735 1.728 0.455" euler="0 0 0">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.0405 0.0265 0.005" rgba="0.2786 0.5133 0.8368 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.0405 0.0265 0.005" rgba="0.2786 0.5133 0.8368 1"/>
    </body>
    <body name="ent34" mocap="true" pos="5 3.728 1.208" euler="0 0 3.1416">
      <geom name="ent34_box" type="box" pos="0 0 -50" size="0.0265 0.0265 0.008" rgba="0.6813 0.5534 0.2088 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 0" size="0.0265 0.0265 0.008" rgba="0.6813 0.5534 0.2088 1"/>
    </body>
    <body name="ent35" mocap="true" pos="0.705 0.2925 0.4605" euler="0 0 -1.5708">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.159 0.106 0.0105" rgba="0.8567 0.9017 0.7577 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.159 0.106 0.0105" rgba="0.8567 0.9017 0.7577 1"/>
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
    <text name="lacma.ent16" data="Box on=ent02 spot=3"/>
    <text name="lacma.ent17" data="RemoteControl on=ent03 spot=1"/>
    <text name="lacma.ent18" data="KeyChain on=ent06 spot=4"/>
    <text name="lacma.ent19" data="CreditCard on=ent13 spot=1"/>
    <text name="lacma.ent20" data="Vase on=ent02 spot=0"/>
    <text name="lacma.ent21" data="Pencil on=ent05 spot=2"/>
    <text name="lacma.ent22" data="Statue on=ent02 spot=5"/>
    <text name="lacma.ent23" data="TissueBox on=ent03 spot=3"/>
    <text name="lacma.ent24" data="Book on=ent06 spot=1"/>
    <text name="lacma.ent25" data="Watch on=ent01 spot=3"/>
    <text name="lacma.ent26" data="Box on=ent06 spot=5"/>
    <text name="lacma.ent27" data="Pen on=ent03 spot=2"/>
    <text name="lacma.ent28" data="Newspaper on=ent00 spot=1"/>
    <text name="lacma.ent29" data="Pen on=ent03 spot=4"/>
    <text name="lacma.ent30" data="Newspaper on=ent02 spot=4"/>
    <text name="lacma.ent31" data="Mug on=ent02 spot=2"/>
    <text name="lacma.ent32" data="Newspaper on=ent00 spot=0"/>
    <text name="lacma.ent33" data="CreditCard on=ent02 spot=1"/>
    <text name="lacma.ent34" data="Watch on=ent05 spot=0"/>
    <text name="lacma.ent35" data="Newspaper on=ent00 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="6.5 2.75 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
