<mujoco model="kitchen_042">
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
    <light name="sun" directional="true" pos="3.375 2 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.375 2 0" size="0 0 0.05" rgba="0.6552 0.7099 0.6437 1"/>
    <geom name="wall_s" type="box" pos="3.375 -0.05 1.3" size="3.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.8878 0.7894 0.7812 1"/>
    <geom name="wall_n" type="box" pos="3.375 4.05 1.3" size="3.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.8878 0.7894 0.7812 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2 1.3" size="0.05 2 1.3" contype="0" conaffinity="1" rgba="0.8878 0.7894 0.7812 1"/>
    <geom name="wall_e" type="box" pos="6.8 2 1.3" size="0.05 2 1.3" contype="0" conaffinity="1" rgba="0.8878 0.7894 0.7812 1"/>
    <geom name="ceiling" type="box" pos="3.375 2 2.65" size="3.475 2.1 0.05" group="1" rgba="0.9322 0.8289 0.8203 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="1.85 3.679 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="0.817 0.321 0.44" rgba="0.7626 0.7792 0.7401 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="0.817 0.321 0.02" rgba="0.6101 0.6233 0.5921 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="0.817 0.321 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="6.451 2.8 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4335 0.299 0.4" rgba="0.883 0.883 0.8449 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.239 0.46" size="0.4335 0.06 0.46" rgba="0.7064 0.7064 0.6759 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4335 0.299 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.5 0.299 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.3855 0.299 0.45" rgba="0.2593 0.2265 0.2666 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.3555 0.269 0.01" rgba="0.2075 0.1812 0.2133 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.3855 0.299 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2.35 0.3085 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.0175 0.3085 0.44" rgba="0.7106 0.7294 0.6487 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.0175 0.3085 0.02" rgba="0.5685 0.5835 0.519 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.0175 0.3085 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="4.25 2.15 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.6335 0.4075 0.025" rgba="0.5254 0.4237 0.2583 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.3801 0.2445 0.355" rgba="0.4204 0.339 0.2067 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.6335 0.4075 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.196 1.75 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.196 0.196 0.26" rgba="0.2477 0.3293 0.3571 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1764 0.1764 0.015" rgba="0.1982 0.2634 0.2856 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.196 0.196 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="3.45 3.827 0" euler="0 0 3.1416">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.445 0.173 0.58" rgba="0.6445 0.5339 0.4867 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.445 0.173 0.02" rgba="0.5156 0.4271 0.3894 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.445 0.173 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="6.3835 1.8 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.3515 0.9" size="0.407 0.015 0.9" rgba="0.9121 0.896 0.9513 1"/>
      <geom name="ent10_left" type="box" pos="-0.392 0 0.9" size="0.015 0.3665 0.9" rgba="0.9121 0.896 0.9513 1"/>
      <geom name="ent10_right" type="box" pos="0.392 0 0.9" size="0.015 0.3665 0.9" rgba="0.9121 0.896 0.9513 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.377 0.3365 0.015" rgba="0.9121 0.896 0.9513 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.377 0.3365 0.015" rgba="0.9121 0.896 0.9513 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.407 0.3665 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.407 0.3665 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="44.2" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.407 0.015 0.9" size="0.407 0.015 0.9" rgba="0.7753 0.7616 0.8086 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="1.3535 3.7815 0.92" euler="0 0 3.1416">
      <geom name="ent11_back" type="box" pos="0 -0.2035 0.16" size="0.3005 0.015 0.16" rgba="0.1659 0.0874 0.2038 1"/>
      <geom name="ent11_left" type="box" pos="-0.2855 0 0.16" size="0.015 0.2185 0.16" rgba="0.1659 0.0874 0.2038 1"/>
      <geom name="ent11_right" type="box" pos="0.2855 0 0.16" size="0.015 0.2185 0.16" rgba="0.1659 0.0874 0.2038 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.2705 0.1885 0.015" rgba="0.1659 0.0874 0.2038 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2705 0.1885 0.015" rgba="0.1659 0.0874 0.2038 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.3005 0.2185 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.3005 0.2185 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="42.34" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.3005 0.015 0.16" size="0.3005 0.015 0.16" rgba="0.141 0.0743 0.1733 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="4.8 0.281 0" euler="0 0 0">
      <geom name="ent12_back" type="box" pos="0 -0.266 0.425" size="0.3375 0.015 0.425" rgba="0.5624 0.5287 0.4366 1"/>
      <geom name="ent12_left" type="box" pos="-0.3225 0 0.425" size="0.015 0.281 0.425" rgba="0.5624 0.5287 0.4366 1"/>
      <geom name="ent12_right" type="box" pos="0.3225 0 0.425" size="0.015 0.281 0.425" rgba="0.5624 0.5287 0.4366 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.3075 0.251 0.015" rgba="0.5624 0.5287 0.4366 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.3075 0.251 0.015" rgba="0.5624 0.5287 0.4366 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.3375 0.281 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.3375 0.281 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="42.93" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.3375 0.015 0.425" size="0.3375 0.015 0.425" rgba="0.4781 0.4494 0.3711 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="0.26 3.65 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.245 0.35" size="0.2865 0.015 0.35" rgba="0.4843 0.4511 0.3331 1"/>
      <geom name="ent13_left" type="box" pos="-0.2715 0 0.35" size="0.015 0.26 0.35" rgba="0.4843 0.4511 0.3331 1"/>
      <geom name="ent13_right" type="box" pos="0.2715 0 0.35" size="0.015 0.26 0.35" rgba="0.4843 0.4511 0.3331 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2565 0.23 0.015" rgba="0.4843 0.4511 0.3331 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2565 0.23 0.015" rgba="0.4843 0.4511 0.3331 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2865 0.26 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.275 0.35" size="0.2865 0.015 0.35" rgba="0.4117 0.3834 0.2832 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2265 0.23 0.015" rgba="0.339 0.3157 0.2332 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="6.2715 3.089 0.9425" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.038 0.095 0.1425" rgba="0.8168 0.6885 0.7339 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.038 0.095 0.1425" rgba="0.8168 0.6885 0.7339 1"/>
    </body>
    <body name="ent16" mocap="true" pos="6.2153 1.8 0.886" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.036 0.036 0.036" rgba="0.877 0.0235 0.1507 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.036 0.036 0.036" rgba="0.877 0.0235 0.1507 1"/>
    </body>
    <body name="ent17" mocap="true" pos="4.4537 2.5723 0.794" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.087 0.087 0.034" rgba="0.3203 0.455 0.8063 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.087 0.087 0.034" rgba="0.3203 0.455 0.8063 1"/>
    </body>
    <body name="ent18" mocap="true" pos="5.005 0.1555 0.0795" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.045 0.045 0.0495" rgba="0.831 0.9149 0.808 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.045 0.045 0.0495" rgba="0.831 0.9149 0.808 1"/>
    </body>
    <body name="ent19" mocap="true" pos="4.0463 2.5723 0.7705" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.161 0.0215 0.0105" rgba="0.7013 0.7459 0.7357 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.161 0.0215 0.0105" rgba="0.7013 0.7459 0.7357 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.1533 3.7405 1.2375" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.054 0.0375 0.0375" rgba="0.6371 0.4117 0.2023 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.054 0.0375 0.0375" rgba="0.6371 0.4117 0.2023 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.8588 0.3085 0.934" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.1175 0.1175 0.014" rgba="0.98 0.9197 0.98 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.1175 0.1175 0.014" rgba="0.98 0.9197 0.98 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.7467 3.7405 1.2295" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0245 0.0245 0.0295" rgba="0.9345 0.8403 0.8899 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0245 0.0245 0.0295" rgba="0.9345 0.8403 0.8899 1"/>
    </body>
    <body name="ent23" mocap="true" pos="4.0463 2.15 0.793" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0845 0.0845 0.033" rgba="0.2442 0.4236 0.8952 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0845 0.0845 0.033" rgba="0.2442 0.4236 0.8952 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.3947 3.5185 0.952" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.046 0.032 0.032" rgba="0.5261 0.4878 0.1799 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.046 0.032 0.032" rgba="0.5261 0.4878 0.1799 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.1804 0.3085 0.952" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.046 0.032 0.032" rgba="0.5237 0.4003 0.1785 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.046 0.032 0.032" rgba="0.5237 0.4003 0.1785 1"/>
    </body>
    <body name="ent26" mocap="true" pos="4.4537 1.7277 0.7705" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.091 0.0215 0.0105" rgba="0.7998 0.7788 0.8417 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.091 0.0215 0.0105" rgba="0.7998 0.7788 0.8417 1"/>
    </body>
    <body name="ent27" mocap="true" pos="1.5021 0.3085 0.9665" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.023 0.023 0.0465" rgba="0.0957 0.1595 0.051 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.023 0.023 0.0465" rgba="0.0957 0.1595 0.051 1"/>
    </body>
    <body name="ent28" mocap="true" pos="3.1979 0.3085 0.9295" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.14 0.0375 0.0095" rgba="0.1846 0.2209 0.2128 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.14 0.0375 0.0095" rgba="0.1846 0.2209 0.2128 1"/>
    </body>
    <body name="ent29" mocap="true" pos="6.5105 3.089 0.8185" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0465 0.0325 0.0185" rgba="0.9005 0.9217 0.2338 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0465 0.0325 0.0185" rgba="0.9005 0.9217 0.2338 1"/>
    </body>
    <body name="ent30" mocap="true" pos="4.0463 1.7277 0.8225" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.1305 0.0625 0.0625" rgba="0.8813 0.6395 0.284 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.1305 0.0625 0.0625" rgba="0.8813 0.6395 0.284 1"/>
    </body>
    <body name="ent31" mocap="true" pos="4.4537 2.15 0.806" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.023 0.023 0.046" rgba="0.98 0.9404 0.8806 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.023 0.023 0.046" rgba="0.98 0.9404 0.8806 1"/>
    </body>
    <body name="ent32" mocap="true" pos="2.3947 3.8395 0.929" euler="0 0 3.1416">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.1385 0.0185 0.009" rgba="0.7067 0.6987 0.7123 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.1385 0.0185 0.009" rgba="0.7067 0.6987 0.7123 1"/>
    </body>
    <body name="ent33" mocap="true" pos="3.45 3.9135 1.255" euler="0 0 3.1416">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.05 0.05 0.055" rgba="0.9498 0.9521 0.8712 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.05 0.05 0.055" rgba="0.9498 0.9521 0.8712 1"/>
    </body>
    <body name="ent34" mocap="true" pos="1.85 3.8395 0.935" euler="0 0 3.1416">
      <geom name="ent34_box" type="box" pos="0 0 -50" size="0.126 0.126 0.015" rgba="0.9128 0.98 0.98 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 0" size="0.126 0.126 0.015" rgba="0.9128 0.98 0.98 1"/>
    </body>
    <body name="ent35" mocap="true" pos="0.737 0.1645 1.0275" euler="0 0 0">
      <geom name="ent35_box" type="box" pos="0 0 -50" size="0.0975 0.078 0.1075" rgba="0.6337 0.5644 0.6934 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 0" size="0.0975 0.078 0.1075" rgba="0.6337 0.5644 0.6934 1"/>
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
    <text name="lacma.seed" data="42"/>
    <text name="lacma.size" data="6.75 4"/>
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
    <text name="lacma.ent15" data="Faucet on=ent01 spot=2"/>
    <text name="lacma.ent16" data="Apple on=ent10 spot=0"/>
    <text name="lacma.ent17" data="Bowl on=ent04 spot=5"/>
    <text name="lacma.ent18" data="Mug on=ent12 spot=5"/>
    <text name="lacma.ent19" data="Knife on=ent04 spot=2"/>
    <text name="lacma.ent20" data="Potato on=ent06 spot=2"/>
    <text name="lacma.ent21" data="Plate on=ent03 spot=3"/>
    <text name="lacma.ent22" data="Egg on=ent06 spot=1"/>
    <text name="lacma.ent23" data="Bowl on=ent04 spot=0"/>
    <text name="lacma.ent24" data="Potato on=ent00 spot=1"/>
    <text name="lacma.ent25" data="Potato on=ent03 spot=0"/>
    <text name="lacma.ent26" data="Spoon on=ent04 spot=4"/>
    <text name="lacma.ent27" data="PepperShaker on=ent03 spot=4"/>
    <text name="lacma.ent28" data="Spatula on=ent03 spot=5"/>
    <text name="lacma.ent29" data="DishSponge on=ent01 spot=5"/>
    <text name="lacma.ent30" data="Bread on=ent04 spot=1"/>
    <text name="lacma.ent31" data="SaltShaker on=ent04 spot=3"/>
    <text name="lacma.ent32" data="Knife on=ent00 spot=4"/>
    <text name="lacma.ent33" data="Mug on=ent06 spot=3"/>
    <text name="lacma.ent34" data="Plate on=ent00 spot=3"/>
    <text name="lacma.ent35" data="Kettle on=ent02 spot=5"/>
  </custom>
  <keyframe>
    <key name="start" qpos="3.5 1.25 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
