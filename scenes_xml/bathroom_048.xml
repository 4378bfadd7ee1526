<mujoco model="bathroom_048">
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
    <light name="sun" directional="true" pos="1.5 1.625 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.5 1.625 0" size="0 0 0.05" rgba="0.7588 0.7963 0.8278 1"/>
    <geom name="wall_s" type="box" pos="1.5 -0.05 1.3" size="1.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8016 0.8467 0.7998 1"/>
    <geom name="wall_n" type="box" pos="1.5 3.3 1.3" size="1.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8016 0.8467 0.7998 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.625 1.3" size="0.05 1.625 1.3" contype="0" conaffinity="1" rgba="0.8016 0.8467 0.7998 1"/>
    <geom name="wall_e" type="box" pos="3.05 1.625 1.3" size="0.05 1.625 1.3" contype="0" conaffinity="1" rgba="0.8016 0.8467 0.7998 1"/>
    <geom name="ceiling" type="box" pos="1.5 1.625 2.65" size="1.6 1.725 0.05" group="1" rgba="0.8416 0.889 0.8398 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.346 2.5 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1335 0.246 0.21" rgba="0.98 0.9543 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.246 0.375" size="0.2225 0.1 0.375" rgba="0.784 0.7634 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.2225 0.346 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="2.6865 2.35 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.455 0.3135 0.4" rgba="0.7734 0.8805 0.9584 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2535 0.46" size="0.455 0.06 0.46" rgba="0.6187 0.7044 0.7667 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.455 0.3135 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.651 1 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.698 0.349 0.075" rgba="0.8656 0.8803 0.98 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.299 0.275" size="0.698 0.05 0.275" rgba="0.6925 0.7042 0.784 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.698 0.349 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.2875 1.35 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.8185 0.2875 0.44" rgba="0.7027 0.7703 0.6833 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.8185 0.2875 0.02" rgba="0.5622 0.6162 0.5466 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.8185 0.2875 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.7 3.071 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.179 0.179 0.26" rgba="0.2787 0.4099 0.245 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1611 0.1611 0.015" rgba="0.223 0.3279 0.196 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.179 0.179 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="2.35 3.19 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 -0.04 0.85" size="0.1995 0.02 0.25" rgba="0.6281 0.6454 0.6413 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.1995 0.06 0.02" rgba="0.5025 0.5163 0.513 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.1995 0.06 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="1.05 0.1785 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.459 0.1785 0.58" rgba="0.6287 0.6051 0.3659 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.459 0.1785 0.02" rgba="0.503 0.4841 0.2927 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.459 0.1785 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="1.4 2.993 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.242 0.425" size="0.308 0.015 0.425" rgba="0.5929 0.4707 0.4257 1"/>
      <geom name="ent10_left" type="box" pos="-0.293 0 0.425" size="0.015 0.257 0.425" rgba="0.5929 0.4707 0.4257 1"/>
      <geom name="ent10_right" type="box" pos="0.293 0 0.425" size="0.015 0.257 0.425" rgba="0.5929 0.4707 0.4257 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.278 0.227 0.015" rgba="0.5929 0.4707 0.4257 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.278 0.227 0.015" rgba="0.5929 0.4707 0.4257 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.308 0.257 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.308 0.257 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.308 0.015 0.425" size="0.308 0.015 0.425" rgba="0.504 0.4001 0.3619 1"/>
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
    <body name="ent13" pos="1.85 0.2255 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.2105 0.35" size="0.2485 0.015 0.35" rgba="0.4927 0.3898 0.3217 1"/>
      <geom name="ent13_left" type="box" pos="-0.2335 0 0.35" size="0.015 0.2255 0.35" rgba="0.4927 0.3898 0.3217 1"/>
      <geom name="ent13_right" type="box" pos="0.2335 0 0.35" size="0.015 0.2255 0.35" rgba="0.4927 0.3898 0.3217 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2185 0.1955 0.015" rgba="0.4927 0.3898 0.3217 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2185 0.1955 0.015" rgba="0.4927 0.3898 0.3217 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2485 0.2255 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2405 0.35" size="0.2485 0.015 0.35" rgba="0.4188 0.3313 0.2734 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.1885 0.1955 0.015" rgba="0.3449 0.2728 0.2252 1"/>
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
    <body name="ent15" mocap="true" pos="2.493 2.685 0.9435" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.038 0.0955 0.1435" rgba="0.7335 0.7125 0.8724 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.038 0.0955 0.1435" rgba="0.7335 0.7125 0.8724 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.542 2.4165 0.4335" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.0405 0.027 0.0135" rgba="0.98 0.7332 0.7352 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.0405 0.027 0.0135" rgba="0.98 0.7332 0.7352 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.542 2.5835 0.43" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.1255 0.1255 0.01" rgba="0.6231 0.2856 0.6436 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.1255 0.1255 0.01" rgba="0.6231 0.2856 0.6436 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.12 1.35 0.97" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.05 0.05 0.05" rgba="0.98 0.9595 0.9049 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.05 0.05 0.05" rgba="0.98 0.9595 0.9049 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.455 2.0485 1.0465" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.0405 0.0405 0.1265" rgba="0.1664 0.5416 0.9204 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.0405 0.0405 0.1265" rgba="0.1664 0.5416 0.9204 1"/>
    </body>
    <body name="ent20" mocap="true" pos="2.35 3.2 1.256" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.1395 0.0235 0.186" rgba="0.2407 0.5852 0.9138 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.1395 0.0235 0.186" rgba="0.2407 0.5852 0.9138 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.12 2.0485 0.969" euler="0 0 -1.5708">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.098 0.059 0.049" rgba="0.6429 0.7333 0.8401 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.098 0.059 0.049" rgba="0.6429 0.7333 0.8401 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.88 0.422 0.3675" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0725 0.0725 0.2175" rgba="0.5032 0.2615 0.0863 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0725 0.0725 0.2175" rgba="0.5032 0.2615 0.0863 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.15 2.5 0.508" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.034 0.034 0.088" rgba="0.4037 0.713 0.3998 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.034 0.034 0.088" rgba="0.4037 0.713 0.3998 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.88 2.35 0.821" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0525 0.037 0.021" rgba="0.8846 0.9256 0.2612 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0525 0.037 0.021" rgba="0.8846 0.9256 0.2612 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.493 2.015 0.8155" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.047 0.0315 0.0155" rgba="0.9012 0.7606 0.7637 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.047 0.0315 0.0155" rgba="0.9012 0.7606 0.7637 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.455 1.35 1.003" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0325 0.0325 0.083" rgba="0.4266 0.6409 0.4598 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0325 0.0325 0.083" rgba="0.4266 0.6409 0.4598 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.15 2.4165 0.637" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0725 0.0725 0.217" rgba="0.5133 0.2048 0.0609 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0725 0.0725 0.217" rgba="0.5133 0.2048 0.0609 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.88 2.015 0.8215" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.054 0.038 0.0215" rgba="0.98 0.8449 0.2751 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.054 0.038 0.0215" rgba="0.98 0.8449 0.2751 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.542 2.5 0.544" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.0395 0.0395 0.124" rgba="0.2057 0.558 0.8284 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.0395 0.0395 0.124" rgba="0.2057 0.558 0.8284 1"/>
    </body>
    <body name="ent30" mocap="true" pos="1.389 0.12 1.2565" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.0565 0.0565 0.0565" rgba="0.952 0.9743 0.9104 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.0565 0.0565 0.0565" rgba="0.952 0.9743 0.9104 1"/>
    </body>
    <body name="ent31" mocap="true" pos="1.389 0.237 1.3245" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.04 0.04 0.1245" rgba="0.1809 0.5189 0.8461 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.04 0.04 0.1245" rgba="0.1809 0.5189 0.8461 1"/>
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
    <text name="lacma.seed" data="48"/>
    <text name="lacma.size" data="3 3.25"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent06" data="Shelf"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=2"/>
    <text name="lacma.ent16" data="SoapBar on=ent00 spot=2"/>
    <text name="lacma.ent17" data="Cloth on=ent00 spot=1"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent03 spot=3"/>
    <text name="lacma.ent19" data="SprayBottle on=ent03 spot=1"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=3"/>
    <text name="lacma.ent21" data="TissueBox on=ent03 spot=4"/>
    <text name="lacma.ent22" data="Plunger on=ent02 spot=4"/>
    <text name="lacma.ent23" data="SoapBottle on=ent00 spot=3"/>
    <text name="lacma.ent24" data="DishSponge on=ent01 spot=3"/>
    <text name="lacma.ent25" data="SoapBar on=ent01 spot=1"/>
    <text name="lacma.ent26" data="SoapBottle on=ent03 spot=0"/>
    <text name="lacma.ent27" data="Plunger on=ent00 spot=5"/>
    <text name="lacma.ent28" data="DishSponge on=ent01 spot=4"/>
    <text name="lacma.ent29" data="SprayBottle on=ent00 spot=0"/>
    <text name="lacma.ent30" data="ToiletPaper on=ent06 spot=5"/>
    <text name="lacma.ent31" data="SprayBottle on=ent06 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2 1.25 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
