<mujoco model="bedroom_026">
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
    <light name="sun" directional="true" pos="2.125 2.125 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.125 2.125 0" size="0 0 0.05" rgba="0.5557 0.4935 0.4173 1"/>
    <geom name="wall_s" type="box" pos="2.125 -0.05 1.3" size="2.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.8956 0.8875 0.8248 1"/>
    <geom name="wall_n" type="box" pos="2.125 4.3 1.3" size="2.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.8956 0.8875 0.8248 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.125 1.3" size="0.05 2.125 1.3" contype="0" conaffinity="1" rgba="0.8956 0.8875 0.8248 1"/>
    <geom name="wall_e" type="box" pos="4.3 2.125 1.3" size="0.05 2.125 1.3" contype="0" conaffinity="1" rgba="0.8956 0.8875 0.8248 1"/>
    <geom name="ceiling" type="box" pos="2.125 2.125 2.65" size="2.225 2.225 0.05" group="1" rgba="0.9404 0.9319 0.866 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.15 3.285 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.772 0.915 0.3" rgba="0.9023 0.8671 0.8833 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.915 0.5" size="0.772 0.05 0.5" rgba="0.7219 0.6936 0.7067 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.772 0.965 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.3445 2.25 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.6885 0.3445 0.025" rgba="0.5233 0.3916 0.3284 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.4131 0.2067 0.35" rgba="0.4186 0.3133 0.2627 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.6885 0.3445 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3.9955 2.1 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.5595 0.2545 0.43" rgba="0.4556 0.2711 0.2066 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.5595 0.2545 0.02" rgba="0.3645 0.2169 0.1653 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.5595 0.2545 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="3.9995 1.05 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2505 0.2505 0.025" rgba="0.5206 0.53 0.2721 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1503 0.1503 0.275" rgba="0.4164 0.424 0.2177 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2505 0.2505 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.05 0.181 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.466 0.181 0.58" rgba="0.6811 0.5641 0.3976 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.466 0.181 0.02" rgba="0.5449 0.4513 0.3181 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.466 0.181 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="1.3 0.2005 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.2005 0.2005 0.26" rgba="0.224 0.3769 0.2818 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1805 0.1805 0.015" rgba="0.1792 0.3015 0.2254 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.2005 0.2005 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="3.7795 3.65 0" euler="0 0 1.5708">
      <geom name="ent06_v0" type="box" pos="0 0.1 0.225" size="0.4705 0.3705 0.225" rgba="0.5487 0.2686 0.3493 1"/>
      <geom name="ent06_v1" type="box" pos="0 -0.3705 0.4" size="0.4705 0.1 0.4" rgba="0.439 0.2149 0.2794 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.4" size="0.4705 0.4705 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="2 0.2145 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.1995 0.425" size="0.2575 0.015 0.425" rgba="0.5533 0.4417 0.3365 1"/>
      <geom name="ent10_left" type="box" pos="-0.2425 0 0.425" size="0.015 0.2145 0.425" rgba="0.5533 0.4417 0.3365 1"/>
      <geom name="ent10_right" type="box" pos="0.2425 0 0.425" size="0.015 0.2145 0.425" rgba="0.5533 0.4417 0.3365 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2275 0.1845 0.015" rgba="0.5533 0.4417 0.3365 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2275 0.1845 0.015" rgba="0.5533 0.4417 0.3365 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.2575 0.2145 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2575 0.2145 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.73" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2575 0.015 0.425" size="0.2575 0.015 0.425" rgba="0.4703 0.3754 0.286 1" mass="1"/>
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
    <body name="ent13" pos="0.5 4.03 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.205 0.35" size="0.242 0.015 0.35" rgba="0.6283 0.4967 0.3208 1"/>
      <geom name="ent13_left" type="box" pos="-0.227 0 0.35" size="0.015 0.22 0.35" rgba="0.6283 0.4967 0.3208 1"/>
      <geom name="ent13_right" type="box" pos="0.227 0 0.35" size="0.015 0.22 0.35" rgba="0.6283 0.4967 0.3208 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.212 0.19 0.015" rgba="0.6283 0.4967 0.3208 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.212 0.19 0.015" rgba="0.6283 0.4967 0.3208 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.242 0.22 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.235 0.35" size="0.242 0.015 0.35" rgba="0.5341 0.4222 0.2727 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.182 0.19 0.015" rgba="0.4398 0.3477 0.2246 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="0.229 0.4 0" euler="0 0 -1.5708">
      <geom name="ent14_back" type="box" pos="0 -0.214 0.35" size="0.2515 0.015 0.35" rgba="0.5563 0.4287 0.3465 1"/>
      <geom name="ent14_left" type="box" pos="-0.2365 0 0.35" size="0.015 0.229 0.35" rgba="0.5563 0.4287 0.3465 1"/>
      <geom name="ent14_right" type="box" pos="0.2365 0 0.35" size="0.015 0.229 0.35" rgba="0.5563 0.4287 0.3465 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.2215 0.199 0.015" rgba="0.5563 0.4287 0.3465 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.2215 0.199 0.015" rgba="0.5563 0.4287 0.3465 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.2515 0.229 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.244 0.35" size="0.2515 0.015 0.35" rgba="0.4728 0.3644 0.2946 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.1915 0.199 0.015" rgba="0.3894 0.3001 0.2426 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="3.8682 1.727 1.11" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1025 0.1025 0.21" rgba="0.9723 0.9139 0.5368 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1025 0.1025 0.21" rgba="0.9723 0.9139 0.5368 1"/>
    </body>
    <body name="ent16" mocap="true" pos="4.1247 1.05 0.6205" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1135 0.0825 0.0205" rgba="0.6005 0.1899 0.2159 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1135 0.0825 0.0205" rgba="0.6005 0.1899 0.2159 1"/>
    </body>
    <body name="ent17" mocap="true" pos="3.3607 0.2715 1.207" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.037 0.0695 0.007" rgba="0.0275 0.1139 0.0552 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.037 0.0695 0.007" rgba="0.0275 0.1139 0.0552 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.1722 2.709 0.806" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.051 0.051 0.056" rgba="0.9284 0.8419 0.7812 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.051 0.051 0.056" rgba="0.9284 0.8419 0.7812 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.8682 2.1 0.945" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.054 0.0315 0.045" rgba="0.8421 0.3044 0.2458 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.054 0.0315 0.045" rgba="0.8421 0.3044 0.2458 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.1722 2.25 0.7545" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.0795 0.0045 0.0045" rgba="0.9705 0.8171 0.0934 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.0795 0.0045 0.0045" rgba="0.9705 0.8171 0.0934 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.05 0.2715 1.2055" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0655 0.0655 0.0055" rgba="0.8694 0.9276 0.9039 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0655 0.0655 0.0055" rgba="0.8694 0.9276 0.9039 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.7393 0.0905 1.33" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.065 0.065 0.13" rgba="0.3286 0.6644 0.5675 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.065 0.065 0.13" rgba="0.3286 0.6644 0.5675 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.3607 0.0905 1.2055" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.092 0.0055 0.0055" rgba="0.9218 0.8021 0.0309 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.092 0.0055 0.0055" rgba="0.9218 0.8021 0.0309 1"/>
    </body>
    <body name="ent24" mocap="true" pos="3.8743 0.883 0.6045" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.077 0.0045 0.0045" rgba="0.98 0.82 0.1252 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.077 0.0045 0.0045" rgba="0.98 0.82 0.1252 1"/>
    </body>
    <body name="ent25" mocap="true" pos="4.1228 1.727 1.0315" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.066 0.066 0.1315" rgba="0.3609 0.6122 0.6694 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.066 0.066 0.1315" rgba="0.3609 0.6122 0.6694 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.05 0.0905 1.2585" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.053 0.053 0.0585" rgba="0.9706 0.8848 0.8633 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.053 0.053 0.0585" rgba="0.9706 0.8848 0.8633 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2 0.1223 0.085" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.05 0.05 0.055" rgba="0.8932 0.8248 0.9285 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.05 0.05 0.055" rgba="0.8932 0.8248 0.9285 1"/>
    </body>
    <body name="ent28" mocap="true" pos="3.8682 2.473 0.9055" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.045 0.029 0.0055" rgba="0.1324 0.4234 0.8731 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.045 0.029 0.0055" rgba="0.1324 0.4234 0.8731 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2 0.3067 0.064" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.087 0.087 0.034" rgba="0.2212 0.4599 0.869 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.087 0.087 0.034" rgba="0.2212 0.4599 0.869 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.5168 2.709 0.766" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.179 0.1265 0.016" rgba="0.418 0.3722 0.4232 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.179 0.1265 0.016" rgba="0.418 0.3722 0.4232 1"/>
    </body>
    <body name="ent31" mocap="true" pos="2.536 3.845 0.614" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.1595 0.1125 0.014" rgba="0.4149 0.2702 0.4375 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.1595 0.1125 0.014" rgba="0.4149 0.2702 0.4375 1"/>
    </body>
    <body name="ent32" mocap="true" pos="3.8743 1.217 0.606" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.077 0.006 0.006" rgba="0.091 0.2239 0.7461 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.077 0.006 0.006" rgba="0.091 0.2239 0.7461 1"/>
    </body>
    <body name="ent33" mocap="true" pos="2.536 3.235 0.609" euler="0 0 3.1416">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.032 0.018 0.009" rgba="0.8561 0.7804 0.3283 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.032 0.018 0.009" rgba="0.8561 0.7804 0.3283 1"/>
    </body>
    <body name="ent34" mocap="true" pos="1.764 3.845 0.6585" euler="0 0 3.1416">
      <geom name="ent34_box" type="box" pos="0 0 -50" size="0.219 0.1705 0.0585" rgba="0.9051 0.8154 0.6473 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 0" size="0.219 0.1705 0.0585" rgba="0.9051 0.8154 0.6473 1"/>
    </body>
    <body name="ent35" mocap="true" pos="0.5168 1.791 0.785" euler="0 0 -1.5708">
      <geom name="ent35_box" type="box" pos="0 0 -50" size="0.09 0.09 0.035" rgba="0.2359 0.5531 0.8511 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 0" size="0.09 0.09 0.035" rgba="0.2359 0.5531 0.8511 1"/>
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
    <text name="lacma.seed" data="26"/>
    <text name="lacma.size" data="4.25 4.25"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="ArmChair"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent02 spot=1"/>
    <text name="lacma.ent16" data="Book on=ent03 spot=3"/>
    <text name="lacma.ent17" data="CellPhone on=ent04 spot=2"/>
    <text name="lacma.ent18" data="Mug on=ent01 spot=4"/>
    <text name="lacma.ent19" data="AlarmClock on=ent02 spot=0"/>
    <text name="lacma.ent20" data="Pencil on=ent01 spot=3"/>
    <text name="lacma.ent21" data="CD on=ent04 spot=0"/>
    <text name="lacma.ent22" data="Vase on=ent04 spot=4"/>
    <text name="lacma.ent23" data="Pencil on=ent04 spot=5"/>
    <text name="lacma.ent24" data="Pencil on=ent03 spot=1"/>
    <text name="lacma.ent25" data="Vase on=ent02 spot=4"/>
    <text name="lacma.ent26" data="Mug on=ent04 spot=3"/>
    <text name="lacma.ent27" data="Mug on=ent10 spot=3"/>
    <text name="lacma.ent28" data="CreditCard on=ent02 spot=2"/>
    <text name="lacma.ent29" data="Bowl on=ent10 spot=0"/>
    <text name="lacma.ent30" data="Laptop on=ent01 spot=1"/>
    <text name="lacma.ent31" data="Laptop on=ent00 spot=4"/>
    <text name="lacma.ent32" data="Pen on=ent03 spot=2"/>
    <text name="lacma.ent33" data="KeyChain on=ent00 spot=2"/>
    <text name="lacma.ent34" data="Pillow on=ent00 spot=5"/>
    <text name="lacma.ent35" data="Bowl on=ent01 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="3.5 1 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
