<mujoco model="bathroom_045">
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
    <light name="sun" directional="true" pos="1.75 1.75 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.75 1.75 0" size="0 0 0.05" rgba="0.852 0.8065 0.8246 1"/>
    <geom name="wall_s" type="box" pos="1.75 -0.05 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8185 0.7805 0.7992 1"/>
    <geom name="wall_n" type="box" pos="1.75 3.55 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8185 0.7805 0.7992 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.75 1.3" size="0.05 1.75 1.3" contype="0" conaffinity="1" rgba="0.8185 0.7805 0.7992 1"/>
    <geom name="wall_e" type="box" pos="3.55 1.75 1.3" size="0.05 1.75 1.3" contype="0" conaffinity="1" rgba="0.8185 0.7805 0.7992 1"/>
    <geom name="ceiling" type="box" pos="1.75 1.75 2.65" size="1.85 1.85 0.05" group="1" rgba="0.8595 0.8195 0.8392 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.3995 1.05 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1539 0.2995 0.21" rgba="0.9526 0.8927 0.9739 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.2995 0.375" size="0.2565 0.1 0.375" rgba="0.7621 0.7141 0.7791 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.2565 0.3995 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="1.8 3.209 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4225 0.291 0.4" rgba="0.9159 0.94 0.866 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.231 0.46" size="0.4225 0.06 0.46" rgba="0.7327 0.752 0.6928 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4225 0.291 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.4115 2.45 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.823 0.4115 0.075" rgba="0.8634 0.9325 0.9092 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.3615 0.275" size="0.823 0.05 0.275" rgba="0.6907 0.746 0.7273 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.823 0.4115 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="3.188 1.5 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.2635 0.312 0.44" rgba="0.8149 0.7298 0.694 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.2635 0.312 0.02" rgba="0.6519 0.5838 0.5552 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.2635 0.312 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.9 0.149 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.149 0.149 0.26" rgba="0.2355 0.3709 0.2338 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1341 0.1341 0.015" rgba="0.1884 0.2967 0.187 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.149 0.149 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.25 3.4395 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 -0.0405 0.85" size="0.202 0.02 0.25" rgba="0.7309 0.6252 0.7111 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.202 0.0605 0.02" rgba="0.5847 0.5001 0.5688 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.202 0.0605 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="2.25 0.2775 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.2625 0.425" size="0.333 0.015 0.425" rgba="0.6354 0.5447 0.3893 1"/>
      <geom name="ent10_left" type="box" pos="-0.318 0 0.425" size="0.015 0.2775 0.425" rgba="0.6354 0.5447 0.3893 1"/>
      <geom name="ent10_right" type="box" pos="0.318 0 0.425" size="0.015 0.2775 0.425" rgba="0.6354 0.5447 0.3893 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.303 0.2475 0.015" rgba="0.6354 0.5447 0.3893 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.303 0.2475 0.015" rgba="0.6354 0.5447 0.3893 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.333 0.2775 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.333 0.2775 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.333 0.015 0.425" size="0.333 0.015 0.425" rgba="0.5401 0.463 0.3309 1"/>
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
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.15 0.015 0.15" size="0.15 0.015 0.15" rgba="0.425 0.425 0.425 1"/>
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
    <body name="ent13" pos="2.8 3.22 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.265 0.35" size="0.308 0.015 0.35" rgba="0.5236 0.3443 0.2841 1"/>
      <geom name="ent13_left" type="box" pos="-0.293 0 0.35" size="0.015 0.28 0.35" rgba="0.5236 0.3443 0.2841 1"/>
      <geom name="ent13_right" type="box" pos="0.293 0 0.35" size="0.015 0.28 0.35" rgba="0.5236 0.3443 0.2841 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.278 0.25 0.015" rgba="0.5236 0.3443 0.2841 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.278 0.25 0.015" rgba="0.5236 0.3443 0.2841 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.308 0.28 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.295 0.35" size="0.308 0.015 0.35" rgba="0.4451 0.2926 0.2415 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.248 0.25 0.015" rgba="0.3665 0.241 0.1988 1"/>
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
    <body name="ent15" mocap="true" pos="1.4975 3.038 0.9505" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.04 0.1005 0.1505" rgba="0.7025 0.7104 0.7766 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.04 0.1005 0.1505" rgba="0.7025 0.7104 0.7766 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.996 0.3565 0.9365" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.049 0.0325 0.0165" rgba="0.98 0.741 0.7255 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.049 0.0325 0.0165" rgba="0.98 0.741 0.7255 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.22 1.05 0.4295" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.1165 0.1165 0.0095" rgba="0.5449 0.2873 0.6309 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.1165 0.1165 0.0095" rgba="0.5449 0.2873 0.6309 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.579 1.05 0.479" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.059 0.059 0.059" rgba="0.98 0.9071 0.98 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.059 0.059 0.059" rgba="0.98 0.9071 0.98 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.38 2.6435 1.035" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.037 0.037 0.115" rgba="0.1318 0.5686 0.8416 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.115" rgba="0.1318 0.5686 0.8416 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.25 3.429 1.285" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.1615 0.027 0.215" rgba="0.2924 0.5548 0.9039 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.1615 0.027 0.215" rgba="0.2924 0.5548 0.9039 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.996 2.6435 1.0575" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.044 0.044 0.1375" rgba="0.2555 0.5075 0.9374 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.044 0.044 0.1375" rgba="0.2555 0.5075 0.9374 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.579 1.0839 0.4775" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0575 0.0575 0.0575" rgba="0.9753 0.9227 0.98 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0575 0.0575 0.0575" rgba="0.9753 0.9227 0.98 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.12 2.45 0.368" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0725 0.0725 0.218" rgba="0.5021 0.1562 0.0389 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0725 0.0725 0.218" rgba="0.5021 0.1562 0.0389 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.703 2.45 0.2155" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0325 0.0325 0.0655" rgba="0.98 0.8265 0.6797 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0325 0.0325 0.0655" rgba="0.98 0.8265 0.6797 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.22 1.0839 0.6425" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.074 0.074 0.2225" rgba="0.5473 0.2191 0.1459 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.074 0.074 0.2225" rgba="0.5473 0.2191 0.1459 1"/>
    </body>
    <body name="ent26" mocap="true" pos="2.996 1.5 1.058" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.0555 0.0555 0.138" rgba="0.1581 0.6788 0.3446 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.0555 0.0555 0.138" rgba="0.1581 0.6788 0.3446 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.579 1.0161 0.434" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.042 0.028 0.014" rgba="0.9252 0.7423 0.8126 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.042 0.028 0.014" rgba="0.9252 0.7423 0.8126 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.703 3.153 0.2155" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.033 0.033 0.0655" rgba="0.962 0.95 0.7735 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.033 0.033 0.0655" rgba="0.962 0.95 0.7735 1"/>
    </body>
    <body name="ent29" mocap="true" pos="1.8 3.038 0.822" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0545 0.0385 0.022" rgba="0.92 0.7956 0.1799 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0545 0.0385 0.022" rgba="0.92 0.7956 0.1799 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.38 1.5 0.973" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.1065 0.064 0.053" rgba="0.672 0.6785 0.7734 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.1065 0.064 0.053" rgba="0.672 0.6785 0.7734 1"/>
    </body>
    <body name="ent31" mocap="true" pos="3.38 0.3565 1.0675" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.059 0.059 0.1475" rgba="0.1249 0.5984 0.2345 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.059 0.059 0.1475" rgba="0.1249 0.5984 0.2345 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.22 1.0161 0.504" euler="0 0 -1.5708">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.0325 0.0325 0.084" rgba="0.3785 0.7323 0.4693 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.0325 0.0325 0.084" rgba="0.3785 0.7323 0.4693 1"/>
    </body>
    <body name="ent33" mocap="true" pos="0.098 3.429 1.2555" euler="0 0 3.1416">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.139 0.023 0.1855" rgba="0.2265 0.522 0.8844 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.139 0.023 0.1855" rgba="0.2265 0.522 0.8844 1"/>
    </body>
    <body name="ent34" mocap="true" pos="0.703 1.747 0.3805" euler="0 0 -1.5708">
      <geom name="ent34_box" type="box" pos="0 0 -50" size="0.077 0.077 0.2305" rgba="0.4682 0.2567 0.1646 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 0" size="0.077 0.077 0.2305" rgba="0.4682 0.2567 0.1646 1"/>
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
    <text name="lacma.seed" data="45"/>
    <text name="lacma.size" data="3.5 3.5"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=2"/>
    <text name="lacma.ent16" data="SoapBar on=ent03 spot=1"/>
    <text name="lacma.ent17" data="Cloth on=ent00 spot=3"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent00 spot=0"/>
    <text name="lacma.ent19" data="SprayBottle on=ent03 spot=5"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=0"/>
    <text name="lacma.ent21" data="SprayBottle on=ent03 spot=2"/>
    <text name="lacma.ent22" data="ToiletPaper on=ent00 spot=1"/>
    <text name="lacma.ent23" data="Plunger on=ent02 spot=3"/>
    <text name="lacma.ent24" data="Candle on=ent02 spot=0"/>
    <text name="lacma.ent25" data="Plunger on=ent00 spot=4"/>
    <text name="lacma.ent26" data="ScrubBrush on=ent03 spot=0"/>
    <text name="lacma.ent27" data="SoapBar on=ent00 spot=2"/>
    <text name="lacma.ent28" data="Candle on=ent02 spot=1"/>
    <text name="lacma.ent29" data="DishSponge on=ent01 spot=0"/>
    <text name="lacma.ent30" data="TissueBox on=ent03 spot=3"/>
    <text name="lacma.ent31" data="ScrubBrush on=ent03 spot=4"/>
    <text name="lacma.ent32" data="SoapBottle on=ent00 spot=5"/>
    <text name="lacma.ent33" data="HandTowel on=ent05 spot=2"/>
    <text name="lacma.ent34" data="Plunger on=ent02 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.5 1 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
