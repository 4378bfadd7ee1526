<mujoco model="bedroom_034">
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
    <light name="sun" directional="true" pos="2.875 2.125 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.875 2.125 0" size="0 0 0.05" rgba="0.5945 0.4338 0.3648 1"/>
    <geom name="wall_s" type="box" pos="2.875 -0.05 1.3" size="2.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8222 0.8095 0.8098 1"/>
    <geom name="wall_n" type="box" pos="2.875 4.3 1.3" size="2.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8222 0.8095 0.8098 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.125 1.3" size="0.05 2.125 1.3" contype="0" conaffinity="1" rgba="0.8222 0.8095 0.8098 1"/>
    <geom name="wall_e" type="box" pos="5.8 2.125 1.3" size="0.05 2.125 1.3" contype="0" conaffinity="1" rgba="0.8222 0.8095 0.8098 1"/>
    <geom name="ceiling" type="box" pos="2.875 2.125 2.65" size="2.975 2.225 0.05" group="1" rgba="0.8633 0.85 0.8503 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.85 0.9085 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.727 0.8585 0.3" rgba="0.9034 0.882 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.8585 0.5" size="0.727 0.05 0.5" rgba="0.7227 0.7056 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.727 0.9085 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="4.05 0.3225 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.645 0.3225 0.025" rgba="0.4978 0.4199 0.3168 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.387 0.1935 0.35" rgba="0.3982 0.3359 0.2535 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.645 0.3225 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.6 3.969 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.6185 0.281 0.43" rgba="0.4249 0.2392 0.2405 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.6185 0.281 0.02" rgba="0.3399 0.1914 0.1924 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.6185 0.281 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="5.3 4.0125 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2375 0.2375 0.025" rgba="0.5887 0.3855 0.3513 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1425 0.1425 0.275" rgba="0.471 0.3084 0.281 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2375 0.2375 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="5.5705 2.55 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.4615 0.1795 0.58" rgba="0.6054 0.4922 0.3958 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.4615 0.1795 0.02" rgba="0.4843 0.3938 0.3166 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.4615 0.1795 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="4.55 4.0895 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1605 0.1605 0.26" rgba="0.3198 0.3928 0.2377 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1444 0.1444 0.015" rgba="0.2558 0.3142 0.1902 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1605 0.1605 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.432 3.75 0" euler="0 0 -1.5708">
      <geom name="ent06_v0" type="box" pos="0 0.1 0.225" size="0.432 0.332 0.225" rgba="0.6013 0.2779 0.332 1"/>
      <geom name="ent06_v1" type="box" pos="0 -0.332 0.4" size="0.432 0.1 0.4" rgba="0.481 0.2223 0.2656 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.4" size="0.432 0.432 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3.85 3.9845 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.2505 0.275" size="0.2655 0.015 0.275" rgba="0.3544 0.406 0.4101 1"/>
      <geom name="ent10_left" type="box" pos="-0.2505 0 0.275" size="0.015 0.2655 0.275" rgba="0.3544 0.406 0.4101 1"/>
      <geom name="ent10_right" type="box" pos="0.2505 0 0.275" size="0.015 0.2655 0.275" rgba="0.3544 0.406 0.4101 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.535" size="0.2355 0.2355 0.015" rgba="0.3544 0.406 0.4101 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2355 0.2355 0.015" rgba="0.3544 0.406 0.4101 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.275" size="0.2655 0.2655 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2655 0.2655 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.84" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2655 0.015 0.275" size="0.2655 0.015 0.275" rgba="0.3013 0.3451 0.3486 1" mass="1"/>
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
    <body name="ent13" pos="1.5 3.9855 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.2495 0.35" size="0.291 0.015 0.35" rgba="0.5794 0.4965 0.2447 1"/>
      <geom name="ent13_left" type="box" pos="-0.276 0 0.35" size="0.015 0.2645 0.35" rgba="0.5794 0.4965 0.2447 1"/>
      <geom name="ent13_right" type="box" pos="0.276 0 0.35" size="0.015 0.2645 0.35" rgba="0.5794 0.4965 0.2447 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.261 0.2345 0.015" rgba="0.5794 0.4965 0.2447 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.261 0.2345 0.015" rgba="0.5794 0.4965 0.2447 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.291 0.2645 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2795 0.35" size="0.291 0.015 0.35" rgba="0.4925 0.422 0.208 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.231 0.2345 0.015" rgba="0.4056 0.3476 0.1713 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="5.5045 1.25 0" euler="0 0 1.5708">
      <geom name="ent14_back" type="box" pos="0 -0.2305 0.35" size="0.27 0.015 0.35" rgba="0.5121 0.3869 0.3714 1"/>
      <geom name="ent14_left" type="box" pos="-0.255 0 0.35" size="0.015 0.2455 0.35" rgba="0.5121 0.3869 0.3714 1"/>
      <geom name="ent14_right" type="box" pos="0.255 0 0.35" size="0.015 0.2455 0.35" rgba="0.5121 0.3869 0.3714 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.24 0.2155 0.015" rgba="0.5121 0.3869 0.3714 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.24 0.2155 0.015" rgba="0.5121 0.3869 0.3714 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.27 0.2455 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.2605 0.35" size="0.27 0.015 0.35" rgba="0.4353 0.3289 0.3156 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.21 0.2155 0.015" rgba="0.3585 0.2708 0.2599 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="3.62 0.4837 0.9705" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.108 0.108 0.2205" rgba="0.8903 0.8847 0.6799 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.108 0.108 0.2205" rgba="0.8903 0.8847 0.6799 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.1877 3.8285 0.9195" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1065 0.0775 0.0195" rgba="0.5761 0.2462 0.2467 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1065 0.0775 0.0195" rgba="0.5761 0.2462 0.2467 1"/>
    </body>
    <body name="ent17" mocap="true" pos="5.4808 2.8577 1.208" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0425 0.0795 0.008" rgba="0.1548 0.1288 0.0476 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0425 0.0795 0.008" rgba="0.1548 0.1288 0.0476 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.62 0.1613 0.8065" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0515 0.0515 0.0565" rgba="0.9212 0.9462 0.8717 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0515 0.0515 0.0565" rgba="0.9212 0.9462 0.8717 1"/>
    </body>
    <body name="ent19" mocap="true" pos="5.1813 3.8542 0.6515" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.062 0.036 0.0515" rgba="0.7986 0.2294 0.1815 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.062 0.036 0.0515" rgba="0.7986 0.2294 0.1815 1"/>
    </body>
    <body name="ent20" mocap="true" pos="5.4808 2.55 1.2045" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.0765 0.0045 0.0045" rgba="0.887 0.843 0.1571 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.0765 0.0045 0.0045" rgba="0.887 0.843 0.1571 1"/>
    </body>
    <body name="ent21" mocap="true" pos="5.6602 2.2423 1.2045" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.056 0.056 0.0045" rgba="0.7848 0.7803 0.9112 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.056 0.056 0.0045" rgba="0.7848 0.7803 0.9112 1"/>
    </body>
    <body name="ent22" mocap="true" pos="4.05 0.4837 0.758" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0425 0.0795 0.008" rgba="0.0652 0.1463 0.1672 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0425 0.0795 0.008" rgba="0.0652 0.1463 0.1672 1"/>
    </body>
    <body name="ent23" mocap="true" pos="5.4187 4.1708 0.74" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.07 0.07 0.14" rgba="0.2296 0.5865 0.5243 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.07 0.07 0.14" rgba="0.2296 0.5865 0.5243 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.1877 4.1095 0.919" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.1035 0.0755 0.019" rgba="0.6253 0.2074 0.2741 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.1035 0.0755 0.019" rgba="0.6253 0.2074 0.2741 1"/>
    </body>
    <body name="ent25" mocap="true" pos="5.6602 2.55 1.2515" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.1035 0.062 0.0515" rgba="0.5593 0.7071 0.7745 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.1035 0.062 0.0515" rgba="0.5593 0.7071 0.7745 1"/>
    </body>
    <body name="ent26" mocap="true" pos="1.2135 0.9585 0.605" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.043 0.0275 0.005" rgba="0.1612 0.5226 0.7677 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.043 0.0275 0.005" rgba="0.1612 0.5226 0.7677 1"/>
    </body>
    <body name="ent27" mocap="true" pos="4.48 0.1613 0.8795" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.1815 0.1555 0.1295" rgba="0.7212 0.676 0.3826 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.1815 0.1555 0.1295" rgba="0.7212 0.676 0.3826 1"/>
    </body>
    <body name="ent28" mocap="true" pos="3.0123 3.8285 0.91" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.036 0.0205 0.01" rgba="0.8789 0.7764 0.3183 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.036 0.0205 0.01" rgba="0.8789 0.7764 0.3183 1"/>
    </body>
    <body name="ent29" mocap="true" pos="5.4187 3.8542 0.6465" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.093 0.0555 0.0465" rgba="0.6094 0.7528 0.8589 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.093 0.0555 0.0465" rgba="0.6094 0.7528 0.8589 1"/>
    </body>
    <body name="ent30" mocap="true" pos="4.05 0.1613 0.881" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.1835 0.1575 0.131" rgba="0.7786 0.5824 0.396 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.1835 0.1575 0.131" rgba="0.7786 0.5824 0.396 1"/>
    </body>
    <body name="ent31" mocap="true" pos="5.1813 4.1708 0.6525" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.0475 0.0475 0.0525" rgba="0.906 0.9782 0.8951 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.0475 0.0475 0.0525" rgba="0.906 0.9782 0.8951 1"/>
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
    <text name="lacma.room_type" data="bedroom"/>
    <text name="lacma.seed" data="34"/>
    <text name="lacma.size" data="5.75 4.25"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="ArmChair"/>
    <text name="lacma.ent10" data="Safe"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent01 spot=1"/>
    <text name="lacma.ent16" data="Book on=ent02 spot=2"/>
    <text name="lacma.ent17" data="CellPhone on=ent04 spot=2"/>
    <text name="lacma.ent18" data="Mug on=ent01 spot=4"/>
    <text name="lacma.ent19" data="AlarmClock on=ent03 spot=1"/>
    <text name="lacma.ent20" data="Pencil on=ent04 spot=0"/>
    <text name="lacma.ent21" data="CD on=ent04 spot=4"/>
    <text name="lacma.ent22" data="CellPhone on=ent01 spot=0"/>
    <text name="lacma.ent23" data="Vase on=ent03 spot=4"/>
    <text name="lacma.ent24" data="Book on=ent02 spot=5"/>
    <text name="lacma.ent25" data="TissueBox on=ent04 spot=3"/>
    <text name="lacma.ent26" data="CreditCard on=ent00 spot=3"/>
    <text name="lacma.ent27" data="Box on=ent01 spot=5"/>
    <text name="lacma.ent28" data="KeyChain on=ent02 spot=1"/>
    <text name="lacma.ent29" data="TissueBox on=ent03 spot=0"/>
    <text name="lacma.ent30" data="Box on=ent01 spot=3"/>
    <text name="lacma.ent31" data="Mug on=ent03 spot=5"/>
  </custom>
  <keyframe>
    <key name="start" qpos="4.5 3.5 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
