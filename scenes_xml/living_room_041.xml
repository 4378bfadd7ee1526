<mujoco model="living_room_041">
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
    <light name="sun" directional="true" pos="3.25 3.25 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.25 3.25 0" size="0 0 0.05" rgba="0.575 0.4734 0.2964 1"/>
    <geom name="wall_s" type="box" pos="3.25 -0.05 1.3" size="3.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.8454 0.7987 0.7483 1"/>
    <geom name="wall_n" type="box" pos="3.25 6.55 1.3" size="3.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.8454 0.7987 0.7483 1"/>
    <geom name="wall_w" type="box" pos="-0.05 3.25 1.3" size="0.05 3.25 1.3" contype="0" conaffinity="1" rgba="0.8454 0.7987 0.7483 1"/>
    <geom name="wall_e" type="box" pos="6.55 3.25 1.3" size="0.05 3.25 1.3" contype="0" conaffinity="1" rgba="0.8454 0.7987 0.7483 1"/>
    <geom name="ceiling" type="box" pos="3.25 3.25 2.65" size="3.35 3.35 0.05" group="1" rgba="0.8877 0.8387 0.7857 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="6.0215 2.05 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="1.0635 0.3785 0.225" rgba="0.3274 0.3626 0.5298 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.3785 0.4" size="1.0635 0.1 0.4" rgba="0.2619 0.2901 0.4239 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="1.0635 0.4785 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.8 6.263 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.7365 0.237 0.255" rgba="0.1764 0.263 0.2237 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.7365 0.237 0.02" rgba="0.1411 0.2104 0.179 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.7365 0.237 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.8 3.7 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.454 0.2725 0.025" rgba="0.4614 0.3178 0.2347 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.2724 0.1635 0.2" rgba="0.3691 0.2542 0.1878 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.454 0.2725 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="3.9 6.277 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.223 0.223 0.025" rgba="0.5985 0.4832 0.3054 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1338 0.1338 0.275" rgba="0.4788 0.3866 0.2443 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.223 0.223 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="6.1165 5.1 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0.1 0.225" size="0.3835 0.2835 0.225" rgba="0.6779 0.2333 0.2266 1"/>
      <geom name="ent04_v1" type="box" pos="0 -0.2835 0.4" size="0.3835 0.1 0.4" rgba="0.5423 0.1867 0.1813 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.4" size="0.3835 0.3835 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="2.85 0.27 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 0 0.43" size="0.594 0.27 0.43" rgba="0.4117 0.3346 0.2298 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.88" size="0.594 0.27 0.02" rgba="0.3293 0.2677 0.1839 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.45" size="0.594 0.27 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="1.55 0.164 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.26" size="0.164 0.164 0.26" rgba="0.2391 0.4016 0.3256 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.535" size="0.1476 0.1476 0.015" rgba="0.1913 0.3213 0.2604 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.275" size="0.164 0.164 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="4.2 1.8 0" euler="0 0 0">
      <geom name="ent07_v0" type="box" pos="0 0 0.19" size="0.311 0.311 0.19" rgba="0.4849 0.3694 0.4881 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.4" size="0.311 0.311 0.02" rgba="0.3879 0.2955 0.3905 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.21" size="0.311 0.311 0.21" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="6.1 0.2185 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.2035 0.425" size="0.262 0.015 0.425" rgba="0.5678 0.5126 0.2896 1"/>
      <geom name="ent10_left" type="box" pos="-0.247 0 0.425" size="0.015 0.2185 0.425" rgba="0.5678 0.5126 0.2896 1"/>
      <geom name="ent10_right" type="box" pos="0.247 0 0.425" size="0.015 0.2185 0.425" rgba="0.5678 0.5126 0.2896 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.232 0.1885 0.015" rgba="0.5678 0.5126 0.2896 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.232 0.1885 0.015" rgba="0.5678 0.5126 0.2896 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.262 0.2185 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.262 0.2185 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.79" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.262 0.015 0.425" size="0.262 0.015 0.425" rgba="0.4826 0.4357 0.2461 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="6.2285 6.05 0" euler="0 0 1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.2565 0.275" size="0.2715 0.015 0.275" rgba="0.3286 0.3014 0.4043 1"/>
      <geom name="ent11_left" type="box" pos="-0.2565 0 0.275" size="0.015 0.2715 0.275" rgba="0.3286 0.3014 0.4043 1"/>
      <geom name="ent11_right" type="box" pos="0.2565 0 0.275" size="0.015 0.2715 0.275" rgba="0.3286 0.3014 0.4043 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.535" size="0.2415 0.2415 0.015" rgba="0.3286 0.3014 0.4043 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2415 0.2415 0.015" rgba="0.3286 0.3014 0.4043 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.275" size="0.2715 0.2715 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2715 0.2715 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.92" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2715 0.015 0.275" size="0.2715 0.015 0.275" rgba="0.2793 0.2562 0.3437 1" mass="1"/>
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
    <body name="ent13" pos="0.2425 2.2 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2275 0.35" size="0.267 0.015 0.35" rgba="0.475 0.4795 0.3784 1"/>
      <geom name="ent13_left" type="box" pos="-0.252 0 0.35" size="0.015 0.2425 0.35" rgba="0.475 0.4795 0.3784 1"/>
      <geom name="ent13_right" type="box" pos="0.252 0 0.35" size="0.015 0.2425 0.35" rgba="0.475 0.4795 0.3784 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.237 0.2125 0.015" rgba="0.475 0.4795 0.3784 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.237 0.2125 0.015" rgba="0.475 0.4795 0.3784 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.267 0.2425 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2575 0.35" size="0.267 0.015 0.35" rgba="0.4038 0.4076 0.3216 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.207 0.2125 0.015" rgba="0.3325 0.3357 0.2649 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.229 0.229 0.7265" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.159 0.159 0.7265" rgba="0.8259 0.8241 0.6182 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.159 0.159 0.7265" rgba="0.8259 0.8241 0.6182 1"/>
    </body>
    <body name="ent16" mocap="true" pos="6.1108 2.759 0.5675" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1645 0.141 0.1175" rgba="0.8037 0.5357 0.4518 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1645 0.141 0.1175" rgba="0.8037 0.5357 0.4518 1"/>
    </body>
    <body name="ent17" mocap="true" pos="6.1108 2.05 0.4625" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0255 0.0915 0.0125" rgba="0.1987 0.19 0.1198 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0255 0.0915 0.0125" rgba="0.1987 0.19 0.1198 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.1683 6.263 0.5595" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.034 0.0195 0.0095" rgba="0.8085 0.7257 0.3503 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.034 0.0195 0.0095" rgba="0.8085 0.7257 0.3503 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.3842 2.0965 0.095" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.043 0.028 0.005" rgba="0.2127 0.4645 0.762 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.043 0.028 0.005" rgba="0.2127 0.4645 0.762 1"/>
    </body>
    <body name="ent20" mocap="true" pos="2.85 0.405 1.048" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.074 0.074 0.148" rgba="0.363 0.5236 0.5761 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.074 0.074 0.148" rgba="0.363 0.5236 0.5761 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.8 3.5637 0.565" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.0555 0.0555 0.115" rgba="0.7774 0.6289 0.5892 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.0555 0.0555 0.115" rgba="0.7774 0.6289 0.5892 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.7885 6.277 0.6455" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0905 0.0545 0.0455" rgba="0.5316 0.7186 0.8286 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0905 0.0545 0.0455" rgba="0.5316 0.7186 0.8286 1"/>
    </body>
    <body name="ent23" mocap="true" pos="5.7322 1.341 0.462" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.0245 0.0875 0.012" rgba="0.1184 0.0989 0.161 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.0245 0.0875 0.012" rgba="0.1184 0.0989 0.161 1"/>
    </body>
    <body name="ent24" mocap="true" pos="3.7885 6.4257 0.6635" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.032 0.032 0.0635" rgba="0.9712 0.8811 0.6879 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.032 0.032 0.0635" rgba="0.9712 0.8811 0.6879 1"/>
    </body>
    <body name="ent25" mocap="true" pos="5.7322 2.759 0.4595" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.141 0.094 0.0095" rgba="0.8184 0.8075 0.7496 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.141 0.094 0.0095" rgba="0.8184 0.8075 0.7496 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.6773 6.263 0.6765" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.063 0.063 0.1265" rgba="0.2987 0.6393 0.5397 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.063 0.063 0.1265" rgba="0.2987 0.6393 0.5397 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.9227 6.263 0.555" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.0425 0.0275 0.005" rgba="0.1539 0.4517 0.8654 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.0425 0.0275 0.005" rgba="0.1539 0.4517 0.8654 1"/>
    </body>
    <body name="ent28" mocap="true" pos="3.1027 3.8363 0.4575" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0255 0.0255 0.0075" rgba="0.6844 0.6416 0.1654 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0255 0.0255 0.0075" rgba="0.6844 0.6416 0.1654 1"/>
    </body>
    <body name="ent29" mocap="true" pos="4.0115 6.4257 0.6055" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0915 0.0055 0.0055" rgba="0.98 0.8428 0.0227 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0915 0.0055 0.0055" rgba="0.98 0.8428 0.0227 1"/>
    </body>
    <body name="ent30" mocap="true" pos="6.1 0.1242 0.0865" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0515 0.0515 0.0565" rgba="0.8467 0.8259 0.8634 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0515 0.0515 0.0565" rgba="0.8467 0.8259 0.8634 1"/>
    </body>
    <body name="ent31" mocap="true" pos="3.1027 3.5637 0.58" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.0625 0.0625 0.13" rgba="0.7556 0.7444 0.5263 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.0625 0.0625 0.13" rgba="0.7556 0.7444 0.5263 1"/>
    </body>
    <body name="ent32" mocap="true" pos="3.7885 6.1283 0.6545" euler="0 0 3.1416">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.1085 0.065 0.0545" rgba="0.5798 0.7202 0.8941 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.1085 0.065 0.0545" rgba="0.5798 0.7202 0.8941 1"/>
    </body>
    <body name="ent33" mocap="true" pos="0.1008 2.3035 0.099" euler="0 0 -1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.032 0.0185 0.009" rgba="0.7988 0.6745 0.3264 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.032 0.0185 0.009" rgba="0.7988 0.6745 0.3264 1"/>
    </body>
    <body name="ent34" mocap="true" pos="4.0115 6.277 0.605" euler="0 0 3.1416">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.0885 0.005 0.005" rgba="0.98 0.7457 0.174 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.0885 0.005 0.005" rgba="0.98 0.7457 0.174 1"/>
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
    <text name="lacma.seed" data="41"/>
    <text name="lacma.size" data="6.5 6.5"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="ArmChair"/>
    <text name="lacma.ent05" data="Dresser"/>
    <text name="lacma.ent06" data="GarbageCan"/>
    <text name="lacma.ent07" data="Ottoman"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent11" data="Safe"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent00 spot=5"/>
    <text name="lacma.ent17" data="RemoteControl on=ent00 spot=3"/>
    <text name="lacma.ent18" data="KeyChain on=ent01 spot=2"/>
    <text name="lacma.ent19" data="CreditCard on=ent13 spot=1"/>
    <text name="lacma.ent20" data="Vase on=ent05 spot=0"/>
    <text name="lacma.ent21" data="Statue on=ent02 spot=3"/>
    <text name="lacma.ent22" data="TissueBox on=ent03 spot=3"/>
    <text name="lacma.ent23" data="RemoteControl on=ent00 spot=1"/>
    <text name="lacma.ent24" data="Candle on=ent03 spot=5"/>
    <text name="lacma.ent25" data="Newspaper on=ent00 spot=2"/>
    <text name="lacma.ent26" data="Vase on=ent01 spot=1"/>
    <text name="lacma.ent27" data="CreditCard on=ent01 spot=0"/>
    <text name="lacma.ent28" data="Watch on=ent02 spot=2"/>
    <text name="lacma.ent29" data="Pencil on=ent03 spot=4"/>
    <text name="lacma.ent30" data="Mug on=ent10 spot=3"/>
    <text name="lacma.ent31" data="Statue on=ent02 spot=5"/>
    <text name="lacma.ent32" data="TissueBox on=ent03 spot=1"/>
    <text name="lacma.ent33" data="KeyChain on=ent13 spot=4"/>
    <text name="lacma.ent34" data="Pencil on=ent03 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.5 5 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
