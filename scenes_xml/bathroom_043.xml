<mujoco model="bathroom_043">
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
    <geom name="floor" type="plane" pos="1.75 1.75 0" size="0 0 0.05" rgba="0.8345 0.842 0.7685 1"/>
    <geom name="wall_s" type="box" pos="1.75 -0.05 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8433 0.8069 0.8181 1"/>
    <geom name="wall_n" type="box" pos="1.75 3.55 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8433 0.8069 0.8181 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.75 1.3" size="0.05 1.75 1.3" contype="0" conaffinity="1" rgba="0.8433 0.8069 0.8181 1"/>
    <geom name="wall_e" type="box" pos="3.55 1.75 1.3" size="0.05 1.75 1.3" contype="0" conaffinity="1" rgba="0.8433 0.8069 0.8181 1"/>
    <geom name="ceiling" type="box" pos="1.75 1.75 2.65" size="1.85 1.85 0.05" group="1" rgba="0.8854 0.8473 0.859 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.18 2.8 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1233 0.22 0.21" rgba="0.9346 0.98 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.22 0.375" size="0.2055 0.1 0.375" rgba="0.7477 0.784 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.2055 0.32 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.289 2.1 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.42 0.289 0.4" rgba="0.871 0.9078 0.8842 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.229 0.46" size="0.42 0.06 0.46" rgba="0.6968 0.7263 0.7073 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.42 0.289 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.8 3.145 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.7105 0.355 0.075" rgba="0.9009 0.9616 0.9066 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.305 0.275" size="0.7105 0.05 0.275" rgba="0.7207 0.7693 0.7253 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.7105 0.355 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2 0.3445 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.341 0.3445 0.44" rgba="0.7873 0.793 0.6824 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.341 0.3445 0.02" rgba="0.6299 0.6344 0.5459 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.341 0.3445 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.2 3.3035 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1965 0.1965 0.26" rgba="0.2305 0.4205 0.3744 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1769 0.1769 0.015" rgba="0.1844 0.3364 0.2995 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1965 0.1965 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="3.4425 2.1 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 -0.0375 0.85" size="0.1925 0.02 0.25" rgba="0.6401 0.6825 0.7065 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.1925 0.0575 0.02" rgba="0.5121 0.546 0.5652 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.1925 0.0575 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.234 0.8 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.219 0.425" size="0.281 0.015 0.425" rgba="0.6181 0.474 0.3762 1"/>
      <geom name="ent10_left" type="box" pos="-0.266 0 0.425" size="0.015 0.234 0.425" rgba="0.6181 0.474 0.3762 1"/>
      <geom name="ent10_right" type="box" pos="0.266 0 0.425" size="0.015 0.234 0.425" rgba="0.6181 0.474 0.3762 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.251 0.204 0.015" rgba="0.6181 0.474 0.3762 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.251 0.204 0.015" rgba="0.6181 0.474 0.3762 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.281 0.234 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.281 0.234 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.281 0.015 0.425" size="0.281 0.015 0.425" rgba="0.5254 0.4029 0.3198 1"/>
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
    <body name="ent13" pos="3.2445 1.35 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2405 0.35" size="0.281 0.015 0.35" rgba="0.5724 0.3708 0.2652 1"/>
      <geom name="ent13_left" type="box" pos="-0.266 0 0.35" size="0.015 0.2555 0.35" rgba="0.5724 0.3708 0.2652 1"/>
      <geom name="ent13_right" type="box" pos="0.266 0 0.35" size="0.015 0.2555 0.35" rgba="0.5724 0.3708 0.2652 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.251 0.2255 0.015" rgba="0.5724 0.3708 0.2652 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.251 0.2255 0.015" rgba="0.5724 0.3708 0.2652 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.281 0.2555 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2705 0.35" size="0.281 0.015 0.35" rgba="0.4866 0.3151 0.2254 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.221 0.2255 0.015" rgba="0.4007 0.2595 0.1856 1"/>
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
    <body name="ent15" mocap="true" pos="0.12 2.1 0.939" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.037 0.093 0.139" rgba="0.7168 0.7235 0.8678 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.037 0.093 0.139" rgba="0.7168 0.7235 0.8678 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.3905 2.91 0.164" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.0425 0.0285 0.014" rgba="0.98 0.7436 0.8615 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.0425 0.0285 0.014" rgba="0.98 0.7436 0.8615 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.3905 3.38 0.161" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.1345 0.1345 0.011" rgba="0.5475 0.2393 0.5945 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.1345 0.1345 0.011" rgba="0.5475 0.2393 0.5945 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.01 2.8733 0.478" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.058 0.058 0.058" rgba="0.98 0.98 0.98 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.058 0.058 0.058" rgba="0.98 0.98 0.98 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.221 0.12 1.0435" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.0395 0.0395 0.1235" rgba="0.1691 0.4777 0.9687 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.0395 0.0395 0.1235" rgba="0.1691 0.4777 0.9687 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.45 1.9575 1.2595" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.142 0.0235 0.1895" rgba="0.2672 0.6299 0.831 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.142 0.0235 0.1895" rgba="0.2672 0.6299 0.831 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2 0.569 0.98" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.06 0.06 0.06" rgba="0.9441 0.98 0.8928 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.06 0.06 0.06" rgba="0.9441 0.98 0.8928 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.221 0.569 0.976" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.056 0.056 0.056" rgba="0.98 0.98 0.9044 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.056 0.056 0.056" rgba="0.98 0.98 0.9044 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.45 2.1 1.267" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.1475 0.0245 0.197" rgba="0.2589 0.5418 0.8525 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.1475 0.0245 0.197" rgba="0.2589 0.5418 0.8525 1"/>
    </body>
    <body name="ent24" mocap="true" pos="3.35 2.7267 0.54" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0385 0.0385 0.12" rgba="0.2241 0.529 0.9048 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0385 0.0385 0.12" rgba="0.2241 0.529 0.9048 1"/>
    </body>
    <body name="ent25" mocap="true" pos="1.8 3.38 0.358" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0695 0.0695 0.208" rgba="0.4697 0.2147 0.138 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0695 0.0695 0.208" rgba="0.4697 0.2147 0.138 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.779 0.569 1.01" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.035 0.035 0.09" rgba="0.4373 0.7534 0.4405 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.035 0.035 0.09" rgba="0.4373 0.7534 0.4405 1"/>
    </body>
    <body name="ent27" mocap="true" pos="3.35 2.8 0.4795" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0595 0.0595 0.0595" rgba="0.9622 0.98 0.9343 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0595 0.0595 0.0595" rgba="0.9622 0.98 0.9343 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.12 1.8 0.8185" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.046 0.032 0.0185" rgba="0.98 0.9215 0.239 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.046 0.032 0.0185" rgba="0.98 0.9215 0.239 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2 0.12 0.9405" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.051 0.0355 0.0205" rgba="0.8913 0.8256 0.2741 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.051 0.0355 0.0205" rgba="0.8913 0.8256 0.2741 1"/>
    </body>
    <body name="ent30" mocap="true" pos="1.8 2.91 0.221" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.0355 0.0355 0.071" rgba="0.98 0.8591 0.7194 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.0355 0.0355 0.071" rgba="0.98 0.8591 0.7194 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.779 0.12 0.966" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.0915 0.055 0.046" rgba="0.5616 0.7083 0.8886 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.0915 0.055 0.046" rgba="0.5616 0.7083 0.8886 1"/>
    </body>
    <body name="ent32" mocap="true" pos="3.01 2.7267 0.5095" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.0345 0.0345 0.0895" rgba="0.3243 0.6872 0.4414 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.0345 0.0345 0.0895" rgba="0.3243 0.6872 0.4414 1"/>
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
    <text name="lacma.seed" data="43"/>
    <text name="lacma.size" data="3.5 3.5"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=3"/>
    <text name="lacma.ent16" data="SoapBar on=ent02 spot=1"/>
    <text name="lacma.ent17" data="Cloth on=ent02 spot=4"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent00 spot=2"/>
    <text name="lacma.ent19" data="SprayBottle on=ent03 spot=5"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=4"/>
    <text name="lacma.ent21" data="ToiletPaper on=ent03 spot=0"/>
    <text name="lacma.ent22" data="ToiletPaper on=ent03 spot=2"/>
    <text name="lacma.ent23" data="HandTowel on=ent05 spot=3"/>
    <text name="lacma.ent24" data="SprayBottle on=ent00 spot=4"/>
    <text name="lacma.ent25" data="Plunger on=ent02 spot=3"/>
    <text name="lacma.ent26" data="SoapBottle on=ent03 spot=1"/>
    <text name="lacma.ent27" data="ToiletPaper on=ent00 spot=3"/>
    <text name="lacma.ent28" data="DishSponge on=ent01 spot=5"/>
    <text name="lacma.ent29" data="DishSponge on=ent03 spot=3"/>
    <text name="lacma.ent30" data="Candle on=ent02 spot=0"/>
    <text name="lacma.ent31" data="TissueBox on=ent03 spot=4"/>
    <text name="lacma.ent32" data="SoapBottle on=ent00 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.75 1.5 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
