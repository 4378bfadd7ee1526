<mujoco model="bathroom_015">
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
    <light name="sun" directional="true" pos="1.375 1.875 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.375 1.875 0" size="0 0 0.05" rgba="0.7773 0.8166 0.8193 1"/>
    <geom name="wall_s" type="box" pos="1.375 -0.05 1.3" size="1.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.9135 0.8129 0.7588 1"/>
    <geom name="wall_n" type="box" pos="1.375 3.8 1.3" size="1.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.9135 0.8129 0.7588 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.9135 0.8129 0.7588 1"/>
    <geom name="wall_e" type="box" pos="2.8 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.9135 0.8129 0.7588 1"/>
    <geom name="ceiling" type="box" pos="1.375 1.875 2.65" size="1.475 1.975 0.05" group="1" rgba="0.9592 0.8536 0.7967 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.9 0.322 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1242 0.222 0.21" rgba="0.9551 0.98 0.9084 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.222 0.375" size="0.207 0.1 0.375" rgba="0.7641 0.784 0.7267 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.207 0.322 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="2.4015 0.7 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.506 0.3485 0.4" rgba="0.8019 0.8309 0.9008 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2885 0.46" size="0.506 0.06 0.46" rgba="0.6415 0.6647 0.7206 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.506 0.3485 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.3265 2.25 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.8465 0.4235 0.075" rgba="0.8667 0.9796 0.8868 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.3735 0.275" size="0.8465 0.05 0.275" rgba="0.6934 0.7836 0.7094 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.8465 0.4235 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.2885 1.1 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.686 0.2885 0.44" rgba="0.7983 0.681 0.7329 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.686 0.2885 0.02" rgba="0.6386 0.5448 0.5863 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.686 0.2885 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="1.8 0.185 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.185 0.185 0.26" rgba="0.2622 0.3534 0.2865 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1665 0.1665 0.015" rgba="0.2098 0.2827 0.2292 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.185 0.185 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.75 3.688 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 -0.042 0.85" size="0.2065 0.02 0.25" rgba="0.6416 0.6901 0.7109 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.2065 0.062 0.02" rgba="0.5133 0.5521 0.5687 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.2065 0.062 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.154 3.05 0" euler="0 0 -1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.396 0.154 0.58" rgba="0.6329 0.5386 0.4457 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.396 0.154 0.02" rgba="0.5064 0.4309 0.3566 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.396 0.154 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="1.95 3.4855 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.2495 0.425" size="0.3175 0.015 0.425" rgba="0.6175 0.5381 0.4053 1"/>
      <geom name="ent10_left" type="box" pos="-0.3025 0 0.425" size="0.015 0.2645 0.425" rgba="0.6175 0.5381 0.4053 1"/>
      <geom name="ent10_right" type="box" pos="0.3025 0 0.425" size="0.015 0.2645 0.425" rgba="0.6175 0.5381 0.4053 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2875 0.2345 0.015" rgba="0.6175 0.5381 0.4053 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2875 0.2345 0.015" rgba="0.6175 0.5381 0.4053 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.3175 0.2645 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3175 0.2645 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3175 0.015 0.425" size="0.3175 0.015 0.425" rgba="0.5249 0.4574 0.3445 1"/>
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
    <body name="ent13" pos="0.258 2.3 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.243 0.35" size="0.284 0.015 0.35" rgba="0.6057 0.3526 0.3052 1"/>
      <geom name="ent13_left" type="box" pos="-0.269 0 0.35" size="0.015 0.258 0.35" rgba="0.6057 0.3526 0.3052 1"/>
      <geom name="ent13_right" type="box" pos="0.269 0 0.35" size="0.015 0.258 0.35" rgba="0.6057 0.3526 0.3052 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.254 0.228 0.015" rgba="0.6057 0.3526 0.3052 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.254 0.228 0.015" rgba="0.6057 0.3526 0.3052 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.284 0.258 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.273 0.35" size="0.284 0.015 0.35" rgba="0.5148 0.2997 0.2594 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.224 0.228 0.015" rgba="0.424 0.2468 0.2136 1"/>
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
    <body name="ent15" mocap="true" pos="2.63 1.086 0.936" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.036 0.0905 0.136" rgba="0.6917 0.6824 0.8141 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.036 0.0905 0.136" rgba="0.6917 0.6824 0.8141 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.12 1.666 0.936" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.0485 0.0325 0.016" rgba="0.9641 0.7573 0.8254 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.0485 0.0325 0.016" rgba="0.9641 0.7573 0.8254 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.457 0.534 0.9305" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.131 0.131 0.0105" rgba="0.6082 0.2727 0.6631 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.131 0.131 0.0105" rgba="0.6082 0.2727 0.6631 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.9 0.494 0.473" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.053 0.053 0.053" rgba="0.98 0.9772 0.8996 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.053 0.053 0.053" rgba="0.98 0.9772 0.8996 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.457 1.666 1.049" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.0415 0.0415 0.129" rgba="0.2796 0.5217 0.891 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.0415 0.0415 0.129" rgba="0.2796 0.5217 0.891 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.5935 3.676 1.274" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.153 0.0255 0.204" rgba="0.2705 0.6189 0.8593 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.153 0.0255 0.204" rgba="0.2705 0.6189 0.8593 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.12 0.534 0.992" euler="0 0 -1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.036 0.036 0.072" rgba="0.98 0.8644 0.6739 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.036 0.036 0.072" rgba="0.98 0.8644 0.6739 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.12 3.05 1.334" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.043 0.043 0.134" rgba="0.262 0.4931 0.8282 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.043 0.043 0.134" rgba="0.262 0.4931 0.8282 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.9 0.15 0.4305" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.1285 0.1285 0.0105" rgba="0.4883 0.3635 0.6166 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.1285 0.1285 0.0105" rgba="0.4883 0.3635 0.6166 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.5935 3.7 1.285" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.161 0.027 0.215" rgba="0.3007 0.6394 0.9034 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.161 0.027 0.215" rgba="0.3007 0.6394 0.9034 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.9742 0.15 0.479" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.059 0.059 0.059" rgba="0.98 0.98 0.98 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.059 0.059 0.059" rgba="0.98 0.98 0.98 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.8258 0.15 0.5565" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0435 0.0435 0.1365" rgba="0.2096 0.5266 0.9387 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0435 0.0435 0.1365" rgba="0.2096 0.5266 0.9387 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.9065 3.676 1.2605" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.143 0.024 0.1905" rgba="0.2803 0.6633 0.7905 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.143 0.024 0.1905" rgba="0.2803 0.6633 0.7905 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.12 1.1 0.98" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.06 0.06 0.06" rgba="0.98 0.9327 0.9688 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.06 0.06 0.06" rgba="0.98 0.9327 0.9688 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.75 3.676 1.2875" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.163 0.027 0.2175" rgba="0.3287 0.6606 0.9166 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.163 0.027 0.2175" rgba="0.3287 0.6606 0.9166 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.12 2.774 1.29" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.035 0.035 0.09" rgba="0.4306 0.6254 0.3384 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.035 0.035 0.09" rgba="0.4306 0.6254 0.3384 1"/>
    </body>
    <body name="ent31" mocap="true" pos="2.63 0.314 0.8205" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.051 0.0355 0.0205" rgba="0.98 0.8198 0.1403 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.051 0.0355 0.0205" rgba="0.98 0.8198 0.1403 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.75 3.7 1.2865" euler="0 0 3.1416">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.1625 0.027 0.2165" rgba="0.2617 0.6283 0.8619 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.1625 0.027 0.2165" rgba="0.2617 0.6283 0.8619 1"/>
    </body>
    <body name="ent33" mocap="true" pos="2.173 1.086 0.8205" euler="0 0 1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.051 0.0355 0.0205" rgba="0.98 0.8421 0.1211 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.051 0.0355 0.0205" rgba="0.98 0.8421 0.1211 1"/>
    </body>
    <body name="ent34" mocap="true" pos="2.023 1.5235 0.377" euler="0 0 1.5708">
      <geom name="ent34_box" type="box" pos="0 0 -50" size="0.0755 0.0755 0.227" rgba="0.5066 0.1461 0.0806 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 0" size="0.0755 0.0755 0.227" rgba="0.5066 0.1461 0.0806 1"/>
    </body>
    <body name="ent35" mocap="true" pos="0.457 1.1 0.9705" euler="0 0 -1.5708">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.1015 0.061 0.0505" rgba="0.5649 0.7006 0.7804 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.1015 0.061 0.0505" rgba="0.5649 0.7006 0.7804 1"/>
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
    <text name="lacma.seed" data="15"/>
    <text name="lacma.size" data="2.75 3.75"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent06" data="Shelf"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=5"/>
    <text name="lacma.ent16" data="SoapBar on=ent03 spot=4"/>
    <text name="lacma.ent17" data="Cloth on=ent03 spot=2"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent00 spot=0"/>
    <text name="lacma.ent19" data="SprayBottle on=ent03 spot=1"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=2"/>
    <text name="lacma.ent21" data="Candle on=ent03 spot=5"/>
    <text name="lacma.ent22" data="SprayBottle on=ent06 spot=3"/>
    <text name="lacma.ent23" data="Cloth on=ent00 spot=3"/>
    <text name="lacma.ent24" data="HandTowel on=ent05 spot=5"/>
    <text name="lacma.ent25" data="ToiletPaper on=ent00 spot=5"/>
    <text name="lacma.ent26" data="SprayBottle on=ent00 spot=4"/>
    <text name="lacma.ent27" data="HandTowel on=ent05 spot=1"/>
    <text name="lacma.ent28" data="ToiletPaper on=ent03 spot=3"/>
    <text name="lacma.ent29" data="HandTowel on=ent05 spot=0"/>
    <text name="lacma.ent30" data="SoapBottle on=ent06 spot=5"/>
    <text name="lacma.ent31" data="DishSponge on=ent01 spot=4"/>
    <text name="lacma.ent32" data="HandTowel on=ent05 spot=3"/>
    <text name="lacma.ent33" data="DishSponge on=ent01 spot=2"/>
    <text name="lacma.ent34" data="Plunger on=ent02 spot=1"/>
    <text name="lacma.ent35" data="TissueBox on=ent03 spot=0"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.5 0.75 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
