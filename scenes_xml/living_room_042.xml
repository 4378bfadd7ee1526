<mujoco model="living_room_042">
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
    <light name="sun" directional="true" pos="2.625 2.25 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.625 2.25 0" size="0 0 0.05" rgba="0.6039 0.4679 0.3376 1"/>
    <geom name="wall_s" type="box" pos="2.625 -0.05 1.3" size="2.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.835 0.8635 0.7525 1"/>
    <geom name="wall_n" type="box" pos="2.625 4.55 1.3" size="2.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.835 0.8635 0.7525 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.25 1.3" size="0.05 2.25 1.3" contype="0" conaffinity="1" rgba="0.835 0.8635 0.7525 1"/>
    <geom name="wall_e" type="box" pos="5.3 2.25 1.3" size="0.05 2.25 1.3" contype="0" conaffinity="1" rgba="0.835 0.8635 0.7525 1"/>
    <geom name="ceiling" type="box" pos="2.625 2.25 2.65" size="2.725 2.35 0.05" group="1" rgba="0.8768 0.9067 0.7901 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.3 3.9895 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="1.1345 0.4105 0.225" rgba="0.3384 0.4474 0.6071 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.4105 0.4" size="1.1345 0.1 0.4" rgba="0.2707 0.3579 0.4857 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="1.1345 0.5105 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="5.0145 3.3 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.733 0.2355 0.255" rgba="0.2363 0.2641 0.2463 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.733 0.2355 0.02" rgba="0.189 0.2113 0.197 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.733 0.2355 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.6 1.75 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.494 0.2965 0.025" rgba="0.5143 0.3729 0.2393 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.2964 0.1779 0.2" rgba="0.4114 0.2984 0.1914 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.494 0.2965 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2.1 0.2395 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2395 0.2395 0.025" rgba="0.534 0.4565 0.3101 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1437 0.1437 0.275" rgba="0.4272 0.3652 0.2481 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2395 0.2395 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="4.25 0.1655 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.425 0.1655 0.58" rgba="0.5712 0.5261 0.4144 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.425 0.1655 0.02" rgba="0.4569 0.4209 0.3315 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.425 0.1655 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="5.0675 2 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1825 0.1825 0.26" rgba="0.2785 0.4174 0.2776 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1643 0.1643 0.015" rgba="0.2228 0.3339 0.2221 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1825 0.1825 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.26 2.5 0" euler="0 0 -1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.575" size="0.26 0.26 0.025" rgba="0.6179 0.4603 0.2988 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.275" size="0.156 0.156 0.275" rgba="0.4944 0.3682 0.239 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.3" size="0.26 0.26 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="5.0005 0.5 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.2345 0.425" size="0.2995 0.015 0.425" rgba="0.6084 0.5474 0.309 1"/>
      <geom name="ent10_left" type="box" pos="-0.2845 0 0.425" size="0.015 0.2495 0.425" rgba="0.6084 0.5474 0.309 1"/>
      <geom name="ent10_right" type="box" pos="0.2845 0 0.425" size="0.015 0.2495 0.425" rgba="0.6084 0.5474 0.309 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2695 0.2195 0.015" rgba="0.6084 0.5474 0.309 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2695 0.2195 0.015" rgba="0.6084 0.5474 0.309 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.2995 0.2495 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2995 0.2495 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2995 0.015 0.425" size="0.2995 0.015 0.425" rgba="0.5172 0.4653 0.2626 1"/>
      </body>
    </body>
    <body name="ent11" pos="0.8 0.2675 0" euler="0 0 0">
      <geom name="ent11_back" type="box" pos="0 -0.2525 0.275" size="0.2675 0.015 0.275" rgba="0.4222 0.3285 0.4391 1"/>
      <geom name="ent11_left" type="box" pos="-0.2525 0 0.275" size="0.015 0.2675 0.275" rgba="0.4222 0.3285 0.4391 1"/>
      <geom name="ent11_right" type="box" pos="0.2525 0 0.275" size="0.015 0.2675 0.275" rgba="0.4222 0.3285 0.4391 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.535" size="0.2375 0.2375 0.015" rgba="0.4222 0.3285 0.4391 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2375 0.2375 0.015" rgba="0.4222 0.3285 0.4391 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.275" size="0.2675 0.2675 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2675 0.2675 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2675 0.015 0.275" size="0.2675 0.015 0.275" rgba="0.3589 0.2792 0.3732 1"/>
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
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.15 0.015 0.15" size="0.15 0.015 0.15" rgba="0.425 0.425 0.425 1"/>
      </body>
    </body>
    <body name="ent13" pos="0.5 4.271 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.214 0.35" size="0.252 0.015 0.35" rgba="0.5535 0.3775 0.2222 1"/>
      <geom name="ent13_left" type="box" pos="-0.237 0 0.35" size="0.015 0.229 0.35" rgba="0.5535 0.3775 0.2222 1"/>
      <geom name="ent13_right" type="box" pos="0.237 0 0.35" size="0.015 0.229 0.35" rgba="0.5535 0.3775 0.2222 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.222 0.199 0.015" rgba="0.5535 0.3775 0.2222 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.222 0.199 0.015" rgba="0.5535 0.3775 0.2222 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.252 0.229 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.244 0.35" size="0.252 0.015 0.35" rgba="0.4705 0.3209 0.1889 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.192 0.199 0.015" rgba="0.3875 0.2642 0.1555 1"/>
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
    <body name="ent15" mocap="true" pos="0.238 0.238 0.767" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.168 0.168 0.767" rgba="0.8683 0.7774 0.5888 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.168 0.168 0.767" rgba="0.8683 0.7774 0.5888 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.226 1.9265 0.5875" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1925 0.165 0.1375" rgba="0.6918 0.5651 0.4115 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1925 0.165 0.1375" rgba="0.6918 0.5651 0.4115 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.1 0.359 0.6135" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.027 0.097 0.0135" rgba="0.0483 0.1077 0.2106 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.027 0.097 0.0135" rgba="0.0483 0.1077 0.2106 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.9175 0.385 0.04" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0345 0.0195 0.01" rgba="0.9294 0.7427 0.372 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0345 0.0195 0.01" rgba="0.9294 0.7427 0.372 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.2195 0.12 0.6055" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0455 0.0295 0.0055" rgba="0.1518 0.5673 0.8544 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0455 0.0295 0.0055" rgba="0.1518 0.5673 0.8544 1"/>
    </body>
    <body name="ent20" mocap="true" pos="2.2195 0.359 0.7445" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.072 0.072 0.1445" rgba="0.3169 0.5723 0.6363 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.072 0.072 0.1445" rgba="0.3169 0.5723 0.6363 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.945 0.12 1.3205" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.058 0.058 0.1205" rgba="0.815 0.6553 0.5557 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.058 0.058 0.1205" rgba="0.815 0.6553 0.5557 1"/>
    </body>
    <body name="ent22" mocap="true" pos="5.1 0.6495 0.064" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.087 0.087 0.034" rgba="0.29 0.469 0.7711 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.087 0.087 0.034" rgba="0.29 0.469 0.7711 1"/>
    </body>
    <body name="ent23" mocap="true" pos="1.974 1.9265 0.5685" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.1655 0.142 0.1185" rgba="0.715 0.6334 0.3316 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.1655 0.142 0.1185" rgba="0.715 0.6334 0.3316 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.4 2.36 0.605" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.088 0.005 0.005" rgba="0.98 0.7327 0.1338 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.088 0.005 0.005" rgba="0.98 0.7327 0.1338 1"/>
    </body>
    <body name="ent25" mocap="true" pos="1.974 1.5735 0.505" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.05 0.05 0.055" rgba="0.8516 0.85 0.8197 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.05 0.05 0.055" rgba="0.8516 0.85 0.8197 1"/>
    </body>
    <body name="ent26" mocap="true" pos="1.226 1.5735 0.4865" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.094 0.094 0.0365" rgba="0.2289 0.4397 0.9201 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.094 0.094 0.0365" rgba="0.2289 0.4397 0.9201 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.12 2.64 0.674" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.037 0.037 0.074" rgba="0.9098 0.8957 0.7586 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.074" rgba="0.9098 0.8957 0.7586 1"/>
    </body>
    <body name="ent28" mocap="true" pos="1.6 1.9265 0.4635" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0265 0.0955 0.0135" rgba="0.0487 0.0522 0.1373 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0265 0.0955 0.0135" rgba="0.0487 0.0522 0.1373 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.5 4.35 0.0945" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0395 0.0255 0.0045" rgba="0.2251 0.4573 0.7818 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0395 0.0255 0.0045" rgba="0.2251 0.4573 0.7818 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.3145 3.699 0.46" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.15 0.1 0.01" rgba="0.9227 0.8366 0.8465 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.15 0.1 0.01" rgba="0.9227 0.8366 0.8465 1"/>
    </body>
    <body name="ent31" mocap="true" pos="5.13 3.3 0.562" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.0235 0.085 0.012" rgba="0.0732 0.161 0.1828 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.0235 0.085 0.012" rgba="0.0732 0.161 0.1828 1"/>
    </body>
    <body name="ent32" mocap="true" pos="1.6 1.5735 0.587" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.0685 0.0685 0.137" rgba="0.3311 0.5686 0.6426 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.0685 0.0685 0.137" rgba="0.3311 0.5686 0.6426 1"/>
    </body>
    <body name="ent33" mocap="true" pos="3.3145 4.28 0.5705" euler="0 0 3.1416">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.169 0.1445 0.1205" rgba="0.728 0.6565 0.3682 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.169 0.1445 0.1205" rgba="0.728 0.6565 0.3682 1"/>
    </body>
    <body name="ent34" mocap="true" pos="2.1 0.12 0.652" euler="0 0 0">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.1035 0.062 0.052" rgba="0.6121 0.7945 0.9004 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.1035 0.062 0.052" rgba="0.6121 0.7945 0.9004 1"/>
    </body>
    <body name="ent35" mocap="true" pos="2.3 4.28 0.5795" euler="0 0 3.1416">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.181 0.155 0.1295" rgba="0.8211 0.5383 0.4388 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.181 0.155 0.1295" rgba="0.8211 0.5383 0.4388 1"/>
    </body>
    <body name="ent36" mocap="true" pos="0.12 2.5 0.6055" euler="0 0 -1.5708">
      <geom name="ent36_box" type="box" pos="0 0 0" size="0.0695 0.0055 0.0055" rgba="0.1014 0.2262 0.641 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 -50" size="0.0695 0.0055 0.0055" rgba="0.1014 0.2262 0.641 1"/>
    </body>
    <body name="ent37" mocap="true" pos="3.945 0.211 1.339" euler="0 0 0">
      <geom name="ent37_box" type="box" pos="0 0 -50" size="0.0695 0.0695 0.139" rgba="0.2547 0.6116 0.6178 1"/>
      <geom name="ent37_ell" type="ellipsoid" pos="0 0 0" size="0.0695 0.0695 0.139" rgba="0.2547 0.6116 0.6178 1"/>
    </body>
    <body name="ent38" mocap="true" pos="4.25 0.12 1.3495" euler="0 0 0">
      <geom name="ent38_box" type="box" pos="0 0 -50" size="0.075 0.075 0.1495" rgba="0.2704 0.5539 0.5307 1"/>
      <geom name="ent38_ell" type="ellipsoid" pos="0 0 0" size="0.075 0.075 0.1495" rgba="0.2704 0.5539 0.5307 1"/>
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
    <text name="lacma.seed" data="42"/>
    <text name="lacma.size" data="5.25 4.5"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="SideTable"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent11" data="Safe"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent02 spot=1"/>
    <text name="lacma.ent17" data="RemoteControl on=ent03 spot=0"/>
    <text name="lacma.ent18" data="KeyChain on=ent11 spot=2"/>
    <text name="lacma.ent19" data="CreditCard on=ent03 spot=5"/>
    <text name="lacma.ent20" data="Vase on=ent03 spot=2"/>
    <text name="lacma.ent21" data="Statue on=ent04 spot=4"/>
    <text name="lacma.ent22" data="Bowl on=ent10 spot=5"/>
    <text name="lacma.ent23" data="Box on=ent02 spot=2"/>
    <text name="lacma.ent24" data="Pencil on=ent06 spot=2"/>
    <text name="lacma.ent25" data="Mug on=ent02 spot=5"/>
    <text name="lacma.ent26" data="Bowl on=ent02 spot=4"/>
    <text name="lacma.ent27" data="Candle on=ent06 spot=4"/>
    <text name="lacma.ent28" data="RemoteControl on=ent02 spot=0"/>
    <text name="lacma.ent29" data="CreditCard on=ent13 spot=3"/>
    <text name="lacma.ent30" data="Newspaper on=ent00 spot=1"/>
    <text name="lacma.ent31" data="RemoteControl on=ent01 spot=3"/>
    <text name="lacma.ent32" data="Vase on=ent02 spot=3"/>
    <text name="lacma.ent33" data="Box on=ent00 spot=4"/>
    <text name="lacma.ent34" data="TissueBox on=ent03 spot=3"/>
    <text name="lacma.ent35" data="Box on=ent00 spot=3"/>
    <text name="lacma.ent36" data="Pen on=ent06 spot=3"/>
    <text name="lacma.ent37" data="Vase on=ent04 spot=1"/>
    <text name="lacma.ent38" data="Vase on=ent04 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.75 0.75 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
