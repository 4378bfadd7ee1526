<mujoco model="bathroom_044">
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
    <light name="sun" directional="true" pos="2 1.75 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2 1.75 0" size="0 0 0.05" rgba="0.7553 0.7471 0.7813 1"/>
    <geom name="wall_s" type="box" pos="2 -0.05 1.3" size="2.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8476 0.8845 0.819 1"/>
    <geom name="wall_n" type="box" pos="2 3.55 1.3" size="2.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8476 0.8845 0.819 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.75 1.3" size="0.05 1.75 1.3" contype="0" conaffinity="1" rgba="0.8476 0.8845 0.819 1"/>
    <geom name="wall_e" type="box" pos="4.05 1.75 1.3" size="0.05 1.75 1.3" contype="0" conaffinity="1" rgba="0.8476 0.8845 0.819 1"/>
    <geom name="ceiling" type="box" pos="2 1.75 2.65" size="2.1 1.85 0.05" group="1" rgba="0.89 0.9287 0.86 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.45 0.394 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1518 0.294 0.21" rgba="0.9431 0.9359 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.294 0.375" size="0.253 0.1 0.375" rgba="0.7544 0.7487 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.253 0.394 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.2795 0.5 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.406 0.2795 0.4" rgba="0.7955 0.8068 0.8721 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2195 0.46" size="0.406 0.06 0.46" rgba="0.6364 0.6454 0.6977 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.406 0.2795 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3.558 2 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.884 0.442 0.075" rgba="0.9246 0.9476 0.8901 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.392 0.275" size="0.884 0.05 0.275" rgba="0.7396 0.7581 0.7121 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.884 0.442 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.314 2.65 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.713 0.314 0.44" rgba="0.8451 0.8063 0.7551 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.713 0.314 0.02" rgba="0.6761 0.6451 0.6041 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.713 0.314 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.6 3.3265 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1735 0.1735 0.26" rgba="0.2297 0.3783 0.3282 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1561 0.1561 0.015" rgba="0.1838 0.3026 0.2626 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1735 0.1735 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="2.35 3.4375 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 -0.0425 0.85" size="0.2075 0.02 0.25" rgba="0.6587 0.7149 0.7364 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.2075 0.0625 0.02" rgba="0.5269 0.5719 0.5891 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.2075 0.0625 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="1.6 0.1725 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.443 0.1725 0.58" rgba="0.7014 0.5749 0.4897 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.443 0.1725 0.02" rgba="0.5612 0.4599 0.3917 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.443 0.1725 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="1.4 3.2845 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.2005 0.425" size="0.2585 0.015 0.425" rgba="0.5696 0.4419 0.3269 1"/>
      <geom name="ent10_left" type="box" pos="-0.2435 0 0.425" size="0.015 0.2155 0.425" rgba="0.5696 0.4419 0.3269 1"/>
      <geom name="ent10_right" type="box" pos="0.2435 0 0.425" size="0.015 0.2155 0.425" rgba="0.5696 0.4419 0.3269 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2285 0.1855 0.015" rgba="0.5696 0.4419 0.3269 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2285 0.1855 0.015" rgba="0.5696 0.4419 0.3269 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.2585 0.2155 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2585 0.2155 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.74" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2585 0.015 0.425" size="0.2585 0.015 0.425" rgba="0.4841 0.3757 0.2779 1" mass="1"/>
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
    <body name="ent13" pos="0.258 1.6 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.243 0.35" size="0.2835 0.015 0.35" rgba="0.4983 0.4687 0.3681 1"/>
      <geom name="ent13_left" type="box" pos="-0.2685 0 0.35" size="0.015 0.258 0.35" rgba="0.4983 0.4687 0.3681 1"/>
      <geom name="ent13_right" type="box" pos="0.2685 0 0.35" size="0.015 0.258 0.35" rgba="0.4983 0.4687 0.3681 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2535 0.228 0.015" rgba="0.4983 0.4687 0.3681 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2535 0.228 0.015" rgba="0.4983 0.4687 0.3681 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2835 0.258 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.273 0.35" size="0.2835 0.015 0.35" rgba="0.4236 0.3984 0.3129 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2235 0.228 0.015" rgba="0.3488 0.3281 0.2577 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.2297 0.7707 0.9435" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0385 0.0955 0.1435" rgba="0.7703 0.8155 0.755 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0385 0.0955 0.1435" rgba="0.7703 0.8155 0.755 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.4493 0.7707 0.814" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.0415 0.0275 0.014" rgba="0.8801 0.7712 0.862 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.0415 0.0275 0.014" rgba="0.8801 0.7712 0.862 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.157 2.1747 0.93" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.126 0.126 0.01" rgba="0.6267 0.316 0.6741 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.126 0.126 0.01" rgba="0.6267 0.316 0.6741 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.8953 0.2587 1.2505" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.0505 0.0505 0.0505" rgba="0.9156 0.98 0.98 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.0505 0.0505 0.0505" rgba="0.9156 0.98 0.98 1"/>
    </body>
    <body name="ent19" mocap="true" pos="1.3047 0.2587 1.3235" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.0395 0.0395 0.1235" rgba="0.1255 0.4302 0.943 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.0395 0.0395 0.1235" rgba="0.1255 0.4302 0.943 1"/>
    </body>
    <body name="ent20" mocap="true" pos="2.3154 3.4375 1.2635" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.145 0.024 0.1935" rgba="0.3099 0.5217 0.7801 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.145 0.024 0.1935" rgba="0.3099 0.5217 0.7801 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.471 3.1253 0.929" euler="0 0 -1.5708">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.114 0.114 0.009" rgba="0.533 0.3053 0.6698 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.114 0.114 0.009" rgba="0.533 0.3053 0.6698 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.312 2.5893 0.215" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0325 0.0325 0.065" rgba="0.8933 0.8324 0.7098 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0325 0.0325 0.065" rgba="0.8933 0.8324 0.7098 1"/>
    </body>
    <body name="ent23" mocap="true" pos="1.3047 0.0863 1.289" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0345 0.0345 0.089" rgba="0.3438 0.7432 0.4316 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0345 0.0345 0.089" rgba="0.3438 0.7432 0.4316 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.157 2.65 0.9405" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.051 0.036 0.0205" rgba="0.9593 0.9201 0.1487 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.051 0.036 0.0205" rgba="0.9593 0.9201 0.1487 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.5259 0.298 0.4345" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0435 0.029 0.0145" rgba="0.98 0.7598 0.872 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0435 0.029 0.0145" rgba="0.98 0.7598 0.872 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.4493 0.5 0.82" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.0495 0.035 0.02" rgba="0.98 0.862 0.2383 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.0495 0.035 0.02" rgba="0.98 0.862 0.2383 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.4493 0.2293 0.816" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.0485 0.0325 0.016" rgba="0.9391 0.6524 0.764 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.0485 0.0325 0.016" rgba="0.9391 0.6524 0.764 1"/>
    </body>
    <body name="ent28" mocap="true" pos="3.312 2 0.217" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0335 0.0335 0.067" rgba="0.9074 0.8613 0.7476 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0335 0.0335 0.067" rgba="0.9074 0.8613 0.7476 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.471 2.1747 1.049" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.0415 0.0415 0.129" rgba="0.185 0.4453 0.8816 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.0415 0.0415 0.129" rgba="0.185 0.4453 0.8816 1"/>
    </body>
    <body name="ent30" mocap="true" pos="2.5259 0.494 0.434" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0415 0.0275 0.014" rgba="0.98 0.747 0.745 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0415 0.0275 0.014" rgba="0.98 0.747 0.745 1"/>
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
    <text name="lacma.seed" data="44"/>
    <text name="lacma.size" data="4 3.5"/>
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
    <text name="lacma.ent16" data="SoapBar on=ent01 spot=1"/>
    <text name="lacma.ent17" data="Cloth on=ent03 spot=5"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent06 spot=2"/>
    <text name="lacma.ent19" data="SprayBottle on=ent06 spot=1"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=1"/>
    <text name="lacma.ent21" data="Cloth on=ent03 spot=1"/>
    <text name="lacma.ent22" data="Candle on=ent02 spot=2"/>
    <text name="lacma.ent23" data="SoapBottle on=ent06 spot=4"/>
    <text name="lacma.ent24" data="DishSponge on=ent03 spot=3"/>
    <text name="lacma.ent25" data="SoapBar on=ent00 spot=5"/>
    <text name="lacma.ent26" data="DishSponge on=ent01 spot=0"/>
    <text name="lacma.ent27" data="SoapBar on=ent01 spot=2"/>
    <text name="lacma.ent28" data="Candle on=ent02 spot=0"/>
    <text name="lacma.ent29" data="SprayBottle on=ent03 spot=2"/>
    <text name="lacma.ent30" data="SoapBar on=ent00 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.75 1.75 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
