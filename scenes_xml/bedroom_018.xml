<mujoco model="bedroom_018">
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
    <light name="sun" directional="true" pos="2.375 2.375 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.375 2.375 0" size="0 0 0.05" rgba="0.6251 0.507 0.3637 1"/>
    <geom name="wall_s" type="box" pos="2.375 -0.05 1.3" size="2.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.908 0.8815 0.7666 1"/>
    <geom name="wall_n" type="box" pos="2.375 4.8 1.3" size="2.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.908 0.8815 0.7666 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.375 1.3" size="0.05 2.375 1.3" contype="0" conaffinity="1" rgba="0.908 0.8815 0.7666 1"/>
    <geom name="wall_e" type="box" pos="4.8 2.375 1.3" size="0.05 2.375 1.3" contype="0" conaffinity="1" rgba="0.908 0.8815 0.7666 1"/>
    <geom name="ceiling" type="box" pos="2.375 2.375 2.65" size="2.475 2.475 0.05" group="1" rgba="0.9534 0.9256 0.8049 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.87 1.95 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.704 0.83 0.3" rgba="0.8869 0.797 0.9288 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.83 0.5" size="0.704 0.05 0.5" rgba="0.7095 0.6376 0.743 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.704 0.88 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.3365 3.65 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.6725 0.3365 0.025" rgba="0.4482 0.4589 0.2691 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.4035 0.2019 0.35" rgba="0.3585 0.3671 0.2153 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.6725 0.3365 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.268 0.9 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.589 0.268 0.43" rgba="0.3648 0.272 0.1994 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.589 0.268 0.02" rgba="0.2918 0.2176 0.1595 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.589 0.268 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="1.65 4.4825 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2675 0.2675 0.025" rgba="0.6757 0.4815 0.2373 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1605 0.1605 0.275" rgba="0.5405 0.3852 0.1898 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2675 0.2675 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="1.3 0.152 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.391 0.152 0.58" rgba="0.6918 0.582 0.4038 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.391 0.152 0.02" rgba="0.5534 0.4656 0.3231 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.391 0.152 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="4.5635 3.85 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1865 0.1865 0.26" rgba="0.3583 0.2954 0.3651 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1678 0.1678 0.015" rgba="0.2867 0.2363 0.2921 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1865 0.1865 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.4815 2.3 0" euler="0 0 -1.5708">
      <geom name="ent06_v0" type="box" pos="0 0.1 0.225" size="0.4815 0.3815 0.225" rgba="0.5517 0.2837 0.2674 1"/>
      <geom name="ent06_v1" type="box" pos="0 -0.3815 0.4" size="0.4815 0.1 0.4" rgba="0.4414 0.227 0.2139 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.4" size="0.4815 0.4815 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3.1 0.2605 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.2455 0.275" size="0.2605 0.015 0.275" rgba="0.3135 0.2997 0.3285 1"/>
      <geom name="ent10_left" type="box" pos="-0.2455 0 0.275" size="0.015 0.2605 0.275" rgba="0.3135 0.2997 0.3285 1"/>
      <geom name="ent10_right" type="box" pos="0.2455 0 0.275" size="0.015 0.2605 0.275" rgba="0.3135 0.2997 0.3285 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.535" size="0.2305 0.2305 0.015" rgba="0.3135 0.2997 0.3285 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2305 0.2305 0.015" rgba="0.3135 0.2997 0.3285 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.275" size="0.2605 0.2605 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2605 0.2605 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.77" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2605 0.015 0.275" size="0.2605 0.015 0.275" rgba="0.2665 0.2547 0.2792 1" mass="1"/>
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
    <body name="ent13" pos="4.468 0.8 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.267 0.35" size="0.31 0.015 0.35" rgba="0.5976 0.4056 0.2214 1"/>
      <geom name="ent13_left" type="box" pos="-0.295 0 0.35" size="0.015 0.282 0.35" rgba="0.5976 0.4056 0.2214 1"/>
      <geom name="ent13_right" type="box" pos="0.295 0 0.35" size="0.015 0.282 0.35" rgba="0.5976 0.4056 0.2214 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.28 0.252 0.015" rgba="0.5976 0.4056 0.2214 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.28 0.252 0.015" rgba="0.5976 0.4056 0.2214 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.31 0.282 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.297 0.35" size="0.31 0.015 0.35" rgba="0.5079 0.3448 0.1882 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.25 0.252 0.015" rgba="0.4183 0.2839 0.155 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="3.75 4.4635 0" euler="0 0 3.1416">
      <geom name="ent14_back" type="box" pos="0 -0.2715 0.35" size="0.3155 0.015 0.35" rgba="0.5397 0.3539 0.2756 1"/>
      <geom name="ent14_left" type="box" pos="-0.3005 0 0.35" size="0.015 0.2865 0.35" rgba="0.5397 0.3539 0.2756 1"/>
      <geom name="ent14_right" type="box" pos="0.3005 0 0.35" size="0.015 0.2865 0.35" rgba="0.5397 0.3539 0.2756 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.2855 0.2565 0.015" rgba="0.5397 0.3539 0.2756 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.2855 0.2565 0.015" rgba="0.5397 0.3539 0.2756 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.3155 0.2865 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.3015 0.35" size="0.3155 0.015 0.35" rgba="0.4587 0.3008 0.2342 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.2555 0.2565 0.015" rgba="0.3778 0.2477 0.1929 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="1.7838 4.4825 0.8285" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1115 0.1115 0.2285" rgba="0.9079 0.8928 0.664 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1115 0.1115 0.2285" rgba="0.9079 0.8928 0.664 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.402 0.5073 0.9185" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.102 0.074 0.0185" rgba="0.6211 0.1935 0.2574 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.102 0.074 0.0185" rgba="0.6211 0.1935 0.2574 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.5047 4.0983 0.757" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.037 0.0695 0.007" rgba="0.1653 0.124 0.0596 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.037 0.0695 0.007" rgba="0.1653 0.124 0.0596 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.5162 4.4825 0.659" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0535 0.0535 0.059" rgba="0.8587 0.9639 0.8908 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0535 0.0535 0.059" rgba="0.8587 0.9639 0.8908 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.1683 3.2017 0.803" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0635 0.037 0.053" rgba="0.8665 0.2593 0.1946 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0635 0.037 0.053" rgba="0.8665 0.2593 0.1946 1"/>
    </body>
    <body name="ent20" mocap="true" pos="1.3 0.228 1.205" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.087 0.005 0.005" rgba="0.8894 0.7396 0.1178 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.087 0.005 0.005" rgba="0.8894 0.7396 0.1178 1"/>
    </body>
    <body name="ent21" mocap="true" pos="1.5607 0.076 1.2045" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0555 0.0555 0.0045" rgba="0.8298 0.7866 0.8909 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0555 0.0555 0.0045" rgba="0.8298 0.7866 0.8909 1"/>
    </body>
    <body name="ent22" mocap="true" pos="1.5162 4.6608 0.607" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0375 0.0705 0.007" rgba="0.0943 0.1484 0.1391 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0375 0.0705 0.007" rgba="0.0943 0.1484 0.1391 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.5047 3.2017 0.8845" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.188 0.1615 0.1345" rgba="0.7552 0.5315 0.4361 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.188 0.1615 0.1345" rgba="0.7552 0.5315 0.4361 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.7838 4.3042 0.6065" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0785 0.0065 0.0065" rgba="0.0659 0.2198 0.6932 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0785 0.0065 0.0065" rgba="0.0659 0.2198 0.6932 1"/>
    </body>
    <body name="ent25" mocap="true" pos="1.5162 4.3042 0.605" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.084 0.005 0.005" rgba="0.9191 0.7235 0.1383 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.084 0.005 0.005" rgba="0.9191 0.7235 0.1383 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.134 0.9 0.908" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.043 0.0805 0.008" rgba="0.098 0.1685 0.0839 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.043 0.0805 0.008" rgba="0.098 0.1685 0.0839 1"/>
    </body>
    <body name="ent27" mocap="true" pos="1.0393 0.228 1.349" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0745 0.0745 0.149" rgba="0.225 0.5495 0.6184 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0745 0.0745 0.149" rgba="0.225 0.5495 0.6184 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.1683 3.65 0.805" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.05 0.05 0.055" rgba="0.8731 0.8792 0.9141 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.05 0.05 0.055" rgba="0.8731 0.8792 0.9141 1"/>
    </body>
    <body name="ent29" mocap="true" pos="1.5607 0.228 1.205" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0885 0.005 0.005" rgba="0.9645 0.8363 0.0365 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0885 0.005 0.005" rgba="0.9645 0.8363 0.0365 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.2667 1.598 0.714" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.055 0.055 0.114" rgba="0.8203 0.6639 0.59 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.055 0.055 0.114" rgba="0.8203 0.6639 0.59 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.5047 3.65 0.8655" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.0555 0.0555 0.1155" rgba="0.78 0.7204 0.5771 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.0555 0.0555 0.1155" rgba="0.78 0.7204 0.5771 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.402 0.9 0.9495" euler="0 0 -1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.099 0.0595 0.0495" rgba="0.6497 0.7083 0.8119 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.099 0.0595 0.0495" rgba="0.6497 0.7083 0.8119 1"/>
    </body>
    <body name="ent33" mocap="true" pos="0.134 1.2927 0.911" euler="0 0 -1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.038 0.022 0.011" rgba="0.8248 0.7226 0.3464 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.038 0.022 0.011" rgba="0.8248 0.7226 0.3464 1"/>
    </body>
    <body name="ent34" mocap="true" pos="1.0393 0.076 1.2055" euler="0 0 0">
      <geom name="ent34_box" type="box" pos="0 0 -50" size="0.0635 0.0635 0.0055" rgba="0.9265 0.8022 0.9529 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 0" size="0.0635 0.0635 0.0055" rgba="0.9265 0.8022 0.9529 1"/>
    </body>
    <body name="ent35" mocap="true" pos="1.3 0.076 1.248" euler="0 0 0">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.0955 0.0575 0.048" rgba="0.5675 0.6895 0.8202 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.0955 0.0575 0.048" rgba="0.5675 0.6895 0.8202 1"/>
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
    <text name="lacma.seed" data="18"/>
    <text name="lacma.size" data="4.75 4.75"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="ArmChair"/>
    <text name="lacma.ent10" data="Safe"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent03 spot=2"/>
    <text name="lacma.ent16" data="Book on=ent02 spot=2"/>
    <text name="lacma.ent17" data="CellPhone on=ent01 spot=1"/>
    <text name="lacma.ent18" data="Mug on=ent03 spot=3"/>
    <text name="lacma.ent19" data="AlarmClock on=ent01 spot=5"/>
    <text name="lacma.ent20" data="Pencil on=ent04 spot=0"/>
    <text name="lacma.ent21" data="CD on=ent04 spot=5"/>
    <text name="lacma.ent22" data="CellPhone on=ent03 spot=5"/>
    <text name="lacma.ent23" data="Box on=ent01 spot=2"/>
    <text name="lacma.ent24" data="Pen on=ent03 spot=0"/>
    <text name="lacma.ent25" data="Pencil on=ent03 spot=1"/>
    <text name="lacma.ent26" data="CellPhone on=ent02 spot=3"/>
    <text name="lacma.ent27" data="Vase on=ent04 spot=1"/>
    <text name="lacma.ent28" data="Mug on=ent01 spot=3"/>
    <text name="lacma.ent29" data="Pencil on=ent04 spot=2"/>
    <text name="lacma.ent30" data="Statue on=ent00 spot=0"/>
    <text name="lacma.ent31" data="Statue on=ent01 spot=0"/>
    <text name="lacma.ent32" data="TissueBox on=ent02 spot=0"/>
    <text name="lacma.ent33" data="KeyChain on=ent02 spot=4"/>
    <text name="lacma.ent34" data="CD on=ent04 spot=4"/>
    <text name="lacma.ent35" data="TissueBox on=ent04 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.75 4 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
