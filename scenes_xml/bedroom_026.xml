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
    <body name="ent01" pos="0.3445 2.9 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.6885 0.3445 0.025" rgba="0.4926 0.3406 0.1955 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.4131 0.2067 0.35" rgba="0.3941 0.2724 0.1564 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.6885 0.3445 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3.9705 2.3 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.615 0.2795 0.43" rgba="0.3959 0.2439 0.179 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.615 0.2795 0.02" rgba="0.3167 0.1951 0.1432 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.615 0.2795 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="3.9835 1.05 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2665 0.2665 0.025" rgba="0.5206 0.53 0.2721 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1599 0.1599 0.275" rgba="0.4164 0.424 0.2177 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2665 0.2665 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="1 0.181 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.466 0.181 0.58" rgba="0.6897 0.5625 0.432 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.466 0.181 0.02" rgba="0.5518 0.45 0.3456 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.466 0.181 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="3.2 4.087 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.163 0.163 0.26" rgba="0.3311 0.3641 0.2776 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1467 0.1467 0.015" rgba="0.2649 0.2913 0.2221 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.163 0.163 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.2445 1.4 0" euler="0 0 -1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.575" size="0.2445 0.2445 0.025" rgba="0.5542 0.443 0.3545 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.275" size="0.1467 0.1467 0.275" rgba="0.4434 0.3544 0.2836 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.3" size="0.2445 0.2445 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2575 0.015 0.425" size="0.2575 0.015 0.425" rgba="0.4703 0.3754 0.286 1"/>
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
    <body name="ent13" pos="0.5 4.03 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.205 0.35" size="0.242 0.015 0.35" rgba="0.6283 0.4967 0.3208 1"/>
      <geom name="ent13_left" type="box" pos="-0.227 0 0.35" size="0.015 0.22 0.35" rgba="0.6283 0.4967 0.3208 1"/>
      <geom name="ent13_right" type="box" pos="0.227 0 0.35" size="0.015 0.22 0.35" rgba="0.6283 0.4967 0.3208 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.212 0.19 0.015" rgba="0.6283 0.4967 0.3208 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.212 0.19 0.015" rgba="0.6283 0.4967 0.3208 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.242 0.22 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.235 0.35" size="0.242 0.015 0.35" rgba="0.5341 0.4222 0.2727 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.182 0.19 0.015" rgba="0.4398 0.3477 0.2246 1"/>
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
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.244 0.35" size="0.2515 0.015 0.35" rgba="0.4728 0.3644 0.2946 1"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.1915 0.199 0.015" rgba="0.3894 0.3001 0.2426 1"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="4.13 0.9035 0.82" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1075 0.1075 0.22" rgba="0.8393 0.9068 0.6489 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1075 0.1075 0.22" rgba="0.8393 0.9068 0.6489 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.802 2.49 0.618" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1 0.073 0.018" rgba="0.658 0.1217 0.286 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1 0.073 0.018" rgba="0.658 0.1217 0.286 1"/>
    </body>
    <body name="ent17" mocap="true" pos="4.13 1.1965 0.608" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.043 0.081 0.008" rgba="0.0613 0.0919 0.195 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.043 0.081 0.008" rgba="0.0613 0.0919 0.195 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.369 1.2755 0.66" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0545 0.0545 0.06" rgba="0.8375 0.9719 0.8848 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0545 0.0545 0.06" rgba="0.8375 0.9719 0.8848 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.837 1.1965 0.652" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0625 0.0365 0.052" rgba="0.8756 0.2487 0.1686 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0625 0.0365 0.052" rgba="0.8756 0.2487 0.1686 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.654 0.12 1.2055" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.09 0.0055 0.0055" rgba="0.9499 0.8219 0.026 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.09 0.0055 0.0055" rgba="0.9499 0.8219 0.026 1"/>
    </body>
    <body name="ent21" mocap="true" pos="1 0.12 1.2045" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0545 0.0545 0.0045" rgba="0.9095 0.8206 0.8311 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0545 0.0545 0.0045" rgba="0.9095 0.8206 0.8311 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.837 0.9035 0.6465" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.056 0.0325 0.0465" rgba="0.8723 0.3639 0.1368 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.056 0.0325 0.0465" rgba="0.8723 0.3639 0.1368 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.569 2.3315 0.7655" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.1755 0.124 0.0155" rgba="0.3505 0.3399 0.3459 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.1755 0.124 0.0155" rgba="0.3505 0.3399 0.3459 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.346 0.12 1.207" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.023 0.023 0.007" rgba="0.6275 0.6139 0.1352 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.023 0.023 0.007" rgba="0.6275 0.6139 0.1352 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.12 2.3315 0.7855" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0915 0.0915 0.0355" rgba="0.3284 0.4419 0.7812 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0915 0.0915 0.0355" rgba="0.3284 0.4419 0.7812 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.569 2.9 0.7995" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.045 0.045 0.0495" rgba="0.9421 0.9044 0.8958 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.045 0.045 0.0495" rgba="0.9421 0.9044 0.8958 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.15 0.4 0.097" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0235 0.0235 0.007" rgba="0.7205 0.6171 0.1934 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0235 0.0235 0.007" rgba="0.7205 0.6171 0.1934 1"/>
    </body>
    <body name="ent28" mocap="true" pos="1.346 0.242 1.26" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0545 0.0545 0.06" rgba="0.9194 0.9776 0.8539 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0545 0.0545 0.06" rgba="0.9194 0.9776 0.8539 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.369 1.4 0.6095" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0325 0.0185 0.0095" rgba="0.8786 0.8144 0.2675 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0325 0.0185 0.0095" rgba="0.8786 0.8144 0.2675 1"/>
    </body>
    <body name="ent30" mocap="true" pos="4.13 2.795 1.035" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.1895 0.162 0.135" rgba="0.7218 0.6021 0.3309 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.1895 0.162 0.135" rgba="0.7218 0.6021 0.3309 1"/>
    </body>
    <body name="ent31" mocap="true" pos="4.13 1.805 0.907" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.036 0.0675 0.007" rgba="0.1542 0.12 0.1452 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.036 0.0675 0.007" rgba="0.1542 0.12 0.1452 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.15 0.4715 0.0945" euler="0 0 -1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.04 0.026 0.0045" rgba="0.2609 0.5122 0.8694 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.04 0.026 0.0045" rgba="0.2609 0.5122 0.8694 1"/>
    </body>
    <body name="ent33" mocap="true" pos="0.12 1.2755 0.6065" euler="0 0 -1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.0795 0.0065 0.0065" rgba="0.1706 0.1848 0.7133 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.0795 0.0065 0.0065" rgba="0.1706 0.1848 0.7133 1"/>
    </body>
    <body name="ent34" mocap="true" pos="1.8925 0.15 0.085" euler="0 0 0">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.05 0.05 0.055" rgba="0.8932 0.8248 0.9285 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.05 0.05 0.055" rgba="0.8932 0.8248 0.9285 1"/>
    </body>
    <body name="ent35" mocap="true" pos="0.369 1.5245 0.6065" euler="0 0 -1.5708">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.0795 0.0065 0.0065" rgba="0.0324 0.1234 0.7731 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.0795 0.0065 0.0065" rgba="0.0324 0.1234 0.7731 1"/>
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
    <text name="lacma.ent06" data="SideTable"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent03 spot=4"/>
    <text name="lacma.ent16" data="Book on=ent00 spot=1"/>
    <text name="lacma.ent17" data="CellPhone on=ent03 spot=5"/>
    <text name="lacma.ent18" data="Mug on=ent06 spot=2"/>
    <text name="lacma.ent19" data="AlarmClock on=ent03 spot=2"/>
    <text name="lacma.ent20" data="Pencil on=ent04 spot=4"/>
    <text name="lacma.ent21" data="CD on=ent04 spot=3"/>
    <text name="lacma.ent22" data="AlarmClock on=ent03 spot=1"/>
    <text name="lacma.ent23" data="Laptop on=ent01 spot=2"/>
    <text name="lacma.ent24" data="Watch on=ent04 spot=5"/>
    <text name="lacma.ent25" data="Bowl on=ent01 spot=5"/>
    <text name="lacma.ent26" data="Mug on=ent01 spot=0"/>
    <text name="lacma.ent27" data="Watch on=ent14 spot=3"/>
    <text name="lacma.ent28" data="Mug on=ent04 spot=2"/>
    <text name="lacma.ent29" data="KeyChain on=ent06 spot=0"/>
    <text name="lacma.ent30" data="Box on=ent02 spot=5"/>
    <text name="lacma.ent31" data="CellPhone on=ent02 spot=4"/>
    <text name="lacma.ent32" data="CreditCard on=ent14 spot=4"/>
    <text name="lacma.ent33" data="Pen on=ent06 spot=5"/>
    <text name="lacma.ent34" data="Mug on=ent10 spot=4"/>
    <text name="lacma.ent35" data="Pen on=ent06 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="0.75 0.75 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
