<mujoco model="bathroom_046">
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
    <light name="sun" directional="true" pos="1.625 1.75 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.625 1.75 0" size="0 0 0.05" rgba="0.7757 0.844 0.822 1"/>
    <geom name="wall_s" type="box" pos="1.625 -0.05 1.3" size="1.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8319 0.8957 0.7541 1"/>
    <geom name="wall_n" type="box" pos="1.625 3.55 1.3" size="1.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8319 0.8957 0.7541 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.75 1.3" size="0.05 1.75 1.3" contype="0" conaffinity="1" rgba="0.8319 0.8957 0.7541 1"/>
    <geom name="wall_e" type="box" pos="3.3 1.75 1.3" size="0.05 1.75 1.3" contype="0" conaffinity="1" rgba="0.8319 0.8957 0.7541 1"/>
    <geom name="ceiling" type="box" pos="1.625 1.75 2.65" size="1.725 1.85 0.05" group="1" rgba="0.8734 0.9405 0.7918 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.8905 0.8 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1386 0.2595 0.21" rgba="0.9671 0.98 0.9192 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.2595 0.375" size="0.231 0.1 0.375" rgba="0.7737 0.784 0.7354 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.231 0.3595 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.282 0.85 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.409 0.282 0.4" rgba="0.8811 0.8342 0.8866 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.222 0.46" size="0.409 0.06 0.46" rgba="0.7049 0.6673 0.7093 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.409 0.282 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.55 3.0595 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.881 0.4405 0.075" rgba="0.9375 0.8996 0.8997 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.3905 0.275" size="0.881 0.05 0.275" rgba="0.75 0.7197 0.7198 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.881 0.4405 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="1.55 0.284 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.8495 0.284 0.44" rgba="0.8293 0.8238 0.7159 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.8495 0.284 0.02" rgba="0.6634 0.659 0.5728 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.8495 0.284 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.0815 1.25 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1685 0.1685 0.26" rgba="0.333 0.4201 0.2569 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1517 0.1517 0.015" rgba="0.2664 0.3361 0.2055 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1685 0.1685 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="2.9 0.0615 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 -0.0415 0.85" size="0.206 0.02 0.25" rgba="0.6267 0.7666 0.732 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.206 0.0615 0.02" rgba="0.5014 0.6133 0.5856 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.206 0.0615 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.2405 3.05 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.2255 0.425" size="0.2885 0.015 0.425" rgba="0.6481 0.431 0.3273 1"/>
      <geom name="ent10_left" type="box" pos="-0.2735 0 0.425" size="0.015 0.2405 0.425" rgba="0.6481 0.431 0.3273 1"/>
      <geom name="ent10_right" type="box" pos="0.2735 0 0.425" size="0.015 0.2405 0.425" rgba="0.6481 0.431 0.3273 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2585 0.2105 0.015" rgba="0.6481 0.431 0.3273 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2585 0.2105 0.015" rgba="0.6481 0.431 0.3273 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.2885 0.2405 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2885 0.2405 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2885 0.015 0.425" size="0.2885 0.015 0.425" rgba="0.5509 0.3664 0.2782 1"/>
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
    <body name="ent13" pos="3.022 3.1 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.213 0.35" size="0.2505 0.015 0.35" rgba="0.5559 0.4437 0.2559 1"/>
      <geom name="ent13_left" type="box" pos="-0.2355 0 0.35" size="0.015 0.228 0.35" rgba="0.5559 0.4437 0.2559 1"/>
      <geom name="ent13_right" type="box" pos="0.2355 0 0.35" size="0.015 0.228 0.35" rgba="0.5559 0.4437 0.2559 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2205 0.198 0.015" rgba="0.5559 0.4437 0.2559 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2205 0.198 0.015" rgba="0.5559 0.4437 0.2559 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2505 0.228 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.243 0.35" size="0.2505 0.015 0.35" rgba="0.4725 0.3771 0.2175 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.1905 0.198 0.015" rgba="0.3891 0.3106 0.1792 1"/>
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
    <body name="ent15" mocap="true" pos="0.444 1.139 0.9535" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.041 0.1025 0.1535" rgba="0.7382 0.6867 0.8668 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.041 0.1025 0.1535" rgba="0.7382 0.6867 0.8668 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.12 1.139 0.8155" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.047 0.0315 0.0155" rgba="0.8989 0.7754 0.7745 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.047 0.0315 0.0155" rgba="0.8989 0.7754 0.7745 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.8205 0.448 0.9295" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.1195 0.1195 0.0095" rgba="0.6197 0.2936 0.6042 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.1195 0.1195 0.0095" rgba="0.6197 0.2936 0.6042 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.681 0.7114 0.4795" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.0595 0.0595 0.0595" rgba="0.98 0.9207 0.8951 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.0595 0.0595 0.0595" rgba="0.98 0.9207 0.8951 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.2795 0.448 1.055" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.043 0.043 0.135" rgba="0.1695 0.4397 0.8859 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.043 0.043 0.135" rgba="0.1695 0.4397 0.8859 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.056 0.073 1.251" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.136 0.0225 0.181" rgba="0.2569 0.6387 0.8741 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.136 0.0225 0.181" rgba="0.2569 0.6387 0.8741 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.681 0.8886 0.5105" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.035 0.035 0.0905" rgba="0.4228 0.6798 0.4347 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.035 0.035 0.0905" rgba="0.4228 0.6798 0.4347 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.2795 0.12 1.0185" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0385 0.0385 0.0985" rgba="0.4766 0.7386 0.3496 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0385 0.0385 0.0985" rgba="0.4766 0.7386 0.3496 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.311 2.739 0.356" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0685 0.0685 0.206" rgba="0.5 0.2492 0.0803 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0685 0.0685 0.206" rgba="0.5 0.2492 0.0803 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.744 0.05 1.2695" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.1495 0.025 0.1995" rgba="0.3529 0.5625 0.8796 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.1495 0.025 0.1995" rgba="0.3529 0.5625 0.8796 1"/>
    </body>
    <body name="ent25" mocap="true" pos="3.1 0.8886 0.4715" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0515 0.0515 0.0515" rgba="0.98 0.98 0.98 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0515 0.0515 0.0515" rgba="0.98 0.98 0.98 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.1 0.7114 0.5065" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0335 0.0335 0.0865" rgba="0.3424 0.7643 0.4001 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0335 0.0335 0.0865" rgba="0.3424 0.7643 0.4001 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.12 0.85 0.8205" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.051 0.0355 0.0205" rgba="0.8728 0.9222 0.2536 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.051 0.0355 0.0205" rgba="0.8728 0.9222 0.2536 1"/>
    </body>
    <body name="ent28" mocap="true" pos="1.55 2.739 0.1605" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.1285 0.1285 0.0105" rgba="0.4796 0.3536 0.6151 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.1285 0.1285 0.0105" rgba="0.4796 0.3536 0.6151 1"/>
    </body>
    <body name="ent29" mocap="true" pos="1.55 0.12 0.9345" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0435 0.029 0.0145" rgba="0.9417 0.6524 0.7765 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0435 0.029 0.0145" rgba="0.9417 0.6524 0.7765 1"/>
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
    <text name="lacma.seed" data="46"/>
    <text name="lacma.size" data="3.25 3.5"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=1"/>
    <text name="lacma.ent16" data="SoapBar on=ent01 spot=4"/>
    <text name="lacma.ent17" data="Cloth on=ent03 spot=1"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent00 spot=1"/>
    <text name="lacma.ent19" data="SprayBottle on=ent03 spot=2"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=2"/>
    <text name="lacma.ent21" data="SoapBottle on=ent00 spot=2"/>
    <text name="lacma.ent22" data="SoapBottle on=ent03 spot=5"/>
    <text name="lacma.ent23" data="Plunger on=ent02 spot=1"/>
    <text name="lacma.ent24" data="HandTowel on=ent05 spot=4"/>
    <text name="lacma.ent25" data="ToiletPaper on=ent00 spot=5"/>
    <text name="lacma.ent26" data="SoapBottle on=ent00 spot=4"/>
    <text name="lacma.ent27" data="DishSponge on=ent01 spot=3"/>
    <text name="lacma.ent28" data="Cloth on=ent02 spot=0"/>
    <text name="lacma.ent29" data="SoapBar on=ent03 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1 2.25 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
