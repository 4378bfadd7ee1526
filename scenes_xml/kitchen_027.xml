<mujoco model="kitchen_027">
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
    <light name="sun" directional="true" pos="3.5 2.5 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.5 2.5 0" size="0 0 0.05" rgba="0.7069 0.639 0.5845 1"/>
    <geom name="wall_s" type="box" pos="3.5 -0.05 1.3" size="3.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.808 0.8121 0.8261 1"/>
    <geom name="wall_n" type="box" pos="3.5 5.05 1.3" size="3.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.808 0.8121 0.8261 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.5 1.3" size="0.05 2.5 1.3" contype="0" conaffinity="1" rgba="0.808 0.8121 0.8261 1"/>
    <geom name="wall_e" type="box" pos="7.05 2.5 1.3" size="0.05 2.5 1.3" contype="0" conaffinity="1" rgba="0.808 0.8121 0.8261 1"/>
    <geom name="ceiling" type="box" pos="3.5 2.5 2.65" size="3.6 2.6 0.05" group="1" rgba="0.8484 0.8527 0.8674 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.35 0.3415 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="0.7965 0.3415 0.44" rgba="0.8464 0.7007 0.7592 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="0.7965 0.3415 0.02" rgba="0.6771 0.5605 0.6074 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="0.7965 0.3415 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="5.45 4.722 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.404 0.278 0.4" rgba="0.9259 0.8333 0.9172 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.218 0.46" size="0.404 0.06 0.46" rgba="0.7407 0.6667 0.7337 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.404 0.278 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.3355 1 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.4325 0.3355 0.45" rgba="0.2226 0.2009 0.1598 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.4025 0.3055 0.01" rgba="0.1781 0.1607 0.1279 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.4325 0.3355 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2.4 4.6955 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.252 0.3045 0.44" rgba="0.7705 0.7265 0.6457 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.252 0.3045 0.02" rgba="0.6164 0.5812 0.5166 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.252 0.3045 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.9 2.45 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.772 0.496 0.025" rgba="0.6012 0.4086 0.2778 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.4632 0.2976 0.355" rgba="0.481 0.3269 0.2223 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.772 0.496 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.1895 4.6 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1895 0.1895 0.26" rgba="0.2924 0.3939 0.2868 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1706 0.1706 0.015" rgba="0.2339 0.3151 0.2294 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1895 0.1895 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="6.6155 2.75 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.3695 0.9" size="0.4275 0.015 0.9" rgba="0.9122 0.929 0.9196 1"/>
      <geom name="ent10_left" type="box" pos="-0.4125 0 0.9" size="0.015 0.3845 0.9" rgba="0.9122 0.929 0.9196 1"/>
      <geom name="ent10_right" type="box" pos="0.4125 0 0.9" size="0.015 0.3845 0.9" rgba="0.9122 0.929 0.9196 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.3975 0.3545 0.015" rgba="0.9122 0.929 0.9196 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.3975 0.3545 0.015" rgba="0.9122 0.929 0.9196 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.4275 0.3845 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.4275 0.3845 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="44.61" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.4275 0.015 0.9" size="0.4275 0.015 0.9" rgba="0.7753 0.7897 0.7816 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="2.827 0.2175 0.92" euler="0 0 0">
      <geom name="ent11_back" type="box" pos="0 -0.2025 0.16" size="0.2995 0.015 0.16" rgba="0.1524 0.1834 0.1836 1"/>
      <geom name="ent11_left" type="box" pos="-0.2845 0 0.16" size="0.015 0.2175 0.16" rgba="0.1524 0.1834 0.1836 1"/>
      <geom name="ent11_right" type="box" pos="0.2845 0 0.16" size="0.015 0.2175 0.16" rgba="0.1524 0.1834 0.1836 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.2695 0.1875 0.015" rgba="0.1524 0.1834 0.1836 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2695 0.1875 0.015" rgba="0.1524 0.1834 0.1836 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.2995 0.2175 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2995 0.2175 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="42.32" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2995 0.015 0.16" size="0.2995 0.015 0.16" rgba="0.1295 0.1559 0.156 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="6.73 3.75 0" euler="0 0 1.5708">
      <geom name="ent12_back" type="box" pos="0 -0.255 0.425" size="0.324 0.015 0.425" rgba="0.5632 0.4864 0.3944 1"/>
      <geom name="ent12_left" type="box" pos="-0.309 0 0.425" size="0.015 0.27 0.425" rgba="0.5632 0.4864 0.3944 1"/>
      <geom name="ent12_right" type="box" pos="0.309 0 0.425" size="0.015 0.27 0.425" rgba="0.5632 0.4864 0.3944 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.294 0.24 0.015" rgba="0.5632 0.4864 0.3944 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.294 0.24 0.015" rgba="0.5632 0.4864 0.3944 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.324 0.27 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.324 0.27 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="42.71" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.324 0.015 0.425" size="0.324 0.015 0.425" rgba="0.4787 0.4135 0.3352 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="6.7775 0.9 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2075 0.35" size="0.245 0.015 0.35" rgba="0.5153 0.3807 0.243 1"/>
      <geom name="ent13_left" type="box" pos="-0.23 0 0.35" size="0.015 0.2225 0.35" rgba="0.5153 0.3807 0.243 1"/>
      <geom name="ent13_right" type="box" pos="0.23 0 0.35" size="0.015 0.2225 0.35" rgba="0.5153 0.3807 0.243 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.215 0.1925 0.015" rgba="0.5153 0.3807 0.243 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.215 0.1925 0.015" rgba="0.5153 0.3807 0.243 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.245 0.2225 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2375 0.35" size="0.245 0.015 0.35" rgba="0.438 0.3236 0.2066 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.185 0.1925 0.015" rgba="0.3607 0.2665 0.1701 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="5.1807 4.553 0.961" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.043 0.1075 0.161" rgba="0.7471 0.6746 0.8753 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.043 0.1075 0.161" rgba="0.7471 0.6746 0.8753 1"/>
    </body>
    <body name="ent16" mocap="true" pos="6.7927 2.485 0.8935" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.0435 0.0435 0.0435" rgba="0.7789 0.1131 0.1702 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.0435 0.0435 0.0435" rgba="0.7789 0.1131 0.1702 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.6087 4.6955 0.953" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.085 0.085 0.033" rgba="0.3779 0.4293 0.8421 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.085 0.085 0.033" rgba="0.3779 0.4293 0.8421 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.774 4.6955 0.9735" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0485 0.0485 0.0535" rgba="0.9599 0.8806 0.8196 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0485 0.0485 0.0535" rgba="0.9599 0.8806 0.8196 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.1913 4.6955 0.9305" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.1545 0.0205 0.0105" rgba="0.7732 0.6374 0.7764 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.1545 0.0205 0.0105" rgba="0.7732 0.6374 0.7764 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.652 2.45 0.794" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0485 0.034 0.034" rgba="0.6433 0.4515 0.2346 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0485 0.034 0.034" rgba="0.6433 0.4515 0.2346 1"/>
    </body>
    <body name="ent21" mocap="true" pos="1.3567 4.6955 0.934" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.1185 0.1185 0.014" rgba="0.9538 0.8928 0.8855 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.1185 0.1185 0.014" rgba="0.9538 0.8928 0.8855 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.026 4.6955 0.948" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0235 0.0235 0.028" rgba="0.8771 0.9274 0.8648 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0235 0.0235 0.028" rgba="0.8771 0.9274 0.8648 1"/>
    </body>
    <body name="ent23" mocap="true" pos="4.148 2.45 0.7705" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.0875 0.0205 0.0105" rgba="0.7186 0.7118 0.7228 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.0875 0.0205 0.0105" rgba="0.7186 0.7118 0.7228 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.35 0.1707 0.952" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.1605 0.043 0.032" rgba="0.3093 0.2238 0.3767 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.1605 0.043 0.032" rgba="0.3093 0.2238 0.3767 1"/>
    </body>
    <body name="ent25" mocap="true" pos="6.7927 2.75 0.877" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0225 0.0225 0.027" rgba="0.98 0.9602 0.8721 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0225 0.0225 0.027" rgba="0.98 0.9602 0.8721 1"/>
    </body>
    <body name="ent26" mocap="true" pos="4.148 2.9647 0.7955" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.051 0.0355 0.0355" rgba="0.5344 0.4533 0.3041 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.051 0.0355 0.0355" rgba="0.5344 0.4533 0.3041 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.35 0.5123 0.98" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.1255 0.06 0.06" rgba="0.8139 0.5725 0.3714 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.1255 0.06 0.06" rgba="0.8139 0.5725 0.3714 1"/>
    </body>
    <body name="ent28" mocap="true" pos="1.819 0.1707 0.9475" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.137 0.0365 0.0275" rgba="0.2607 0.2818 0.3522 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.137 0.0365 0.0275" rgba="0.2607 0.2818 0.3522 1"/>
    </body>
    <body name="ent29" mocap="true" pos="6.9058 0.9925 0.0995" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.084 0.014 0.0095" rgba="0.7995 0.6848 0.762 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.084 0.014 0.0095" rgba="0.7995 0.6848 0.762 1"/>
    </body>
    <body name="ent30" mocap="true" pos="1.819 0.5123 0.978" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.039 0.039 0.058" rgba="0.712 0.8603 0.9369 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.039 0.039 0.058" rgba="0.712 0.8603 0.9369 1"/>
    </body>
    <body name="ent31" mocap="true" pos="3.652 2.9647 0.7985" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.0385 0.0385 0.0385" rgba="0.8202 0.081 0.0568 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.0385 0.0385 0.0385" rgba="0.8202 0.081 0.0568 1"/>
    </body>
    <body name="ent32" mocap="true" pos="3.652 1.9353 0.77" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.1515 0.0405 0.01" rgba="0.1712 0.2035 0.2044 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.1515 0.0405 0.01" rgba="0.1712 0.2035 0.2044 1"/>
    </body>
    <body name="ent33" mocap="true" pos="3.4433 4.6955 0.9525" euler="0 0 3.1416">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.162 0.043 0.0325" rgba="0.2471 0.2908 0.3206 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.162 0.043 0.0325" rgba="0.2471 0.2908 0.3206 1"/>
    </body>
    <body name="ent34" mocap="true" pos="6.6492 0.9925 0.1" euler="0 0 1.5708">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.0915 0.015 0.01" rgba="0.6738 0.7246 0.8045 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.0915 0.015 0.01" rgba="0.6738 0.7246 0.8045 1"/>
    </body>
    <body name="ent35" mocap="true" pos="5.45 4.771 0.8195" euler="0 0 3.1416">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.049 0.034 0.0195" rgba="0.9364 0.8322 0.1698 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.049 0.034 0.0195" rgba="0.9364 0.8322 0.1698 1"/>
    </body>
    <body name="ent36" mocap="true" pos="0.1827 0.7317 1.036" euler="0 0 -1.5708">
      <geom name="ent36_box" type="box" pos="0 0 -50" size="0.1055 0.0845 0.116" rgba="0.6673 0.6 0.6662 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 0" size="0.1055 0.0845 0.116" rgba="0.6673 0.6 0.6662 1"/>
    </body>
    <body name="ent37" mocap="true" pos="4.148 1.9353 0.768" euler="0 0 1.5708">
      <geom name="ent37_box" type="box" pos="0 0 0" size="0.1075 0.016 0.008" rgba="0.8002 0.7555 0.7991 1"/>
      <geom name="ent37_ell" type="ellipsoid" pos="0 0 -50" size="0.1075 0.016 0.008" rgba="0.8002 0.7555 0.7991 1"/>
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
    <text name="lacma.seed" data="27"/>
    <text name="lacma.size" data="7 5"/>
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
    <text name="lacma.ent15" data="Faucet on=ent01 spot=2"/>
    <text name="lacma.ent16" data="Apple on=ent10 spot=4"/>
    <text name="lacma.ent17" data="Bowl on=ent03 spot=0"/>
    <text name="lacma.ent18" data="Mug on=ent03 spot=3"/>
    <text name="lacma.ent19" data="Knife on=ent03 spot=1"/>
    <text name="lacma.ent20" data="Potato on=ent04 spot=0"/>
    <text name="lacma.ent21" data="Plate on=ent03 spot=5"/>
    <text name="lacma.ent22" data="Egg on=ent03 spot=2"/>
    <text name="lacma.ent23" data="Spoon on=ent04 spot=3"/>
    <text name="lacma.ent24" data="Ladle on=ent00 spot=3"/>
    <text name="lacma.ent25" data="Egg on=ent10 spot=3"/>
    <text name="lacma.ent26" data="Potato on=ent04 spot=5"/>
    <text name="lacma.ent27" data="Bread on=ent00 spot=0"/>
    <text name="lacma.ent28" data="Ladle on=ent00 spot=4"/>
    <text name="lacma.ent29" data="Fork on=ent13 spot=5"/>
    <text name="lacma.ent30" data="Cup on=ent00 spot=1"/>
    <text name="lacma.ent31" data="Apple on=ent04 spot=2"/>
    <text name="lacma.ent32" data="Spatula on=ent04 spot=1"/>
    <text name="lacma.ent33" data="Ladle on=ent03 spot=4"/>
    <text name="lacma.ent34" data="Fork on=ent13 spot=1"/>
    <text name="lacma.ent35" data="DishSponge on=ent01 spot=3"/>
    <text name="lacma.ent36" data="Kettle on=ent02 spot=5"/>
    <text name="lacma.ent37" data="ButterKnife on=ent04 spot=4"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.25 3.25 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
