<mujoco model="kitchen_031">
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
    <light name="sun" directional="true" pos="2.625 2.375 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.625 2.375 0" size="0 0 0.05" rgba="0.7325 0.6982 0.6267 1"/>
    <geom name="wall_s" type="box" pos="2.625 -0.05 1.3" size="2.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8674 0.7896 0.7513 1"/>
    <geom name="wall_n" type="box" pos="2.625 4.8 1.3" size="2.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8674 0.7896 0.7513 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.375 1.3" size="0.05 2.375 1.3" contype="0" conaffinity="1" rgba="0.8674 0.7896 0.7513 1"/>
    <geom name="wall_e" type="box" pos="5.3 2.375 1.3" size="0.05 2.375 1.3" contype="0" conaffinity="1" rgba="0.8674 0.7896 0.7513 1"/>
    <geom name="ceiling" type="box" pos="2.625 2.375 2.65" size="2.725 2.475 0.05" group="1" rgba="0.9108 0.8291 0.7888 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.2 4.4705 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="0.805 0.2795 0.44" rgba="0.7966 0.7379 0.7592 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="0.805 0.2795 0.02" rgba="0.6373 0.5903 0.6074 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="0.805 0.2795 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.6 0.2645 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.384 0.2645 0.4" rgba="0.8131 0.9284 0.8823 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2045 0.46" size="0.384 0.06 0.46" rgba="0.6505 0.7427 0.7058 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.384 0.2645 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="4.9195 2.15 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.4265 0.3305 0.45" rgba="0.1592 0.2646 0.2272 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.3965 0.3005 0.01" rgba="0.1274 0.2117 0.1818 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.4265 0.3305 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.2655 1.55 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.5285 0.2655 0.44" rgba="0.7382 0.7643 0.7348 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.5285 0.2655 0.02" rgba="0.5906 0.6115 0.5879 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.5285 0.2655 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.5 2.4 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.7575 0.487 0.025" rgba="0.5711 0.3471 0.1317 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.4545 0.2922 0.355" rgba="0.4568 0.2777 0.1054 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.7575 0.487 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.176 3.5 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.176 0.176 0.26" rgba="0.2565 0.4106 0.3196 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1584 0.1584 0.015" rgba="0.2052 0.3285 0.2557 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.176 0.176 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3.2 0.349 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.334 0.9" size="0.3875 0.015 0.9" rgba="0.9173 0.9048 0.8644 1"/>
      <geom name="ent10_left" type="box" pos="-0.3725 0 0.9" size="0.015 0.349 0.9" rgba="0.9173 0.9048 0.8644 1"/>
      <geom name="ent10_right" type="box" pos="0.3725 0 0.9" size="0.015 0.349 0.9" rgba="0.9173 0.9048 0.8644 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.3575 0.319 0.015" rgba="0.9173 0.9048 0.8644 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.3575 0.319 0.015" rgba="0.9173 0.9048 0.8644 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.3875 0.349 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3875 0.349 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="43.82" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3875 0.015 0.9" size="0.3875 0.015 0.9" rgba="0.7797 0.7691 0.7348 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="2.6695 4.565 0.92" euler="0 0 3.1416">
      <geom name="ent11_back" type="box" pos="0 -0.17 0.16" size="0.2545 0.015 0.16" rgba="0.1891 0.0928 0.2234 1"/>
      <geom name="ent11_left" type="box" pos="-0.2395 0 0.16" size="0.015 0.185 0.16" rgba="0.1891 0.0928 0.2234 1"/>
      <geom name="ent11_right" type="box" pos="0.2395 0 0.16" size="0.015 0.185 0.16" rgba="0.1891 0.0928 0.2234 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.2245 0.155 0.015" rgba="0.1891 0.0928 0.2234 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2245 0.155 0.015" rgba="0.1891 0.0928 0.2234 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.2545 0.185 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2545 0.185 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.69" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2545 0.015 0.16" size="0.2545 0.015 0.16" rgba="0.1608 0.0789 0.1899 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="0.235 2.55 0" euler="0 0 -1.5708">
      <geom name="ent12_back" type="box" pos="0 -0.22 0.425" size="0.282 0.015 0.425" rgba="0.5796 0.4964 0.4253 1"/>
      <geom name="ent12_left" type="box" pos="-0.267 0 0.425" size="0.015 0.235 0.425" rgba="0.5796 0.4964 0.4253 1"/>
      <geom name="ent12_right" type="box" pos="0.267 0 0.425" size="0.015 0.235 0.425" rgba="0.5796 0.4964 0.4253 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.252 0.205 0.015" rgba="0.5796 0.4964 0.4253 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.252 0.205 0.015" rgba="0.5796 0.4964 0.4253 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.282 0.235 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.282 0.235 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="42.07" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.282 0.015 0.425" size="0.282 0.015 0.425" rgba="0.4926 0.4219 0.3615 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="5.016 1 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.219 0.35" size="0.2575 0.015 0.35" rgba="0.5652 0.4153 0.2669 1"/>
      <geom name="ent13_left" type="box" pos="-0.2425 0 0.35" size="0.015 0.234 0.35" rgba="0.5652 0.4153 0.2669 1"/>
      <geom name="ent13_right" type="box" pos="0.2425 0 0.35" size="0.015 0.234 0.35" rgba="0.5652 0.4153 0.2669 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2275 0.204 0.015" rgba="0.5652 0.4153 0.2669 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2275 0.204 0.015" rgba="0.5652 0.4153 0.2669 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2575 0.234 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.249 0.35" size="0.2575 0.015 0.35" rgba="0.4804 0.353 0.2269 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.1975 0.204 0.015" rgba="0.3956 0.2907 0.1868 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="2.05 4.5115 0" euler="0 0 3.1416">
      <geom name="ent14_back" type="box" pos="0 -0.2235 0.35" size="0.2625 0.015 0.35" rgba="0.5564 0.3922 0.2943 1"/>
      <geom name="ent14_left" type="box" pos="-0.2475 0 0.35" size="0.015 0.2385 0.35" rgba="0.5564 0.3922 0.2943 1"/>
      <geom name="ent14_right" type="box" pos="0.2475 0 0.35" size="0.015 0.2385 0.35" rgba="0.5564 0.3922 0.2943 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.2325 0.2085 0.015" rgba="0.5564 0.3922 0.2943 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.2325 0.2085 0.015" rgba="0.5564 0.3922 0.2943 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.2625 0.2385 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.2535 0.35" size="0.2625 0.015 0.35" rgba="0.473 0.3333 0.2501 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.2025 0.2085 0.015" rgba="0.3895 0.2745 0.206 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="0.6 0.4267 0.938" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.037 0.092 0.138" rgba="0.7721 0.7778 0.8595 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.037 0.092 0.138" rgba="0.7721 0.7778 0.8595 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.995 2.6435 0.797" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.037 0.037 0.037" rgba="0.7988 0.1119 0.1606 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.037" rgba="0.7988 0.1119 0.1606 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.5 2.6435 0.7975" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.096 0.096 0.0375" rgba="0.3061 0.4778 0.7837 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.096 0.096 0.0375" rgba="0.3061 0.4778 0.7837 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.005 2.6435 0.816" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.051 0.051 0.056" rgba="0.9166 0.9551 0.8668 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.051 0.051 0.056" rgba="0.9166 0.9551 0.8668 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.1327 1.9023 0.9295" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.142 0.019 0.0095" rgba="0.629 0.7416 0.7757 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.142 0.019 0.0095" rgba="0.629 0.7416 0.7757 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.3983 1.9023 0.9525" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0465 0.0325 0.0325" rgba="0.6208 0.4269 0.2414 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0465 0.0325 0.0325" rgba="0.6208 0.4269 0.2414 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.1327 1.55 0.9355" euler="0 0 -1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.131 0.131 0.0155" rgba="0.962 0.8834 0.98 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.131 0.131 0.0155" rgba="0.962 0.8834 0.98 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.2 4.3307 0.9505" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0255 0.0255 0.0305" rgba="0.8846 0.9689 0.8692 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0255 0.0255 0.0305" rgba="0.8846 0.9689 0.8692 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.2 4.6103 1.04" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.109 0.0875 0.12" rgba="0.6382 0.6263 0.6796 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.109 0.0875 0.12" rgba="0.6382 0.6263 0.6796 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.3983 1.1977 0.958" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0975 0.0975 0.038" rgba="0.2801 0.557 0.8565 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0975 0.0975 0.038" rgba="0.2801 0.557 0.8565 1"/>
    </body>
    <body name="ent25" mocap="true" pos="1.995 2.1565 0.79" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.149 0.04 0.03" rgba="0.2708 0.3467 0.3469 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.149 0.04 0.03" rgba="0.2708 0.3467 0.3469 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.7367 4.6103 0.952" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.1605 0.043 0.032" rgba="0.3431 0.3008 0.2675 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.1605 0.043 0.032" rgba="0.3431 0.3008 0.2675 1"/>
    </body>
    <body name="ent27" mocap="true" pos="1.9487 4.3725 0.097" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.0945 0.014 0.007" rgba="0.7551 0.7232 0.824 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.0945 0.014 0.007" rgba="0.7551 0.7232 0.824 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.1327 1.1977 1.007" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.034 0.034 0.087" rgba="0.342 0.7279 0.3826 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.034 0.034 0.087" rgba="0.342 0.7279 0.3826 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.3983 1.55 0.9295" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.081 0.019 0.0095" rgba="0.7858 0.827 0.7712 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.081 0.019 0.0095" rgba="0.7858 0.827 0.7712 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.005 2.1565 0.77" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.15 0.04 0.01" rgba="0.1245 0.2085 0.2404 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.15 0.04 0.01" rgba="0.1245 0.2085 0.2404 1"/>
    </body>
    <body name="ent31" mocap="true" pos="1.9487 4.6505 0.1" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.09 0.015 0.01" rgba="0.6873 0.7135 0.8025 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.09 0.015 0.01" rgba="0.6873 0.7135 0.8025 1"/>
    </body>
    <body name="ent32" mocap="true" pos="4.88 1.0988 0.0995" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.0805 0.019 0.0095" rgba="0.6876 0.7658 0.835 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.0805 0.019 0.0095" rgba="0.6876 0.7658 0.835 1"/>
    </body>
    <body name="ent33" mocap="true" pos="3.7367 4.3307 0.974" euler="0 0 3.1416">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.027 0.027 0.054" rgba="0.9092 0.9397 0.8842 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.027 0.027 0.054" rgba="0.9092 0.9397 0.8842 1"/>
    </body>
    <body name="ent34" mocap="true" pos="0.3375 2.55 0.0655" euler="0 0 -1.5708">
      <geom name="ent34_box" type="box" pos="0 0 -50" size="0.092 0.092 0.0355" rgba="0.2618 0.5215 0.7761 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 0" size="0.092 0.092 0.0355" rgba="0.2618 0.5215 0.7761 1"/>
    </body>
    <body name="ent35" mocap="true" pos="2.5 2.1565 0.7695" euler="0 0 0">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.143 0.019 0.0095" rgba="0.6326 0.6473 0.8296 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.143 0.019 0.0095" rgba="0.6326 0.6473 0.8296 1"/>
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
    <text name="lacma.seed" data="31"/>
    <text name="lacma.size" data="5.25 4.75"/>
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
    <text name="lacma.ent16" data="Apple on=ent04 spot=1"/>
    <text name="lacma.ent17" data="Bowl on=ent04 spot=0"/>
    <text name="lacma.ent18" data="Mug on=ent04 spot=2"/>
    <text name="lacma.ent19" data="Knife on=ent03 spot=4"/>
    <text name="lacma.ent20" data="Potato on=ent03 spot=1"/>
    <text name="lacma.ent21" data="Plate on=ent03 spot=3"/>
    <text name="lacma.ent22" data="Egg on=ent00 spot=0"/>
    <text name="lacma.ent23" data="Kettle on=ent00 spot=3"/>
    <text name="lacma.ent24" data="Bowl on=ent03 spot=2"/>
    <text name="lacma.ent25" data="Ladle on=ent04 spot=4"/>
    <text name="lacma.ent26" data="Ladle on=ent00 spot=4"/>
    <text name="lacma.ent27" data="ButterKnife on=ent14 spot=1"/>
    <text name="lacma.ent28" data="SoapBottle on=ent03 spot=5"/>
    <text name="lacma.ent29" data="Spoon on=ent03 spot=0"/>
    <text name="lacma.ent30" data="Spatula on=ent04 spot=5"/>
    <text name="lacma.ent31" data="Fork on=ent14 spot=5"/>
    <text name="lacma.ent32" data="Spoon on=ent13 spot=1"/>
    <text name="lacma.ent33" data="SaltShaker on=ent00 spot=1"/>
    <text name="lacma.ent34" data="Bowl on=ent12 spot=0"/>
    <text name="lacma.ent35" data="Knife on=ent04 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.5 2.25 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
