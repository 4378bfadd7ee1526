<mujoco model="kitchen_011">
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
    <light name="sun" directional="true" pos="2.125 2.625 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.125 2.625 0" size="0 0 0.05" rgba="0.678 0.6951 0.5629 1"/>
    <geom name="wall_s" type="box" pos="2.125 -0.05 1.3" size="2.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.8854 0.8573 0.8147 1"/>
    <geom name="wall_n" type="box" pos="2.125 5.3 1.3" size="2.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.8854 0.8573 0.8147 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.625 1.3" size="0.05 2.625 1.3" contype="0" conaffinity="1" rgba="0.8854 0.8573 0.8147 1"/>
    <geom name="wall_e" type="box" pos="4.3 2.625 1.3" size="0.05 2.625 1.3" contype="0" conaffinity="1" rgba="0.8854 0.8573 0.8147 1"/>
    <geom name="ceiling" type="box" pos="2.125 2.625 2.65" size="2.225 2.725 0.05" group="1" rgba="0.9297 0.9002 0.8555 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.65 0.3015 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="1.03 0.3015 0.44" rgba="0.75 0.6894 0.6662 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="1.03 0.3015 0.02" rgba="0.6 0.5515 0.533 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="1.03 0.3015 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.311 1.75 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4515 0.311 0.4" rgba="0.8945 0.8227 0.835 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.251 0.46" size="0.4515 0.06 0.46" rgba="0.7156 0.6581 0.668 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4515 0.311 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3.35 4.973 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.3575 0.277 0.45" rgba="0.1242 0.2459 0.2668 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.3275 0.247 0.01" rgba="0.0993 0.1967 0.2135 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.3575 0.277 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="3.945 2.45 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.676 0.305 0.44" rgba="0.7334 0.7191 0.6924 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.676 0.305 0.02" rgba="0.5867 0.5753 0.5539 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.676 0.305 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="1.9 2.5 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.739 0.475 0.025" rgba="0.6245 0.2872 0.2144 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.4434 0.285 0.355" rgba="0.4996 0.2298 0.1716 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.739 0.475 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="3.95 5.07 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.18 0.18 0.26" rgba="0.3568 0.3105 0.3371 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.162 0.162 0.015" rgba="0.2854 0.2484 0.2697 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.18 0.18 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="1.75 5.0975 0" euler="0 0 3.1416">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.3925 0.1525 0.58" rgba="0.6452 0.4983 0.4262 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.3925 0.1525 0.02" rgba="0.5161 0.3986 0.341 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.3925 0.1525 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.3345 0.7 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.3195 0.9" size="0.372 0.015 0.9" rgba="0.8887 0.8981 0.8457 1"/>
      <geom name="ent10_left" type="box" pos="-0.357 0 0.9" size="0.015 0.3345 0.9" rgba="0.8887 0.8981 0.8457 1"/>
      <geom name="ent10_right" type="box" pos="0.357 0 0.9" size="0.015 0.3345 0.9" rgba="0.8887 0.8981 0.8457 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.342 0.3045 0.015" rgba="0.8887 0.8981 0.8457 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.342 0.3045 0.015" rgba="0.8887 0.8981 0.8457 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.372 0.3345 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.372 0.3345 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="43.53" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.372 0.015 0.9" size="0.372 0.015 0.9" rgba="0.7554 0.7634 0.7189 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="4.038 2.814 0.92" euler="0 0 1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.197 0.16" size="0.292 0.015 0.16" rgba="0.2187 0.0709 0.1003 1"/>
      <geom name="ent11_left" type="box" pos="-0.277 0 0.16" size="0.015 0.212 0.16" rgba="0.2187 0.0709 0.1003 1"/>
      <geom name="ent11_right" type="box" pos="0.277 0 0.16" size="0.015 0.212 0.16" rgba="0.2187 0.0709 0.1003 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.262 0.182 0.015" rgba="0.2187 0.0709 0.1003 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.262 0.182 0.015" rgba="0.2187 0.0709 0.1003 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.292 0.212 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.292 0.212 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="42.21" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.292 0.015 0.16" size="0.292 0.015 0.16" rgba="0.1859 0.0602 0.0853 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="3.9885 4.15 0" euler="0 0 1.5708">
      <geom name="ent12_back" type="box" pos="0 -0.2465 0.425" size="0.3135 0.015 0.425" rgba="0.6195 0.4941 0.432 1"/>
      <geom name="ent12_left" type="box" pos="-0.2985 0 0.425" size="0.015 0.2615 0.425" rgba="0.6195 0.4941 0.432 1"/>
      <geom name="ent12_right" type="box" pos="0.2985 0 0.425" size="0.015 0.2615 0.425" rgba="0.6195 0.4941 0.432 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.2835 0.2315 0.015" rgba="0.6195 0.4941 0.432 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.2835 0.2315 0.015" rgba="0.6195 0.4941 0.432 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.3135 0.2615 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.3135 0.2615 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="42.54" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.3135 0.015 0.425" size="0.3135 0.015 0.425" rgba="0.5265 0.42 0.3672 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="0.2685 3.5 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2535 0.35" size="0.2955 0.015 0.35" rgba="0.4903 0.4074 0.2773 1"/>
      <geom name="ent13_left" type="box" pos="-0.2805 0 0.35" size="0.015 0.2685 0.35" rgba="0.4903 0.4074 0.2773 1"/>
      <geom name="ent13_right" type="box" pos="0.2805 0 0.35" size="0.015 0.2685 0.35" rgba="0.4903 0.4074 0.2773 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2655 0.2385 0.015" rgba="0.4903 0.4074 0.2773 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2655 0.2385 0.015" rgba="0.4903 0.4074 0.2773 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2955 0.2685 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2835 0.35" size="0.2955 0.015 0.35" rgba="0.4167 0.3463 0.2357 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2355 0.2385 0.015" rgba="0.3432 0.2852 0.1941 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="0.282 4.6 0" euler="0 0 -1.5708">
      <geom name="ent14_back" type="box" pos="0 -0.267 0.35" size="0.31 0.015 0.35" rgba="0.5128 0.4027 0.3724 1"/>
      <geom name="ent14_left" type="box" pos="-0.295 0 0.35" size="0.015 0.282 0.35" rgba="0.5128 0.4027 0.3724 1"/>
      <geom name="ent14_right" type="box" pos="0.295 0 0.35" size="0.015 0.282 0.35" rgba="0.5128 0.4027 0.3724 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.28 0.252 0.015" rgba="0.5128 0.4027 0.3724 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.28 0.252 0.015" rgba="0.5128 0.4027 0.3724 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.31 0.282 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.297 0.35" size="0.31 0.015 0.35" rgba="0.4359 0.3423 0.3166 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.25 0.252 0.015" rgba="0.359 0.2819 0.2607 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="0.4965 1.75 0.9585" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0425 0.106 0.1585" rgba="0.7742 0.7934 0.792 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0425 0.106 0.1585" rgba="0.7742 0.7934 0.792 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.7917 0.3015 0.9635" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.0435 0.0435 0.0435" rgba="0.8452 0.0239 0.0765 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.0435 0.0435 0.0435" rgba="0.8452 0.0239 0.0765 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.8217 0.3015 0.9575" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.0965 0.0965 0.0375" rgba="0.3097 0.5737 0.8566 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.0965 0.0965 0.0375" rgba="0.3097 0.5737 0.8566 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.1375 2.5 0.813" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.048 0.048 0.053" rgba="0.9598 0.8354 0.9227 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.048 0.048 0.053" rgba="0.9598 0.8354 0.9227 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.7925 1.9993 0.931" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.162 0.0215 0.011" rgba="0.7077 0.7249 0.8065 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.162 0.0215 0.011" rgba="0.7077 0.7249 0.8065 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.7925 2.45 0.957" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.053 0.037 0.037" rgba="0.6133 0.483 0.2787 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.053 0.037 0.037" rgba="0.6133 0.483 0.2787 1"/>
    </body>
    <body name="ent21" mocap="true" pos="1.6625 2.0073 0.7755" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.1275 0.1275 0.0155" rgba="0.9235 0.98 0.98 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.1275 0.1275 0.0155" rgba="0.9235 0.98 0.98 1"/>
    </body>
    <body name="ent22" mocap="true" pos="4.0975 2.45 0.9515" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.026 0.026 0.0315" rgba="0.9494 0.8991 0.8428 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.026 0.026 0.0315" rgba="0.9494 0.8991 0.8428 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.4783 0.3015 0.9535" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0865 0.0865 0.0335" rgba="0.2216 0.4431 0.8823 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0865 0.0865 0.0335" rgba="0.2216 0.4431 0.8823 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.4883 5.0212 1.296" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0375 0.0375 0.096" rgba="0.3656 0.6497 0.3521 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0375 0.0375 0.096" rgba="0.3656 0.6497 0.3521 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.135 0.3015 0.9565" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0365 0.0365 0.0365" rgba="0.847 0.116 0.0852 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0365 0.0365 0.0365" rgba="0.847 0.116 0.0852 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.5083 0.3015 0.9885" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0785 0.0785 0.0685" rgba="0.3873 0.6715 0.3357 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0785 0.0785 0.0685" rgba="0.3873 0.6715 0.3357 1"/>
    </body>
    <body name="ent27" mocap="true" pos="4.0975 1.9993 0.9705" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.046 0.046 0.0505" rgba="0.9376 0.9278 0.8524 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.046 0.046 0.0505" rgba="0.9376 0.9278 0.8524 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.1375 2.0073 0.7755" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.13 0.13 0.0155" rgba="0.9482 0.8798 0.8862 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.13 0.13 0.0155" rgba="0.9482 0.8798 0.8862 1"/>
    </body>
    <body name="ent29" mocap="true" pos="1.75 5.0212 1.2305" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.153 0.041 0.0305" rgba="0.2414 0.376 0.3771 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.153 0.041 0.0305" rgba="0.2414 0.376 0.3771 1"/>
    </body>
    <body name="ent30" mocap="true" pos="1.6625 2.9927 0.818" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.053 0.053 0.058" rgba="0.8832 0.9479 0.8114 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.053 0.053 0.058" rgba="0.8832 0.9479 0.8114 1"/>
    </body>
    <body name="ent31" mocap="true" pos="1.6625 2.5 0.8245" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.043 0.043 0.0645" rgba="0.7509 0.805 0.9228 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.043 0.043 0.0645" rgba="0.7509 0.805 0.9228 1"/>
    </body>
    <body name="ent32" mocap="true" pos="3.8728 3.961 0.0845" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.0495 0.0495 0.0545" rgba="0.9618 0.9777 0.8793 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.0495 0.0495 0.0545" rgba="0.9618 0.9777 0.8793 1"/>
    </body>
    <body name="ent33" mocap="true" pos="3.1317 5.0965 1.0345" euler="0 0 3.1416">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.104 0.0835 0.1145" rgba="0.6239 0.6108 0.6757 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.104 0.0835 0.1145" rgba="0.6239 0.6108 0.6757 1"/>
    </body>
    <body name="ent34" mocap="true" pos="2.0117 5.1738 1.231" euler="0 0 3.1416">
      <geom name="ent34_box" type="box" pos="0 0 -50" size="0.026 0.026 0.031" rgba="0.98 0.8736 0.8044 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 0" size="0.026 0.026 0.031" rgba="0.98 0.8736 0.8044 1"/>
    </body>
    <body name="ent35" mocap="true" pos="1.4883 5.1738 1.2455" euler="0 0 3.1416">
      <geom name="ent35_box" type="box" pos="0 0 -50" size="0.023 0.023 0.0455" rgba="0.1244 0.0796 0.1268 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 0" size="0.023 0.023 0.0455" rgba="0.1244 0.0796 0.1268 1"/>
    </body>
    <body name="ent36" mocap="true" pos="3.165 0.3015 0.9515" euler="0 0 0">
      <geom name="ent36_box" type="box" pos="0 0 -50" size="0.158 0.158 0.0315" rgba="0.1351 0.2049 0.1147 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 0" size="0.158 0.158 0.0315" rgba="0.1351 0.2049 0.1147 1"/>
    </body>
    <body name="ent37" mocap="true" pos="0.2455 1.449 0.8195" euler="0 0 -1.5708">
      <geom name="ent37_box" type="box" pos="0 0 0" size="0.0485 0.034 0.0195" rgba="0.9758 0.8175 0.1274 1"/>
      <geom name="ent37_ell" type="ellipsoid" pos="0 0 -50" size="0.0485 0.034 0.0195" rgba="0.9758 0.8175 0.1274 1"/>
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
    <text name="lacma.seed" data="11"/>
    <text name="lacma.size" data="4.25 5.25"/>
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
    <text name="lacma.ent16" data="Apple on=ent00 spot=4"/>
    <text name="lacma.ent17" data="Bowl on=ent00 spot=1"/>
    <text name="lacma.ent18" data="Mug on=ent04 spot=3"/>
    <text name="lacma.ent19" data="Knife on=ent03 spot=1"/>
    <text name="lacma.ent20" data="Potato on=ent03 spot=0"/>
    <text name="lacma.ent21" data="Plate on=ent04 spot=1"/>
    <text name="lacma.ent22" data="Egg on=ent03 spot=3"/>
    <text name="lacma.ent23" data="Bowl on=ent00 spot=0"/>
    <text name="lacma.ent24" data="SoapBottle on=ent06 spot=2"/>
    <text name="lacma.ent25" data="Apple on=ent00 spot=2"/>
    <text name="lacma.ent26" data="Lettuce on=ent00 spot=5"/>
    <text name="lacma.ent27" data="Mug on=ent03 spot=4"/>
    <text name="lacma.ent28" data="Plate on=ent04 spot=4"/>
    <text name="lacma.ent29" data="Ladle on=ent06 spot=0"/>
    <text name="lacma.ent30" data="Mug on=ent04 spot=2"/>
    <text name="lacma.ent31" data="Cup on=ent04 spot=0"/>
    <text name="lacma.ent32" data="Mug on=ent12 spot=1"/>
    <text name="lacma.ent33" data="Kettle on=ent02 spot=5"/>
    <text name="lacma.ent34" data="Egg on=ent06 spot=4"/>
    <text name="lacma.ent35" data="PepperShaker on=ent06 spot=5"/>
    <text name="lacma.ent36" data="Pan on=ent00 spot=3"/>
    <text name="lacma.ent37" data="DishSponge on=ent01 spot=5"/>
  </custom>
  <keyframe>
    <key name="start" qpos="3.5 1.25 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
