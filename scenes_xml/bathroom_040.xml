<mujoco model="bathroom_040">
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
    <light name="sun" directional="true" pos="1.625 1.875 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.625 1.875 0" size="0 0 0.05" rgba="0.7734 0.7738 0.831 1"/>
    <geom name="wall_s" type="box" pos="1.625 -0.05 1.3" size="1.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.9008 0.87 0.8353 1"/>
    <geom name="wall_n" type="box" pos="1.625 3.8 1.3" size="1.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.9008 0.87 0.8353 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.9008 0.87 0.8353 1"/>
    <geom name="wall_e" type="box" pos="3.3 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.9008 0.87 0.8353 1"/>
    <geom name="ceiling" type="box" pos="1.625 1.875 2.65" size="1.725 1.975 0.05" group="1" rgba="0.9458 0.9135 0.8771 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.55 3.39 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1389 0.26 0.21" rgba="0.9715 0.98 0.9468 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.26 0.375" size="0.2315 0.1 0.375" rgba="0.7772 0.784 0.7575 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.2315 0.36 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.3105 1.45 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.451 0.3105 0.4" rgba="0.8745 0.8203 0.8846 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2505 0.46" size="0.451 0.06 0.46" rgba="0.6996 0.6562 0.7077 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.451 0.3105 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.95 3.373 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.754 0.377 0.075" rgba="0.9213 0.9759 0.8773 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.327 0.275" size="0.754 0.05 0.275" rgba="0.737 0.7807 0.7018 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.754 0.377 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2.3 0.2725 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.871 0.2725 0.44" rgba="0.7236 0.7111 0.7369 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.871 0.2725 0.02" rgba="0.5789 0.5689 0.5895 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.871 0.2725 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.09 3.1 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.16 0.16 0.26" rgba="0.2997 0.3259 0.3412 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.144 0.144 0.015" rgba="0.2398 0.2607 0.2729 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.16 0.16 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.053 0.45 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 -0.033 0.85" size="0.1765 0.02 0.25" rgba="0.725 0.6375 0.747 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.1765 0.053 0.02" rgba="0.58 0.51 0.5976 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.1765 0.053 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.1735 2.45 0" euler="0 0 -1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.447 0.1735 0.58" rgba="0.6275 0.5869 0.4882 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.447 0.1735 0.02" rgba="0.502 0.4695 0.3906 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.447 0.1735 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="2.9655 1.8 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.2695 0.425" size="0.3415 0.015 0.425" rgba="0.6562 0.4596 0.3884 1"/>
      <geom name="ent10_left" type="box" pos="-0.3265 0 0.425" size="0.015 0.2845 0.425" rgba="0.6562 0.4596 0.3884 1"/>
      <geom name="ent10_right" type="box" pos="0.3265 0 0.425" size="0.015 0.2845 0.425" rgba="0.6562 0.4596 0.3884 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.3115 0.2545 0.015" rgba="0.6562 0.4596 0.3884 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.3115 0.2545 0.015" rgba="0.6562 0.4596 0.3884 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.3415 0.2845 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3415 0.2845 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="43.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3415 0.015 0.425" size="0.3415 0.015 0.425" rgba="0.5578 0.3907 0.3302 1" mass="1"/>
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
    <body name="ent13" pos="0.9 0.281 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.266 0.35" size="0.309 0.015 0.35" rgba="0.5418 0.373 0.311 1"/>
      <geom name="ent13_left" type="box" pos="-0.294 0 0.35" size="0.015 0.281 0.35" rgba="0.5418 0.373 0.311 1"/>
      <geom name="ent13_right" type="box" pos="0.294 0 0.35" size="0.015 0.281 0.35" rgba="0.5418 0.373 0.311 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.279 0.251 0.015" rgba="0.5418 0.373 0.311 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.279 0.251 0.015" rgba="0.5418 0.373 0.311 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.309 0.281 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.296 0.35" size="0.309 0.015 0.35" rgba="0.4606 0.317 0.2643 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.249 0.251 0.015" rgba="0.3793 0.2611 0.2177 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.4957 1.45 0.965" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.044 0.11 0.165" rgba="0.7975 0.7593 0.8465 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.044 0.11 0.165" rgba="0.7975 0.7593 0.8465 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.5742 0.2725 0.934" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.0425 0.0285 0.014" rgba="0.8985 0.698 0.7789 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.0425 0.0285 0.014" rgba="0.8985 0.698 0.7789 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.4452 0.2725 0.9305" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.1315 0.1315 0.0105" rgba="0.4949 0.2817 0.6077 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.1315 0.1315 0.0105" rgba="0.4949 0.2817 0.6077 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.6194 3.4633 0.4785" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.0585 0.0585 0.0585" rgba="0.98 0.98 0.98 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.0585 0.0585 0.0585" rgba="0.98 0.98 0.98 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.1548 0.2725 1.0425" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.039 0.039 0.1225" rgba="0.1294 0.4296 0.9374 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.039 0.039 0.1225" rgba="0.1294 0.4296 0.9374 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.053 0.4206 1.264" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.1455 0.024 0.194" rgba="0.326 0.5566 0.9216 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.1455 0.024 0.194" rgba="0.326 0.5566 0.9216 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.2603 2.748 1.265" euler="0 0 -1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0325 0.0325 0.065" rgba="0.98 0.8458 0.7845 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0325 0.0325 0.065" rgba="0.98 0.8458 0.7845 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.7355 0.2725 1.0615" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0565 0.0565 0.1415" rgba="0.1823 0.631 0.3013 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0565 0.0565 0.1415" rgba="0.1823 0.631 0.3013 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.4806 3.29 0.5795" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.064 0.064 0.1595" rgba="0.1755 0.5706 0.2213 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.064 0.064 0.1595" rgba="0.1755 0.5706 0.2213 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.0867 2.152 1.2535" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.1075 0.0645 0.0535" rgba="0.6302 0.8174 0.8876 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.1075 0.0645 0.0535" rgba="0.6302 0.8174 0.8876 1"/>
    </body>
    <body name="ent25" mocap="true" pos="1.8645 0.2725 1.013" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0365 0.0365 0.093" rgba="0.343 0.6703 0.3679 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0365 0.0365 0.093" rgba="0.343 0.6703 0.3679 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.0258 0.2725 1.076" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.0625 0.0625 0.156" rgba="0.2749 0.5993 0.3226 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.0625 0.0625 0.156" rgba="0.2749 0.5993 0.3226 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.2603 2.45 1.3335" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.043 0.043 0.1335" rgba="0.2253 0.5391 0.849 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.043 0.043 0.1335" rgba="0.2253 0.5391 0.849 1"/>
    </body>
    <body name="ent28" mocap="true" pos="1.4527 3.4865 0.1595" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.12 0.12 0.0095" rgba="0.4886 0.3035 0.611 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.12 0.12 0.0095" rgba="0.4886 0.3035 0.611 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2.4806 3.1167 0.548" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.041 0.041 0.128" rgba="0.1489 0.465 0.8661 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.041 0.041 0.128" rgba="0.1489 0.465 0.8661 1"/>
    </body>
    <body name="ent30" mocap="true" pos="2.4806 3.4633 0.5105" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.0355 0.0355 0.0905" rgba="0.3254 0.7698 0.3656 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.0355 0.0355 0.0905" rgba="0.3254 0.7698 0.3656 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.4473 3.1595 0.1655" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.047 0.031 0.0155" rgba="0.8895 0.6442 0.802 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.047 0.031 0.0155" rgba="0.8895 0.6442 0.802 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.2453 1.7507 0.816" euler="0 0 -1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.0475 0.0315 0.016" rgba="0.9237 0.6924 0.7662 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.0475 0.0315 0.016" rgba="0.9237 0.6924 0.7662 1"/>
    </body>
    <body name="ent33" mocap="true" pos="0.2603 2.152 1.255" euler="0 0 -1.5708">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.055 0.055 0.055" rgba="0.98 0.9302 0.9135 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.055 0.055 0.055" rgba="0.98 0.9302 0.9135 1"/>
    </body>
    <body name="ent34" mocap="true" pos="2.6194 3.29 0.581" euler="0 0 3.1416">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.0645 0.0645 0.161" rgba="0.2158 0.5821 0.2777 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.0645 0.0645 0.161" rgba="0.2158 0.5821 0.2777 1"/>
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
    <text name="lacma.seed" data="40"/>
    <text name="lacma.size" data="3.25 3.75"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent06" data="Shelf"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=0"/>
    <text name="lacma.ent16" data="SoapBar on=ent03 spot=4"/>
    <text name="lacma.ent17" data="Cloth on=ent03 spot=1"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent00 spot=4"/>
    <text name="lacma.ent19" data="SprayBottle on=ent03 spot=0"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=1"/>
    <text name="lacma.ent21" data="Candle on=ent06 spot=1"/>
    <text name="lacma.ent22" data="ScrubBrush on=ent03 spot=3"/>
    <text name="lacma.ent23" data="ScrubBrush on=ent00 spot=3"/>
    <text name="lacma.ent24" data="TissueBox on=ent06 spot=5"/>
    <text name="lacma.ent25" data="SoapBottle on=ent03 spot=2"/>
    <text name="lacma.ent26" data="ScrubBrush on=ent03 spot=5"/>
    <text name="lacma.ent27" data="SprayBottle on=ent06 spot=0"/>
    <text name="lacma.ent28" data="Cloth on=ent02 spot=4"/>
    <text name="lacma.ent29" data="SprayBottle on=ent00 spot=1"/>
    <text name="lacma.ent30" data="SoapBottle on=ent00 spot=5"/>
    <text name="lacma.ent31" data="SoapBar on=ent02 spot=2"/>
    <text name="lacma.ent32" data="SoapBar on=ent01 spot=4"/>
    <text name="lacma.ent33" data="ToiletPaper on=ent06 spot=2"/>
    <text name="lacma.ent34" data="ScrubBrush on=ent00 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1 2.5 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
