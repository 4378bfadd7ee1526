<mujoco model="living_room_033">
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
    <light name="sun" directional="true" pos="2.75 2.625 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.75 2.625 0" size="0 0 0.05" rgba="0.5869 0.4745 0.2457 1"/>
    <geom name="wall_s" type="box" pos="2.75 -0.05 1.3" size="2.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.9021 0.8566 0.8402 1"/>
    <geom name="wall_n" type="box" pos="2.75 5.3 1.3" size="2.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.9021 0.8566 0.8402 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.625 1.3" size="0.05 2.625 1.3" contype="0" conaffinity="1" rgba="0.9021 0.8566 0.8402 1"/>
    <geom name="wall_e" type="box" pos="5.55 2.625 1.3" size="0.05 2.625 1.3" contype="0" conaffinity="1" rgba="0.9021 0.8566 0.8402 1"/>
    <geom name="ceiling" type="box" pos="2.75 2.625 2.65" size="2.85 2.725 0.05" group="1" rgba="0.9472 0.8994 0.8822 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.445 3.75 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="0.989 0.345 0.225" rgba="0.3168 0.4087 0.5495 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.345 0.4" size="0.989 0.1 0.4" rgba="0.2535 0.327 0.4396 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="0.989 0.445 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="4.4 4.992 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.803 0.258 0.255" rgba="0.1843 0.2681 0.248 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.803 0.258 0.02" rgba="0.1475 0.2145 0.1984 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.803 0.258 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.95 1.45 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.4625 0.2775 0.025" rgba="0.5007 0.3305 0.1189 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.2775 0.1665 0.2" rgba="0.4005 0.2644 0.0951 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.4625 0.2775 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="5.2395 1.1 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2605 0.2605 0.025" rgba="0.6603 0.4859 0.2524 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1563 0.1563 0.275" rgba="0.5282 0.3888 0.2019 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2605 0.2605 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.1 0.175 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.4495 0.175 0.58" rgba="0.6629 0.484 0.3778 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.4495 0.175 0.02" rgba="0.5304 0.3872 0.3022 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.4495 0.175 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="3.1 5.0745 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1755 0.1755 0.26" rgba="0.3032 0.329 0.2219 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.158 0.158 0.015" rgba="0.2426 0.2632 0.1776 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1755 0.1755 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="1.3 0.2265 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.575" size="0.2265 0.2265 0.025" rgba="0.5509 0.4982 0.322 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.275" size="0.1359 0.1359 0.275" rgba="0.4407 0.3986 0.2576 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.3" size="0.2265 0.2265 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="2.65 3.6 0" euler="0 0 0">
      <geom name="ent07_v0" type="box" pos="0 0 0.19" size="0.256 0.256 0.19" rgba="0.474 0.3992 0.5288 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.4" size="0.256 0.256 0.02" rgba="0.3792 0.3193 0.4231 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.21" size="0.256 0.256 0.21" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="5.2305 4.1 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.2545 0.425" size="0.323 0.015 0.425" rgba="0.6575 0.478 0.2974 1"/>
      <geom name="ent10_left" type="box" pos="-0.308 0 0.425" size="0.015 0.2695 0.425" rgba="0.6575 0.478 0.2974 1"/>
      <geom name="ent10_right" type="box" pos="0.308 0 0.425" size="0.015 0.2695 0.425" rgba="0.6575 0.478 0.2974 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.293 0.2395 0.015" rgba="0.6575 0.478 0.2974 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.293 0.2395 0.015" rgba="0.6575 0.478 0.2974 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.323 0.2695 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.323 0.2695 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.69" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.323 0.015 0.425" size="0.323 0.015 0.425" rgba="0.5588 0.4063 0.2528 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="0.2355 1.3 0" euler="0 0 -1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.2205 0.275" size="0.2355 0.015 0.275" rgba="0.3314 0.4037 0.3696 1"/>
      <geom name="ent11_left" type="box" pos="-0.2205 0 0.275" size="0.015 0.2355 0.275" rgba="0.3314 0.4037 0.3696 1"/>
      <geom name="ent11_right" type="box" pos="0.2205 0 0.275" size="0.015 0.2355 0.275" rgba="0.3314 0.4037 0.3696 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.535" size="0.2055 0.2055 0.015" rgba="0.3314 0.4037 0.3696 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2055 0.2055 0.015" rgba="0.3314 0.4037 0.3696 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.275" size="0.2355 0.2355 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2355 0.2355 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.45" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2355 0.015 0.275" size="0.2355 0.015 0.275" rgba="0.2817 0.3432 0.3142 1" mass="1"/>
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
    <body name="ent13" pos="5.2455 3.15 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2395 0.35" size="0.2795 0.015 0.35" rgba="0.5651 0.3842 0.2978 1"/>
      <geom name="ent13_left" type="box" pos="-0.2645 0 0.35" size="0.015 0.2545 0.35" rgba="0.5651 0.3842 0.2978 1"/>
      <geom name="ent13_right" type="box" pos="0.2645 0 0.35" size="0.015 0.2545 0.35" rgba="0.5651 0.3842 0.2978 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2495 0.2245 0.015" rgba="0.5651 0.3842 0.2978 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2495 0.2245 0.015" rgba="0.5651 0.3842 0.2978 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2795 0.2545 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2695 0.35" size="0.2795 0.015 0.35" rgba="0.4803 0.3266 0.2531 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2195 0.2245 0.015" rgba="0.3955 0.2689 0.2085 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.2615 0.2615 0.8745" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1915 0.1915 0.8745" rgba="0.8307 0.8573 0.68 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1915 0.1915 0.8745" rgba="0.8307 0.8573 0.68 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.3725 3.0907 0.5795" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1815 0.1555 0.1295" rgba="0.7697 0.5673 0.4398 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1815 0.1555 0.1295" rgba="0.7697 0.5673 0.4398 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.6417 1.3112 0.4635" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0275 0.0985 0.0135" rgba="0.1818 0.1216 0.1607 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0275 0.0985 0.0135" rgba="0.1818 0.1216 0.1607 1"/>
    </body>
    <body name="ent18" mocap="true" pos="5.2455 3.2598 0.0995" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0335 0.019 0.0095" rgba="0.9065 0.6814 0.2337 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0335 0.019 0.0095" rgba="0.9065 0.6814 0.2337 1"/>
    </body>
    <body name="ent19" mocap="true" pos="1.8003 0.2625 1.205" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.043 0.028 0.005" rgba="0.221 0.4336 0.8189 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.043 0.028 0.005" rgba="0.221 0.4336 0.8189 1"/>
    </body>
    <body name="ent20" mocap="true" pos="5.4132 0.9697 0.745" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0725 0.0725 0.145" rgba="0.3322 0.6383 0.6311 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0725 0.0725 0.145" rgba="0.3322 0.6383 0.6311 1"/>
    </body>
    <body name="ent21" mocap="true" pos="1.8003 0.0875 1.327" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.061 0.061 0.127" rgba="0.8065 0.6906 0.6332 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.061 0.061 0.127" rgba="0.8065 0.6906 0.6332 1"/>
    </body>
    <body name="ent22" mocap="true" pos="4.8015 4.992 0.558" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0265 0.0265 0.008" rgba="0.6367 0.6538 0.2253 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0265 0.0265 0.008" rgba="0.6367 0.6538 0.2253 1"/>
    </body>
    <body name="ent23" mocap="true" pos="1.95 1.3112 0.4605" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.037 0.021 0.0105" rgba="0.8474 0.8178 0.2819 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.037 0.021 0.0105" rgba="0.8474 0.8178 0.2819 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.2583 1.5888 0.462" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0235 0.085 0.012" rgba="0.074 0.1364 0.17 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0235 0.085 0.012" rgba="0.074 0.1364 0.17 1"/>
    </body>
    <body name="ent25" mocap="true" pos="1.4133 0.0755 0.6685" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.034 0.034 0.0685" rgba="0.98 0.9655 0.7504 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.034 0.034 0.0685" rgba="0.98 0.9655 0.7504 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.3725 4.4093 0.585" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.189 0.162 0.135" rgba="0.7638 0.6281 0.3527 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.189 0.162 0.135" rgba="0.7638 0.6281 0.3527 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.3997 0.0875 1.343" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0715 0.0715 0.143" rgba="0.274 0.6431 0.615 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0715 0.0715 0.143" rgba="0.274 0.6431 0.615 1"/>
    </body>
    <body name="ent28" mocap="true" pos="3.9985 4.992 0.6735" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0595 0.0595 0.1235" rgba="0.7077 0.6557 0.5339 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0595 0.0595 0.1235" rgba="0.7077 0.6557 0.5339 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2.1 0.2625 1.327" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.061 0.061 0.127" rgba="0.7291 0.7219 0.621 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.061 0.061 0.127" rgba="0.7291 0.7219 0.621 1"/>
    </body>
    <body name="ent30" mocap="true" pos="1.1867 0.0755 0.647" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.094 0.0565 0.047" rgba="0.6059 0.7669 0.8655 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.094 0.0565 0.047" rgba="0.6059 0.7669 0.8655 1"/>
    </body>
    <body name="ent31" mocap="true" pos="2.3997 0.2625 1.207" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.024 0.024 0.007" rgba="0.7741 0.5872 0.2013 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.024 0.024 0.007" rgba="0.7741 0.5872 0.2013 1"/>
    </body>
    <body name="ent32" mocap="true" pos="5.1107 4.2953 0.086" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.051 0.051 0.056" rgba="0.924 0.8746 0.8068 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.051 0.051 0.056" rgba="0.924 0.8746 0.8068 1"/>
    </body>
    <body name="ent33" mocap="true" pos="5.0692 4.992 0.5635" euler="0 0 3.1416">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.0265 0.096 0.0135" rgba="0.1775 0.197 0.1274 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.0265 0.096 0.0135" rgba="0.1775 0.197 0.1274 1"/>
    </body>
    <body name="ent34" mocap="true" pos="2.1 0.0875 1.2065" euler="0 0 0">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.0815 0.0065 0.0065" rgba="0.1526 0.124 0.7106 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.0815 0.0065 0.0065" rgba="0.1526 0.124 0.7106 1"/>
    </body>
    <body name="ent35" mocap="true" pos="1.1867 0.3775 0.65" euler="0 0 0">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.1005 0.0605 0.05" rgba="0.5474 0.7333 0.8226 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.1005 0.0605 0.05" rgba="0.5474 0.7333 0.8226 1"/>
    </body>
    <body name="ent36" mocap="true" pos="2.2583 1.3112 0.582" euler="0 0 0">
      <geom name="ent36_box" type="box" pos="0 0 0" size="0.0635 0.0635 0.132" rgba="0.7191 0.7561 0.5957 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 -50" size="0.0635 0.0635 0.132" rgba="0.7191 0.7561 0.5957 1"/>
    </body>
    <body name="ent37" mocap="true" pos="5.0658 1.2303 0.6045" euler="0 0 1.5708">
      <geom name="ent37_box" type="box" pos="0 0 0" size="0.04 0.026 0.0045" rgba="0.1322 0.4951 0.7672 1"/>
      <geom name="ent37_ell" type="ellipsoid" pos="0 0 -50" size="0.04 0.026 0.0045" rgba="0.1322 0.4951 0.7672 1"/>
    </body>
    <body name="ent38" mocap="true" pos="1.4133 0.2265 0.6055" euler="0 0 0">
      <geom name="ent38_box" type="box" pos="0 0 0" size="0.09 0.0055 0.0055" rgba="0.883 0.7471 0.1285 1"/>
      <geom name="ent38_ell" type="ellipsoid" pos="0 0 -50" size="0.09 0.0055 0.0055" rgba="0.883 0.7471 0.1285 1"/>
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
    <text name="lacma.seed" data="33"/>
    <text name="lacma.size" data="5.5 5.25"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="SideTable"/>
    <text name="lacma.ent07" data="Ottoman"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent11" data="Safe"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent00 spot=5"/>
    <text name="lacma.ent17" data="RemoteControl on=ent02 spot=4"/>
    <text name="lacma.ent18" data="KeyChain on=ent13 spot=3"/>
    <text name="lacma.ent19" data="CreditCard on=ent04 spot=1"/>
    <text name="lacma.ent20" data="Vase on=ent03 spot=4"/>
    <text name="lacma.ent21" data="Statue on=ent04 spot=4"/>
    <text name="lacma.ent22" data="Watch on=ent01 spot=2"/>
    <text name="lacma.ent23" data="KeyChain on=ent02 spot=3"/>
    <text name="lacma.ent24" data="RemoteControl on=ent02 spot=2"/>
    <text name="lacma.ent25" data="Candle on=ent06 spot=5"/>
    <text name="lacma.ent26" data="Box on=ent00 spot=4"/>
    <text name="lacma.ent27" data="Vase on=ent04 spot=5"/>
    <text name="lacma.ent28" data="Statue on=ent01 spot=3"/>
    <text name="lacma.ent29" data="Statue on=ent04 spot=0"/>
    <text name="lacma.ent30" data="TissueBox on=ent06 spot=4"/>
    <text name="lacma.ent31" data="Watch on=ent04 spot=2"/>
    <text name="lacma.ent32" data="Mug on=ent10 spot=2"/>
    <text name="lacma.ent33" data="RemoteControl on=ent01 spot=4"/>
    <text name="lacma.ent34" data="Pen on=ent04 spot=3"/>
    <text name="lacma.ent35" data="TissueBox on=ent06 spot=0"/>
    <text name="lacma.ent36" data="Statue on=ent02 spot=5"/>
    <text name="lacma.ent37" data="CreditCard on=ent03 spot=1"/>
    <text name="lacma.ent38" data="Pencil on=ent06 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.25 4.5 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
