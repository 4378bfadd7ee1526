<mujoco model="kitchen_002">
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
    <light name="sun" directional="true" pos="2.625 2.5 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.625 2.5 0" size="0 0 0.05" rgba="0.646 0.6312 0.665 1"/>
    <geom name="wall_s" type="box" pos="2.625 -0.05 1.3" size="2.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8504 0.8132 0.8386 1"/>
    <geom name="wall_n" type="box" pos="2.625 5.05 1.3" size="2.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8504 0.8132 0.8386 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.5 1.3" size="0.05 2.5 1.3" contype="0" conaffinity="1" rgba="0.8504 0.8132 0.8386 1"/>
    <geom name="wall_e" type="box" pos="5.3 2.5 1.3" size="0.05 2.5 1.3" contype="0" conaffinity="1" rgba="0.8504 0.8132 0.8386 1"/>
    <geom name="ceiling" type="box" pos="2.625 2.5 2.65" size="2.725 2.6 0.05" group="1" rgba="0.8929 0.8539 0.8806 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="4.2 0.2825 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="0.969 0.2825 0.44" rgba="0.842 0.7332 0.6696 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="0.969 0.2825 0.02" rgba="0.6736 0.5866 0.5357 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="0.969 0.2825 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.279 2.2 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.405 0.279 0.4" rgba="0.9154 0.8162 0.8989 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.219 0.46" size="0.405 0.06 0.46" rgba="0.7323 0.653 0.7192 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.405 0.279 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.95 0.3245 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.46" size="0.4185 0.3245 0.46" rgba="0.2599 0.2308 0.1831 1"/>
      <geom name="ent02_v1" type="box" pos="0 0.05 0.93" size="0.2929 0.1947 0.01" rgba="0.2079 0.1846 0.1465 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.4185 0.3245 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2.95 4.657 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.428 0.343 0.44" rgba="0.7275 0.6842 0.6897 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.428 0.343 0.02" rgba="0.582 0.5474 0.5517 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.428 0.343 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.3 1.8 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.669 0.43 0.025" rgba="0.4756 0.3014 0.1737 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.4014 0.258 0.355" rgba="0.3805 0.2411 0.139 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.669 0.43 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="5.0575 3 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1925 0.1925 0.26" rgba="0.2242 0.35 0.3363 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1733 0.1733 0.015" rgba="0.1793 0.28 0.269 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1925 0.1925 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="2.6 0.346 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.331 0.9" size="0.3845 0.015 0.9" rgba="0.9361 0.8863 0.9413 1"/>
      <geom name="ent10_left" type="box" pos="-0.3695 0 0.9" size="0.015 0.346 0.9" rgba="0.9361 0.8863 0.9413 1"/>
      <geom name="ent10_right" type="box" pos="0.3695 0 0.9" size="0.015 0.346 0.9" rgba="0.9361 0.8863 0.9413 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.3545 0.316 0.015" rgba="0.9361 0.8863 0.9413 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.3545 0.316 0.015" rgba="0.9361 0.8863 0.9413 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.3845 0.346 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3845 0.346 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3845 0.015 0.9" size="0.3845 0.015 0.9" rgba="0.7957 0.7534 0.8001 1"/>
      </body>
    </body>
    <body name="ent11" pos="1.8255 4.7935 0.92" euler="0 0 3.1416">
      <geom name="ent11_back" type="box" pos="0 -0.1915 0.16" size="0.2835 0.015 0.16" rgba="0.1389 0.0827 0.1338 1"/>
      <geom name="ent11_left" type="box" pos="-0.2685 0 0.16" size="0.015 0.2065 0.16" rgba="0.1389 0.0827 0.1338 1"/>
      <geom name="ent11_right" type="box" pos="0.2685 0 0.16" size="0.015 0.2065 0.16" rgba="0.1389 0.0827 0.1338 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.2535 0.1765 0.015" rgba="0.1389 0.0827 0.1338 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2535 0.1765 0.015" rgba="0.1389 0.0827 0.1338 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.2835 0.2065 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2835 0.2065 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2835 0.015 0.16" size="0.2835 0.015 0.16" rgba="0.1181 0.0703 0.1137 1"/>
      </body>
    </body>
    <body name="ent12" pos="0.2625 3.55 0" euler="0 0 -1.5708">
      <geom name="ent12_back" type="box" pos="0 -0.2475 0.425" size="0.315 0.015 0.425" rgba="0.6445 0.5021 0.4245 1"/>
      <geom name="ent12_left" type="box" pos="-0.3 0 0.425" size="0.015 0.2625 0.425" rgba="0.6445 0.5021 0.4245 1"/>
      <geom name="ent12_right" type="box" pos="0.3 0 0.425" size="0.015 0.2625 0.425" rgba="0.6445 0.5021 0.4245 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.285 0.2325 0.015" rgba="0.6445 0.5021 0.4245 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.285 0.2325 0.015" rgba="0.6445 0.5021 0.4245 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.315 0.2625 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.315 0.2625 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.315 0.015 0.425" size="0.315 0.015 0.425" rgba="0.5478 0.4268 0.3609 1"/>
      </body>
    </body>
    <body name="ent13" pos="4.98 1.55 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.255 0.35" size="0.297 0.015 0.35" rgba="0.5767 0.493 0.3668 1"/>
      <geom name="ent13_left" type="box" pos="-0.282 0 0.35" size="0.015 0.27 0.35" rgba="0.5767 0.493 0.3668 1"/>
      <geom name="ent13_right" type="box" pos="0.282 0 0.35" size="0.015 0.27 0.35" rgba="0.5767 0.493 0.3668 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.267 0.24 0.015" rgba="0.5767 0.493 0.3668 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.267 0.24 0.015" rgba="0.5767 0.493 0.3668 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.297 0.27 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.285 0.35" size="0.297 0.015 0.35" rgba="0.4902 0.4191 0.3118 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.237 0.24 0.015" rgba="0.4037 0.3451 0.2567 1"/>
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
    <body name="ent15" mocap="true" pos="0.438 1.915 0.9555" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0415 0.1035 0.1555" rgba="0.7048 0.6842 0.8668 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0415 0.1035 0.1555" rgba="0.7048 0.6842 0.8668 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.351 0.445 0.9635" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.0435 0.0435 0.0435" rgba="0.8534 0.1204 0.0796 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.0435 0.0435 0.0435" rgba="0.8534 0.1204 0.0796 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.751 2.11 0.7975" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.097 0.097 0.0375" rgba="0.3688 0.4995 0.9214 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.097 0.097 0.0375" rgba="0.3688 0.4995 0.9214 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.15 3.55 0.0815" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.047 0.047 0.0515" rgba="0.8282 0.9202 0.8573 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.047 0.047 0.0515" rgba="0.8282 0.9202 0.8573 1"/>
    </body>
    <body name="ent19" mocap="true" pos="4.86 1.433 0.1005" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.156 0.021 0.0105" rgba="0.7688 0.7153 0.6895 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.156 0.021 0.0105" rgba="0.7688 0.7153 0.6895 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.849 2.11 0.7945" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0495 0.0345 0.0345" rgba="0.5322 0.5042 0.224 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0495 0.0345 0.0345" rgba="0.5322 0.5042 0.224 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.3 1.49 0.775" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.1265 0.1265 0.015" rgba="0.98 0.9121 0.9073 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.1265 0.1265 0.015" rgba="0.98 0.9121 0.9073 1"/>
    </body>
    <body name="ent22" mocap="true" pos="5.049 0.12 0.948" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0235 0.0235 0.028" rgba="0.8714 0.9781 0.9156 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0235 0.0235 0.028" rgba="0.8714 0.9781 0.9156 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.375 3.385 0.0675" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0965 0.0965 0.0375" rgba="0.3253 0.4381 0.8561 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0965 0.0965 0.0375" rgba="0.3253 0.4381 0.8561 1"/>
    </body>
    <body name="ent24" mocap="true" pos="5.049 0.445 0.975" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0275 0.0275 0.055" rgba="0.9361 0.8884 0.9164 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0275 0.0275 0.055" rgba="0.9361 0.8884 0.9164 1"/>
    </body>
    <body name="ent25" mocap="true" pos="4.258 4.88 0.93" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.088 0.0145 0.01" rgba="0.6414 0.647 0.7949 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.088 0.0145 0.01" rgba="0.6414 0.647 0.7949 1"/>
    </body>
    <body name="ent26" mocap="true" pos="2.95 4.434 0.95" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.025 0.025 0.03" rgba="0.9494 0.8924 0.8336 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.025 0.025 0.03" rgba="0.9494 0.8924 0.8336 1"/>
    </body>
    <body name="ent27" mocap="true" pos="1.642 4.434 0.949" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.144 0.0385 0.029" rgba="0.2616 0.2364 0.2335 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.144 0.0385 0.029" rgba="0.2616 0.2364 0.2335 1"/>
    </body>
    <body name="ent28" mocap="true" pos="4.258 4.434 1.0185" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.1425 0.1425 0.0985" rgba="0.4439 0.57 0.533 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.1425 0.1425 0.0985" rgba="0.4439 0.57 0.533 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2.95 4.88 0.9695" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.0245 0.0245 0.0495" rgba="0.9335 0.927 0.98 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.0245 0.0245 0.0495" rgba="0.9335 0.927 0.98 1"/>
    </body>
    <body name="ent30" mocap="true" pos="5.1 1.433 0.1005" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.087 0.0205 0.0105" rgba="0.7598 0.7945 0.8159 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.087 0.0205 0.0105" rgba="0.7598 0.7945 0.8159 1"/>
    </body>
    <body name="ent31" mocap="true" pos="2.6 0.15 0.0635" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.038 0.038 0.0335" rgba="0.9488 0.2788 0.1322 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.038 0.038 0.0335" rgba="0.9488 0.2788 0.1322 1"/>
    </body>
    <body name="ent32" mocap="true" pos="4.2 0.12 0.949" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.144 0.0385 0.029" rgba="0.3653 0.2441 0.3531 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.144 0.0385 0.029" rgba="0.3653 0.2441 0.3531 1"/>
    </body>
    <body name="ent33" mocap="true" pos="3.351 0.12 0.9295" euler="0 0 0">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.1405 0.0375 0.0095" rgba="0.2522 0.1971 0.1291 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.1405 0.0375 0.0095" rgba="0.2522 0.1971 0.1291 1"/>
    </body>
    <body name="ent34" mocap="true" pos="0.95 0.12 0.968" euler="0 0 0">
      <geom name="ent34_box" type="box" pos="0 0 -50" size="0.14 0.14 0.028" rgba="0.0813 0.1703 0.2238 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 0" size="0.14 0.14 0.028" rgba="0.0813 0.1703 0.2238 1"/>
    </body>
    <body name="ent35" mocap="true" pos="2.3655 0.15 0.171" euler="0 0 0">
      <geom name="ent35_box" type="box" pos="0 0 -50" size="0.0375 0.0375 0.141" rgba="0.2475 0.3554 0.151 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 0" size="0.0375 0.0375 0.141" rgba="0.2475 0.3554 0.151 1"/>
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
    <text name="lacma.seed" data="2"/>
    <text name="lacma.size" data="5.25 5"/>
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
    <text name="lacma.ent15" data="Faucet on=ent01 spot=2"/>
    <text name="lacma.ent16" data="Apple on=ent00 spot=1"/>
    <text name="lacma.ent17" data="Bowl on=ent04 spot=1"/>
    <text name="lacma.ent18" data="Mug on=ent12 spot=3"/>
    <text name="lacma.ent19" data="Knife on=ent13 spot=1"/>
    <text name="lacma.ent20" data="Potato on=ent04 spot=2"/>
    <text name="lacma.ent21" data="Plate on=ent04 spot=3"/>
    <text name="lacma.ent22" data="Egg on=ent00 spot=5"/>
    <text name="lacma.ent23" data="Bowl on=ent12 spot=2"/>
    <text name="lacma.ent24" data="SaltShaker on=ent00 spot=2"/>
    <text name="lacma.ent25" data="Fork on=ent03 spot=4"/>
    <text name="lacma.ent26" data="Egg on=ent03 spot=0"/>
    <text name="lacma.ent27" data="Ladle on=ent03 spot=2"/>
    <text name="lacma.ent28" data="Pot on=ent03 spot=1"/>
    <text name="lacma.ent29" data="SaltShaker on=ent03 spot=3"/>
    <text name="lacma.ent30" data="Spoon on=ent13 spot=4"/>
    <text name="lacma.ent31" data="Tomato on=ent10 spot=3"/>
    <text name="lacma.ent32" data="Ladle on=ent00 spot=3"/>
    <text name="lacma.ent33" data="Spatula on=ent00 spot=4"/>
    <text name="lacma.ent34" data="Pan on=ent02 spot=3"/>
    <text name="lacma.ent35" data="WineBottle on=ent10 spot=4"/>
  </custom>
  <keyframe>
    <key name="start" qpos="0.75 4.25 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
