<mujoco model="bathroom_008">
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
    <light name="sun" directional="true" pos="2 1.75 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2 1.75 0" size="0 0 0.05" rgba="0.8496 0.8398 0.7776 1"/>
    <geom name="wall_s" type="box" pos="2 -0.05 1.3" size="2.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.9101 0.8993 0.8314 1"/>
    <geom name="wall_n" type="box" pos="2 3.55 1.3" size="2.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.9101 0.8993 0.8314 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.75 1.3" size="0.05 1.75 1.3" contype="0" conaffinity="1" rgba="0.9101 0.8993 0.8314 1"/>
    <geom name="wall_e" type="box" pos="4.05 1.75 1.3" size="0.05 1.75 1.3" contype="0" conaffinity="1" rgba="0.9101 0.8993 0.8314 1"/>
    <geom name="ceiling" type="box" pos="2 1.75 2.65" size="2.1 1.85 0.05" group="1" rgba="0.9556 0.9443 0.8729 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.354 0.4 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1365 0.254 0.21" rgba="0.98 0.9374 0.8976 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.254 0.375" size="0.2275 0.1 0.375" rgba="0.784 0.75 0.718 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.2275 0.354 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.2885 2.95 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.419 0.2885 0.4" rgba="0.8791 0.9362 0.8723 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2285 0.46" size="0.419 0.06 0.46" rgba="0.7033 0.749 0.6978 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.419 0.2885 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3.5745 2.1 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.851 0.4255 0.075" rgba="0.98 0.9641 0.98 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.3755 0.275" size="0.851 0.05 0.275" rgba="0.784 0.7712 0.784 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.851 0.4255 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.312 1.7 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.693 0.312 0.44" rgba="0.848 0.7451 0.7142 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.693 0.312 0.02" rgba="0.6784 0.5961 0.5714 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.693 0.312 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.55 3.3405 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1595 0.1595 0.26" rgba="0.2733 0.4061 0.2946 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1436 0.1436 0.015" rgba="0.2186 0.3249 0.2357 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1595 0.1595 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="2.85 0.0635 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 -0.0435 0.85" size="0.2115 0.02 0.25" rgba="0.7157 0.6367 0.663 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.2115 0.0635 0.02" rgba="0.5726 0.5094 0.5304 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.2115 0.0635 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="2.75 3.234 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.251 0.425" size="0.319 0.015 0.425" rgba="0.6809 0.4973 0.439 1"/>
      <geom name="ent10_left" type="box" pos="-0.304 0 0.425" size="0.015 0.266 0.425" rgba="0.6809 0.4973 0.439 1"/>
      <geom name="ent10_right" type="box" pos="0.304 0 0.425" size="0.015 0.266 0.425" rgba="0.6809 0.4973 0.439 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.289 0.236 0.015" rgba="0.6809 0.4973 0.439 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.289 0.236 0.015" rgba="0.6809 0.4973 0.439 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.319 0.266 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.319 0.266 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.63" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.319 0.015 0.425" size="0.319 0.015 0.425" rgba="0.5788 0.4227 0.3732 1" mass="1"/>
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
    <body name="ent13" pos="2.1 0.258 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.243 0.35" size="0.284 0.015 0.35" rgba="0.5971 0.4917 0.2476 1"/>
      <geom name="ent13_left" type="box" pos="-0.269 0 0.35" size="0.015 0.258 0.35" rgba="0.5971 0.4917 0.2476 1"/>
      <geom name="ent13_right" type="box" pos="0.269 0 0.35" size="0.015 0.258 0.35" rgba="0.5971 0.4917 0.2476 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.254 0.228 0.015" rgba="0.5971 0.4917 0.2476 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.254 0.228 0.015" rgba="0.5971 0.4917 0.2476 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.284 0.258 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.273 0.35" size="0.284 0.015 0.35" rgba="0.5076 0.418 0.2104 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.224 0.228 0.015" rgba="0.418 0.3442 0.1733 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.2343 3.2293 0.9375" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0365 0.0915 0.1375" rgba="0.7135 0.7894 0.7296 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0365 0.0915 0.1375" rgba="0.7135 0.7894 0.7296 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.6233 0.4683 0.4355" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.0465 0.031 0.0155" rgba="0.9499 0.7382 0.8421 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.0465 0.031 0.0155" rgba="0.9499 0.7382 0.8421 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.468 1.7 0.9295" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.1165 0.1165 0.0095" rgba="0.5256 0.267 0.6268 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.1165 0.1165 0.0095" rgba="0.5256 0.267 0.6268 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.156 2.162 0.9765" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.0565 0.0565 0.0565" rgba="0.9642 0.98 0.98 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.0565 0.0565 0.0565" rgba="0.9642 0.98 0.98 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.454 0.3317 0.5535" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.043 0.043 0.1335" rgba="0.2546 0.4828 0.8541 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.043 0.043 0.1335" rgba="0.2546 0.4828 0.8541 1"/>
    </body>
    <body name="ent20" mocap="true" pos="2.8853 0.0635 1.2545" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.1385 0.023 0.1845" rgba="0.366 0.6362 0.8096 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.1385 0.023 0.1845" rgba="0.366 0.6362 0.8096 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.7122 2.6673 0.367" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0725 0.0725 0.217" rgba="0.5294 0.2529 0.0881 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0725 0.0725 0.217" rgba="0.5294 0.2529 0.0881 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.156 1.238 0.967" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0945 0.0565 0.047" rgba="0.6292 0.8208 0.8413 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0945 0.0565 0.047" rgba="0.6292 0.8208 0.8413 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.3368 2.6673 0.166" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.0485 0.0325 0.016" rgba="0.98 0.6202 0.8734 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.0485 0.0325 0.016" rgba="0.98 0.6202 0.8734 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.468 2.162 0.939" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0475 0.033 0.019" rgba="0.98 0.7912 0.1379 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0475 0.033 0.019" rgba="0.98 0.7912 0.1379 1"/>
    </body>
    <body name="ent25" mocap="true" pos="3.3368 2.1 0.165" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0445 0.0295 0.015" rgba="0.98 0.7187 0.7548 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0445 0.0295 0.015" rgba="0.98 0.7187 0.7548 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.3368 1.5327 0.3925" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.081 0.081 0.2425" rgba="0.5505 0.2419 0.1035 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.081 0.081 0.2425" rgba="0.5505 0.2419 0.1035 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.468 1.238 0.966" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.092 0.055 0.046" rgba="0.5287 0.7395 0.8956 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.092 0.055 0.046" rgba="0.5287 0.7395 0.8956 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.156 1.7 0.9305" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.131 0.131 0.0105" rgba="0.4847 0.2259 0.5325 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.131 0.131 0.0105" rgba="0.4847 0.2259 0.5325 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.2847 0.4683 0.5035" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.0325 0.0325 0.0835" rgba="0.3498 0.6271 0.3832 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.0325 0.0325 0.0835" rgba="0.3498 0.6271 0.3832 1"/>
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
    <text name="lacma.room_type" data="bathroom"/>
    <text name="lacma.seed" data="8"/>
    <text name="lacma.size" data="4 3.5"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=4"/>
    <text name="lacma.ent16" data="SoapBar on=ent00 spot=0"/>
    <text name="lacma.ent17" data="Cloth on=ent03 spot=0"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent03 spot=4"/>
    <text name="lacma.ent19" data="SprayBottle on=ent00 spot=3"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=1"/>
    <text name="lacma.ent21" data="Plunger on=ent02 spot=5"/>
    <text name="lacma.ent22" data="TissueBox on=ent03 spot=5"/>
    <text name="lacma.ent23" data="SoapBar on=ent02 spot=2"/>
    <text name="lacma.ent24" data="DishSponge on=ent03 spot=1"/>
    <text name="lacma.ent25" data="SoapBar on=ent02 spot=0"/>
    <text name="lacma.ent26" data="Plunger on=ent02 spot=1"/>
    <text name="lacma.ent27" data="TissueBox on=ent03 spot=2"/>
    <text name="lacma.ent28" data="Cloth on=ent03 spot=3"/>
    <text name="lacma.ent29" data="SoapBottle on=ent00 spot=4"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1 1.25 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
