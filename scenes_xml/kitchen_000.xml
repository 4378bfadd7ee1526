<mujoco model="kitchen_000">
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
    <light name="sun" directional="true" pos="2.75 3.25 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.75 3.25 0" size="0 0 0.05" rgba="0.6908 0.7193 0.6091 1"/>
    <geom name="wall_s" type="box" pos="2.75 -0.05 1.3" size="2.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8173 0.8938 0.7774 1"/>
    <geom name="wall_n" type="box" pos="2.75 6.55 1.3" size="2.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8173 0.8938 0.7774 1"/>
    <geom name="wall_w" type="box" pos="-0.05 3.25 1.3" size="0.05 3.25 1.3" contype="0" conaffinity="1" rgba="0.8173 0.8938 0.7774 1"/>
    <geom name="wall_e" type="box" pos="5.55 3.25 1.3" size="0.05 3.25 1.3" contype="0" conaffinity="1" rgba="0.8173 0.8938 0.7774 1"/>
    <geom name="ceiling" type="box" pos="2.75 3.25 2.65" size="2.85 3.35 0.05" group="1" rgba="0.8582 0.9385 0.8163 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="5.234 3.45 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="0.845 0.266 0.44" rgba="0.7528 0.8061 0.6885 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="0.845 0.266 0.02" rgba="0.6022 0.6449 0.5508 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="0.845 0.266 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="5.1945 1.25 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4435 0.3055 0.4" rgba="0.8345 0.8226 0.862 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2455 0.46" size="0.4435 0.06 0.46" rgba="0.6676 0.658 0.6896 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4435 0.3055 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.7 0.3335 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.46" size="0.43 0.3335 0.46" rgba="0.2769 0.2739 0.256 1"/>
      <geom name="ent02_v1" type="box" pos="0 0.05 0.93" size="0.301 0.2001 0.01" rgba="0.2215 0.2191 0.2048 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.43 0.3335 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="1.55 6.2105 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.9135 0.2895 0.44" rgba="0.8552 0.7626 0.6585 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.9135 0.2895 0.02" rgba="0.6842 0.6101 0.5268 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.9135 0.2895 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="1.4 3.35 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.726 0.4665 0.025" rgba="0.5435 0.29 0.2226 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.4356 0.2799 0.355" rgba="0.4348 0.232 0.1781 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.726 0.4665 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="1.55 0.1935 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1935 0.1935 0.26" rgba="0.3544 0.3515 0.3017 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1741 0.1741 0.015" rgba="0.2835 0.2812 0.2414 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1935 0.1935 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.322 5.05 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.307 0.9" size="0.358 0.015 0.9" rgba="0.9293 0.9459 0.8707 1"/>
      <geom name="ent10_left" type="box" pos="-0.343 0 0.9" size="0.015 0.322 0.9" rgba="0.9293 0.9459 0.8707 1"/>
      <geom name="ent10_right" type="box" pos="0.343 0 0.9" size="0.015 0.322 0.9" rgba="0.9293 0.9459 0.8707 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.328 0.292 0.015" rgba="0.9293 0.9459 0.8707 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.328 0.292 0.015" rgba="0.9293 0.9459 0.8707 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.358 0.322 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.358 0.322 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.358 0.015 0.9" size="0.358 0.015 0.9" rgba="0.7899 0.804 0.7401 1"/>
      </body>
    </body>
    <body name="ent11" pos="5.282 3.975 0.92" euler="0 0 1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.203 0.16" size="0.3 0.015 0.16" rgba="0.083 0.2068 0.2278 1"/>
      <geom name="ent11_left" type="box" pos="-0.285 0 0.16" size="0.015 0.218 0.16" rgba="0.083 0.2068 0.2278 1"/>
      <geom name="ent11_right" type="box" pos="0.285 0 0.16" size="0.015 0.218 0.16" rgba="0.083 0.2068 0.2278 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.27 0.188 0.015" rgba="0.083 0.2068 0.2278 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.27 0.188 0.015" rgba="0.083 0.2068 0.2278 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.3 0.218 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.3 0.218 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.3 0.015 0.16" size="0.3 0.015 0.16" rgba="0.0706 0.1758 0.1936 1"/>
      </body>
    </body>
    <body name="ent12" pos="0.278 0.4 0" euler="0 0 -1.5708">
      <geom name="ent12_back" type="box" pos="0 -0.263 0.425" size="0.334 0.015 0.425" rgba="0.6433 0.5352 0.4137 1"/>
      <geom name="ent12_left" type="box" pos="-0.319 0 0.425" size="0.015 0.278 0.425" rgba="0.6433 0.5352 0.4137 1"/>
      <geom name="ent12_right" type="box" pos="0.319 0 0.425" size="0.015 0.278 0.425" rgba="0.6433 0.5352 0.4137 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.304 0.248 0.015" rgba="0.6433 0.5352 0.4137 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.304 0.248 0.015" rgba="0.6433 0.5352 0.4137 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.334 0.278 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.334 0.278 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.334 0.015 0.425" size="0.334 0.015 0.425" rgba="0.5468 0.4549 0.3516 1"/>
      </body>
    </body>
    <body name="ent13" pos="0.2335 6 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2185 0.35" size="0.257 0.015 0.35" rgba="0.4941 0.4172 0.3632 1"/>
      <geom name="ent13_left" type="box" pos="-0.242 0 0.35" size="0.015 0.2335 0.35" rgba="0.4941 0.4172 0.3632 1"/>
      <geom name="ent13_right" type="box" pos="0.242 0 0.35" size="0.015 0.2335 0.35" rgba="0.4941 0.4172 0.3632 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.227 0.2035 0.015" rgba="0.4941 0.4172 0.3632 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.227 0.2035 0.015" rgba="0.4941 0.4172 0.3632 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.257 0.2335 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2485 0.35" size="0.257 0.015 0.35" rgba="0.42 0.3546 0.3087 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.197 0.2035 0.015" rgba="0.3459 0.292 0.2542 1"/>
      </body>
    </body>
    <body name="ent14" pos="4.8 0.2565 0" euler="0 0 0">
      <geom name="ent14_back" type="box" pos="0 -0.2415 0.35" size="0.2825 0.015 0.35" rgba="0.6023 0.4817 0.3257 1"/>
      <geom name="ent14_left" type="box" pos="-0.2675 0 0.35" size="0.015 0.2565 0.35" rgba="0.6023 0.4817 0.3257 1"/>
      <geom name="ent14_right" type="box" pos="0.2675 0 0.35" size="0.015 0.2565 0.35" rgba="0.6023 0.4817 0.3257 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.2525 0.2265 0.015" rgba="0.6023 0.4817 0.3257 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.2525 0.2265 0.015" rgba="0.6023 0.4817 0.3257 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.2825 0.2565 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.2715 0.35" size="0.2825 0.015 0.35" rgba="0.5119 0.4094 0.2768 1"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.2225 0.2265 0.015" rgba="0.4216 0.3372 0.228 1"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="5.009 1.25 0.96" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0425 0.1065 0.16" rgba="0.6963 0.73 0.7707 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0425 0.1065 0.16" rgba="0.6963 0.73 0.7707 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.494 5.05 0.0715" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.0415 0.0415 0.0415" rgba="0.7834 0.0209 0.062 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.0415 0.0415 0.0415" rgba="0.7834 0.0209 0.062 1"/>
    </body>
    <body name="ent17" mocap="true" pos="5.38 2.725 0.9545" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.0885 0.0885 0.0345" rgba="0.2369 0.5213 0.8309 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.0885 0.0885 0.0345" rgba="0.2369 0.5213 0.8309 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.0535 2.744 0.8175" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0525 0.0525 0.0575" rgba="0.889 0.9588 0.8711 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0525 0.0525 0.0575" rgba="0.889 0.9588 0.8711 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.15 6 0.1005" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.1595 0.021 0.0105" rgba="0.6747 0.707 0.7014 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.1595 0.021 0.0105" rgba="0.6747 0.707 0.7014 1"/>
    </body>
    <body name="ent20" mocap="true" pos="5.088 2.725 0.9585" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.055 0.0385 0.0385" rgba="0.5611 0.3817 0.2112 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.055 0.0385 0.0385" rgba="0.5611 0.3817 0.2112 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.7565 6.041 0.936" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.1315 0.1315 0.016" rgba="0.98 0.8906 0.9302 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.1315 0.1315 0.016" rgba="0.98 0.8906 0.9302 1"/>
    </body>
    <body name="ent22" mocap="true" pos="1.0535 3.956 0.7895" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0245 0.0245 0.0295" rgba="0.9429 0.9338 0.9043 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0245 0.0245 0.0295" rgba="0.9429 0.9338 0.9043 1"/>
    </body>
    <body name="ent23" mocap="true" pos="1.7465 3.956 0.7915" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.026 0.026 0.0315" rgba="0.9284 0.9117 0.8288 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.026 0.026 0.0315" rgba="0.9284 0.9117 0.8288 1"/>
    </body>
    <body name="ent24" mocap="true" pos="5.088 3.45 0.929" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.083 0.014 0.009" rgba="0.6854 0.6903 0.7501 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.083 0.014 0.009" rgba="0.6854 0.6903 0.7501 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.3435 6.38 0.9505" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.1525 0.0405 0.0305" rgba="0.3755 0.3439 0.3466 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.1525 0.0405 0.0305" rgba="0.3755 0.3439 0.3466 1"/>
    </body>
    <body name="ent26" mocap="true" pos="1.0535 3.35 0.8125" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0265 0.0265 0.0525" rgba="0.2168 0.1503 0.1001 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0265 0.0265 0.0525" rgba="0.2168 0.1503 0.1001 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.494 5.258 0.0575" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.023 0.023 0.0275" rgba="0.9482 0.8741 0.7912 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.023 0.023 0.0275" rgba="0.9482 0.8741 0.7912 1"/>
    </body>
    <body name="ent28" mocap="true" pos="1.55 6.041 0.97" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.025 0.025 0.05" rgba="0.9172 0.98 0.9541 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.025 0.025 0.05" rgba="0.9172 0.98 0.9541 1"/>
    </body>
    <body name="ent29" mocap="true" pos="1.55 6.38 0.9385" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0465 0.0325 0.0185" rgba="0.98 0.8343 0.1672 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0465 0.0325 0.0185" rgba="0.98 0.8343 0.1672 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.15 0.4 0.094" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.043 0.043 0.064" rgba="0.7374 0.8001 0.9328 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.043 0.043 0.064" rgba="0.7374 0.8001 0.9328 1"/>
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
    <text name="lacma.seed" data="0"/>
    <text name="lacma.size" data="5.5 6.5"/>
    <text name="lacma.ent00" data="CounterTop"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="StoveBurner"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="DiningTable"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent10" data="Fridge"/>
    <text name="lacma.ent11" data="Microwave"/>
    <text name="lacma.ent12" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=0"/>
    <text name="lacma.ent16" data="Apple on=ent10 spot=0"/>
    <text name="lacma.ent17" data="Bowl on=ent00 spot=4"/>
    <text name="lacma.ent18" data="Mug on=ent04 spot=1"/>
    <text name="lacma.ent19" data="Knife on=ent13 spot=3"/>
    <text name="lacma.ent20" data="Potato on=ent00 spot=1"/>
    <text name="lacma.ent21" data="Plate on=ent03 spot=2"/>
    <text name="lacma.ent22" data="Egg on=ent04 spot=2"/>
    <text name="lacma.ent23" data="Egg on=ent04 spot=5"/>
    <text name="lacma.ent24" data="Fork on=ent00 spot=0"/>
    <text name="lacma.ent25" data="Ladle on=ent03 spot=4"/>
    <text name="lacma.ent26" data="PepperShaker on=ent04 spot=0"/>
    <text name="lacma.ent27" data="Egg on=ent10 spot=1"/>
    <text name="lacma.ent28" data="SaltShaker on=ent03 spot=0"/>
    <text name="lacma.ent29" data="DishSponge on=ent03 spot=3"/>
    <text name="lacma.ent30" data="Cup on=ent12 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1 4.5 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
