<mujoco model="kitchen_001">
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
    <light name="sun" directional="true" pos="2.5 2.75 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.5 2.75 0" size="0 0 0.05" rgba="0.6423 0.6292 0.6125 1"/>
    <geom name="wall_s" type="box" pos="2.5 -0.05 1.3" size="2.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8609 0.7988 0.8365 1"/>
    <geom name="wall_n" type="box" pos="2.5 5.55 1.3" size="2.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8609 0.7988 0.8365 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.75 1.3" size="0.05 2.75 1.3" contype="0" conaffinity="1" rgba="0.8609 0.7988 0.8365 1"/>
    <geom name="wall_e" type="box" pos="5.05 2.75 1.3" size="0.05 2.75 1.3" contype="0" conaffinity="1" rgba="0.8609 0.7988 0.8365 1"/>
    <geom name="ceiling" type="box" pos="2.5 2.75 2.65" size="2.6 2.85 0.05" group="1" rgba="0.904 0.8387 0.8783 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="4.661 3 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="1.3865 0.339 0.44" rgba="0.7337 0.727 0.6446 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="1.3865 0.339 0.02" rgba="0.587 0.5816 0.5157 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="1.3865 0.339 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="3.65 5.236 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.383 0.264 0.4" rgba="0.9083 0.9466 0.8918 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.204 0.46" size="0.383 0.06 0.46" rgba="0.7267 0.7573 0.7134 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.383 0.264 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.9 0.292 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.377 0.292 0.45" rgba="0.2343 0.2335 0.1614 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.347 0.262 0.01" rgba="0.1875 0.1868 0.1291 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.377 0.292 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.307 2.25 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.932 0.307 0.44" rgba="0.8447 0.7348 0.7123 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.932 0.307 0.02" rgba="0.6758 0.5879 0.5699 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.932 0.307 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.05 2.35 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.6645 0.427 0.025" rgba="0.586 0.2931 0.2005 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.3987 0.2562 0.355" rgba="0.4688 0.2345 0.1604 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.6645 0.427 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="4.3 5.3255 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1745 0.1745 0.26" rgba="0.3381 0.4212 0.3482 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.157 0.157 0.015" rgba="0.2705 0.337 0.2785 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1745 0.1745 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.1865 0.6 0" euler="0 0 -1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.48 0.1865 0.58" rgba="0.6607 0.6058 0.4574 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.48 0.1865 0.02" rgba="0.5286 0.4846 0.3659 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.48 0.1865 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="2.3 5.1775 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.3075 0.9" size="0.3585 0.015 0.9" rgba="0.9564 0.9601 0.8682 1"/>
      <geom name="ent10_left" type="box" pos="-0.3435 0 0.9" size="0.015 0.3225 0.9" rgba="0.9564 0.9601 0.8682 1"/>
      <geom name="ent10_right" type="box" pos="0.3435 0 0.9" size="0.015 0.3225 0.9" rgba="0.9564 0.9601 0.8682 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.3285 0.2925 0.015" rgba="0.9564 0.9601 0.8682 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.3285 0.2925 0.015" rgba="0.9564 0.9601 0.8682 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.3585 0.3225 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3585 0.3225 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="43.29" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3585 0.015 0.9" size="0.3585 0.015 0.9" rgba="0.813 0.8161 0.7379 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="4.8285 4.1305 0.92" euler="0 0 1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.1565 0.16" size="0.236 0.015 0.16" rgba="0.1776 0.2245 0.1458 1"/>
      <geom name="ent11_left" type="box" pos="-0.221 0 0.16" size="0.015 0.1715 0.16" rgba="0.1776 0.2245 0.1458 1"/>
      <geom name="ent11_right" type="box" pos="0.221 0 0.16" size="0.015 0.1715 0.16" rgba="0.1776 0.2245 0.1458 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.206 0.1415 0.015" rgba="0.1776 0.2245 0.1458 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.206 0.1415 0.015" rgba="0.1776 0.2245 0.1458 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.236 0.1715 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.236 0.1715 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.46" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.236 0.015 0.16" size="0.236 0.015 0.16" rgba="0.151 0.1908 0.1239 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="1.25 5.2475 0" euler="0 0 3.1416">
      <geom name="ent12_back" type="box" pos="0 -0.2375 0.425" size="0.3025 0.015 0.425" rgba="0.6497 0.5155 0.4015 1"/>
      <geom name="ent12_left" type="box" pos="-0.2875 0 0.425" size="0.015 0.2525 0.425" rgba="0.6497 0.5155 0.4015 1"/>
      <geom name="ent12_right" type="box" pos="0.2875 0 0.425" size="0.015 0.2525 0.425" rgba="0.6497 0.5155 0.4015 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.2725 0.2225 0.015" rgba="0.6497 0.5155 0.4015 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.2725 0.2225 0.015" rgba="0.6497 0.5155 0.4015 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.3025 0.2525 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.3025 0.2525 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="42.37" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.3025 0.015 0.425" size="0.3025 0.015 0.425" rgba="0.5522 0.4381 0.3412 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="4.7645 0.95 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2205 0.35" size="0.259 0.015 0.35" rgba="0.5759 0.3495 0.3385 1"/>
      <geom name="ent13_left" type="box" pos="-0.244 0 0.35" size="0.015 0.2355 0.35" rgba="0.5759 0.3495 0.3385 1"/>
      <geom name="ent13_right" type="box" pos="0.244 0 0.35" size="0.015 0.2355 0.35" rgba="0.5759 0.3495 0.3385 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.229 0.2055 0.015" rgba="0.5759 0.3495 0.3385 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.229 0.2055 0.015" rgba="0.5759 0.3495 0.3385 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.259 0.2355 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2505 0.35" size="0.259 0.015 0.35" rgba="0.4895 0.2971 0.2877 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.199 0.2055 0.015" rgba="0.4031 0.2446 0.2369 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="3.65 5.278 0.9515" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0405 0.101 0.1515" rgba="0.7632 0.7068 0.7221 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0405 0.101 0.1515" rgba="0.7632 0.7068 0.7221 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.307 2.716 0.9585" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.0385 0.0385 0.0385" rgba="0.7979 0.1249 0.0761 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.0385 0.0385 0.0385" rgba="0.7979 0.1249 0.0761 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.0933 0.92 1.2355" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.0915 0.0915 0.0355" rgba="0.335 0.5597 0.8146 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.0915 0.0915 0.0355" rgba="0.335 0.5597 0.8146 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.8365 2.35 0.8135" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.049 0.049 0.0535" rgba="0.8921 0.9685 0.9162 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.049 0.049 0.0535" rgba="0.8921 0.9685 0.9162 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.2635 2.793 0.7705" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.1585 0.021 0.0105" rgba="0.7633 0.7125 0.7174 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.1585 0.021 0.0105" rgba="0.7633 0.7125 0.7174 1"/>
    </body>
    <body name="ent20" mocap="true" pos="4.661 3.2311 0.9525" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0465 0.0325 0.0325" rgba="0.5948 0.5231 0.3153 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0465 0.0325 0.0325" rgba="0.5948 0.5231 0.3153 1"/>
    </body>
    <body name="ent21" mocap="true" pos="4.661 3.6933 0.935" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.125 0.125 0.015" rgba="0.98 0.98 0.98 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.125 0.125 0.015" rgba="0.98 0.98 0.98 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.307 2.0947 0.9525" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.027 0.027 0.0325" rgba="0.98 0.9641 0.8139 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.027 0.027 0.0325" rgba="0.98 0.9641 0.8139 1"/>
    </body>
    <body name="ent23" mocap="true" pos="4.6275 0.8505 0.0995" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.0875 0.0145 0.0095" rgba="0.7082 0.7196 0.7097 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.0875 0.0145 0.0095" rgba="0.7082 0.7196 0.7097 1"/>
    </body>
    <body name="ent24" mocap="true" pos="4.661 2.3067 0.9405" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0515 0.036 0.0205" rgba="0.8951 0.803 0.1726 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0515 0.036 0.0205" rgba="0.8951 0.803 0.1726 1"/>
    </body>
    <body name="ent25" mocap="true" pos="3.2635 1.907 0.792" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0265 0.0265 0.032" rgba="0.98 0.9566 0.7713 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0265 0.0265 0.032" rgba="0.98 0.9566 0.7713 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.307 2.4053 1.027" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.097 0.078 0.107" rgba="0.5936 0.6795 0.6659 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.097 0.078 0.107" rgba="0.5936 0.6795 0.6659 1"/>
    </body>
    <body name="ent27" mocap="true" pos="1.25 5.1363 0.0865" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.051 0.051 0.0565" rgba="0.8934 0.872 0.7785 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.051 0.051 0.0565" rgba="0.8934 0.872 0.7785 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.2797 0.92 1.3555" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0415 0.0415 0.1555" rgba="0.1884 0.3338 0.1912 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0415 0.0415 0.1555" rgba="0.1884 0.3338 0.1912 1"/>
    </body>
    <body name="ent29" mocap="true" pos="3.2635 2.35 0.7735" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.114 0.114 0.0135" rgba="0.9593 0.9519 0.98 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.114 0.114 0.0135" rgba="0.9593 0.9519 0.98 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.307 1.784 0.929" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.078 0.0185 0.009" rgba="0.8102 0.7873 0.7768 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.078 0.0185 0.009" rgba="0.8102 0.7873 0.7768 1"/>
    </body>
    <body name="ent31" mocap="true" pos="4.661 1.8446 0.9365" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.136 0.136 0.0165" rgba="0.9499 0.8802 0.911 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.136 0.136 0.0165" rgba="0.9499 0.8802 0.911 1"/>
    </body>
    <body name="ent32" mocap="true" pos="3.9053 5.074 0.819" euler="0 0 3.1416">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.048 0.0335 0.019" rgba="0.98 0.8003 0.2537 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.048 0.0335 0.019" rgba="0.98 0.8003 0.2537 1"/>
    </body>
    <body name="ent33" mocap="true" pos="0.307 1.4733 0.968" euler="0 0 -1.5708">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.024 0.024 0.048" rgba="0.0903 0.0579 0.0415 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.024 0.024 0.048" rgba="0.0903 0.0579 0.0415 1"/>
    </body>
    <body name="ent34" mocap="true" pos="0.0933 0.6 1.233" euler="0 0 -1.5708">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.164 0.044 0.033" rgba="0.2438 0.3442 0.2585 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.164 0.044 0.033" rgba="0.2438 0.3442 0.2585 1"/>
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
    <text name="lacma.seed" data="1"/>
    <text name="lacma.size" data="5 5.5"/>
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
    <text name="lacma.ent15" data="Faucet on=ent01 spot=3"/>
    <text name="lacma.ent16" data="Apple on=ent03 spot=2"/>
    <text name="lacma.ent17" data="Bowl on=ent06 spot=4"/>
    <text name="lacma.ent18" data="Mug on=ent04 spot=0"/>
    <text name="lacma.ent19" data="Knife on=ent04 spot=5"/>
    <text name="lacma.ent20" data="Potato on=ent00 spot=1"/>
    <text name="lacma.ent21" data="Plate on=ent00 spot=3"/>
    <text name="lacma.ent22" data="Egg on=ent03 spot=1"/>
    <text name="lacma.ent23" data="Fork on=ent13 spot=0"/>
    <text name="lacma.ent24" data="DishSponge on=ent00 spot=2"/>
    <text name="lacma.ent25" data="Egg on=ent04 spot=4"/>
    <text name="lacma.ent26" data="Kettle on=ent03 spot=0"/>
    <text name="lacma.ent27" data="Mug on=ent12 spot=0"/>
    <text name="lacma.ent28" data="WineBottle on=ent06 spot=1"/>
    <text name="lacma.ent29" data="Plate on=ent04 spot=3"/>
    <text name="lacma.ent30" data="Spoon on=ent03 spot=3"/>
    <text name="lacma.ent31" data="Plate on=ent00 spot=4"/>
    <text name="lacma.ent32" data="DishSponge on=ent01 spot=1"/>
    <text name="lacma.ent33" data="PepperShaker on=ent03 spot=5"/>
    <text name="lacma.ent34" data="Ladle on=ent06 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.25 2.75 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
