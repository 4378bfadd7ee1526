<mujoco model="living_room_024">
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
    <light name="sun" directional="true" pos="3 2.75 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3 2.75 0" size="0 0 0.05" rgba="0.5723 0.3984 0.3394 1"/>
    <geom name="wall_s" type="box" pos="3 -0.05 1.3" size="3.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.9026 0.794 0.7567 1"/>
    <geom name="wall_n" type="box" pos="3 5.55 1.3" size="3.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.9026 0.794 0.7567 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.75 1.3" size="0.05 2.75 1.3" contype="0" conaffinity="1" rgba="0.9026 0.794 0.7567 1"/>
    <geom name="wall_e" type="box" pos="6.05 2.75 1.3" size="0.05 2.75 1.3" contype="0" conaffinity="1" rgba="0.9026 0.794 0.7567 1"/>
    <geom name="ceiling" type="box" pos="3 2.75 2.65" size="3.1 2.85 0.05" group="1" rgba="0.9478 0.8337 0.7945 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="4.85 0.385 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="0.8555 0.285 0.225" rgba="0.2749 0.347 0.6312 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.285 0.4" size="0.8555 0.1 0.4" rgba="0.22 0.2776 0.505 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="0.8555 0.385 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="2.3 0.194 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.604 0.194 0.255" rgba="0.2799 0.2331 0.2454 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.604 0.194 0.02" rgba="0.2239 0.1865 0.1963 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.604 0.194 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="4.25 3.4 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.5645 0.339 0.025" rgba="0.458 0.252 0.1896 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.3387 0.2034 0.2" rgba="0.3664 0.2016 0.1517 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.5645 0.339 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.2285 1.95 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2285 0.2285 0.025" rgba="0.5285 0.5207 0.2779 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1371 0.1371 0.275" rgba="0.4228 0.4166 0.2223 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2285 0.2285 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.45 5.328 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.442 0.172 0.58" rgba="0.6821 0.5458 0.403 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.442 0.172 0.02" rgba="0.5456 0.4366 0.3224 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.442 0.172 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="3.75 5.322 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.178 0.178 0.26" rgba="0.2382 0.3942 0.2281 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1602 0.1602 0.015" rgba="0.1906 0.3154 0.1825 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.178 0.178 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="1.25 5.2755 0" euler="0 0 3.1416">
      <geom name="ent06_v0" type="box" pos="0 0 0.575" size="0.2245 0.2245 0.025" rgba="0.6234 0.376 0.2846 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.275" size="0.1347 0.1347 0.275" rgba="0.4988 0.3008 0.2277 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.3" size="0.2245 0.2245 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.2725 4.4 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.2575 0.425" size="0.327 0.015 0.425" rgba="0.6692 0.4724 0.3563 1"/>
      <geom name="ent10_left" type="box" pos="-0.312 0 0.425" size="0.015 0.2725 0.425" rgba="0.6692 0.4724 0.3563 1"/>
      <geom name="ent10_right" type="box" pos="0.312 0 0.425" size="0.015 0.2725 0.425" rgba="0.6692 0.4724 0.3563 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.297 0.2425 0.015" rgba="0.6692 0.4724 0.3563 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.297 0.2425 0.015" rgba="0.6692 0.4724 0.3563 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.327 0.2725 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.327 0.2725 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.76" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.327 0.015 0.425" size="0.327 0.015 0.425" rgba="0.5688 0.4016 0.3029 1" mass="1"/>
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
    <body name="ent13" pos="5.7755 2.3 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2095 0.35" size="0.247 0.015 0.35" rgba="0.5588 0.4683 0.297 1"/>
      <geom name="ent13_left" type="box" pos="-0.232 0 0.35" size="0.015 0.2245 0.35" rgba="0.5588 0.4683 0.297 1"/>
      <geom name="ent13_right" type="box" pos="0.232 0 0.35" size="0.015 0.2245 0.35" rgba="0.5588 0.4683 0.297 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.217 0.1945 0.015" rgba="0.5588 0.4683 0.297 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.217 0.1945 0.015" rgba="0.5588 0.4683 0.297 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.247 0.2245 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2395 0.35" size="0.247 0.015 0.35" rgba="0.475 0.398 0.2524 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.187 0.1945 0.015" rgba="0.3912 0.3278 0.2079 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.249 0.249 0.817" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.179 0.179 0.817" rgba="0.8042 0.7208 0.6276 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.179 0.179 0.817" rgba="0.8042 0.7208 0.6276 1"/>
    </body>
    <body name="ent16" mocap="true" pos="4.4195 3.4 0.5805" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.183 0.157 0.1305" rgba="0.81 0.641 0.3454 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.183 0.157 0.1305" rgba="0.81 0.641 0.3454 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.1143 1.7977 0.6115" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0225 0.0815 0.0115" rgba="0.1221 0.1333 0.1824 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0225 0.0815 0.0115" rgba="0.1221 0.1333 0.1824 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.3623 5.4252 0.611" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.038 0.022 0.011" rgba="0.8121 0.8145 0.2521 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.038 0.022 0.011" rgba="0.8121 0.8145 0.2521 1"/>
    </body>
    <body name="ent19" mocap="true" pos="1.1377 5.1258 0.6055" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.046 0.0295 0.0055" rgba="0.1812 0.5179 0.8796 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.046 0.0295 0.0055" rgba="0.1812 0.5179 0.8796 1"/>
    </body>
    <body name="ent20" mocap="true" pos="2.7447 5.242 1.3385" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.069 0.069 0.1385" rgba="0.243 0.679 0.6108 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.069 0.069 0.1385" rgba="0.243 0.679 0.6108 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.1553 5.414 1.2755" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0375 0.0375 0.0755" rgba="0.98 0.8857 0.8197 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0375 0.0375 0.0755" rgba="0.98 0.8857 0.8197 1"/>
    </body>
    <body name="ent22" mocap="true" pos="4.4195 3.0237 0.4545" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0395 0.0255 0.0045" rgba="0.2084 0.575 0.7564 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0395 0.0255 0.0045" rgba="0.2084 0.575 0.7564 1"/>
    </body>
    <body name="ent23" mocap="true" pos="4.0805 3.4 0.4595" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.143 0.0955 0.0095" rgba="0.8268 0.8394 0.7802 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.143 0.0955 0.0095" rgba="0.8268 0.8394 0.7802 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.3938 4.202 0.083" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.048 0.048 0.053" rgba="0.9731 0.9113 0.9147 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.048 0.048 0.053" rgba="0.9731 0.9113 0.9147 1"/>
    </body>
    <body name="ent25" mocap="true" pos="1.1377 5.4252 0.6075" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0395 0.074 0.0075" rgba="0.0243 0.164 0.1052 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0395 0.074 0.0075" rgba="0.0243 0.164 0.1052 1"/>
    </body>
    <body name="ent26" mocap="true" pos="2.45 5.242 1.2055" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.0465 0.03 0.0055" rgba="0.1653 0.4721 0.8253 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.0465 0.03 0.0055" rgba="0.1653 0.4721 0.8253 1"/>
    </body>
    <body name="ent27" mocap="true" pos="1.3623 5.2755 0.6115" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.0235 0.0845 0.0115" rgba="0.0485 0.1784 0.0648 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.0235 0.0845 0.0115" rgba="0.0485 0.1784 0.0648 1"/>
    </body>
    <body name="ent28" mocap="true" pos="4.0805 3.0237 0.4665" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.1845 0.13 0.0165" rgba="0.2787 0.4075 0.3292 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.1845 0.13 0.0165" rgba="0.2787 0.4075 0.3292 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.1143 1.95 0.652" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0475 0.0475 0.052" rgba="0.9184 0.8334 0.8135 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0475 0.0475 0.052" rgba="0.9184 0.8334 0.8135 1"/>
    </body>
    <body name="ent30" mocap="true" pos="2.7447 5.414 1.22" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.1105 0.0805 0.02" rgba="0.6405 0.1225 0.1887 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.1105 0.0805 0.02" rgba="0.6405 0.1225 0.1887 1"/>
    </body>
    <body name="ent31" mocap="true" pos="2.1553 5.242 1.269" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.0345 0.0345 0.069" rgba="0.8982 0.8247 0.7077 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.0345 0.0345 0.069" rgba="0.8982 0.8247 0.7077 1"/>
    </body>
    <body name="ent32" mocap="true" pos="2.602 0.194 0.6975" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.074 0.074 0.1475" rgba="0.3677 0.576 0.6129 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.074 0.074 0.1475" rgba="0.3677 0.576 0.6129 1"/>
    </body>
    <body name="ent33" mocap="true" pos="0.1143 2.1023 0.608" euler="0 0 -1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.042 0.0785 0.008" rgba="0.1272 0.1689 0.0517 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.042 0.0785 0.008" rgba="0.1272 0.1689 0.0517 1"/>
    </body>
    <body name="ent34" mocap="true" pos="0.3427 1.95 0.607" euler="0 0 -1.5708">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.0375 0.0705 0.007" rgba="0.082 0.0719 0.0952 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.0375 0.0705 0.007" rgba="0.082 0.0719 0.0952 1"/>
    </body>
    <body name="ent35" mocap="true" pos="4.4195 3.7763 0.461" euler="0 0 1.5708">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.162 0.108 0.011" rgba="0.8358 0.8283 0.8301 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.162 0.108 0.011" rgba="0.8358 0.8283 0.8301 1"/>
    </body>
    <body name="ent36" mocap="true" pos="2.4007 0.194 0.674" euler="0 0 0">
      <geom name="ent36_box" type="box" pos="0 0 0" size="0.0595 0.0595 0.124" rgba="0.7967 0.6633 0.6187 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 -50" size="0.0595 0.0595 0.124" rgba="0.7967 0.6633 0.6187 1"/>
    </body>
    <body name="ent37" mocap="true" pos="0.3427 1.7977 0.606" euler="0 0 -1.5708">
      <geom name="ent37_box" type="box" pos="0 0 0" size="0.0725 0.006 0.006" rgba="0.1553 0.1437 0.7728 1"/>
      <geom name="ent37_ell" type="ellipsoid" pos="0 0 -50" size="0.0725 0.006 0.006" rgba="0.1553 0.1437 0.7728 1"/>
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
    <text name="lacma.room_type" data="living_room"/>
    <text name="lacma.seed" data="24"/>
    <text name="lacma.size" data="6 5.5"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="SideTable"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent02 spot=3"/>
    <text name="lacma.ent17" data="RemoteControl on=ent03 spot=5"/>
    <text name="lacma.ent18" data="KeyChain on=ent06 spot=4"/>
    <text name="lacma.ent19" data="CreditCard on=ent06 spot=1"/>
    <text name="lacma.ent20" data="Vase on=ent04 spot=1"/>
    <text name="lacma.ent21" data="Candle on=ent04 spot=5"/>
    <text name="lacma.ent22" data="CreditCard on=ent02 spot=4"/>
    <text name="lacma.ent23" data="Newspaper on=ent02 spot=0"/>
    <text name="lacma.ent24" data="Mug on=ent10 spot=2"/>
    <text name="lacma.ent25" data="CellPhone on=ent06 spot=5"/>
    <text name="lacma.ent26" data="CreditCard on=ent04 spot=0"/>
    <text name="lacma.ent27" data="RemoteControl on=ent06 spot=2"/>
    <text name="lacma.ent28" data="Laptop on=ent02 spot=1"/>
    <text name="lacma.ent29" data="Mug on=ent03 spot=3"/>
    <text name="lacma.ent30" data="Book on=ent04 spot=4"/>
    <text name="lacma.ent31" data="Candle on=ent04 spot=2"/>
    <text name="lacma.ent32" data="Vase on=ent01 spot=3"/>
    <text name="lacma.ent33" data="CellPhone on=ent03 spot=4"/>
    <text name="lacma.ent34" data="CellPhone on=ent03 spot=0"/>
    <text name="lacma.ent35" data="Newspaper on=ent02 spot=5"/>
    <text name="lacma.ent36" data="Statue on=ent01 spot=1"/>
    <text name="lacma.ent37" data="Pen on=ent03 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="4.25 5 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
