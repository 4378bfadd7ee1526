<mujoco model="kitchen_016">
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
    <light name="sun" directional="true" pos="2.25 2.875 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.25 2.875 0" size="0 0 0.05" rgba="0.6746 0.727 0.5687 1"/>
    <geom name="wall_s" type="box" pos="2.25 -0.05 1.3" size="2.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.8494 0.783 0.7913 1"/>
    <geom name="wall_n" type="box" pos="2.25 5.8 1.3" size="2.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.8494 0.783 0.7913 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.875 1.3" size="0.05 2.875 1.3" contype="0" conaffinity="1" rgba="0.8494 0.783 0.7913 1"/>
    <geom name="wall_e" type="box" pos="4.55 2.875 1.3" size="0.05 2.875 1.3" contype="0" conaffinity="1" rgba="0.8494 0.783 0.7913 1"/>
    <geom name="ceiling" type="box" pos="2.25 2.875 2.65" size="2.35 2.975 0.05" group="1" rgba="0.8919 0.8221 0.8309 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="4.172 3.15 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="0.9605 0.328 0.44" rgba="0.8273 0.7899 0.6904 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="0.9605 0.328 0.02" rgba="0.6618 0.6319 0.5523 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="0.9605 0.328 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="4.2045 0.75 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.429 0.2955 0.4" rgba="0.9292 0.8843 0.8629 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2355 0.46" size="0.429 0.06 0.46" rgba="0.7434 0.7074 0.6903 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.429 0.2955 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.95 5.432 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.41 0.318 0.45" rgba="0.1218 0.1444 0.1626 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.38 0.288 0.01" rgba="0.0974 0.1155 0.1301 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.41 0.318 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="1.1 0.348 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.91 0.348 0.44" rgba="0.7874 0.7069 0.7988 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.91 0.348 0.02" rgba="0.6299 0.5655 0.6391 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.91 0.348 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="1.6 2.4 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.7665 0.4925 0.025" rgba="0.4944 0.3554 0.2607 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.4599 0.2955 0.355" rgba="0.3955 0.2843 0.2086 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.7665 0.4925 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.4 5.598 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.152 0.152 0.26" rgba="0.356 0.3818 0.3611 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1368 0.1368 0.015" rgba="0.2848 0.3055 0.2889 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.152 0.152 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="4.3355 4.6 0" euler="0 0 1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.4235 0.1645 0.58" rgba="0.6452 0.4976 0.4755 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.4235 0.1645 0.02" rgba="0.5162 0.3981 0.3804 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.4235 0.1645 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="1.05 5.4085 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.3265 0.9" size="0.3795 0.015 0.9" rgba="0.9269 0.8457 0.955 1"/>
      <geom name="ent10_left" type="box" pos="-0.3645 0 0.9" size="0.015 0.3415 0.9" rgba="0.9269 0.8457 0.955 1"/>
      <geom name="ent10_right" type="box" pos="0.3645 0 0.9" size="0.015 0.3415 0.9" rgba="0.9269 0.8457 0.955 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.3495 0.3115 0.015" rgba="0.9269 0.8457 0.955 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.3495 0.3115 0.015" rgba="0.9269 0.8457 0.955 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.3795 0.3415 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3795 0.3415 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="43.67" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3795 0.015 0.9" size="0.3795 0.015 0.9" rgba="0.7878 0.7188 0.8118 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="1.738 0.1835 0.92" euler="0 0 0">
      <geom name="ent11_back" type="box" pos="0 -0.1685 0.16" size="0.252 0.015 0.16" rgba="0.1758 0.1826 0.1498 1"/>
      <geom name="ent11_left" type="box" pos="-0.237 0 0.16" size="0.015 0.1835 0.16" rgba="0.1758 0.1826 0.1498 1"/>
      <geom name="ent11_right" type="box" pos="0.237 0 0.16" size="0.015 0.1835 0.16" rgba="0.1758 0.1826 0.1498 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.222 0.1535 0.015" rgba="0.1758 0.1826 0.1498 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.222 0.1535 0.015" rgba="0.1758 0.1826 0.1498 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.252 0.1835 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.252 0.1835 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.66" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.252 0.015 0.16" size="0.252 0.015 0.16" rgba="0.1494 0.1552 0.1273 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="0.2735 1.2 0" euler="0 0 -1.5708">
      <geom name="ent12_back" type="box" pos="0 -0.2585 0.425" size="0.3285 0.015 0.425" rgba="0.6414 0.4313 0.3903 1"/>
      <geom name="ent12_left" type="box" pos="-0.3135 0 0.425" size="0.015 0.2735 0.425" rgba="0.6414 0.4313 0.3903 1"/>
      <geom name="ent12_right" type="box" pos="0.3135 0 0.425" size="0.015 0.2735 0.425" rgba="0.6414 0.4313 0.3903 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.2985 0.2435 0.015" rgba="0.6414 0.4313 0.3903 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.2985 0.2435 0.015" rgba="0.6414 0.4313 0.3903 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.3285 0.2735 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.3285 0.2735 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="42.78" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.3285 0.015 0.425" size="0.3285 0.015 0.425" rgba="0.5452 0.3666 0.3317 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="3.85 5.499 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.236 0.35" size="0.276 0.015 0.35" rgba="0.5676 0.4425 0.2232 1"/>
      <geom name="ent13_left" type="box" pos="-0.261 0 0.35" size="0.015 0.251 0.35" rgba="0.5676 0.4425 0.2232 1"/>
      <geom name="ent13_right" type="box" pos="0.261 0 0.35" size="0.015 0.251 0.35" rgba="0.5676 0.4425 0.2232 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.246 0.221 0.015" rgba="0.5676 0.4425 0.2232 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.246 0.221 0.015" rgba="0.5676 0.4425 0.2232 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.276 0.251 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.266 0.35" size="0.276 0.015 0.35" rgba="0.4825 0.3761 0.1897 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.216 0.221 0.015" rgba="0.3973 0.3098 0.1563 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="2.4 0.2765 0" euler="0 0 0">
      <geom name="ent14_back" type="box" pos="0 -0.2615 0.35" size="0.3045 0.015 0.35" rgba="0.4963 0.4539 0.2491 1"/>
      <geom name="ent14_left" type="box" pos="-0.2895 0 0.35" size="0.015 0.2765 0.35" rgba="0.4963 0.4539 0.2491 1"/>
      <geom name="ent14_right" type="box" pos="0.2895 0 0.35" size="0.015 0.2765 0.35" rgba="0.4963 0.4539 0.2491 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.2745 0.2465 0.015" rgba="0.4963 0.4539 0.2491 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.2745 0.2465 0.015" rgba="0.4963 0.4539 0.2491 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.3045 0.2765 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.2915 0.35" size="0.3045 0.015 0.35" rgba="0.4218 0.3858 0.2117 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.2445 0.2465 0.015" rgba="0.3474 0.3177 0.1744 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="4.0268 0.75 0.9575" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.042 0.105 0.1575" rgba="0.7226 0.6929 0.8737 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.042 0.105 0.1575" rgba="0.7226 0.6929 0.8737 1"/>
    </body>
    <body name="ent16" mocap="true" pos="4.4177 4.3177 1.2435" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.0435 0.0435 0.0435" rgba="0.7434 0.1573 0.0445 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.0435 0.0435 0.0435" rgba="0.7434 0.1573 0.0445 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.1 0.522 0.956" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.0925 0.0925 0.036" rgba="0.2306 0.5059 0.8303 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.0925 0.0925 0.036" rgba="0.2306 0.5059 0.8303 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.1 0.174 0.98" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.055 0.055 0.06" rgba="0.9593 0.9565 0.8936 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.055 0.055 0.06" rgba="0.9593 0.9565 0.8936 1"/>
    </body>
    <body name="ent19" mocap="true" pos="1.089 2.6463 0.771" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.163 0.0215 0.011" rgba="0.6801 0.7671 0.6743 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.163 0.0215 0.011" rgba="0.6801 0.7671 0.6743 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.4933 0.522 0.957" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.053 0.037 0.037" rgba="0.6213 0.3996 0.2611 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.053 0.037 0.037" rgba="0.6213 0.3996 0.2611 1"/>
    </body>
    <body name="ent21" mocap="true" pos="4.008 3.15 0.9355" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.131 0.131 0.0155" rgba="0.9066 0.8874 0.9377 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.131 0.131 0.0155" rgba="0.9066 0.8874 0.9377 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.4933 0.174 0.949" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0245 0.0245 0.029" rgba="0.9481 0.9215 0.8221 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0245 0.0245 0.029" rgba="0.9481 0.9215 0.8221 1"/>
    </body>
    <body name="ent23" mocap="true" pos="4.008 2.5097 0.9335" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.114 0.114 0.0135" rgba="0.9455 0.9378 0.98 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.114 0.114 0.0135" rgba="0.9455 0.9378 0.98 1"/>
    </body>
    <body name="ent24" mocap="true" pos="4.2533 4.3177 1.209" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0765 0.018 0.009" rgba="0.8033 0.6835 0.8422 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0765 0.018 0.009" rgba="0.8033 0.6835 0.8422 1"/>
    </body>
    <body name="ent25" mocap="true" pos="1.089 2.1537 0.775" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.1245 0.1245 0.015" rgba="0.9092 0.8839 0.98 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.1245 0.1245 0.015" rgba="0.9092 0.8839 0.98 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.3952 1.399 0.0895" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0395 0.0395 0.0595" rgba="0.7628 0.8404 0.98 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0395 0.0395 0.0595" rgba="0.7628 0.8404 0.98 1"/>
    </body>
    <body name="ent27" mocap="true" pos="4.336 3.7903 1.034" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.1035 0.083 0.114" rgba="0.6061 0.5666 0.6795 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.1035 0.083 0.114" rgba="0.6061 0.5666 0.6795 1"/>
    </body>
    <body name="ent28" mocap="true" pos="4.336 3.15 0.957" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0955 0.0955 0.037" rgba="0.3531 0.4939 0.8307 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0955 0.0955 0.037" rgba="0.3531 0.4939 0.8307 1"/>
    </body>
    <body name="ent29" mocap="true" pos="4.336 2.5097 0.9515" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.1585 0.1585 0.0315" rgba="0.0889 0.083 0.1612 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.1585 0.1585 0.0315" rgba="0.0889 0.083 0.1612 1"/>
    </body>
    <body name="ent30" mocap="true" pos="1.95 5.576 1.0125" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.1335 0.1335 0.0925" rgba="0.4414 0.5678 0.4562 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.1335 0.1335 0.0925" rgba="0.4414 0.5678 0.4562 1"/>
    </body>
    <body name="ent31" mocap="true" pos="1.6 2.6463 0.769" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.136 0.0365 0.009" rgba="0.1419 0.2086 0.1918 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.136 0.0365 0.009" rgba="0.1419 0.2086 0.1918 1"/>
    </body>
    <body name="ent32" mocap="true" pos="4.2533 4.6 1.2545" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.0275 0.0275 0.0545" rgba="0.0798 0.1793 0.0528 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.0275 0.0275 0.0545" rgba="0.0798 0.1793 0.0528 1"/>
    </body>
    <body name="ent33" mocap="true" pos="4.4177 4.8823 1.248" euler="0 0 1.5708">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.024 0.024 0.048" rgba="0.9792 0.8873 0.9588 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.024 0.024 0.048" rgba="0.9792 0.8873 0.9588 1"/>
    </body>
    <body name="ent34" mocap="true" pos="2.111 2.6463 0.7745" euler="0 0 0">
      <geom name="ent34_box" type="box" pos="0 0 -50" size="0.1205 0.1205 0.0145" rgba="0.897 0.8719 0.8995 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 0" size="0.1205 0.1205 0.0145" rgba="0.897 0.8719 0.8995 1"/>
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
    <text name="lacma.room_type" data="kitchen"/>
    <text name="lacma.seed" data="16"/>
    <text name="lacma.size" data="4.5 5.75"/>
    <text name="lacma.ent00" data="CounterTop"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="StoveBurner"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="DiningTable"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="Shelf"/>
    <text name="lacma.ent10" data="Fridge"/>
    <text name="lacma.ent11" data="Microwave"/>
    <text name="lacma.ent12" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=0"/>
    <text name="lacma.ent16" data="Apple on=ent06 spot=4"/>
    <text name="lacma.ent17" data="Bowl on=ent03 spot=0"/>
    <text name="lacma.ent18" data="Mug on=ent03 spot=3"/>
    <text name="lacma.ent19" data="Knife on=ent04 spot=1"/>
    <text name="lacma.ent20" data="Potato on=ent03 spot=1"/>
    <text name="lacma.ent21" data="Plate on=ent00 spot=0"/>
    <text name="lacma.ent22" data="Egg on=ent03 spot=4"/>
    <text name="lacma.ent23" data="Plate on=ent00 spot=1"/>
    <text name="lacma.ent24" data="Spoon on=ent06 spot=1"/>
    <text name="lacma.ent25" data="Plate on=ent04 spot=4"/>
    <text name="lacma.ent26" data="Cup on=ent12 spot=1"/>
    <text name="lacma.ent27" data="Kettle on=ent00 spot=5"/>
    <text name="lacma.ent28" data="Bowl on=ent00 spot=3"/>
    <text name="lacma.ent29" data="Pan on=ent00 spot=4"/>
    <text name="lacma.ent30" data="Pot on=ent02 spot=3"/>
    <text name="lacma.ent31" data="Spatula on=ent04 spot=0"/>
    <text name="lacma.ent32" data="PepperShaker on=ent06 spot=0"/>
    <text name="lacma.ent33" data="SaltShaker on=ent06 spot=5"/>
    <text name="lacma.ent34" data="Plate on=ent04 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.75 1 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
