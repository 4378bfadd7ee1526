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
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.43 0.3335 0.45" rgba="0.2769 0.2739 0.256 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.4 0.3035 0.01" rgba="0.2215 0.2191 0.2048 1"/>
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
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.328 0.292 0.015" rgba="0.9293 0.9459 0.8707 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.358 0.322 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.358 0.322 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="43.28" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.358 0.015 0.9" size="0.358 0.015 0.9" rgba="0.7899 0.804 0.7401 1" mass="1"/>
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
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="42.33" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.3 0.015 0.16" size="0.3 0.015 0.16" rgba="0.0706 0.1758 0.1936 1" mass="1"/>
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
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="42.87" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.334 0.015 0.425" size="0.334 0.015 0.425" rgba="0.5468 0.4549 0.3516 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="4.8 6.2665 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.2185 0.35" size="0.257 0.015 0.35" rgba="0.6023 0.4817 0.3257 1"/>
      <geom name="ent13_left" type="box" pos="-0.242 0 0.35" size="0.015 0.2335 0.35" rgba="0.6023 0.4817 0.3257 1"/>
      <geom name="ent13_right" type="box" pos="0.242 0 0.35" size="0.015 0.2335 0.35" rgba="0.6023 0.4817 0.3257 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.227 0.2035 0.015" rgba="0.6023 0.4817 0.3257 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.227 0.2035 0.015" rgba="0.6023 0.4817 0.3257 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.257 0.2335 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2485 0.35" size="0.257 0.015 0.35" rgba="0.5119 0.4094 0.2768 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.197 0.2035 0.015" rgba="0.4216 0.3372 0.228 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="0.27 1.6 0" euler="0 0 -1.5708">
      <geom name="ent14_back" type="box" pos="0 -0.255 0.35" size="0.297 0.015 0.35" rgba="0.603 0.35 0.3521 1"/>
      <geom name="ent14_left" type="box" pos="-0.282 0 0.35" size="0.015 0.27 0.35" rgba="0.603 0.35 0.3521 1"/>
      <geom name="ent14_right" type="box" pos="0.282 0 0.35" size="0.015 0.27 0.35" rgba="0.603 0.35 0.3521 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.267 0.24 0.015" rgba="0.603 0.35 0.3521 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.267 0.24 0.015" rgba="0.603 0.35 0.3521 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.297 0.27 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.285 0.35" size="0.297 0.015 0.35" rgba="0.5126 0.2975 0.2993 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.237 0.24 0.015" rgba="0.4221 0.245 0.2465 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="5.2572 1.25 0.935" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.036 0.09 0.135" rgba="0.7374 0.6869 0.8213 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.036 0.09 0.135" rgba="0.7374 0.6869 0.8213 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.3977 6.2105 0.959" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.039 0.039 0.039" rgba="0.836 0.1246 0.089 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.039 0.039 0.039" rgba="0.836 0.1246 0.089 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.0932 6.2105 0.9575" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.0965 0.0965 0.0375" rgba="0.3496 0.4747 0.857 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.0965 0.0965 0.0375" rgba="0.3496 0.4747 0.857 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.6333 2.866 0.8115" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.047 0.047 0.0515" rgba="0.9794 0.8589 0.8111 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.047 0.047 0.0515" rgba="0.9794 0.8589 0.8111 1"/>
    </body>
    <body name="ent19" mocap="true" pos="1.6333 3.35 0.769" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.137 0.0185 0.009" rgba="0.7421 0.7317 0.6906 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.137 0.0185 0.009" rgba="0.7421 0.7317 0.6906 1"/>
    </body>
    <body name="ent20" mocap="true" pos="5.234 2.7458 0.954" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.049 0.034 0.034" rgba="0.5873 0.4764 0.2429 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.049 0.034 0.034" rgba="0.5873 0.4764 0.2429 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.3113 6.2105 0.9355" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.127 0.127 0.0155" rgba="0.98 0.9284 0.9417 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.127 0.127 0.0155" rgba="0.98 0.9284 0.9417 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.176 5.05 0.879" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0245 0.0245 0.029" rgba="0.8876 0.8725 0.8154 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0245 0.0245 0.029" rgba="0.8876 0.8725 0.8154 1"/>
    </body>
    <body name="ent23" mocap="true" pos="1.1667 2.866 0.818" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.1205 0.058 0.058" rgba="0.8623 0.7255 0.3939 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.1205 0.058 0.058" rgba="0.8623 0.7255 0.3939 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.7023 6.2105 0.9835" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.1325 0.0635 0.0635" rgba="0.8915 0.6655 0.4168 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.1325 0.0635 0.0635" rgba="0.8915 0.6655 0.4168 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.0068 6.2105 0.9355" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.1295 0.1295 0.0155" rgba="0.8823 0.9482 0.9041 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.1295 0.1295 0.0155" rgba="0.8823 0.9482 0.9041 1"/>
    </body>
    <body name="ent26" mocap="true" pos="1.1667 3.35 0.788" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.139 0.037 0.028" rgba="0.301 0.3456 0.2672 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.139 0.037 0.028" rgba="0.301 0.3456 0.2672 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.402 0.1973 0.093" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.042 0.042 0.063" rgba="0.6438 0.9244 0.9343 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.042 0.042 0.063" rgba="0.6438 0.9244 0.9343 1"/>
    </body>
    <body name="ent28" mocap="true" pos="1.6333 3.834 0.7985" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0385 0.0385 0.0385" rgba="0.8555 0.0399 0.1374 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0385 0.0385 0.0385" rgba="0.8555 0.0399 0.1374 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.11 1.7185 0.0995" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0845 0.014 0.0095" rgba="0.6771 0.7746 0.7624 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0845 0.014 0.0095" rgba="0.6771 0.7746 0.7624 1"/>
    </body>
    <body name="ent30" mocap="true" pos="5.234 3.0275 0.931" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.164 0.044 0.011" rgba="0.22 0.231 0.2034 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.164 0.044 0.011" rgba="0.22 0.231 0.2034 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.7887 6.2105 0.9875" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.077 0.077 0.0675" rgba="0.4705 0.7022 0.3781 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.077 0.077 0.0675" rgba="0.4705 0.7022 0.3781 1"/>
    </body>
    <body name="ent32" mocap="true" pos="1.1667 3.834 0.7705" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.1575 0.021 0.0105" rgba="0.6776 0.7226 0.731 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.1575 0.021 0.0105" rgba="0.6776 0.7226 0.731 1"/>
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
    <text name="lacma.ent15" data="Faucet on=ent01 spot=3"/>
    <text name="lacma.ent16" data="Apple on=ent03 spot=1"/>
    <text name="lacma.ent17" data="Bowl on=ent03 spot=3"/>
    <text name="lacma.ent18" data="Mug on=ent04 spot=4"/>
    <text name="lacma.ent19" data="Knife on=ent04 spot=3"/>
    <text name="lacma.ent20" data="Potato on=ent00 spot=4"/>
    <text name="lacma.ent21" data="Plate on=ent03 spot=4"/>
    <text name="lacma.ent22" data="Egg on=ent10 spot=3"/>
    <text name="lacma.ent23" data="Bread on=ent04 spot=1"/>
    <text name="lacma.ent24" data="Bread on=ent03 spot=0"/>
    <text name="lacma.ent25" data="Plate on=ent03 spot=2"/>
    <text name="lacma.ent26" data="Ladle on=ent04 spot=0"/>
    <text name="lacma.ent27" data="Cup on=ent12 spot=2"/>
    <text name="lacma.ent28" data="Apple on=ent04 spot=5"/>
    <text name="lacma.ent29" data="Fork on=ent14 spot=4"/>
    <text name="lacma.ent30" data="Spatula on=ent00 spot=2"/>
    <text name="lacma.ent31" data="Lettuce on=ent03 spot=5"/>
    <text name="lacma.ent32" data="Knife on=ent04 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.75 3.5 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
