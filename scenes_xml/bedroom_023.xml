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
    <body name="ent00" pos="0.9795 4.1 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.7835 0.9295 0.3" rgba="0.9015 0.8541 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.9295 0.5" size="0.7835 0.05 0.5" rgba="0.7212 0.6833 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.7835 0.9795 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="4.1465 4.05 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.7065 0.3535 0.025" rgba="0.4422 0.3866 0.2552 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.4239 0.2121 0.35" rgba="0.3537 0.3093 0.2041 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.7065 0.3535 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3.6 5.754 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.541 0.246 0.43" rgba="0.3595 0.2513 0.1685 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.541 0.246 0.02" rgba="0.2876 0.2011 0.1348 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.541 0.246 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="4.2375 2 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2625 0.2625 0.025" rgba="0.6496 0.431 0.2826 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1575 0.1575 0.275" rgba="0.5197 0.3448 0.2261 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2625 0.2625 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="4.3 5.05 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.2 0.2 0.26" rgba="0.3434 0.3683 0.2705 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.18 0.18 0.015" rgba="0.2747 0.2946 0.2164 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.2 0.2 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="1.95 0.3935 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 0.1 0.225" size="0.3935 0.2935 0.225" rgba="0.6651 0.365 0.2215 1"/>
      <geom name="ent05_v1" type="box" pos="0 -0.2935 0.4" size="0.3935 0.1 0.4" rgba="0.5321 0.292 0.1772 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.4" size="0.3935 0.3935 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.2315 2.9 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.2165 0.275" size="0.2315 0.015 0.275" rgba="0.2755 0.403 0.4759 1"/>
      <geom name="ent10_left" type="box" pos="-0.2165 0 0.275" size="0.015 0.2315 0.275" rgba="0.2755 0.403 0.4759 1"/>
      <geom name="ent10_right" type="box" pos="0.2165 0 0.275" size="0.015 0.2315 0.275" rgba="0.2755 0.403 0.4759 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.535" size="0.2015 0.2015 0.015" rgba="0.2755 0.403 0.4759 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2015 0.2015 0.015" rgba="0.2755 0.403 0.4759 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.275" size="0.2315 0.2315 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2315 0.2315 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2315 0.015 0.275" size="0.2315 0.015 0.275" rgba="0.2342 0.3426 0.4045 1"/>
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
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.3065 0.015 0.425" size="0.3065 0.015 0.425" rgba="0.5129 0.4208 0.2481 1"/>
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
    <body name="ent13" pos="3.4 0.243 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.228 0.35" size="0.2675 0.015 0.35" rgba="0.573 0.4033 0.2272 1"/>
      <geom name="ent13_left" type="box" pos="-0.2525 0 0.35" size="0.015 0.243 0.35" rgba="0.573 0.4033 0.2272 1"/>
      <geom name="ent13_right" type="box" pos="0.2525 0 0.35" size="0.015 0.243 0.35" rgba="0.573 0.4033 0.2272 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2375 0.213 0.015" rgba="0.573 0.4033 0.2272 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2375 0.213 0.015" rgba="0.573 0.4033 0.2272 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2675 0.243 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.258 0.35" size="0.2675 0.015 0.35" rgba="0.4871 0.3428 0.1931 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2075 0.213 0.015" rgba="0.4011 0.2823 0.159 1"/>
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
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.2535 0.35" size="0.262 0.015 0.35" rgba="0.5085 0.3219 0.1932 1"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.202 0.2085 0.015" rgba="0.4187 0.2651 0.1591 1"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="3.6 5.88 1.134" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1145 0.1145 0.234" rgba="0.8321 0.9234 0.626 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1145 0.1145 0.234" rgba="0.8321 0.9234 0.626 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.179 5.88 0.9205" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1125 0.0815 0.0205" rgba="0.6176 0.1522 0.1812 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1125 0.0815 0.0205" rgba="0.6176 0.1522 0.1812 1"/>
    </body>
    <body name="ent17" mocap="true" pos="4.095 1.8575 0.608" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.043 0.0805 0.008" rgba="0.1218 0.0727 0.1159 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.043 0.0805 0.008" rgba="0.1218 0.0727 0.1159 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.3065 5.639 0.089" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.054 0.054 0.059" rgba="0.9213 0.8915 0.9213 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.054 0.054 0.059" rgba="0.9213 0.8915 0.9213 1"/>
    </body>
    <body name="ent19" mocap="true" pos="4.38 2.1425 0.6475" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.057 0.0335 0.0475" rgba="0.8146 0.2878 0.1557 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.057 0.0335 0.0475" rgba="0.8146 0.2878 0.1557 1"/>
    </body>
    <body name="ent20" mocap="true" pos="4.38 4.05 0.755" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.0815 0.005 0.005" rgba="0.98 0.8174 0.0905 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.0815 0.005 0.005" rgba="0.98 0.8174 0.0905 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.15 1.032 0.095" euler="0 0 -1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.059 0.059 0.005" rgba="0.8122 0.8127 0.9137 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.059 0.059 0.005" rgba="0.8122 0.8127 0.9137 1"/>
    </body>
    <body name="ent22" mocap="true" pos="4.095 2 0.718" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0565 0.0565 0.118" rgba="0.8066 0.6215 0.6354 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0565 0.0565 0.118" rgba="0.8066 0.6215 0.6354 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.913 3.4635 0.8055" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.0505 0.0505 0.0555" rgba="0.892 0.8487 0.8557 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.0505 0.0505 0.0555" rgba="0.892 0.8487 0.8557 1"/>
    </body>
    <body name="ent24" mocap="true" pos="4.095 2.1425 0.654" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.049 0.049 0.054" rgba="0.8604 0.9123 0.8501 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.049 0.049 0.054" rgba="0.8604 0.9123 0.8501 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.17 3.4365 0.615" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.1695 0.1195 0.015" rgba="0.3505 0.309 0.4312 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.1695 0.1195 0.015" rgba="0.3505 0.309 0.4312 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.913 4.05 0.864" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.055 0.055 0.114" rgba="0.7219 0.7659 0.5959 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.055 0.055 0.114" rgba="0.7219 0.7659 0.5959 1"/>
    </body>
    <body name="ent27" mocap="true" pos="4.021 5.628 0.9525" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.105 0.063 0.0525" rgba="0.5758 0.7004 0.8509 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.105 0.063 0.0525" rgba="0.5758 0.7004 0.8509 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.3065 5.85 0.066" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.092 0.092 0.036" rgba="0.3067 0.5022 0.9003 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.092 0.092 0.036" rgba="0.3067 0.5022 0.9003 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.17 4.1 0.718" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0565 0.0565 0.118" rgba="0.754 0.6445 0.6373 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0565 0.0565 0.118" rgba="0.754 0.6445 0.6373 1"/>
    </body>
    <body name="ent30" mocap="true" pos="4.021 5.88 1.018" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0565 0.0565 0.118" rgba="0.6728 0.7727 0.5399 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0565 0.0565 0.118" rgba="0.6728 0.7727 0.5399 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.17 4.7635 0.6195" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.1085 0.079 0.0195" rgba="0.6401 0.254 0.2215 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.1085 0.079 0.0195" rgba="0.6401 0.254 0.2215 1"/>
    </body>
    <body name="ent32" mocap="true" pos="1.789 4.7635 0.6075" euler="0 0 -1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.04 0.075 0.0075" rgba="0.1613 0.132 0.1007 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.04 0.075 0.0075" rgba="0.1613 0.132 0.1007 1"/>
    </body>
    <body name="ent33" mocap="true" pos="4.38 4.6365 0.7555" euler="0 0 1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.09 0.0055 0.0055" rgba="0.98 0.8241 0.1241 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.09 0.0055 0.0055" rgba="0.98 0.8241 0.1241 1"/>
    </body>
    <body name="ent34" mocap="true" pos="3.6 5.628 1.0235" euler="0 0 3.1416">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.173 0.148 0.1235" rgba="0.7636 0.6595 0.4151 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.173 0.148 0.1235" rgba="0.7636 0.6595 0.4151 1"/>
    </body>
    <body name="ent35" mocap="true" pos="4.38 3.4635 0.879" euler="0 0 1.5708">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.1805 0.1545 0.129" rgba="0.7424 0.5996 0.4592 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.1805 0.1545 0.129" rgba="0.7424 0.5996 0.4592 1"/>
    </body>
    <body name="ent36" mocap="true" pos="2.15 5.85 0.0835" euler="0 0 3.1416">
      <geom name="ent36_box" type="box" pos="0 0 0" size="0.0485 0.0485 0.0535" rgba="0.9294 0.9447 0.9209 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 -50" size="0.0485 0.0485 0.0535" rgba="0.9294 0.9447 0.9209 1"/>
    </body>
    <body name="ent37" mocap="true" pos="1.9935 5.639 0.0885" euler="0 0 3.1416">
      <geom name="ent37_box" type="box" pos="0 0 0" size="0.0535 0.0535 0.0585" rgba="0.9427 0.8222 0.8134 1"/>
      <geom name="ent37_ell" type="ellipsoid" pos="0 0 -50" size="0.0535 0.0535 0.0585" rgba="0.9427 0.8222 0.8134 1"/>
    </body>
    <body name="ent38" mocap="true" pos="4.38 1.8575 0.6045" euler="0 0 1.5708">
      <geom name="ent38_box" type="box" pos="0 0 0" size="0.0785 0.0045 0.0045" rgba="0.8845 0.8465 0.0292 1"/>
      <geom name="ent38_ell" type="ellipsoid" pos="0 0 -50" size="0.0785 0.0045 0.0045" rgba="0.8845 0.8465 0.0292 1"/>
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
    <text name="lacma.ent10" data="Safe"/>
    <text name="lacma.ent11" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent02 spot=3"/>
    <text name="lacma.ent16" data="Book on=ent02 spot=5"/>
    <text name="lacma.ent17" data="CellPhone on=ent03 spot=1"/>
    <text name="lacma.ent18" data="Mug on=ent11 spot=1"/>
    <text name="lacma.ent19" data="AlarmClock on=ent03 spot=5"/>
    <text name="lacma.ent20" data="Pencil on=ent01 spot=3"/>
    <text name="lacma.ent21" data="CD on=ent14 spot=4"/>
    <text name="lacma.ent22" data="Statue on=ent03 spot=0"/>
    <text name="lacma.ent23" data="Mug on=ent01 spot=1"/>
    <text name="lacma.ent24" data="Mug on=ent03 spot=2"/>
    <text name="lacma.ent25" data="Laptop on=ent00 spot=5"/>
    <text name="lacma.ent26" data="Statue on=ent01 spot=0"/>
    <text name="lacma.ent27" data="TissueBox on=ent02 spot=1"/>
    <text name="lacma.ent28" data="Bowl on=ent11 spot=4"/>
    <text name="lacma.ent29" data="Statue on=ent00 spot=3"/>
    <text name="lacma.ent30" data="Statue on=ent02 spot=4"/>
    <text name="lacma.ent31" data="Book on=ent00 spot=4"/>
    <text name="lacma.ent32" data="CellPhone on=ent00 spot=1"/>
    <text name="lacma.ent33" data="Pencil on=ent01 spot=5"/>
    <text name="lacma.ent34" data="Box on=ent02 spot=0"/>
    <text name="lacma.ent35" data="Box on=ent01 spot=4"/>
    <text name="lacma.ent36" data="Mug on=ent11 spot=3"/>
    <text name="lacma.ent37" data="Mug on=ent11 spot=2"/>
    <text name="lacma.ent38" data="Pencil on=ent03 spot=4"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.75 4.5 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
