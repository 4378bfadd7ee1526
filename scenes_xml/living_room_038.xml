<mujoco model="living_room_038">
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
    <light name="sun" directional="true" pos="3.25 3 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.25 3 0" size="0 0 0.05" rgba="0.5343 0.4308 0.2802 1"/>
    <geom name="wall_s" type="box" pos="3.25 -0.05 1.3" size="3.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.875 0.7978 0.8585 1"/>
    <geom name="wall_n" type="box" pos="3.25 6.05 1.3" size="3.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.875 0.7978 0.8585 1"/>
    <geom name="wall_w" type="box" pos="-0.05 3 1.3" size="0.05 3 1.3" contype="0" conaffinity="1" rgba="0.875 0.7978 0.8585 1"/>
    <geom name="wall_e" type="box" pos="6.55 3 1.3" size="0.05 3 1.3" contype="0" conaffinity="1" rgba="0.875 0.7978 0.8585 1"/>
    <geom name="ceiling" type="box" pos="3.25 3 2.65" size="3.35 3.1 0.05" group="1" rgba="0.9187 0.8377 0.9014 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.475 3.3 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="1.056 0.375 0.225" rgba="0.3741 0.3293 0.5634 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.375 0.4" size="1.056 0.1 0.4" rgba="0.2993 0.2635 0.4507 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="1.056 0.475 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.2065 1.5 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.6425 0.2065 0.255" rgba="0.2792 0.1794 0.2788 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.6425 0.2065 0.02" rgba="0.2233 0.1435 0.223 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.6425 0.2065 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="4.2 4.8 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.525 0.315 0.025" rgba="0.4336 0.3403 0.1094 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.315 0.189 0.2" rgba="0.3469 0.2722 0.0876 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.525 0.315 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="4.9 5.729 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.271 0.271 0.025" rgba="0.5251 0.3961 0.2221 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1626 0.1626 0.275" rgba="0.4201 0.3169 0.1777 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.271 0.271 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="5.85 5.532 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0.1 0.225" size="0.468 0.368 0.225" rgba="0.5887 0.359 0.3225 1"/>
      <geom name="ent04_v1" type="box" pos="0 -0.368 0.4" size="0.468 0.1 0.4" rgba="0.471 0.2872 0.258 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.4" size="0.468 0.468 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.6 5.76 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.43" size="0.528 0.24 0.43" rgba="0.4316 0.2627 0.1766 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.88" size="0.528 0.24 0.02" rgba="0.3453 0.2101 0.1413 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.45" size="0.528 0.24 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="2 5.8335 0" euler="0 0 3.1416">
      <geom name="ent06_v0" type="box" pos="0 0 0.26" size="0.1665 0.1665 0.26" rgba="0.3687 0.4021 0.3013 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.535" size="0.1499 0.1499 0.015" rgba="0.295 0.3217 0.2411 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.275" size="0.1665 0.1665 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="6.272 1.8 0" euler="0 0 1.5708">
      <geom name="ent07_v0" type="box" pos="0 0 0.575" size="0.228 0.228 0.025" rgba="0.5608 0.5243 0.3419 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.275" size="0.1368 0.1368 0.275" rgba="0.4486 0.4195 0.2735 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.3" size="0.228 0.228 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="4.7 0.223 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.208 0.425" size="0.2675 0.015 0.425" rgba="0.5421 0.487 0.3511 1"/>
      <geom name="ent10_left" type="box" pos="-0.2525 0 0.425" size="0.015 0.223 0.425" rgba="0.5421 0.487 0.3511 1"/>
      <geom name="ent10_right" type="box" pos="0.2525 0 0.425" size="0.015 0.223 0.425" rgba="0.5421 0.487 0.3511 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2375 0.193 0.015" rgba="0.5421 0.487 0.3511 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2375 0.193 0.015" rgba="0.5421 0.487 0.3511 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.2675 0.223 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2675 0.223 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.86" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2675 0.015 0.425" size="0.2675 0.015 0.425" rgba="0.4608 0.4139 0.2985 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="6.268 3.5 0" euler="0 0 1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.217 0.275" size="0.232 0.015 0.275" rgba="0.2875 0.4026 0.3418 1"/>
      <geom name="ent11_left" type="box" pos="-0.217 0 0.275" size="0.015 0.232 0.275" rgba="0.2875 0.4026 0.3418 1"/>
      <geom name="ent11_right" type="box" pos="0.217 0 0.275" size="0.015 0.232 0.275" rgba="0.2875 0.4026 0.3418 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.535" size="0.202 0.202 0.015" rgba="0.2875 0.4026 0.3418 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.202 0.202 0.015" rgba="0.2875 0.4026 0.3418 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.275" size="0.232 0.232 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.232 0.232 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.41" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.232 0.015 0.275" size="0.232 0.015 0.275" rgba="0.2443 0.3422 0.2905 1" mass="1"/>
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
    <body name="ent13" pos="6.2535 0.95 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2315 0.35" size="0.271 0.015 0.35" rgba="0.6051 0.4483 0.3458 1"/>
      <geom name="ent13_left" type="box" pos="-0.256 0 0.35" size="0.015 0.2465 0.35" rgba="0.6051 0.4483 0.3458 1"/>
      <geom name="ent13_right" type="box" pos="0.256 0 0.35" size="0.015 0.2465 0.35" rgba="0.6051 0.4483 0.3458 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.241 0.2165 0.015" rgba="0.6051 0.4483 0.3458 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.241 0.2165 0.015" rgba="0.6051 0.4483 0.3458 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.271 0.2465 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2615 0.35" size="0.271 0.015 0.35" rgba="0.5143 0.3811 0.2939 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.211 0.2165 0.015" rgba="0.4235 0.3138 0.2421 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.242 0.242 0.7875" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.172 0.172 0.7875" rgba="0.9065 0.8062 0.6948 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.172 0.172 0.7875" rgba="0.9065 0.8062 0.6948 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.85 4.9575 0.5675" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1645 0.141 0.1175" rgba="0.7129 0.5527 0.431 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1645 0.141 0.1175" rgba="0.7129 0.5527 0.431 1"/>
    </body>
    <body name="ent17" mocap="true" pos="3.85 4.6425 0.463" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.026 0.093 0.013" rgba="0.1736 0.116 0.0713 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.026 0.093 0.013" rgba="0.1736 0.116 0.0713 1"/>
    </body>
    <body name="ent18" mocap="true" pos="5.0355 5.9097 0.609" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0325 0.0185 0.009" rgba="0.8386 0.6855 0.2773 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0325 0.0185 0.009" rgba="0.8386 0.6855 0.2773 1"/>
    </body>
    <body name="ent19" mocap="true" pos="5.0355 5.5483 0.6045" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0385 0.025 0.0045" rgba="0.2038 0.5754 0.7627 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0385 0.025 0.0045" rgba="0.2038 0.5754 0.7627 1"/>
    </body>
    <body name="ent20" mocap="true" pos="5.0355 5.729 0.732" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.066 0.066 0.132" rgba="0.3787 0.5278 0.6522 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.066 0.066 0.132" rgba="0.3787 0.5278 0.6522 1"/>
    </body>
    <body name="ent21" mocap="true" pos="6.424 1.914 0.6685" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.034 0.034 0.0685" rgba="0.98 0.9612 0.789 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.034 0.034 0.0685" rgba="0.98 0.9612 0.789 1"/>
    </body>
    <body name="ent22" mocap="true" pos="4.55 4.9575 0.4645" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.166 0.1175 0.0145" rgba="0.3432 0.3984 0.3179 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.166 0.1175 0.0145" rgba="0.3432 0.3984 0.3179 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.7625 2.596 0.5105" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.2265 0.176 0.0605" rgba="0.9311 0.8348 0.5478 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.2265 0.176 0.0605" rgba="0.9311 0.8348 0.5478 1"/>
    </body>
    <body name="ent24" mocap="true" pos="6.12 1.914 0.6645" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0325 0.0325 0.0645" rgba="0.98 0.866 0.7376 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0325 0.0325 0.0645" rgba="0.98 0.866 0.7376 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.2065 1.8212 0.5575" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0405 0.076 0.0075" rgba="0.0235 0.1679 0.0543 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0405 0.076 0.0075" rgba="0.0235 0.1679 0.0543 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.952 5.88 1.042" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.071 0.071 0.142" rgba="0.3685 0.5454 0.5975 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.071 0.071 0.142" rgba="0.3685 0.5454 0.5975 1"/>
    </body>
    <body name="ent27" mocap="true" pos="4.7 0.1265 0.066" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0925 0.0925 0.036" rgba="0.2606 0.5199 0.8549 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0925 0.0925 0.036" rgba="0.2606 0.5199 0.8549 1"/>
    </body>
    <body name="ent28" mocap="true" pos="4.55 4.6425 0.4645" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.1655 0.117 0.0145" rgba="0.2898 0.4143 0.3814 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.1655 0.117 0.0145" rgba="0.2898 0.4143 0.3814 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.6 5.88 0.9355" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.0915 0.0915 0.0355" rgba="0.2506 0.422 0.7997 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.0915 0.0915 0.0355" rgba="0.2506 0.422 0.7997 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.3875 2.596 0.5695" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.1675 0.1435 0.1195" rgba="0.8197 0.5772 0.4609 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.1675 0.1435 0.1195" rgba="0.8197 0.5772 0.4609 1"/>
    </body>
    <body name="ent31" mocap="true" pos="6.272 1.686 0.607" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.036 0.0675 0.007" rgba="0.1692 0.0245 0.0577 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.036 0.0675 0.007" rgba="0.1692 0.0245 0.0577 1"/>
    </body>
    <body name="ent32" mocap="true" pos="6.272 1.914 0.6135" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.0275 0.0985 0.0135" rgba="0.1759 0.1993 0.2092 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.0275 0.0985 0.0135" rgba="0.1759 0.1993 0.2092 1"/>
    </body>
    <body name="ent33" mocap="true" pos="6.424 1.686 0.6045" euler="0 0 1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.0775 0.0045 0.0045" rgba="0.885 0.8764 0.1704 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.0775 0.0045 0.0045" rgba="0.885 0.8764 0.1704 1"/>
    </body>
    <body name="ent34" mocap="true" pos="0.248 5.64 0.9515" euler="0 0 3.1416">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.1035 0.062 0.0515" rgba="0.6137 0.7667 0.7962 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.1035 0.062 0.0515" rgba="0.6137 0.7667 0.7962 1"/>
    </body>
    <body name="ent35" mocap="true" pos="0.2065 1.3929 0.558" euler="0 0 -1.5708">
      <geom name="ent35_box" type="box" pos="0 0 -50" size="0.027 0.027 0.008" rgba="0.6448 0.5843 0.1821 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 0" size="0.027 0.027 0.008" rgba="0.6448 0.5843 0.1821 1"/>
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
    <text name="lacma.seed" data="38"/>
    <text name="lacma.size" data="6.5 6"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="ArmChair"/>
    <text name="lacma.ent05" data="Dresser"/>
    <text name="lacma.ent06" data="GarbageCan"/>
    <text name="lacma.ent07" data="SideTable"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent11" data="Safe"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent02 spot=1"/>
    <text name="lacma.ent17" data="RemoteControl on=ent02 spot=4"/>
    <text name="lacma.ent18" data="KeyChain on=ent03 spot=4"/>
    <text name="lacma.ent19" data="CreditCard on=ent03 spot=0"/>
    <text name="lacma.ent20" data="Vase on=ent03 spot=2"/>
    <text name="lacma.ent21" data="Candle on=ent07 spot=5"/>
    <text name="lacma.ent22" data="Laptop on=ent02 spot=2"/>
    <text name="lacma.ent23" data="Pillow on=ent00 spot=2"/>
    <text name="lacma.ent24" data="Candle on=ent07 spot=1"/>
    <text name="lacma.ent25" data="CellPhone on=ent01 spot=2"/>
    <text name="lacma.ent26" data="Vase on=ent05 spot=4"/>
    <text name="lacma.ent27" data="Bowl on=ent10 spot=3"/>
    <text name="lacma.ent28" data="Laptop on=ent02 spot=5"/>
    <text name="lacma.ent29" data="Bowl on=ent05 spot=3"/>
    <text name="lacma.ent30" data="Box on=ent00 spot=5"/>
    <text name="lacma.ent31" data="CellPhone on=ent07 spot=2"/>
    <text name="lacma.ent32" data="RemoteControl on=ent07 spot=3"/>
    <text name="lacma.ent33" data="Pencil on=ent07 spot=4"/>
    <text name="lacma.ent34" data="TissueBox on=ent05 spot=2"/>
    <text name="lacma.ent35" data="Watch on=ent01 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="3.5 2.75 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
