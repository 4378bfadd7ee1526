<mujoco model="bedroom_040">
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
    <light name="sun" directional="true" pos="2 2.125 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2 2.125 0" size="0 0 0.05" rgba="0.5515 0.4217 0.316 1"/>
    <geom name="wall_s" type="box" pos="2 -0.05 1.3" size="2.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.9091 0.8803 0.7458 1"/>
    <geom name="wall_n" type="box" pos="2 4.3 1.3" size="2.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.9091 0.8803 0.7458 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.125 1.3" size="0.05 2.125 1.3" contype="0" conaffinity="1" rgba="0.9091 0.8803 0.7458 1"/>
    <geom name="wall_e" type="box" pos="4.05 2.125 1.3" size="0.05 2.125 1.3" contype="0" conaffinity="1" rgba="0.9091 0.8803 0.7458 1"/>
    <geom name="ceiling" type="box" pos="2 2.125 2.65" size="2.1 2.225 0.05" group="1" rgba="0.9546 0.9243 0.7831 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="1.0825 1 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.866 1.0325 0.3" rgba="0.7844 0.7948 0.8884 1"/>
      <geom name="ent00_v1" type="box" pos="0 -1.0325 0.5" size="0.866 0.05 0.5" rgba="0.6275 0.6358 0.7108 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.866 1.0825 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="3.3 0.2765 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.553 0.2765 0.025" rgba="0.4601 0.3269 0.244 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.3318 0.1659 0.35" rgba="0.3681 0.2615 0.1952 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.553 0.2765 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.25 4.026 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.493 0.224 0.43" rgba="0.3731 0.3475 0.158 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.493 0.224 0.02" rgba="0.2985 0.278 0.1264 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.493 0.224 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="3.787 2.5 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.213 0.213 0.025" rgba="0.5294 0.5029 0.368 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1278 0.1278 0.275" rgba="0.4235 0.4024 0.2944 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.213 0.213 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.172 3 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.172 0.172 0.26" rgba="0.2254 0.2996 0.2307 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1548 0.1548 0.015" rgba="0.1803 0.2397 0.1846 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.172 0.172 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.404 2.35 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 0.1 0.225" size="0.404 0.304 0.225" rgba="0.664 0.323 0.2595 1"/>
      <geom name="ent05_v1" type="box" pos="0 -0.304 0.4" size="0.404 0.1 0.4" rgba="0.5312 0.2584 0.2076 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.4" size="0.404 0.404 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="3.716 0.9 0" euler="0 0 1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.575" size="0.284 0.284 0.025" rgba="0.6459 0.4513 0.3429 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.275" size="0.1704 0.1704 0.275" rgba="0.5167 0.3611 0.2743 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.3" size="0.284 0.284 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="2.2 4.0105 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.2245 0.275" size="0.2395 0.015 0.275" rgba="0.3648 0.4134 0.3658 1"/>
      <geom name="ent10_left" type="box" pos="-0.2245 0 0.275" size="0.015 0.2395 0.275" rgba="0.3648 0.4134 0.3658 1"/>
      <geom name="ent10_right" type="box" pos="0.2245 0 0.275" size="0.015 0.2395 0.275" rgba="0.3648 0.4134 0.3658 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.535" size="0.2095 0.2095 0.015" rgba="0.3648 0.4134 0.3658 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2095 0.2095 0.015" rgba="0.3648 0.4134 0.3658 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.275" size="0.2395 0.2395 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2395 0.2395 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2395 0.015 0.275" size="0.2395 0.015 0.275" rgba="0.3101 0.3514 0.311 1"/>
      </body>
    </body>
    <body name="ent11" pos="0.223 3.6 0" euler="0 0 -1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.208 0.425" size="0.2675 0.015 0.425" rgba="0.611 0.5648 0.4207 1"/>
      <geom name="ent11_left" type="box" pos="-0.2525 0 0.425" size="0.015 0.223 0.425" rgba="0.611 0.5648 0.4207 1"/>
      <geom name="ent11_right" type="box" pos="0.2525 0 0.425" size="0.015 0.223 0.425" rgba="0.611 0.5648 0.4207 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.835" size="0.2375 0.193 0.015" rgba="0.611 0.5648 0.4207 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2375 0.193 0.015" rgba="0.611 0.5648 0.4207 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.425" size="0.2675 0.223 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2675 0.223 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2675 0.015 0.425" size="0.2675 0.015 0.425" rgba="0.5193 0.4801 0.3576 1"/>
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
    <body name="ent13" pos="3.769 1.75 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.216 0.35" size="0.254 0.015 0.35" rgba="0.5062 0.3827 0.2322 1"/>
      <geom name="ent13_left" type="box" pos="-0.239 0 0.35" size="0.015 0.231 0.35" rgba="0.5062 0.3827 0.2322 1"/>
      <geom name="ent13_right" type="box" pos="0.239 0 0.35" size="0.015 0.231 0.35" rgba="0.5062 0.3827 0.2322 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.224 0.201 0.015" rgba="0.5062 0.3827 0.2322 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.224 0.201 0.015" rgba="0.5062 0.3827 0.2322 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.254 0.231 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.246 0.35" size="0.254 0.015 0.35" rgba="0.4303 0.3253 0.1974 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.194 0.201 0.015" rgba="0.3543 0.2679 0.1626 1"/>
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
    <body name="ent15" mocap="true" pos="3.694 2.407 0.8375" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.116 0.116 0.2375" rgba="0.9653 0.8524 0.6172 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.116 0.116 0.2375" rgba="0.9653 0.8524 0.6172 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.995 0.254 0.619" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.105 0.076 0.019" rgba="0.6492 0.1994 0.2767 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.105 0.076 0.019" rgba="0.6492 0.1994 0.2767 1"/>
    </body>
    <body name="ent17" mocap="true" pos="3.88 0.736 0.607" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.038 0.071 0.007" rgba="0.0379 0.1774 0.0875 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.038 0.071 0.007" rgba="0.0379 0.1774 0.0875 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.694 2.593 0.6605" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.055 0.055 0.0605" rgba="0.8868 0.9043 0.7978 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.055 0.055 0.0605" rgba="0.8868 0.9043 0.7978 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.88 2.5 0.65" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.06 0.035 0.05" rgba="0.7582 0.3347 0.249 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.06 0.035 0.05" rgba="0.7582 0.3347 0.249 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.552 0.9 0.605" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.0835 0.005 0.005" rgba="0.98 0.8319 0.0312 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.0835 0.005 0.005" rgba="0.98 0.8319 0.0312 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.733 0.433 0.7555" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0655 0.0655 0.0055" rgba="0.8115 0.8534 0.825 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0655 0.0655 0.0055" rgba="0.8115 0.8534 0.825 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.22 2.35 0.515" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.244 0.19 0.065" rgba="0.8872 0.869 0.5589 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.244 0.19 0.065" rgba="0.8872 0.869 0.5589 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.17 0.254 0.608" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.043 0.0805 0.008" rgba="0.0273 0.1177 0.0762 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.043 0.0805 0.008" rgba="0.0273 0.1177 0.0762 1"/>
    </body>
    <body name="ent24" mocap="true" pos="3.88 0.9 0.721" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.058 0.058 0.121" rgba="0.745 0.7527 0.6376 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.058 0.058 0.121" rgba="0.745 0.7527 0.6376 1"/>
    </body>
    <body name="ent25" mocap="true" pos="3.552 1.064 0.733" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0665 0.0665 0.133" rgba="0.2417 0.5815 0.6664 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0665 0.0665 0.133" rgba="0.2417 0.5815 0.6664 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.877 3.922 1.03" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.182 0.156 0.13" rgba="0.7685 0.596 0.4609 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.182 0.156 0.13" rgba="0.7685 0.596 0.4609 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.17 1.746 0.605" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.0425 0.0275 0.005" rgba="0.1583 0.4365 0.7789 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.0425 0.0275 0.005" rgba="0.1583 0.4365 0.7789 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.867 0.433 0.8735" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.173 0.148 0.1235" rgba="0.755 0.6543 0.3413 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.173 0.148 0.1235" rgba="0.755 0.6543 0.3413 1"/>
    </body>
    <body name="ent29" mocap="true" pos="1.25 3.922 0.9455" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0915 0.055 0.0455" rgba="0.598 0.7571 0.9111 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0915 0.055 0.0455" rgba="0.598 0.7571 0.9111 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.3 0.12 0.7565" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.079 0.0065 0.0065" rgba="0.1308 0.1201 0.7447 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.079 0.0065 0.0065" rgba="0.1308 0.1201 0.7447 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.877 4.13 0.947" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.0935 0.056 0.047" rgba="0.6569 0.746 0.8726 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.0935 0.056 0.047" rgba="0.6569 0.746 0.8726 1"/>
    </body>
    <body name="ent32" mocap="true" pos="3.552 0.736 0.74" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.07 0.07 0.14" rgba="0.2434 0.5913 0.5849 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.07 0.07 0.14" rgba="0.2434 0.5913 0.5849 1"/>
    </body>
    <body name="ent33" mocap="true" pos="0.17 1 0.665" euler="0 0 -1.5708">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.2445 0.19 0.065" rgba="0.8485 0.8327 0.5397 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.2445 0.19 0.065" rgba="0.8485 0.8327 0.5397 1"/>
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
    <text name="lacma.room_type" data="bedroom"/>
    <text name="lacma.seed" data="40"/>
    <text name="lacma.size" data="4 4.25"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="ArmChair"/>
    <text name="lacma.ent06" data="SideTable"/>
    <text name="lacma.ent10" data="Safe"/>
    <text name="lacma.ent11" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent03 spot=1"/>
    <text name="lacma.ent16" data="Book on=ent00 spot=2"/>
    <text name="lacma.ent17" data="CellPhone on=ent06 spot=4"/>
    <text name="lacma.ent18" data="Mug on=ent03 spot=2"/>
    <text name="lacma.ent19" data="AlarmClock on=ent03 spot=3"/>
    <text name="lacma.ent20" data="Pencil on=ent06 spot=0"/>
    <text name="lacma.ent21" data="CD on=ent01 spot=2"/>
    <text name="lacma.ent22" data="Pillow on=ent05 spot=3"/>
    <text name="lacma.ent23" data="CellPhone on=ent00 spot=5"/>
    <text name="lacma.ent24" data="Statue on=ent06 spot=3"/>
    <text name="lacma.ent25" data="Vase on=ent06 spot=2"/>
    <text name="lacma.ent26" data="Box on=ent02 spot=2"/>
    <text name="lacma.ent27" data="CreditCard on=ent00 spot=4"/>
    <text name="lacma.ent28" data="Box on=ent01 spot=1"/>
    <text name="lacma.ent29" data="TissueBox on=ent02 spot=0"/>
    <text name="lacma.ent30" data="Pen on=ent01 spot=3"/>
    <text name="lacma.ent31" data="TissueBox on=ent02 spot=5"/>
    <text name="lacma.ent32" data="Vase on=ent06 spot=1"/>
    <text name="lacma.ent33" data="Pillow on=ent00 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.75 3.5 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
