<mujoco model="bathroom_005">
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
    <light name="sun" directional="true" pos="2 1.5 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2 1.5 0" size="0 0 0.05" rgba="0.7527 0.7837 0.7894 1"/>
    <geom name="wall_s" type="box" pos="2 -0.05 1.3" size="2.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.9062 0.8761 0.847 1"/>
    <geom name="wall_n" type="box" pos="2 3.05 1.3" size="2.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.9062 0.8761 0.847 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.5 1.3" size="0.05 1.5 1.3" contype="0" conaffinity="1" rgba="0.9062 0.8761 0.847 1"/>
    <geom name="wall_e" type="box" pos="4.05 1.5 1.3" size="0.05 1.5 1.3" contype="0" conaffinity="1" rgba="0.9062 0.8761 0.847 1"/>
    <geom name="ceiling" type="box" pos="2 1.5 2.65" size="2.1 1.6 0.05" group="1" rgba="0.9515 0.92 0.8894 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.693 2.55 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1185 0.207 0.21" rgba="0.98 0.9595 0.9049 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.207 0.375" size="0.1975 0.1 0.375" rgba="0.784 0.7676 0.7239 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.1975 0.307 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="2.5 0.3535 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.513 0.3535 0.4" rgba="0.8378 0.8275 0.926 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2935 0.46" size="0.513 0.06 0.46" rgba="0.6702 0.662 0.7408 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.513 0.3535 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.3675 2.2 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.7355 0.3675 0.075" rgba="0.98 0.9725 0.9556 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.3175 0.275" size="0.7355 0.05 0.275" rgba="0.784 0.778 0.7645 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.7355 0.3675 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="3.6485 1.3 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.949 0.3515 0.44" rgba="0.716 0.7696 0.7415 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.949 0.3515 0.02" rgba="0.5728 0.6156 0.5932 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.949 0.3515 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.25 2.838 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.162 0.162 0.26" rgba="0.3355 0.3987 0.3628 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1458 0.1458 0.015" rgba="0.2684 0.319 0.2902 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.162 0.162 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="3.35 2.941 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 -0.039 0.85" size="0.196 0.02 0.25" rgba="0.6841 0.6854 0.7037 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.196 0.059 0.02" rgba="0.5472 0.5483 0.5629 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.196 0.059 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="1.35 0.198 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.5095 0.198 0.58" rgba="0.6057 0.5511 0.4734 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.5095 0.198 0.02" rgba="0.4846 0.4409 0.3788 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.5095 0.198 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.35 0.2565 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.2415 0.425" size="0.308 0.015 0.425" rgba="0.574 0.4542 0.4203 1"/>
      <geom name="ent10_left" type="box" pos="-0.293 0 0.425" size="0.015 0.2565 0.425" rgba="0.574 0.4542 0.4203 1"/>
      <geom name="ent10_right" type="box" pos="0.293 0 0.425" size="0.015 0.2565 0.425" rgba="0.574 0.4542 0.4203 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.278 0.2265 0.015" rgba="0.574 0.4542 0.4203 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.278 0.2265 0.015" rgba="0.574 0.4542 0.4203 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.308 0.2565 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.308 0.2565 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.45" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.308 0.015 0.425" size="0.308 0.015 0.425" rgba="0.4879 0.3861 0.3572 1" mass="1"/>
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
    <body name="ent13" pos="1.15 2.7815 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.2035 0.35" size="0.2405 0.015 0.35" rgba="0.5528 0.4855 0.2724 1"/>
      <geom name="ent13_left" type="box" pos="-0.2255 0 0.35" size="0.015 0.2185 0.35" rgba="0.5528 0.4855 0.2724 1"/>
      <geom name="ent13_right" type="box" pos="0.2255 0 0.35" size="0.015 0.2185 0.35" rgba="0.5528 0.4855 0.2724 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2105 0.1885 0.015" rgba="0.5528 0.4855 0.2724 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2105 0.1885 0.015" rgba="0.5528 0.4855 0.2724 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2405 0.2185 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2335 0.35" size="0.2405 0.015 0.35" rgba="0.4698 0.4126 0.2315 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.1805 0.1885 0.015" rgba="0.3869 0.3398 0.1907 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="2.842 0.2667 0.943" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.038 0.095 0.143" rgba="0.75 0.6871 0.8121 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.038 0.095 0.143" rgba="0.75 0.6871 0.8121 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.8243 1.3 0.936" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.0475 0.032 0.016" rgba="0.98 0.6747 0.7899 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.0475 0.032 0.016" rgba="0.98 0.6747 0.7899 1"/>
    </body>
    <body name="ent17" mocap="true" pos="3.8243 1.9327 0.929" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.114 0.114 0.009" rgba="0.5055 0.3756 0.6694 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.114 0.114 0.009" rgba="0.5055 0.3756 0.6694 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.8243 0.6673 0.972" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.052 0.052 0.052" rgba="0.9215 0.9375 0.9116 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.052 0.052 0.052" rgba="0.9215 0.9375 0.9116 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.4727 0.6673 1.044" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.0395 0.0395 0.124" rgba="0.2248 0.4674 0.836 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.0395 0.0395 0.124" rgba="0.2248 0.4674 0.836 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.3827 2.941 1.275" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.1535 0.0255 0.205" rgba="0.2836 0.5619 0.8242 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.1535 0.0255 0.205" rgba="0.2836 0.5619 0.8242 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.4727 1.3 1.0775" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.063 0.063 0.1575" rgba="0.2305 0.5213 0.3536 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.063 0.063 0.1575" rgba="0.2305 0.5213 0.3536 1"/>
    </body>
    <body name="ent22" mocap="true" pos="1.35 0.297 1.25" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.05 0.05 0.05" rgba="0.941 0.98 0.9592 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.05 0.05 0.05" rgba="0.941 0.98 0.9592 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.4727 1.9327 0.968" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.0965 0.058 0.048" rgba="0.5444 0.7777 0.8093 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.0965 0.058 0.048" rgba="0.5444 0.7777 0.8093 1"/>
    </body>
    <body name="ent24" mocap="true" pos="3.455 2.4907 0.5365" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0375 0.0375 0.1165" rgba="0.2377 0.5742 0.9793 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0375 0.0375 0.1165" rgba="0.2377 0.5742 0.9793 1"/>
    </body>
    <body name="ent25" mocap="true" pos="1.0103 0.099 1.2545" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.1085 0.065 0.0545" rgba="0.5638 0.7964 0.8962 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.1085 0.065 0.0545" rgba="0.5638 0.7964 0.8962 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.593 2.4907 0.477" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.057 0.057 0.057" rgba="0.98 0.9661 0.98 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.057 0.057 0.057" rgba="0.98 0.9661 0.98 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.5762 1.7097 0.2135" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.032 0.032 0.0635" rgba="0.98 0.9555 0.8052 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.032 0.032 0.0635" rgba="0.98 0.9555 0.8052 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.2587 2.2 0.367" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0725 0.0725 0.217" rgba="0.5206 0.1772 0.0836 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0725 0.0725 0.217" rgba="0.5206 0.1772 0.0836 1"/>
    </body>
    <body name="ent29" mocap="true" pos="1.6897 0.297 1.3315" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.042 0.042 0.1315" rgba="0.1249 0.5436 0.8349 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.042 0.042 0.1315" rgba="0.1249 0.5436 0.8349 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.5762 2.2 0.165" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0445 0.0295 0.015" rgba="0.9636 0.7596 0.769 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0445 0.0295 0.015" rgba="0.9636 0.7596 0.769 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.2587 1.7097 0.16" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.126 0.126 0.01" rgba="0.6002 0.3679 0.6396 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.126 0.126 0.01" rgba="0.6002 0.3679 0.6396 1"/>
    </body>
    <body name="ent32" mocap="true" pos="2.5 0.5603 0.8185" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.0465 0.0325 0.0185" rgba="0.98 0.9158 0.2581 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.0465 0.0325 0.0185" rgba="0.98 0.9158 0.2581 1"/>
    </body>
    <body name="ent33" mocap="true" pos="0.5762 2.6903 0.159" euler="0 0 -1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.1155 0.1155 0.009" rgba="0.5711 0.265 0.6378 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.1155 0.1155 0.009" rgba="0.5711 0.265 0.6378 1"/>
    </body>
    <body name="ent34" mocap="true" pos="3.593 2.6093 0.5505" euler="0 0 1.5708">
      <geom name="ent34_box" type="box" pos="0 0 -50" size="0.042 0.042 0.1305" rgba="0.152 0.4208 0.9479 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 0" size="0.042 0.042 0.1305" rgba="0.152 0.4208 0.9479 1"/>
    </body>
    <body name="ent35" mocap="true" pos="1.0103 0.297 1.253" euler="0 0 0">
      <geom name="ent35_box" type="box" pos="0 0 -50" size="0.053 0.053 0.053" rgba="0.9166 0.98 0.98 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 0" size="0.053 0.053 0.053" rgba="0.9166 0.98 0.98 1"/>
    </body>
    <body name="ent36" mocap="true" pos="3.455 2.6093 0.56" euler="0 0 1.5708">
      <geom name="ent36_box" type="box" pos="0 0 0" size="0.056 0.056 0.14" rgba="0.1485 0.5498 0.305 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 -50" size="0.056 0.056 0.14" rgba="0.1485 0.5498 0.305 1"/>
    </body>
    <body name="ent37" mocap="true" pos="1.35 0.099 1.251" euler="0 0 0">
      <geom name="ent37_box" type="box" pos="0 0 0" size="0.1015 0.061 0.051" rgba="0.5677 0.7015 0.8632 1"/>
      <geom name="ent37_ell" type="ellipsoid" pos="0 0 -50" size="0.1015 0.061 0.051" rgba="0.5677 0.7015 0.8632 1"/>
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
    <text name="lacma.seed" data="5"/>
    <text name="lacma.size" data="4 3"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent06" data="Shelf"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=5"/>
    <text name="lacma.ent16" data="SoapBar on=ent03 spot=3"/>
    <text name="lacma.ent17" data="Cloth on=ent03 spot=5"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent03 spot=4"/>
    <text name="lacma.ent19" data="SprayBottle on=ent03 spot=1"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=0"/>
    <text name="lacma.ent21" data="ScrubBrush on=ent03 spot=0"/>
    <text name="lacma.ent22" data="ToiletPaper on=ent06 spot=0"/>
    <text name="lacma.ent23" data="TissueBox on=ent03 spot=2"/>
    <text name="lacma.ent24" data="SprayBottle on=ent00 spot=0"/>
    <text name="lacma.ent25" data="TissueBox on=ent06 spot=4"/>
    <text name="lacma.ent26" data="ToiletPaper on=ent00 spot=2"/>
    <text name="lacma.ent27" data="Candle on=ent02 spot=2"/>
    <text name="lacma.ent28" data="Plunger on=ent02 spot=3"/>
    <text name="lacma.ent29" data="SprayBottle on=ent06 spot=2"/>
    <text name="lacma.ent30" data="SoapBar on=ent02 spot=0"/>
    <text name="lacma.ent31" data="Cloth on=ent02 spot=5"/>
    <text name="lacma.ent32" data="DishSponge on=ent01 spot=0"/>
    <text name="lacma.ent33" data="Cloth on=ent02 spot=1"/>
    <text name="lacma.ent34" data="SprayBottle on=ent00 spot=3"/>
    <text name="lacma.ent35" data="ToiletPaper on=ent06 spot=1"/>
    <text name="lacma.ent36" data="ScrubBrush on=ent00 spot=1"/>
    <text name="lacma.ent37" data="TissueBox on=ent06 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.25 1 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
