<mujoco model="kitchen_005">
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
    <light name="sun" directional="true" pos="2.625 3.125 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.625 3.125 0" size="0 0 0.05" rgba="0.6463 0.6752 0.6636 1"/>
    <geom name="wall_s" type="box" pos="2.625 -0.05 1.3" size="2.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.9043 0.8263 0.8085 1"/>
    <geom name="wall_n" type="box" pos="2.625 6.3 1.3" size="2.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.9043 0.8263 0.8085 1"/>
    <geom name="wall_w" type="box" pos="-0.05 3.125 1.3" size="0.05 3.125 1.3" contype="0" conaffinity="1" rgba="0.9043 0.8263 0.8085 1"/>
    <geom name="wall_e" type="box" pos="5.3 3.125 1.3" size="0.05 3.125 1.3" contype="0" conaffinity="1" rgba="0.9043 0.8263 0.8085 1"/>
    <geom name="ceiling" type="box" pos="2.625 3.125 2.65" size="2.725 3.225 0.05" group="1" rgba="0.9496 0.8677 0.8489 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.8 5.906 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="1.3785 0.344 0.44" rgba="0.7515 0.8127 0.7364 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="1.3785 0.344 0.02" rgba="0.6012 0.6501 0.5891 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="1.3785 0.344 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.305 4.55 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.443 0.305 0.4" rgba="0.8257 0.8947 0.9704 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.245 0.46" size="0.443 0.06 0.46" rgba="0.6605 0.7158 0.7763 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.443 0.305 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.15 0.264 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.3405 0.264 0.45" rgba="0.1819 0.1789 0.2033 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.3105 0.234 0.01" rgba="0.1455 0.1431 0.1626 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.3405 0.264 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="3.3 0.345 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.195 0.345 0.44" rgba="0.7493 0.8037 0.7871 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.195 0.345 0.02" rgba="0.5995 0.643 0.6297 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.195 0.345 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3 3.35 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.681 0.4375 0.025" rgba="0.5713 0.3601 0.1284 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.4086 0.2625 0.355" rgba="0.457 0.2881 0.1027 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.681 0.4375 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="5.073 2.95 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.177 0.177 0.26" rgba="0.3026 0.4191 0.2463 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1593 0.1593 0.015" rgba="0.2421 0.3352 0.1971 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.177 0.177 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="1.4 6.068 0" euler="0 0 3.1416">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.4675 0.182 0.58" rgba="0.6678 0.5971 0.3758 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.4675 0.182 0.02" rgba="0.5343 0.4777 0.3006 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.4675 0.182 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.3295 3.25 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.3145 0.9" size="0.366 0.015 0.9" rgba="0.8838 0.8693 0.9551 1"/>
      <geom name="ent10_left" type="box" pos="-0.351 0 0.9" size="0.015 0.3295 0.9" rgba="0.8838 0.8693 0.9551 1"/>
      <geom name="ent10_right" type="box" pos="0.351 0 0.9" size="0.015 0.3295 0.9" rgba="0.8838 0.8693 0.9551 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.336 0.2995 0.015" rgba="0.8838 0.8693 0.9551 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.336 0.2995 0.015" rgba="0.8838 0.8693 0.9551 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.366 0.3295 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.366 0.3295 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="43.43" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.366 0.015 0.9" size="0.366 0.015 0.9" rgba="0.7512 0.7389 0.8119 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="4.234 0.175 0.92" euler="0 0 0">
      <geom name="ent11_back" type="box" pos="0 -0.16 0.16" size="0.241 0.015 0.16" rgba="0.2234 0.0724 0.2416 1"/>
      <geom name="ent11_left" type="box" pos="-0.226 0 0.16" size="0.015 0.175 0.16" rgba="0.2234 0.0724 0.2416 1"/>
      <geom name="ent11_right" type="box" pos="0.226 0 0.16" size="0.015 0.175 0.16" rgba="0.2234 0.0724 0.2416 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.211 0.145 0.015" rgba="0.2234 0.0724 0.2416 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.211 0.145 0.015" rgba="0.2234 0.0724 0.2416 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.241 0.175 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.241 0.175 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.52" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.241 0.015 0.16" size="0.241 0.015 0.16" rgba="0.1899 0.0615 0.2053 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="5.036 4.85 0" euler="0 0 1.5708">
      <geom name="ent12_back" type="box" pos="0 -0.199 0.425" size="0.257 0.015 0.425" rgba="0.6945 0.4537 0.3425 1"/>
      <geom name="ent12_left" type="box" pos="-0.242 0 0.425" size="0.015 0.214 0.425" rgba="0.6945 0.4537 0.3425 1"/>
      <geom name="ent12_right" type="box" pos="0.242 0 0.425" size="0.015 0.214 0.425" rgba="0.6945 0.4537 0.3425 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.227 0.184 0.015" rgba="0.6945 0.4537 0.3425 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.227 0.184 0.015" rgba="0.6945 0.4537 0.3425 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.257 0.214 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.257 0.214 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="41.72" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.257 0.015 0.425" size="0.257 0.015 0.425" rgba="0.5903 0.3857 0.2911 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="4.975 1.45 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.26 0.35" size="0.3025 0.015 0.35" rgba="0.5654 0.4605 0.3592 1"/>
      <geom name="ent13_left" type="box" pos="-0.2875 0 0.35" size="0.015 0.275 0.35" rgba="0.5654 0.4605 0.3592 1"/>
      <geom name="ent13_right" type="box" pos="0.2875 0 0.35" size="0.015 0.275 0.35" rgba="0.5654 0.4605 0.3592 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2725 0.245 0.015" rgba="0.5654 0.4605 0.3592 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2725 0.245 0.015" rgba="0.5654 0.4605 0.3592 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.3025 0.275 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.29 0.35" size="0.3025 0.015 0.35" rgba="0.4806 0.3914 0.3053 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2425 0.245 0.015" rgba="0.3958 0.3223 0.2514 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="0.261 1.65 0" euler="0 0 -1.5708">
      <geom name="ent14_back" type="box" pos="0 -0.246 0.35" size="0.2875 0.015 0.35" rgba="0.4784 0.4839 0.3217 1"/>
      <geom name="ent14_left" type="box" pos="-0.2725 0 0.35" size="0.015 0.261 0.35" rgba="0.4784 0.4839 0.3217 1"/>
      <geom name="ent14_right" type="box" pos="0.2725 0 0.35" size="0.015 0.261 0.35" rgba="0.4784 0.4839 0.3217 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.2575 0.231 0.015" rgba="0.4784 0.4839 0.3217 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.2575 0.231 0.015" rgba="0.4784 0.4839 0.3217 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.2875 0.261 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.276 0.35" size="0.2875 0.015 0.35" rgba="0.4066 0.4113 0.2734 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.2275 0.231 0.015" rgba="0.3349 0.3388 0.2252 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="0.2425 4.55 0.9575" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.042 0.105 0.1575" rgba="0.7338 0.8201 0.8325 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.042 0.105 0.1575" rgba="0.7338 0.8201 0.8325 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.8975 0.345 0.9585" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.0385 0.0385 0.0385" rgba="0.8734 0.1386 0.0769 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.0385 0.0385 0.0385" rgba="0.8734 0.1386 0.0769 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.4 5.977 1.234" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.0875 0.0875 0.034" rgba="0.2337 0.5688 0.7951 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.0875 0.0875 0.034" rgba="0.2337 0.5688 0.7951 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.7812 2.896 0.813" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0485 0.0485 0.053" rgba="0.9233 0.8343 0.852 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0485 0.0485 0.053" rgba="0.9233 0.8343 0.852 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.2188 3.804 0.77" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.1495 0.02 0.01" rgba="0.6645 0.7498 0.7157 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.1495 0.02 0.01" rgba="0.6645 0.7498 0.7157 1"/>
    </body>
    <body name="ent20" mocap="true" pos="1.0883 6.159 1.2365" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0525 0.0365 0.0365" rgba="0.6638 0.5267 0.1914 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0525 0.0365 0.0365" rgba="0.6638 0.5267 0.1914 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.7025 0.345 0.935" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.125 0.125 0.015" rgba="0.8931 0.9653 0.8876 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.125 0.125 0.015" rgba="0.8931 0.9653 0.8876 1"/>
    </body>
    <body name="ent22" mocap="true" pos="1.7117 6.159 1.233" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0275 0.0275 0.033" rgba="0.9105 0.98 0.7992 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0275 0.0275 0.033" rgba="0.9105 0.98 0.7992 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.1008 0.345 0.93" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.0915 0.015 0.01" rgba="0.6904 0.7607 0.7983 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.0915 0.015 0.01" rgba="0.6904 0.7607 0.7983 1"/>
    </body>
    <body name="ent24" mocap="true" pos="4.9487 5.906 0.958" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0545 0.038 0.038" rgba="0.591 0.4025 0.2358 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0545 0.038 0.038" rgba="0.591 0.4025 0.2358 1"/>
    </body>
    <body name="ent25" mocap="true" pos="3.5702 5.906 0.9765" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0375 0.0375 0.0565" rgba="0.7356 0.927 0.9636 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0375 0.0375 0.0565" rgba="0.7356 0.927 0.9636 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.4992 0.345 1.01" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.13 0.13 0.09" rgba="0.5727 0.4205 0.4656 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.13 0.13 0.09" rgba="0.5727 0.4205 0.4656 1"/>
    </body>
    <body name="ent27" mocap="true" pos="4.0298 5.906 0.95" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.149 0.04 0.03" rgba="0.3236 0.2245 0.313 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.149 0.04 0.03" rgba="0.3236 0.2245 0.313 1"/>
    </body>
    <body name="ent28" mocap="true" pos="1.7117 5.977 1.248" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.024 0.024 0.048" rgba="0.9589 0.9118 0.9782 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.024 0.024 0.048" rgba="0.9589 0.9118 0.9782 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.107 1.7638 0.0995" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0875 0.0145 0.0095" rgba="0.7241 0.7609 0.8319 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0875 0.0145 0.0095" rgba="0.7241 0.7609 0.8319 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.2188 3.35 0.793" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.0275 0.0275 0.033" rgba="0.9436 0.8855 0.8175 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.0275 0.0275 0.033" rgba="0.9436 0.8855 0.8175 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.1798 3.026 1.006" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.0415 0.0415 0.156" rgba="0.2446 0.3324 0.1519 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.0415 0.0415 0.156" rgba="0.2446 0.3324 0.1519 1"/>
    </body>
    <body name="ent32" mocap="true" pos="3.2188 2.896 0.7875" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.023 0.023 0.0275" rgba="0.9107 0.9737 0.8535 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.023 0.023 0.0275" rgba="0.9107 0.9737 0.8535 1"/>
    </body>
    <body name="ent33" mocap="true" pos="3.1108 5.906 0.9305" euler="0 0 3.1416">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.154 0.041 0.0105" rgba="0.2679 0.2292 0.2042 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.154 0.041 0.0105" rgba="0.2679 0.2292 0.2042 1"/>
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
    <text name="lacma.seed" data="5"/>
    <text name="lacma.size" data="5.25 6.25"/>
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
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=3"/>
    <text name="lacma.ent16" data="Apple on=ent03 spot=3"/>
    <text name="lacma.ent17" data="Bowl on=ent06 spot=0"/>
    <text name="lacma.ent18" data="Mug on=ent04 spot=1"/>
    <text name="lacma.ent19" data="Knife on=ent04 spot=5"/>
    <text name="lacma.ent20" data="Potato on=ent06 spot=5"/>
    <text name="lacma.ent21" data="Plate on=ent03 spot=2"/>
    <text name="lacma.ent22" data="Egg on=ent06 spot=4"/>
    <text name="lacma.ent23" data="Fork on=ent03 spot=0"/>
    <text name="lacma.ent24" data="Potato on=ent00 spot=4"/>
    <text name="lacma.ent25" data="Cup on=ent00 spot=1"/>
    <text name="lacma.ent26" data="Pot on=ent03 spot=1"/>
    <text name="lacma.ent27" data="Ladle on=ent00 spot=0"/>
    <text name="lacma.ent28" data="SaltShaker on=ent06 spot=1"/>
    <text name="lacma.ent29" data="Fork on=ent14 spot=4"/>
    <text name="lacma.ent30" data="Egg on=ent04 spot=3"/>
    <text name="lacma.ent31" data="WineBottle on=ent10 spot=5"/>
    <text name="lacma.ent32" data="Egg on=ent04 spot=4"/>
    <text name="lacma.ent33" data="Spatula on=ent00 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="3.75 3 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
