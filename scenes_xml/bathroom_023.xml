<mujoco model="bathroom_023">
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
    <light name="sun" directional="true" pos="1.75 1.75 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.75 1.75 0" size="0 0 0.05" rgba="0.8311 0.8597 0.7697 1"/>
    <geom name="wall_s" type="box" pos="1.75 -0.05 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8569 0.8869 0.7658 1"/>
    <geom name="wall_n" type="box" pos="1.75 3.55 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8569 0.8869 0.7658 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.75 1.3" size="0.05 1.75 1.3" contype="0" conaffinity="1" rgba="0.8569 0.8869 0.7658 1"/>
    <geom name="wall_e" type="box" pos="3.55 1.75 1.3" size="0.05 1.75 1.3" contype="0" conaffinity="1" rgba="0.8569 0.8869 0.7658 1"/>
    <geom name="ceiling" type="box" pos="1.75 1.75 2.65" size="1.85 1.85 0.05" group="1" rgba="0.8997 0.9313 0.8041 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.329 0.35 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1269 0.229 0.21" rgba="0.9019 0.96 0.9238 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.229 0.375" size="0.2115 0.1 0.375" rgba="0.7216 0.768 0.7391 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.2115 0.329 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="3.225 3 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.399 0.275 0.4" rgba="0.9077 0.887 0.843 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.215 0.46" size="0.399 0.06 0.46" rgba="0.7261 0.7096 0.6744 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.399 0.275 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.95 3.0595 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.8815 0.4405 0.075" rgba="0.9421 0.9412 0.9085 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.3905 0.275" size="0.8815 0.05 0.275" rgba="0.7537 0.7529 0.7268 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.8815 0.4405 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="1.65 0.2715 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.7475 0.2715 0.44" rgba="0.7548 0.7241 0.7786 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.7475 0.2715 0.02" rgba="0.6039 0.5793 0.6229 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.7475 0.2715 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.1845 0.9 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1845 0.1845 0.26" rgba="0.3188 0.3685 0.2657 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1661 0.1661 0.015" rgba="0.2551 0.2948 0.2126 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1845 0.1845 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.0635 1.5 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 -0.0435 0.85" size="0.211 0.02 0.25" rgba="0.6938 0.6353 0.6748 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.211 0.0635 0.02" rgba="0.5551 0.5082 0.5398 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.211 0.0635 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3.26 1.15 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.225 0.425" size="0.288 0.015 0.425" rgba="0.6471 0.541 0.3488 1"/>
      <geom name="ent10_left" type="box" pos="-0.273 0 0.425" size="0.015 0.24 0.425" rgba="0.6471 0.541 0.3488 1"/>
      <geom name="ent10_right" type="box" pos="0.273 0 0.425" size="0.015 0.24 0.425" rgba="0.6471 0.541 0.3488 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.258 0.21 0.015" rgba="0.6471 0.541 0.3488 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.258 0.21 0.015" rgba="0.6471 0.541 0.3488 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.288 0.24 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.288 0.24 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.15" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.288 0.015 0.425" size="0.288 0.015 0.425" rgba="0.5501 0.4599 0.2965 1" mass="1"/>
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
    <body name="ent13" pos="2.4 3.2675 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.2175 0.35" size="0.256 0.015 0.35" rgba="0.618 0.4899 0.3032 1"/>
      <geom name="ent13_left" type="box" pos="-0.241 0 0.35" size="0.015 0.2325 0.35" rgba="0.618 0.4899 0.3032 1"/>
      <geom name="ent13_right" type="box" pos="0.241 0 0.35" size="0.015 0.2325 0.35" rgba="0.618 0.4899 0.3032 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.226 0.2025 0.015" rgba="0.618 0.4899 0.3032 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.226 0.2025 0.015" rgba="0.618 0.4899 0.3032 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.256 0.2325 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2475 0.35" size="0.256 0.015 0.35" rgba="0.5253 0.4164 0.2578 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.196 0.2025 0.015" rgba="0.4326 0.3429 0.2123 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="3.0575 2.734 0.956" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0415 0.104 0.156" rgba="0.673 0.7665 0.7317 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0415 0.104 0.156" rgba="0.673 0.7665 0.7317 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.0575 3.266 0.816" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.0475 0.032 0.016" rgba="0.8855 0.7442 0.7937 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.0475 0.032 0.016" rgba="0.8855 0.7442 0.7937 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.1483 0.4072 0.9295" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.118 0.118 0.0095" rgba="0.595 0.24 0.6375 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.118 0.118 0.0095" rgba="0.595 0.24 0.6375 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.1517 0.4072 0.98" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.06 0.06 0.06" rgba="0.9198 0.98 0.9555 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.06 0.06 0.06" rgba="0.9198 0.98 0.9555 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.1483 0.1358 1.04" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.0385 0.0385 0.12" rgba="0.2105 0.4312 0.8623 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.0385 0.0385 0.12" rgba="0.2105 0.4312 0.8623 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.0635 1.4648 1.258" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.141 0.0235 0.188" rgba="0.2284 0.6355 0.8181 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.141 0.0235 0.188" rgba="0.2284 0.6355 0.8181 1"/>
    </body>
    <body name="ent21" mocap="true" pos="1.65 0.1358 1.0785" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.0635 0.0635 0.1585" rgba="0.2479 0.6042 0.3354 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.0635 0.0635 0.1585" rgba="0.2479 0.6042 0.3354 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.2763 0.2865 0.5545" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.043 0.043 0.1345" rgba="0.2495 0.5441 0.9039 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.043 0.043 0.1345" rgba="0.2495 0.5441 0.9039 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.95 3.2048 0.3795" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0765 0.0765 0.2295" rgba="0.5036 0.1916 0.0429 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0765 0.0765 0.2295" rgba="0.5036 0.1916 0.0429 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.65 0.4072 0.93" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.127 0.127 0.01" rgba="0.5976 0.2955 0.6608 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.127 0.127 0.01" rgba="0.5976 0.2955 0.6608 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.95 2.8142 0.2145" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0325 0.0325 0.0645" rgba="0.98 0.8798 0.7538 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0325 0.0325 0.0645" rgba="0.98 0.8798 0.7538 1"/>
    </body>
    <body name="ent26" mocap="true" pos="1.1517 0.1358 0.9905" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0355 0.0355 0.0705" rgba="0.9136 0.9181 0.7273 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0355 0.0355 0.0705" rgba="0.9136 0.9181 0.7273 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.5817 0.4135 0.47" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.05 0.05 0.05" rgba="0.98 0.98 0.98 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.05 0.05 0.05" rgba="0.98 0.98 0.98 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.5817 0.2865 0.478" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.058 0.058 0.058" rgba="0.98 0.98 0.9132 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.058 0.058 0.058" rgba="0.98 0.98 0.9132 1"/>
    </body>
    <body name="ent29" mocap="true" pos="1.5377 2.8142 0.2175" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.0335 0.0335 0.0675" rgba="0.98 0.8928 0.8115 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.0335 0.0335 0.0675" rgba="0.98 0.8928 0.8115 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.3623 2.8142 0.16" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.1275 0.1275 0.01" rgba="0.5272 0.2968 0.5231 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.1275 0.1275 0.01" rgba="0.5272 0.2968 0.5231 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.2763 0.4135 0.504" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.033 0.033 0.084" rgba="0.4628 0.6614 0.3963 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.033 0.033 0.084" rgba="0.4628 0.6614 0.3963 1"/>
    </body>
    <body name="ent32" mocap="true" pos="3.0575 3 0.816" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.0475 0.0315 0.016" rgba="0.9653 0.7358 0.7363 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.0475 0.0315 0.016" rgba="0.9653 0.7358 0.7363 1"/>
    </body>
    <body name="ent33" mocap="true" pos="3.2725 3 0.8145" euler="0 0 1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.043 0.0285 0.0145" rgba="0.8951 0.7484 0.7252 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.043 0.0285 0.0145" rgba="0.8951 0.7484 0.7252 1"/>
    </body>
    <body name="ent34" mocap="true" pos="0.429 0.2865 0.4805" euler="0 0 -1.5708">
      <geom name="ent34_box" type="box" pos="0 0 -50" size="0.0605 0.0605 0.0605" rgba="0.9397 0.8936 0.98 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 0" size="0.0605 0.0605 0.0605" rgba="0.9397 0.8936 0.98 1"/>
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
    <text name="lacma.seed" data="23"/>
    <text name="lacma.size" data="3.5 3.5"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=1"/>
    <text name="lacma.ent16" data="SoapBar on=ent01 spot=2"/>
    <text name="lacma.ent17" data="Cloth on=ent03 spot=2"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent03 spot=1"/>
    <text name="lacma.ent19" data="SprayBottle on=ent03 spot=5"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=1"/>
    <text name="lacma.ent21" data="ScrubBrush on=ent03 spot=3"/>
    <text name="lacma.ent22" data="SprayBottle on=ent00 spot=5"/>
    <text name="lacma.ent23" data="Plunger on=ent02 spot=3"/>
    <text name="lacma.ent24" data="Cloth on=ent03 spot=0"/>
    <text name="lacma.ent25" data="Candle on=ent02 spot=0"/>
    <text name="lacma.ent26" data="Candle on=ent03 spot=4"/>
    <text name="lacma.ent27" data="ToiletPaper on=ent00 spot=0"/>
    <text name="lacma.ent28" data="ToiletPaper on=ent00 spot=1"/>
    <text name="lacma.ent29" data="Candle on=ent02 spot=1"/>
    <text name="lacma.ent30" data="Cloth on=ent02 spot=2"/>
    <text name="lacma.ent31" data="SoapBottle on=ent00 spot=4"/>
    <text name="lacma.ent32" data="SoapBar on=ent01 spot=0"/>
    <text name="lacma.ent33" data="SoapBar on=ent01 spot=3"/>
    <text name="lacma.ent34" data="ToiletPaper on=ent00 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="0.75 2 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
