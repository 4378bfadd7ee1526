<mujoco model="bathroom_013">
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
    <light name="sun" directional="true" pos="2 1.5 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2 1.5 0" size="0 0 0.05" rgba="0.7842 0.7935 0.8238 1"/>
    <geom name="wall_s" type="box" pos="2 -0.05 1.3" size="2.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8452 0.8643 0.8209 1"/>
    <geom name="wall_n" type="box" pos="2 3.05 1.3" size="2.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8452 0.8643 0.8209 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.5 1.3" size="0.05 1.5 1.3" contype="0" conaffinity="1" rgba="0.8452 0.8643 0.8209 1"/>
    <geom name="wall_e" type="box" pos="4.05 1.5 1.3" size="0.05 1.5 1.3" contype="0" conaffinity="1" rgba="0.8452 0.8643 0.8209 1"/>
    <geom name="ceiling" type="box" pos="2 1.5 2.65" size="2.1 1.6 0.05" group="1" rgba="0.8874 0.9075 0.8619 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="1.7 0.321 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1239 0.221 0.21" rgba="0.98 0.98 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.221 0.375" size="0.2065 0.1 0.375" rgba="0.784 0.784 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.2065 0.321 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="3.45 0.3285 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4765 0.3285 0.4" rgba="0.8769 0.8426 0.9316 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2685 0.46" size="0.4765 0.06 0.46" rgba="0.7015 0.6741 0.7453 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4765 0.3285 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.419 1.8 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.838 0.419 0.075" rgba="0.908 0.8957 0.9509 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.369 0.275" size="0.838 0.05 0.275" rgba="0.7264 0.7166 0.7607 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.838 0.419 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="3.7005 1.8 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.0535 0.2995 0.44" rgba="0.84 0.7627 0.7426 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.0535 0.2995 0.02" rgba="0.672 0.6102 0.5941 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.0535 0.2995 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.45 0.186 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.186 0.186 0.26" rgba="0.3793 0.3083 0.3313 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1674 0.1674 0.015" rgba="0.3034 0.2466 0.265 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.186 0.186 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="1.85 2.935 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 -0.045 0.85" size="0.2165 0.02 0.25" rgba="0.7195 0.6925 0.6838 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.2165 0.065 0.02" rgba="0.5756 0.554 0.5471 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.2165 0.065 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.45 0.232 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.217 0.425" size="0.2785 0.015 0.425" rgba="0.5914 0.464 0.3334 1"/>
      <geom name="ent10_left" type="box" pos="-0.2635 0 0.425" size="0.015 0.232 0.425" rgba="0.5914 0.464 0.3334 1"/>
      <geom name="ent10_right" type="box" pos="0.2635 0 0.425" size="0.015 0.232 0.425" rgba="0.5914 0.464 0.3334 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2485 0.202 0.015" rgba="0.5914 0.464 0.3334 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2485 0.202 0.015" rgba="0.5914 0.464 0.3334 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.2785 0.232 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2785 0.232 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2785 0.015 0.425" size="0.2785 0.015 0.425" rgba="0.5027 0.3944 0.2834 1"/>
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
    <body name="ent13" pos="2.95 2.757 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.228 0.35" size="0.267 0.015 0.35" rgba="0.6087 0.4513 0.2556 1"/>
      <geom name="ent13_left" type="box" pos="-0.252 0 0.35" size="0.015 0.243 0.35" rgba="0.6087 0.4513 0.2556 1"/>
      <geom name="ent13_right" type="box" pos="0.252 0 0.35" size="0.015 0.243 0.35" rgba="0.6087 0.4513 0.2556 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.237 0.213 0.015" rgba="0.6087 0.4513 0.2556 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.237 0.213 0.015" rgba="0.6087 0.4513 0.2556 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.267 0.243 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.258 0.35" size="0.267 0.015 0.35" rgba="0.5174 0.3836 0.2173 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.207 0.213 0.015" rgba="0.4261 0.3159 0.1789 1"/>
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
    <body name="ent15" mocap="true" pos="3.0935 0.12 0.9605" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.043 0.107 0.1605" rgba="0.7778 0.6871 0.8582 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.043 0.107 0.1605" rgba="0.7778 0.6871 0.8582 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.6261 0.492 0.4335" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.041 0.0275 0.0135" rgba="0.98 0.6393 0.8765 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.041 0.0275 0.0135" rgba="0.98 0.6393 0.8765 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.6261 0.15 0.43" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.125 0.125 0.01" rgba="0.4884 0.3115 0.6073 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.125 0.125 0.01" rgba="0.4884 0.3115 0.6073 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.88 1.8 0.9795" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.0595 0.0595 0.0595" rgba="0.98 0.9417 0.8915 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.0595 0.0595 0.0595" rgba="0.98 0.9417 0.8915 1"/>
    </body>
    <body name="ent19" mocap="true" pos="1.7 0.492 0.5535" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.0425 0.0425 0.1335" rgba="0.2329 0.4824 0.9532 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.0425 0.0425 0.1335" rgba="0.2329 0.4824 0.9532 1"/>
    </body>
    <body name="ent20" mocap="true" pos="1.85 2.95 1.2525" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.1365 0.023 0.1825" rgba="0.3619 0.6133 0.8508 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.1365 0.023 0.1825" rgba="0.3619 0.6133 0.8508 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.8065 0.12 0.8155" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.046 0.031 0.0155" rgba="0.88 0.6442 0.7865 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.046 0.031 0.0155" rgba="0.88 0.6442 0.7865 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.45 0.12 0.822" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.055 0.0385 0.022" rgba="0.98 0.82 0.1203 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.055 0.0385 0.022" rgba="0.98 0.82 0.1203 1"/>
    </body>
    <body name="ent23" mocap="true" pos="1.7 0.15 0.575" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.062 0.062 0.155" rgba="0.1916 0.5972 0.3355 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.062 0.062 0.155" rgba="0.1916 0.5972 0.3355 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.6835 2.92 1.2855" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.162 0.027 0.2155" rgba="0.2414 0.5916 0.77 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.162 0.027 0.2155" rgba="0.2414 0.5916 0.77 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.12 1.8 0.1665" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.049 0.0325 0.0165" rgba="0.9441 0.6852 0.7293 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.049 0.0325 0.0165" rgba="0.9441 0.6852 0.7293 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.718 1.8 0.3635" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.071 0.071 0.2135" rgba="0.4448 0.1903 0.1618 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.071 0.071 0.2135" rgba="0.4448 0.1903 0.1618 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.12 2.518 0.3825" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0775 0.0775 0.2325" rgba="0.5289 0.1286 0.1586 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0775 0.0775 0.2325" rgba="0.5289 0.1286 0.1586 1"/>
    </body>
    <body name="ent28" mocap="true" pos="3.521 2.7335 0.971" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.051 0.051 0.051" rgba="0.9527 0.957 0.98 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.051 0.051 0.051" rgba="0.9527 0.957 0.98 1"/>
    </body>
    <body name="ent29" mocap="true" pos="3.0935 0.537 0.818" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0455 0.032 0.018" rgba="0.98 0.9036 0.1775 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0455 0.032 0.018" rgba="0.98 0.9036 0.1775 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.88 0.8665 0.986" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.033 0.033 0.066" rgba="0.9719 0.9388 0.6747 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.033 0.033 0.066" rgba="0.9719 0.9388 0.6747 1"/>
    </body>
    <body name="ent31" mocap="true" pos="3.521 1.8 1.054" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.043 0.043 0.134" rgba="0.1524 0.4745 0.887 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.043 0.043 0.134" rgba="0.1524 0.4745 0.887 1"/>
    </body>
    <body name="ent32" mocap="true" pos="3.521 0.8665 0.9675" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.0955 0.0575 0.0475" rgba="0.6506 0.7284 0.8143 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.0955 0.0575 0.0475" rgba="0.6506 0.7284 0.8143 1"/>
    </body>
    <body name="ent33" mocap="true" pos="1.7739 0.15 0.436" euler="0 0 0">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.0485 0.0325 0.016" rgba="0.9446 0.6644 0.792 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.0485 0.0325 0.016" rgba="0.9446 0.6644 0.792 1"/>
    </body>
    <body name="ent34" mocap="true" pos="3.8065 0.537 0.814" euler="0 0 0">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.0425 0.0285 0.014" rgba="0.9691 0.6988 0.8717 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.0425 0.0285 0.014" rgba="0.9691 0.6988 0.8717 1"/>
    </body>
    <body name="ent35" mocap="true" pos="3.88 2.7335 0.9715" euler="0 0 1.5708">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.103 0.062 0.0515" rgba="0.6152 0.7872 0.9096 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.103 0.062 0.0515" rgba="0.6152 0.7872 0.9096 1"/>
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
    <text name="lacma.seed" data="13"/>
    <text name="lacma.size" data="4 3"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=4"/>
    <text name="lacma.ent16" data="SoapBar on=ent00 spot=1"/>
    <text name="lacma.ent17" data="Cloth on=ent00 spot=4"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent03 spot=3"/>
    <text name="lacma.ent19" data="SprayBottle on=ent00 spot=0"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=3"/>
    <text name="lacma.ent21" data="SoapBar on=ent01 spot=5"/>
    <text name="lacma.ent22" data="DishSponge on=ent01 spot=3"/>
    <text name="lacma.ent23" data="ScrubBrush on=ent00 spot=3"/>
    <text name="lacma.ent24" data="HandTowel on=ent05 spot=2"/>
    <text name="lacma.ent25" data="SoapBar on=ent02 spot=3"/>
    <text name="lacma.ent26" data="Plunger on=ent02 spot=0"/>
    <text name="lacma.ent27" data="Plunger on=ent02 spot=4"/>
    <text name="lacma.ent28" data="ToiletPaper on=ent03 spot=2"/>
    <text name="lacma.ent29" data="DishSponge on=ent01 spot=1"/>
    <text name="lacma.ent30" data="Candle on=ent03 spot=4"/>
    <text name="lacma.ent31" data="SprayBottle on=ent03 spot=0"/>
    <text name="lacma.ent32" data="TissueBox on=ent03 spot=1"/>
    <text name="lacma.ent33" data="SoapBar on=ent00 spot=5"/>
    <text name="lacma.ent34" data="SoapBar on=ent01 spot=2"/>
    <text name="lacma.ent35" data="TissueBox on=ent03 spot=5"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.5 1.75 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
