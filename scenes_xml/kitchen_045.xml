<mujoco model="kitchen_045">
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
    <light name="sun" directional="true" pos="2.875 2.25 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.875 2.25 0" size="0 0 0.05" rgba="0.6414 0.6828 0.6095 1"/>
    <geom name="wall_s" type="box" pos="2.875 -0.05 1.3" size="2.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8564 0.8757 0.7506 1"/>
    <geom name="wall_n" type="box" pos="2.875 4.55 1.3" size="2.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8564 0.8757 0.7506 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.25 1.3" size="0.05 2.25 1.3" contype="0" conaffinity="1" rgba="0.8564 0.8757 0.7506 1"/>
    <geom name="wall_e" type="box" pos="5.8 2.25 1.3" size="0.05 2.25 1.3" contype="0" conaffinity="1" rgba="0.8564 0.8757 0.7506 1"/>
    <geom name="ceiling" type="box" pos="2.875 2.25 2.65" size="2.975 2.35 0.05" group="1" rgba="0.8992 0.9195 0.7882 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.1 0.323 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="1.3095 0.323 0.44" rgba="0.7107 0.7817 0.6759 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="1.3095 0.323 0.02" rgba="0.5686 0.6254 0.5408 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="1.3095 0.323 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.33 0.55 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.479 0.33 0.4" rgba="0.8461 0.895 0.9678 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.27 0.46" size="0.479 0.06 0.46" rgba="0.6769 0.716 0.7742 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.479 0.33 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3.2 4.1845 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.46" size="0.407 0.3155 0.46" rgba="0.1892 0.1314 0.1793 1"/>
      <geom name="ent02_v1" type="box" pos="0 0.05 0.93" size="0.2849 0.1893 0.01" rgba="0.1514 0.1051 0.1435 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.407 0.3155 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="5.431 2.5 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.0395 0.319 0.44" rgba="0.7605 0.7314 0.7914 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.0395 0.319 0.02" rgba="0.6084 0.5852 0.6331 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.0395 0.319 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.2 2 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.7665 0.493 0.025" rgba="0.5162 0.3277 0.14 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.4599 0.2958 0.355" rgba="0.413 0.2622 0.112 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.7665 0.493 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.174 2.95 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.174 0.174 0.26" rgba="0.2945 0.3832 0.2877 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1566 0.1566 0.015" rgba="0.2356 0.3066 0.2302 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.174 0.174 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="5.25 4.1465 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.3385 0.9" size="0.393 0.015 0.9" rgba="0.9432 0.8365 0.9211 1"/>
      <geom name="ent10_left" type="box" pos="-0.378 0 0.9" size="0.015 0.3535 0.9" rgba="0.9432 0.8365 0.9211 1"/>
      <geom name="ent10_right" type="box" pos="0.378 0 0.9" size="0.015 0.3535 0.9" rgba="0.9432 0.8365 0.9211 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.363 0.3235 0.015" rgba="0.9432 0.8365 0.9211 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.363 0.3235 0.015" rgba="0.9432 0.8365 0.9211 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.393 0.3535 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.393 0.3535 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.393 0.015 0.9" size="0.393 0.015 0.9" rgba="0.8017 0.7111 0.783 1"/>
      </body>
    </body>
    <body name="ent11" pos="4.1205 0.1955 0.92" euler="0 0 0">
      <geom name="ent11_back" type="box" pos="0 -0.1805 0.16" size="0.269 0.015 0.16" rgba="0.0873 0.1882 0.2082 1"/>
      <geom name="ent11_left" type="box" pos="-0.254 0 0.16" size="0.015 0.1955 0.16" rgba="0.0873 0.1882 0.2082 1"/>
      <geom name="ent11_right" type="box" pos="0.254 0 0.16" size="0.015 0.1955 0.16" rgba="0.0873 0.1882 0.2082 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.239 0.1655 0.015" rgba="0.0873 0.1882 0.2082 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.239 0.1655 0.015" rgba="0.0873 0.1882 0.2082 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.269 0.1955 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.269 0.1955 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.269 0.015 0.16" size="0.269 0.015 0.16" rgba="0.0742 0.1599 0.177 1"/>
      </body>
    </body>
    <body name="ent12" pos="1.8 4.283 0" euler="0 0 3.1416">
      <geom name="ent12_back" type="box" pos="0 -0.202 0.425" size="0.26 0.015 0.425" rgba="0.582 0.5651 0.4311 1"/>
      <geom name="ent12_left" type="box" pos="-0.245 0 0.425" size="0.015 0.217 0.425" rgba="0.582 0.5651 0.4311 1"/>
      <geom name="ent12_right" type="box" pos="0.245 0 0.425" size="0.015 0.217 0.425" rgba="0.582 0.5651 0.4311 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.23 0.187 0.015" rgba="0.582 0.5651 0.4311 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.23 0.187 0.015" rgba="0.582 0.5651 0.4311 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.26 0.217 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.26 0.217 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.26 0.015 0.425" size="0.26 0.015 0.425" rgba="0.4947 0.4803 0.3665 1"/>
      </body>
    </body>
    <body name="ent13" pos="0.85 4.2335 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.2515 0.35" size="0.293 0.015 0.35" rgba="0.6081 0.3877 0.3153 1"/>
      <geom name="ent13_left" type="box" pos="-0.278 0 0.35" size="0.015 0.2665 0.35" rgba="0.6081 0.3877 0.3153 1"/>
      <geom name="ent13_right" type="box" pos="0.278 0 0.35" size="0.015 0.2665 0.35" rgba="0.6081 0.3877 0.3153 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.263 0.2365 0.015" rgba="0.6081 0.3877 0.3153 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.263 0.2365 0.015" rgba="0.6081 0.3877 0.3153 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.293 0.2665 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2815 0.35" size="0.293 0.015 0.35" rgba="0.5169 0.3295 0.268 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.233 0.2365 0.015" rgba="0.4257 0.2714 0.2207 1"/>
      </body>
    </body>
    <body name="ent14" pos="0.214 1.5 0" euler="0 0 -1.5708">
      <geom name="ent14_back" type="box" pos="0 -0.199 0.35" size="0.2355 0.015 0.35" rgba="0.5945 0.4493 0.3665 1"/>
      <geom name="ent14_left" type="box" pos="-0.2205 0 0.35" size="0.015 0.214 0.35" rgba="0.5945 0.4493 0.3665 1"/>
      <geom name="ent14_right" type="box" pos="0.2205 0 0.35" size="0.015 0.214 0.35" rgba="0.5945 0.4493 0.3665 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.2055 0.184 0.015" rgba="0.5945 0.4493 0.3665 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.2055 0.184 0.015" rgba="0.5945 0.4493 0.3665 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.2355 0.214 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.229 0.35" size="0.2355 0.015 0.35" rgba="0.5053 0.3819 0.3116 1"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.1755 0.184 0.015" rgba="0.4161 0.3145 0.2566 1"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="0.12 0.55 0.965" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.044 0.11 0.165" rgba="0.6918 0.6936 0.8046 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.044 0.11 0.165" rgba="0.6918 0.6936 0.8046 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.1 0.12 0.962" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.042 0.042 0.042" rgba="0.7419 0.0768 0.0346 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.042 0.042 0.042" rgba="0.7419 0.0768 0.0346 1"/>
    </body>
    <body name="ent17" mocap="true" pos="5.63 2.5 0.9515" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.0815 0.0815 0.0315" rgba="0.2332 0.4393 0.7747 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.0815 0.0815 0.0315" rgba="0.2332 0.4393 0.7747 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.69 4.216 0.088" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.053 0.053 0.058" rgba="0.8538 0.9155 0.8146 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.053 0.053 0.058" rgba="0.8538 0.9155 0.8146 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.8465 2.373 0.7705" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.1585 0.021 0.0105" rgba="0.6535 0.644 0.7895 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.1585 0.021 0.0105" rgba="0.6535 0.644 0.7895 1"/>
    </body>
    <body name="ent20" mocap="true" pos="2.5535 2.373 0.7925" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.047 0.0325 0.0325" rgba="0.5321 0.4234 0.1993 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.047 0.0325 0.0325" rgba="0.5321 0.4234 0.1993 1"/>
    </body>
    <body name="ent21" mocap="true" pos="1.69 4.35 0.046" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.132 0.132 0.016" rgba="0.9676 0.9285 0.886 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.132 0.132 0.016" rgba="0.9676 0.9285 0.886 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.2 2.373 0.79" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.025 0.025 0.03" rgba="0.9135 0.8568 0.7966 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.025 0.025 0.03" rgba="0.9135 0.8568 0.7966 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.85 4.35 0.099" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.138 0.037 0.009" rgba="0.1606 0.1391 0.2177 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.138 0.037 0.009" rgba="0.1606 0.1391 0.2177 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.737 4.35 0.0995" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0865 0.0145 0.0095" rgba="0.7245 0.7293 0.8261 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0865 0.0145 0.0095" rgba="0.7245 0.7293 0.8261 1"/>
    </body>
    <body name="ent25" mocap="true" pos="3.1 0.526 0.927" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.092 0.014 0.007" rgba="0.8044 0.8635 0.8246 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.092 0.014 0.007" rgba="0.8044 0.8635 0.8246 1"/>
    </body>
    <body name="ent26" mocap="true" pos="1.8 4.35 0.089" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.054 0.054 0.059" rgba="0.8997 0.831 0.8445 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.054 0.054 0.059" rgba="0.8997 0.831 0.8445 1"/>
    </body>
    <body name="ent27" mocap="true" pos="1.9105 0.526 0.9485" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.1425 0.038 0.0285" rgba="0.3313 0.2503 0.3783 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.1425 0.038 0.0285" rgba="0.3313 0.2503 0.3783 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.5535 1.627 0.796" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0515 0.036 0.036" rgba="0.6128 0.4638 0.2264 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0515 0.036 0.036" rgba="0.6128 0.4638 0.2264 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.15 1.4445 0.1215" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.158 0.042 0.0315" rgba="0.3469 0.3111 0.3662 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.158 0.042 0.0315" rgba="0.3469 0.3111 0.3662 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.85 4.117 0.0975" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.102 0.0155 0.0075" rgba="0.8684 0.848 0.8359 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.102 0.0155 0.0075" rgba="0.8684 0.848 0.8359 1"/>
    </body>
    <body name="ent31" mocap="true" pos="5.493 4.35 0.0645" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.0395 0.0395 0.0345" rgba="0.9268 0.1572 0.0642 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.0395 0.0395 0.0345" rgba="0.9268 0.1572 0.0642 1"/>
    </body>
    <body name="ent32" mocap="true" pos="5.63 1.5805 0.9665" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.023 0.023 0.0465" rgba="0.0994 0.0513 0.0577 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.023 0.023 0.0465" rgba="0.0994 0.0513 0.0577 1"/>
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
    <text name="lacma.room_type" data="kitchen"/>
    <text name="lacma.seed" data="45"/>
    <text name="lacma.size" data="5.75 4.5"/>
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
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=3"/>
    <text name="lacma.ent16" data="Apple on=ent00 spot=3"/>
    <text name="lacma.ent17" data="Bowl on=ent03 spot=3"/>
    <text name="lacma.ent18" data="Mug on=ent12 spot=2"/>
    <text name="lacma.ent19" data="Knife on=ent04 spot=2"/>
    <text name="lacma.ent20" data="Potato on=ent04 spot=1"/>
    <text name="lacma.ent21" data="Plate on=ent12 spot=5"/>
    <text name="lacma.ent22" data="Egg on=ent04 spot=0"/>
    <text name="lacma.ent23" data="Spatula on=ent13 spot=3"/>
    <text name="lacma.ent24" data="Fork on=ent13 spot=5"/>
    <text name="lacma.ent25" data="ButterKnife on=ent00 spot=0"/>
    <text name="lacma.ent26" data="Mug on=ent12 spot=3"/>
    <text name="lacma.ent27" data="Ladle on=ent00 spot=1"/>
    <text name="lacma.ent28" data="Potato on=ent04 spot=4"/>
    <text name="lacma.ent29" data="Ladle on=ent14 spot=5"/>
    <text name="lacma.ent30" data="ButterKnife on=ent13 spot=0"/>
    <text name="lacma.ent31" data="Tomato on=ent10 spot=4"/>
    <text name="lacma.ent32" data="PepperShaker on=ent03 spot=4"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1 2.25 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
