<mujoco model="bedroom_006">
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
    <light name="sun" directional="true" pos="2.5 2.75 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.5 2.75 0" size="0 0 0.05" rgba="0.6499 0.4342 0.3718 1"/>
    <geom name="wall_s" type="box" pos="2.5 -0.05 1.3" size="2.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8366 0.7881 0.7796 1"/>
    <geom name="wall_n" type="box" pos="2.5 5.55 1.3" size="2.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8366 0.7881 0.7796 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.75 1.3" size="0.05 2.75 1.3" contype="0" conaffinity="1" rgba="0.8366 0.7881 0.7796 1"/>
    <geom name="wall_e" type="box" pos="5.05 2.75 1.3" size="0.05 2.75 1.3" contype="0" conaffinity="1" rgba="0.8366 0.7881 0.7796 1"/>
    <geom name="ceiling" type="box" pos="2.5 2.75 2.65" size="2.6 2.85 0.05" group="1" rgba="0.8785 0.8275 0.8186 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.8955 2.5 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.8835 1.0545 0.3" rgba="0.8064 0.9037 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -1.0545 0.5" size="0.8835 0.05 0.5" rgba="0.6451 0.7229 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.8835 1.1045 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.36 1.05 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.7195 0.36 0.025" rgba="0.4272 0.4133 0.2679 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.4317 0.216 0.35" rgba="0.3418 0.3307 0.2144 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.7195 0.36 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3.15 5.2555 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.538 0.2445 0.43" rgba="0.4784 0.267 0.1569 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.538 0.2445 0.02" rgba="0.3827 0.2136 0.1255 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.538 0.2445 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="4.787 0.4 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.213 0.213 0.025" rgba="0.5577 0.4993 0.2583 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1278 0.1278 0.275" rgba="0.4462 0.3994 0.2067 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.213 0.213 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="1.35 0.1815 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.467 0.1815 0.58" rgba="0.6502 0.5395 0.4233 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.467 0.1815 0.02" rgba="0.5201 0.4316 0.3387 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.467 0.1815 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="4.849 1.3 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.151 0.151 0.26" rgba="0.307 0.2862 0.2505 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1359 0.1359 0.015" rgba="0.2456 0.229 0.2004 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.151 0.151 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.452 3 0" euler="0 0 -1.5708">
      <geom name="ent06_v0" type="box" pos="0 0.1 0.225" size="0.452 0.352 0.225" rgba="0.617 0.308 0.3014 1"/>
      <geom name="ent06_v1" type="box" pos="0 -0.352 0.4" size="0.452 0.1 0.4" rgba="0.4936 0.2464 0.2412 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.4" size="0.452 0.452 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="4.7655 4.3 0" euler="0 0 1.5708">
      <geom name="ent07_v0" type="box" pos="0 0 0.575" size="0.2345 0.2345 0.025" rgba="0.6337 0.4334 0.3106 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.275" size="0.1407 0.1407 0.275" rgba="0.5069 0.3467 0.2485 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.3" size="0.2345 0.2345 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="4.25 5.2445 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.2405 0.425" size="0.3065 0.015 0.425" rgba="0.6989 0.5611 0.4132 1"/>
      <geom name="ent10_left" type="box" pos="-0.2915 0 0.425" size="0.015 0.2555 0.425" rgba="0.6989 0.5611 0.4132 1"/>
      <geom name="ent10_right" type="box" pos="0.2915 0 0.425" size="0.015 0.2555 0.425" rgba="0.6989 0.5611 0.4132 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2765 0.2255 0.015" rgba="0.6989 0.5611 0.4132 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2765 0.2255 0.015" rgba="0.6989 0.5611 0.4132 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.3065 0.2555 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3065 0.2555 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3065 0.015 0.425" size="0.3065 0.015 0.425" rgba="0.594 0.477 0.3513 1"/>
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
    <body name="ent13" pos="4.05 0.272 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.257 0.35" size="0.299 0.015 0.35" rgba="0.53 0.3821 0.3315 1"/>
      <geom name="ent13_left" type="box" pos="-0.284 0 0.35" size="0.015 0.272 0.35" rgba="0.53 0.3821 0.3315 1"/>
      <geom name="ent13_right" type="box" pos="0.284 0 0.35" size="0.015 0.272 0.35" rgba="0.53 0.3821 0.3315 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.269 0.242 0.015" rgba="0.53 0.3821 0.3315 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.269 0.242 0.015" rgba="0.53 0.3821 0.3315 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.299 0.272 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.287 0.35" size="0.299 0.015 0.35" rgba="0.4505 0.3248 0.2818 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.239 0.242 0.015" rgba="0.371 0.2675 0.232 1"/>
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
    <body name="ent15" mocap="true" pos="0.12 1.05 0.9725" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.109 0.109 0.2225" rgba="0.8472 0.8506 0.5419 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.109 0.109 0.2225" rgba="0.8472 0.8506 0.5419 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.15 5.131 0.92" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1095 0.0795 0.02" rgba="0.5458 0.2708 0.2051 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1095 0.0795 0.02" rgba="0.5458 0.2708 0.2051 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.732 5.131 0.9075" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0395 0.0745 0.0075" rgba="0.113 0.1328 0.0419 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0395 0.0745 0.0075" rgba="0.113 0.1328 0.0419 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.003 0.12 1.2585" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0535 0.0535 0.0585" rgba="0.8236 0.9602 0.911 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0535 0.0535 0.0585" rgba="0.8236 0.9602 0.911 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.568 5.38 0.9515" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.062 0.036 0.0515" rgba="0.8106 0.2969 0.1241 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.062 0.036 0.0515" rgba="0.8106 0.2969 0.1241 1"/>
    </body>
    <body name="ent20" mocap="true" pos="4.88 0.4 0.605" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.0885 0.005 0.005" rgba="0.9036 0.8113 0.0202 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.0885 0.005 0.005" rgba="0.9036 0.8113 0.0202 1"/>
    </body>
    <body name="ent21" mocap="true" pos="4.169 0.394 0.095" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.059 0.059 0.005" rgba="0.8275 0.9214 0.9184 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.059 0.059 0.005" rgba="0.8275 0.9214 0.9184 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.6 1.05 0.758" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0265 0.0265 0.008" rgba="0.6924 0.5516 0.1604 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0265 0.0265 0.008" rgba="0.6924 0.5516 0.1604 1"/>
    </body>
    <body name="ent23" mocap="true" pos="4.05 0.15 0.1005" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.0365 0.021 0.0105" rgba="0.7906 0.6838 0.265 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.0365 0.021 0.0105" rgba="0.7906 0.6838 0.265 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.961 1.7365 0.6145" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.1665 0.1175 0.0145" rgba="0.4026 0.3223 0.344 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.1665 0.1175 0.0145" rgba="0.4026 0.3223 0.344 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.6 1.6495 0.7955" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0545 0.0315 0.0455" rgba="0.8283 0.271 0.2512 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0545 0.0315 0.0455" rgba="0.8283 0.271 0.2512 1"/>
    </body>
    <body name="ent26" mocap="true" pos="1.697 0.12 1.314" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.055 0.055 0.114" rgba="0.7113 0.6308 0.6524 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.055 0.055 0.114" rgba="0.7113 0.6308 0.6524 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.961 2.5 0.7345" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.0645 0.0645 0.1345" rgba="0.6745 0.6402 0.5536 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.0645 0.0645 0.1345" rgba="0.6745 0.6402 0.5536 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.732 5.38 1.037" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.1915 0.164 0.137" rgba="0.6745 0.6296 0.3819 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.1915 0.164 0.137" rgba="0.6745 0.6296 0.3819 1"/>
    </body>
    <body name="ent29" mocap="true" pos="4.88 0.307 0.6095" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.033 0.019 0.0095" rgba="0.9039 0.7904 0.2405 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.033 0.019 0.0095" rgba="0.9039 0.7904 0.2405 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.12 1.6495 0.786" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.0925 0.0925 0.036" rgba="0.295 0.4381 0.9031 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.0925 0.0925 0.036" rgba="0.295 0.4381 0.9031 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.6 0.4505 0.7665" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.186 0.1315 0.0165" rgba="0.2929 0.4133 0.316 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.186 0.1315 0.0165" rgba="0.2929 0.4133 0.316 1"/>
    </body>
    <body name="ent32" mocap="true" pos="4.651 4.4145 0.7315" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.066 0.066 0.1315" rgba="0.3209 0.5564 0.5811 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.066 0.066 0.1315" rgba="0.3209 0.5564 0.5811 1"/>
    </body>
    <body name="ent33" mocap="true" pos="4.651 4.1855 0.65" euler="0 0 1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.06 0.035 0.05" rgba="0.7618 0.3735 0.1509 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.06 0.035 0.05" rgba="0.7618 0.3735 0.1509 1"/>
    </body>
    <body name="ent34" mocap="true" pos="4.88 4.3 0.7145" euler="0 0 1.5708">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.055 0.055 0.1145" rgba="0.6992 0.7444 0.63 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.055 0.055 0.1145" rgba="0.6992 0.7444 0.63 1"/>
    </body>
    <body name="ent35" mocap="true" pos="4.25 5.35 0.064" euler="0 0 3.1416">
      <geom name="ent35_box" type="box" pos="0 0 -50" size="0.0875 0.0875 0.034" rgba="0.2596 0.5459 0.881 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 0" size="0.0875 0.0875 0.034" rgba="0.2596 0.5459 0.881 1"/>
    </body>
    <body name="ent36" mocap="true" pos="4.694 0.307 0.6495" euler="0 0 1.5708">
      <geom name="ent36_box" type="box" pos="0 0 0" size="0.0995 0.0595 0.0495" rgba="0.6548 0.8267 0.8945 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 -50" size="0.0995 0.0595 0.0495" rgba="0.6548 0.8267 0.8945 1"/>
    </body>
    <body name="ent37" mocap="true" pos="1.003 0.243 1.2575" euler="0 0 0">
      <geom name="ent37_box" type="box" pos="0 0 0" size="0.0525 0.0525 0.0575" rgba="0.9024 0.9762 0.8409 1"/>
      <geom name="ent37_ell" type="ellipsoid" pos="0 0 -50" size="0.0525 0.0525 0.0575" rgba="0.9024 0.9762 0.8409 1"/>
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
    <text name="lacma.room_type" data="bedroom"/>
    <text name="lacma.seed" data="6"/>
    <text name="lacma.size" data="5 5.5"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="ArmChair"/>
    <text name="lacma.ent07" data="SideTable"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent01 spot=3"/>
    <text name="lacma.ent16" data="Book on=ent02 spot=0"/>
    <text name="lacma.ent17" data="CellPhone on=ent02 spot=2"/>
    <text name="lacma.ent18" data="Mug on=ent04 spot=4"/>
    <text name="lacma.ent19" data="AlarmClock on=ent02 spot=4"/>
    <text name="lacma.ent20" data="Pencil on=ent03 spot=3"/>
    <text name="lacma.ent21" data="CD on=ent13 spot=2"/>
    <text name="lacma.ent22" data="Watch on=ent01 spot=0"/>
    <text name="lacma.ent23" data="KeyChain on=ent13 spot=3"/>
    <text name="lacma.ent24" data="Laptop on=ent00 spot=1"/>
    <text name="lacma.ent25" data="AlarmClock on=ent01 spot=1"/>
    <text name="lacma.ent26" data="Statue on=ent04 spot=5"/>
    <text name="lacma.ent27" data="Statue on=ent00 spot=0"/>
    <text name="lacma.ent28" data="Box on=ent02 spot=5"/>
    <text name="lacma.ent29" data="KeyChain on=ent03 spot=4"/>
    <text name="lacma.ent30" data="Bowl on=ent01 spot=4"/>
    <text name="lacma.ent31" data="Laptop on=ent01 spot=2"/>
    <text name="lacma.ent32" data="Vase on=ent07 spot=2"/>
    <text name="lacma.ent33" data="AlarmClock on=ent07 spot=1"/>
    <text name="lacma.ent34" data="Statue on=ent07 spot=3"/>
    <text name="lacma.ent35" data="Bowl on=ent10 spot=3"/>
    <text name="lacma.ent36" data="TissueBox on=ent03 spot=1"/>
    <text name="lacma.ent37" data="Mug on=ent04 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.5 3.5 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
