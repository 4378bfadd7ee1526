<mujoco model="living_room_001">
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
    <light name="sun" directional="true" pos="3.875 3.25 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.875 3.25 0" size="0 0 0.05" rgba="0.5471 0.3659 0.3251 1"/>
    <geom name="wall_s" type="box" pos="3.875 -0.05 1.3" size="3.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8247 0.8959 0.745 1"/>
    <geom name="wall_n" type="box" pos="3.875 6.55 1.3" size="3.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8247 0.8959 0.745 1"/>
    <geom name="wall_w" type="box" pos="-0.05 3.25 1.3" size="0.05 3.25 1.3" contype="0" conaffinity="1" rgba="0.8247 0.8959 0.745 1"/>
    <geom name="wall_e" type="box" pos="7.8 3.25 1.3" size="0.05 3.25 1.3" contype="0" conaffinity="1" rgba="0.8247 0.8959 0.745 1"/>
    <geom name="ceiling" type="box" pos="3.875 3.25 2.65" size="3.975 3.35 0.05" group="1" rgba="0.8659 0.9407 0.7823 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.4055 1.25 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="0.9005 0.3055 0.225" rgba="0.3254 0.3559 0.6373 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.3055 0.4" size="0.9005 0.1 0.4" rgba="0.2603 0.2847 0.5098 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="0.9005 0.4055 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="7.52 1.9 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.716 0.23 0.255" rgba="0.2032 0.1759 0.2647 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.716 0.23 0.02" rgba="0.1626 0.1408 0.2117 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.716 0.23 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.6 2.35 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.57 0.342 0.025" rgba="0.3941 0.2637 0.255 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.342 0.2052 0.2" rgba="0.3153 0.211 0.204 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.57 0.342 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2.2 0.2625 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2625 0.2625 0.025" rgba="0.5292 0.4111 0.2278 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1575 0.1575 0.275" rgba="0.4233 0.3289 0.1823 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2625 0.2625 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="7.5675 4.15 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.47 0.1825 0.58" rgba="0.6694 0.5937 0.3642 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.47 0.1825 0.02" rgba="0.5355 0.475 0.2913 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.47 0.1825 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.197 4.85 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.197 0.197 0.26" rgba="0.3481 0.3691 0.3388 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1773 0.1773 0.015" rgba="0.2785 0.2953 0.271 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.197 0.197 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="7.492 0.45 0" euler="0 0 1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.575" size="0.258 0.258 0.025" rgba="0.6157 0.4336 0.3719 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.275" size="0.1548 0.1548 0.275" rgba="0.4926 0.3469 0.2975 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.3" size="0.258 0.258 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="5.6 2.3 0" euler="0 0 1.5708">
      <geom name="ent07_v0" type="box" pos="0 0 0.19" size="0.3425 0.3425 0.19" rgba="0.494 0.34 0.4926 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.4" size="0.3425 0.3425 0.02" rgba="0.3952 0.272 0.394 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.21" size="0.3425 0.3425 0.21" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="6.9 6.2795 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.2055 0.425" size="0.2645 0.015 0.425" rgba="0.5887 0.4441 0.398 1"/>
      <geom name="ent10_left" type="box" pos="-0.2495 0 0.425" size="0.015 0.2205 0.425" rgba="0.5887 0.4441 0.398 1"/>
      <geom name="ent10_right" type="box" pos="0.2495 0 0.425" size="0.015 0.2205 0.425" rgba="0.5887 0.4441 0.398 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2345 0.1905 0.015" rgba="0.5887 0.4441 0.398 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2345 0.1905 0.015" rgba="0.5887 0.4441 0.398 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.2645 0.2205 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2645 0.2205 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.82" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2645 0.015 0.425" size="0.2645 0.015 0.425" rgba="0.5004 0.3775 0.3383 1" mass="1"/>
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
    <body name="ent13" pos="5.45 0.266 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.251 0.35" size="0.293 0.015 0.35" rgba="0.6281 0.456 0.2996 1"/>
      <geom name="ent13_left" type="box" pos="-0.278 0 0.35" size="0.015 0.266 0.35" rgba="0.6281 0.456 0.2996 1"/>
      <geom name="ent13_right" type="box" pos="0.278 0 0.35" size="0.015 0.266 0.35" rgba="0.6281 0.456 0.2996 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.263 0.236 0.015" rgba="0.6281 0.456 0.2996 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.263 0.236 0.015" rgba="0.6281 0.456 0.2996 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.293 0.266 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.281 0.35" size="0.293 0.015 0.35" rgba="0.5339 0.3876 0.2547 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.233 0.236 0.015" rgba="0.4397 0.3192 0.2098 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.2375 6.2625 0.7665" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1675 0.1675 0.7665" rgba="0.8468 0.7333 0.5903 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1675 0.1675 0.7665" rgba="0.8468 0.7333 0.5903 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.3528 0.6497 0.5755" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1755 0.1505 0.1255" rgba="0.8039 0.5537 0.4087 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1755 0.1505 0.1255" rgba="0.8039 0.5537 0.4087 1"/>
    </body>
    <body name="ent17" mocap="true" pos="7.363 0.622 0.6115" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0225 0.0815 0.0115" rgba="0.1894 0.0431 0.1801 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0225 0.0815 0.0115" rgba="0.1894 0.0431 0.1801 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.771 2.73 0.461" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.038 0.0215 0.011" rgba="0.8507 0.6931 0.3338 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.038 0.0215 0.011" rgba="0.8507 0.6931 0.3338 1"/>
    </body>
    <body name="ent19" mocap="true" pos="7.52 2.0193 0.5545" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0395 0.0255 0.0045" rgba="0.1518 0.4635 0.7453 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0395 0.0255 0.0045" rgba="0.1518 0.4635 0.7453 1"/>
    </body>
    <body name="ent20" mocap="true" pos="7.4762 4.15 1.3465" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.073 0.073 0.1465" rgba="0.2905 0.5933 0.56 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.073 0.073 0.1465" rgba="0.2905 0.5933 0.56 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.771 1.97 0.468" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.1 0.0725 0.018" rgba="0.6157 0.215 0.2015 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.1 0.0725 0.018" rgba="0.6157 0.215 0.2015 1"/>
    </body>
    <body name="ent22" mocap="true" pos="7.52 1.3033 0.5615" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0225 0.0815 0.0115" rgba="0.0904 0.1897 0.1912 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0225 0.0815 0.0115" rgba="0.0904 0.1897 0.1912 1"/>
    </body>
    <body name="ent23" mocap="true" pos="6.7437 6.1842 0.084" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.049 0.049 0.054" rgba="0.9236 0.85 0.9069 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.049 0.049 0.054" rgba="0.9236 0.85 0.9069 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.429 2.73 0.4645" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.1615 0.114 0.0145" rgba="0.3114 0.4029 0.339 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.1615 0.114 0.0145" rgba="0.3114 0.4029 0.339 1"/>
    </body>
    <body name="ent25" mocap="true" pos="7.6588 4.4633 1.205" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.081 0.005 0.005" rgba="0.98 0.8015 0.0701 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.081 0.005 0.005" rgba="0.98 0.8015 0.0701 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.6583 1.25 0.4595" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.142 0.0945 0.0095" rgba="0.8143 0.7878 0.7987 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.142 0.0945 0.0095" rgba="0.8143 0.7878 0.7987 1"/>
    </body>
    <body name="ent27" mocap="true" pos="7.52 1.7807 0.701" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0755 0.0755 0.151" rgba="0.2388 0.6096 0.6129 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0755 0.0755 0.151" rgba="0.2388 0.6096 0.6129 1"/>
    </body>
    <body name="ent28" mocap="true" pos="7.52 2.258 0.563" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0265 0.095 0.013" rgba="0.108 0.1484 0.082 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0265 0.095 0.013" rgba="0.108 0.1484 0.082 1"/>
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
    <text name="lacma.seed" data="1"/>
    <text name="lacma.size" data="7.75 6.5"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="SideTable"/>
    <text name="lacma.ent07" data="Ottoman"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent00 spot=5"/>
    <text name="lacma.ent17" data="RemoteControl on=ent06 spot=2"/>
    <text name="lacma.ent18" data="KeyChain on=ent02 spot=5"/>
    <text name="lacma.ent19" data="CreditCard on=ent01 spot=1"/>
    <text name="lacma.ent20" data="Vase on=ent04 spot=0"/>
    <text name="lacma.ent21" data="Book on=ent02 spot=4"/>
    <text name="lacma.ent22" data="RemoteControl on=ent01 spot=4"/>
    <text name="lacma.ent23" data="Mug on=ent10 spot=2"/>
    <text name="lacma.ent24" data="Laptop on=ent02 spot=2"/>
    <text name="lacma.ent25" data="Pencil on=ent04 spot=5"/>
    <text name="lacma.ent26" data="Newspaper on=ent00 spot=0"/>
    <text name="lacma.ent27" data="Vase on=ent01 spot=0"/>
    <text name="lacma.ent28" data="RemoteControl on=ent01 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="6.75 5.25 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
