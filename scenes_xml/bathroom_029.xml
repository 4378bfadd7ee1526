<mujoco model="bathroom_029">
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
    <light name="sun" directional="true" pos="1.5 1.625 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.5 1.625 0" size="0 0 0.05" rgba="0.8596 0.7891 0.8016 1"/>
    <geom name="wall_s" type="box" pos="1.5 -0.05 1.3" size="1.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8131 0.8656 0.7995 1"/>
    <geom name="wall_n" type="box" pos="1.5 3.3 1.3" size="1.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8131 0.8656 0.7995 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.625 1.3" size="0.05 1.625 1.3" contype="0" conaffinity="1" rgba="0.8131 0.8656 0.7995 1"/>
    <geom name="wall_e" type="box" pos="3.05 1.625 1.3" size="0.05 1.625 1.3" contype="0" conaffinity="1" rgba="0.8131 0.8656 0.7995 1"/>
    <geom name="ceiling" type="box" pos="1.5 1.625 2.65" size="1.6 1.725 0.05" group="1" rgba="0.8537 0.9089 0.8395 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.45 2.8715 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1461 0.2785 0.21" rgba="0.8835 0.9398 0.9734 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.2785 0.375" size="0.2435 0.1 0.375" rgba="0.7068 0.7518 0.7787 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.2435 0.3785 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="2.2 2.963 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4165 0.287 0.4" rgba="0.8577 0.8207 0.9123 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.227 0.46" size="0.4165 0.06 0.46" rgba="0.6862 0.6565 0.7298 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4165 0.287 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.5 0.376 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.752 0.376 0.075" rgba="0.8501 0.9469 0.9466 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.326 0.275" size="0.752 0.05 0.275" rgba="0.6801 0.7575 0.7572 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.752 0.376 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.3375 0.95 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.844 0.3375 0.44" rgba="0.8021 0.7759 0.6707 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.844 0.3375 0.02" rgba="0.6417 0.6207 0.5366 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.844 0.3375 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.8225 2.05 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1775 0.1775 0.26" rgba="0.3166 0.4258 0.2721 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1598 0.1598 0.015" rgba="0.2533 0.3406 0.2177 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1775 0.1775 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="1.1 3.1985 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 -0.0315 0.85" size="0.1715 0.02 0.25" rgba="0.765 0.7538 0.6586 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.1715 0.0515 0.02" rgba="0.612 0.603 0.5269 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.1715 0.0515 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="2.7785 1.05 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.2065 0.425" size="0.2655 0.015 0.425" rgba="0.6455 0.5078 0.3442 1"/>
      <geom name="ent10_left" type="box" pos="-0.2505 0 0.425" size="0.015 0.2215 0.425" rgba="0.6455 0.5078 0.3442 1"/>
      <geom name="ent10_right" type="box" pos="0.2505 0 0.425" size="0.015 0.2215 0.425" rgba="0.6455 0.5078 0.3442 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2355 0.1915 0.015" rgba="0.6455 0.5078 0.3442 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2355 0.1915 0.015" rgba="0.6455 0.5078 0.3442 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.2655 0.2215 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2655 0.2215 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2655 0.015 0.425" size="0.2655 0.015 0.425" rgba="0.5487 0.4316 0.2926 1"/>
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
    <body name="ent13" pos="2.769 0.45 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.216 0.35" size="0.254 0.015 0.35" rgba="0.5496 0.3803 0.3292 1"/>
      <geom name="ent13_left" type="box" pos="-0.239 0 0.35" size="0.015 0.231 0.35" rgba="0.5496 0.3803 0.3292 1"/>
      <geom name="ent13_right" type="box" pos="0.239 0 0.35" size="0.015 0.231 0.35" rgba="0.5496 0.3803 0.3292 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.224 0.201 0.015" rgba="0.5496 0.3803 0.3292 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.224 0.201 0.015" rgba="0.5496 0.3803 0.3292 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.254 0.231 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.246 0.35" size="0.254 0.015 0.35" rgba="0.4671 0.3232 0.2798 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.194 0.201 0.015" rgba="0.3847 0.2662 0.2304 1"/>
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
    <body name="ent15" mocap="true" pos="2.4965 2.796 0.942" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.038 0.095 0.142" rgba="0.7801 0.7141 0.7685 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.038 0.095 0.142" rgba="0.7801 0.7141 0.7685 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.555 0.95 0.9345" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.044 0.0295 0.0145" rgba="0.949 0.6487 0.7222 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.044 0.0295 0.0145" rgba="0.949 0.6487 0.7222 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.132 0.632 0.159" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.1145 0.1145 0.009" rgba="0.5168 0.2734 0.5252 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.1145 0.1145 0.009" rgba="0.5168 0.2734 0.5252 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.555 0.226 0.976" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.056 0.056 0.056" rgba="0.9301 0.98 0.8954 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.056 0.056 0.056" rgba="0.9301 0.98 0.8954 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.5461 3.1 0.5355" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.037 0.037 0.1155" rgba="0.1622 0.4353 0.9211 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.1155" rgba="0.1622 0.4353 0.9211 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.9785 3.2 1.278" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.156 0.026 0.208" rgba="0.3624 0.6409 0.8265 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.156 0.026 0.208" rgba="0.3624 0.6409 0.8265 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.12 0.226 0.969" euler="0 0 -1.5708">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.0975 0.0585 0.049" rgba="0.6167 0.8292 0.8595 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.0975 0.0585 0.049" rgba="0.6167 0.8292 0.8595 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.12 0.95 0.9945" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0375 0.0375 0.0745" rgba="0.98 0.9202 0.6715 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0375 0.0375 0.0745" rgba="0.98 0.9202 0.6715 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.4965 3.13 0.8185" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.0465 0.0325 0.0185" rgba="0.98 0.8656 0.175 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.0465 0.0325 0.0185" rgba="0.98 0.8656 0.175 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.45 3.1 0.5625" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.057 0.057 0.1425" rgba="0.1343 0.6095 0.299 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.057 0.057 0.1425" rgba="0.1343 0.6095 0.299 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.12 1.674 0.969" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.098 0.059 0.049" rgba="0.6699 0.7232 0.8214 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.098 0.059 0.049" rgba="0.6699 0.7232 0.8214 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.5461 2.643 0.5185" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0385 0.0385 0.0985" rgba="0.3423 0.7371 0.4107 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0385 0.0385 0.0985" rgba="0.3423 0.7371 0.4107 1"/>
    </body>
    <body name="ent27" mocap="true" pos="1.1 3.2 1.267" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.148 0.0245 0.197" rgba="0.3346 0.5611 0.8524 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.148 0.0245 0.197" rgba="0.3346 0.5611 0.8524 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.3539 2.643 0.534" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0365 0.0365 0.114" rgba="0.251 0.4961 0.906 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0365 0.0365 0.114" rgba="0.251 0.4961 0.906 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.555 1.674 0.9755" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.0555 0.0555 0.0555" rgba="0.9176 0.9555 0.98 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.0555 0.0555 0.0555" rgba="0.9176 0.9555 0.98 1"/>
    </body>
    <body name="ent30" mocap="true" pos="1.5 0.632 0.221" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.0355 0.0355 0.071" rgba="0.98 0.9144 0.6904 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.0355 0.0355 0.071" rgba="0.98 0.9144 0.6904 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.868 0.632 0.1595" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.117 0.117 0.0095" rgba="0.5195 0.3594 0.5575 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.117 0.117 0.0095" rgba="0.5195 0.3594 0.5575 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.3539 3.1 0.557" euler="0 0 3.1416">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.055 0.055 0.137" rgba="0.1961 0.6455 0.2823 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.055 0.055 0.137" rgba="0.1961 0.6455 0.2823 1"/>
    </body>
    <body name="ent33" mocap="true" pos="1.5 0.12 0.3715" euler="0 0 0">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.074 0.074 0.2215" rgba="0.4429 0.2032 0.106 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.074 0.074 0.2215" rgba="0.4429 0.2032 0.106 1"/>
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
    <text name="lacma.room_type" data="bathroom"/>
    <text name="lacma.seed" data="29"/>
    <text name="lacma.size" data="3 3.25"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=1"/>
    <text name="lacma.ent16" data="SoapBar on=ent03 spot=0"/>
    <text name="lacma.ent17" data="Cloth on=ent02 spot=2"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent03 spot=2"/>
    <text name="lacma.ent19" data="SprayBottle on=ent00 spot=4"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=5"/>
    <text name="lacma.ent21" data="TissueBox on=ent03 spot=5"/>
    <text name="lacma.ent22" data="Candle on=ent03 spot=3"/>
    <text name="lacma.ent23" data="DishSponge on=ent01 spot=4"/>
    <text name="lacma.ent24" data="ScrubBrush on=ent00 spot=3"/>
    <text name="lacma.ent25" data="TissueBox on=ent03 spot=4"/>
    <text name="lacma.ent26" data="SoapBottle on=ent00 spot=1"/>
    <text name="lacma.ent27" data="HandTowel on=ent05 spot=3"/>
    <text name="lacma.ent28" data="SprayBottle on=ent00 spot=2"/>
    <text name="lacma.ent29" data="ToiletPaper on=ent03 spot=1"/>
    <text name="lacma.ent30" data="Candle on=ent02 spot=0"/>
    <text name="lacma.ent31" data="Cloth on=ent02 spot=1"/>
    <text name="lacma.ent32" data="ScrubBrush on=ent00 spot=5"/>
    <text name="lacma.ent33" data="Plunger on=ent02 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.5 2.5 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
