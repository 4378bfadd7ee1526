<mujoco model="bedroom_028">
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
    <light name="sun" directional="true" pos="2 2 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2 2 0" size="0 0 0.05" rgba="0.558 0.4966 0.3922 1"/>
    <geom name="wall_s" type="box" pos="2 -0.05 1.3" size="2.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8147 0.8452 0.852 1"/>
    <geom name="wall_n" type="box" pos="2 4.05 1.3" size="2.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8147 0.8452 0.852 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2 1.3" size="0.05 2 1.3" contype="0" conaffinity="1" rgba="0.8147 0.8452 0.852 1"/>
    <geom name="wall_e" type="box" pos="4.05 2 1.3" size="0.05 2 1.3" contype="0" conaffinity="1" rgba="0.8147 0.8452 0.852 1"/>
    <geom name="ceiling" type="box" pos="2 2 2.65" size="2.1 2.1 0.05" group="1" rgba="0.8554 0.8875 0.8946 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.2 0.9435 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.755 0.8935 0.3" rgba="0.818 0.7964 0.9596 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.8935 0.5" size="0.755 0.05 0.5" rgba="0.6544 0.6371 0.7677 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.755 0.9435 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="3.6385 0.9 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.723 0.3615 0.025" rgba="0.4951 0.4012 0.2146 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.4338 0.2169 0.35" rgba="0.3961 0.3209 0.1717 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.723 0.3615 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.258 2.6 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.567 0.258 0.43" rgba="0.4235 0.323 0.2017 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.567 0.258 0.02" rgba="0.3388 0.2584 0.1614 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.567 0.258 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2.8 3.7595 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2405 0.2405 0.025" rgba="0.633 0.4006 0.3372 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1443 0.1443 0.275" rgba="0.5064 0.3204 0.2697 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2405 0.2405 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="1.15 0.15 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.15 0.15 0.26" rgba="0.2805 0.2776 0.3788 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.135 0.135 0.015" rgba="0.2244 0.2221 0.3031 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.15 0.15 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0 0 -50" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 0 0.13" size="0.15 0.15 0.13" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.28" size="0.15 0.15 0.02" rgba="0.4 0.4 0.4 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.15" size="0.15 0.15 0.15" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.2255 1.4 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.2105 0.275" size="0.2255 0.015 0.275" rgba="0.2792 0.3395 0.3781 1"/>
      <geom name="ent10_left" type="box" pos="-0.2105 0 0.275" size="0.015 0.2255 0.275" rgba="0.2792 0.3395 0.3781 1"/>
      <geom name="ent10_right" type="box" pos="0.2105 0 0.275" size="0.015 0.2255 0.275" rgba="0.2792 0.3395 0.3781 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.535" size="0.1955 0.1955 0.015" rgba="0.2792 0.3395 0.3781 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.1955 0.1955 0.015" rgba="0.2792 0.3395 0.3781 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.275" size="0.2255 0.2255 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2255 0.2255 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.33" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2255 0.015 0.275" size="0.2255 0.015 0.275" rgba="0.2373 0.2885 0.3214 1" mass="1"/>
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
    <body name="ent13" pos="3.7195 2.15 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2655 0.35" size="0.3085 0.015 0.35" rgba="0.5615 0.47 0.29 1"/>
      <geom name="ent13_left" type="box" pos="-0.2935 0 0.35" size="0.015 0.2805 0.35" rgba="0.5615 0.47 0.29 1"/>
      <geom name="ent13_right" type="box" pos="0.2935 0 0.35" size="0.015 0.2805 0.35" rgba="0.5615 0.47 0.29 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2785 0.2505 0.015" rgba="0.5615 0.47 0.29 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2785 0.2505 0.015" rgba="0.5615 0.47 0.29 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.3085 0.2805 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2955 0.35" size="0.3085 0.015 0.35" rgba="0.4773 0.3995 0.2465 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2485 0.2505 0.015" rgba="0.3931 0.329 0.203 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="1.8 3.763 0" euler="0 0 3.1416">
      <geom name="ent14_back" type="box" pos="0 -0.222 0.35" size="0.2605 0.015 0.35" rgba="0.5333 0.3686 0.3267 1"/>
      <geom name="ent14_left" type="box" pos="-0.2455 0 0.35" size="0.015 0.237 0.35" rgba="0.5333 0.3686 0.3267 1"/>
      <geom name="ent14_right" type="box" pos="0.2455 0 0.35" size="0.015 0.237 0.35" rgba="0.5333 0.3686 0.3267 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.2305 0.207 0.015" rgba="0.5333 0.3686 0.3267 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.2305 0.207 0.015" rgba="0.5333 0.3686 0.3267 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.2605 0.237 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.252 0.35" size="0.2605 0.015 0.35" rgba="0.4533 0.3133 0.2777 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.2005 0.207 0.015" rgba="0.3733 0.258 0.2287 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="3.8192 0.9 0.991" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1175 0.1175 0.241" rgba="0.8768 0.7707 0.5425 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1175 0.1175 0.241" rgba="0.8768 0.7707 0.5425 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.129 2.978 0.9205" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1135 0.0825 0.0205" rgba="0.5455 0.1989 0.2636 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1135 0.0825 0.0205" rgba="0.5455 0.1989 0.2636 1"/>
    </body>
    <body name="ent17" mocap="true" pos="3.8192 1.382 0.758" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0435 0.081 0.008" rgba="0.0894 0.0597 0.1014 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0435 0.081 0.008" rgba="0.0894 0.0597 0.1014 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.6797 3.7595 0.6525" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0475 0.0475 0.0525" rgba="0.8825 0.9493 0.8785 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0475 0.0475 0.0525" rgba="0.8825 0.9493 0.8785 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.6797 3.5992 0.646" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.055 0.032 0.046" rgba="0.7496 0.2249 0.1203 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.055 0.032 0.046" rgba="0.7496 0.2249 0.1203 1"/>
    </body>
    <body name="ent20" mocap="true" pos="2.9203 3.5992 0.6055" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.0925 0.0055 0.0055" rgba="0.916 0.8306 0.1042 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.0925 0.0055 0.0055" rgba="0.916 0.8306 0.1042 1"/>
    </body>
    <body name="ent21" mocap="true" pos="1.6998 3.625 0.095" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0625 0.0625 0.005" rgba="0.8819 0.8996 0.9351 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0625 0.0625 0.005" rgba="0.8819 0.8996 0.9351 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.9203 3.7595 0.6575" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0525 0.0525 0.0575" rgba="0.8583 0.9332 0.8068 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0525 0.0525 0.0575" rgba="0.8583 0.9332 0.8068 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.4578 1.382 0.8645" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.16 0.1375 0.1145" rgba="0.762 0.665 0.3931 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.16 0.1375 0.1145" rgba="0.762 0.665 0.3931 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.129 2.6 0.907" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0385 0.0725 0.007" rgba="0.0403 0.1313 0.0403 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0385 0.0725 0.007" rgba="0.0403 0.1313 0.0403 1"/>
    </body>
    <body name="ent25" mocap="true" pos="3.4578 0.9 0.8705" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0575 0.0575 0.1205" rgba="0.7963 0.6272 0.5638 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0575 0.0575 0.1205" rgba="0.7963 0.6272 0.5638 1"/>
    </body>
    <body name="ent26" mocap="true" pos="2.9203 3.9198 0.652" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.062 0.036 0.052" rgba="0.7367 0.2203 0.2059 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.062 0.036 0.052" rgba="0.7367 0.2203 0.2059 1"/>
    </body>
    <body name="ent27" mocap="true" pos="1.8225 0.3978 0.62" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.109 0.0795 0.02" rgba="0.6751 0.1213 0.308 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.109 0.0795 0.02" rgba="0.6751 0.1213 0.308 1"/>
    </body>
    <body name="ent28" mocap="true" pos="1.8225 0.9935 0.659" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.221 0.172 0.059" rgba="0.9302 0.8592 0.6165 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.221 0.172 0.059" rgba="0.9302 0.8592 0.6165 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.387 2.978 0.9495" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0985 0.059 0.0495" rgba="0.641 0.7232 0.9269 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0985 0.059 0.0495" rgba="0.641 0.7232 0.9269 1"/>
    </body>
    <body name="ent30" mocap="true" pos="2.6797 3.9198 0.6515" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0615 0.036 0.0515" rgba="0.8134 0.351 0.199 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0615 0.036 0.0515" rgba="0.8134 0.351 0.199 1"/>
    </body>
    <body name="ent31" mocap="true" pos="3.7195 2.2743 0.098" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.026 0.026 0.008" rgba="0.7217 0.5598 0.1704 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.026 0.026 0.008" rgba="0.7217 0.5598 0.1704 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.387 2.222 1.053" euler="0 0 -1.5708">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.0765 0.0765 0.153" rgba="0.2473 0.5377 0.6599 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.0765 0.0765 0.153" rgba="0.2473 0.5377 0.6599 1"/>
    </body>
    <body name="ent33" mocap="true" pos="0.129 2.222 1.0395" euler="0 0 -1.5708">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.07 0.07 0.1395" rgba="0.2794 0.6748 0.5628 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.07 0.07 0.1395" rgba="0.2794 0.6748 0.5628 1"/>
    </body>
    <body name="ent34" mocap="true" pos="2.5775 1.5892 0.725" euler="0 0 0">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.06 0.06 0.125" rgba="0.7651 0.694 0.6724 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.06 0.06 0.125" rgba="0.7651 0.694 0.6724 1"/>
    </body>
    <body name="ent35" mocap="true" pos="1.8225 1.5892 0.658" euler="0 0 0">
      <geom name="ent35_box" type="box" pos="0 0 -50" size="0.218 0.1695 0.058" rgba="0.9266 0.8374 0.6605 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 0" size="0.218 0.1695 0.058" rgba="0.9266 0.8374 0.6605 1"/>
    </body>
    <body name="ent36" mocap="true" pos="2.5775 0.9935 0.66" euler="0 0 0">
      <geom name="ent36_box" type="box" pos="0 0 -50" size="0.225 0.175 0.06" rgba="0.836 0.7352 0.5465 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 0" size="0.225 0.175 0.06" rgba="0.836 0.7352 0.5465 1"/>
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
    <text name="lacma.room_type" data="bedroom"/>
    <text name="lacma.seed" data="28"/>
    <text name="lacma.size" data="4 4"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent10" data="Safe"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent01 spot=3"/>
    <text name="lacma.ent16" data="Book on=ent02 spot=4"/>
    <text name="lacma.ent17" data="CellPhone on=ent01 spot=5"/>
    <text name="lacma.ent18" data="Mug on=ent03 spot=3"/>
    <text name="lacma.ent19" data="AlarmClock on=ent03 spot=1"/>
    <text name="lacma.ent20" data="Pencil on=ent03 spot=0"/>
    <text name="lacma.ent21" data="CD on=ent14 spot=1"/>
    <text name="lacma.ent22" data="Mug on=ent03 spot=2"/>
    <text name="lacma.ent23" data="Box on=ent01 spot=2"/>
    <text name="lacma.ent24" data="CellPhone on=ent02 spot=3"/>
    <text name="lacma.ent25" data="Statue on=ent01 spot=0"/>
    <text name="lacma.ent26" data="AlarmClock on=ent03 spot=4"/>
    <text name="lacma.ent27" data="Book on=ent00 spot=4"/>
    <text name="lacma.ent28" data="Pillow on=ent00 spot=2"/>
    <text name="lacma.ent29" data="TissueBox on=ent02 spot=1"/>
    <text name="lacma.ent30" data="AlarmClock on=ent03 spot=5"/>
    <text name="lacma.ent31" data="Watch on=ent13 spot=3"/>
    <text name="lacma.ent32" data="Vase on=ent02 spot=2"/>
    <text name="lacma.ent33" data="Vase on=ent02 spot=5"/>
    <text name="lacma.ent34" data="Statue on=ent00 spot=1"/>
    <text name="lacma.ent35" data="Pillow on=ent00 spot=0"/>
    <text name="lacma.ent36" data="Pillow on=ent00 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="0.25 0.25 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
