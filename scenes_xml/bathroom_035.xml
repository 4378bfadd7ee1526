<mujoco model="bathroom_035">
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
    <light name="sun" directional="true" pos="1.875 1.875 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.875 1.875 0" size="0 0 0.05" rgba="0.8543 0.763 0.7667 1"/>
    <geom name="wall_s" type="box" pos="1.875 -0.05 1.3" size="1.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8811 0.8795 0.7424 1"/>
    <geom name="wall_n" type="box" pos="1.875 3.8 1.3" size="1.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8811 0.8795 0.7424 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.8811 0.8795 0.7424 1"/>
    <geom name="wall_e" type="box" pos="3.8 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.8811 0.8795 0.7424 1"/>
    <geom name="ceiling" type="box" pos="1.875 1.875 2.65" size="1.975 1.975 0.05" group="1" rgba="0.9252 0.9235 0.7796 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.359 0.85 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1383 0.259 0.21" rgba="0.9687 0.9179 0.9251 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.259 0.375" size="0.2305 0.1 0.375" rgba="0.7749 0.7343 0.7401 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.2305 0.359 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="3.4455 2.95 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4425 0.3045 0.4" rgba="0.8329 0.8653 0.89 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2445 0.46" size="0.4425 0.06 0.46" rgba="0.6663 0.6922 0.712 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4425 0.3045 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3.3645 1 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.771 0.3855 0.075" rgba="0.9267 0.9112 0.8854 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.3355 0.275" size="0.771 0.05 0.275" rgba="0.7413 0.729 0.7084 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.771 0.3855 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="1.75 0.286 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.9745 0.286 0.44" rgba="0.7214 0.8207 0.7862 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.9745 0.286 0.02" rgba="0.5771 0.6565 0.629 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.9745 0.286 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.171 2.4 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.171 0.171 0.26" rgba="0.2679 0.3301 0.3167 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1539 0.1539 0.015" rgba="0.2144 0.2641 0.2534 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.171 0.171 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="2.9 3.69 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 -0.04 0.85" size="0.1995 0.02 0.25" rgba="0.692 0.6258 0.7322 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.1995 0.06 0.02" rgba="0.5536 0.5006 0.5858 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.1995 0.06 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="2.2 3.495 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.24 0.425" size="0.3055 0.015 0.425" rgba="0.6084 0.4491 0.4242 1"/>
      <geom name="ent10_left" type="box" pos="-0.2905 0 0.425" size="0.015 0.255 0.425" rgba="0.6084 0.4491 0.4242 1"/>
      <geom name="ent10_right" type="box" pos="0.2905 0 0.425" size="0.015 0.255 0.425" rgba="0.6084 0.4491 0.4242 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2755 0.225 0.015" rgba="0.6084 0.4491 0.4242 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2755 0.225 0.015" rgba="0.6084 0.4491 0.4242 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.3055 0.255 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3055 0.255 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.42" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3055 0.015 0.425" size="0.3055 0.015 0.425" rgba="0.5171 0.3817 0.3605 1" mass="1"/>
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
    <body name="ent13" pos="0.246 3.05 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.231 0.35" size="0.271 0.015 0.35" rgba="0.5137 0.4424 0.3609 1"/>
      <geom name="ent13_left" type="box" pos="-0.256 0 0.35" size="0.015 0.246 0.35" rgba="0.5137 0.4424 0.3609 1"/>
      <geom name="ent13_right" type="box" pos="0.256 0 0.35" size="0.015 0.246 0.35" rgba="0.5137 0.4424 0.3609 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.241 0.216 0.015" rgba="0.5137 0.4424 0.3609 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.241 0.216 0.015" rgba="0.5137 0.4424 0.3609 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.271 0.246 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.261 0.35" size="0.271 0.015 0.35" rgba="0.4366 0.376 0.3068 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.211 0.216 0.015" rgba="0.3596 0.3097 0.2526 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="3.2633 2.95 0.9625" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0435 0.1085 0.1625" rgba="0.6807 0.793 0.7812 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0435 0.1085 0.1625" rgba="0.6807 0.793 0.7812 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.459 0.9192 0.4355" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.047 0.0315 0.0155" rgba="0.98 0.6281 0.7716 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.047 0.0315 0.0155" rgba="0.98 0.6281 0.7716 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.9379 0.286 0.9295" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.1165 0.1165 0.0095" rgba="0.5643 0.3464 0.659 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.1165 0.1165 0.0095" rgba="0.5643 0.3464 0.659 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.2863 0.7808 0.473" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.053 0.053 0.053" rgba="0.9522 0.98 0.98 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.053 0.053 0.053" rgba="0.9522 0.98 0.98 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.2863 0.9192 0.547" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.0405 0.0405 0.127" rgba="0.1459 0.5055 0.8779 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.0405 0.0405 0.127" rgba="0.1459 0.5055 0.8779 1"/>
    </body>
    <body name="ent20" mocap="true" pos="2.9333 3.69 1.2745" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.153 0.0255 0.2045" rgba="0.3306 0.5563 0.9297 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.153 0.0255 0.2045" rgba="0.3306 0.5563 0.9297 1"/>
    </body>
    <body name="ent21" mocap="true" pos="1.9124 0.286 0.9905" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0355 0.0355 0.0705" rgba="0.9542 0.8602 0.7669 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0355 0.0355 0.0705" rgba="0.9542 0.8602 0.7669 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.4823 1 0.392" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0805 0.0805 0.242" rgba="0.5164 0.2705 0.0495 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0805 0.0805 0.242" rgba="0.5164 0.2705 0.0495 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.4823 1.514 0.1645" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.043 0.029 0.0145" rgba="0.8758 0.6653 0.7847 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.043 0.029 0.0145" rgba="0.8758 0.6653 0.7847 1"/>
    </body>
    <body name="ent24" mocap="true" pos="3.2633 3.245 0.8195" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0485 0.034 0.0195" rgba="0.9436 0.8497 0.2212 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0485 0.034 0.0195" rgba="0.9436 0.8497 0.2212 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.5621 0.286 0.938" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0455 0.032 0.018" rgba="0.98 0.8097 0.271 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0455 0.032 0.018" rgba="0.98 0.8097 0.271 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.6317 0.9192 0.47" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.05 0.05 0.05" rgba="0.9414 0.98 0.98 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.05 0.05 0.05" rgba="0.9414 0.98 0.98 1"/>
    </body>
    <body name="ent27" mocap="true" pos="1.5876 0.286 0.972" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.104 0.0625 0.052" rgba="0.578 0.778 0.8986 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.104 0.0625 0.052" rgba="0.578 0.778 0.8986 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.2373 0.286 1.0565" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0435 0.0435 0.1365" rgba="0.1918 0.5343 0.8923 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0435 0.0435 0.1365" rgba="0.1918 0.5343 0.8923 1"/>
    </body>
    <body name="ent29" mocap="true" pos="3.5077 3.245 0.8185" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0465 0.0325 0.0185" rgba="0.98 0.7787 0.1228 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0465 0.0325 0.0185" rgba="0.98 0.7787 0.1228 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.1468 1.514 0.1595" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.1175 0.1175 0.0095" rgba="0.472 0.3386 0.5611 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.1175 0.1175 0.0095" rgba="0.472 0.3386 0.5611 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.6317 0.7808 0.5715" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.0605 0.0605 0.1515" rgba="0.1246 0.5727 0.2561 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.0605 0.0605 0.1515" rgba="0.1246 0.5727 0.2561 1"/>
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
    <text name="lacma.seed" data="35"/>
    <text name="lacma.size" data="3.75 3.75"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=0"/>
    <text name="lacma.ent16" data="SoapBar on=ent00 spot=2"/>
    <text name="lacma.ent17" data="Cloth on=ent03 spot=4"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent00 spot=5"/>
    <text name="lacma.ent19" data="SprayBottle on=ent00 spot=4"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=0"/>
    <text name="lacma.ent21" data="Candle on=ent03 spot=1"/>
    <text name="lacma.ent22" data="Plunger on=ent02 spot=3"/>
    <text name="lacma.ent23" data="SoapBar on=ent02 spot=5"/>
    <text name="lacma.ent24" data="DishSponge on=ent01 spot=2"/>
    <text name="lacma.ent25" data="DishSponge on=ent03 spot=5"/>
    <text name="lacma.ent26" data="ToiletPaper on=ent00 spot=0"/>
    <text name="lacma.ent27" data="TissueBox on=ent03 spot=0"/>
    <text name="lacma.ent28" data="SprayBottle on=ent03 spot=3"/>
    <text name="lacma.ent29" data="DishSponge on=ent01 spot=5"/>
    <text name="lacma.ent30" data="Cloth on=ent02 spot=2"/>
    <text name="lacma.ent31" data="ScrubBrush on=ent00 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="0.75 3 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
