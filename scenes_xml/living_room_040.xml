<mujoco model="living_room_040">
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
    <light name="sun" directional="true" pos="3.625 2.75 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.625 2.75 0" size="0 0 0.05" rgba="0.5605 0.401 0.2975 1"/>
    <geom name="wall_s" type="box" pos="3.625 -0.05 1.3" size="3.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8808 0.8553 0.816 1"/>
    <geom name="wall_n" type="box" pos="3.625 5.55 1.3" size="3.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8808 0.8553 0.816 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.75 1.3" size="0.05 2.75 1.3" contype="0" conaffinity="1" rgba="0.8808 0.8553 0.816 1"/>
    <geom name="wall_e" type="box" pos="7.3 2.75 1.3" size="0.05 2.75 1.3" contype="0" conaffinity="1" rgba="0.8808 0.8553 0.816 1"/>
    <geom name="ceiling" type="box" pos="3.625 2.75 2.65" size="3.725 2.85 0.05" group="1" rgba="0.9248 0.898 0.8568 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="6.7605 2.3 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="1.088 0.3895 0.225" rgba="0.2603 0.3243 0.6432 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.3895 0.4" size="1.088 0.1 0.4" rgba="0.2083 0.2595 0.5145 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="1.088 0.4895 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="2.25 0.2275 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.7075 0.2275 0.255" rgba="0.2018 0.2912 0.3226 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.7075 0.2275 0.02" rgba="0.1615 0.2329 0.2581 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.7075 0.2275 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="5 2.25 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.5195 0.312 0.025" rgba="0.5041 0.3735 0.1923 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.3117 0.1872 0.2" rgba="0.4033 0.2988 0.1538 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.5195 0.312 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.75 5.2475 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2525 0.2525 0.025" rgba="0.5441 0.4873 0.293 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1515 0.1515 0.275" rgba="0.4353 0.3898 0.2344 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2525 0.2525 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.447 3 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0.1 0.225" size="0.447 0.347 0.225" rgba="0.6384 0.297 0.2757 1"/>
      <geom name="ent04_v1" type="box" pos="0 -0.347 0.4" size="0.447 0.1 0.4" rgba="0.5107 0.2376 0.2205 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.4" size="0.447 0.447 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.152 4.85 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.152 0.152 0.26" rgba="0.2805 0.2768 0.2779 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1368 0.1368 0.015" rgba="0.2244 0.2214 0.2223 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.152 0.152 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="2.05 5.231 0" euler="0 0 3.1416">
      <geom name="ent06_v0" type="box" pos="0 0 0.575" size="0.269 0.269 0.025" rgba="0.5878 0.4907 0.2929 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.275" size="0.1614 0.1614 0.275" rgba="0.4702 0.3926 0.2343 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.3" size="0.269 0.269 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="2.2 1.75 0" euler="0 0 1.5708">
      <geom name="ent07_v0" type="box" pos="0 0 0.19" size="0.338 0.338 0.19" rgba="0.5183 0.4524 0.5433 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.4" size="0.338 0.338 0.02" rgba="0.4146 0.3619 0.4347 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.21" size="0.338 0.338 0.21" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="6.987 0.4 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.248 0.425" size="0.3155 0.015 0.425" rgba="0.5924 0.553 0.3252 1"/>
      <geom name="ent10_left" type="box" pos="-0.3005 0 0.425" size="0.015 0.263 0.425" rgba="0.5924 0.553 0.3252 1"/>
      <geom name="ent10_right" type="box" pos="0.3005 0 0.425" size="0.015 0.263 0.425" rgba="0.5924 0.553 0.3252 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2855 0.233 0.015" rgba="0.5924 0.553 0.3252 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2855 0.233 0.015" rgba="0.5924 0.553 0.3252 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.3155 0.263 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3155 0.263 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.57" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3155 0.015 0.425" size="0.3155 0.015 0.425" rgba="0.5035 0.4701 0.2764 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="3.5 0.269 0" euler="0 0 0">
      <geom name="ent11_back" type="box" pos="0 -0.254 0.275" size="0.269 0.015 0.275" rgba="0.3018 0.4109 0.3272 1"/>
      <geom name="ent11_left" type="box" pos="-0.254 0 0.275" size="0.015 0.269 0.275" rgba="0.3018 0.4109 0.3272 1"/>
      <geom name="ent11_right" type="box" pos="0.254 0 0.275" size="0.015 0.269 0.275" rgba="0.3018 0.4109 0.3272 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.535" size="0.239 0.239 0.015" rgba="0.3018 0.4109 0.3272 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.239 0.239 0.015" rgba="0.3018 0.4109 0.3272 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.275" size="0.269 0.269 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.269 0.269 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.89" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.269 0.015 0.275" size="0.269 0.015 0.275" rgba="0.2565 0.3493 0.2781 1" mass="1"/>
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
    <body name="ent13" pos="0.23 2.1 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.215 0.35" size="0.253 0.015 0.35" rgba="0.5138 0.3756 0.2395 1"/>
      <geom name="ent13_left" type="box" pos="-0.238 0 0.35" size="0.015 0.23 0.35" rgba="0.5138 0.3756 0.2395 1"/>
      <geom name="ent13_right" type="box" pos="0.238 0 0.35" size="0.015 0.23 0.35" rgba="0.5138 0.3756 0.2395 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.223 0.2 0.015" rgba="0.5138 0.3756 0.2395 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.223 0.2 0.015" rgba="0.5138 0.3756 0.2395 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.253 0.23 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.245 0.35" size="0.253 0.015 0.35" rgba="0.4368 0.3193 0.2036 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.193 0.2 0.015" rgba="0.3597 0.2629 0.1677 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.259 0.259 0.8645" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.189 0.189 0.8645" rgba="0.8068 0.8455 0.6236 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.189 0.189 0.8645" rgba="0.8068 0.8455 0.6236 1"/>
    </body>
    <body name="ent16" mocap="true" pos="6.8552 1.5747 0.5845" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.188 0.1615 0.1345" rgba="0.808 0.662 0.3447 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.188 0.1615 0.1345" rgba="0.808 0.662 0.3447 1"/>
    </body>
    <body name="ent17" mocap="true" pos="6.4657 1.5747 0.462" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.024 0.0855 0.012" rgba="0.1963 0.1953 0.2025 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.024 0.0855 0.012" rgba="0.1963 0.1953 0.2025 1"/>
    </body>
    <body name="ent18" mocap="true" pos="4.844 2.5963 0.4595" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0335 0.0195 0.0095" rgba="0.8424 0.789 0.245 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0335 0.0195 0.0095" rgba="0.8424 0.789 0.245 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.6037 0.2275 0.555" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.043 0.028 0.005" rgba="0.1619 0.4974 0.7565 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.043 0.028 0.005" rgba="0.1619 0.4974 0.7565 1"/>
    </body>
    <body name="ent20" mocap="true" pos="1.9155 5.4103 0.7415" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0705 0.0705 0.1415" rgba="0.2268 0.5328 0.5859 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0705 0.0705 0.1415" rgba="0.2268 0.5328 0.5859 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.8762 5.4158 0.673" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0365 0.0365 0.073" rgba="0.98 0.8555 0.736 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0365 0.0365 0.073" rgba="0.98 0.8555 0.736 1"/>
    </body>
    <body name="ent22" mocap="true" pos="5.156 2.5963 0.5245" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0375 0.0375 0.0745" rgba="0.9427 0.9235 0.6985 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0375 0.0375 0.0745" rgba="0.9427 0.9235 0.6985 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.6238 5.2475 0.676" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.038 0.038 0.076" rgba="0.8966 0.8294 0.8015 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.038 0.038 0.076" rgba="0.8966 0.8294 0.8015 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.8396 0.2275 0.558" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.043 0.0805 0.008" rgba="0.1467 0.1376 0.1271 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.043 0.0805 0.008" rgba="0.1467 0.1376 0.1271 1"/>
    </body>
    <body name="ent25" mocap="true" pos="4.844 1.9037 0.465" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.172 0.1215 0.015" rgba="0.3295 0.3185 0.3239 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.172 0.1215 0.015" rgba="0.3295 0.3185 0.3239 1"/>
    </body>
    <body name="ent26" mocap="true" pos="6.8552 2.3 0.4605" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.1595 0.106 0.0105" rgba="0.8056 0.8128 0.8487 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.1595 0.106 0.0105" rgba="0.8056 0.8128 0.8487 1"/>
    </body>
    <body name="ent27" mocap="true" pos="5.156 1.9037 0.4625" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.0245 0.089 0.0125" rgba="0.0943 0.1644 0.1016 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.0245 0.089 0.0125" rgba="0.0943 0.1644 0.1016 1"/>
    </body>
    <body name="ent28" mocap="true" pos="6.4657 2.3 0.4605" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.1605 0.107 0.0105" rgba="0.8427 0.9111 0.8902 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.1605 0.107 0.0105" rgba="0.8427 0.9111 0.8902 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.3633 2.1965 0.0995" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0325 0.0185 0.0095" rgba="0.8966 0.6913 0.2208 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0325 0.0185 0.0095" rgba="0.8966 0.6913 0.2208 1"/>
    </body>
    <body name="ent30" mocap="true" pos="2.1845 5.0517 0.6215" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.1175 0.0855 0.0215" rgba="0.6013 0.1891 0.2563 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.1175 0.0855 0.0215" rgba="0.6013 0.1891 0.2563 1"/>
    </body>
    <body name="ent31" mocap="true" pos="2.1845 5.4103 0.621" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.1165 0.0845 0.021" rgba="0.5887 0.2172 0.2479 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.1165 0.0845 0.021" rgba="0.5887 0.2172 0.2479 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.8762 5.2475 0.6545" euler="0 0 3.1416">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.109 0.0655 0.0545" rgba="0.6405 0.7355 0.7928 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.109 0.0655 0.0545" rgba="0.6405 0.7355 0.7928 1"/>
    </body>
    <body name="ent33" mocap="true" pos="5.156 2.25 0.465" euler="0 0 1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.1705 0.1205 0.015" rgba="0.2739 0.3345 0.3911 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.1705 0.1205 0.015" rgba="0.2739 0.3345 0.3911 1"/>
    </body>
    <body name="ent34" mocap="true" pos="2.1845 5.231 0.606" euler="0 0 3.1416">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.0725 0.006 0.006" rgba="0.1699 0.2252 0.7176 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.0725 0.006 0.006" rgba="0.1699 0.2252 0.7176 1"/>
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
    <text name="lacma.seed" data="40"/>
    <text name="lacma.size" data="7.25 5.5"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="ArmChair"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="SideTable"/>
    <text name="lacma.ent07" data="Ottoman"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent11" data="Safe"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent00 spot=4"/>
    <text name="lacma.ent17" data="RemoteControl on=ent00 spot=1"/>
    <text name="lacma.ent18" data="KeyChain on=ent02 spot=2"/>
    <text name="lacma.ent19" data="CreditCard on=ent01 spot=3"/>
    <text name="lacma.ent20" data="Vase on=ent06 spot=5"/>
    <text name="lacma.ent21" data="Candle on=ent03 spot=4"/>
    <text name="lacma.ent22" data="Candle on=ent02 spot=5"/>
    <text name="lacma.ent23" data="Candle on=ent03 spot=3"/>
    <text name="lacma.ent24" data="CellPhone on=ent01 spot=5"/>
    <text name="lacma.ent25" data="Laptop on=ent02 spot=1"/>
    <text name="lacma.ent26" data="Newspaper on=ent00 spot=3"/>
    <text name="lacma.ent27" data="RemoteControl on=ent02 spot=4"/>
    <text name="lacma.ent28" data="Newspaper on=ent00 spot=0"/>
    <text name="lacma.ent29" data="KeyChain on=ent13 spot=0"/>
    <text name="lacma.ent30" data="Book on=ent06 spot=0"/>
    <text name="lacma.ent31" data="Book on=ent06 spot=4"/>
    <text name="lacma.ent32" data="TissueBox on=ent03 spot=2"/>
    <text name="lacma.ent33" data="Laptop on=ent02 spot=3"/>
    <text name="lacma.ent34" data="Pen on=ent06 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.25 2.5 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
