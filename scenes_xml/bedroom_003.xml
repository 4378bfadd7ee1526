<mujoco model="bedroom_003">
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
    <light name="sun" directional="true" pos="2 2.25 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2 2.25 0" size="0 0 0.05" rgba="0.6064 0.4753 0.3201 1"/>
    <geom name="wall_s" type="box" pos="2 -0.05 1.3" size="2.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.9199 0.8031 0.8402 1"/>
    <geom name="wall_n" type="box" pos="2 4.55 1.3" size="2.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.9199 0.8031 0.8402 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.25 1.3" size="0.05 2.25 1.3" contype="0" conaffinity="1" rgba="0.9199 0.8031 0.8402 1"/>
    <geom name="wall_e" type="box" pos="4.05 2.25 1.3" size="0.05 2.25 1.3" contype="0" conaffinity="1" rgba="0.9199 0.8031 0.8402 1"/>
    <geom name="ceiling" type="box" pos="2 2.25 2.65" size="2.1 2.35 0.05" group="1" rgba="0.9659 0.8433 0.8822 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.9705 2.2 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.7765 0.9205 0.3" rgba="0.9182 0.8083 0.9203 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.9205 0.5" size="0.7765 0.05 0.5" rgba="0.7345 0.6466 0.7362 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.7765 0.9705 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="3.2 4.2195 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.5615 0.2805 0.025" rgba="0.489 0.3525 0.1834 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.3369 0.1683 0.35" rgba="0.3912 0.282 0.1467 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.5615 0.2805 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3.746 2.05 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.5595 0.254 0.43" rgba="0.3542 0.3546 0.2147 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.5595 0.254 0.02" rgba="0.2833 0.2837 0.1717 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.5595 0.254 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.2585 3.9 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2585 0.2585 0.025" rgba="0.5311 0.4166 0.3556 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1551 0.1551 0.275" rgba="0.4249 0.3333 0.2845 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2585 0.2585 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.5 0.186 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.186 0.186 0.26" rgba="0.3095 0.4002 0.2379 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1674 0.1674 0.015" rgba="0.2476 0.3201 0.1904 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.186 0.186 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="1.75 4.0965 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0.1 0.225" size="0.4035 0.3035 0.225" rgba="0.6329 0.3715 0.2904 1"/>
      <geom name="ent05_v1" type="box" pos="0 -0.3035 0.4" size="0.4035 0.1 0.4" rgba="0.5063 0.2972 0.2323 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.4" size="0.4035 0.4035 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3.7605 0.9 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.2245 0.275" size="0.2395 0.015 0.275" rgba="0.3312 0.2836 0.3548 1"/>
      <geom name="ent10_left" type="box" pos="-0.2245 0 0.275" size="0.015 0.2395 0.275" rgba="0.3312 0.2836 0.3548 1"/>
      <geom name="ent10_right" type="box" pos="0.2245 0 0.275" size="0.015 0.2395 0.275" rgba="0.3312 0.2836 0.3548 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.535" size="0.2095 0.2095 0.015" rgba="0.3312 0.2836 0.3548 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2095 0.2095 0.015" rgba="0.3312 0.2836 0.3548 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.275" size="0.2395 0.2395 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2395 0.2395 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.5" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2395 0.015 0.275" size="0.2395 0.015 0.275" rgba="0.2815 0.241 0.3016 1" mass="1"/>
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
    <body name="ent13" pos="3.7235 3.05 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2615 0.35" size="0.304 0.015 0.35" rgba="0.5155 0.4093 0.3194 1"/>
      <geom name="ent13_left" type="box" pos="-0.289 0 0.35" size="0.015 0.2765 0.35" rgba="0.5155 0.4093 0.3194 1"/>
      <geom name="ent13_right" type="box" pos="0.289 0 0.35" size="0.015 0.2765 0.35" rgba="0.5155 0.4093 0.3194 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.274 0.2465 0.015" rgba="0.5155 0.4093 0.3194 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.274 0.2465 0.015" rgba="0.5155 0.4093 0.3194 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.304 0.2765 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2915 0.35" size="0.304 0.015 0.35" rgba="0.4381 0.3479 0.2715 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.244 0.2465 0.015" rgba="0.3608 0.2865 0.2236 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="0.75 0.237 0" euler="0 0 0">
      <geom name="ent14_back" type="box" pos="0 -0.222 0.35" size="0.2605 0.015 0.35" rgba="0.5002 0.499 0.2341 1"/>
      <geom name="ent14_left" type="box" pos="-0.2455 0 0.35" size="0.015 0.237 0.35" rgba="0.5002 0.499 0.2341 1"/>
      <geom name="ent14_right" type="box" pos="0.2455 0 0.35" size="0.015 0.237 0.35" rgba="0.5002 0.499 0.2341 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.2305 0.207 0.015" rgba="0.5002 0.499 0.2341 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.2305 0.207 0.015" rgba="0.5002 0.499 0.2341 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.2605 0.237 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.252 0.35" size="0.2605 0.015 0.35" rgba="0.4251 0.4242 0.199 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.2005 0.207 0.015" rgba="0.3501 0.3493 0.1639 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="3.619 2.05 1.112" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1035 0.1035 0.212" rgba="0.8999 0.7785 0.557 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1035 0.1035 0.212" rgba="0.8999 0.7785 0.557 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.5743 4.3597 0.7685" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.103 0.075 0.0185" rgba="0.5245 0.1418 0.3221 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.103 0.075 0.0185" rgba="0.5245 0.1418 0.3221 1"/>
    </body>
    <body name="ent17" mocap="true" pos="3.5743 4.0793 0.757" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0375 0.07 0.007" rgba="0.0441 0.132 0.0945 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0375 0.07 0.007" rgba="0.0441 0.132 0.0945 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.2 4.3597 0.8085" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0535 0.0535 0.0585" rgba="0.834 0.8862 0.8488 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0535 0.0535 0.0585" rgba="0.834 0.8862 0.8488 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.873 2.05 0.95" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.06 0.035 0.05" rgba="0.8513 0.3153 0.2206 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.06 0.035 0.05" rgba="0.8513 0.3153 0.2206 1"/>
    </body>
    <body name="ent20" mocap="true" pos="2.8257 4.0793 0.7545" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.0805 0.0045 0.0045" rgba="0.8741 0.8275 0.0687 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.0805 0.0045 0.0045" rgba="0.8741 0.8275 0.0687 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.6498 0.099 0.0955" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0655 0.0655 0.0055" rgba="0.8178 0.7916 0.9416 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0655 0.0655 0.0055" rgba="0.8178 0.7916 0.9416 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.873 1.677 0.9455" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.055 0.032 0.0455" rgba="0.8296 0.2416 0.2091 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.055 0.032 0.0455" rgba="0.8296 0.2416 0.2091 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.8257 4.3597 0.7655" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.178 0.1255 0.0155" rgba="0.4178 0.3451 0.403 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.178 0.1255 0.0155" rgba="0.4178 0.3451 0.403 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.8502 0.375 0.0955" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0635 0.0635 0.0055" rgba="0.818 0.8393 0.9479 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0635 0.0635 0.0055" rgba="0.818 0.8393 0.9479 1"/>
    </body>
    <body name="ent25" mocap="true" pos="3.619 2.423 0.908" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0265 0.0265 0.008" rgba="0.6927 0.5425 0.2312 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0265 0.0265 0.008" rgba="0.6927 0.5425 0.2312 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.2585 4.0293 0.6045" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.0785 0.0045 0.0045" rgba="0.8844 0.8737 0.1379 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.0785 0.0045 0.0045" rgba="0.8844 0.8737 0.1379 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.4308 4.0293 0.653" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.1065 0.064 0.053" rgba="0.6203 0.7015 0.8003 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.1065 0.064 0.053" rgba="0.6203 0.7015 0.8003 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.4068 1.8118 0.6205" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.114 0.083 0.0205" rgba="0.6304 0.1817 0.2343 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.114 0.083 0.0205" rgba="0.6304 0.1817 0.2343 1"/>
    </body>
    <body name="ent29" mocap="true" pos="1.0205 1.8118 0.6095" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.034 0.0195 0.0095" rgba="0.7905 0.671 0.2874 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.034 0.0195 0.0095" rgba="0.7905 0.671 0.2874 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.873 2.423 0.9495" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0595 0.0345 0.0495" rgba="0.7801 0.2224 0.197 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0595 0.0345 0.0495" rgba="0.7801 0.2224 0.197 1"/>
    </body>
    <body name="ent31" mocap="true" pos="3.2 4.0793 0.787" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.095 0.095 0.037" rgba="0.2825 0.5137 0.8449 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.095 0.095 0.037" rgba="0.2825 0.5137 0.8449 1"/>
    </body>
    <body name="ent32" mocap="true" pos="1.6342 1.8118 0.614" euler="0 0 -1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.1605 0.1135 0.014" rgba="0.2809 0.3967 0.4146 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.1605 0.1135 0.014" rgba="0.2809 0.3967 0.4146 1"/>
    </body>
    <body name="ent33" mocap="true" pos="0.4308 3.7707 0.6045" euler="0 0 -1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.0775 0.0045 0.0045" rgba="0.905 0.8192 0.0607 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.0775 0.0045 0.0045" rgba="0.905 0.8192 0.0607 1"/>
    </body>
    <body name="ent34" mocap="true" pos="0.4068 2.5882 0.6645" euler="0 0 -1.5708">
      <geom name="ent34_box" type="box" pos="0 0 -50" size="0.2415 0.1875 0.0645" rgba="0.8533 0.7907 0.5765 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 0" size="0.2415 0.1875 0.0645" rgba="0.8533 0.7907 0.5765 1"/>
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
    <text name="lacma.seed" data="3"/>
    <text name="lacma.size" data="4 4.5"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="ArmChair"/>
    <text name="lacma.ent10" data="Safe"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent02 spot=0"/>
    <text name="lacma.ent16" data="Book on=ent01 spot=4"/>
    <text name="lacma.ent17" data="CellPhone on=ent01 spot=1"/>
    <text name="lacma.ent18" data="Mug on=ent01 spot=3"/>
    <text name="lacma.ent19" data="AlarmClock on=ent02 spot=3"/>
    <text name="lacma.ent20" data="Pencil on=ent01 spot=2"/>
    <text name="lacma.ent21" data="CD on=ent14 spot=4"/>
    <text name="lacma.ent22" data="AlarmClock on=ent02 spot=4"/>
    <text name="lacma.ent23" data="Laptop on=ent01 spot=5"/>
    <text name="lacma.ent24" data="CD on=ent14 spot=1"/>
    <text name="lacma.ent25" data="Watch on=ent02 spot=2"/>
    <text name="lacma.ent26" data="Pencil on=ent03 spot=2"/>
    <text name="lacma.ent27" data="TissueBox on=ent03 spot=0"/>
    <text name="lacma.ent28" data="Book on=ent00 spot=5"/>
    <text name="lacma.ent29" data="KeyChain on=ent00 spot=3"/>
    <text name="lacma.ent30" data="AlarmClock on=ent02 spot=5"/>
    <text name="lacma.ent31" data="Bowl on=ent01 spot=0"/>
    <text name="lacma.ent32" data="Laptop on=ent00 spot=1"/>
    <text name="lacma.ent33" data="Pencil on=ent03 spot=1"/>
    <text name="lacma.ent34" data="Pillow on=ent00 spot=4"/>
  </custom>
  <keyframe>
    <key name="start" qpos="0.75 3.75 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
