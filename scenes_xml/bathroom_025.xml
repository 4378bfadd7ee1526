<mujoco model="bathroom_025">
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
    <light name="sun" directional="true" pos="1.75 1.625 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.75 1.625 0" size="0 0 0.05" rgba="0.758 0.7412 0.8188 1"/>
    <geom name="wall_s" type="box" pos="1.75 -0.05 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8083 0.794 0.7523 1"/>
    <geom name="wall_n" type="box" pos="1.75 3.3 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8083 0.794 0.7523 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.625 1.3" size="0.05 1.625 1.3" contype="0" conaffinity="1" rgba="0.8083 0.794 0.7523 1"/>
    <geom name="wall_e" type="box" pos="3.55 1.625 1.3" size="0.05 1.625 1.3" contype="0" conaffinity="1" rgba="0.8083 0.794 0.7523 1"/>
    <geom name="ceiling" type="box" pos="1.75 1.625 2.65" size="1.85 1.725 0.05" group="1" rgba="0.8487 0.8337 0.7899 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="1.15 0.372 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1434 0.272 0.21" rgba="0.8987 0.8713 0.9559 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.272 0.375" size="0.239 0.1 0.375" rgba="0.719 0.6971 0.7648 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.239 0.372 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.304 1.4 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4415 0.304 0.4" rgba="0.859 0.9235 0.9652 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.244 0.46" size="0.4415 0.06 0.46" rgba="0.6872 0.7388 0.7722 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4415 0.304 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3.049 1.2 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.902 0.451 0.075" rgba="0.8512 0.8673 0.8838 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.401 0.275" size="0.902 0.05 0.275" rgba="0.681 0.6939 0.707 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.902 0.451 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="1.35 2.9225 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.7455 0.3275 0.44" rgba="0.8048 0.7263 0.7621 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.7455 0.3275 0.02" rgba="0.6439 0.5811 0.6097 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.7455 0.3275 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.45 3.098 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.152 0.152 0.26" rgba="0.308 0.3752 0.2357 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1368 0.1368 0.015" rgba="0.2464 0.3002 0.1886 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.152 0.152 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="2.9 0.0585 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 -0.0385 0.85" size="0.1955 0.02 0.25" rgba="0.7522 0.736 0.663 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.1955 0.0585 0.02" rgba="0.6018 0.5888 0.5304 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.1955 0.0585 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3.273 2.55 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.212 0.425" size="0.272 0.015 0.425" rgba="0.6868 0.4718 0.3853 1"/>
      <geom name="ent10_left" type="box" pos="-0.257 0 0.425" size="0.015 0.227 0.425" rgba="0.6868 0.4718 0.3853 1"/>
      <geom name="ent10_right" type="box" pos="0.257 0 0.425" size="0.015 0.227 0.425" rgba="0.6868 0.4718 0.3853 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.242 0.197 0.015" rgba="0.6868 0.4718 0.3853 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.242 0.197 0.015" rgba="0.6868 0.4718 0.3853 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.272 0.227 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.272 0.227 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.93" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.272 0.015 0.425" size="0.272 0.015 0.425" rgba="0.5838 0.401 0.3275 1" mass="1"/>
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
    <body name="ent13" pos="1.85 0.2845 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.2695 0.35" size="0.313 0.015 0.35" rgba="0.5253 0.4331 0.2459 1"/>
      <geom name="ent13_left" type="box" pos="-0.298 0 0.35" size="0.015 0.2845 0.35" rgba="0.5253 0.4331 0.2459 1"/>
      <geom name="ent13_right" type="box" pos="0.298 0 0.35" size="0.015 0.2845 0.35" rgba="0.5253 0.4331 0.2459 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.283 0.2545 0.015" rgba="0.5253 0.4331 0.2459 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.283 0.2545 0.015" rgba="0.5253 0.4331 0.2459 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.313 0.2845 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2995 0.35" size="0.313 0.015 0.35" rgba="0.4465 0.3681 0.209 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.253 0.2545 0.015" rgba="0.3677 0.3031 0.1721 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.486 1.1057 0.945" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0385 0.0965 0.145" rgba="0.7886 0.8224 0.7561 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0385 0.0965 0.145" rgba="0.7886 0.8224 0.7561 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.2217 0.472 0.436" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.0475 0.0315 0.016" rgba="0.98 0.6624 0.7915 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.0475 0.0315 0.016" rgba="0.98 0.6624 0.7915 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.847 2.7588 0.9295" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.116 0.116 0.0095" rgba="0.5238 0.2891 0.6378 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.116 0.116 0.0095" rgba="0.5238 0.2891 0.6378 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.2217 0.6533 0.476" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.056 0.056 0.056" rgba="0.98 0.9789 0.98 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.056 0.056 0.056" rgba="0.98 0.9789 0.98 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.853 3.0862 1.041" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.0385 0.0385 0.121" rgba="0.1295 0.4869 0.8255 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.0385 0.0385 0.121" rgba="0.1295 0.4869 0.8255 1"/>
    </body>
    <body name="ent20" mocap="true" pos="2.9326 0.0585 1.2705" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.15 0.025 0.2005" rgba="0.343 0.6387 0.787 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.15 0.025 0.2005" rgba="0.343 0.6387 0.787 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.7985 1.8013 0.164" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.0415 0.028 0.014" rgba="0.98 0.6223 0.7443 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.0415 0.028 0.014" rgba="0.98 0.6223 0.7443 1"/>
    </body>
    <body name="ent22" mocap="true" pos="1.847 3.0862 0.994" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.037 0.037 0.074" rgba="0.9662 0.9533 0.7982 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.074" rgba="0.9662 0.9533 0.7982 1"/>
    </body>
    <body name="ent23" mocap="true" pos="1.35 2.7588 0.9385" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.046 0.032 0.0185" rgba="0.9353 0.7883 0.2202 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.046 0.032 0.0185" rgba="0.9353 0.7883 0.2202 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.2217 0.2907 0.4785" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0585 0.0585 0.0585" rgba="0.98 0.9703 0.98 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0585 0.0585 0.0585" rgba="0.98 0.9703 0.98 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.853 2.7588 0.9345" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.044 0.029 0.0145" rgba="0.9745 0.7627 0.7936 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.044 0.029 0.0145" rgba="0.9745 0.7627 0.7936 1"/>
    </body>
    <body name="ent26" mocap="true" pos="1.35 3.0862 0.9875" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.034 0.034 0.0675" rgba="0.9342 0.9119 0.762 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.034 0.034 0.0675" rgba="0.9342 0.9119 0.762 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.7985 0.5987 0.3645" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0715 0.0715 0.2145" rgba="0.437 0.2676 0.1537 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0715 0.0715 0.2145" rgba="0.437 0.2676 0.1537 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.7985 1.2 0.224" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.037 0.037 0.074" rgba="0.98 0.8363 0.7205 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.074" rgba="0.98 0.8363 0.7205 1"/>
    </body>
    <body name="ent29" mocap="true" pos="1.0783 0.6533 0.536" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.037 0.037 0.116" rgba="0.2368 0.4297 0.9336 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.116" rgba="0.2368 0.4297 0.9336 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.1995 1.2 0.381" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.077 0.077 0.231" rgba="0.5564 0.2373 0.1786 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.077 0.077 0.231" rgba="0.5564 0.2373 0.1786 1"/>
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
    <text name="lacma.seed" data="25"/>
    <text name="lacma.size" data="3.5 3.25"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=2"/>
    <text name="lacma.ent16" data="SoapBar on=ent00 spot=3"/>
    <text name="lacma.ent17" data="Cloth on=ent03 spot=1"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent00 spot=1"/>
    <text name="lacma.ent19" data="SprayBottle on=ent03 spot=5"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=1"/>
    <text name="lacma.ent21" data="SoapBar on=ent02 spot=2"/>
    <text name="lacma.ent22" data="Candle on=ent03 spot=4"/>
    <text name="lacma.ent23" data="DishSponge on=ent03 spot=0"/>
    <text name="lacma.ent24" data="ToiletPaper on=ent00 spot=5"/>
    <text name="lacma.ent25" data="SoapBar on=ent03 spot=2"/>
    <text name="lacma.ent26" data="Candle on=ent03 spot=3"/>
    <text name="lacma.ent27" data="Plunger on=ent02 spot=1"/>
    <text name="lacma.ent28" data="Candle on=ent02 spot=0"/>
    <text name="lacma.ent29" data="SprayBottle on=ent00 spot=0"/>
    <text name="lacma.ent30" data="Plunger on=ent02 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.25 1 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
