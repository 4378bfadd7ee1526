<mujoco model="bathroom_024">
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
    <light name="sun" directional="true" pos="1.625 1.875 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.625 1.875 0" size="0 0 0.05" rgba="0.8163 0.7929 0.7626 1"/>
    <geom name="wall_s" type="box" pos="1.625 -0.05 1.3" size="1.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8964 0.8343 0.7695 1"/>
    <geom name="wall_n" type="box" pos="1.625 3.8 1.3" size="1.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8964 0.8343 0.7695 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.8964 0.8343 0.7695 1"/>
    <geom name="wall_e" type="box" pos="3.3 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.8964 0.8343 0.7695 1"/>
    <geom name="ceiling" type="box" pos="1.625 1.875 2.65" size="1.725 1.975 0.05" group="1" rgba="0.9412 0.876 0.808 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.65 3.3585 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1509 0.2915 0.21" rgba="0.98 0.8721 0.9586 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.2915 0.375" size="0.2515 0.1 0.375" rgba="0.784 0.6977 0.7669 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.2515 0.3915 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="2.3 0.338 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4905 0.338 0.4" rgba="0.8366 0.9428 0.8881 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.278 0.46" size="0.4905 0.06 0.46" rgba="0.6693 0.7542 0.7105 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4905 0.338 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1 3.369 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.7615 0.381 0.075" rgba="0.9649 0.98 0.98 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.331 0.275" size="0.7615 0.05 0.275" rgba="0.7719 0.784 0.784 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.7615 0.381 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.3445 1.05 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.928 0.3445 0.44" rgba="0.8525 0.8362 0.6684 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.928 0.3445 0.02" rgba="0.682 0.669 0.5347 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.928 0.3445 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.075 0.7 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.175 0.175 0.26" rgba="0.332 0.4146 0.2882 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1575 0.1575 0.015" rgba="0.2656 0.3317 0.2306 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.175 0.175 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.058 3.5 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 -0.038 0.85" size="0.1935 0.02 0.25" rgba="0.7292 0.6317 0.7579 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.1935 0.058 0.02" rgba="0.5834 0.5054 0.6063 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.1935 0.058 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3.021 2.15 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.214 0.425" size="0.275 0.015 0.425" rgba="0.6951 0.5341 0.3448 1"/>
      <geom name="ent10_left" type="box" pos="-0.26 0 0.425" size="0.015 0.229 0.425" rgba="0.6951 0.5341 0.3448 1"/>
      <geom name="ent10_right" type="box" pos="0.26 0 0.425" size="0.015 0.229 0.425" rgba="0.6951 0.5341 0.3448 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.245 0.199 0.015" rgba="0.6951 0.5341 0.3448 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.245 0.199 0.015" rgba="0.6951 0.5341 0.3448 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.275 0.229 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.275 0.229 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.97" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.275 0.015 0.425" size="0.275 0.015 0.425" rgba="0.5908 0.454 0.2931 1" mass="1"/>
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
    <body name="ent13" pos="1.4 0.2655 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.2505 0.35" size="0.292 0.015 0.35" rgba="0.5466 0.3417 0.3685 1"/>
      <geom name="ent13_left" type="box" pos="-0.277 0 0.35" size="0.015 0.2655 0.35" rgba="0.5466 0.3417 0.3685 1"/>
      <geom name="ent13_right" type="box" pos="0.277 0 0.35" size="0.015 0.2655 0.35" rgba="0.5466 0.3417 0.3685 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.262 0.2355 0.015" rgba="0.5466 0.3417 0.3685 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.262 0.2355 0.015" rgba="0.5466 0.3417 0.3685 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.292 0.2655 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2805 0.35" size="0.292 0.015 0.35" rgba="0.4646 0.2905 0.3133 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.232 0.2355 0.015" rgba="0.3826 0.2392 0.258 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="2.627 0.537 0.9375" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0365 0.092 0.1375" rgba="0.7799 0.7553 0.7441 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0365 0.092 0.1375" rgba="0.7799 0.7553 0.7441 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.7255 3.4528 0.436" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.0485 0.0325 0.016" rgba="0.9615 0.6718 0.7896 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.0485 0.0325 0.016" rgba="0.9615 0.6718 0.7896 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1 3.4845 0.1605" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.1285 0.1285 0.0105" rgba="0.4961 0.3017 0.67 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.1285 0.1285 0.0105" rgba="0.4961 0.3017 0.67 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.1722 1.6687 0.9695" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.0495 0.0495 0.0495" rgba="0.98 0.98 0.98 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.0495 0.0495 0.0495" rgba="0.98 0.98 0.98 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.5745 3.2585 0.557" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.044 0.044 0.137" rgba="0.2759 0.5679 0.9439 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.044 0.044 0.137" rgba="0.2759 0.5679 0.9439 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.058 3.5322 1.254" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.138 0.023 0.184" rgba="0.3103 0.6309 0.7723 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.138 0.023 0.184" rgba="0.3103 0.6309 0.7723 1"/>
    </body>
    <body name="ent21" mocap="true" pos="1.5077 3.4845 0.1595" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.1175 0.1175 0.0095" rgba="0.4764 0.223 0.6586 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.1175 0.1175 0.0095" rgba="0.4764 0.223 0.6586 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.5168 1.6687 0.9345" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.044 0.0295 0.0145" rgba="0.8877 0.6347 0.7258 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.044 0.0295 0.0145" rgba="0.8877 0.6347 0.7258 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.4923 3.4845 0.222" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.036 0.036 0.072" rgba="0.98 0.8823 0.7511 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.036 0.036 0.072" rgba="0.98 0.8823 0.7511 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.7255 3.2585 0.5465" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0405 0.0405 0.1265" rgba="0.1659 0.5478 0.9228 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0405 0.0405 0.1265" rgba="0.1659 0.5478 0.9228 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.5168 1.05 1.073" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0615 0.0615 0.153" rgba="0.1827 0.6204 0.2451 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0615 0.0615 0.153" rgba="0.1827 0.6204 0.2451 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.1722 0.4313 0.9835" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.032 0.032 0.0635" rgba="0.8867 0.9159 0.6924 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.032 0.032 0.0635" rgba="0.8867 0.9159 0.6924 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.3 0.259 0.82" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.0495 0.0345 0.02" rgba="0.9447 0.8123 0.2469 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.0495 0.0345 0.02" rgba="0.9447 0.8123 0.2469 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.1722 1.05 0.9305" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.128 0.128 0.0105" rgba="0.4901 0.2952 0.6608 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.128 0.128 0.0105" rgba="0.4901 0.2952 0.6608 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2.7255 3.0642 0.5455" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.04 0.04 0.1255" rgba="0.1657 0.513 0.9453 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.04 0.04 0.1255" rgba="0.1657 0.513 0.9453 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0 0 -50" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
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
    <text name="lacma.seed" data="24"/>
    <text name="lacma.size" data="3.25 3.75"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=2"/>
    <text name="lacma.ent16" data="SoapBar on=ent00 spot=4"/>
    <text name="lacma.ent17" data="Cloth on=ent02 spot=3"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent03 spot=4"/>
    <text name="lacma.ent19" data="SprayBottle on=ent00 spot=3"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=0"/>
    <text name="lacma.ent21" data="Cloth on=ent02 spot=4"/>
    <text name="lacma.ent22" data="SoapBar on=ent03 spot=1"/>
    <text name="lacma.ent23" data="Candle on=ent02 spot=5"/>
    <text name="lacma.ent24" data="SprayBottle on=ent00 spot=2"/>
    <text name="lacma.ent25" data="ScrubBrush on=ent03 spot=0"/>
    <text name="lacma.ent26" data="Candle on=ent03 spot=5"/>
    <text name="lacma.ent27" data="DishSponge on=ent01 spot=3"/>
    <text name="lacma.ent28" data="Cloth on=ent03 spot=3"/>
    <text name="lacma.ent29" data="SprayBottle on=ent00 spot=0"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.75 1.75 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
