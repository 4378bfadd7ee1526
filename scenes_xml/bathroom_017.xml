<mujoco model="bathroom_017">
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
    <geom name="floor" type="plane" pos="2 1.875 0" size="0 0 0.05" rgba="0.78 0.7495 0.8453 1"/>
    <geom name="wall_s" type="box" pos="2 -0.05 1.3" size="2.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8426 0.8718 0.7804 1"/>
    <geom name="wall_n" type="box" pos="2 3.8 1.3" size="2.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8426 0.8718 0.7804 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.8426 0.8718 0.7804 1"/>
    <geom name="wall_e" type="box" pos="4.05 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.8426 0.8718 0.7804 1"/>
    <geom name="ceiling" type="box" pos="2 1.875 2.65" size="2.1 1.975 0.05" group="1" rgba="0.8848 0.9154 0.8195 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.339 2.1 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1308 0.239 0.21" rgba="0.98 0.9738 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.239 0.375" size="0.218 0.1 0.375" rgba="0.784 0.779 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.218 0.339 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="3.652 2.4 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.5055 0.348 0.4" rgba="0.8196 0.8198 0.9534 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.288 0.46" size="0.5055 0.06 0.46" rgba="0.6556 0.6558 0.7627 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.5055 0.348 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.347 0.85 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.6945 0.347 0.075" rgba="0.98 0.9714 0.98 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.297 0.275" size="0.6945 0.05 0.275" rgba="0.784 0.7771 0.784 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.6945 0.347 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.95 3.4475 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.828 0.3025 0.44" rgba="0.8389 0.7088 0.7731 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.828 0.3025 0.02" rgba="0.6711 0.567 0.6185 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.828 0.3025 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.2 0.166 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.166 0.166 0.26" rgba="0.2761 0.3833 0.2348 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1494 0.1494 0.015" rgba="0.2209 0.3066 0.1879 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.166 0.166 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.0655 2.7 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 -0.0455 0.85" size="0.218 0.02 0.25" rgba="0.7141 0.639 0.707 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.218 0.0655 0.02" rgba="0.5713 0.5112 0.5656 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.218 0.0655 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="1.2 0.169 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.435 0.169 0.58" rgba="0.6493 0.5306 0.4214 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.435 0.169 0.02" rgba="0.5194 0.4245 0.3371 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.435 0.169 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3 0.226 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.211 0.425" size="0.271 0.015 0.425" rgba="0.6265 0.5282 0.2865 1"/>
      <geom name="ent10_left" type="box" pos="-0.256 0 0.425" size="0.015 0.226 0.425" rgba="0.6265 0.5282 0.2865 1"/>
      <geom name="ent10_right" type="box" pos="0.256 0 0.425" size="0.015 0.226 0.425" rgba="0.6265 0.5282 0.2865 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.241 0.196 0.015" rgba="0.6265 0.5282 0.2865 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.241 0.196 0.015" rgba="0.6265 0.5282 0.2865 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.271 0.226 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.271 0.226 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.91" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.271 0.015 0.425" size="0.271 0.015 0.425" rgba="0.5325 0.4489 0.2435 1" mass="1"/>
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
    <body name="ent13" pos="2.2 3.5035 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.2315 0.35" size="0.271 0.015 0.35" rgba="0.4808 0.4407 0.3064 1"/>
      <geom name="ent13_left" type="box" pos="-0.256 0 0.35" size="0.015 0.2465 0.35" rgba="0.4808 0.4407 0.3064 1"/>
      <geom name="ent13_right" type="box" pos="0.256 0 0.35" size="0.015 0.2465 0.35" rgba="0.4808 0.4407 0.3064 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.241 0.2165 0.015" rgba="0.4808 0.4407 0.3064 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.241 0.2165 0.015" rgba="0.4808 0.4407 0.3064 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.271 0.2465 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2615 0.35" size="0.271 0.015 0.35" rgba="0.4087 0.3746 0.2604 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.211 0.2165 0.015" rgba="0.3365 0.3085 0.2145 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="3.448 2.4 0.9555" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0415 0.1035 0.1555" rgba="0.7651 0.775 0.777 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0415 0.1035 0.1555" rgba="0.7651 0.775 0.777 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.448 2.063 0.8155" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.046 0.0305 0.0155" rgba="0.9525 0.6701 0.7955 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.046 0.0305 0.0155" rgba="0.9525 0.6701 0.7955 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.398 3.2962 0.93" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.1245 0.1245 0.01" rgba="0.6296 0.2572 0.5998 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.1245 0.1245 0.01" rgba="0.6296 0.2572 0.5998 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.49 0.2535 1.2505" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.0505 0.0505 0.0505" rgba="0.8966 0.9459 0.9541 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.0505 0.0505 0.0505" rgba="0.8966 0.9459 0.9541 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.5983 2.0346 0.537" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.0375 0.0375 0.117" rgba="0.1219 0.4235 0.9068 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.0375 0.0375 0.117" rgba="0.1219 0.4235 0.9068 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.0655 2.7363 1.2655" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.1465 0.0245 0.1955" rgba="0.2345 0.6167 0.8368 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.1465 0.0245 0.1955" rgba="0.2345 0.6167 0.8368 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.2485 0.85 0.2165" euler="0 0 -1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0335 0.0335 0.0665" rgba="0.8814 0.9314 0.6964 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0335 0.0335 0.0665" rgba="0.8814 0.9314 0.6964 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.5455 0.85 0.219" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0345 0.0345 0.069" rgba="0.9667 0.8224 0.7201 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0345 0.0345 0.069" rgba="0.9667 0.8224 0.7201 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.439 2.0346 0.4735" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0535 0.0535 0.0535" rgba="0.9255 0.9379 0.98 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0535 0.0535 0.0535" rgba="0.9255 0.9379 0.98 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.502 3.2962 0.931" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.137 0.137 0.011" rgba="0.5832 0.2303 0.54 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.137 0.137 0.011" rgba="0.5832 0.2303 0.54 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.95 3.5988 0.9395" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0495 0.0345 0.0195" rgba="0.9633 0.8384 0.1904 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0495 0.0345 0.0195" rgba="0.9633 0.8384 0.1904 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.2485 0.387 0.3605" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.07 0.07 0.2105" rgba="0.553 0.1611 0.1356 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.07 0.07 0.2105" rgba="0.553 0.1611 0.1356 1"/>
    </body>
    <body name="ent27" mocap="true" pos="1.502 3.5988 1.0325" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.036 0.036 0.1125" rgba="0.2018 0.5137 0.8951 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.036 0.036 0.1125" rgba="0.2018 0.5137 0.8951 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.5455 0.387 0.367" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0725 0.0725 0.217" rgba="0.5602 0.2064 0.1076 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0725 0.0725 0.217" rgba="0.5602 0.2064 0.1076 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.2797 2.0346 0.556" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0545 0.0545 0.136" rgba="0.2669 0.5788 0.355 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0545 0.0545 0.136" rgba="0.2669 0.5788 0.355 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.398 3.5988 0.9665" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.093 0.0555 0.0465" rgba="0.65 0.8178 0.9126 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.093 0.0555 0.0465" rgba="0.65 0.8178 0.9126 1"/>
    </body>
    <body name="ent31" mocap="true" pos="1.2 0.0845 1.254" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.108 0.065 0.054" rgba="0.6112 0.7038 0.8547 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.108 0.065 0.054" rgba="0.6112 0.7038 0.8547 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.95 3.2962 0.968" euler="0 0 3.1416">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.0955 0.0575 0.048" rgba="0.6115 0.7597 0.8189 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.0955 0.0575 0.048" rgba="0.6115 0.7597 0.8189 1"/>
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
    <text name="lacma.seed" data="17"/>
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
    <text name="lacma.ent15" data="Faucet on=ent01 spot=0"/>
    <text name="lacma.ent16" data="SoapBar on=ent01 spot=1"/>
    <text name="lacma.ent17" data="Cloth on=ent03 spot=2"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent06 spot=2"/>
    <text name="lacma.ent19" data="SprayBottle on=ent00 spot=1"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=0"/>
    <text name="lacma.ent21" data="Candle on=ent02 spot=3"/>
    <text name="lacma.ent22" data="Candle on=ent02 spot=0"/>
    <text name="lacma.ent23" data="ToiletPaper on=ent00 spot=3"/>
    <text name="lacma.ent24" data="Cloth on=ent03 spot=1"/>
    <text name="lacma.ent25" data="DishSponge on=ent03 spot=3"/>
    <text name="lacma.ent26" data="Plunger on=ent02 spot=5"/>
    <text name="lacma.ent27" data="SprayBottle on=ent03 spot=4"/>
    <text name="lacma.ent28" data="Plunger on=ent02 spot=2"/>
    <text name="lacma.ent29" data="ScrubBrush on=ent00 spot=5"/>
    <text name="lacma.ent30" data="TissueBox on=ent03 spot=5"/>
    <text name="lacma.ent31" data="TissueBox on=ent06 spot=3"/>
    <text name="lacma.ent32" data="TissueBox on=ent03 spot=0"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.75 2 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
