<mujoco model="bathroom_010">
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
    <light name="sun" directional="true" pos="1.875 1.375 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.875 1.375 0" size="0 0 0.05" rgba="0.8413 0.7696 0.8402 1"/>
    <geom name="wall_s" type="box" pos="1.875 -0.05 1.3" size="1.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.865 0.8302 0.7414 1"/>
    <geom name="wall_n" type="box" pos="1.875 2.8 1.3" size="1.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.865 0.8302 0.7414 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.375 1.3" size="0.05 1.375 1.3" contype="0" conaffinity="1" rgba="0.865 0.8302 0.7414 1"/>
    <geom name="wall_e" type="box" pos="3.8 1.375 1.3" size="0.05 1.375 1.3" contype="0" conaffinity="1" rgba="0.865 0.8302 0.7414 1"/>
    <geom name="ceiling" type="box" pos="1.875 1.375 2.65" size="1.975 1.475 0.05" group="1" rgba="0.9082 0.8717 0.7785 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.1 2.4445 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1179 0.2055 0.21" rgba="0.98 0.8785 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.2055 0.375" size="0.1965 0.1 0.375" rgba="0.784 0.7028 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.1965 0.3055 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.6 2.4705 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.406 0.2795 0.4" rgba="0.8474 0.9023 0.9017 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2195 0.46" size="0.406 0.06 0.46" rgba="0.6779 0.7219 0.7214 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.406 0.2795 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.25 0.3625 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.725 0.3625 0.075" rgba="0.8972 0.9307 0.98 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.3125 0.275" size="0.725 0.05 0.275" rgba="0.7177 0.7445 0.784 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.725 0.3625 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="3.473 0.9 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.7945 0.277 0.44" rgba="0.8081 0.7697 0.6625 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.7945 0.277 0.02" rgba="0.6464 0.6158 0.53 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.7945 0.277 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="1.25 2.5985 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1515 0.1515 0.26" rgba="0.3417 0.392 0.2922 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1363 0.1363 0.015" rgba="0.2733 0.3136 0.2337 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1515 0.1515 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.45 0.055 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 -0.035 0.85" size="0.1825 0.02 0.25" rgba="0.6601 0.6555 0.7086 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.1825 0.055 0.02" rgba="0.5281 0.5244 0.5669 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.1825 0.055 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="3.05 2.5685 0" euler="0 0 3.1416">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.4675 0.1815 0.58" rgba="0.6045 0.5182 0.3445 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.4675 0.1815 0.02" rgba="0.4836 0.4146 0.2756 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.4675 0.1815 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.2215 0.6 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.2065 0.425" size="0.266 0.015 0.425" rgba="0.6439 0.4502 0.3772 1"/>
      <geom name="ent10_left" type="box" pos="-0.251 0 0.425" size="0.015 0.2215 0.425" rgba="0.6439 0.4502 0.3772 1"/>
      <geom name="ent10_right" type="box" pos="0.251 0 0.425" size="0.015 0.2215 0.425" rgba="0.6439 0.4502 0.3772 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.236 0.1915 0.015" rgba="0.6439 0.4502 0.3772 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.236 0.1915 0.015" rgba="0.6439 0.4502 0.3772 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.266 0.2215 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.266 0.2215 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.84" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.266 0.015 0.425" size="0.266 0.015 0.425" rgba="0.5473 0.3827 0.3206 1" mass="1"/>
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
    <body name="ent13" pos="0.2185 1.75 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2035 0.35" size="0.24 0.015 0.35" rgba="0.562 0.4064 0.2696 1"/>
      <geom name="ent13_left" type="box" pos="-0.225 0 0.35" size="0.015 0.2185 0.35" rgba="0.562 0.4064 0.2696 1"/>
      <geom name="ent13_right" type="box" pos="0.225 0 0.35" size="0.015 0.2185 0.35" rgba="0.562 0.4064 0.2696 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.21 0.1885 0.015" rgba="0.562 0.4064 0.2696 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.21 0.1885 0.015" rgba="0.562 0.4064 0.2696 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.24 0.2185 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2335 0.35" size="0.24 0.015 0.35" rgba="0.4777 0.3455 0.2292 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.18 0.1885 0.015" rgba="0.3934 0.2845 0.1888 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.8707 2.3007 0.944" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0385 0.096 0.144" rgba="0.7002 0.7639 0.7825 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0385 0.096 0.144" rgba="0.7002 0.7639 0.7825 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.6 2.3007 0.8135" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.041 0.0275 0.0135" rgba="0.9263 0.744 0.78 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.041 0.0275 0.0135" rgba="0.9263 0.744 0.78 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.25 0.2562 0.161" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.1355 0.1355 0.011" rgba="0.6075 0.3598 0.5776 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.1355 0.1355 0.011" rgba="0.6075 0.3598 0.5776 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.3617 2.4777 1.2505" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.0505 0.0505 0.0505" rgba="0.98 0.98 0.8985 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.0505 0.0505 0.0505" rgba="0.98 0.98 0.8985 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.7383 2.4777 1.333" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.0425 0.0425 0.133" rgba="0.2246 0.4438 0.8757 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.0425 0.0425 0.133" rgba="0.2246 0.4438 0.8757 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.4196 0.055 1.2705" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.1505 0.025 0.2005" rgba="0.3731 0.5226 0.8714 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.1505 0.025 0.2005" rgba="0.3731 0.5226 0.8714 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.25 0.5687 0.1595" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.118 0.118 0.0095" rgba="0.5057 0.3067 0.5813 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.118 0.118 0.0095" rgba="0.5057 0.3067 0.5813 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.3345 0.9 0.985" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0325 0.0325 0.065" rgba="0.98 0.8381 0.8048 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0325 0.0325 0.065" rgba="0.98 0.8381 0.8048 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.6115 0.3703 0.9305" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.1315 0.1315 0.0105" rgba="0.4852 0.2218 0.6558 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.1315 0.1315 0.0105" rgba="0.4852 0.2218 0.6558 1"/>
    </body>
    <body name="ent24" mocap="true" pos="3.3345 0.3703 0.975" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.11 0.066 0.055" rgba="0.6605 0.7198 0.9177 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.11 0.066 0.055" rgba="0.6605 0.7198 0.9177 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.7333 0.2562 0.3725" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.074 0.074 0.2225" rgba="0.5479 0.1744 0.0793 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.074 0.074 0.2225" rgba="0.5479 0.1744 0.0793 1"/>
    </body>
    <body name="ent26" mocap="true" pos="2.0411 2.4815 0.552" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0425 0.0425 0.132" rgba="0.2575 0.5526 0.8314 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0425 0.0425 0.132" rgba="0.2575 0.5526 0.8314 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.3293 2.5203 0.819" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.0475 0.0335 0.019" rgba="0.9363 0.8324 0.2123 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.0475 0.0335 0.019" rgba="0.9363 0.8324 0.2123 1"/>
    </body>
    <body name="ent28" mocap="true" pos="3.3345 1.4297 1.0735" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0615 0.0615 0.1535" rgba="0.126 0.5788 0.2985 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0615 0.0615 0.1535" rgba="0.126 0.5788 0.2985 1"/>
    </body>
    <body name="ent29" mocap="true" pos="3.6115 0.9 0.9295" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.1155 0.1155 0.0095" rgba="0.6122 0.353 0.6677 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.1155 0.1155 0.0095" rgba="0.6122 0.353 0.6677 1"/>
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
    <text name="lacma.seed" data="10"/>
    <text name="lacma.size" data="3.75 2.75"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent06" data="Shelf"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=1"/>
    <text name="lacma.ent16" data="SoapBar on=ent01 spot=0"/>
    <text name="lacma.ent17" data="Cloth on=ent02 spot=3"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent06 spot=1"/>
    <text name="lacma.ent19" data="SprayBottle on=ent06 spot=2"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=0"/>
    <text name="lacma.ent21" data="Cloth on=ent02 spot=0"/>
    <text name="lacma.ent22" data="Candle on=ent03 spot=0"/>
    <text name="lacma.ent23" data="Cloth on=ent03 spot=4"/>
    <text name="lacma.ent24" data="TissueBox on=ent03 spot=1"/>
    <text name="lacma.ent25" data="Plunger on=ent02 spot=5"/>
    <text name="lacma.ent26" data="SprayBottle on=ent00 spot=5"/>
    <text name="lacma.ent27" data="DishSponge on=ent01 spot=5"/>
    <text name="lacma.ent28" data="ScrubBrush on=ent03 spot=2"/>
    <text name="lacma.ent29" data="Cloth on=ent03 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="0.75 1.75 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
