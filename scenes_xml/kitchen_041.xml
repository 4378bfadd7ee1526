<mujoco model="kitchen_041">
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
    <light name="sun" directional="true" pos="2.5 2.5 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.5 2.5 0" size="0 0 0.05" rgba="0.7119 0.7082 0.6688 1"/>
    <geom name="wall_s" type="box" pos="2.5 -0.05 1.3" size="2.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8666 0.8525 0.7966 1"/>
    <geom name="wall_n" type="box" pos="2.5 5.05 1.3" size="2.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8666 0.8525 0.7966 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.5 1.3" size="0.05 2.5 1.3" contype="0" conaffinity="1" rgba="0.8666 0.8525 0.7966 1"/>
    <geom name="wall_e" type="box" pos="5.05 2.5 1.3" size="0.05 2.5 1.3" contype="0" conaffinity="1" rgba="0.8666 0.8525 0.7966 1"/>
    <geom name="ceiling" type="box" pos="2.5 2.5 2.65" size="2.6 2.6 0.05" group="1" rgba="0.9099 0.8951 0.8364 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.348 1.95 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="0.872 0.348 0.44" rgba="0.7476 0.747 0.7583 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="0.872 0.348 0.02" rgba="0.5981 0.5976 0.6066 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="0.872 0.348 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="4.669 1.85 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4805 0.331 0.4" rgba="0.8146 0.8608 0.8412 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.271 0.46" size="0.4805 0.06 0.46" rgba="0.6517 0.6887 0.673 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4805 0.331 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.7 0.318 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.4105 0.318 0.45" rgba="0.1507 0.2541 0.1715 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.3805 0.288 0.01" rgba="0.1206 0.2033 0.1372 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.4105 0.318 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="4.6635 3.7 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.8035 0.3365 0.44" rgba="0.8107 0.8219 0.7675 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.8035 0.3365 0.02" rgba="0.6486 0.6575 0.614 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.8035 0.3365 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.3 3.2 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.7315 0.47 0.025" rgba="0.5897 0.3679 0.2539 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.4389 0.282 0.355" rgba="0.4717 0.2943 0.2031 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.7315 0.47 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.45 4.8245 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1755 0.1755 0.26" rgba="0.3588 0.4179 0.36 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.158 0.158 0.015" rgba="0.287 0.3344 0.288 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1755 0.1755 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="3.05 4.8475 0" euler="0 0 3.1416">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.3915 0.1525 0.58" rgba="0.6968 0.6268 0.4063 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.3915 0.1525 0.02" rgba="0.5575 0.5015 0.3251 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.3915 0.1525 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3.2 0.3125 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.2975 0.9" size="0.347 0.015 0.9" rgba="0.9678 0.9364 0.901 1"/>
      <geom name="ent10_left" type="box" pos="-0.332 0 0.9" size="0.015 0.3125 0.9" rgba="0.9678 0.9364 0.901 1"/>
      <geom name="ent10_right" type="box" pos="0.332 0 0.9" size="0.015 0.3125 0.9" rgba="0.9678 0.9364 0.901 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.317 0.2825 0.015" rgba="0.9678 0.9364 0.901 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.317 0.2825 0.015" rgba="0.9678 0.9364 0.901 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.347 0.3125 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.347 0.3125 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="43.09" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.347 0.015 0.9" size="0.347 0.015 0.9" rgba="0.8226 0.796 0.7659 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="4.772 4.1695 0.92" euler="0 0 1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.213 0.16" size="0.314 0.015 0.16" rgba="0.0978 0.1896 0.2442 1"/>
      <geom name="ent11_left" type="box" pos="-0.299 0 0.16" size="0.015 0.228 0.16" rgba="0.0978 0.1896 0.2442 1"/>
      <geom name="ent11_right" type="box" pos="0.299 0 0.16" size="0.015 0.228 0.16" rgba="0.0978 0.1896 0.2442 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.284 0.198 0.015" rgba="0.0978 0.1896 0.2442 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.284 0.198 0.015" rgba="0.0978 0.1896 0.2442 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.314 0.228 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.314 0.228 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="42.55" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.314 0.015 0.16" size="0.314 0.015 0.16" rgba="0.0831 0.1611 0.2076 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="1.5 4.7255 0" euler="0 0 3.1416">
      <geom name="ent12_back" type="box" pos="0 -0.2595 0.425" size="0.3295 0.015 0.425" rgba="0.6629 0.462 0.4329 1"/>
      <geom name="ent12_left" type="box" pos="-0.3145 0 0.425" size="0.015 0.2745 0.425" rgba="0.6629 0.462 0.4329 1"/>
      <geom name="ent12_right" type="box" pos="0.3145 0 0.425" size="0.015 0.2745 0.425" rgba="0.6629 0.462 0.4329 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.2995 0.2445 0.015" rgba="0.6629 0.462 0.4329 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.2995 0.2445 0.015" rgba="0.6629 0.462 0.4329 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.3295 0.2745 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.3295 0.2745 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="42.8" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.3295 0.015 0.425" size="0.3295 0.015 0.425" rgba="0.5634 0.3927 0.368 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="4.65 0.233 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.218 0.35" size="0.2565 0.015 0.35" rgba="0.4912 0.4676 0.2312 1"/>
      <geom name="ent13_left" type="box" pos="-0.2415 0 0.35" size="0.015 0.233 0.35" rgba="0.4912 0.4676 0.2312 1"/>
      <geom name="ent13_right" type="box" pos="0.2415 0 0.35" size="0.015 0.233 0.35" rgba="0.4912 0.4676 0.2312 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2265 0.203 0.015" rgba="0.4912 0.4676 0.2312 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2265 0.203 0.015" rgba="0.4912 0.4676 0.2312 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2565 0.233 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.248 0.35" size="0.2565 0.015 0.35" rgba="0.4175 0.3974 0.1965 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.1965 0.203 0.015" rgba="0.3439 0.3273 0.1618 1" mass="0.5"/>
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
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.165 0.15" size="0.15 0.015 0.15" rgba="0.425 0.425 0.425 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.09 0.12 0.015" rgba="0.35 0.35 0.35 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="4.4735 2.1703 0.953" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.041 0.102 0.153" rgba="0.8299 0.7375 0.8316 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.041 0.102 0.153" rgba="0.8299 0.7375 0.8316 1"/>
    </body>
    <body name="ent16" mocap="true" pos="4.8317 3.1643 0.9625" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.0425 0.0425 0.0425" rgba="0.7994 0.1007 0.0585 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.0425 0.0425 0.0425" rgba="0.7994 0.1007 0.0585 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.5 4.6033 0.0675" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.096 0.096 0.0375" rgba="0.3437 0.5241 0.8967 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.096 0.096 0.0375" rgba="0.3437 0.5241 0.8967 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.05 4.7712 1.259" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0535 0.0535 0.059" rgba="0.8634 0.9233 0.8585 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0535 0.0535 0.059" rgba="0.8634 0.9233 0.8585 1"/>
    </body>
    <body name="ent19" mocap="true" pos="4.4953 3.1643 0.931" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.165 0.022 0.011" rgba="0.6251 0.7227 0.7351 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.165 0.022 0.011" rgba="0.6251 0.7227 0.7351 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.174 1.95 0.954" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.048 0.034 0.034" rgba="0.5425 0.4758 0.2135 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.048 0.034 0.034" rgba="0.5425 0.4758 0.2135 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.7877 2.965 0.775" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.1245 0.1245 0.015" rgba="0.8828 0.8888 0.9112 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.1245 0.1245 0.015" rgba="0.8828 0.8888 0.9112 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.789 4.7712 1.227" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0225 0.0225 0.027" rgba="0.98 0.8492 0.9052 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0225 0.0225 0.027" rgba="0.98 0.8492 0.9052 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.174 1.3687 0.9615" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0415 0.0415 0.0415" rgba="0.7548 0.115 0.1733 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0415 0.0415 0.0415" rgba="0.7548 0.115 0.1733 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.8123 3.435 0.767" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0945 0.014 0.007" rgba="0.7483 0.8795 0.8012 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0945 0.014 0.007" rgba="0.7483 0.8795 0.8012 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.9887 0.4537 0.8865" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0365 0.0365 0.0365" rgba="0.7768 0.1562 0.0308 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0365 0.0365 0.0365" rgba="0.7768 0.1562 0.0308 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.522 1.95 0.956" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.036 0.036 0.036" rgba="0.8691 0.1502 0.0459 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.036 0.036 0.036" rgba="0.8691 0.1502 0.0459 1"/>
    </body>
    <body name="ent27" mocap="true" pos="3.05 4.9238 1.232" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.16 0.0425 0.032" rgba="0.3416 0.3258 0.2484 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.16 0.0425 0.032" rgba="0.3416 0.3258 0.2484 1"/>
    </body>
    <body name="ent28" mocap="true" pos="1.8123 2.965 0.791" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.156 0.0415 0.031" rgba="0.3776 0.2905 0.2821 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.156 0.0415 0.031" rgba="0.3776 0.2905 0.2821 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.522 2.5313 0.951" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.154 0.154 0.031" rgba="0.1295 0.1015 0.2028 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.154 0.154 0.031" rgba="0.1295 0.1015 0.2028 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.311 4.7712 1.231" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.0255 0.0255 0.031" rgba="0.908 0.9459 0.8781 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.0255 0.0255 0.031" rgba="0.908 0.9459 0.8781 1"/>
    </body>
    <body name="ent31" mocap="true" pos="3.4113 0.4537 0.8865" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.042 0.042 0.0365" rgba="0.8723 0.1488 0.1297 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.042 0.042 0.0365" rgba="0.8723 0.1488 0.1297 1"/>
    </body>
    <body name="ent32" mocap="true" pos="2.7877 3.435 0.768" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.1075 0.016 0.008" rgba="0.8065 0.8675 0.8154 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.1075 0.016 0.008" rgba="0.8065 0.8675 0.8154 1"/>
    </body>
    <body name="ent33" mocap="true" pos="3.311 4.9238 1.2525" euler="0 0 3.1416">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.0265 0.0265 0.0525" rgba="0.934 0.9579 0.9454 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.0265 0.0265 0.0525" rgba="0.934 0.9579 0.9454 1"/>
    </body>
    <body name="ent34" mocap="true" pos="0.9537 0.462 1.026" euler="0 0 0">
      <geom name="ent34_box" type="box" pos="0 0 -50" size="0.0965 0.077 0.106" rgba="0.6201 0.5298 0.7205 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 0" size="0.0965 0.077 0.106" rgba="0.6201 0.5298 0.7205 1"/>
    </body>
    <body name="ent35" mocap="true" pos="0.174 2.5313 0.95" euler="0 0 -1.5708">
      <geom name="ent35_box" type="box" pos="0 0 -50" size="0.149 0.149 0.03" rgba="0.0771 0.162 0.1866 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 0" size="0.149 0.149 0.03" rgba="0.0771 0.162 0.1866 1"/>
    </body>
    <body name="ent36" mocap="true" pos="4.8317 3.7 0.974" euler="0 0 1.5708">
      <geom name="ent36_box" type="box" pos="0 0 0" size="0.113 0.054 0.054" rgba="0.866 0.6729 0.3959 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 -50" size="0.113 0.054 0.054" rgba="0.866 0.6729 0.3959 1"/>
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
    <text name="lacma.seed" data="41"/>
    <text name="lacma.size" data="5 5"/>
    <text name="lacma.ent00" data="CounterTop"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="StoveBurner"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="DiningTable"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="Shelf"/>
    <text name="lacma.ent10" data="Fridge"/>
    <text name="lacma.ent11" data="Microwave"/>
    <text name="lacma.ent12" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=2"/>
    <text name="lacma.ent16" data="Apple on=ent03 spot=4"/>
    <text name="lacma.ent17" data="Bowl on=ent12 spot=0"/>
    <text name="lacma.ent18" data="Mug on=ent06 spot=0"/>
    <text name="lacma.ent19" data="Knife on=ent03 spot=1"/>
    <text name="lacma.ent20" data="Potato on=ent00 spot=3"/>
    <text name="lacma.ent21" data="Plate on=ent04 spot=5"/>
    <text name="lacma.ent22" data="Egg on=ent06 spot=2"/>
    <text name="lacma.ent23" data="Apple on=ent00 spot=5"/>
    <text name="lacma.ent24" data="ButterKnife on=ent04 spot=1"/>
    <text name="lacma.ent25" data="Apple on=ent10 spot=1"/>
    <text name="lacma.ent26" data="Apple on=ent00 spot=0"/>
    <text name="lacma.ent27" data="Ladle on=ent06 spot=3"/>
    <text name="lacma.ent28" data="Ladle on=ent04 spot=4"/>
    <text name="lacma.ent29" data="Pan on=ent00 spot=1"/>
    <text name="lacma.ent30" data="Egg on=ent06 spot=1"/>
    <text name="lacma.ent31" data="Tomato on=ent10 spot=2"/>
    <text name="lacma.ent32" data="ButterKnife on=ent04 spot=2"/>
    <text name="lacma.ent33" data="SaltShaker on=ent06 spot=4"/>
    <text name="lacma.ent34" data="Kettle on=ent02 spot=2"/>
    <text name="lacma.ent35" data="Pan on=ent00 spot=4"/>
    <text name="lacma.ent36" data="Bread on=ent03 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="0.5 3.5 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
