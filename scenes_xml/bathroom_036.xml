<mujoco model="bathroom_036">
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
    <geom name="floor" type="plane" pos="1.875 1.625 0" size="0 0 0.05" rgba="0.8332 0.8307 0.8052 1"/>
    <geom name="wall_s" type="box" pos="1.875 -0.05 1.3" size="1.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8742 0.7992 0.7449 1"/>
    <geom name="wall_n" type="box" pos="1.875 3.3 1.3" size="1.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8742 0.7992 0.7449 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.625 1.3" size="0.05 1.625 1.3" contype="0" conaffinity="1" rgba="0.8742 0.7992 0.7449 1"/>
    <geom name="wall_e" type="box" pos="3.8 1.625 1.3" size="0.05 1.625 1.3" contype="0" conaffinity="1" rgba="0.8742 0.7992 0.7449 1"/>
    <geom name="ceiling" type="box" pos="1.875 1.625 2.65" size="1.975 1.725 0.05" group="1" rgba="0.918 0.8392 0.7822 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.4105 2.55 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1311 0.2395 0.21" rgba="0.98 0.8993 0.9158 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.2395 0.375" size="0.2185 0.1 0.375" rgba="0.784 0.7194 0.7327 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.2185 0.3395 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.347 2.2 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.504 0.347 0.4" rgba="0.7951 0.8704 0.9694 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.287 0.46" size="0.504 0.06 0.46" rgba="0.6361 0.6964 0.7755 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.504 0.347 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.95 0.4345 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.8685 0.4345 0.075" rgba="0.98 0.8727 0.8767 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.3845 0.275" size="0.8685 0.05 0.275" rgba="0.784 0.6982 0.7013 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.8685 0.4345 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="1.65 2.9365 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.887 0.3135 0.44" rgba="0.7487 0.7246 0.7399 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.887 0.3135 0.02" rgba="0.599 0.5797 0.592 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.887 0.3135 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.1745 0.8 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1745 0.1745 0.26" rgba="0.3273 0.2806 0.267 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.157 0.157 0.015" rgba="0.2618 0.2245 0.2136 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1745 0.1745 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.45 0.059 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 -0.039 0.85" size="0.1965 0.02 0.25" rgba="0.7238 0.7253 0.6886 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.1965 0.059 0.02" rgba="0.5791 0.5802 0.5509 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.1965 0.059 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3.48 1.25 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.255 0.425" size="0.324 0.015 0.425" rgba="0.6941 0.4694 0.4041 1"/>
      <geom name="ent10_left" type="box" pos="-0.309 0 0.425" size="0.015 0.27 0.425" rgba="0.6941 0.4694 0.4041 1"/>
      <geom name="ent10_right" type="box" pos="0.309 0 0.425" size="0.015 0.27 0.425" rgba="0.6941 0.4694 0.4041 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.294 0.24 0.015" rgba="0.6941 0.4694 0.4041 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.294 0.24 0.015" rgba="0.6941 0.4694 0.4041 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.324 0.27 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.324 0.27 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.71" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.324 0.015 0.425" size="0.324 0.015 0.425" rgba="0.59 0.399 0.3435 1" mass="1"/>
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
    <body name="ent13" pos="3.5315 0.3 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2035 0.35" size="0.2405 0.015 0.35" rgba="0.4853 0.3694 0.3348 1"/>
      <geom name="ent13_left" type="box" pos="-0.2255 0 0.35" size="0.015 0.2185 0.35" rgba="0.4853 0.3694 0.3348 1"/>
      <geom name="ent13_right" type="box" pos="0.2255 0 0.35" size="0.015 0.2185 0.35" rgba="0.4853 0.3694 0.3348 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2105 0.1885 0.015" rgba="0.4853 0.3694 0.3348 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2105 0.1885 0.015" rgba="0.4853 0.3694 0.3348 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2405 0.2185 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2335 0.35" size="0.2405 0.015 0.35" rgba="0.4125 0.314 0.2846 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.1805 0.1885 0.015" rgba="0.3397 0.2586 0.2344 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.2635 2.2 0.9415" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0375 0.0945 0.1415" rgba="0.7841 0.7822 0.8533 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0375 0.0945 0.1415" rgba="0.7841 0.7822 0.8533 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.3105 2.6155 0.4365" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.049 0.033 0.0165" rgba="0.94 0.7448 0.8733 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.049 0.033 0.0165" rgba="0.94 0.7448 0.8733 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.65 3.0932 0.9295" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.118 0.118 0.0095" rgba="0.5801 0.3707 0.6235 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.118 0.118 0.0095" rgba="0.5801 0.3707 0.6235 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.0587 2.7798 0.973" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.053 0.053 0.053" rgba="0.9654 0.9634 0.98 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.053 0.053 0.053" rgba="0.9654 0.9634 0.98 1"/>
    </body>
    <body name="ent19" mocap="true" pos="1.65 2.7798 1.033" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.036 0.036 0.113" rgba="0.1266 0.5453 0.8265 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.036 0.036 0.113" rgba="0.1266 0.5453 0.8265 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.4173 0.059 1.2635" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.1455 0.024 0.1935" rgba="0.2653 0.5795 0.8444 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.1455 0.024 0.1935" rgba="0.2653 0.5795 0.8444 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.2413 2.7798 0.9355" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.046 0.0305 0.0155" rgba="0.98 0.7772 0.7241 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.046 0.0305 0.0155" rgba="0.98 0.7772 0.7241 1"/>
    </body>
    <body name="ent22" mocap="true" pos="1.0587 3.0932 0.9685" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.097 0.0585 0.0485" rgba="0.6313 0.7337 0.7849 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.097 0.0585 0.0485" rgba="0.6313 0.7337 0.7849 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.2413 3.0932 1.04" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0385 0.0385 0.12" rgba="0.2505 0.5657 0.8564 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0385 0.0385 0.12" rgba="0.2505 0.5657 0.8564 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.95 0.6767 0.1605" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.132 0.132 0.0105" rgba="0.5341 0.3576 0.603 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.132 0.132 0.0105" rgba="0.5341 0.3576 0.603 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.529 0.6767 0.3965" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.082 0.082 0.2465" rgba="0.4781 0.1748 0.1253 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.082 0.082 0.2465" rgba="0.4781 0.1748 0.1253 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.4702 2.6155 0.5455" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.04 0.04 0.1255" rgba="0.2558 0.5718 0.8974 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.04 0.04 0.1255" rgba="0.2558 0.5718 0.8974 1"/>
    </body>
    <body name="ent27" mocap="true" pos="3.4702 2.4845 0.479" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.059 0.059 0.059" rgba="0.98 0.9784 0.957 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.059 0.059 0.059" rgba="0.98 0.9784 0.957 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.5505 2.2 0.8215" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.054 0.0375 0.0215" rgba="0.8901 0.8249 0.2073 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.054 0.0375 0.0215" rgba="0.8901 0.8249 0.2073 1"/>
    </body>
    <body name="ent29" mocap="true" pos="3.1508 2.6155 0.5675" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.059 0.059 0.1475" rgba="0.1706 0.5646 0.34 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.059 0.059 0.1475" rgba="0.1706 0.5646 0.34 1"/>
    </body>
    <body name="ent30" mocap="true" pos="1.371 0.6767 0.379" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.0765 0.0765 0.229" rgba="0.5356 0.168 0.0772 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.0765 0.0765 0.229" rgba="0.5356 0.168 0.0772 1"/>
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
    <text name="lacma.seed" data="36"/>
    <text name="lacma.size" data="3.75 3.25"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=3"/>
    <text name="lacma.ent16" data="SoapBar on=ent00 spot=3"/>
    <text name="lacma.ent17" data="Cloth on=ent03 spot=3"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent03 spot=2"/>
    <text name="lacma.ent19" data="SprayBottle on=ent03 spot=0"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=0"/>
    <text name="lacma.ent21" data="SoapBar on=ent03 spot=1"/>
    <text name="lacma.ent22" data="TissueBox on=ent03 spot=5"/>
    <text name="lacma.ent23" data="SprayBottle on=ent03 spot=4"/>
    <text name="lacma.ent24" data="Cloth on=ent02 spot=0"/>
    <text name="lacma.ent25" data="Plunger on=ent02 spot=2"/>
    <text name="lacma.ent26" data="SprayBottle on=ent00 spot=5"/>
    <text name="lacma.ent27" data="ToiletPaper on=ent00 spot=4"/>
    <text name="lacma.ent28" data="DishSponge on=ent01 spot=0"/>
    <text name="lacma.ent29" data="ScrubBrush on=ent00 spot=1"/>
    <text name="lacma.ent30" data="Plunger on=ent02 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.75 2 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
