<mujoco model="kitchen_018">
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
    <light name="sun" directional="true" pos="2 2.625 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2 2.625 0" size="0 0 0.05" rgba="0.6973 0.724 0.5719 1"/>
    <geom name="wall_s" type="box" pos="2 -0.05 1.3" size="2.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8348 0.8584 0.8216 1"/>
    <geom name="wall_n" type="box" pos="2 5.3 1.3" size="2.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8348 0.8584 0.8216 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.625 1.3" size="0.05 2.625 1.3" contype="0" conaffinity="1" rgba="0.8348 0.8584 0.8216 1"/>
    <geom name="wall_e" type="box" pos="4.05 2.625 1.3" size="0.05 2.625 1.3" contype="0" conaffinity="1" rgba="0.8348 0.8584 0.8216 1"/>
    <geom name="ceiling" type="box" pos="2 2.625 2.65" size="2.1 2.725 0.05" group="1" rgba="0.8765 0.9014 0.8627 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.8 4.929 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="1.122 0.321 0.44" rgba="0.7855 0.763 0.6648 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="1.122 0.321 0.02" rgba="0.6284 0.6104 0.5318 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="1.122 0.321 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="3.6955 2.25 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4415 0.3045 0.4" rgba="0.8275 0.9221 0.8255 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2445 0.46" size="0.4415 0.06 0.46" rgba="0.662 0.7377 0.6604 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4415 0.3045 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.75 0.276 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.46" size="0.356 0.276 0.46" rgba="0.1687 0.1912 0.2095 1"/>
      <geom name="ent02_v1" type="box" pos="0 0.05 0.93" size="0.2492 0.1656 0.01" rgba="0.1349 0.1529 0.1676 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.356 0.276 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.3505 1.85 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.2485 0.3505 0.44" rgba="0.7022 0.7904 0.7034 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.2485 0.3505 0.02" rgba="0.5618 0.6323 0.5627 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.2485 0.3505 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.05 2.9 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.7095 0.456 0.025" rgba="0.5395 0.437 0.1756 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.4257 0.2736 0.355" rgba="0.4316 0.3496 0.1405 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.7095 0.456 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.85 5.076 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.174 0.174 0.26" rgba="0.2445 0.2959 0.2699 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1566 0.1566 0.015" rgba="0.1956 0.2367 0.2159 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.174 0.174 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.185 3.8 0" euler="0 0 -1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.475 0.185 0.58" rgba="0.5733 0.6082 0.4557 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.475 0.185 0.02" rgba="0.4586 0.4866 0.3646 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.475 0.185 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3.636 0.9 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.349 0.9" size="0.4045 0.015 0.9" rgba="0.8662 0.8307 0.9344 1"/>
      <geom name="ent10_left" type="box" pos="-0.3895 0 0.9" size="0.015 0.364 0.9" rgba="0.8662 0.8307 0.9344 1"/>
      <geom name="ent10_right" type="box" pos="0.3895 0 0.9" size="0.015 0.364 0.9" rgba="0.8662 0.8307 0.9344 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.3745 0.334 0.015" rgba="0.8662 0.8307 0.9344 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.3745 0.334 0.015" rgba="0.8662 0.8307 0.9344 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.4045 0.364 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.4045 0.364 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.4045 0.015 0.9" size="0.4045 0.015 0.9" rgba="0.7363 0.7061 0.7942 1"/>
      </body>
    </body>
    <body name="ent11" pos="0.2165 0.9195 0.92" euler="0 0 -1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.2015 0.16" size="0.298 0.015 0.16" rgba="0.1187 0.1998 0.2283 1"/>
      <geom name="ent11_left" type="box" pos="-0.283 0 0.16" size="0.015 0.2165 0.16" rgba="0.1187 0.1998 0.2283 1"/>
      <geom name="ent11_right" type="box" pos="0.283 0 0.16" size="0.015 0.2165 0.16" rgba="0.1187 0.1998 0.2283 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.268 0.1865 0.015" rgba="0.1187 0.1998 0.2283 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.268 0.1865 0.015" rgba="0.1187 0.1998 0.2283 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.298 0.2165 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.298 0.2165 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.298 0.015 0.16" size="0.298 0.015 0.16" rgba="0.1009 0.1698 0.1941 1"/>
      </body>
    </body>
    <body name="ent12" pos="1.9 0.258 0" euler="0 0 0">
      <geom name="ent12_back" type="box" pos="0 -0.243 0.425" size="0.3095 0.015 0.425" rgba="0.6284 0.4981 0.3835 1"/>
      <geom name="ent12_left" type="box" pos="-0.2945 0 0.425" size="0.015 0.258 0.425" rgba="0.6284 0.4981 0.3835 1"/>
      <geom name="ent12_right" type="box" pos="0.2945 0 0.425" size="0.015 0.258 0.425" rgba="0.6284 0.4981 0.3835 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.2795 0.228 0.015" rgba="0.6284 0.4981 0.3835 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.2795 0.228 0.015" rgba="0.6284 0.4981 0.3835 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.3095 0.258 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.3095 0.258 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.3095 0.015 0.425" size="0.3095 0.015 0.425" rgba="0.5341 0.4234 0.326 1"/>
      </body>
    </body>
    <body name="ent13" pos="0.217 0.3 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.202 0.35" size="0.2385 0.015 0.35" rgba="0.5434 0.447 0.2601 1"/>
      <geom name="ent13_left" type="box" pos="-0.2235 0 0.35" size="0.015 0.217 0.35" rgba="0.5434 0.447 0.2601 1"/>
      <geom name="ent13_right" type="box" pos="0.2235 0 0.35" size="0.015 0.217 0.35" rgba="0.5434 0.447 0.2601 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2085 0.187 0.015" rgba="0.5434 0.447 0.2601 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2085 0.187 0.015" rgba="0.5434 0.447 0.2601 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2385 0.217 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.232 0.35" size="0.2385 0.015 0.35" rgba="0.4618 0.3799 0.2211 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.1785 0.187 0.015" rgba="0.3803 0.3129 0.1821 1"/>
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
    <body name="ent15" mocap="true" pos="3.88 2.5715 0.965" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.044 0.11 0.165" rgba="0.8077 0.8168 0.8001 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.044 0.11 0.165" rgba="0.8077 0.8168 0.8001 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.85 0.9 0.0685" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.0385 0.0385 0.0385" rgba="0.8003 0.1671 0.0977 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.0385 0.0385 0.0385" rgba="0.8003 0.1671 0.0977 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.25 3.445 1.2375" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.0965 0.0965 0.0375" rgba="0.2932 0.5386 0.8894 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.0965 0.0965 0.0375" rgba="0.2932 0.5386 0.8894 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.386 2.9 0.81" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0455 0.0455 0.05" rgba="0.8254 0.9743 0.7778 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0455 0.0455 0.05" rgba="0.8254 0.9743 0.7778 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.12 4.155 1.209" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.1365 0.018 0.009" rgba="0.7411 0.6301 0.7187 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.1365 0.018 0.009" rgba="0.7411 0.6301 0.7187 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.802 4.728 0.953" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.047 0.033 0.033" rgba="0.558 0.3951 0.2151 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.047 0.033 0.033" rgba="0.558 0.3951 0.2151 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.386 2.3105 0.7755" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.129 0.129 0.0155" rgba="0.9161 0.8773 0.8929 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.129 0.129 0.0155" rgba="0.9161 0.8773 0.8929 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.422 0.6455 0.0595" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0245 0.0245 0.0295" rgba="0.884 0.9055 0.8656 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0245 0.0245 0.0295" rgba="0.884 0.9055 0.8656 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.8 4.728 1.006" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.124 0.124 0.086" rgba="0.5733 0.4314 0.5609 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.124 0.124 0.086" rgba="0.5733 0.4314 0.5609 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.25 3.8 1.2335" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.038 0.038 0.0335" rgba="0.9124 0.1693 0.1212 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.038 0.038 0.0335" rgba="0.9124 0.1693 0.1212 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.8 5.13 0.929" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0815 0.0135 0.009" rgba="0.6888 0.7494 0.8217 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0815 0.0135 0.009" rgba="0.6888 0.7494 0.8217 1"/>
    </body>
    <body name="ent26" mocap="true" pos="1.714 2.9 0.913" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.041 0.041 0.153" rgba="0.1353 0.3434 0.2221 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.041 0.041 0.153" rgba="0.1353 0.3434 0.2221 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.15 0.3585 0.1" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.1525 0.0205 0.01" rgba="0.6619 0.7518 0.7669 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.1525 0.0205 0.01" rgba="0.6619 0.7518 0.7669 1"/>
    </body>
    <body name="ent28" mocap="true" pos="3.85 1.1545 0.0655" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.041 0.041 0.0355" rgba="0.8525 0.2048 0.1516 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.041 0.041 0.0355" rgba="0.8525 0.2048 0.1516 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.12 2.9785 1.0685" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.0395 0.0395 0.1485" rgba="0.1681 0.4154 0.2413 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.0395 0.0395 0.1485" rgba="0.1681 0.4154 0.2413 1"/>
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
    <text name="lacma.room_type" data="kitchen"/>
    <text name="lacma.seed" data="18"/>
    <text name="lacma.size" data="4 5.25"/>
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
    <text name="lacma.ent15" data="Faucet on=ent01 spot=5"/>
    <text name="lacma.ent16" data="Apple on=ent10 spot=3"/>
    <text name="lacma.ent17" data="Bowl on=ent06 spot=2"/>
    <text name="lacma.ent18" data="Mug on=ent04 spot=3"/>
    <text name="lacma.ent19" data="Knife on=ent06 spot=4"/>
    <text name="lacma.ent20" data="Potato on=ent00 spot=1"/>
    <text name="lacma.ent21" data="Plate on=ent04 spot=4"/>
    <text name="lacma.ent22" data="Egg on=ent10 spot=1"/>
    <text name="lacma.ent23" data="Pot on=ent00 spot=0"/>
    <text name="lacma.ent24" data="Tomato on=ent06 spot=0"/>
    <text name="lacma.ent25" data="Fork on=ent00 spot=3"/>
    <text name="lacma.ent26" data="WineBottle on=ent04 spot=0"/>
    <text name="lacma.ent27" data="Knife on=ent13 spot=4"/>
    <text name="lacma.ent28" data="Tomato on=ent10 spot=5"/>
    <text name="lacma.ent29" data="WineBottle on=ent03 spot=4"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.5 0.75 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
