<mujoco model="bedroom_012">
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
    <light name="sun" directional="true" pos="2.125 2.625 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.125 2.625 0" size="0 0 0.05" rgba="0.6113 0.4915 0.4148 1"/>
    <geom name="wall_s" type="box" pos="2.125 -0.05 1.3" size="2.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.8291 0.8079 0.828 1"/>
    <geom name="wall_n" type="box" pos="2.125 5.3 1.3" size="2.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.8291 0.8079 0.828 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.625 1.3" size="0.05 2.625 1.3" contype="0" conaffinity="1" rgba="0.8291 0.8079 0.828 1"/>
    <geom name="wall_e" type="box" pos="4.3 2.625 1.3" size="0.05 2.625 1.3" contype="0" conaffinity="1" rgba="0.8291 0.8079 0.828 1"/>
    <geom name="ceiling" type="box" pos="2.125 2.625 2.65" size="2.225 2.725 0.05" group="1" rgba="0.8706 0.8483 0.8694 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.351 2.55 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.719 0.849 0.3" rgba="0.9103 0.8591 0.9157 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.849 0.5" size="0.719 0.05 0.5" rgba="0.7282 0.6873 0.7326 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.719 0.899 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="3.15 0.293 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.5855 0.293 0.025" rgba="0.5285 0.3341 0.2872 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.3513 0.1758 0.35" rgba="0.4228 0.2673 0.2298 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.5855 0.293 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3.05 4.9945 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.5615 0.2555 0.43" rgba="0.4864 0.3472 0.1143 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.5615 0.2555 0.02" rgba="0.3892 0.2777 0.0915 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.5615 0.2555 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="1.85 4.994 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.256 0.256 0.025" rgba="0.5954 0.4049 0.286 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1536 0.1536 0.275" rgba="0.4763 0.3239 0.2288 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.256 0.256 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="1.25 5.06 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.19 0.19 0.26" rgba="0.3244 0.3961 0.3652 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.171 0.171 0.015" rgba="0.2596 0.3169 0.2921 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.19 0.19 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.9 0.268 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 0 0.575" size="0.268 0.268 0.025" rgba="0.6552 0.3783 0.3606 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.275" size="0.1608 0.1608 0.275" rgba="0.5241 0.3027 0.2885 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.3" size="0.268 0.268 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0 0 -50" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.135 0.15" size="0.15 0.015 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent10_left" type="box" pos="-0.135 0 0.15" size="0.015 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent10_right" type="box" pos="0.135 0 0.15" size="0.015 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.285" size="0.12 0.12 0.015" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.12 0.12 0.015" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.15" size="0.15 0.15 0.15" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.15 0.15 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.6" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.15 0.015 0.15" size="0.15 0.015 0.15" rgba="0.425 0.425 0.425 1" mass="1"/>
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
    <body name="ent13" pos="1.55 0.254 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.239 0.35" size="0.2795 0.015 0.35" rgba="0.5206 0.4252 0.2449 1"/>
      <geom name="ent13_left" type="box" pos="-0.2645 0 0.35" size="0.015 0.254 0.35" rgba="0.5206 0.4252 0.2449 1"/>
      <geom name="ent13_right" type="box" pos="0.2645 0 0.35" size="0.015 0.254 0.35" rgba="0.5206 0.4252 0.2449 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2495 0.224 0.015" rgba="0.5206 0.4252 0.2449 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2495 0.224 0.015" rgba="0.5206 0.4252 0.2449 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2795 0.254 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.269 0.35" size="0.2795 0.015 0.35" rgba="0.4425 0.3614 0.2082 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2195 0.224 0.015" rgba="0.3644 0.2977 0.1715 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="0.232 3.45 0" euler="0 0 -1.5708">
      <geom name="ent14_back" type="box" pos="0 -0.217 0.35" size="0.255 0.015 0.35" rgba="0.4994 0.4908 0.3386 1"/>
      <geom name="ent14_left" type="box" pos="-0.24 0 0.35" size="0.015 0.232 0.35" rgba="0.4994 0.4908 0.3386 1"/>
      <geom name="ent14_right" type="box" pos="0.24 0 0.35" size="0.015 0.232 0.35" rgba="0.4994 0.4908 0.3386 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.225 0.202 0.015" rgba="0.4994 0.4908 0.3386 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.225 0.202 0.015" rgba="0.4994 0.4908 0.3386 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.255 0.232 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.247 0.35" size="0.255 0.015 0.35" rgba="0.4245 0.4171 0.2878 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.195 0.202 0.015" rgba="0.3496 0.3435 0.237 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="3.15 0.4395 0.968" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1065 0.1065 0.218" rgba="0.9477 0.8162 0.6383 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1065 0.1065 0.218" rgba="0.9477 0.8162 0.6383 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.978 5.1647 0.6195" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1065 0.0775 0.0195" rgba="0.6557 0.254 0.1957 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1065 0.0775 0.0195" rgba="0.6557 0.254 0.1957 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.7597 0.4395 0.758" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0415 0.0785 0.008" rgba="0.0472 0.0827 0.189 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0415 0.0785 0.008" rgba="0.0472 0.0827 0.189 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.978 4.8233 0.657" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.052 0.052 0.057" rgba="0.9417 0.9337 0.8176 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.052 0.052 0.057" rgba="0.9417 0.9337 0.8176 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.05 4.8668 0.9475" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0565 0.033 0.0475" rgba="0.7419 0.2523 0.2155 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0565 0.033 0.0475" rgba="0.7419 0.2523 0.2155 1"/>
    </body>
    <body name="ent20" mocap="true" pos="1.722 4.8233 0.6045" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.078 0.0045 0.0045" rgba="0.9795 0.734 0.109 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.078 0.0045 0.0045" rgba="0.9795 0.734 0.109 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.3667 3.5475 0.095" euler="0 0 -1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0575 0.0575 0.005" rgba="0.8622 0.8452 0.9011 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0575 0.0575 0.005" rgba="0.8622 0.8452 0.9011 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.867 2.1905 0.614" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.1585 0.112 0.014" rgba="0.3548 0.3907 0.4137 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.1585 0.112 0.014" rgba="0.3548 0.3907 0.4137 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.05 5.1222 0.9335" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.086 0.086 0.0335" rgba="0.3212 0.4369 0.8811 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.086 0.086 0.0335" rgba="0.3212 0.4369 0.8811 1"/>
    </body>
    <body name="ent24" mocap="true" pos="3.5403 0.1465 0.7575" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0255 0.0255 0.0075" rgba="0.6692 0.6504 0.2116 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0255 0.0255 0.0075" rgba="0.6692 0.6504 0.2116 1"/>
    </body>
    <body name="ent25" mocap="true" pos="1.978 4.994 0.6075" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.04 0.075 0.0075" rgba="0.102 0.0732 0.0925 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.04 0.075 0.0075" rgba="0.102 0.0732 0.0925 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.301 2.9095 0.605" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.042 0.027 0.005" rgba="0.2391 0.5166 0.8444 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.042 0.027 0.005" rgba="0.2391 0.5166 0.8444 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.735 2.9095 0.657" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.2145 0.167 0.057" rgba="0.822 0.8264 0.5809 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.2145 0.167 0.057" rgba="0.822 0.8264 0.5809 1"/>
    </body>
    <body name="ent28" mocap="true" pos="3.4243 4.8668 1.04" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.07 0.07 0.14" rgba="0.3474 0.6491 0.5586 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.07 0.07 0.14" rgba="0.3474 0.6491 0.5586 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0 0 -50" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0 0 -50" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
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
    <text name="lacma.room_type" data="bedroom"/>
    <text name="lacma.seed" data="12"/>
    <text name="lacma.size" data="4.25 5.25"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="SideTable"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent01 spot=0"/>
    <text name="lacma.ent16" data="Book on=ent03 spot=4"/>
    <text name="lacma.ent17" data="CellPhone on=ent01 spot=1"/>
    <text name="lacma.ent18" data="Mug on=ent03 spot=0"/>
    <text name="lacma.ent19" data="AlarmClock on=ent02 spot=0"/>
    <text name="lacma.ent20" data="Pencil on=ent03 spot=1"/>
    <text name="lacma.ent21" data="CD on=ent14 spot=0"/>
    <text name="lacma.ent22" data="Laptop on=ent00 spot=4"/>
    <text name="lacma.ent23" data="Bowl on=ent02 spot=3"/>
    <text name="lacma.ent24" data="Watch on=ent01 spot=5"/>
    <text name="lacma.ent25" data="CellPhone on=ent03 spot=2"/>
    <text name="lacma.ent26" data="CreditCard on=ent00 spot=3"/>
    <text name="lacma.ent27" data="Pillow on=ent00 spot=1"/>
    <text name="lacma.ent28" data="Vase on=ent02 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="3.75 3.5 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
