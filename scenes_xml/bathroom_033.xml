<mujoco model="bathroom_033">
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
    <light name="sun" directional="true" pos="1.875 1.625 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.875 1.625 0" size="0 0 0.05" rgba="0.8536 0.8122 0.7715 1"/>
    <geom name="wall_s" type="box" pos="1.875 -0.05 1.3" size="1.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8834 0.7826 0.841 1"/>
    <geom name="wall_n" type="box" pos="1.875 3.3 1.3" size="1.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8834 0.7826 0.841 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.625 1.3" size="0.05 1.625 1.3" contype="0" conaffinity="1" rgba="0.8834 0.7826 0.841 1"/>
    <geom name="wall_e" type="box" pos="3.8 1.625 1.3" size="0.05 1.625 1.3" contype="0" conaffinity="1" rgba="0.8834 0.7826 0.841 1"/>
    <geom name="ceiling" type="box" pos="1.875 1.625 2.65" size="1.975 1.725 0.05" group="1" rgba="0.9275 0.8218 0.8831 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.3545 0.3 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1527 0.2955 0.21" rgba="0.98 0.9084 0.9517 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.2955 0.375" size="0.2545 0.1 0.375" rgba="0.784 0.7267 0.7613 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.2545 0.3955 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="3.44 2 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.45 0.31 0.4" rgba="0.8633 0.9138 0.8535 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.25 0.46" size="0.45 0.06 0.46" rgba="0.6907 0.7311 0.6828 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.45 0.31 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.25 0.4475 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.8955 0.4475 0.075" rgba="0.98 0.9741 0.9229 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.3975 0.275" size="0.8955 0.05 0.275" rgba="0.784 0.7793 0.7383 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.8955 0.4475 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="1.25 2.905 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.0895 0.345 0.44" rgba="0.822 0.7308 0.6579 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.0895 0.345 0.02" rgba="0.6576 0.5847 0.5264 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.0895 0.345 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.7 0.2 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.2 0.2 0.26" rgba="0.2428 0.3465 0.3458 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.18 0.18 0.015" rgba="0.1942 0.2772 0.2766 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.2 0.2 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.06 0.75 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 -0.04 0.85" size="0.2 0.02 0.25" rgba="0.7738 0.7634 0.7707 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.2 0.06 0.02" rgba="0.619 0.6107 0.6165 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.2 0.06 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3.487 1.05 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.248 0.425" size="0.316 0.015 0.425" rgba="0.6178 0.5668 0.4212 1"/>
      <geom name="ent10_left" type="box" pos="-0.301 0 0.425" size="0.015 0.263 0.425" rgba="0.6178 0.5668 0.4212 1"/>
      <geom name="ent10_right" type="box" pos="0.301 0 0.425" size="0.015 0.263 0.425" rgba="0.6178 0.5668 0.4212 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.286 0.233 0.015" rgba="0.6178 0.5668 0.4212 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.286 0.233 0.015" rgba="0.6178 0.5668 0.4212 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.316 0.263 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.316 0.263 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.58" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.316 0.015 0.425" size="0.316 0.015 0.425" rgba="0.5251 0.4818 0.358 1" mass="1"/>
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
    <body name="ent13" pos="2.75 2.977 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.258 0.35" size="0.3005 0.015 0.35" rgba="0.5247 0.4961 0.3564 1"/>
      <geom name="ent13_left" type="box" pos="-0.2855 0 0.35" size="0.015 0.273 0.35" rgba="0.5247 0.4961 0.3564 1"/>
      <geom name="ent13_right" type="box" pos="0.2855 0 0.35" size="0.015 0.273 0.35" rgba="0.5247 0.4961 0.3564 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2705 0.243 0.015" rgba="0.5247 0.4961 0.3564 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2705 0.243 0.015" rgba="0.5247 0.4961 0.3564 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.3005 0.273 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.288 0.35" size="0.3005 0.015 0.35" rgba="0.446 0.4217 0.3029 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2405 0.243 0.015" rgba="0.3673 0.3473 0.2495 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="3.255 2.3 0.958" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.042 0.1055 0.158" rgba="0.6756 0.773 0.8141 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.042 0.1055 0.158" rgba="0.6756 0.773 0.8141 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.505 2.3 0.8155" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.046 0.031 0.0155" rgba="0.9138 0.7452 0.8402 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.046 0.031 0.0155" rgba="0.9138 0.7452 0.8402 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.4316 2.905 0.9305" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.134 0.134 0.0105" rgba="0.4806 0.3481 0.5772 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.134 0.134 0.0105" rgba="0.4806 0.3481 0.5772 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.0575 0.2236 0.48" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.06 0.06 0.06" rgba="0.9337 0.8964 0.9543 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.06 0.06 0.06" rgba="0.9337 0.8964 0.9543 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.0575 0.3764 0.5495" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.0415 0.0415 0.1295" rgba="0.1417 0.4248 0.9039 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.0415 0.0415 0.1295" rgba="0.1417 0.4248 0.9039 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.06 0.7167 1.252" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.1365 0.0225 0.182" rgba="0.2489 0.5801 0.9033 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.1365 0.0225 0.182" rgba="0.2489 0.5801 0.9033 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.3421 2.905 0.9755" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0555 0.0555 0.0555" rgba="0.9618 0.9468 0.9721 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0555 0.0555 0.0555" rgba="0.9618 0.9468 0.9721 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.7053 2.905 0.9905" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0355 0.0355 0.0705" rgba="0.98 0.9572 0.6841 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0355 0.0355 0.0705" rgba="0.98 0.9572 0.6841 1"/>
    </body>
    <body name="ent23" mocap="true" pos="1.0684 2.905 1.041" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0385 0.0385 0.121" rgba="0.1733 0.4818 0.9371 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0385 0.0385 0.121" rgba="0.1733 0.4818 0.9371 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.7947 2.905 0.972" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.052 0.052 0.052" rgba="0.9762 0.98 0.98 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.052 0.052 0.052" rgba="0.9762 0.98 0.98 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.1579 2.905 0.939" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0475 0.0335 0.019" rgba="0.934 0.7899 0.1316 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0475 0.0335 0.019" rgba="0.934 0.7899 0.1316 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.505 2 0.8185" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.047 0.033 0.0185" rgba="0.98 0.7785 0.2419 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.047 0.033 0.0185" rgba="0.98 0.7785 0.2419 1"/>
    </body>
    <body name="ent27" mocap="true" pos="3.255 1.7 0.815" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.045 0.03 0.015" rgba="0.9717 0.7643 0.7464 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.045 0.03 0.015" rgba="0.9717 0.7643 0.7464 1"/>
    </body>
    <body name="ent28" mocap="true" pos="1.847 0.6963 0.22" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.035 0.035 0.07" rgba="0.9158 0.9106 0.7377 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.035 0.035 0.07" rgba="0.9158 0.9106 0.7377 1"/>
    </body>
    <body name="ent29" mocap="true" pos="3.2545 0.2236 0.582" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0645 0.0645 0.162" rgba="0.2057 0.5726 0.294 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0645 0.0645 0.162" rgba="0.2057 0.5726 0.294 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.4515 0.2236 0.4735" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.0535 0.0535 0.0535" rgba="0.98 0.98 0.98 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.0535 0.0535 0.0535" rgba="0.98 0.98 0.98 1"/>
    </body>
    <body name="ent31" mocap="true" pos="1.25 0.6963 0.1595" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.118 0.118 0.0095" rgba="0.6249 0.3398 0.5992 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.118 0.118 0.0095" rgba="0.6249 0.3398 0.5992 1"/>
    </body>
    <body name="ent32" mocap="true" pos="3.4515 0.3764 0.513" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.0365 0.0365 0.093" rgba="0.4491 0.7138 0.3817 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.0365 0.0365 0.093" rgba="0.4491 0.7138 0.3817 1"/>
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
    <text name="lacma.seed" data="33"/>
    <text name="lacma.size" data="3.75 3.25"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=2"/>
    <text name="lacma.ent16" data="SoapBar on=ent01 spot=5"/>
    <text name="lacma.ent17" data="Cloth on=ent03 spot=0"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent00 spot=0"/>
    <text name="lacma.ent19" data="SprayBottle on=ent00 spot=1"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=1"/>
    <text name="lacma.ent21" data="ToiletPaper on=ent03 spot=5"/>
    <text name="lacma.ent22" data="Candle on=ent03 spot=3"/>
    <text name="lacma.ent23" data="SprayBottle on=ent03 spot=1"/>
    <text name="lacma.ent24" data="ToiletPaper on=ent03 spot=2"/>
    <text name="lacma.ent25" data="DishSponge on=ent03 spot=4"/>
    <text name="lacma.ent26" data="DishSponge on=ent01 spot=3"/>
    <text name="lacma.ent27" data="SoapBar on=ent01 spot=1"/>
    <text name="lacma.ent28" data="Candle on=ent02 spot=2"/>
    <text name="lacma.ent29" data="ScrubBrush on=ent00 spot=2"/>
    <text name="lacma.ent30" data="ToiletPaper on=ent00 spot=4"/>
    <text name="lacma.ent31" data="Cloth on=ent02 spot=0"/>
    <text name="lacma.ent32" data="SoapBottle on=ent00 spot=5"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2 1.25 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
