<mujoco model="bathroom_001">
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
    <light name="sun" directional="true" pos="1.875 1.5 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.875 1.5 0" size="0 0 0.05" rgba="0.7966 0.7439 0.7843 1"/>
    <geom name="wall_s" type="box" pos="1.875 -0.05 1.3" size="1.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8208 0.8676 0.7802 1"/>
    <geom name="wall_n" type="box" pos="1.875 3.05 1.3" size="1.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8208 0.8676 0.7802 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.5 1.3" size="0.05 1.5 1.3" contype="0" conaffinity="1" rgba="0.8208 0.8676 0.7802 1"/>
    <geom name="wall_e" type="box" pos="3.8 1.5 1.3" size="0.05 1.5 1.3" contype="0" conaffinity="1" rgba="0.8208 0.8676 0.7802 1"/>
    <geom name="ceiling" type="box" pos="1.875 1.5 2.65" size="1.975 1.6 0.05" group="1" rgba="0.8618 0.9109 0.8192 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="1.4 2.696 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1173 0.204 0.21" rgba="0.9442 0.9435 0.9185 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.204 0.375" size="0.1955 0.1 0.375" rgba="0.7553 0.7548 0.7348 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.1955 0.304 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="3.1 2.6735 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.474 0.3265 0.4" rgba="0.8796 0.9087 0.8733 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2665 0.46" size="0.474 0.06 0.46" rgba="0.7037 0.727 0.6986 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.474 0.3265 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3.3415 1.2 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.817 0.4085 0.075" rgba="0.98 0.98 0.9698 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.3585 0.275" size="0.817 0.05 0.275" rgba="0.784 0.784 0.7758 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.817 0.4085 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.277 2 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.9505 0.277 0.44" rgba="0.7167 0.7354 0.6431 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.9505 0.277 0.02" rgba="0.5734 0.5883 0.5145 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.9505 0.277 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.4 0.1855 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1855 0.1855 0.26" rgba="0.2469 0.4255 0.2334 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.167 0.167 0.015" rgba="0.1975 0.3404 0.1867 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1855 0.1855 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.068 0.55 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 -0.048 0.85" size="0.227 0.02 0.25" rgba="0.761 0.7757 0.7384 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.227 0.068 0.02" rgba="0.6088 0.6206 0.5907 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.227 0.068 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="1.25 0.282 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.267 0.425" size="0.338 0.015 0.425" rgba="0.6774 0.5542 0.4363 1"/>
      <geom name="ent10_left" type="box" pos="-0.323 0 0.425" size="0.015 0.282 0.425" rgba="0.6774 0.5542 0.4363 1"/>
      <geom name="ent10_right" type="box" pos="0.323 0 0.425" size="0.015 0.282 0.425" rgba="0.6774 0.5542 0.4363 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.308 0.252 0.015" rgba="0.6774 0.5542 0.4363 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.308 0.252 0.015" rgba="0.6774 0.5542 0.4363 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.338 0.282 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.338 0.282 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.94" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.338 0.015 0.425" size="0.338 0.015 0.425" rgba="0.5758 0.4711 0.3708 1" mass="1"/>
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
    <body name="ent13" pos="2.5 0.273 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.258 0.35" size="0.3 0.015 0.35" rgba="0.5785 0.3893 0.3175 1"/>
      <geom name="ent13_left" type="box" pos="-0.285 0 0.35" size="0.015 0.273 0.35" rgba="0.5785 0.3893 0.3175 1"/>
      <geom name="ent13_right" type="box" pos="0.285 0 0.35" size="0.015 0.273 0.35" rgba="0.5785 0.3893 0.3175 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.27 0.243 0.015" rgba="0.5785 0.3893 0.3175 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.27 0.243 0.015" rgba="0.5785 0.3893 0.3175 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.3 0.273 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.288 0.35" size="0.3 0.015 0.35" rgba="0.4917 0.3309 0.2698 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.24 0.243 0.015" rgba="0.4049 0.2725 0.2222 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="3.1 2.7467 0.9635" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0435 0.109 0.1635" rgba="0.7788 0.7753 0.7965 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0435 0.109 0.1635" rgba="0.7788 0.7753 0.7965 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.277 2.7921 0.9335" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.041 0.0275 0.0135" rgba="0.9677 0.7331 0.8654 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.041 0.0275 0.0135" rgba="0.9677 0.7331 0.8654 1"/>
    </body>
    <body name="ent17" mocap="true" pos="3.1123 1.7447 0.16" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.1235 0.1235 0.01" rgba="0.5216 0.2711 0.5203 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.1235 0.1235 0.01" rgba="0.5216 0.2711 0.5203 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.4586 2.596 0.4775" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.0575 0.0575 0.0575" rgba="0.98 0.9085 0.98 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.0575 0.0575 0.0575" rgba="0.98 0.9085 0.98 1"/>
    </body>
    <body name="ent19" mocap="true" pos="1.4586 2.732 0.533" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.036 0.036 0.113" rgba="0.2407 0.5389 0.8977 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.036 0.036 0.113" rgba="0.2407 0.5389 0.8977 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.068 0.5878 1.2615" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.1435 0.024 0.1915" rgba="0.267 0.5525 0.8388 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.1435 0.024 0.1915" rgba="0.267 0.5525 0.8388 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.1123 0.6553 0.3615" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0705 0.0705 0.2115" rgba="0.4246 0.1379 0.0465 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0705 0.0705 0.2115" rgba="0.4246 0.1379 0.0465 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.277 1.5247 1.0105" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.035 0.035 0.0905" rgba="0.3686 0.6356 0.3815 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.035 0.035 0.0905" rgba="0.3686 0.6356 0.3815 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.277 1.2079 0.939" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.048 0.0335 0.019" rgba="0.9226 0.8247 0.2612 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.048 0.0335 0.019" rgba="0.9226 0.8247 0.2612 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.3414 2.732 0.5645" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.058 0.058 0.1445" rgba="0.1539 0.588 0.2519 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.058 0.058 0.1445" rgba="0.1539 0.588 0.2519 1"/>
    </body>
    <body name="ent25" mocap="true" pos="1.4586 2.46 0.473" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.053 0.053 0.053" rgba="0.98 0.98 0.9099 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.053 0.053 0.053" rgba="0.98 0.98 0.9099 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.277 2.1584 0.975" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.11 0.066 0.055" rgba="0.5258 0.6957 0.7832 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.11 0.066 0.055" rgba="0.5258 0.6957 0.7832 1"/>
    </body>
    <body name="ent27" mocap="true" pos="3.4708 0.6553 0.382" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0775 0.0775 0.232" rgba="0.4989 0.2157 0.1031 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0775 0.0775 0.232" rgba="0.4989 0.2157 0.1031 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.277 1.8416 1.0045" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.033 0.033 0.0845" rgba="0.3463 0.6391 0.4206 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.033 0.033 0.0845" rgba="0.3463 0.6391 0.4206 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.277 2.4753 0.9305" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.132 0.132 0.0105" rgba="0.5977 0.2974 0.619 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.132 0.132 0.0105" rgba="0.5977 0.2974 0.619 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.416 2.7467 0.8195" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.049 0.0345 0.0195" rgba="0.98 0.7828 0.1785 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.049 0.0345 0.0195" rgba="0.98 0.7828 0.1785 1"/>
    </body>
    <body name="ent31" mocap="true" pos="3.1123 1.2 0.1595" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.119 0.119 0.0095" rgba="0.6158 0.333 0.5268 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.119 0.119 0.0095" rgba="0.6158 0.333 0.5268 1"/>
    </body>
    <body name="ent32" mocap="true" pos="1.3414 2.46 0.5185" euler="0 0 3.1416">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.0385 0.0385 0.0985" rgba="0.4684 0.7426 0.3979 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.0385 0.0385 0.0985" rgba="0.4684 0.7426 0.3979 1"/>
    </body>
    <body name="ent33" mocap="true" pos="3.416 2.4802 0.822" euler="0 0 3.1416">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.0545 0.038 0.022" rgba="0.877 0.9096 0.1847 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.0545 0.038 0.022" rgba="0.877 0.9096 0.1847 1"/>
    </body>
    <body name="ent34" mocap="true" pos="3.4708 1.2 0.354" euler="0 0 1.5708">
      <geom name="ent34_box" type="box" pos="0 0 -50" size="0.068 0.068 0.204" rgba="0.5674 0.1449 0.091 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 0" size="0.068 0.068 0.204" rgba="0.5674 0.1449 0.091 1"/>
    </body>
    <body name="ent35" mocap="true" pos="1.3414 2.596 0.5055" euler="0 0 3.1416">
      <geom name="ent35_box" type="box" pos="0 0 -50" size="0.0335 0.0335 0.0855" rgba="0.3436 0.6784 0.4584 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 0" size="0.0335 0.0335 0.0855" rgba="0.3436 0.6784 0.4584 1"/>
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
    <text name="lacma.seed" data="1"/>
    <text name="lacma.size" data="3.75 3"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=3"/>
    <text name="lacma.ent16" data="SoapBar on=ent03 spot=4"/>
    <text name="lacma.ent17" data="Cloth on=ent02 spot=2"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent00 spot=2"/>
    <text name="lacma.ent19" data="SprayBottle on=ent00 spot=4"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=0"/>
    <text name="lacma.ent21" data="Plunger on=ent02 spot=1"/>
    <text name="lacma.ent22" data="SoapBottle on=ent03 spot=3"/>
    <text name="lacma.ent23" data="DishSponge on=ent03 spot=5"/>
    <text name="lacma.ent24" data="ScrubBrush on=ent00 spot=5"/>
    <text name="lacma.ent25" data="ToiletPaper on=ent00 spot=0"/>
    <text name="lacma.ent26" data="TissueBox on=ent03 spot=0"/>
    <text name="lacma.ent27" data="Plunger on=ent02 spot=4"/>
    <text name="lacma.ent28" data="SoapBottle on=ent03 spot=1"/>
    <text name="lacma.ent29" data="Cloth on=ent03 spot=2"/>
    <text name="lacma.ent30" data="DishSponge on=ent01 spot=4"/>
    <text name="lacma.ent31" data="Cloth on=ent02 spot=0"/>
    <text name="lacma.ent32" data="SoapBottle on=ent00 spot=1"/>
    <text name="lacma.ent33" data="DishSponge on=ent01 spot=1"/>
    <text name="lacma.ent34" data="Plunger on=ent02 spot=3"/>
    <text name="lacma.ent35" data="SoapBottle on=ent00 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.5 1.25 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
