<mujoco model="living_room_044">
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
    <light name="sun" directional="true" pos="3.875 2.625 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.875 2.625 0" size="0 0 0.05" rgba="0.5935 0.4644 0.3223 1"/>
    <geom name="wall_s" type="box" pos="3.875 -0.05 1.3" size="3.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8028 0.8785 0.8199 1"/>
    <geom name="wall_n" type="box" pos="3.875 5.3 1.3" size="3.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8028 0.8785 0.8199 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.625 1.3" size="0.05 2.625 1.3" contype="0" conaffinity="1" rgba="0.8028 0.8785 0.8199 1"/>
    <geom name="wall_e" type="box" pos="7.8 2.625 1.3" size="0.05 2.625 1.3" contype="0" conaffinity="1" rgba="0.8028 0.8785 0.8199 1"/>
    <geom name="ceiling" type="box" pos="3.875 2.625 2.65" size="3.975 2.725 0.05" group="1" rgba="0.843 0.9225 0.8609 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.2 0.4185 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="0.9295 0.3185 0.225" rgba="0.3295 0.336 0.5708 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.3185 0.4" size="0.9295 0.1 0.4" rgba="0.2636 0.2688 0.4566 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="0.9295 0.4185 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="3.3 5.003 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.769 0.247 0.255" rgba="0.2459 0.2061 0.3232 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.769 0.247 0.02" rgba="0.1967 0.1649 0.2586 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.769 0.247 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.45 3.85 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.46 0.276 0.025" rgba="0.4284 0.32 0.1859 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.276 0.1656 0.2" rgba="0.3427 0.256 0.1487 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.46 0.276 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="7.516 1.45 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.234 0.234 0.025" rgba="0.6555 0.4824 0.2418 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1404 0.1404 0.275" rgba="0.5244 0.386 0.1934 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.234 0.234 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="5.55 0.3765 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0.1 0.225" size="0.3765 0.2765 0.225" rgba="0.5469 0.3324 0.2278 1"/>
      <geom name="ent04_v1" type="box" pos="0 -0.2765 0.4" size="0.3765 0.1 0.4" rgba="0.4375 0.2659 0.1823 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.4" size="0.3765 0.3765 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="6.7 5.079 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.171 0.171 0.26" rgba="0.3254 0.3742 0.2541 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1539 0.1539 0.015" rgba="0.2603 0.2993 0.2033 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.171 0.171 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="6 3.4 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.19" size="0.313 0.313 0.19" rgba="0.444 0.4293 0.6005 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.4" size="0.313 0.313 0.02" rgba="0.3552 0.3434 0.4804 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.21" size="0.313 0.313 0.21" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="7.529 2.35 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.206 0.425" size="0.2655 0.015 0.425" rgba="0.5795 0.5764 0.3853 1"/>
      <geom name="ent10_left" type="box" pos="-0.2505 0 0.425" size="0.015 0.221 0.425" rgba="0.5795 0.5764 0.3853 1"/>
      <geom name="ent10_right" type="box" pos="0.2505 0 0.425" size="0.015 0.221 0.425" rgba="0.5795 0.5764 0.3853 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2355 0.191 0.015" rgba="0.5795 0.5764 0.3853 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2355 0.191 0.015" rgba="0.5795 0.5764 0.3853 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.2655 0.221 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2655 0.221 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.84" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2655 0.015 0.425" size="0.2655 0.015 0.425" rgba="0.4926 0.49 0.3275 1" mass="1"/>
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
    <body name="ent13" pos="6.45 0.2775 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.2625 0.35" size="0.305 0.015 0.35" rgba="0.6048 0.4484 0.2727 1"/>
      <geom name="ent13_left" type="box" pos="-0.29 0 0.35" size="0.015 0.2775 0.35" rgba="0.6048 0.4484 0.2727 1"/>
      <geom name="ent13_right" type="box" pos="0.29 0 0.35" size="0.015 0.2775 0.35" rgba="0.6048 0.4484 0.2727 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.275 0.2475 0.015" rgba="0.6048 0.4484 0.2727 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.275 0.2475 0.015" rgba="0.6048 0.4484 0.2727 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.305 0.2775 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2925 0.35" size="0.305 0.015 0.35" rgba="0.514 0.3812 0.2318 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.245 0.2475 0.015" rgba="0.4233 0.3139 0.1909 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="7.5015 0.2485 0.815" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1785 0.1785 0.815" rgba="0.8866 0.793 0.5973 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1785 0.1785 0.815" rgba="0.8866 0.793 0.5973 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.2 0.6778 0.5675" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1645 0.141 0.1175" rgba="0.7821 0.6709 0.4415 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1645 0.141 0.1175" rgba="0.7821 0.6709 0.4415 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.8197 0.3592 0.4625" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.025 0.0905 0.0125" rgba="0.1766 0.1812 0.1782 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.025 0.0905 0.0125" rgba="0.1766 0.1812 0.1782 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.1718 5.003 0.561" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0385 0.022 0.011" rgba="0.8969 0.7037 0.2258 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0385 0.022 0.011" rgba="0.8969 0.7037 0.2258 1"/>
    </body>
    <body name="ent19" mocap="true" pos="6.5725 0.4425 0.095" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0435 0.028 0.005" rgba="0.2251 0.4694 0.7466 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0435 0.028 0.005" rgba="0.2251 0.4694 0.7466 1"/>
    </body>
    <body name="ent20" mocap="true" pos="7.516 1.333 0.727" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0635 0.0635 0.127" rgba="0.2923 0.5697 0.5948 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0635 0.0635 0.127" rgba="0.2923 0.5697 0.5948 1"/>
    </body>
    <body name="ent21" mocap="true" pos="1.312 3.85 0.465" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.1705 0.1205 0.015" rgba="0.3351 0.2981 0.3141 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.1705 0.1205 0.015" rgba="0.3351 0.2981 0.3141 1"/>
    </body>
    <body name="ent22" mocap="true" pos="7.36 1.333 0.6055" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0905 0.0055 0.0055" rgba="0.98 0.7994 0.0239 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0905 0.0055 0.0055" rgba="0.98 0.7994 0.0239 1"/>
    </body>
    <body name="ent23" mocap="true" pos="1.588 3.85 0.486" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.093 0.093 0.036" rgba="0.3505 0.4749 0.885 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.093 0.093 0.036" rgba="0.3505 0.4749 0.885 1"/>
    </body>
    <body name="ent24" mocap="true" pos="7.36 1.567 0.6055" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0895 0.0055 0.0055" rgba="0.98 0.8505 0.1167 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0895 0.0055 0.0055" rgba="0.98 0.8505 0.1167 1"/>
    </body>
    <body name="ent25" mocap="true" pos="7.672 1.567 0.6055" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.068 0.0055 0.0055" rgba="0.0274 0.23 0.6568 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.068 0.0055 0.0055" rgba="0.0274 0.23 0.6568 1"/>
    </body>
    <body name="ent26" mocap="true" pos="2.6592 5.003 0.7" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.075 0.075 0.15" rgba="0.3581 0.6328 0.638 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.075 0.075 0.15" rgba="0.3581 0.6328 0.638 1"/>
    </body>
    <body name="ent27" mocap="true" pos="3.6845 5.003 0.6875" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.069 0.069 0.1375" rgba="0.3695 0.5544 0.6533 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.069 0.069 0.1375" rgba="0.3695 0.5544 0.6533 1"/>
    </body>
    <body name="ent28" mocap="true" pos="1.588 3.5433 0.525" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0375 0.0375 0.075" rgba="0.98 0.9107 0.7357 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0375 0.0375 0.075" rgba="0.98 0.9107 0.7357 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0 0 -50" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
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
    <text name="lacma.room_type" data="living_room"/>
    <text name="lacma.seed" data="44"/>
    <text name="lacma.size" data="7.75 5.25"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="ArmChair"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="Ottoman"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent00 spot=0"/>
    <text name="lacma.ent17" data="RemoteControl on=ent00 spot=5"/>
    <text name="lacma.ent18" data="KeyChain on=ent01 spot=1"/>
    <text name="lacma.ent19" data="CreditCard on=ent13 spot=1"/>
    <text name="lacma.ent20" data="Vase on=ent03 spot=2"/>
    <text name="lacma.ent21" data="Laptop on=ent02 spot=0"/>
    <text name="lacma.ent22" data="Pencil on=ent03 spot=0"/>
    <text name="lacma.ent23" data="Bowl on=ent02 spot=3"/>
    <text name="lacma.ent24" data="Pencil on=ent03 spot=1"/>
    <text name="lacma.ent25" data="Pen on=ent03 spot=5"/>
    <text name="lacma.ent26" data="Vase on=ent01 spot=5"/>
    <text name="lacma.ent27" data="Vase on=ent01 spot=2"/>
    <text name="lacma.ent28" data="Candle on=ent02 spot=4"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1 0.25 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
