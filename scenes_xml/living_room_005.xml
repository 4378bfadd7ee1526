<mujoco model="living_room_005">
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
    <light name="sun" directional="true" pos="3.625 3 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.625 3 0" size="0 0 0.05" rgba="0.5149 0.4626 0.3515 1"/>
    <geom name="wall_s" type="box" pos="3.625 -0.05 1.3" size="3.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8617 0.8785 0.8573 1"/>
    <geom name="wall_n" type="box" pos="3.625 6.05 1.3" size="3.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8617 0.8785 0.8573 1"/>
    <geom name="wall_w" type="box" pos="-0.05 3 1.3" size="0.05 3 1.3" contype="0" conaffinity="1" rgba="0.8617 0.8785 0.8573 1"/>
    <geom name="wall_e" type="box" pos="7.3 3 1.3" size="0.05 3 1.3" contype="0" conaffinity="1" rgba="0.8617 0.8785 0.8573 1"/>
    <geom name="ceiling" type="box" pos="3.625 3 2.65" size="3.725 3.1 0.05" group="1" rgba="0.9048 0.9224 0.9001 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.4935 1.35 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="1.0965 0.3935 0.225" rgba="0.3672 0.34 0.5318 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.3935 0.4" size="1.0965 0.1 0.4" rgba="0.2938 0.272 0.4254 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="1.0965 0.4935 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="4.6 5.768 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.721 0.232 0.255" rgba="0.2317 0.3003 0.2516 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.721 0.232 0.02" rgba="0.1854 0.2402 0.2013 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.721 0.232 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.2 4.05 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.562 0.337 0.025" rgba="0.514 0.2787 0.14 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.3372 0.2022 0.2" rgba="0.4112 0.2229 0.112 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.562 0.337 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="3 5.771 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.229 0.229 0.025" rgba="0.6313 0.5107 0.3456 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1374 0.1374 0.275" rgba="0.505 0.4085 0.2765 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.229 0.229 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="7.0745 2.6 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.4515 0.1755 0.58" rgba="0.5942 0.4759 0.3981 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.4515 0.1755 0.02" rgba="0.4754 0.3807 0.3185 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.4515 0.1755 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.3 5.808 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.192 0.192 0.26" rgba="0.3069 0.3425 0.2683 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1728 0.1728 0.015" rgba="0.2455 0.274 0.2146 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.192 0.192 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.2585 4.7 0" euler="0 0 -1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.575" size="0.2585 0.2585 0.025" rgba="0.5674 0.4328 0.2672 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.275" size="0.1551 0.1551 0.275" rgba="0.4539 0.3462 0.2137 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.3" size="0.2585 0.2585 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="5.4 1.65 0" euler="0 0 1.5708">
      <geom name="ent07_v0" type="box" pos="0 0 0.19" size="0.3275 0.3275 0.19" rgba="0.5083 0.4387 0.4749 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.4" size="0.3275 0.3275 0.02" rgba="0.4066 0.3509 0.3799 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.21" size="0.3275 0.3275 0.21" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3.75 0.26 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.245 0.425" size="0.312 0.015 0.425" rgba="0.5684 0.4298 0.4388 1"/>
      <geom name="ent10_left" type="box" pos="-0.297 0 0.425" size="0.015 0.26 0.425" rgba="0.5684 0.4298 0.4388 1"/>
      <geom name="ent10_right" type="box" pos="0.297 0 0.425" size="0.015 0.26 0.425" rgba="0.5684 0.4298 0.4388 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.282 0.23 0.015" rgba="0.5684 0.4298 0.4388 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.282 0.23 0.015" rgba="0.5684 0.4298 0.4388 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.312 0.26 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.312 0.26 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.52" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.312 0.015 0.425" size="0.312 0.015 0.425" rgba="0.4832 0.3653 0.373 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="0.217 3.25 0" euler="0 0 -1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.202 0.275" size="0.217 0.015 0.275" rgba="0.3495 0.3894 0.3745 1"/>
      <geom name="ent11_left" type="box" pos="-0.202 0 0.275" size="0.015 0.217 0.275" rgba="0.3495 0.3894 0.3745 1"/>
      <geom name="ent11_right" type="box" pos="0.202 0 0.275" size="0.015 0.217 0.275" rgba="0.3495 0.3894 0.3745 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.535" size="0.187 0.187 0.015" rgba="0.3495 0.3894 0.3745 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.187 0.187 0.015" rgba="0.3495 0.3894 0.3745 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.275" size="0.217 0.217 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.217 0.217 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.24" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.217 0.015 0.275" size="0.217 0.015 0.275" rgba="0.2971 0.331 0.3183 1" mass="1"/>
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
    <body name="ent13" pos="6.7 5.752 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.233 0.35" size="0.2725 0.015 0.35" rgba="0.6022 0.4348 0.2749 1"/>
      <geom name="ent13_left" type="box" pos="-0.2575 0 0.35" size="0.015 0.248 0.35" rgba="0.6022 0.4348 0.2749 1"/>
      <geom name="ent13_right" type="box" pos="0.2575 0 0.35" size="0.015 0.248 0.35" rgba="0.6022 0.4348 0.2749 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2425 0.218 0.015" rgba="0.6022 0.4348 0.2749 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2425 0.218 0.015" rgba="0.6022 0.4348 0.2749 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2725 0.248 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.263 0.35" size="0.2725 0.015 0.35" rgba="0.5119 0.3696 0.2336 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2125 0.218 0.015" rgba="0.4216 0.3044 0.1924 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="7.0035 0.2465 0.8065" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1765 0.1765 0.8065" rgba="0.8531 0.8712 0.5832 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1765 0.1765 0.8065" rgba="0.8531 0.8712 0.5832 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.7903 0.619 0.5675" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1645 0.141 0.1175" rgba="0.7173 0.5911 0.4247 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1645 0.141 0.1175" rgba="0.7173 0.5911 0.4247 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.3968 2.081 0.4635" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0275 0.098 0.0135" rgba="0.1876 0.0536 0.2131 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0275 0.098 0.0135" rgba="0.1876 0.0536 0.2131 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.0862 4.8293 0.6105" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.037 0.021 0.0105" rgba="0.7923 0.7651 0.2907 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.037 0.021 0.0105" rgba="0.7923 0.7651 0.2907 1"/>
    </body>
    <body name="ent19" mocap="true" pos="6.5937 5.752 0.095" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.044 0.0285 0.005" rgba="0.1615 0.5058 0.8687 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.044 0.0285 0.005" rgba="0.1615 0.5058 0.8687 1"/>
    </body>
    <body name="ent20" mocap="true" pos="6.9867 2.6 1.333" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0665 0.0665 0.133" rgba="0.3384 0.5343 0.5303 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0665 0.0665 0.133" rgba="0.3384 0.5343 0.5303 1"/>
    </body>
    <body name="ent21" mocap="true" pos="6.9867 2.299 1.205" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.044 0.0285 0.005" rgba="0.1361 0.4292 0.7358 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.044 0.0285 0.005" rgba="0.1361 0.4292 0.7358 1"/>
    </body>
    <body name="ent22" mocap="true" pos="5.2008 5.768 0.558" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.043 0.0805 0.008" rgba="0.0285 0.0909 0.1069 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.043 0.0805 0.008" rgba="0.0285 0.0909 0.1069 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.8855 5.6183 0.6055" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.0715 0.0055 0.0055" rgba="0.0893 0.1325 0.7004 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.0715 0.0055 0.0055" rgba="0.0893 0.1325 0.7004 1"/>
    </body>
    <body name="ent24" mocap="true" pos="3.1145 5.6183 0.732" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0635 0.0635 0.132" rgba="0.8182 0.711 0.6477 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0635 0.0635 0.132" rgba="0.8182 0.711 0.6477 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.3685 3.6753 0.4605" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.1595 0.1065 0.0105" rgba="0.7712 0.8427 0.7863 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.1595 0.1065 0.0105" rgba="0.7712 0.8427 0.7863 1"/>
    </body>
    <body name="ent26" mocap="true" pos="2.3685 4.05 0.461" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.1635 0.109 0.011" rgba="0.9222 0.9051 0.8119 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.1635 0.109 0.011" rgba="0.9222 0.9051 0.8119 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.2585 4.8293 0.6065" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.081 0.0065 0.0065" rgba="0.0387 0.2707 0.7159 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.081 0.0065 0.0065" rgba="0.0387 0.2707 0.7159 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.4308 4.8293 0.61" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.035 0.02 0.01" rgba="0.8481 0.7149 0.3124 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.035 0.02 0.01" rgba="0.8481 0.7149 0.3124 1"/>
    </body>
    <body name="ent29" mocap="true" pos="7.1623 2.6 1.206" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0735 0.006 0.006" rgba="0.1354 0.2577 0.7249 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0735 0.006 0.006" rgba="0.1354 0.2577 0.7249 1"/>
    </body>
    <body name="ent30" mocap="true" pos="4.4798 5.768 0.677" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.0635 0.0635 0.127" rgba="0.346 0.5457 0.605 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.0635 0.0635 0.127" rgba="0.346 0.5457 0.605 1"/>
    </body>
    <body name="ent31" mocap="true" pos="6.9867 2.901 1.2195" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.106 0.077 0.0195" rgba="0.6215 0.2431 0.2195 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.106 0.077 0.0195" rgba="0.6215 0.2431 0.2195 1"/>
    </body>
    <body name="ent32" mocap="true" pos="2.3685 4.4247 0.4705" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.114 0.0825 0.0205" rgba="0.5708 0.2505 0.1793 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.114 0.0825 0.0205" rgba="0.5708 0.2505 0.1793 1"/>
    </body>
    <body name="ent33" mocap="true" pos="2.0315 3.6753 0.587" euler="0 0 1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.066 0.066 0.137" rgba="0.6751 0.7787 0.6605 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.066 0.066 0.137" rgba="0.6751 0.7787 0.6605 1"/>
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
    <text name="lacma.seed" data="5"/>
    <text name="lacma.size" data="7.25 6"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="SideTable"/>
    <text name="lacma.ent07" data="Ottoman"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent11" data="Safe"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent00 spot=2"/>
    <text name="lacma.ent17" data="RemoteControl on=ent00 spot=4"/>
    <text name="lacma.ent18" data="KeyChain on=ent06 spot=4"/>
    <text name="lacma.ent19" data="CreditCard on=ent13 spot=3"/>
    <text name="lacma.ent20" data="Vase on=ent04 spot=0"/>
    <text name="lacma.ent21" data="CreditCard on=ent04 spot=1"/>
    <text name="lacma.ent22" data="CellPhone on=ent01 spot=4"/>
    <text name="lacma.ent23" data="Pen on=ent03 spot=1"/>
    <text name="lacma.ent24" data="Statue on=ent03 spot=0"/>
    <text name="lacma.ent25" data="Newspaper on=ent02 spot=4"/>
    <text name="lacma.ent26" data="Newspaper on=ent02 spot=3"/>
    <text name="lacma.ent27" data="Pen on=ent06 spot=2"/>
    <text name="lacma.ent28" data="KeyChain on=ent06 spot=0"/>
    <text name="lacma.ent29" data="Pen on=ent04 spot=3"/>
    <text name="lacma.ent30" data="Vase on=ent01 spot=1"/>
    <text name="lacma.ent31" data="Book on=ent04 spot=2"/>
    <text name="lacma.ent32" data="Book on=ent02 spot=5"/>
    <text name="lacma.ent33" data="Statue on=ent02 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2 5 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
