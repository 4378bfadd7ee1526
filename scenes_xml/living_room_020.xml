<mujoco model="living_room_020">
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
    <light name="sun" directional="true" pos="2.75 3.5 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.75 3.5 0" size="0 0 0.05" rgba="0.5492 0.3871 0.3376 1"/>
    <geom name="wall_s" type="box" pos="2.75 -0.05 1.3" size="2.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8844 0.8467 0.8142 1"/>
    <geom name="wall_n" type="box" pos="2.75 7.05 1.3" size="2.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8844 0.8467 0.8142 1"/>
    <geom name="wall_w" type="box" pos="-0.05 3.5 1.3" size="0.05 3.5 1.3" contype="0" conaffinity="1" rgba="0.8844 0.8467 0.8142 1"/>
    <geom name="wall_e" type="box" pos="5.55 3.5 1.3" size="0.05 3.5 1.3" contype="0" conaffinity="1" rgba="0.8844 0.8467 0.8142 1"/>
    <geom name="ceiling" type="box" pos="2.75 3.5 2.65" size="2.85 3.6 0.05" group="1" rgba="0.9287 0.889 0.8549 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="5.0945 5.95 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="0.9015 0.3055 0.225" rgba="0.3249 0.3944 0.6725 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.3055 0.4" size="0.9015 0.1 0.4" rgba="0.2599 0.3155 0.538 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="0.9015 0.4055 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="5.277 2.65 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.694 0.223 0.255" rgba="0.2439 0.1786 0.3267 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.694 0.223 0.02" rgba="0.1951 0.1429 0.2613 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.694 0.223 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.3 1.7 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.4935 0.296 0.025" rgba="0.4455 0.2565 0.1133 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.2961 0.1776 0.2" rgba="0.3564 0.2052 0.0907 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.4935 0.296 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="3.15 6.786 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.214 0.214 0.025" rgba="0.5449 0.4562 0.262 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1284 0.1284 0.275" rgba="0.4359 0.3649 0.2096 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.214 0.214 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.4865 5.4 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0.1 0.225" size="0.4865 0.3865 0.225" rgba="0.5532 0.3201 0.2314 1"/>
      <geom name="ent04_v1" type="box" pos="0 -0.3865 0.4" size="0.4865 0.1 0.4" rgba="0.4426 0.2561 0.1851 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.4" size="0.4865 0.4865 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="2.15 6.803 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.197 0.197 0.26" rgba="0.3314 0.4224 0.3111 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1773 0.1773 0.015" rgba="0.2651 0.3379 0.2489 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.197 0.197 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="3.4 2.5 0" euler="0 0 1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.19" size="0.305 0.305 0.19" rgba="0.5369 0.3461 0.5677 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.4" size="0.305 0.305 0.02" rgba="0.4295 0.2769 0.4541 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.21" size="0.305 0.305 0.21" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3.55 0.233 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.218 0.425" size="0.28 0.015 0.425" rgba="0.6024 0.4809 0.3873 1"/>
      <geom name="ent10_left" type="box" pos="-0.265 0 0.425" size="0.015 0.233 0.425" rgba="0.6024 0.4809 0.3873 1"/>
      <geom name="ent10_right" type="box" pos="0.265 0 0.425" size="0.015 0.233 0.425" rgba="0.6024 0.4809 0.3873 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.25 0.203 0.015" rgba="0.6024 0.4809 0.3873 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.25 0.203 0.015" rgba="0.6024 0.4809 0.3873 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.28 0.233 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.28 0.233 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.04" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.28 0.015 0.425" size="0.28 0.015 0.425" rgba="0.512 0.4087 0.3292 1" mass="1"/>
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
    <body name="ent13" pos="0.236 4.6 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.221 0.35" size="0.26 0.015 0.35" rgba="0.4901 0.398 0.3459 1"/>
      <geom name="ent13_left" type="box" pos="-0.245 0 0.35" size="0.015 0.236 0.35" rgba="0.4901 0.398 0.3459 1"/>
      <geom name="ent13_right" type="box" pos="0.245 0 0.35" size="0.015 0.236 0.35" rgba="0.4901 0.398 0.3459 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.23 0.206 0.015" rgba="0.4901 0.398 0.3459 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.23 0.206 0.015" rgba="0.4901 0.398 0.3459 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.26 0.236 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.251 0.35" size="0.26 0.015 0.35" rgba="0.4166 0.3383 0.294 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2 0.206 0.015" rgba="0.3431 0.2786 0.2421 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.228 0.228 0.723" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.158 0.158 0.723" rgba="0.8518 0.7619 0.7249 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.158 0.158 0.723" rgba="0.8518 0.7619 0.7249 1"/>
    </body>
    <body name="ent16" mocap="true" pos="5.1472 5.95 0.565" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.161 0.138 0.115" rgba="0.8082 0.5982 0.3947 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.161 0.138 0.115" rgba="0.8082 0.5982 0.3947 1"/>
    </body>
    <body name="ent17" mocap="true" pos="5.277 2.303 0.562" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0235 0.0855 0.012" rgba="0.166 0.1121 0.1074 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0235 0.0855 0.012" rgba="0.166 0.1121 0.1074 1"/>
    </body>
    <body name="ent18" mocap="true" pos="5.277 2.0717 0.5595" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0335 0.019 0.0095" rgba="0.8145 0.7724 0.3515 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0335 0.019 0.0095" rgba="0.8145 0.7724 0.3515 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.257 6.786 0.605" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0415 0.027 0.005" rgba="0.1271 0.497 0.8768 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0415 0.027 0.005" rgba="0.1271 0.497 0.8768 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.971 1.552 0.5855" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0675 0.0675 0.1355" rgba="0.2985 0.6305 0.6111 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0675 0.0675 0.1355" rgba="0.2985 0.6305 0.6111 1"/>
    </body>
    <body name="ent21" mocap="true" pos="1.3 1.848 0.484" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.088 0.088 0.034" rgba="0.2901 0.4651 0.8135 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.088 0.088 0.034" rgba="0.2901 0.4651 0.8135 1"/>
    </body>
    <body name="ent22" mocap="true" pos="5.277 2.997 0.558" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.026 0.026 0.008" rgba="0.7723 0.5252 0.1204 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.026 0.026 0.008" rgba="0.7723 0.5252 0.1204 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.257 6.9287 0.65" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.1 0.06 0.05" rgba="0.6092 0.8039 0.803 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.1 0.06 0.05" rgba="0.6092 0.8039 0.803 1"/>
    </body>
    <body name="ent24" mocap="true" pos="5.277 2.5343 0.571" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.1145 0.0835 0.021" rgba="0.5645 0.1717 0.224 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.1145 0.0835 0.021" rgba="0.5645 0.1717 0.224 1"/>
    </body>
    <body name="ent25" mocap="true" pos="1.3 1.552 0.47" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.1115 0.081 0.02" rgba="0.5445 0.1271 0.324 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.1115 0.081 0.02" rgba="0.5445 0.1271 0.324 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.043 6.786 0.6525" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.105 0.063 0.0525" rgba="0.5404 0.7214 0.8162 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.105 0.063 0.0525" rgba="0.5404 0.7214 0.8162 1"/>
    </body>
    <body name="ent27" mocap="true" pos="3.043 6.6433 0.6495" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.0995 0.0595 0.0495" rgba="0.6557 0.6701 0.9033 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.0995 0.0595 0.0495" rgba="0.6557 0.6701 0.9033 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0 0 -50" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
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
    <text name="lacma.seed" data="20"/>
    <text name="lacma.size" data="5.5 7"/>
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
    <text name="lacma.ent16" data="Box on=ent00 spot=3"/>
    <text name="lacma.ent17" data="RemoteControl on=ent01 spot=2"/>
    <text name="lacma.ent18" data="KeyChain on=ent01 spot=4"/>
    <text name="lacma.ent19" data="CreditCard on=ent03 spot=2"/>
    <text name="lacma.ent20" data="Vase on=ent02 spot=4"/>
    <text name="lacma.ent21" data="Bowl on=ent02 spot=0"/>
    <text name="lacma.ent22" data="Watch on=ent01 spot=3"/>
    <text name="lacma.ent23" data="TissueBox on=ent03 spot=4"/>
    <text name="lacma.ent24" data="Book on=ent01 spot=0"/>
    <text name="lacma.ent25" data="Book on=ent02 spot=3"/>
    <text name="lacma.ent26" data="TissueBox on=ent03 spot=3"/>
    <text name="lacma.ent27" data="TissueBox on=ent03 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.25 4 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
