<mujoco model="kitchen_017">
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
    <light name="sun" directional="true" pos="3 2.375 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3 2.375 0" size="0 0 0.05" rgba="0.7161 0.7187 0.6515 1"/>
    <geom name="wall_s" type="box" pos="3 -0.05 1.3" size="3.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8839 0.7856 0.7429 1"/>
    <geom name="wall_n" type="box" pos="3 4.8 1.3" size="3.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8839 0.7856 0.7429 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.375 1.3" size="0.05 2.375 1.3" contype="0" conaffinity="1" rgba="0.8839 0.7856 0.7429 1"/>
    <geom name="wall_e" type="box" pos="6.05 2.375 1.3" size="0.05 2.375 1.3" contype="0" conaffinity="1" rgba="0.8839 0.7856 0.7429 1"/>
    <geom name="ceiling" type="box" pos="3 2.375 2.65" size="3.1 2.475 0.05" group="1" rgba="0.928 0.8249 0.78 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="5.648 2.75 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="1.1245 0.352 0.44" rgba="0.7695 0.6934 0.6992 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="1.1245 0.352 0.02" rgba="0.6156 0.5547 0.5593 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="1.1245 0.352 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="1.25 4.466 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.412 0.284 0.4" rgba="0.8837 0.9013 0.9238 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.224 0.46" size="0.412 0.06 0.46" rgba="0.707 0.7211 0.739 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.412 0.284 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.2955 1.9 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.46" size="0.3815 0.2955 0.46" rgba="0.2653 0.2774 0.2418 1"/>
      <geom name="ent02_v1" type="box" pos="0 0.05 0.93" size="0.2671 0.1773 0.01" rgba="0.2122 0.2219 0.1934 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.3815 0.2955 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.304 3.5 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.038 0.304 0.44" rgba="0.7472 0.792 0.743 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.038 0.304 0.02" rgba="0.5977 0.6336 0.5944 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.038 0.304 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.4 2.6 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.6 0.386 0.025" rgba="0.5535 0.2811 0.2393 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.36 0.2316 0.355" rgba="0.4428 0.2249 0.1915 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.6 0.386 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="5.25 4.5715 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1785 0.1785 0.26" rgba="0.3348 0.2851 0.3058 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1606 0.1606 0.015" rgba="0.2678 0.228 0.2447 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1785 0.1785 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.165 0.85 0" euler="0 0 -1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.4235 0.165 0.58" rgba="0.5726 0.555 0.4918 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.4235 0.165 0.02" rgba="0.4581 0.444 0.3934 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.4235 0.165 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="5.659 1.1 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.326 0.9" size="0.3785 0.015 0.9" rgba="0.8563 0.962 0.8872 1"/>
      <geom name="ent10_left" type="box" pos="-0.3635 0 0.9" size="0.015 0.341 0.9" rgba="0.8563 0.962 0.8872 1"/>
      <geom name="ent10_right" type="box" pos="0.3635 0 0.9" size="0.015 0.341 0.9" rgba="0.8563 0.962 0.8872 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.3485 0.311 0.015" rgba="0.8563 0.962 0.8872 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.3485 0.311 0.015" rgba="0.8563 0.962 0.8872 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.3785 0.341 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3785 0.341 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3785 0.015 0.9" size="0.3785 0.015 0.9" rgba="0.7279 0.8177 0.7541 1"/>
      </body>
    </body>
    <body name="ent11" pos="5.7975 3.5765 0.92" euler="0 0 1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.1875 0.16" size="0.278 0.015 0.16" rgba="0.2238 0.121 0.238 1"/>
      <geom name="ent11_left" type="box" pos="-0.263 0 0.16" size="0.015 0.2025 0.16" rgba="0.2238 0.121 0.238 1"/>
      <geom name="ent11_right" type="box" pos="0.263 0 0.16" size="0.015 0.2025 0.16" rgba="0.2238 0.121 0.238 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.248 0.1725 0.015" rgba="0.2238 0.121 0.238 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.248 0.1725 0.015" rgba="0.2238 0.121 0.238 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.278 0.2025 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.278 0.2025 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.278 0.015 0.16" size="0.278 0.015 0.16" rgba="0.1902 0.1029 0.2023 1"/>
      </body>
    </body>
    <body name="ent12" pos="1.35 0.2805 0" euler="0 0 0">
      <geom name="ent12_back" type="box" pos="0 -0.2655 0.425" size="0.3365 0.015 0.425" rgba="0.6069 0.5547 0.2837 1"/>
      <geom name="ent12_left" type="box" pos="-0.3215 0 0.425" size="0.015 0.2805 0.425" rgba="0.6069 0.5547 0.2837 1"/>
      <geom name="ent12_right" type="box" pos="0.3215 0 0.425" size="0.015 0.2805 0.425" rgba="0.6069 0.5547 0.2837 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.3065 0.2505 0.015" rgba="0.6069 0.5547 0.2837 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.3065 0.2505 0.015" rgba="0.6069 0.5547 0.2837 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.3365 0.2805 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.3365 0.2805 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.3365 0.015 0.425" size="0.3365 0.015 0.425" rgba="0.5159 0.4715 0.2411 1"/>
      </body>
    </body>
    <body name="ent13" pos="2.95 4.472 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.263 0.35" size="0.306 0.015 0.35" rgba="0.6116 0.396 0.3383 1"/>
      <geom name="ent13_left" type="box" pos="-0.291 0 0.35" size="0.015 0.278 0.35" rgba="0.6116 0.396 0.3383 1"/>
      <geom name="ent13_right" type="box" pos="0.291 0 0.35" size="0.015 0.278 0.35" rgba="0.6116 0.396 0.3383 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.276 0.248 0.015" rgba="0.6116 0.396 0.3383 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.276 0.248 0.015" rgba="0.6116 0.396 0.3383 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.306 0.278 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.293 0.35" size="0.306 0.015 0.35" rgba="0.5199 0.3366 0.2875 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.246 0.248 0.015" rgba="0.4281 0.2772 0.2368 1"/>
      </body>
    </body>
    <body name="ent14" pos="5.15 0.267 0" euler="0 0 0">
      <geom name="ent14_back" type="box" pos="0 -0.252 0.35" size="0.294 0.015 0.35" rgba="0.5515 0.4697 0.3054 1"/>
      <geom name="ent14_left" type="box" pos="-0.279 0 0.35" size="0.015 0.267 0.35" rgba="0.5515 0.4697 0.3054 1"/>
      <geom name="ent14_right" type="box" pos="0.279 0 0.35" size="0.015 0.267 0.35" rgba="0.5515 0.4697 0.3054 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.264 0.237 0.015" rgba="0.5515 0.4697 0.3054 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.264 0.237 0.015" rgba="0.5515 0.4697 0.3054 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.294 0.267 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.282 0.35" size="0.294 0.015 0.35" rgba="0.4688 0.3992 0.2596 1"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.234 0.237 0.015" rgba="0.3861 0.3288 0.2138 1"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="1.25 4.63 0.942" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.038 0.0945 0.142" rgba="0.6993 0.823 0.8088 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.038 0.0945 0.142" rgba="0.6993 0.823 0.8088 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.12 1.1535 1.241" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.041 0.041 0.041" rgba="0.8029 0.0308 0.0972 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.041 0.041 0.041" rgba="0.8029 0.0308 0.0972 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.88 2.334 0.7965" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.0945 0.0945 0.0365" rgba="0.3274 0.5581 0.7886 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.0945 0.0945 0.0365" rgba="0.3274 0.5581 0.7886 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.1635 0.411 0.086" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.051 0.051 0.056" rgba="0.8955 0.9584 0.9284 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.051 0.051 0.056" rgba="0.8955 0.9584 0.9284 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.488 4.418 0.9305" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.159 0.021 0.0105" rgba="0.7751 0.6523 0.8267 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.159 0.021 0.0105" rgba="0.7751 0.6523 0.8267 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.488 3.5 0.9555" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0505 0.0355 0.0355" rgba="0.6764 0.489 0.2975 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0505 0.0355 0.0355" rgba="0.6764 0.489 0.2975 1"/>
    </body>
    <body name="ent21" mocap="true" pos="5.416 2.75 0.934" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.117 0.117 0.014" rgba="0.98 0.9384 0.98 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.117 0.117 0.014" rgba="0.98 0.9384 0.98 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.21 0.5465 1.231" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.026 0.026 0.031" rgba="0.8716 0.98 0.9239 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.026 0.026 0.031" rgba="0.8716 0.98 0.9239 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.12 2.582 1.077" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.042 0.042 0.157" rgba="0.2616 0.3307 0.2542 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.042 0.042 0.157" rgba="0.2616 0.3307 0.2542 1"/>
    </body>
    <body name="ent24" mocap="true" pos="5.88 2.75 0.955" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0895 0.0895 0.035" rgba="0.344 0.439 0.8406 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0895 0.0895 0.035" rgba="0.344 0.439 0.8406 1"/>
    </body>
    <body name="ent25" mocap="true" pos="1.92 2.866 0.793" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0475 0.033 0.033" rgba="0.5262 0.5292 0.1752 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0475 0.033 0.033" rgba="0.5262 0.5292 0.1752 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.488 2.582 0.956" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0925 0.0925 0.036" rgba="0.2623 0.513 0.8384 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0925 0.0925 0.036" rgba="0.2623 0.513 0.8384 1"/>
    </body>
    <body name="ent27" mocap="true" pos="5.85 1.3285 0.073" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.043 0.043 0.043" rgba="0.8158 0.1685 0.0827 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.043 0.043 0.043" rgba="0.8158 0.1685 0.0827 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.21 0.85 1.349" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0395 0.0395 0.149" rgba="0.1597 0.422 0.2351 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0395 0.0395 0.149" rgba="0.1597 0.422 0.2351 1"/>
    </body>
    <body name="ent29" mocap="true" pos="5.416 1.7455 1.0265" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.097 0.0775 0.1065" rgba="0.6395 0.5734 0.602 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.097 0.0775 0.1065" rgba="0.6395 0.5734 0.602 1"/>
    </body>
    <body name="ent30" mocap="true" pos="5.15 0.384 0.1005" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.094 0.0155 0.0105" rgba="0.6929 0.6711 0.7341 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.094 0.0155 0.0105" rgba="0.6929 0.6711 0.7341 1"/>
    </body>
    <body name="ent31" mocap="true" pos="2.88 2.866 0.788" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.023 0.023 0.028" rgba="0.8898 0.9169 0.851 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.023 0.023 0.028" rgba="0.8898 0.9169 0.851 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.12 1.9 1.035" euler="0 0 -1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.1375 0.1375 0.095" rgba="0.4621 0.4549 0.5628 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.1375 0.1375 0.095" rgba="0.4621 0.4549 0.5628 1"/>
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
    <text name="lacma.room_type" data="kitchen"/>
    <text name="lacma.seed" data="17"/>
    <text name="lacma.size" data="6 4.75"/>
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
    <text name="lacma.ent15" data="Faucet on=ent01 spot=3"/>
    <text name="lacma.ent16" data="Apple on=ent06 spot=4"/>
    <text name="lacma.ent17" data="Bowl on=ent04 spot=5"/>
    <text name="lacma.ent18" data="Mug on=ent12 spot=1"/>
    <text name="lacma.ent19" data="Knife on=ent03 spot=1"/>
    <text name="lacma.ent20" data="Potato on=ent03 spot=0"/>
    <text name="lacma.ent21" data="Plate on=ent00 spot=0"/>
    <text name="lacma.ent22" data="Egg on=ent06 spot=2"/>
    <text name="lacma.ent23" data="WineBottle on=ent03 spot=5"/>
    <text name="lacma.ent24" data="Bowl on=ent00 spot=3"/>
    <text name="lacma.ent25" data="Potato on=ent04 spot=1"/>
    <text name="lacma.ent26" data="Bowl on=ent03 spot=2"/>
    <text name="lacma.ent27" data="Apple on=ent10 spot=5"/>
    <text name="lacma.ent28" data="WineBottle on=ent06 spot=0"/>
    <text name="lacma.ent29" data="Kettle on=ent00 spot=1"/>
    <text name="lacma.ent30" data="Fork on=ent14 spot=0"/>
    <text name="lacma.ent31" data="Egg on=ent04 spot=2"/>
    <text name="lacma.ent32" data="Pot on=ent02 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="4.5 3.75 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
