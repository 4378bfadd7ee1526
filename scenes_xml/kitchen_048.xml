<mujoco model="kitchen_048">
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
    <light name="sun" directional="true" pos="2.375 2.125 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.375 2.125 0" size="0 0 0.05" rgba="0.7489 0.6577 0.6566 1"/>
    <geom name="wall_s" type="box" pos="2.375 -0.05 1.3" size="2.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.8949 0.7858 0.8118 1"/>
    <geom name="wall_n" type="box" pos="2.375 4.3 1.3" size="2.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.8949 0.7858 0.8118 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.125 1.3" size="0.05 2.125 1.3" contype="0" conaffinity="1" rgba="0.8949 0.7858 0.8118 1"/>
    <geom name="wall_e" type="box" pos="4.8 2.125 1.3" size="0.05 2.125 1.3" contype="0" conaffinity="1" rgba="0.8949 0.7858 0.8118 1"/>
    <geom name="ceiling" type="box" pos="2.375 2.125 2.65" size="2.475 2.225 0.05" group="1" rgba="0.9396 0.8251 0.8524 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.6 0.345 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="0.732 0.345 0.44" rgba="0.7449 0.7938 0.6934 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="0.732 0.345 0.02" rgba="0.5959 0.635 0.5547 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="0.732 0.345 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="4.4765 3.15 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.3965 0.2735 0.4" rgba="0.8847 0.8396 0.9753 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2135 0.46" size="0.3965 0.06 0.46" rgba="0.7078 0.6717 0.7802 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.3965 0.2735 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="4.4505 2.2 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.3865 0.2995 0.45" rgba="0.1215 0.2298 0.2383 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.3565 0.2695 0.01" rgba="0.0972 0.1839 0.1907 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.3865 0.2995 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.334 1.6 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.0905 0.334 0.44" rgba="0.7975 0.8212 0.7166 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.0905 0.334 0.02" rgba="0.638 0.657 0.5733 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.0905 0.334 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.35 2.35 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.6085 0.391 0.025" rgba="0.5585 0.4238 0.2289 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.3651 0.2346 0.355" rgba="0.4468 0.339 0.1831 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.6085 0.391 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.8 0.193 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.193 0.193 0.26" rgba="0.3793 0.3379 0.3789 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1737 0.1737 0.015" rgba="0.3035 0.2703 0.3031 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.193 0.193 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="3.95 0.1655 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.4255 0.1655 0.58" rgba="0.6244 0.476 0.4867 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.4255 0.1655 0.02" rgba="0.4995 0.3808 0.3894 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.4255 0.1655 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.401 3.45 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.386 0.9" size="0.4455 0.015 0.9" rgba="0.9139 0.9179 0.9286 1"/>
      <geom name="ent10_left" type="box" pos="-0.4305 0 0.9" size="0.015 0.401 0.9" rgba="0.9139 0.9179 0.9286 1"/>
      <geom name="ent10_right" type="box" pos="0.4305 0 0.9" size="0.015 0.401 0.9" rgba="0.9139 0.9179 0.9286 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.4155 0.371 0.015" rgba="0.9139 0.9179 0.9286 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.4155 0.371 0.015" rgba="0.9139 0.9179 0.9286 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.4455 0.401 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.4455 0.401 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="44.98" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.4455 0.015 0.9" size="0.4455 0.015 0.9" rgba="0.7768 0.7802 0.7893 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="3.0255 0.2085 0.92" euler="0 0 0">
      <geom name="ent11_back" type="box" pos="0 -0.1935 0.16" size="0.2865 0.015 0.16" rgba="0.1913 0.1323 0.1774 1"/>
      <geom name="ent11_left" type="box" pos="-0.2715 0 0.16" size="0.015 0.2085 0.16" rgba="0.1913 0.1323 0.1774 1"/>
      <geom name="ent11_right" type="box" pos="0.2715 0 0.16" size="0.015 0.2085 0.16" rgba="0.1913 0.1323 0.1774 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.2565 0.1785 0.015" rgba="0.1913 0.1323 0.1774 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2565 0.1785 0.015" rgba="0.1913 0.1323 0.1774 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.2865 0.2085 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2865 0.2085 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="42.13" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2865 0.015 0.16" size="0.2865 0.015 0.16" rgba="0.1626 0.1125 0.1508 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="2.35 4.002 0" euler="0 0 3.1416">
      <geom name="ent12_back" type="box" pos="0 -0.233 0.425" size="0.298 0.015 0.425" rgba="0.6016 0.4781 0.4086 1"/>
      <geom name="ent12_left" type="box" pos="-0.283 0 0.425" size="0.015 0.248 0.425" rgba="0.6016 0.4781 0.4086 1"/>
      <geom name="ent12_right" type="box" pos="0.283 0 0.425" size="0.015 0.248 0.425" rgba="0.6016 0.4781 0.4086 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.268 0.218 0.015" rgba="0.6016 0.4781 0.4086 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.268 0.218 0.015" rgba="0.6016 0.4781 0.4086 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.298 0.248 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.298 0.248 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="42.3" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.298 0.015 0.425" size="0.298 0.015 0.425" rgba="0.5114 0.4064 0.3473 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="4.5075 0.85 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2275 0.35" size="0.2665 0.015 0.35" rgba="0.4772 0.4688 0.3743 1"/>
      <geom name="ent13_left" type="box" pos="-0.2515 0 0.35" size="0.015 0.2425 0.35" rgba="0.4772 0.4688 0.3743 1"/>
      <geom name="ent13_right" type="box" pos="0.2515 0 0.35" size="0.015 0.2425 0.35" rgba="0.4772 0.4688 0.3743 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2365 0.2125 0.015" rgba="0.4772 0.4688 0.3743 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2365 0.2125 0.015" rgba="0.4772 0.4688 0.3743 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2665 0.2425 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2575 0.35" size="0.2665 0.015 0.35" rgba="0.4057 0.3985 0.3182 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2065 0.2125 0.015" rgba="0.3341 0.3282 0.262 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="4.3098 3.4143 0.957" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.042 0.105 0.157" rgba="0.7043 0.7515 0.7751 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.042 0.105 0.157" rgba="0.7043 0.7515 0.7751 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.6663 0.2483 1.2425" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.0425 0.0425 0.0425" rgba="0.8122 0.1135 0.1502 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.0425 0.0425 0.0425" rgba="0.8122 0.1135 0.1502 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.334 1.4183 0.955" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.09 0.09 0.035" rgba="0.2329 0.4278 0.785 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.09 0.09 0.035" rgba="0.2329 0.4278 0.785 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.334 1.0548 0.972" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.047 0.047 0.052" rgba="0.8517 0.9459 0.8583 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.047 0.047 0.052" rgba="0.8517 0.9459 0.8583 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.112 0.1725 0.93" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.147 0.0195 0.01" rgba="0.6271 0.6658 0.8288 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.147 0.0195 0.01" rgba="0.6271 0.6658 0.8288 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.334 2.5087 0.9575" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0535 0.0375 0.0375" rgba="0.595 0.4999 0.214 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0535 0.0375 0.0375" rgba="0.595 0.4999 0.214 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.35 2.1545 0.7745" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.12 0.12 0.0145" rgba="0.98 0.98 0.98 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.12 0.12 0.0145" rgba="0.98 0.98 0.98 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.2155 3.173 0.878" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0235 0.0235 0.028" rgba="0.9207 0.8531 0.8086 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0235 0.0235 0.028" rgba="0.9207 0.8531 0.8086 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.334 1.7817 1.0065" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0335 0.0335 0.0865" rgba="0.4362 0.7107 0.3598 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0335 0.0335 0.0865" rgba="0.4362 0.7107 0.3598 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.6 0.1725 1.0095" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.035 0.035 0.0895" rgba="0.3507 0.6531 0.4359 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.035 0.035 0.0895" rgba="0.3507 0.6531 0.4359 1"/>
    </body>
    <body name="ent25" mocap="true" pos="4.2337 0.2483 1.207" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.094 0.014 0.007" rgba="0.8027 0.7648 0.8042 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.094 0.014 0.007" rgba="0.8027 0.7648 0.8042 1"/>
    </body>
    <body name="ent26" mocap="true" pos="4.2337 0.0827 1.2385" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0385 0.0385 0.0385" rgba="0.7696 0.118 0.172 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0385 0.0385 0.0385" rgba="0.7696 0.118 0.172 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.7557 2.5455 0.7735" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.1135 0.1135 0.0135" rgba="0.8854 0.8993 0.98 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.1135 0.1135 0.0135" rgba="0.8854 0.8993 0.98 1"/>
    </body>
    <body name="ent28" mocap="true" pos="3.95 0.2483 1.227" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.136 0.0365 0.027" rgba="0.3293 0.3149 0.3269 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.136 0.0365 0.027" rgba="0.3293 0.3149 0.3269 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2.35 2.5455 0.771" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.1625 0.0215 0.011" rgba="0.6691 0.7391 0.7434 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.1625 0.0215 0.011" rgba="0.6691 0.7391 0.7434 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.334 0.6913 0.972" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.026 0.026 0.052" rgba="0.1147 0.1947 0.0715 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.026 0.026 0.052" rgba="0.1147 0.1947 0.0715 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.5865 3.173 0.8895" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.0395 0.0395 0.0395" rgba="0.721 0.1473 0.0932 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.0395 0.0395 0.0395" rgba="0.721 0.1473 0.0932 1"/>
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
    <text name="lacma.seed" data="48"/>
    <text name="lacma.size" data="4.75 4.25"/>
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
    <text name="lacma.ent16" data="Apple on=ent06 spot=1"/>
    <text name="lacma.ent17" data="Bowl on=ent03 spot=1"/>
    <text name="lacma.ent18" data="Mug on=ent03 spot=3"/>
    <text name="lacma.ent19" data="Knife on=ent00 spot=4"/>
    <text name="lacma.ent20" data="Potato on=ent03 spot=4"/>
    <text name="lacma.ent21" data="Plate on=ent04 spot=3"/>
    <text name="lacma.ent22" data="Egg on=ent10 spot=5"/>
    <text name="lacma.ent23" data="SoapBottle on=ent03 spot=0"/>
    <text name="lacma.ent24" data="SoapBottle on=ent00 spot=3"/>
    <text name="lacma.ent25" data="ButterKnife on=ent06 spot=2"/>
    <text name="lacma.ent26" data="Apple on=ent06 spot=5"/>
    <text name="lacma.ent27" data="Plate on=ent04 spot=2"/>
    <text name="lacma.ent28" data="Ladle on=ent06 spot=0"/>
    <text name="lacma.ent29" data="Knife on=ent04 spot=0"/>
    <text name="lacma.ent30" data="PepperShaker on=ent03 spot=5"/>
    <text name="lacma.ent31" data="Apple on=ent10 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.25 2.75 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
