<mujoco model="kitchen_014">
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
    <light name="sun" directional="true" pos="2.875 3 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.875 3 0" size="0 0 0.05" rgba="0.6902 0.7065 0.5921 1"/>
    <geom name="wall_s" type="box" pos="2.875 -0.05 1.3" size="2.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8607 0.8776 0.8163 1"/>
    <geom name="wall_n" type="box" pos="2.875 6.05 1.3" size="2.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8607 0.8776 0.8163 1"/>
    <geom name="wall_w" type="box" pos="-0.05 3 1.3" size="0.05 3 1.3" contype="0" conaffinity="1" rgba="0.8607 0.8776 0.8163 1"/>
    <geom name="wall_e" type="box" pos="5.8 3 1.3" size="0.05 3 1.3" contype="0" conaffinity="1" rgba="0.8607 0.8776 0.8163 1"/>
    <geom name="ceiling" type="box" pos="2.875 3 2.65" size="2.975 3.1 0.05" group="1" rgba="0.9037 0.9215 0.8571 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="4.85 0.344 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="0.7485 0.344 0.44" rgba="0.7182 0.7467 0.7385 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="0.7485 0.344 0.02" rgba="0.5745 0.5973 0.5908 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="0.7485 0.344 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="5.4065 2.95 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.499 0.3435 0.4" rgba="0.9155 0.9463 0.9215 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2835 0.46" size="0.499 0.06 0.46" rgba="0.7324 0.757 0.7372 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.499 0.3435 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3.5 0.3265 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.421 0.3265 0.45" rgba="0.1995 0.2345 0.1983 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.391 0.2965 0.01" rgba="0.1596 0.1876 0.1586 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.421 0.3265 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2.4 5.684 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.691 0.316 0.44" rgba="0.8555 0.7331 0.7221 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.691 0.316 0.02" rgba="0.6844 0.5865 0.5777 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.691 0.316 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.35 2.6 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.685 0.4405 0.025" rgba="0.6038 0.2886 0.1519 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.411 0.2643 0.355" rgba="0.4831 0.2309 0.1215 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.685 0.4405 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="5.59 2.2 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.16 0.16 0.26" rgba="0.339 0.3771 0.3528 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.144 0.144 0.015" rgba="0.2712 0.3017 0.2823 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.16 0.16 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.315 5.45 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.3 0.9" size="0.35 0.015 0.9" rgba="0.862 0.8879 0.9637 1"/>
      <geom name="ent10_left" type="box" pos="-0.335 0 0.9" size="0.015 0.315 0.9" rgba="0.862 0.8879 0.9637 1"/>
      <geom name="ent10_right" type="box" pos="0.335 0 0.9" size="0.015 0.315 0.9" rgba="0.862 0.8879 0.9637 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.32 0.285 0.015" rgba="0.862 0.8879 0.9637 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.32 0.285 0.015" rgba="0.862 0.8879 0.9637 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.35 0.315 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.35 0.315 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="43.14" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.35 0.015 0.9" size="0.35 0.015 0.9" rgba="0.7327 0.7547 0.8192 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="5.266 0.227 0.92" euler="0 0 0">
      <geom name="ent11_back" type="box" pos="0 -0.212 0.16" size="0.3125 0.015 0.16" rgba="0.2017 0.0838 0.1945 1"/>
      <geom name="ent11_left" type="box" pos="-0.2975 0 0.16" size="0.015 0.227 0.16" rgba="0.2017 0.0838 0.1945 1"/>
      <geom name="ent11_right" type="box" pos="0.2975 0 0.16" size="0.015 0.227 0.16" rgba="0.2017 0.0838 0.1945 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.2825 0.197 0.015" rgba="0.2017 0.0838 0.1945 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2825 0.197 0.015" rgba="0.2017 0.0838 0.1945 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.3125 0.227 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.3125 0.227 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="42.52" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.3125 0.015 0.16" size="0.3125 0.015 0.16" rgba="0.1715 0.0712 0.1653 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="0.2845 0.6 0" euler="0 0 -1.5708">
      <geom name="ent12_back" type="box" pos="0 -0.2695 0.425" size="0.3415 0.015 0.425" rgba="0.5779 0.5429 0.3737 1"/>
      <geom name="ent12_left" type="box" pos="-0.3265 0 0.425" size="0.015 0.2845 0.425" rgba="0.5779 0.5429 0.3737 1"/>
      <geom name="ent12_right" type="box" pos="0.3265 0 0.425" size="0.015 0.2845 0.425" rgba="0.5779 0.5429 0.3737 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.3115 0.2545 0.015" rgba="0.5779 0.5429 0.3737 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.3115 0.2545 0.015" rgba="0.5779 0.5429 0.3737 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.3415 0.2845 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.3415 0.2845 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="43.0" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.3415 0.015 0.425" size="0.3415 0.015 0.425" rgba="0.4913 0.4614 0.3177 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="0.2235 3.3 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2085 0.35" size="0.2455 0.015 0.35" rgba="0.5874 0.45 0.3368 1"/>
      <geom name="ent13_left" type="box" pos="-0.2305 0 0.35" size="0.015 0.2235 0.35" rgba="0.5874 0.45 0.3368 1"/>
      <geom name="ent13_right" type="box" pos="0.2305 0 0.35" size="0.015 0.2235 0.35" rgba="0.5874 0.45 0.3368 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2155 0.1935 0.015" rgba="0.5874 0.45 0.3368 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2155 0.1935 0.015" rgba="0.5874 0.45 0.3368 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2455 0.2235 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2385 0.35" size="0.2455 0.015 0.35" rgba="0.4993 0.3825 0.2863 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.1855 0.1935 0.015" rgba="0.4112 0.315 0.2358 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="2.65 0.2255 0" euler="0 0 0">
      <geom name="ent14_back" type="box" pos="0 -0.2105 0.35" size="0.248 0.015 0.35" rgba="0.556 0.3691 0.3181 1"/>
      <geom name="ent14_left" type="box" pos="-0.233 0 0.35" size="0.015 0.2255 0.35" rgba="0.556 0.3691 0.3181 1"/>
      <geom name="ent14_right" type="box" pos="0.233 0 0.35" size="0.015 0.2255 0.35" rgba="0.556 0.3691 0.3181 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.218 0.1955 0.015" rgba="0.556 0.3691 0.3181 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.218 0.1955 0.015" rgba="0.556 0.3691 0.3181 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.248 0.2255 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.2405 0.35" size="0.248 0.015 0.35" rgba="0.4726 0.3138 0.2704 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.188 0.1955 0.015" rgba="0.3892 0.2584 0.2227 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="5.4882 2.95 0.9515" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0405 0.101 0.1515" rgba="0.6971 0.7308 0.8197 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0405 0.101 0.1515" rgba="0.6971 0.7308 0.8197 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.4 5.526 0.963" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.043 0.043 0.043" rgba="0.8407 0.0691 0.0607 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.043 0.043 0.043" rgba="0.8407 0.0691 0.0607 1"/>
    </body>
    <body name="ent17" mocap="true" pos="4.351 0.172 0.9565" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.0945 0.0945 0.0365" rgba="0.2315 0.524 0.834 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.0945 0.0945 0.0365" rgba="0.2315 0.524 0.834 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.4118 0.6 0.0855" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0505 0.0505 0.0555" rgba="0.8631 0.9677 0.8806 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0505 0.0505 0.0555" rgba="0.8631 0.9677 0.8806 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.1298 3.0567 0.7705" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.158 0.021 0.0105" rgba="0.7397 0.643 0.7091 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.158 0.021 0.0105" rgba="0.7397 0.643 0.7091 1"/>
    </body>
    <body name="ent20" mocap="true" pos="2.8607 5.842 0.9545" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0495 0.0345 0.0345" rgba="0.6597 0.5083 0.2959 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0495 0.0345 0.0345" rgba="0.6597 0.5083 0.2959 1"/>
    </body>
    <body name="ent21" mocap="true" pos="1.9393 5.526 0.936" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.135 0.135 0.016" rgba="0.898 0.9129 0.98 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.135 0.135 0.016" rgba="0.898 0.9129 0.98 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.4575 5.6633 0.8795" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0245 0.0245 0.0295" rgba="0.98 0.895 0.7826 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0245 0.0245 0.0295" rgba="0.98 0.895 0.7826 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.5702 2.1433 0.7975" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0375 0.0375 0.0375" rgba="0.7854 0.0738 0.122 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0375 0.0375 0.0375" rgba="0.7854 0.0738 0.122 1"/>
    </body>
    <body name="ent24" mocap="true" pos="4.351 0.516 0.9485" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.024 0.024 0.0285" rgba="0.968 0.8703 0.9137 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.024 0.024 0.0285" rgba="0.968 0.8703 0.9137 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.556 0.3558 0.0995" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0855 0.014 0.0095" rgba="0.6721 0.6697 0.8266 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0855 0.014 0.0095" rgba="0.6721 0.6697 0.8266 1"/>
    </body>
    <body name="ent26" mocap="true" pos="1.9393 5.842 0.929" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.1385 0.037 0.009" rgba="0.199 0.1954 0.1207 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.1385 0.037 0.009" rgba="0.199 0.1954 0.1207 1"/>
    </body>
    <body name="ent27" mocap="true" pos="5.2048 3.2827 0.821" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.0525 0.037 0.021" rgba="0.9353 0.8216 0.1944 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.0525 0.037 0.021" rgba="0.9353 0.8216 0.1944 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.8607 5.526 1.0035" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0325 0.0325 0.0835" rgba="0.4725 0.6347 0.434 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0325 0.0325 0.0835" rgba="0.4725 0.6347 0.434 1"/>
    </body>
    <body name="ent29" mocap="true" pos="4.85 0.516 1.0765" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.0415 0.0415 0.1565" rgba="0.2624 0.4125 0.239 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.0415 0.0415 0.1565" rgba="0.2624 0.4125 0.239 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.4575 5.2367 0.8875" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.043 0.043 0.0375" rgba="0.951 0.1466 0.027 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.043 0.043 0.0375" rgba="0.951 0.1466 0.027 1"/>
    </body>
    <body name="ent31" mocap="true" pos="4.85 0.172 0.961" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.041 0.041 0.041" rgba="0.8128 0.066 0.0762 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.041 0.041 0.041" rgba="0.8128 0.066 0.0762 1"/>
    </body>
    <body name="ent32" mocap="true" pos="2.4 5.842 1.016" euler="0 0 3.1416">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.139 0.139 0.096" rgba="0.4661 0.4383 0.5794 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.139 0.139 0.096" rgba="0.4661 0.4383 0.5794 1"/>
    </body>
    <body name="ent33" mocap="true" pos="2.1298 2.6 0.8075" euler="0 0 1.5708">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.0235 0.0235 0.0475" rgba="0.8753 0.9491 0.98 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.0235 0.0235 0.0475" rgba="0.8753 0.9491 0.98 1"/>
    </body>
    <body name="ent34" mocap="true" pos="2.5702 3.0567 0.7945" euler="0 0 1.5708">
      <geom name="ent34_box" type="box" pos="0 0 -50" size="0.088 0.088 0.0345" rgba="0.339 0.4363 0.8398 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 0" size="0.088 0.088 0.0345" rgba="0.339 0.4363 0.8398 1"/>
    </body>
    <body name="ent35" mocap="true" pos="2.1298 2.1433 0.77" euler="0 0 1.5708">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.151 0.04 0.01" rgba="0.1779 0.2796 0.1725 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.151 0.04 0.01" rgba="0.1779 0.2796 0.1725 1"/>
    </body>
    <body name="ent36" mocap="true" pos="3.5 0.4747 1.016" euler="0 0 0">
      <geom name="ent36_box" type="box" pos="0 0 0" size="0.1385 0.1385 0.096" rgba="0.5076 0.4483 0.5121 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 -50" size="0.1385 0.1385 0.096" rgba="0.5076 0.4483 0.5121 1"/>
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
    <text name="lacma.seed" data="14"/>
    <text name="lacma.size" data="5.75 6"/>
    <text name="lacma.ent00" data="CounterTop"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="StoveBurner"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="DiningTable"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent10" data="Fridge"/>
    <text name="lacma.ent11" data="Microwave"/>
    <text name="lacma.ent12" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=3"/>
    <text name="lacma.ent16" data="Apple on=ent03 spot=0"/>
    <text name="lacma.ent17" data="Bowl on=ent00 spot=4"/>
    <text name="lacma.ent18" data="Mug on=ent12 spot=0"/>
    <text name="lacma.ent19" data="Knife on=ent04 spot=2"/>
    <text name="lacma.ent20" data="Potato on=ent03 spot=4"/>
    <text name="lacma.ent21" data="Plate on=ent03 spot=2"/>
    <text name="lacma.ent22" data="Egg on=ent10 spot=1"/>
    <text name="lacma.ent23" data="Apple on=ent04 spot=4"/>
    <text name="lacma.ent24" data="Egg on=ent00 spot=1"/>
    <text name="lacma.ent25" data="Fork on=ent14 spot=0"/>
    <text name="lacma.ent26" data="Spatula on=ent03 spot=5"/>
    <text name="lacma.ent27" data="DishSponge on=ent01 spot=2"/>
    <text name="lacma.ent28" data="SoapBottle on=ent03 spot=1"/>
    <text name="lacma.ent29" data="WineBottle on=ent00 spot=0"/>
    <text name="lacma.ent30" data="Tomato on=ent10 spot=2"/>
    <text name="lacma.ent31" data="Apple on=ent00 spot=3"/>
    <text name="lacma.ent32" data="Pot on=ent03 spot=3"/>
    <text name="lacma.ent33" data="SaltShaker on=ent04 spot=0"/>
    <text name="lacma.ent34" data="Bowl on=ent04 spot=5"/>
    <text name="lacma.ent35" data="Spatula on=ent04 spot=1"/>
    <text name="lacma.ent36" data="Pot on=ent02 spot=0"/>
  </custom>
  <keyframe>
    <key name="start" qpos="5.25 4.75 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
