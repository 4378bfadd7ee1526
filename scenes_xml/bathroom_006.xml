<mujoco model="bathroom_006">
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
    <light name="sun" directional="true" pos="2 1.875 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2 1.875 0" size="0 0 0.05" rgba="0.818 0.8103 0.8578 1"/>
    <geom name="wall_s" type="box" pos="2 -0.05 1.3" size="2.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8857 0.8309 0.7762 1"/>
    <geom name="wall_n" type="box" pos="2 3.8 1.3" size="2.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8857 0.8309 0.7762 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.8857 0.8309 0.7762 1"/>
    <geom name="wall_e" type="box" pos="4.05 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.8857 0.8309 0.7762 1"/>
    <geom name="ceiling" type="box" pos="2 1.875 2.65" size="2.1 1.975 0.05" group="1" rgba="0.93 0.8724 0.815 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.3 3.451 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1152 0.199 0.21" rgba="0.9447 0.9424 0.936 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.199 0.375" size="0.192 0.1 0.375" rgba="0.7558 0.7539 0.7488 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.192 0.299 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="3.6485 1.2 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.51 0.3515 0.4" rgba="0.7889 0.8841 0.8326 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2915 0.46" size="0.51 0.06 0.46" rgba="0.6311 0.7073 0.6661 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.51 0.3515 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1 0.4085 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.8175 0.4085 0.075" rgba="0.8735 0.98 0.8856 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.3585 0.275" size="0.8175 0.05 0.275" rgba="0.6988 0.784 0.7085 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.8175 0.4085 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="1.65 3.475 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.107 0.275 0.44" rgba="0.7469 0.7392 0.714 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.107 0.275 0.02" rgba="0.5975 0.5913 0.5712 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.107 0.275 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.846 2.6 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.154 0.154 0.26" rgba="0.2302 0.3026 0.3521 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1386 0.1386 0.015" rgba="0.1842 0.2421 0.2817 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.154 0.154 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.061 0.65 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 -0.041 0.85" size="0.204 0.02 0.25" rgba="0.7438 0.6854 0.7388 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.204 0.061 0.02" rgba="0.5951 0.5483 0.5911 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.204 0.061 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.226 2.4 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.211 0.425" size="0.2715 0.015 0.425" rgba="0.6165 0.5316 0.4022 1"/>
      <geom name="ent10_left" type="box" pos="-0.2565 0 0.425" size="0.015 0.226 0.425" rgba="0.6165 0.5316 0.4022 1"/>
      <geom name="ent10_right" type="box" pos="0.2565 0 0.425" size="0.015 0.226 0.425" rgba="0.6165 0.5316 0.4022 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2415 0.196 0.015" rgba="0.6165 0.5316 0.4022 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2415 0.196 0.015" rgba="0.6165 0.5316 0.4022 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.2715 0.226 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2715 0.226 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2715 0.015 0.425" size="0.2715 0.015 0.425" rgba="0.524 0.4518 0.3419 1"/>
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
    <body name="ent13" pos="3.5 0.267 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.252 0.35" size="0.294 0.015 0.35" rgba="0.5624 0.4046 0.372 1"/>
      <geom name="ent13_left" type="box" pos="-0.279 0 0.35" size="0.015 0.267 0.35" rgba="0.5624 0.4046 0.372 1"/>
      <geom name="ent13_right" type="box" pos="0.279 0 0.35" size="0.015 0.267 0.35" rgba="0.5624 0.4046 0.372 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.264 0.237 0.015" rgba="0.5624 0.4046 0.372 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.264 0.237 0.015" rgba="0.5624 0.4046 0.372 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.294 0.267 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.282 0.35" size="0.294 0.015 0.35" rgba="0.478 0.3439 0.3162 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.234 0.237 0.015" rgba="0.3937 0.2832 0.2604 1"/>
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
    <body name="ent15" mocap="true" pos="3.417 0.81 0.936" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0365 0.0905 0.136" rgba="0.6881 0.7705 0.8135 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0365 0.0905 0.136" rgba="0.6881 0.7705 0.8135 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.637 3.63 0.935" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.0455 0.0305 0.015" rgba="0.98 0.698 0.7486 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.0455 0.0305 0.015" rgba="0.98 0.698 0.7486 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.65 3.32 0.929" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.1135 0.1135 0.009" rgba="0.6151 0.2487 0.5959 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.1135 0.1135 0.009" rgba="0.6151 0.2487 0.5959 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.663 3.63 0.9705" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.0505 0.0505 0.0505" rgba="0.98 0.98 0.9116 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.0505 0.0505 0.0505" rgba="0.98 0.98 0.9116 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.3 3.6 0.537" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.0375 0.0375 0.117" rgba="0.2448 0.4445 0.9559 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.0375 0.0375 0.117" rgba="0.2448 0.4445 0.9559 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.05 0.65 1.2865" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.1625 0.027 0.2165" rgba="0.2492 0.5311 0.797 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.1625 0.027 0.2165" rgba="0.2492 0.5311 0.797 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.3025 0.12 0.2145" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0325 0.0325 0.0645" rgba="0.9058 0.8652 0.7143 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0325 0.0325 0.0645" rgba="0.9058 0.8652 0.7143 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.2348 3.6 0.5045" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.033 0.033 0.0845" rgba="0.415 0.6748 0.3824 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.033 0.033 0.0845" rgba="0.415 0.6748 0.3824 1"/>
    </body>
    <body name="ent23" mocap="true" pos="1 0.12 0.2215" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0355 0.0355 0.0715" rgba="0.9487 0.941 0.711 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0355 0.0355 0.0715" rgba="0.9487 0.941 0.711 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.663 3.32 0.9395" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.049 0.0345 0.0195" rgba="0.98 0.9238 0.2224 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.049 0.0345 0.0195" rgba="0.98 0.9238 0.2224 1"/>
    </body>
    <body name="ent25" mocap="true" pos="3.3652 3.302 0.517" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.038 0.038 0.097" rgba="0.353 0.7077 0.3277 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.038 0.038 0.097" rgba="0.353 0.7077 0.3277 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.417 1.2 0.8195" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.0485 0.034 0.0195" rgba="0.9522 0.8619 0.2535 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.0485 0.034 0.0195" rgba="0.9522 0.8619 0.2535 1"/>
    </body>
    <body name="ent27" mocap="true" pos="3.2348 3.302 0.475" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.055 0.055 0.055" rgba="0.9311 0.98 0.9607 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.055 0.055 0.055" rgba="0.9311 0.98 0.9607 1"/>
    </body>
    <body name="ent28" mocap="true" pos="3.3 3.302 0.4355" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.047 0.031 0.0155" rgba="0.9587 0.7267 0.8352 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.047 0.031 0.0155" rgba="0.9587 0.7267 0.8352 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2.637 3.32 0.9925" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.0365 0.0365 0.0725" rgba="0.965 0.847 0.7177 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.0365 0.0365 0.0725" rgba="0.965 0.847 0.7177 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.3652 3.6 0.4715" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.0515 0.0515 0.0515" rgba="0.9486 0.9333 0.98 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.0515 0.0515 0.0515" rgba="0.9486 0.9333 0.98 1"/>
    </body>
    <body name="ent31" mocap="true" pos="1.65 3.63 1.0095" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.035 0.035 0.0895" rgba="0.4501 0.7638 0.4266 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.035 0.035 0.0895" rgba="0.4501 0.7638 0.4266 1"/>
    </body>
    <body name="ent32" mocap="true" pos="1.6975 0.697 0.3975" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.0825 0.0825 0.2475" rgba="0.4847 0.1558 0.1009 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.0825 0.0825 0.2475" rgba="0.4847 0.1558 0.1009 1"/>
    </body>
    <body name="ent33" mocap="true" pos="1 0.697 0.365" euler="0 0 0">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.0715 0.0715 0.215" rgba="0.5239 0.2711 0.1426 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.0715 0.0715 0.215" rgba="0.5239 0.2711 0.1426 1"/>
    </body>
    <body name="ent34" mocap="true" pos="0.072 0.496 1.27" euler="0 0 -1.5708">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.15 0.025 0.2" rgba="0.2289 0.636 0.8566 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.15 0.025 0.2" rgba="0.2289 0.636 0.8566 1"/>
    </body>
    <body name="ent35" mocap="true" pos="0.072 0.65 1.279" euler="0 0 -1.5708">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.157 0.026 0.209" rgba="0.379 0.5966 0.8662 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.157 0.026 0.209" rgba="0.379 0.5966 0.8662 1"/>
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
    <text name="lacma.seed" data="6"/>
    <text name="lacma.size" data="4 3.75"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=1"/>
    <text name="lacma.ent16" data="SoapBar on=ent03 spot=4"/>
    <text name="lacma.ent17" data="Cloth on=ent03 spot=0"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent03 spot=5"/>
    <text name="lacma.ent19" data="SprayBottle on=ent00 spot=3"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=3"/>
    <text name="lacma.ent21" data="Candle on=ent02 spot=4"/>
    <text name="lacma.ent22" data="SoapBottle on=ent00 spot=5"/>
    <text name="lacma.ent23" data="Candle on=ent02 spot=3"/>
    <text name="lacma.ent24" data="DishSponge on=ent03 spot=2"/>
    <text name="lacma.ent25" data="SoapBottle on=ent00 spot=1"/>
    <text name="lacma.ent26" data="DishSponge on=ent01 spot=0"/>
    <text name="lacma.ent27" data="ToiletPaper on=ent00 spot=2"/>
    <text name="lacma.ent28" data="SoapBar on=ent00 spot=0"/>
    <text name="lacma.ent29" data="Candle on=ent03 spot=1"/>
    <text name="lacma.ent30" data="ToiletPaper on=ent00 spot=4"/>
    <text name="lacma.ent31" data="SoapBottle on=ent03 spot=3"/>
    <text name="lacma.ent32" data="Plunger on=ent02 spot=2"/>
    <text name="lacma.ent33" data="Plunger on=ent02 spot=0"/>
    <text name="lacma.ent34" data="HandTowel on=ent05 spot=2"/>
    <text name="lacma.ent35" data="HandTowel on=ent05 spot=0"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1 1.75 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
