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
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.356 0.276 0.45" rgba="0.1687 0.1912 0.2095 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.326 0.246 0.01" rgba="0.1349 0.1529 0.1676 1"/>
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
    <body name="ent10" pos="1.55 0.364 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.349 0.9" size="0.4045 0.015 0.9" rgba="0.831 0.8282 0.98 1"/>
      <geom name="ent10_left" type="box" pos="-0.3895 0 0.9" size="0.015 0.364 0.9" rgba="0.831 0.8282 0.98 1"/>
      <geom name="ent10_right" type="box" pos="0.3895 0 0.9" size="0.015 0.364 0.9" rgba="0.831 0.8282 0.98 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.3745 0.334 0.015" rgba="0.831 0.8282 0.98 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.3745 0.334 0.015" rgba="0.831 0.8282 0.98 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.4045 0.364 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.4045 0.364 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="44.15" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.4045 0.015 0.9" size="0.4045 0.015 0.9" rgba="0.7064 0.704 0.833 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="0.1985 0.8945 0.92" euler="0 0 -1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.1835 0.16" size="0.273 0.015 0.16" rgba="0.1481 0.1735 0.0996 1"/>
      <geom name="ent11_left" type="box" pos="-0.258 0 0.16" size="0.015 0.1985 0.16" rgba="0.1481 0.1735 0.0996 1"/>
      <geom name="ent11_right" type="box" pos="0.258 0 0.16" size="0.015 0.1985 0.16" rgba="0.1481 0.1735 0.0996 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.243 0.1685 0.015" rgba="0.1481 0.1735 0.0996 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.243 0.1685 0.015" rgba="0.1481 0.1735 0.0996 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.273 0.1985 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.273 0.1985 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.94" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.273 0.015 0.16" size="0.273 0.015 0.16" rgba="0.1259 0.1475 0.0847 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="3.764 3.1 0" euler="0 0 1.5708">
      <geom name="ent12_back" type="box" pos="0 -0.221 0.425" size="0.2835 0.015 0.425" rgba="0.6354 0.4525 0.3648 1"/>
      <geom name="ent12_left" type="box" pos="-0.2685 0 0.425" size="0.015 0.236 0.425" rgba="0.6354 0.4525 0.3648 1"/>
      <geom name="ent12_right" type="box" pos="0.2685 0 0.425" size="0.015 0.236 0.425" rgba="0.6354 0.4525 0.3648 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.2535 0.206 0.015" rgba="0.6354 0.4525 0.3648 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.2535 0.206 0.015" rgba="0.6354 0.4525 0.3648 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.2835 0.236 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.2835 0.236 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="42.09" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.2835 0.015 0.425" size="0.2835 0.015 0.425" rgba="0.5401 0.3846 0.3101 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="3.55 0.274 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.259 0.35" size="0.3015 0.015 0.35" rgba="0.4924 0.478 0.3268 1"/>
      <geom name="ent13_left" type="box" pos="-0.2865 0 0.35" size="0.015 0.274 0.35" rgba="0.4924 0.478 0.3268 1"/>
      <geom name="ent13_right" type="box" pos="0.2865 0 0.35" size="0.015 0.274 0.35" rgba="0.4924 0.478 0.3268 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2715 0.244 0.015" rgba="0.4924 0.478 0.3268 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2715 0.244 0.015" rgba="0.4924 0.478 0.3268 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.3015 0.274 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.289 0.35" size="0.3015 0.015 0.35" rgba="0.4186 0.4063 0.2778 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2415 0.244 0.015" rgba="0.3447 0.3346 0.2288 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="3.5133 2.5443 0.9415" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0375 0.094 0.1415" rgba="0.7841 0.7247 0.7255 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0375 0.094 0.1415" rgba="0.7841 0.7247 0.7255 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.0925 3.8 1.242" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.042 0.042 0.042" rgba="0.8634 0.1783 0.0838 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.042 0.042 0.042" rgba="0.8634 0.1783 0.0838 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.613 4.929 0.958" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.098 0.098 0.038" rgba="0.3688 0.4659 0.8544 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.098 0.098 0.038" rgba="0.3688 0.4659 0.8544 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.822 2.427 0.8195" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.054 0.054 0.0595" rgba="0.8689 0.9288 0.8569 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.054 0.054 0.0595" rgba="0.8689 0.9288 0.8569 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.361 4.929 0.9295" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.143 0.019 0.0095" rgba="0.7615 0.6881 0.7616 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.143 0.019 0.0095" rgba="0.7615 0.6881 0.7616 1"/>
    </body>
    <body name="ent20" mocap="true" pos="1.822 2.9 0.7945" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.049 0.0345 0.0345" rgba="0.6798 0.4787 0.2271 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.049 0.0345 0.0345" rgba="0.6798 0.4787 0.2271 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.3505 2.0581 0.935" euler="0 0 -1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.123 0.123 0.015" rgba="0.9582 0.8838 0.9346 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.123 0.123 0.015" rgba="0.9582 0.8838 0.9346 1"/>
    </body>
    <body name="ent22" mocap="true" pos="1.3003 0.531 0.88" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.025 0.025 0.03" rgba="0.9548 0.98 0.7722 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.025 0.025 0.03" rgba="0.9548 0.98 0.7722 1"/>
    </body>
    <body name="ent23" mocap="true" pos="1.865 4.929 0.9725" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0265 0.0265 0.0525" rgba="0.2213 0.1318 0.169 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0265 0.0265 0.0525" rgba="0.2213 0.1318 0.169 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.987 4.929 0.9345" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.122 0.122 0.0145" rgba="0.893 0.9209 0.9562 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.122 0.122 0.0145" rgba="0.893 0.9209 0.9562 1"/>
    </body>
    <body name="ent25" mocap="true" pos="3.735 4.929 0.957" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0955 0.0955 0.037" rgba="0.3711 0.5481 0.9147 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0955 0.0955 0.037" rgba="0.3711 0.5481 0.9147 1"/>
    </body>
    <body name="ent26" mocap="true" pos="1.822 3.373 0.7695" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.0875 0.0145 0.0095" rgba="0.7867 0.7268 0.7686 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.0875 0.0145 0.0095" rgba="0.7867 0.7268 0.7686 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.2775 3.8 1.211" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.1635 0.0435 0.011" rgba="0.1447 0.1825 0.2172 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.1635 0.0435 0.011" rgba="0.1447 0.1825 0.2172 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.3505 2.8904 0.972" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.026 0.026 0.052" rgba="0.9794 0.9594 0.88 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.026 0.026 0.052" rgba="0.9794 0.9594 0.88 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.0925 4.1167 1.235" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.04 0.04 0.035" rgba="0.9262 0.2323 0.0794 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.04 0.04 0.035" rgba="0.9262 0.2323 0.0794 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.3505 1.6419 0.9295" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.085 0.014 0.0095" rgba="0.7372 0.7064 0.8367 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.085 0.014 0.0095" rgba="0.7372 0.7064 0.8367 1"/>
    </body>
    <body name="ent31" mocap="true" pos="2.239 4.929 0.929" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.083 0.014 0.009" rgba="0.7197 0.6495 0.8353 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.083 0.014 0.009" rgba="0.7197 0.6495 0.8353 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.2775 4.1167 1.2545" euler="0 0 -1.5708">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.0275 0.0275 0.0545" rgba="0.2021 0.0745 0.0718 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.0275 0.0275 0.0545" rgba="0.2021 0.0745 0.0718 1"/>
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
    <text name="lacma.ent15" data="Faucet on=ent01 spot=2"/>
    <text name="lacma.ent16" data="Apple on=ent06 spot=3"/>
    <text name="lacma.ent17" data="Bowl on=ent00 spot=1"/>
    <text name="lacma.ent18" data="Mug on=ent04 spot=1"/>
    <text name="lacma.ent19" data="Knife on=ent00 spot=2"/>
    <text name="lacma.ent20" data="Potato on=ent04 spot=0"/>
    <text name="lacma.ent21" data="Plate on=ent03 spot=0"/>
    <text name="lacma.ent22" data="Egg on=ent10 spot=1"/>
    <text name="lacma.ent23" data="PepperShaker on=ent00 spot=5"/>
    <text name="lacma.ent24" data="Plate on=ent00 spot=0"/>
    <text name="lacma.ent25" data="Bowl on=ent00 spot=4"/>
    <text name="lacma.ent26" data="Fork on=ent04 spot=2"/>
    <text name="lacma.ent27" data="Spatula on=ent06 spot=0"/>
    <text name="lacma.ent28" data="SaltShaker on=ent03 spot=4"/>
    <text name="lacma.ent29" data="Tomato on=ent06 spot=4"/>
    <text name="lacma.ent30" data="Fork on=ent03 spot=1"/>
    <text name="lacma.ent31" data="Fork on=ent00 spot=3"/>
    <text name="lacma.ent32" data="PepperShaker on=ent06 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="3 4 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
