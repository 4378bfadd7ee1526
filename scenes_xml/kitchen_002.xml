<mujoco model="kitchen_002">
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
    <light name="sun" directional="true" pos="2.625 2.5 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.625 2.5 0" size="0 0 0.05" rgba="0.646 0.6312 0.665 1"/>
    <geom name="wall_s" type="box" pos="2.625 -0.05 1.3" size="2.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8504 0.8132 0.8386 1"/>
    <geom name="wall_n" type="box" pos="2.625 5.05 1.3" size="2.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8504 0.8132 0.8386 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.5 1.3" size="0.05 2.5 1.3" contype="0" conaffinity="1" rgba="0.8504 0.8132 0.8386 1"/>
    <geom name="wall_e" type="box" pos="5.3 2.5 1.3" size="0.05 2.5 1.3" contype="0" conaffinity="1" rgba="0.8504 0.8132 0.8386 1"/>
    <geom name="ceiling" type="box" pos="2.625 2.5 2.65" size="2.725 2.6 0.05" group="1" rgba="0.8929 0.8539 0.8806 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="4.2 0.2825 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="0.969 0.2825 0.44" rgba="0.842 0.7332 0.6696 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="0.969 0.2825 0.02" rgba="0.6736 0.5866 0.5357 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="0.969 0.2825 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.279 2.2 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.405 0.279 0.4" rgba="0.9154 0.8162 0.8989 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.219 0.46" size="0.405 0.06 0.46" rgba="0.7323 0.653 0.7192 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.405 0.279 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.95 0.3245 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.4185 0.3245 0.45" rgba="0.2599 0.2308 0.1831 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.3885 0.2945 0.01" rgba="0.2079 0.1846 0.1465 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.4185 0.3245 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2.95 4.657 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.428 0.343 0.44" rgba="0.7275 0.6842 0.6897 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.428 0.343 0.02" rgba="0.582 0.5474 0.5517 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.428 0.343 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.3 1.8 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.669 0.43 0.025" rgba="0.4756 0.3014 0.1737 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.4014 0.258 0.355" rgba="0.3805 0.2411 0.139 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.669 0.43 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="5.0575 3 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1925 0.1925 0.26" rgba="0.2242 0.35 0.3363 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1733 0.1733 0.015" rgba="0.1793 0.28 0.269 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1925 0.1925 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.346 3.5 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.331 0.9" size="0.3845 0.015 0.9" rgba="0.9245 0.9021 0.98 1"/>
      <geom name="ent10_left" type="box" pos="-0.3695 0 0.9" size="0.015 0.346 0.9" rgba="0.9245 0.9021 0.98 1"/>
      <geom name="ent10_right" type="box" pos="0.3695 0 0.9" size="0.015 0.346 0.9" rgba="0.9245 0.9021 0.98 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.3545 0.316 0.015" rgba="0.9245 0.9021 0.98 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.3545 0.316 0.015" rgba="0.9245 0.9021 0.98 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.3845 0.346 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3845 0.346 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="43.77" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3845 0.015 0.9" size="0.3845 0.015 0.9" rgba="0.7858 0.7668 0.833 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="1.839 4.784 0.92" euler="0 0 3.1416">
      <geom name="ent11_back" type="box" pos="0 -0.201 0.16" size="0.297 0.015 0.16" rgba="0.1764 0.115 0.1967 1"/>
      <geom name="ent11_left" type="box" pos="-0.282 0 0.16" size="0.015 0.216 0.16" rgba="0.1764 0.115 0.1967 1"/>
      <geom name="ent11_right" type="box" pos="0.282 0 0.16" size="0.015 0.216 0.16" rgba="0.1764 0.115 0.1967 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.267 0.186 0.015" rgba="0.1764 0.115 0.1967 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.267 0.186 0.015" rgba="0.1764 0.115 0.1967 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.297 0.216 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.297 0.216 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="42.29" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.297 0.015 0.16" size="0.297 0.015 0.16" rgba="0.1499 0.0978 0.1672 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="4.966 1.35 0" euler="0 0 1.5708">
      <geom name="ent12_back" type="box" pos="0 -0.269 0.425" size="0.341 0.015 0.425" rgba="0.6177 0.526 0.4013 1"/>
      <geom name="ent12_left" type="box" pos="-0.326 0 0.425" size="0.015 0.284 0.425" rgba="0.6177 0.526 0.4013 1"/>
      <geom name="ent12_right" type="box" pos="0.326 0 0.425" size="0.015 0.284 0.425" rgba="0.6177 0.526 0.4013 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.311 0.254 0.015" rgba="0.6177 0.526 0.4013 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.311 0.254 0.015" rgba="0.6177 0.526 0.4013 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.341 0.284 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.341 0.284 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="42.99" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.341 0.015 0.425" size="0.341 0.015 0.425" rgba="0.5251 0.4471 0.3411 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="0.246 4.3 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.231 0.35" size="0.271 0.015 0.35" rgba="0.6228 0.4227 0.3534 1"/>
      <geom name="ent13_left" type="box" pos="-0.256 0 0.35" size="0.015 0.246 0.35" rgba="0.6228 0.4227 0.3534 1"/>
      <geom name="ent13_right" type="box" pos="0.256 0 0.35" size="0.015 0.246 0.35" rgba="0.6228 0.4227 0.3534 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.241 0.216 0.015" rgba="0.6228 0.4227 0.3534 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.241 0.216 0.015" rgba="0.6228 0.4227 0.3534 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.271 0.246 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.261 0.35" size="0.271 0.015 0.35" rgba="0.5294 0.3593 0.3004 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.211 0.216 0.015" rgba="0.436 0.2959 0.2474 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.4485 2.47 0.95" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.04 0.1 0.15" rgba="0.6983 0.7936 0.7282 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.04 0.1 0.15" rgba="0.6983 0.7936 0.7282 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.188 3.7363 0.891" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.041 0.041 0.041" rgba="0.8073 0.1331 0.1688 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.041 0.041 0.041" rgba="0.8073 0.1331 0.1688 1"/>
    </body>
    <body name="ent17" mocap="true" pos="3.664 4.657 0.9555" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.0915 0.0915 0.0355" rgba="0.2883 0.5149 0.7822 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.0915 0.0915 0.0355" rgba="0.2883 0.5149 0.7822 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.7155 0.2825 0.9785" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0535 0.0535 0.0585" rgba="0.874 0.9095 0.9158 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0535 0.0535 0.0585" rgba="0.874 0.9095 0.9158 1"/>
    </body>
    <body name="ent19" mocap="true" pos="4.6845 0.2825 0.9295" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.143 0.019 0.0095" rgba="0.6445 0.7573 0.6714 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.143 0.019 0.0095" rgba="0.6445 0.7573 0.6714 1"/>
    </body>
    <body name="ent20" mocap="true" pos="5.0075 0.2825 0.9575" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0535 0.0375 0.0375" rgba="0.6656 0.5087 0.2753 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0535 0.0375 0.0375" rgba="0.6656 0.5087 0.2753 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.3 1.585 0.774" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.1155 0.1155 0.014" rgba="0.98 0.943 0.9361 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.1155 0.1155 0.014" rgba="0.98 0.943 0.9361 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.746 2.015 0.7875" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.023 0.023 0.0275" rgba="0.9164 0.9044 0.7714 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.023 0.023 0.0275" rgba="0.9164 0.9044 0.7714 1"/>
    </body>
    <body name="ent23" mocap="true" pos="4.3615 0.2825 0.9655" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0225 0.0225 0.0455" rgba="0.9556 0.9264 0.9494 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0225 0.0225 0.0455" rgba="0.9556 0.9264 0.9494 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.854 2.015 0.794" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.087 0.087 0.034" rgba="0.2836 0.468 0.8116 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.087 0.087 0.034" rgba="0.2836 0.468 0.8116 1"/>
    </body>
    <body name="ent25" mocap="true" pos="3.3 2.015 0.898" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.037 0.037 0.138" rgba="0.2768 0.3971 0.1439 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.138" rgba="0.2768 0.3971 0.1439 1"/>
    </body>
    <body name="ent26" mocap="true" pos="4.0385 0.2825 0.9745" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.027 0.027 0.0545" rgba="0.163 0.1109 0.0835 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.027 0.027 0.0545" rgba="0.163 0.1109 0.0835 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.188 3.5 0.918" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0775 0.0775 0.068" rgba="0.4204 0.7991 0.3098 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0775 0.0775 0.068" rgba="0.4204 0.7991 0.3098 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.504 3.5 1.0085" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.042 0.042 0.1585" rgba="0.2159 0.3605 0.2488 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.042 0.042 0.1585" rgba="0.2159 0.3605 0.2488 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0 0 -50" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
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
    <text name="lacma.room_type" data="kitchen"/>
    <text name="lacma.seed" data="2"/>
    <text name="lacma.size" data="5.25 5"/>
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
    <text name="lacma.ent15" data="Faucet on=ent01 spot=1"/>
    <text name="lacma.ent16" data="Apple on=ent10 spot=4"/>
    <text name="lacma.ent17" data="Bowl on=ent03 spot=2"/>
    <text name="lacma.ent18" data="Mug on=ent00 spot=2"/>
    <text name="lacma.ent19" data="Knife on=ent00 spot=3"/>
    <text name="lacma.ent20" data="Potato on=ent00 spot=5"/>
    <text name="lacma.ent21" data="Plate on=ent04 spot=3"/>
    <text name="lacma.ent22" data="Egg on=ent04 spot=2"/>
    <text name="lacma.ent23" data="SaltShaker on=ent00 spot=1"/>
    <text name="lacma.ent24" data="Bowl on=ent04 spot=1"/>
    <text name="lacma.ent25" data="WineBottle on=ent04 spot=0"/>
    <text name="lacma.ent26" data="PepperShaker on=ent00 spot=0"/>
    <text name="lacma.ent27" data="Lettuce on=ent10 spot=3"/>
    <text name="lacma.ent28" data="WineBottle on=ent10 spot=0"/>
  </custom>
  <keyframe>
    <key name="start" qpos="3.75 2.75 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
