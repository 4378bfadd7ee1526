<mujoco model="living_room_022">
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
    <light name="sun" directional="true" pos="3.25 3.125 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.25 3.125 0" size="0 0 0.05" rgba="0.5751 0.4442 0.3105 1"/>
    <geom name="wall_s" type="box" pos="3.25 -0.05 1.3" size="3.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.8811 0.8052 0.7532 1"/>
    <geom name="wall_n" type="box" pos="3.25 6.3 1.3" size="3.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.8811 0.8052 0.7532 1"/>
    <geom name="wall_w" type="box" pos="-0.05 3.125 1.3" size="0.05 3.125 1.3" contype="0" conaffinity="1" rgba="0.8811 0.8052 0.7532 1"/>
    <geom name="wall_e" type="box" pos="6.55 3.125 1.3" size="0.05 3.125 1.3" contype="0" conaffinity="1" rgba="0.8811 0.8052 0.7532 1"/>
    <geom name="ceiling" type="box" pos="3.25 3.125 2.65" size="3.35 3.225 0.05" group="1" rgba="0.9252 0.8454 0.7908 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="6.0345 4.7 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="1.034 0.3655 0.225" rgba="0.3271 0.4535 0.6575 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.3655 0.4" size="1.034 0.1 0.4" rgba="0.2617 0.3628 0.526 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="1.034 0.4655 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.2175 4.55 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.676 0.2175 0.255" rgba="0.3103 0.3239 0.3176 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.676 0.2175 0.02" rgba="0.2482 0.2591 0.2541 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.676 0.2175 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="4.2 1.9 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.4315 0.259 0.025" rgba="0.5048 0.3539 0.2237 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.2589 0.1554 0.2" rgba="0.4038 0.2831 0.179 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.4315 0.259 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="6.15 6.0235 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2265 0.2265 0.025" rgba="0.6759 0.5072 0.3572 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1359 0.1359 0.275" rgba="0.5407 0.4058 0.2858 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2265 0.2265 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="6.1285 1.55 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0.1 0.225" size="0.3715 0.2715 0.225" rgba="0.5632 0.2549 0.278 1"/>
      <geom name="ent04_v1" type="box" pos="0 -0.2715 0.4" size="0.3715 0.1 0.4" rgba="0.4505 0.204 0.2224 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.4" size="0.3715 0.3715 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="1.2 6.0835 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1665 0.1665 0.26" rgba="0.3507 0.2808 0.3751 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1499 0.1499 0.015" rgba="0.2806 0.2246 0.3 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1665 0.1665 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="6.264 3.25 0" euler="0 0 1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.575" size="0.236 0.236 0.025" rgba="0.5319 0.3811 0.2803 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.275" size="0.1416 0.1416 0.275" rgba="0.4255 0.3049 0.2242 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.3" size="0.236 0.236 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.2485 3.1 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.2335 0.425" size="0.298 0.015 0.425" rgba="0.5527 0.4791 0.3356 1"/>
      <geom name="ent10_left" type="box" pos="-0.283 0 0.425" size="0.015 0.2485 0.425" rgba="0.5527 0.4791 0.3356 1"/>
      <geom name="ent10_right" type="box" pos="0.283 0 0.425" size="0.015 0.2485 0.425" rgba="0.5527 0.4791 0.3356 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.268 0.2185 0.015" rgba="0.5527 0.4791 0.3356 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.268 0.2185 0.015" rgba="0.5527 0.4791 0.3356 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.298 0.2485 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.298 0.2485 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.3" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.298 0.015 0.425" size="0.298 0.015 0.425" rgba="0.4698 0.4072 0.2853 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="2.1 0.273 0" euler="0 0 0">
      <geom name="ent11_back" type="box" pos="0 -0.258 0.275" size="0.273 0.015 0.275" rgba="0.3793 0.4275 0.3427 1"/>
      <geom name="ent11_left" type="box" pos="-0.258 0 0.275" size="0.015 0.273 0.275" rgba="0.3793 0.4275 0.3427 1"/>
      <geom name="ent11_right" type="box" pos="0.258 0 0.275" size="0.015 0.273 0.275" rgba="0.3793 0.4275 0.3427 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.535" size="0.243 0.243 0.015" rgba="0.3793 0.4275 0.3427 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.243 0.243 0.015" rgba="0.3793 0.4275 0.3427 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.275" size="0.273 0.273 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.273 0.273 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.94" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.273 0.015 0.275" size="0.273 0.015 0.275" rgba="0.3224 0.3633 0.2913 1" mass="1"/>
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
    <body name="ent13" pos="3.95 5.971 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.264 0.35" size="0.307 0.015 0.35" rgba="0.6252 0.3987 0.3295 1"/>
      <geom name="ent13_left" type="box" pos="-0.292 0 0.35" size="0.015 0.279 0.35" rgba="0.6252 0.3987 0.3295 1"/>
      <geom name="ent13_right" type="box" pos="0.292 0 0.35" size="0.015 0.279 0.35" rgba="0.6252 0.3987 0.3295 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.277 0.249 0.015" rgba="0.6252 0.3987 0.3295 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.277 0.249 0.015" rgba="0.6252 0.3987 0.3295 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.307 0.279 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.294 0.35" size="0.307 0.015 0.35" rgba="0.5315 0.3389 0.2801 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.247 0.249 0.015" rgba="0.4377 0.2791 0.2306 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.2505 5.9995 0.826" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1805 0.1805 0.826" rgba="0.8771 0.8052 0.6408 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1805 0.1805 0.826" rgba="0.8771 0.8052 0.6408 1"/>
    </body>
    <body name="ent16" mocap="true" pos="6.1173 5.3893 0.57" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1675 0.1435 0.12" rgba="0.8052 0.6039 0.3871 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1675 0.1435 0.12" rgba="0.8052 0.6039 0.3871 1"/>
    </body>
    <body name="ent17" mocap="true" pos="6.264 3.132 0.6115" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.023 0.0835 0.0115" rgba="0.1545 0.0486 0.1231 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.023 0.0835 0.0115" rgba="0.1545 0.0486 0.1231 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.2175 3.9867 0.5605" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0365 0.021 0.0105" rgba="0.8791 0.7925 0.2981 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0365 0.021 0.0105" rgba="0.8791 0.7925 0.2981 1"/>
    </body>
    <body name="ent19" mocap="true" pos="6.264 3.368 0.605" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0445 0.0285 0.005" rgba="0.2295 0.4259 0.812 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0445 0.0285 0.005" rgba="0.2295 0.4259 0.812 1"/>
    </body>
    <body name="ent20" mocap="true" pos="4.4877 1.7705 0.5825" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.066 0.066 0.1325" rgba="0.2761 0.6451 0.5555 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.066 0.066 0.1325" rgba="0.2761 0.6451 0.5555 1"/>
    </body>
    <body name="ent21" mocap="true" pos="6.1067 3.368 0.719" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.057 0.057 0.119" rgba="0.6904 0.7442 0.6172 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.057 0.057 0.119" rgba="0.6904 0.7442 0.6172 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.3578 2.9213 0.0865" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.051 0.051 0.0565" rgba="0.9388 0.9735 0.8576 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.051 0.051 0.0565" rgba="0.9388 0.9735 0.8576 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.2175 5.1133 0.555" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.044 0.0285 0.005" rgba="0.2365 0.4666 0.7267 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.044 0.0285 0.005" rgba="0.2365 0.4666 0.7267 1"/>
    </body>
    <body name="ent24" mocap="true" pos="4.2 1.7705 0.5045" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0495 0.0495 0.0545" rgba="0.9076 0.8906 0.828 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0495 0.0495 0.0545" rgba="0.9076 0.8906 0.828 1"/>
    </body>
    <body name="ent25" mocap="true" pos="6.2633 5.8725 0.6465" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.093 0.0555 0.0465" rgba="0.6122 0.7069 0.8014 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.093 0.0555 0.0465" rgba="0.6122 0.7069 0.8014 1"/>
    </body>
    <body name="ent26" mocap="true" pos="4.0735 6.137 0.098" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0265 0.0265 0.008" rgba="0.6779 0.5331 0.124 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0265 0.0265 0.008" rgba="0.6779 0.5331 0.124 1"/>
    </body>
    <body name="ent27" mocap="true" pos="6.4213 3.368 0.6515" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.103 0.062 0.0515" rgba="0.5556 0.779 0.8005 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.103 0.062 0.0515" rgba="0.5556 0.779 0.8005 1"/>
    </body>
    <body name="ent28" mocap="true" pos="6.2633 6.1745 0.606" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.077 0.006 0.006" rgba="0.163 0.1404 0.7595 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.077 0.006 0.006" rgba="0.163 0.1404 0.7595 1"/>
    </body>
    <body name="ent29" mocap="true" pos="6.0367 5.8725 0.651" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.1025 0.0615 0.051" rgba="0.6451 0.7365 0.7711 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.1025 0.0615 0.051" rgba="0.6451 0.7365 0.7711 1"/>
    </body>
    <body name="ent30" mocap="true" pos="4.2 2.0295 0.4635" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.154 0.1085 0.0135" rgba="0.3665 0.3138 0.4334 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.154 0.1085 0.0135" rgba="0.3665 0.3138 0.4334 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.2175 4.212 0.6995" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.0745 0.0745 0.1495" rgba="0.2384 0.6626 0.5673 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.0745 0.0745 0.1495" rgba="0.2384 0.6626 0.5673 1"/>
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
    <text name="lacma.room_type" data="living_room"/>
    <text name="lacma.seed" data="22"/>
    <text name="lacma.size" data="6.5 6.25"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="ArmChair"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="SideTable"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent11" data="Safe"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent00 spot=5"/>
    <text name="lacma.ent17" data="RemoteControl on=ent06 spot=2"/>
    <text name="lacma.ent18" data="KeyChain on=ent01 spot=5"/>
    <text name="lacma.ent19" data="CreditCard on=ent06 spot=3"/>
    <text name="lacma.ent20" data="Vase on=ent02 spot=5"/>
    <text name="lacma.ent21" data="Statue on=ent06 spot=1"/>
    <text name="lacma.ent22" data="Mug on=ent10 spot=2"/>
    <text name="lacma.ent23" data="CreditCard on=ent01 spot=4"/>
    <text name="lacma.ent24" data="Mug on=ent02 spot=3"/>
    <text name="lacma.ent25" data="TissueBox on=ent03 spot=0"/>
    <text name="lacma.ent26" data="Watch on=ent13 spot=4"/>
    <text name="lacma.ent27" data="TissueBox on=ent06 spot=5"/>
    <text name="lacma.ent28" data="Pen on=ent03 spot=4"/>
    <text name="lacma.ent29" data="TissueBox on=ent03 spot=1"/>
    <text name="lacma.ent30" data="Laptop on=ent02 spot=0"/>
    <text name="lacma.ent31" data="Vase on=ent01 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.5 4.75 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
