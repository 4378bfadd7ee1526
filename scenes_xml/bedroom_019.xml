<mujoco model="bedroom_019">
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
    <light name="sun" directional="true" pos="2.125 2.875 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.125 2.875 0" size="0 0 0.05" rgba="0.5671 0.421 0.311 1"/>
    <geom name="wall_s" type="box" pos="2.125 -0.05 1.3" size="2.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.9052 0.8442 0.7689 1"/>
    <geom name="wall_n" type="box" pos="2.125 5.8 1.3" size="2.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.9052 0.8442 0.7689 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.875 1.3" size="0.05 2.875 1.3" contype="0" conaffinity="1" rgba="0.9052 0.8442 0.7689 1"/>
    <geom name="wall_e" type="box" pos="4.3 2.875 1.3" size="0.05 2.875 1.3" contype="0" conaffinity="1" rgba="0.9052 0.8442 0.7689 1"/>
    <geom name="ceiling" type="box" pos="2.125 2.875 2.65" size="2.225 2.975 0.05" group="1" rgba="0.9504 0.8864 0.8073 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="1.091 3.1 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.873 1.041 0.3" rgba="0.8707 0.9014 0.9511 1"/>
      <geom name="ent00_v1" type="box" pos="0 -1.041 0.5" size="0.873 0.05 0.5" rgba="0.6966 0.7212 0.7609 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.873 1.091 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.85 0.318 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.6365 0.318 0.025" rgba="0.4304 0.3486 0.2392 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.3819 0.1908 0.35" rgba="0.3443 0.2789 0.1913 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.6365 0.318 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.85 5.4815 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.591 0.2685 0.43" rgba="0.4591 0.2858 0.1949 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.591 0.2685 0.02" rgba="0.3672 0.2286 0.1559 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.591 0.2685 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="3.85 0.25 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.25 0.25 0.025" rgba="0.5814 0.4494 0.3229 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.15 0.15 0.275" rgba="0.4651 0.3595 0.2583 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.25 0.25 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.1865 5.05 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.48 0.1865 0.58" rgba="0.5865 0.5789 0.3682 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.48 0.1865 0.02" rgba="0.4692 0.4632 0.2946 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.48 0.1865 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="4.101 3.5 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.149 0.149 0.26" rgba="0.2393 0.3767 0.3599 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1341 0.1341 0.015" rgba="0.1915 0.3014 0.288 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.149 0.149 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="3.847 4.5 0" euler="0 0 1.5708">
      <geom name="ent06_v0" type="box" pos="0 0.1 0.225" size="0.403 0.303 0.225" rgba="0.5564 0.3702 0.2244 1"/>
      <geom name="ent06_v1" type="box" pos="0 -0.303 0.4" size="0.403 0.1 0.4" rgba="0.4452 0.2962 0.1796 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.4" size="0.403 0.403 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="1.95 0.217 0" euler="0 0 0">
      <geom name="ent07_v0" type="box" pos="0 0 0.575" size="0.217 0.217 0.025" rgba="0.6756 0.4588 0.2274 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.275" size="0.1302 0.1302 0.275" rgba="0.5405 0.367 0.1819 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.3" size="0.217 0.217 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0 0 -50" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.135 0.15" size="0.15 0.015 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent10_left" type="box" pos="-0.135 0 0.15" size="0.015 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent10_right" type="box" pos="0.135 0 0.15" size="0.015 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.285" size="0.12 0.12 0.015" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.12 0.12 0.015" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.15" size="0.15 0.15 0.15" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.15 0.15 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.6" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.15 0.015 0.15" size="0.15 0.015 0.15" rgba="0.425 0.425 0.425 1" mass="1"/>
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
    <body name="ent13" pos="2.8 0.2645 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.2495 0.35" size="0.291 0.015 0.35" rgba="0.5777 0.4406 0.3286 1"/>
      <geom name="ent13_left" type="box" pos="-0.276 0 0.35" size="0.015 0.2645 0.35" rgba="0.5777 0.4406 0.3286 1"/>
      <geom name="ent13_right" type="box" pos="0.276 0 0.35" size="0.015 0.2645 0.35" rgba="0.5777 0.4406 0.3286 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.261 0.2345 0.015" rgba="0.5777 0.4406 0.3286 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.261 0.2345 0.015" rgba="0.5777 0.4406 0.3286 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.291 0.2645 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2795 0.35" size="0.291 0.015 0.35" rgba="0.491 0.3745 0.2793 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.231 0.2345 0.015" rgba="0.4044 0.3084 0.23 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="3.981 1.05 0" euler="0 0 1.5708">
      <geom name="ent14_back" type="box" pos="0 -0.254 0.35" size="0.296 0.015 0.35" rgba="0.5758 0.4692 0.3047 1"/>
      <geom name="ent14_left" type="box" pos="-0.281 0 0.35" size="0.015 0.269 0.35" rgba="0.5758 0.4692 0.3047 1"/>
      <geom name="ent14_right" type="box" pos="0.281 0 0.35" size="0.015 0.269 0.35" rgba="0.5758 0.4692 0.3047 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.266 0.239 0.015" rgba="0.5758 0.4692 0.3047 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.266 0.239 0.015" rgba="0.5758 0.4692 0.3047 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.296 0.269 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.284 0.35" size="0.296 0.015 0.35" rgba="0.4894 0.3989 0.259 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.236 0.239 0.015" rgba="0.4031 0.3285 0.2133 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="1.8415 0.217 0.8165" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1055 0.1055 0.2165" rgba="0.8364 0.7795 0.582 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1055 0.1055 0.2165" rgba="0.8364 0.7795 0.582 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.2743 0.159 0.77" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1095 0.0795 0.02" rgba="0.6562 0.2171 0.2175 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1095 0.0795 0.02" rgba="0.6562 0.2171 0.2175 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.85 5.6158 0.908" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.043 0.08 0.008" rgba="0.0587 0.0379 0.0718 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.043 0.08 0.008" rgba="0.0587 0.0379 0.0718 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.725 0.0833 0.654" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.049 0.049 0.054" rgba="0.9689 0.8477 0.8868 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.049 0.049 0.054" rgba="0.9689 0.8477 0.8868 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.725 0.4167 0.653" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0635 0.037 0.053" rgba="0.7433 0.2857 0.1962 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0635 0.037 0.053" rgba="0.7433 0.2857 0.1962 1"/>
    </body>
    <body name="ent20" mocap="true" pos="1.8415 0.0723 0.605" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.085 0.005 0.005" rgba="0.9306 0.8165 0.0979 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.085 0.005 0.005" rgba="0.9306 0.8165 0.0979 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.8217 1.168 0.095" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0575 0.0575 0.005" rgba="0.8037 0.8033 0.8274 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0575 0.0575 0.005" rgba="0.8037 0.8033 0.8274 1"/>
    </body>
    <body name="ent22" mocap="true" pos="1.141 2.6635 0.659" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.2205 0.1715 0.059" rgba="0.8747 0.7419 0.6042 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.2205 0.1715 0.059" rgba="0.8747 0.7419 0.6042 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.85 5.3472 0.9505" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.061 0.0355 0.0505" rgba="0.7911 0.239 0.2687 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.061 0.0355 0.0505" rgba="0.7911 0.239 0.2687 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.85 0.477 0.8055" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0505 0.0505 0.0555" rgba="0.8717 0.8792 0.8318 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0505 0.0505 0.0555" rgba="0.8717 0.8792 0.8318 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.447 3.5365 0.6165" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.186 0.131 0.0165" rgba="0.3223 0.3789 0.448 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.186 0.131 0.0165" rgba="0.3223 0.3789 0.448 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.4257 0.477 0.757" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.0375 0.0705 0.007" rgba="0.1519 0.1306 0.1382 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.0375 0.0705 0.007" rgba="0.1519 0.1306 0.1382 1"/>
    </body>
    <body name="ent27" mocap="true" pos="1.835 2.6635 0.713" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.054 0.054 0.113" rgba="0.6792 0.6361 0.6606 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.054 0.054 0.113" rgba="0.6792 0.6361 0.6606 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.9155 0.4208 0.1" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.035 0.02 0.01" rgba="0.8296 0.7871 0.3701 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.035 0.02 0.01" rgba="0.8296 0.7871 0.3701 1"/>
    </body>
    <body name="ent29" mocap="true" pos="3.975 0.25 0.6095" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0335 0.019 0.0095" rgba="0.7958 0.6991 0.3441 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0335 0.019 0.0095" rgba="0.7958 0.6991 0.3441 1"/>
    </body>
    <body name="ent30" mocap="true" pos="1.835 3.5365 0.608" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.043 0.0805 0.008" rgba="0.024 0.1297 0.1121 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.043 0.0805 0.008" rgba="0.024 0.1297 0.1121 1"/>
    </body>
    <body name="ent31" mocap="true" pos="3.244 5.3472 1.0535" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.0765 0.0765 0.1535" rgba="0.3322 0.5912 0.6068 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.0765 0.0765 0.1535" rgba="0.3322 0.5912 0.6068 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.4257 0.159 0.8815" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.1845 0.158 0.1315" rgba="0.7899 0.5299 0.4248 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.1845 0.158 0.1315" rgba="0.7899 0.5299 0.4248 1"/>
    </body>
    <body name="ent33" mocap="true" pos="0.447 2.6635 0.654" euler="0 0 -1.5708">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.203 0.158 0.054" rgba="0.9168 0.8712 0.5521 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.203 0.158 0.054" rgba="0.9168 0.8712 0.5521 1"/>
    </body>
    <body name="ent34" mocap="true" pos="3.725 0.25 0.7165" euler="0 0 0">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.056 0.056 0.1165" rgba="0.8267 0.6965 0.5304 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.056 0.056 0.1165" rgba="0.8267 0.6965 0.5304 1"/>
    </body>
    <body name="ent35" mocap="true" pos="0.0933 5.05 1.205" euler="0 0 -1.5708">
      <geom name="ent35_box" type="box" pos="0 0 -50" size="0.061 0.061 0.005" rgba="0.9288 0.8986 0.833 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 0" size="0.061 0.061 0.005" rgba="0.9288 0.8986 0.833 1"/>
    </body>
    <body name="ent36" mocap="true" pos="2.456 5.6158 0.954" euler="0 0 3.1416">
      <geom name="ent36_box" type="box" pos="0 0 0" size="0.1075 0.0645 0.054" rgba="0.661 0.6851 0.7823 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 -50" size="0.1075 0.0645 0.054" rgba="0.661 0.6851 0.7823 1"/>
    </body>
    <body name="ent37" mocap="true" pos="2.0585 0.3617 0.607" euler="0 0 0">
      <geom name="ent37_box" type="box" pos="0 0 0" size="0.037 0.069 0.007" rgba="0.0345 0.1779 0.0645 1"/>
      <geom name="ent37_ell" type="ellipsoid" pos="0 0 -50" size="0.037 0.069 0.007" rgba="0.0345 0.1779 0.0645 1"/>
    </body>
    <body name="ent38" mocap="true" pos="0.2797 4.73 1.33" euler="0 0 -1.5708">
      <geom name="ent38_box" type="box" pos="0 0 0" size="0.0625 0.0625 0.13" rgba="0.7443 0.6674 0.5601 1"/>
      <geom name="ent38_ell" type="ellipsoid" pos="0 0 -50" size="0.0625 0.0625 0.13" rgba="0.7443 0.6674 0.5601 1"/>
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
    <text name="lacma.seed" data="19"/>
    <text name="lacma.size" data="4.25 5.75"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="ArmChair"/>
    <text name="lacma.ent07" data="SideTable"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent07 spot=2"/>
    <text name="lacma.ent16" data="Book on=ent01 spot=5"/>
    <text name="lacma.ent17" data="CellPhone on=ent02 spot=3"/>
    <text name="lacma.ent18" data="Mug on=ent03 spot=4"/>
    <text name="lacma.ent19" data="AlarmClock on=ent03 spot=0"/>
    <text name="lacma.ent20" data="Pencil on=ent07 spot=4"/>
    <text name="lacma.ent21" data="CD on=ent14 spot=1"/>
    <text name="lacma.ent22" data="Pillow on=ent00 spot=3"/>
    <text name="lacma.ent23" data="AlarmClock on=ent02 spot=0"/>
    <text name="lacma.ent24" data="Mug on=ent01 spot=0"/>
    <text name="lacma.ent25" data="Laptop on=ent00 spot=4"/>
    <text name="lacma.ent26" data="CellPhone on=ent01 spot=1"/>
    <text name="lacma.ent27" data="Statue on=ent00 spot=1"/>
    <text name="lacma.ent28" data="KeyChain on=ent13 spot=1"/>
    <text name="lacma.ent29" data="KeyChain on=ent03 spot=3"/>
    <text name="lacma.ent30" data="CellPhone on=ent00 spot=0"/>
    <text name="lacma.ent31" data="Vase on=ent02 spot=1"/>
    <text name="lacma.ent32" data="Box on=ent01 spot=4"/>
    <text name="lacma.ent33" data="Pillow on=ent00 spot=5"/>
    <text name="lacma.ent34" data="Statue on=ent03 spot=2"/>
    <text name="lacma.ent35" data="CD on=ent04 spot=3"/>
    <text name="lacma.ent36" data="TissueBox on=ent02 spot=5"/>
    <text name="lacma.ent37" data="CellPhone on=ent07 spot=1"/>
    <text name="lacma.ent38" data="Statue on=ent04 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="3 1.25 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
