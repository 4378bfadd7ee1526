<mujoco model="bathroom_015">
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
    <light name="sun" directional="true" pos="1.875 1.625 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.875 1.625 0" size="0 0 0.05" rgba="0.7795 0.7634 0.8668 1"/>
    <geom name="wall_s" type="box" pos="1.875 -0.05 1.3" size="1.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8298 0.8128 0.743 1"/>
    <geom name="wall_n" type="box" pos="1.875 3.3 1.3" size="1.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8298 0.8128 0.743 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.625 1.3" size="0.05 1.625 1.3" contype="0" conaffinity="1" rgba="0.8298 0.8128 0.743 1"/>
    <geom name="wall_e" type="box" pos="3.8 1.625 1.3" size="0.05 1.625 1.3" contype="0" conaffinity="1" rgba="0.8298 0.8128 0.743 1"/>
    <geom name="ceiling" type="box" pos="1.875 1.625 2.65" size="1.975 1.725 0.05" group="1" rgba="0.8713 0.8534 0.7801 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.3895 2.15 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1503 0.2895 0.21" rgba="0.8713 0.8967 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.2895 0.375" size="0.2505 0.1 0.375" rgba="0.6971 0.7174 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.2505 0.3895 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="2.05 2.981 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.3905 0.269 0.4" rgba="0.8488 0.8239 0.8944 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.209 0.46" size="0.3905 0.06 0.46" rgba="0.6791 0.6591 0.7156 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.3905 0.269 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3.395 0.95 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.7105 0.355 0.075" rgba="0.9633 0.9417 0.9487 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.305 0.275" size="0.7105 0.05 0.275" rgba="0.7706 0.7534 0.7589 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.7105 0.355 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2 0.327 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.92 0.327 0.44" rgba="0.7608 0.7272 0.7623 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.92 0.327 0.02" rgba="0.6086 0.5818 0.6099 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.92 0.327 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.559 2.95 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.191 0.191 0.26" rgba="0.3755 0.3106 0.312 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1719 0.1719 0.015" rgba="0.3004 0.2485 0.2496 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.191 0.191 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.0595 1.5 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 -0.0395 0.85" size="0.1975 0.02 0.25" rgba="0.6868 0.6392 0.7612 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.1975 0.0595 0.02" rgba="0.5494 0.5114 0.609 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.1975 0.0595 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.244 0.4 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.229 0.425" size="0.293 0.015 0.425" rgba="0.6834 0.519 0.3119 1"/>
      <geom name="ent10_left" type="box" pos="-0.278 0 0.425" size="0.015 0.244 0.425" rgba="0.6834 0.519 0.3119 1"/>
      <geom name="ent10_right" type="box" pos="0.278 0 0.425" size="0.015 0.244 0.425" rgba="0.6834 0.519 0.3119 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.263 0.214 0.015" rgba="0.6834 0.519 0.3119 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.263 0.214 0.015" rgba="0.6834 0.519 0.3119 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.293 0.244 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.293 0.244 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.23" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.293 0.015 0.425" size="0.293 0.015 0.425" rgba="0.5809 0.4412 0.2651 1" mass="1"/>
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
    <body name="ent13" pos="1.2 3.012 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.223 0.35" size="0.2615 0.015 0.35" rgba="0.5334 0.4694 0.2292 1"/>
      <geom name="ent13_left" type="box" pos="-0.2465 0 0.35" size="0.015 0.238 0.35" rgba="0.5334 0.4694 0.2292 1"/>
      <geom name="ent13_right" type="box" pos="0.2465 0 0.35" size="0.015 0.238 0.35" rgba="0.5334 0.4694 0.2292 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2315 0.208 0.015" rgba="0.5334 0.4694 0.2292 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2315 0.208 0.015" rgba="0.5334 0.4694 0.2292 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2615 0.238 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.253 0.35" size="0.2615 0.015 0.35" rgba="0.4534 0.399 0.1948 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2015 0.208 0.015" rgba="0.3734 0.3286 0.1604 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="1.7897 2.8165 0.9465" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.039 0.098 0.1465" rgba="0.7044 0.7611 0.8799 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.039 0.098 0.1465" rgba="0.7044 0.7611 0.8799 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.3103 3.0255 0.815" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.0455 0.0305 0.015" rgba="0.8802 0.678 0.8347 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.0455 0.0305 0.015" rgba="0.8802 0.678 0.8347 1"/>
    </body>
    <body name="ent17" mocap="true" pos="3.1925 0.4763 0.1605" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.1305 0.1305 0.0105" rgba="0.5696 0.3589 0.6435 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.1305 0.1305 0.0105" rgba="0.5696 0.3589 0.6435 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.6133 0.1635 0.973" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.053 0.053 0.053" rgba="0.98 0.98 0.9282 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.053 0.053 0.053" rgba="0.98 0.98 0.9282 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.4895 2.2251 0.5435" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.0395 0.0395 0.1235" rgba="0.2663 0.4351 0.9341 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.0395 0.0395 0.1235" rgba="0.2663 0.4351 0.9341 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.0595 1.5329 1.289" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.164 0.0275 0.219" rgba="0.2307 0.5392 0.88 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.164 0.0275 0.219" rgba="0.2307 0.5392 0.88 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.6825 2.2251 0.4735" euler="0 0 -1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0535 0.0535 0.0535" rgba="0.9237 0.98 0.9549 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0535 0.0535 0.0535" rgba="0.9237 0.98 0.9549 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.2965 2.2251 0.516" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0375 0.0375 0.096" rgba="0.4564 0.6384 0.4475 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0375 0.0375 0.096" rgba="0.4564 0.6384 0.4475 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.05 3.0255 0.822" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.0545 0.038 0.022" rgba="0.8707 0.869 0.2546 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.0545 0.038 0.022" rgba="0.8707 0.869 0.2546 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2 0.1635 0.9295" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.121 0.121 0.0095" rgba="0.61 0.2492 0.568 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.121 0.121 0.0095" rgba="0.61 0.2492 0.568 1"/>
    </body>
    <body name="ent25" mocap="true" pos="1.3867 0.4905 0.9335" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.041 0.0275 0.0135" rgba="0.98 0.7243 0.8469 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.041 0.0275 0.0135" rgba="0.98 0.7243 0.8469 1"/>
    </body>
    <body name="ent26" mocap="true" pos="2.6133 0.4905 1.0155" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.037 0.037 0.0955" rgba="0.4415 0.6633 0.4768 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.0955" rgba="0.4415 0.6633 0.4768 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.2965 2.0749 0.5125" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.036 0.036 0.0925" rgba="0.4173 0.6784 0.3441 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.036 0.036 0.0925" rgba="0.4173 0.6784 0.3441 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.4895 2.0749 0.5145" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0365 0.0365 0.0945" rgba="0.367 0.7646 0.4072 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0365 0.0365 0.0945" rgba="0.367 0.7646 0.4072 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.6825 2.0749 0.5535" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.043 0.043 0.1335" rgba="0.121 0.5488 0.9421 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.043 0.043 0.1335" rgba="0.121 0.5488 0.9421 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.1925 1.4237 0.165" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0455 0.03 0.015" rgba="0.98 0.6526 0.7483 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0455 0.03 0.015" rgba="0.98 0.6526 0.7483 1"/>
    </body>
    <body name="ent31" mocap="true" pos="1.3867 0.1635 0.97" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.05 0.05 0.05" rgba="0.969 0.98 0.98 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.05 0.05 0.05" rgba="0.969 0.98 0.98 1"/>
    </body>
    <body name="ent32" mocap="true" pos="2.05 2.8165 0.8155" euler="0 0 3.1416">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.0465 0.031 0.0155" rgba="0.98 0.6309 0.8446 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.0465 0.031 0.0155" rgba="0.98 0.6309 0.8446 1"/>
    </body>
    <body name="ent33" mocap="true" pos="3.4975 0.95 0.1605" euler="0 0 1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.1305 0.1305 0.0105" rgba="0.5321 0.3511 0.6696 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.1305 0.1305 0.0105" rgba="0.5321 0.3511 0.6696 1"/>
    </body>
    <body name="ent34" mocap="true" pos="2 0.4905 0.9365" euler="0 0 0">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.0495 0.033 0.0165" rgba="0.98 0.6796 0.7298 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.0495 0.033 0.0165" rgba="0.98 0.6796 0.7298 1"/>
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
    <text name="lacma.seed" data="15"/>
    <text name="lacma.size" data="3.75 3.25"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=2"/>
    <text name="lacma.ent16" data="SoapBar on=ent01 spot=4"/>
    <text name="lacma.ent17" data="Cloth on=ent02 spot=1"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent03 spot=5"/>
    <text name="lacma.ent19" data="SprayBottle on=ent00 spot=2"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=0"/>
    <text name="lacma.ent21" data="ToiletPaper on=ent00 spot=0"/>
    <text name="lacma.ent22" data="SoapBottle on=ent00 spot=4"/>
    <text name="lacma.ent23" data="DishSponge on=ent01 spot=3"/>
    <text name="lacma.ent24" data="Cloth on=ent03 spot=3"/>
    <text name="lacma.ent25" data="SoapBar on=ent03 spot=1"/>
    <text name="lacma.ent26" data="SoapBottle on=ent03 spot=2"/>
    <text name="lacma.ent27" data="SoapBottle on=ent00 spot=5"/>
    <text name="lacma.ent28" data="SoapBottle on=ent00 spot=3"/>
    <text name="lacma.ent29" data="SprayBottle on=ent00 spot=1"/>
    <text name="lacma.ent30" data="SoapBar on=ent02 spot=2"/>
    <text name="lacma.ent31" data="ToiletPaper on=ent03 spot=4"/>
    <text name="lacma.ent32" data="SoapBar on=ent01 spot=0"/>
    <text name="lacma.ent33" data="Cloth on=ent02 spot=3"/>
    <text name="lacma.ent34" data="SoapBar on=ent03 spot=0"/>
  </custom>
  <keyframe>
    <key name="start" qpos="0.75 1.25 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
