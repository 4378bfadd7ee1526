<mujoco model="kitchen_038">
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
    <light name="sun" directional="true" pos="2.5 2.625 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.5 2.625 0" size="0 0 0.05" rgba="0.6611 0.695 0.6753 1"/>
    <geom name="wall_s" type="box" pos="2.5 -0.05 1.3" size="2.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8777 0.8966 0.8582 1"/>
    <geom name="wall_n" type="box" pos="2.5 5.3 1.3" size="2.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8777 0.8966 0.8582 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.625 1.3" size="0.05 2.625 1.3" contype="0" conaffinity="1" rgba="0.8777 0.8966 0.8582 1"/>
    <geom name="wall_e" type="box" pos="5.05 2.625 1.3" size="0.05 2.625 1.3" contype="0" conaffinity="1" rgba="0.8777 0.8966 0.8582 1"/>
    <geom name="ceiling" type="box" pos="2.5 2.625 2.65" size="2.6 2.725 0.05" group="1" rgba="0.9216 0.9414 0.9011 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.345 3.7 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="0.926 0.345 0.44" rgba="0.8084 0.6994 0.6995 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="0.926 0.345 0.02" rgba="0.6467 0.5595 0.5596 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="0.926 0.345 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="4.7245 0.9 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4 0.2755 0.4" rgba="0.8495 0.9206 0.8437 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2155 0.46" size="0.4 0.06 0.46" rgba="0.6796 0.7365 0.675 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4 0.2755 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.288 1.85 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.3715 0.288 0.45" rgba="0.124 0.1952 0.1474 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.3415 0.258 0.01" rgba="0.0992 0.1561 0.1179 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.3715 0.288 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2.8 0.332 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.062 0.332 0.44" rgba="0.7583 0.7432 0.6644 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.062 0.332 0.02" rgba="0.6066 0.5945 0.5315 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.062 0.332 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.3 2.3 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.788 0.5065 0.025" rgba="0.6067 0.359 0.2473 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.4728 0.3039 0.355" rgba="0.4854 0.2872 0.1979 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.788 0.5065 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="4.2 5.076 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.174 0.174 0.26" rgba="0.3542 0.3539 0.2354 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1566 0.1566 0.015" rgba="0.2834 0.2831 0.1883 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.174 0.174 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="2.85 4.8845 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.3505 0.9" size="0.406 0.015 0.9" rgba="0.8549 0.9503 0.974 1"/>
      <geom name="ent10_left" type="box" pos="-0.391 0 0.9" size="0.015 0.3655 0.9" rgba="0.8549 0.9503 0.974 1"/>
      <geom name="ent10_right" type="box" pos="0.391 0 0.9" size="0.015 0.3655 0.9" rgba="0.8549 0.9503 0.974 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.376 0.3355 0.015" rgba="0.8549 0.9503 0.974 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.376 0.3355 0.015" rgba="0.8549 0.9503 0.974 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.406 0.3655 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.406 0.3655 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="44.18" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.406 0.015 0.9" size="0.406 0.015 0.9" rgba="0.7267 0.8077 0.8279 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="3.5765 0.193 0.92" euler="0 0 0">
      <geom name="ent11_back" type="box" pos="0 -0.178 0.16" size="0.2655 0.015 0.16" rgba="0.1123 0.2178 0.136 1"/>
      <geom name="ent11_left" type="box" pos="-0.2505 0 0.16" size="0.015 0.193 0.16" rgba="0.1123 0.2178 0.136 1"/>
      <geom name="ent11_right" type="box" pos="0.2505 0 0.16" size="0.015 0.193 0.16" rgba="0.1123 0.2178 0.136 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.2355 0.163 0.015" rgba="0.1123 0.2178 0.136 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2355 0.163 0.015" rgba="0.1123 0.2178 0.136 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.2655 0.193 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2655 0.193 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.84" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2655 0.015 0.16" size="0.2655 0.015 0.16" rgba="0.0954 0.1851 0.1156 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="4.722 2.2 0" euler="0 0 1.5708">
      <geom name="ent12_back" type="box" pos="0 -0.263 0.425" size="0.3335 0.015 0.425" rgba="0.6 0.4618 0.4154 1"/>
      <geom name="ent12_left" type="box" pos="-0.3185 0 0.425" size="0.015 0.278 0.425" rgba="0.6 0.4618 0.4154 1"/>
      <geom name="ent12_right" type="box" pos="0.3185 0 0.425" size="0.015 0.278 0.425" rgba="0.6 0.4618 0.4154 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.3035 0.248 0.015" rgba="0.6 0.4618 0.4154 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.3035 0.248 0.015" rgba="0.6 0.4618 0.4154 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.3335 0.278 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.3335 0.278 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="42.86" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.3335 0.015 0.425" size="0.3335 0.015 0.425" rgba="0.51 0.3925 0.3531 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="1.95 4.9955 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.2395 0.35" size="0.28 0.015 0.35" rgba="0.5346 0.4962 0.3482 1"/>
      <geom name="ent13_left" type="box" pos="-0.265 0 0.35" size="0.015 0.2545 0.35" rgba="0.5346 0.4962 0.3482 1"/>
      <geom name="ent13_right" type="box" pos="0.265 0 0.35" size="0.015 0.2545 0.35" rgba="0.5346 0.4962 0.3482 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.25 0.2245 0.015" rgba="0.5346 0.4962 0.3482 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.25 0.2245 0.015" rgba="0.5346 0.4962 0.3482 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.28 0.2545 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2695 0.35" size="0.28 0.015 0.35" rgba="0.4544 0.4217 0.296 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.22 0.2245 0.015" rgba="0.3742 0.3473 0.2437 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="4.5567 0.6333 0.956" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0415 0.104 0.156" rgba="0.7441 0.7874 0.7229 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0415 0.104 0.156" rgba="0.7441 0.7874 0.7229 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.1007 4.7167 0.8875" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.0375 0.0375 0.0375" rgba="0.7488 0.1318 0.0677 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.0375 0.0375 0.0375" rgba="0.7488 0.1318 0.0677 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.5533 2.3 0.7965" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.0935 0.0935 0.0365" rgba="0.2779 0.4476 0.8406 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.0935 0.0935 0.0365" rgba="0.2779 0.4476 0.8406 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.1725 4.3173 0.9745" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0495 0.0495 0.0545" rgba="0.9502 0.8753 0.886 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0495 0.0495 0.0545" rgba="0.9502 0.8753 0.886 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.5533 2.8253 0.7695" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.141 0.019 0.0095" rgba="0.6961 0.6369 0.7444 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.141 0.019 0.0095" rgba="0.6961 0.6369 0.7444 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.5175 4.3173 0.955" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0505 0.035 0.035" rgba="0.5568 0.5298 0.2773 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0505 0.035 0.035" rgba="0.5568 0.5298 0.2773 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.623 0.332 0.936" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.135 0.135 0.016" rgba="0.877 0.98 0.9392 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.135 0.135 0.016" rgba="0.877 0.98 0.9392 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.5993 5.0523 0.882" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0265 0.0265 0.032" rgba="0.9202 0.9448 0.9024 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0265 0.0265 0.032" rgba="0.9202 0.9448 0.9024 1"/>
    </body>
    <body name="ent23" mocap="true" pos="1.915 0.332 0.975" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0275 0.0275 0.055" rgba="0.98 0.9401 0.9628 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0275 0.0275 0.055" rgba="0.98 0.9401 0.9628 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.5175 3.7 1.013" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.1345 0.1345 0.093" rgba="0.5343 0.5538 0.4549 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.1345 0.1345 0.093" rgba="0.5343 0.5538 0.4549 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.0467 2.8253 0.8235" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.1325 0.0635 0.0635" rgba="0.7713 0.6791 0.2704 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.1325 0.0635 0.0635" rgba="0.7713 0.6791 0.2704 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.5175 3.0827 1.002" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.118 0.118 0.082" rgba="0.5011 0.5213 0.5994 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.118 0.118 0.082" rgba="0.5011 0.5213 0.5994 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.0467 2.3 0.7925" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.037 0.037 0.0325" rgba="0.9768 0.2501 0.1103 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.0325" rgba="0.9768 0.2501 0.1103 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.1725 3.7 0.9945" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.085 0.085 0.0745" rgba="0.4686 0.6991 0.2633 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.085 0.085 0.0745" rgba="0.4686 0.6991 0.2633 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2.5533 1.7747 0.7695" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.141 0.019 0.0095" rgba="0.6619 0.6942 0.7343 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.141 0.019 0.0095" rgba="0.6619 0.6942 0.7343 1"/>
    </body>
    <body name="ent30" mocap="true" pos="2.0467 1.7747 0.8095" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.025 0.025 0.0495" rgba="0.106 0.0765 0.1365 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.025 0.025 0.0495" rgba="0.106 0.0765 0.1365 1"/>
    </body>
    <body name="ent31" mocap="true" pos="2.977 0.332 0.928" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.1095 0.0165 0.008" rgba="0.8164 0.8373 0.7772 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.1095 0.0165 0.008" rgba="0.8164 0.8373 0.7772 1"/>
    </body>
    <body name="ent32" mocap="true" pos="2.269 0.332 1.0035" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.0325 0.0325 0.0835" rgba="0.4318 0.6549 0.3597 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.0325 0.0325 0.0835" rgba="0.4318 0.6549 0.3597 1"/>
    </body>
    <body name="ent33" mocap="true" pos="0.1725 3.0827 0.9475" euler="0 0 -1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.1385 0.037 0.0275" rgba="0.3241 0.297 0.2219 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.1385 0.037 0.0275" rgba="0.3241 0.297 0.2219 1"/>
    </body>
    <body name="ent34" mocap="true" pos="2.5993 4.7167 0.8915" euler="0 0 3.1416">
      <geom name="ent34_box" type="box" pos="0 0 -50" size="0.0415 0.0415 0.0415" rgba="0.76 0.1361 0.0424 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 0" size="0.0415 0.0415 0.0415" rgba="0.76 0.1361 0.0424 1"/>
    </body>
    <body name="ent35" mocap="true" pos="0.159 2.0777 1.026" euler="0 0 -1.5708">
      <geom name="ent35_box" type="box" pos="0 0 -50" size="0.0965 0.0775 0.106" rgba="0.6086 0.5261 0.6685 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 0" size="0.0965 0.0775 0.106" rgba="0.6086 0.5261 0.6685 1"/>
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
    <text name="lacma.seed" data="38"/>
    <text name="lacma.size" data="5 5.25"/>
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
    <text name="lacma.ent15" data="Faucet on=ent01 spot=1"/>
    <text name="lacma.ent16" data="Apple on=ent10 spot=1"/>
    <text name="lacma.ent17" data="Bowl on=ent04 spot=3"/>
    <text name="lacma.ent18" data="Mug on=ent00 spot=4"/>
    <text name="lacma.ent19" data="Knife on=ent04 spot=5"/>
    <text name="lacma.ent20" data="Potato on=ent00 spot=1"/>
    <text name="lacma.ent21" data="Plate on=ent03 spot=0"/>
    <text name="lacma.ent22" data="Egg on=ent10 spot=5"/>
    <text name="lacma.ent23" data="SaltShaker on=ent03 spot=4"/>
    <text name="lacma.ent24" data="Pot on=ent00 spot=0"/>
    <text name="lacma.ent25" data="Bread on=ent04 spot=2"/>
    <text name="lacma.ent26" data="Pot on=ent00 spot=2"/>
    <text name="lacma.ent27" data="Tomato on=ent04 spot=0"/>
    <text name="lacma.ent28" data="Lettuce on=ent00 spot=3"/>
    <text name="lacma.ent29" data="Knife on=ent04 spot=4"/>
    <text name="lacma.ent30" data="PepperShaker on=ent04 spot=1"/>
    <text name="lacma.ent31" data="ButterKnife on=ent03 spot=1"/>
    <text name="lacma.ent32" data="SoapBottle on=ent03 spot=2"/>
    <text name="lacma.ent33" data="Ladle on=ent00 spot=5"/>
    <text name="lacma.ent34" data="Apple on=ent10 spot=2"/>
    <text name="lacma.ent35" data="Kettle on=ent02 spot=4"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.5 3.25 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
