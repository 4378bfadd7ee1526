<mujoco model="bathroom_006">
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
    <light name="sun" directional="true" pos="2 1.875 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2 1.875 0" size="0 0 0.05" rgba="0.818 0.8103 0.8578 1"/>
    <geom name="wall_s" type="box" pos="2 -0.05 1.3" size="2.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8857 0.8309 0.7762 1"/>
    <geom name="wall_n" type="box" pos="2 3.8 1.3" size="2.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8857 0.8309 0.7762 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.8857 0.8309 0.7762 1"/>
    <geom name="wall_e" type="box" pos="4.05 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.8857 0.8309 0.7762 1"/>
    <geom name="ceiling" type="box" pos="2 1.875 2.65" size="2.1 1.975 0.05" group="1" rgba="0.93 0.8724 0.815 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.3 3.451 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1152 0.199 0.21" rgba="0.9447 0.9424 0.936 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.199 0.375" size="0.192 0.1 0.375" rgba="0.7558 0.7539 0.7488 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.192 0.299 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.9 0.3515 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.51 0.3515 0.4" rgba="0.8641 0.8026 0.9116 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2915 0.46" size="0.51 0.06 0.46" rgba="0.6913 0.6421 0.7292 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.51 0.3515 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.65 3.4035 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.6925 0.3465 0.075" rgba="0.924 0.8653 0.98 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.2965 0.275" size="0.6925 0.05 0.275" rgba="0.7392 0.6922 0.784 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.6925 0.3465 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="3.6695 2.1 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.827 0.3305 0.44" rgba="0.7961 0.7194 0.6803 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.827 0.3305 0.02" rgba="0.6369 0.5755 0.5443 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.827 0.3305 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.6 3.5785 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1715 0.1715 0.26" rgba="0.2565 0.3286 0.3532 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1544 0.1544 0.015" rgba="0.2052 0.2629 0.2826 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1715 0.1715 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.0615 0.35 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 -0.0415 0.85" size="0.2045 0.02 0.25" rgba="0.6381 0.7205 0.7335 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.2045 0.0615 0.02" rgba="0.5105 0.5764 0.5868 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.2045 0.0615 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="2.25 0.1875 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.482 0.1875 0.58" rgba="0.7193 0.4916 0.37 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.482 0.1875 0.02" rgba="0.5755 0.3932 0.296 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.482 0.1875 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.226 2.4 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.211 0.425" size="0.2715 0.015 0.425" rgba="0.6165 0.5316 0.4022 1"/>
      <geom name="ent10_left" type="box" pos="-0.2565 0 0.425" size="0.015 0.226 0.425" rgba="0.6165 0.5316 0.4022 1"/>
      <geom name="ent10_right" type="box" pos="0.2565 0 0.425" size="0.015 0.226 0.425" rgba="0.6165 0.5316 0.4022 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2415 0.196 0.015" rgba="0.6165 0.5316 0.4022 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2415 0.196 0.015" rgba="0.6165 0.5316 0.4022 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.2715 0.226 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2715 0.226 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.92" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2715 0.015 0.425" size="0.2715 0.015 0.425" rgba="0.524 0.4518 0.3419 1" mass="1"/>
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
    <body name="ent13" pos="3.5 0.267 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.252 0.35" size="0.294 0.015 0.35" rgba="0.5624 0.4046 0.372 1"/>
      <geom name="ent13_left" type="box" pos="-0.279 0 0.35" size="0.015 0.267 0.35" rgba="0.5624 0.4046 0.372 1"/>
      <geom name="ent13_right" type="box" pos="0.279 0 0.35" size="0.015 0.267 0.35" rgba="0.5624 0.4046 0.372 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.264 0.237 0.015" rgba="0.5624 0.4046 0.372 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.264 0.237 0.015" rgba="0.5624 0.4046 0.372 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.294 0.267 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.282 0.35" size="0.294 0.015 0.35" rgba="0.478 0.3439 0.3162 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.234 0.237 0.015" rgba="0.3937 0.2832 0.2604 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.56 0.2658 0.9385" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.037 0.0925 0.1385" rgba="0.7152 0.7143 0.7525 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.037 0.0925 0.1385" rgba="0.7152 0.7143 0.7525 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.3576 3.4837 0.435" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.0445 0.03 0.015" rgba="0.965 0.6748 0.7824 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.0445 0.03 0.015" rgba="0.965 0.6748 0.7824 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.1883 3.2053 0.16" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.1275 0.1275 0.01" rgba="0.591 0.261 0.583 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.1275 0.1275 0.01" rgba="0.591 0.261 0.583 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.8348 2.1 0.9725" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.0525 0.0525 0.0525" rgba="0.98 0.98 0.98 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.0525 0.0525 0.0525" rgba="0.98 0.98 0.98 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.2424 3.351 0.555" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.043 0.043 0.135" rgba="0.2077 0.4277 0.8782 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.043 0.043 0.135" rgba="0.2077 0.4277 0.8782 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.0615 0.3841 1.2635" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.145 0.024 0.1935" rgba="0.3022 0.6119 0.9035 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.145 0.024 0.1935" rgba="0.3022 0.6119 0.9035 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.8348 2.6513 1.045" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.04 0.04 0.125" rgba="0.2656 0.4907 0.9327 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.04 0.04 0.125" rgba="0.2656 0.4907 0.9327 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.5042 2.6513 0.972" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.1035 0.062 0.052" rgba="0.6087 0.7767 0.8852 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.1035 0.062 0.052" rgba="0.6087 0.7767 0.8852 1"/>
    </body>
    <body name="ent23" mocap="true" pos="1.9287 0.2812 1.252" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.1035 0.062 0.052" rgba="0.547 0.7177 0.7972 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.1035 0.062 0.052" rgba="0.547 0.7177 0.7972 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.24 0.2658 0.8155" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.047 0.0315 0.0155" rgba="0.9286 0.6633 0.8659 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.047 0.0315 0.0155" rgba="0.9286 0.6633 0.8659 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.1117 3.5018 0.3735" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0745 0.0745 0.2235" rgba="0.5638 0.2266 0.151 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0745 0.0745 0.2235" rgba="0.5638 0.2266 0.151 1"/>
    </body>
    <body name="ent26" mocap="true" pos="2.25 0.0938 1.299" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0385 0.0385 0.099" rgba="0.3847 0.6558 0.4009 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0385 0.0385 0.099" rgba="0.3847 0.6558 0.4009 1"/>
    </body>
    <body name="ent27" mocap="true" pos="3.3576 3.2183 0.563" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.0575 0.0575 0.143" rgba="0.2239 0.6711 0.3426 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.0575 0.0575 0.143" rgba="0.2239 0.6711 0.3426 1"/>
    </body>
    <body name="ent28" mocap="true" pos="1.65 3.5018 0.159" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.114 0.114 0.009" rgba="0.586 0.3066 0.6365 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.114 0.114 0.009" rgba="0.586 0.3066 0.6365 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2.25 0.2812 1.2465" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.093 0.056 0.0465" rgba="0.5966 0.7662 0.8155 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.093 0.056 0.0465" rgba="0.5966 0.7662 0.8155 1"/>
    </body>
    <body name="ent30" mocap="true" pos="2.5713 0.0938 1.2715" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.036 0.036 0.0715" rgba="0.9285 0.955 0.694 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.036 0.036 0.0715" rgba="0.9285 0.955 0.694 1"/>
    </body>
    <body name="ent31" mocap="true" pos="3.5042 2.1 0.9295" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.12 0.12 0.0095" rgba="0.5465 0.3368 0.6659 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.12 0.12 0.0095" rgba="0.5465 0.3368 0.6659 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.56 0.5573 0.819" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.047 0.033 0.019" rgba="0.98 0.8042 0.1572 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.047 0.033 0.019" rgba="0.98 0.8042 0.1572 1"/>
    </body>
    <body name="ent33" mocap="true" pos="1.9287 0.0938 1.247" euler="0 0 0">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.094 0.0565 0.047" rgba="0.6698 0.7449 0.8099 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.094 0.0565 0.047" rgba="0.6698 0.7449 0.8099 1"/>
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
    <text name="lacma.seed" data="6"/>
    <text name="lacma.size" data="4 3.75"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent06" data="Shelf"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=4"/>
    <text name="lacma.ent16" data="SoapBar on=ent00 spot=4"/>
    <text name="lacma.ent17" data="Cloth on=ent02 spot=2"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent03 spot=3"/>
    <text name="lacma.ent19" data="SprayBottle on=ent00 spot=3"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=0"/>
    <text name="lacma.ent21" data="SprayBottle on=ent03 spot=5"/>
    <text name="lacma.ent22" data="TissueBox on=ent03 spot=2"/>
    <text name="lacma.ent23" data="TissueBox on=ent06 spot=1"/>
    <text name="lacma.ent24" data="SoapBar on=ent01 spot=5"/>
    <text name="lacma.ent25" data="Plunger on=ent02 spot=4"/>
    <text name="lacma.ent26" data="SoapBottle on=ent06 spot=3"/>
    <text name="lacma.ent27" data="ScrubBrush on=ent00 spot=0"/>
    <text name="lacma.ent28" data="Cloth on=ent02 spot=3"/>
    <text name="lacma.ent29" data="TissueBox on=ent06 spot=0"/>
    <text name="lacma.ent30" data="Candle on=ent06 spot=5"/>
    <text name="lacma.ent31" data="Cloth on=ent03 spot=0"/>
    <text name="lacma.ent32" data="DishSponge on=ent01 spot=1"/>
    <text name="lacma.ent33" data="TissueBox on=ent06 spot=4"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2 0.75 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
