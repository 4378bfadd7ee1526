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
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.3815 0.2955 0.45" rgba="0.2653 0.2774 0.2418 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.3515 0.2655 0.01" rgba="0.2122 0.2219 0.1934 1"/>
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
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.3485 0.311 0.015" rgba="0.8563 0.962 0.8872 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.3785 0.341 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3785 0.341 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="43.65" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3785 0.015 0.9" size="0.3785 0.015 0.9" rgba="0.7279 0.8177 0.7541 1" mass="1"/>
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
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="42.01" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.278 0.015 0.16" size="0.278 0.015 0.16" rgba="0.1902 0.1029 0.2023 1" mass="1"/>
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
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="42.91" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.3365 0.015 0.425" size="0.3365 0.015 0.425" rgba="0.5159 0.4715 0.2411 1" mass="1"/>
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
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.293 0.35" size="0.306 0.015 0.35" rgba="0.5199 0.3366 0.2875 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.246 0.248 0.015" rgba="0.4281 0.2772 0.2368 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="3.95 4.483 0" euler="0 0 3.1416">
      <geom name="ent14_back" type="box" pos="0 -0.252 0.35" size="0.294 0.015 0.35" rgba="0.5473 0.3766 0.3372 1"/>
      <geom name="ent14_left" type="box" pos="-0.279 0 0.35" size="0.015 0.267 0.35" rgba="0.5473 0.3766 0.3372 1"/>
      <geom name="ent14_right" type="box" pos="0.279 0 0.35" size="0.015 0.267 0.35" rgba="0.5473 0.3766 0.3372 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.264 0.237 0.015" rgba="0.5473 0.3766 0.3372 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.264 0.237 0.015" rgba="0.5473 0.3766 0.3372 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.294 0.267 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.282 0.35" size="0.294 0.015 0.35" rgba="0.4652 0.3201 0.2866 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.234 0.237 0.015" rgba="0.3831 0.2636 0.2361 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="1.25 4.294 0.9495" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.04 0.0995 0.1495" rgba="0.7894 0.8059 0.8274 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.04 0.0995 0.1495" rgba="0.7894 0.8059 0.8274 1"/>
    </body>
    <body name="ent16" mocap="true" pos="5.8145 1.3323 0.893" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.043 0.043 0.043" rgba="0.814 0.0955 0.1584 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.043 0.043 0.043" rgba="0.814 0.0955 0.1584 1"/>
    </body>
    <body name="ent17" mocap="true" pos="5.648 2.1877 0.9585" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.099 0.099 0.0385" rgba="0.3472 0.4671 0.9251 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.099 0.099 0.0385" rgba="0.3472 0.4671 0.9251 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2 2.407 0.8115" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.047 0.047 0.0515" rgba="0.9095 0.9764 0.889 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.047 0.047 0.0515" rgba="0.9095 0.9764 0.889 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.0825 0.85 1.2105" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.159 0.021 0.0105" rgba="0.6487 0.7227 0.7807 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.159 0.021 0.0105" rgba="0.6487 0.7227 0.7807 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.2475 0.85 1.2345" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0495 0.0345 0.0345" rgba="0.6258 0.3716 0.3166 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0495 0.0345 0.0345" rgba="0.6258 0.3716 0.3166 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.4 2.793 0.7765" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.1365 0.1365 0.0165" rgba="0.98 0.8905 0.98 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.1365 0.1365 0.0165" rgba="0.98 0.8905 0.98 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.0825 0.5677 1.2275" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.023 0.023 0.0275" rgba="0.9447 0.964 0.789 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.023 0.023 0.0275" rgba="0.9447 0.964 0.789 1"/>
    </body>
    <body name="ent23" mocap="true" pos="5.5035 0.8677 0.919" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.079 0.079 0.069" rgba="0.3566 0.7015 0.2262 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.079 0.079 0.069" rgba="0.3566 0.7015 0.2262 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2 2.793 0.771" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.165 0.022 0.011" rgba="0.7226 0.6623 0.763 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.165 0.022 0.011" rgba="0.7226 0.6623 0.763 1"/>
    </body>
    <body name="ent25" mocap="true" pos="5.648 2.5626 1.068" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0395 0.0395 0.148" rgba="0.2588 0.4019 0.2158 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0395 0.0395 0.148" rgba="0.2588 0.4019 0.2158 1"/>
    </body>
    <body name="ent26" mocap="true" pos="2.4 2.407 0.8145" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.027 0.027 0.0545" rgba="0.1449 0.0797 0.122 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.027 0.027 0.0545" rgba="0.1449 0.0797 0.122 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.304 3.327 0.9305" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.1565 0.021 0.0105" rgba="0.6743 0.7393 0.7895 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.1565 0.021 0.0105" rgba="0.6743 0.7393 0.7895 1"/>
    </body>
    <body name="ent28" mocap="true" pos="5.648 2.9374 0.9345" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.121 0.121 0.0145" rgba="0.98 0.9229 0.9011 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.121 0.121 0.0145" rgba="0.98 0.9229 0.9011 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.304 2.981 0.927" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0945 0.014 0.007" rgba="0.7419 0.8103 0.7598 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0945 0.014 0.007" rgba="0.7419 0.8103 0.7598 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.304 4.365 0.975" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.05 0.05 0.055" rgba="0.9467 0.8621 0.8049 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.05 0.05 0.055" rgba="0.9467 0.8621 0.8049 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.1627 2.1343 1.036" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.1055 0.0845 0.116" rgba="0.5393 0.5666 0.678 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.1055 0.0845 0.116" rgba="0.5393 0.5666 0.678 1"/>
    </body>
    <body name="ent32" mocap="true" pos="1.35 0.1553 0.096" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.044 0.044 0.066" rgba="0.6992 0.8003 0.98 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.044 0.044 0.066" rgba="0.6992 0.8003 0.98 1"/>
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
    <text name="lacma.ent15" data="Faucet on=ent01 spot=0"/>
    <text name="lacma.ent16" data="Apple on=ent10 spot=5"/>
    <text name="lacma.ent17" data="Bowl on=ent00 spot=2"/>
    <text name="lacma.ent18" data="Mug on=ent04 spot=4"/>
    <text name="lacma.ent19" data="Knife on=ent06 spot=3"/>
    <text name="lacma.ent20" data="Potato on=ent06 spot=0"/>
    <text name="lacma.ent21" data="Plate on=ent04 spot=0"/>
    <text name="lacma.ent22" data="Egg on=ent06 spot=5"/>
    <text name="lacma.ent23" data="Lettuce on=ent10 spot=1"/>
    <text name="lacma.ent24" data="Knife on=ent04 spot=1"/>
    <text name="lacma.ent25" data="WineBottle on=ent00 spot=0"/>
    <text name="lacma.ent26" data="PepperShaker on=ent04 spot=3"/>
    <text name="lacma.ent27" data="Knife on=ent03 spot=1"/>
    <text name="lacma.ent28" data="Plate on=ent00 spot=1"/>
    <text name="lacma.ent29" data="ButterKnife on=ent03 spot=3"/>
    <text name="lacma.ent30" data="Mug on=ent03 spot=4"/>
    <text name="lacma.ent31" data="Kettle on=ent02 spot=4"/>
    <text name="lacma.ent32" data="Cup on=ent12 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.75 3.5 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
