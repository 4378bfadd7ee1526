<mujoco model="bedroom_023">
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
    <light name="sun" directional="true" pos="2.25 3 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.25 3 0" size="0 0 0.05" rgba="0.6124 0.5349 0.383 1"/>
    <geom name="wall_s" type="box" pos="2.25 -0.05 1.3" size="2.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.9081 0.8185 0.838 1"/>
    <geom name="wall_n" type="box" pos="2.25 6.05 1.3" size="2.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.9081 0.8185 0.838 1"/>
    <geom name="wall_w" type="box" pos="-0.05 3 1.3" size="0.05 3 1.3" contype="0" conaffinity="1" rgba="0.9081 0.8185 0.838 1"/>
    <geom name="wall_e" type="box" pos="4.55 3 1.3" size="0.05 3 1.3" contype="0" conaffinity="1" rgba="0.9081 0.8185 0.838 1"/>
    <geom name="ceiling" type="box" pos="2.25 3 2.65" size="2.35 3.1 0.05" group="1" rgba="0.9535 0.8595 0.8799 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.5205 4.4 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.7835 0.9295 0.3" rgba="0.8541 0.9203 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.9295 0.5" size="0.7835 0.05 0.5" rgba="0.6833 0.7362 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.7835 0.9795 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="2.15 0.348 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.696 0.348 0.025" rgba="0.491 0.3125 0.3255 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.4176 0.2088 0.35" rgba="0.3928 0.25 0.2604 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.696 0.348 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.55 5.7785 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.4875 0.2215 0.43" rgba="0.4702 0.3088 0.2555 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.4875 0.2215 0.02" rgba="0.3762 0.2471 0.2044 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.4875 0.2215 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="4.232 2 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.268 0.268 0.025" rgba="0.6496 0.431 0.2826 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1608 0.1608 0.275" rgba="0.5197 0.3448 0.2261 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.268 0.268 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.2 0.25 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.2 0.2 0.26" rgba="0.2605 0.4007 0.2814 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.18 0.18 0.015" rgba="0.2084 0.3206 0.2251 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.2 0.2 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.4285 4.7 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 0.1 0.225" size="0.4285 0.3285 0.225" rgba="0.6777 0.3333 0.2396 1"/>
      <geom name="ent05_v1" type="box" pos="0 -0.3285 0.4" size="0.4285 0.1 0.4" rgba="0.5421 0.2666 0.1917 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.4" size="0.4285 0.4285 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="3.05 5.7385 0" euler="0 0 3.1416">
      <geom name="ent06_v0" type="box" pos="0 0 0.575" size="0.2615 0.2615 0.025" rgba="0.5321 0.5234 0.326 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.275" size="0.1569 0.1569 0.275" rgba="0.4257 0.4188 0.2608 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.3" size="0.2615 0.2615 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.2315 2.9 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.2165 0.275" size="0.2315 0.015 0.275" rgba="0.2755 0.403 0.4759 1"/>
      <geom name="ent10_left" type="box" pos="-0.2165 0 0.275" size="0.015 0.2315 0.275" rgba="0.2755 0.403 0.4759 1"/>
      <geom name="ent10_right" type="box" pos="0.2165 0 0.275" size="0.015 0.2315 0.275" rgba="0.2755 0.403 0.4759 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.535" size="0.2015 0.2015 0.015" rgba="0.2755 0.403 0.4759 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2015 0.2015 0.015" rgba="0.2755 0.403 0.4759 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.275" size="0.2315 0.2315 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2315 0.2315 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.4" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2315 0.015 0.275" size="0.2315 0.015 0.275" rgba="0.2342 0.3426 0.4045 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="2.15 5.7445 0" euler="0 0 3.1416">
      <geom name="ent11_back" type="box" pos="0 -0.2405 0.425" size="0.3065 0.015 0.425" rgba="0.6034 0.495 0.2919 1"/>
      <geom name="ent11_left" type="box" pos="-0.2915 0 0.425" size="0.015 0.2555 0.425" rgba="0.6034 0.495 0.2919 1"/>
      <geom name="ent11_right" type="box" pos="0.2915 0 0.425" size="0.015 0.2555 0.425" rgba="0.6034 0.495 0.2919 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.835" size="0.2765 0.2255 0.015" rgba="0.6034 0.495 0.2919 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2765 0.2255 0.015" rgba="0.6034 0.495 0.2919 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.425" size="0.3065 0.2555 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.3065 0.2555 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="42.43" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.3065 0.015 0.425" size="0.3065 0.015 0.425" rgba="0.5129 0.4208 0.2481 1" mass="1"/>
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
    <body name="ent13" pos="3.4 0.243 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.228 0.35" size="0.2675 0.015 0.35" rgba="0.573 0.4033 0.2272 1"/>
      <geom name="ent13_left" type="box" pos="-0.2525 0 0.35" size="0.015 0.243 0.35" rgba="0.573 0.4033 0.2272 1"/>
      <geom name="ent13_right" type="box" pos="0.2525 0 0.35" size="0.015 0.243 0.35" rgba="0.573 0.4033 0.2272 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2375 0.213 0.015" rgba="0.573 0.4033 0.2272 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2375 0.213 0.015" rgba="0.573 0.4033 0.2272 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2675 0.243 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.258 0.35" size="0.2675 0.015 0.35" rgba="0.4871 0.3428 0.1931 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2075 0.213 0.015" rgba="0.4011 0.2823 0.159 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="0.2385 0.95 0" euler="0 0 -1.5708">
      <geom name="ent14_back" type="box" pos="0 -0.2235 0.35" size="0.262 0.015 0.35" rgba="0.5982 0.3788 0.2273 1"/>
      <geom name="ent14_left" type="box" pos="-0.247 0 0.35" size="0.015 0.2385 0.35" rgba="0.5982 0.3788 0.2273 1"/>
      <geom name="ent14_right" type="box" pos="0.247 0 0.35" size="0.015 0.2385 0.35" rgba="0.5982 0.3788 0.2273 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.232 0.2085 0.015" rgba="0.5982 0.3788 0.2273 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.232 0.2085 0.015" rgba="0.5982 0.3788 0.2273 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.262 0.2385 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.2535 0.35" size="0.262 0.015 0.35" rgba="0.5085 0.3219 0.1932 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.202 0.2085 0.015" rgba="0.4187 0.2651 0.1591 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="1.686 0.174 0.981" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.113 0.113 0.231" rgba="0.8959 0.9112 0.6748 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.113 0.113 0.231" rgba="0.8959 0.9112 0.6748 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.614 0.174 0.7705" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.113 0.082 0.0205" rgba="0.5915 0.2713 0.2126 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.113 0.082 0.0205" rgba="0.5915 0.2713 0.2126 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.55 5.6678 0.9075" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0405 0.0765 0.0075" rgba="0.0557 0.0682 0.141 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0405 0.0765 0.0075" rgba="0.0557 0.0682 0.141 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.15 0.174 0.81" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0545 0.0545 0.06" rgba="0.9174 0.8905 0.8358 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0545 0.0545 0.06" rgba="0.9174 0.8905 0.8358 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.1808 5.5642 0.6475" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.057 0.0335 0.0475" rgba="0.8137 0.2562 0.1979 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.057 0.0335 0.0475" rgba="0.8137 0.2562 0.1979 1"/>
    </body>
    <body name="ent20" mocap="true" pos="4.0533 1.866 0.6055" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.091 0.0055 0.0055" rgba="0.8715 0.8354 0.1045 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.091 0.0055 0.0055" rgba="0.8715 0.8354 0.1045 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.2963 0.243 0.095" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0595 0.0595 0.005" rgba="0.8557 0.8337 0.9018 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0595 0.0595 0.005" rgba="0.8557 0.8337 0.9018 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.8508 4.0082 0.657" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.214 0.1665 0.057" rgba="0.9123 0.8001 0.5969 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.214 0.1665 0.057" rgba="0.9123 0.8001 0.5969 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.875 5.6678 1.04" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.07 0.07 0.14" rgba="0.3512 0.5309 0.5695 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.07 0.07 0.14" rgba="0.3512 0.5309 0.5695 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.686 0.522 0.8705" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.058 0.058 0.1205" rgba="0.8159 0.6959 0.639 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.058 0.058 0.1205" rgba="0.8159 0.6959 0.639 1"/>
    </body>
    <body name="ent25" mocap="true" pos="3.5037 0.101 0.0975" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.024 0.024 0.0075" rgba="0.7009 0.6198 0.1585 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.024 0.024 0.0075" rgba="0.7009 0.6198 0.1585 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.5037 0.385 0.095" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0605 0.0605 0.005" rgba="0.8522 0.9003 0.8566 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0605 0.0605 0.005" rgba="0.8522 0.9003 0.8566 1"/>
    </body>
    <body name="ent27" mocap="true" pos="4.4107 2.134 0.7405" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0705 0.0705 0.1405" rgba="0.3373 0.5554 0.5729 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0705 0.0705 0.1405" rgba="0.3373 0.5554 0.5729 1"/>
    </body>
    <body name="ent28" mocap="true" pos="3.4705 4.7918 0.607" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.036 0.068 0.007" rgba="0.1727 0.0399 0.1082 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.036 0.068 0.007" rgba="0.1727 0.0399 0.1082 1"/>
    </body>
    <body name="ent29" mocap="true" pos="4.4107 1.866 0.608" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.042 0.079 0.008" rgba="0.0715 0.0996 0.1306 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.042 0.079 0.008" rgba="0.0715 0.0996 0.1306 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.1808 5.7385 0.611" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0375 0.0215 0.011" rgba="0.882 0.7307 0.3457 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0375 0.0215 0.011" rgba="0.882 0.7307 0.3457 1"/>
    </body>
    <body name="ent31" mocap="true" pos="2.614 0.522 0.7885" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.0985 0.0985 0.0385" rgba="0.3241 0.49 0.8289 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.0985 0.0985 0.0385" rgba="0.3241 0.49 0.8289 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.225 5.8892 0.91" euler="0 0 3.1416">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.0355 0.0205 0.01" rgba="0.9095 0.7651 0.3244 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.0355 0.0205 0.01" rgba="0.9095 0.7651 0.3244 1"/>
    </body>
    <body name="ent33" mocap="true" pos="2.8508 4.7918 0.615" euler="0 0 1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.1685 0.119 0.015" rgba="0.4092 0.326 0.329 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.1685 0.119 0.015" rgba="0.4092 0.326 0.329 1"/>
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
    <text name="lacma.seed" data="23"/>
    <text name="lacma.size" data="4.5 6"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="ArmChair"/>
    <text name="lacma.ent06" data="SideTable"/>
    <text name="lacma.ent10" data="Safe"/>
    <text name="lacma.ent11" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent01 spot=4"/>
    <text name="lacma.ent16" data="Book on=ent01 spot=5"/>
    <text name="lacma.ent17" data="CellPhone on=ent02 spot=0"/>
    <text name="lacma.ent18" data="Mug on=ent01 spot=3"/>
    <text name="lacma.ent19" data="AlarmClock on=ent06 spot=0"/>
    <text name="lacma.ent20" data="Pencil on=ent03 spot=0"/>
    <text name="lacma.ent21" data="CD on=ent13 spot=2"/>
    <text name="lacma.ent22" data="Pillow on=ent00 spot=0"/>
    <text name="lacma.ent23" data="Vase on=ent02 spot=1"/>
    <text name="lacma.ent24" data="Statue on=ent01 spot=1"/>
    <text name="lacma.ent25" data="Watch on=ent13 spot=5"/>
    <text name="lacma.ent26" data="CD on=ent13 spot=1"/>
    <text name="lacma.ent27" data="Vase on=ent03 spot=5"/>
    <text name="lacma.ent28" data="CellPhone on=ent00 spot=3"/>
    <text name="lacma.ent29" data="CellPhone on=ent03 spot=4"/>
    <text name="lacma.ent30" data="KeyChain on=ent06 spot=2"/>
    <text name="lacma.ent31" data="Bowl on=ent01 spot=2"/>
    <text name="lacma.ent32" data="KeyChain on=ent02 spot=5"/>
    <text name="lacma.ent33" data="Laptop on=ent00 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2 2.5 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
