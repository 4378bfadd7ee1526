<mujoco model="bedroom_033">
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
    <light name="sun" directional="true" pos="2.25 2 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.25 2 0" size="0 0 0.05" rgba="0.5906 0.5125 0.3505 1"/>
    <geom name="wall_s" type="box" pos="2.25 -0.05 1.3" size="2.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.9026 0.7932 0.8133 1"/>
    <geom name="wall_n" type="box" pos="2.25 4.05 1.3" size="2.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.9026 0.7932 0.8133 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2 1.3" size="0.05 2 1.3" contype="0" conaffinity="1" rgba="0.9026 0.7932 0.8133 1"/>
    <geom name="wall_e" type="box" pos="4.55 2 1.3" size="0.05 2 1.3" contype="0" conaffinity="1" rgba="0.9026 0.7932 0.8133 1"/>
    <geom name="ceiling" type="box" pos="2.25 2 2.65" size="2.35 2.1 0.05" group="1" rgba="0.9477 0.8328 0.854 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.85 1.1225 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.898 1.0725 0.3" rgba="0.7787 0.9112 0.8932 1"/>
      <geom name="ent00_v1" type="box" pos="0 -1.0725 0.5" size="0.898 0.05 0.5" rgba="0.623 0.729 0.7146 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.898 1.1225 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="4.176 0.85 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.648 0.324 0.025" rgba="0.4603 0.3867 0.3286 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.3888 0.1944 0.35" rgba="0.3682 0.3094 0.2629 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.648 0.324 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="4.2415 3.05 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.5685 0.2585 0.43" rgba="0.3929 0.2804 0.1876 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.5685 0.2585 0.02" rgba="0.3143 0.2243 0.15 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.5685 0.2585 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.281 3.05 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.281 0.281 0.025" rgba="0.5467 0.3979 0.3617 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1686 0.1686 0.275" rgba="0.4374 0.3183 0.2894 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.281 0.281 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.7 0.1735 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.4465 0.1735 0.58" rgba="0.6151 0.626 0.4636 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.4465 0.1735 0.02" rgba="0.492 0.5008 0.3709 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.4465 0.1735 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="2.95 3.809 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.191 0.191 0.26" rgba="0.2364 0.3318 0.3756 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1719 0.1719 0.015" rgba="0.1891 0.2654 0.3005 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.191 0.191 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="1.4 3.5195 0" euler="0 0 3.1416">
      <geom name="ent06_v0" type="box" pos="0 0.1 0.225" size="0.4805 0.3805 0.225" rgba="0.5467 0.3779 0.3405 1"/>
      <geom name="ent06_v1" type="box" pos="0 -0.3805 0.4" size="0.4805 0.1 0.4" rgba="0.4374 0.3023 0.2724 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.4" size="0.4805 0.4805 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="0.5 3.754 0" euler="0 0 3.1416">
      <geom name="ent07_v0" type="box" pos="0 0 0.575" size="0.246 0.246 0.025" rgba="0.6415 0.4844 0.359 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.275" size="0.1476 0.1476 0.275" rgba="0.5132 0.3875 0.2872 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.3" size="0.246 0.246 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.2235 2.25 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.2085 0.275" size="0.2235 0.015 0.275" rgba="0.2727 0.3213 0.3818 1"/>
      <geom name="ent10_left" type="box" pos="-0.2085 0 0.275" size="0.015 0.2235 0.275" rgba="0.2727 0.3213 0.3818 1"/>
      <geom name="ent10_right" type="box" pos="0.2085 0 0.275" size="0.015 0.2235 0.275" rgba="0.2727 0.3213 0.3818 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.535" size="0.1935 0.1935 0.015" rgba="0.2727 0.3213 0.3818 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.1935 0.1935 0.015" rgba="0.2727 0.3213 0.3818 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.275" size="0.2235 0.2235 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2235 0.2235 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.31" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2235 0.015 0.275" size="0.2235 0.015 0.275" rgba="0.2318 0.2731 0.3245 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="0.2815 1.6 0" euler="0 0 -1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.2665 0.425" size="0.338 0.015 0.425" rgba="0.6961 0.5758 0.2833 1"/>
      <geom name="ent11_left" type="box" pos="-0.323 0 0.425" size="0.015 0.2815 0.425" rgba="0.6961 0.5758 0.2833 1"/>
      <geom name="ent11_right" type="box" pos="0.323 0 0.425" size="0.015 0.2815 0.425" rgba="0.6961 0.5758 0.2833 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.835" size="0.308 0.2515 0.015" rgba="0.6961 0.5758 0.2833 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.308 0.2515 0.015" rgba="0.6961 0.5758 0.2833 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.425" size="0.338 0.2815 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.338 0.2815 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="42.94" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.338 0.015 0.425" size="0.338 0.015 0.425" rgba="0.5917 0.4894 0.2408 1" mass="1"/>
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
    <body name="ent13" pos="2.3 3.7695 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.2155 0.35" size="0.2535 0.015 0.35" rgba="0.4803 0.3412 0.2849 1"/>
      <geom name="ent13_left" type="box" pos="-0.2385 0 0.35" size="0.015 0.2305 0.35" rgba="0.4803 0.3412 0.2849 1"/>
      <geom name="ent13_right" type="box" pos="0.2385 0 0.35" size="0.015 0.2305 0.35" rgba="0.4803 0.3412 0.2849 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2235 0.2005 0.015" rgba="0.4803 0.3412 0.2849 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2235 0.2005 0.015" rgba="0.4803 0.3412 0.2849 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2535 0.2305 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2455 0.35" size="0.2535 0.015 0.35" rgba="0.4082 0.29 0.2421 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.1935 0.2005 0.015" rgba="0.3362 0.2388 0.1994 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="4.338 1.282 0.972" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1085 0.1085 0.222" rgba="0.9094 0.8817 0.5787 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1085 0.1085 0.222" rgba="0.9094 0.8817 0.5787 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.4683 2.9095 0.618" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1 0.073 0.018" rgba="0.5975 0.2412 0.2737 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1 0.073 0.018" rgba="0.5975 0.2412 0.2737 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.664 3.631 0.607" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0365 0.069 0.007" rgba="0.0703 0.099 0.1633 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0365 0.069 0.007" rgba="0.0703 0.099 0.1633 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.4683 3.1905 0.6595" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.054 0.054 0.0595" rgba="0.8491 0.8858 0.7929 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.054 0.054 0.0595" rgba="0.8491 0.8858 0.7929 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.5 3.631 0.6465" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.056 0.0325 0.0465" rgba="0.874 0.3219 0.1572 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.056 0.0325 0.0465" rgba="0.874 0.3219 0.1572 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.0937 2.9095 0.6055" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.09 0.0055 0.0055" rgba="0.8995 0.8256 0.0814 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.09 0.0055 0.0055" rgba="0.8995 0.8256 0.0814 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.7 0.2603 1.205" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.057 0.057 0.005" rgba="0.8844 0.9272 0.9462 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.057 0.057 0.005" rgba="0.8844 0.9272 0.9462 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.5 3.877 0.6515" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.103 0.0615 0.0515" rgba="0.5819 0.7638 0.7755 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.103 0.0615 0.0515" rgba="0.5819 0.7638 0.7755 1"/>
    </body>
    <body name="ent23" mocap="true" pos="4.1122 2.671 0.9215" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.1185 0.0865 0.0215" rgba="0.5643 0.2603 0.2565 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.1185 0.0865 0.0215" rgba="0.5643 0.2603 0.2565 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.4 3.2292 0.514" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.2395 0.186 0.064" rgba="0.8959 0.8178 0.6408 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.2395 0.186 0.064" rgba="0.8959 0.8178 0.6408 1"/>
    </body>
    <body name="ent25" mocap="true" pos="3.299 1.1725 0.657" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.2145 0.167 0.057" rgba="0.8289 0.831 0.6044 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.2145 0.167 0.057" rgba="0.8289 0.831 0.6044 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.7 0.0867 1.205" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.061 0.061 0.005" rgba="0.8618 0.9089 0.881 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.061 0.061 0.005" rgba="0.8618 0.9089 0.881 1"/>
    </body>
    <body name="ent27" mocap="true" pos="4.3708 2.671 0.907" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0235 0.0235 0.007" rgba="0.6472 0.6686 0.2576 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0235 0.0235 0.007" rgba="0.6472 0.6686 0.2576 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.0937 3.1905 0.6055" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0925 0.0055 0.0055" rgba="0.98 0.8312 0.132 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0925 0.0055 0.0055" rgba="0.98 0.8312 0.132 1"/>
    </body>
    <body name="ent29" mocap="true" pos="4.014 1.282 0.7555" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0915 0.0055 0.0055" rgba="0.8959 0.8725 0.0506 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0915 0.0055 0.0055" rgba="0.8959 0.8725 0.0506 1"/>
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
    <text name="lacma.seed" data="33"/>
    <text name="lacma.size" data="4.5 4"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="ArmChair"/>
    <text name="lacma.ent07" data="SideTable"/>
    <text name="lacma.ent10" data="Safe"/>
    <text name="lacma.ent11" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent01 spot=5"/>
    <text name="lacma.ent16" data="Book on=ent03 spot=1"/>
    <text name="lacma.ent17" data="CellPhone on=ent07 spot=1"/>
    <text name="lacma.ent18" data="Mug on=ent03 spot=0"/>
    <text name="lacma.ent19" data="AlarmClock on=ent07 spot=0"/>
    <text name="lacma.ent20" data="Pencil on=ent03 spot=5"/>
    <text name="lacma.ent21" data="CD on=ent04 spot=0"/>
    <text name="lacma.ent22" data="TissueBox on=ent07 spot=3"/>
    <text name="lacma.ent23" data="Book on=ent02 spot=1"/>
    <text name="lacma.ent24" data="Pillow on=ent06 spot=0"/>
    <text name="lacma.ent25" data="Pillow on=ent00 spot=3"/>
    <text name="lacma.ent26" data="CD on=ent04 spot=3"/>
    <text name="lacma.ent27" data="Watch on=ent02 spot=4"/>
    <text name="lacma.ent28" data="Pencil on=ent03 spot=4"/>
    <text name="lacma.ent29" data="Pencil on=ent01 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.25 0.75 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
