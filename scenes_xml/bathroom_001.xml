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
    <light name="sun" directional="true" pos="2 1.625 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2 1.625 0" size="0 0 0.05" rgba="0.7448 0.8278 0.8137 1"/>
    <geom name="wall_s" type="box" pos="2 -0.05 1.3" size="2.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8174 0.7874 0.828 1"/>
    <geom name="wall_n" type="box" pos="2 3.3 1.3" size="2.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8174 0.7874 0.828 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.625 1.3" size="0.05 1.625 1.3" contype="0" conaffinity="1" rgba="0.8174 0.7874 0.828 1"/>
    <geom name="wall_e" type="box" pos="4.05 1.625 1.3" size="0.05 1.625 1.3" contype="0" conaffinity="1" rgba="0.8174 0.7874 0.828 1"/>
    <geom name="ceiling" type="box" pos="2 1.625 2.65" size="2.1 1.725 0.05" group="1" rgba="0.8583 0.8267 0.8695 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.6815 0.75 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.123 0.2185 0.21" rgba="0.9098 0.98 0.979 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.2185 0.375" size="0.205 0.1 0.375" rgba="0.7279 0.784 0.7832 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.205 0.3185 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="2.2 2.936 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.456 0.314 0.4" rgba="0.8233 0.8926 0.8487 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.254 0.46" size="0.456 0.06 0.46" rgba="0.6587 0.7141 0.679 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.456 0.314 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3.636 1.9 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.7275 0.364 0.075" rgba="0.9479 0.9612 0.9144 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.314 0.275" size="0.7275 0.05 0.275" rgba="0.7583 0.7689 0.7315 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.7275 0.364 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2.05 0.346 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.073 0.346 0.44" rgba="0.8502 0.7962 0.7968 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.073 0.346 0.02" rgba="0.6802 0.6369 0.6375 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.073 0.346 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.6 3.088 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.162 0.162 0.26" rgba="0.3694 0.3078 0.2477 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1458 0.1458 0.015" rgba="0.2955 0.2462 0.1982 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.162 0.162 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.0665 1.2 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 -0.0465 0.85" size="0.222 0.02 0.25" rgba="0.7368 0.6939 0.648 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.222 0.0665 0.02" rgba="0.5894 0.5551 0.5184 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.222 0.0665 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.251 0.6 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.236 0.425" size="0.3015 0.015 0.425" rgba="0.6425 0.5469 0.4117 1"/>
      <geom name="ent10_left" type="box" pos="-0.2865 0 0.425" size="0.015 0.251 0.425" rgba="0.6425 0.5469 0.4117 1"/>
      <geom name="ent10_right" type="box" pos="0.2865 0 0.425" size="0.015 0.251 0.425" rgba="0.6425 0.5469 0.4117 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2715 0.221 0.015" rgba="0.6425 0.5469 0.4117 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2715 0.221 0.015" rgba="0.6425 0.5469 0.4117 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.3015 0.251 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3015 0.251 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3015 0.015 0.425" size="0.3015 0.015 0.425" rgba="0.5461 0.4648 0.3499 1"/>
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
    <body name="ent13" pos="0.233 1.75 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.218 0.35" size="0.2565 0.015 0.35" rgba="0.5697 0.4565 0.2581 1"/>
      <geom name="ent13_left" type="box" pos="-0.2415 0 0.35" size="0.015 0.233 0.35" rgba="0.5697 0.4565 0.2581 1"/>
      <geom name="ent13_right" type="box" pos="0.2415 0 0.35" size="0.015 0.233 0.35" rgba="0.5697 0.4565 0.2581 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2265 0.203 0.015" rgba="0.5697 0.4565 0.2581 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2265 0.203 0.015" rgba="0.5697 0.4565 0.2581 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2565 0.233 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.248 0.35" size="0.2565 0.015 0.35" rgba="0.4842 0.388 0.2193 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.1965 0.203 0.015" rgba="0.3988 0.3196 0.1806 1"/>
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
    <body name="ent15" mocap="true" pos="1.864 2.742 0.9395" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.037 0.093 0.1395" rgba="0.783 0.6713 0.8161 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.037 0.093 0.1395" rgba="0.783 0.6713 0.8161 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.864 3.13 0.8165" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.049 0.0325 0.0165" rgba="0.98 0.631 0.8689 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.049 0.0325 0.0165" rgba="0.98 0.631 0.8689 1"/>
    </body>
    <body name="ent17" mocap="true" pos="3.88 1.2925 0.16" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.1255 0.1255 0.01" rgba="0.4874 0.2312 0.6457 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.1255 0.1255 0.01" rgba="0.4874 0.2312 0.6457 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.513 0.677 0.473" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.053 0.053 0.053" rgba="0.9267 0.9605 0.932 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.053 0.053 0.053" rgba="0.9267 0.9605 0.932 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.513 0.75 0.546" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.0405 0.0405 0.126" rgba="0.2769 0.5706 0.8608 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.0405 0.0405 0.126" rgba="0.2769 0.5706 0.8608 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.05 1.028 1.2555" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.139 0.023 0.1855" rgba="0.2973 0.5679 0.8772 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.139 0.023 0.1855" rgba="0.2973 0.5679 0.8772 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.392 1.9 0.2215" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0355 0.0355 0.0715" rgba="0.98 0.8424 0.7602 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0355 0.0355 0.0715" rgba="0.98 0.8424 0.7602 1"/>
    </body>
    <body name="ent22" mocap="true" pos="1.097 0.12 1.067" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0585 0.0585 0.147" rgba="0.1573 0.6599 0.2685 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0585 0.0585 0.147" rgba="0.1573 0.6599 0.2685 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.85 0.677 0.4705" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0505 0.0505 0.0505" rgba="0.9262 0.98 0.894 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0505 0.0505 0.0505" rgba="0.9262 0.98 0.894 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.05 0.12 0.995" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0375 0.0375 0.075" rgba="0.9616 0.9199 0.7666 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0375 0.0375 0.075" rgba="0.9616 0.9199 0.7666 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.083 1.2 1.258" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.141 0.0235 0.188" rgba="0.3547 0.5922 0.8408 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.141 0.0235 0.188" rgba="0.3547 0.5922 0.8408 1"/>
    </body>
    <body name="ent26" mocap="true" pos="2.05 0.572 0.995" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0375 0.0375 0.075" rgba="0.9373 0.8456 0.7953 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0375 0.0375 0.075" rgba="0.9373 0.8456 0.7953 1"/>
    </body>
    <body name="ent27" mocap="true" pos="3.003 0.572 0.972" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.1035 0.062 0.052" rgba="0.5516 0.7949 0.9196 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.1035 0.062 0.052" rgba="0.5516 0.7949 0.9196 1"/>
    </body>
    <body name="ent28" mocap="true" pos="3.85 0.823 0.436" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.048 0.032 0.016" rgba="0.9675 0.741 0.7988 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.048 0.032 0.016" rgba="0.9675 0.741 0.7988 1"/>
    </body>
    <body name="ent29" mocap="true" pos="3.85 0.75 0.5355" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.037 0.037 0.1155" rgba="0.2326 0.5225 0.8987 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.1155" rgba="0.2326 0.5225 0.8987 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.083 1.372 1.281" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.1585 0.0265 0.211" rgba="0.23 0.6459 0.7909 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.1585 0.0265 0.211" rgba="0.23 0.6459 0.7909 1"/>
    </body>
    <body name="ent31" mocap="true" pos="2.536 3.13 0.82" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.0505 0.035 0.02" rgba="0.9609 0.8727 0.1722 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.0505 0.035 0.02" rgba="0.9609 0.8727 0.1722 1"/>
    </body>
    <body name="ent32" mocap="true" pos="3.003 0.12 1.0175" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.038 0.038 0.0975" rgba="0.4346 0.7436 0.3298 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.038 0.038 0.0975" rgba="0.4346 0.7436 0.3298 1"/>
    </body>
    <body name="ent33" mocap="true" pos="1.097 0.572 1.009" euler="0 0 0">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.0345 0.0345 0.089" rgba="0.4341 0.6959 0.4105 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.0345 0.0345 0.089" rgba="0.4341 0.6959 0.4105 1"/>
    </body>
    <body name="ent34" mocap="true" pos="3.513 0.823 0.518" euler="0 0 1.5708">
      <geom name="ent34_box" type="box" pos="0 0 -50" size="0.038 0.038 0.098" rgba="0.3958 0.6789 0.4089 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 0" size="0.038 0.038 0.098" rgba="0.3958 0.6789 0.4089 1"/>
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
    <text name="lacma.seed" data="1"/>
    <text name="lacma.size" data="4 3.25"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=2"/>
    <text name="lacma.ent16" data="SoapBar on=ent01 spot=5"/>
    <text name="lacma.ent17" data="Cloth on=ent02 spot=4"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent00 spot=1"/>
    <text name="lacma.ent19" data="SprayBottle on=ent00 spot=0"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=5"/>
    <text name="lacma.ent21" data="Candle on=ent02 spot=0"/>
    <text name="lacma.ent22" data="ScrubBrush on=ent03 spot=4"/>
    <text name="lacma.ent23" data="ToiletPaper on=ent00 spot=4"/>
    <text name="lacma.ent24" data="Candle on=ent03 spot=3"/>
    <text name="lacma.ent25" data="HandTowel on=ent05 spot=0"/>
    <text name="lacma.ent26" data="Candle on=ent03 spot=0"/>
    <text name="lacma.ent27" data="TissueBox on=ent03 spot=2"/>
    <text name="lacma.ent28" data="SoapBar on=ent00 spot=5"/>
    <text name="lacma.ent29" data="SprayBottle on=ent00 spot=3"/>
    <text name="lacma.ent30" data="HandTowel on=ent05 spot=1"/>
    <text name="lacma.ent31" data="DishSponge on=ent01 spot=4"/>
    <text name="lacma.ent32" data="SoapBottle on=ent03 spot=5"/>
    <text name="lacma.ent33" data="SoapBottle on=ent03 spot=1"/>
    <text name="lacma.ent34" data="SoapBottle on=ent00 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.5 1.75 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
