<mujoco model="kitchen_043">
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
    <light name="sun" directional="true" pos="2.375 2.375 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.375 2.375 0" size="0 0 0.05" rgba="0.7308 0.6759 0.5617 1"/>
    <geom name="wall_s" type="box" pos="2.375 -0.05 1.3" size="2.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.8414 0.7977 0.8574 1"/>
    <geom name="wall_n" type="box" pos="2.375 4.8 1.3" size="2.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.8414 0.7977 0.8574 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.375 1.3" size="0.05 2.375 1.3" contype="0" conaffinity="1" rgba="0.8414 0.7977 0.8574 1"/>
    <geom name="wall_e" type="box" pos="4.8 2.375 1.3" size="0.05 2.375 1.3" contype="0" conaffinity="1" rgba="0.8414 0.7977 0.8574 1"/>
    <geom name="ceiling" type="box" pos="2.375 2.375 2.65" size="2.475 2.475 0.05" group="1" rgba="0.8835 0.8376 0.9003 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="1.4 4.477 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="0.87 0.273 0.44" rgba="0.8271 0.811 0.7132 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="0.87 0.273 0.02" rgba="0.6617 0.6488 0.5706 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="0.87 0.273 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="4.437 1.45 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4545 0.313 0.4" rgba="0.8915 0.8791 0.9479 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.253 0.46" size="0.4545 0.06 0.46" rgba="0.7132 0.7033 0.7583 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4545 0.313 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="4.436 2.4 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.405 0.314 0.45" rgba="0.2256 0.2075 0.2388 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.375 0.284 0.01" rgba="0.1805 0.166 0.1911 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.405 0.314 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.3135 2.8 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.2765 0.3135 0.44" rgba="0.7723 0.8198 0.6613 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.2765 0.3135 0.02" rgba="0.6178 0.6559 0.529 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.2765 0.3135 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="1.95 2.35 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.6195 0.3985 0.025" rgba="0.5187 0.2966 0.2185 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.3717 0.2391 0.355" rgba="0.4149 0.2372 0.1748 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.6195 0.3985 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="4.05 0.1985 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1985 0.1985 0.26" rgba="0.3048 0.4227 0.2635 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1787 0.1787 0.015" rgba="0.2439 0.3382 0.2108 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1985 0.1985 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="2.55 0.1885 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.4855 0.1885 0.58" rgba="0.672 0.5231 0.4989 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.4855 0.1885 0.02" rgba="0.5376 0.4184 0.3991 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.4855 0.1885 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3.3 4.3525 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.3825 0.9" size="0.4415 0.015 0.9" rgba="0.9451 0.8725 0.8691 1"/>
      <geom name="ent10_left" type="box" pos="-0.4265 0 0.9" size="0.015 0.3975 0.9" rgba="0.9451 0.8725 0.8691 1"/>
      <geom name="ent10_right" type="box" pos="0.4265 0 0.9" size="0.015 0.3975 0.9" rgba="0.9451 0.8725 0.8691 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.4115 0.3675 0.015" rgba="0.9451 0.8725 0.8691 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.4115 0.3675 0.015" rgba="0.9451 0.8725 0.8691 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.4415 0.3975 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.4415 0.3975 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="44.9" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.4415 0.015 0.9" size="0.4415 0.015 0.9" rgba="0.8033 0.7416 0.7388 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="0.1905 1.8055 0.92" euler="0 0 -1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.1755 0.16" size="0.262 0.015 0.16" rgba="0.2149 0.2054 0.2399 1"/>
      <geom name="ent11_left" type="box" pos="-0.247 0 0.16" size="0.015 0.1905 0.16" rgba="0.2149 0.2054 0.2399 1"/>
      <geom name="ent11_right" type="box" pos="0.247 0 0.16" size="0.015 0.1905 0.16" rgba="0.2149 0.2054 0.2399 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.232 0.1605 0.015" rgba="0.2149 0.2054 0.2399 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.232 0.1605 0.015" rgba="0.2149 0.2054 0.2399 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.262 0.1905 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.262 0.1905 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.79" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.262 0.015 0.16" size="0.262 0.015 0.16" rgba="0.1826 0.1746 0.2039 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="0.9 0.266 0" euler="0 0 0">
      <geom name="ent12_back" type="box" pos="0 -0.251 0.425" size="0.3195 0.015 0.425" rgba="0.5923 0.5207 0.3435 1"/>
      <geom name="ent12_left" type="box" pos="-0.3045 0 0.425" size="0.015 0.266 0.425" rgba="0.5923 0.5207 0.3435 1"/>
      <geom name="ent12_right" type="box" pos="0.3045 0 0.425" size="0.015 0.266 0.425" rgba="0.5923 0.5207 0.3435 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.2895 0.236 0.015" rgba="0.5923 0.5207 0.3435 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.2895 0.236 0.015" rgba="0.5923 0.5207 0.3435 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.3195 0.266 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.3195 0.266 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="42.64" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.3195 0.015 0.425" size="0.3195 0.015 0.425" rgba="0.5035 0.4426 0.2919 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="4.491 4.15 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.244 0.35" size="0.285 0.015 0.35" rgba="0.5793 0.4994 0.2761 1"/>
      <geom name="ent13_left" type="box" pos="-0.27 0 0.35" size="0.015 0.259 0.35" rgba="0.5793 0.4994 0.2761 1"/>
      <geom name="ent13_right" type="box" pos="0.27 0 0.35" size="0.015 0.259 0.35" rgba="0.5793 0.4994 0.2761 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.255 0.229 0.015" rgba="0.5793 0.4994 0.2761 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.255 0.229 0.015" rgba="0.5793 0.4994 0.2761 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.285 0.259 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.274 0.35" size="0.285 0.015 0.35" rgba="0.4924 0.4245 0.2346 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.225 0.229 0.015" rgba="0.4055 0.3496 0.1932 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="0.255 1 0" euler="0 0 -1.5708">
      <geom name="ent14_back" type="box" pos="0 -0.24 0.35" size="0.2805 0.015 0.35" rgba="0.5905 0.4358 0.2572 1"/>
      <geom name="ent14_left" type="box" pos="-0.2655 0 0.35" size="0.015 0.255 0.35" rgba="0.5905 0.4358 0.2572 1"/>
      <geom name="ent14_right" type="box" pos="0.2655 0 0.35" size="0.015 0.255 0.35" rgba="0.5905 0.4358 0.2572 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.2505 0.225 0.015" rgba="0.5905 0.4358 0.2572 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.2505 0.225 0.015" rgba="0.5905 0.4358 0.2572 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.2805 0.255 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.27 0.35" size="0.2805 0.015 0.35" rgba="0.5019 0.3705 0.2186 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.2205 0.225 0.015" rgba="0.4133 0.3051 0.1801 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="4.5035 1.147 0.947" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.039 0.098 0.147" rgba="0.6885 0.7932 0.8585 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.039 0.098 0.147" rgba="0.6885 0.7932 0.8585 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.125 4.477 0.96" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.04 0.04 0.04" rgba="0.8192 0.0966 0.1346 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.04 0.04 0.04" rgba="0.8192 0.0966 0.1346 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.545 4.477 0.9565" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.0945 0.0945 0.0365" rgba="0.2536 0.5028 0.8953 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.0945 0.0945 0.0365" rgba="0.2536 0.5028 0.8953 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.9 0.148 0.086" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.051 0.051 0.056" rgba="0.9565 0.8519 0.8971 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.051 0.051 0.056" rgba="0.9565 0.8519 0.8971 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.2263 0.2828 1.2095" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.1435 0.019 0.0095" rgba="0.7389 0.6324 0.8254 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.1435 0.019 0.0095" rgba="0.7389 0.6324 0.8254 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.3135 2.5872 0.9575" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0535 0.0375 0.0375" rgba="0.6595 0.5125 0.2981 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0535 0.0375 0.0375" rgba="0.6595 0.5125 0.2981 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.1492 2.35 0.7755" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.1275 0.1275 0.0155" rgba="0.98 0.9215 0.9774 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.1275 0.1275 0.0155" rgba="0.98 0.9215 0.9774 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.0257 4.1687 0.8825" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.027 0.027 0.0325" rgba="0.98 0.9715 0.7747 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.027 0.027 0.0325" rgba="0.98 0.9715 0.7747 1"/>
    </body>
    <body name="ent23" mocap="true" pos="1.835 4.477 1.0195" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0905 0.0725 0.0995" rgba="0.6205 0.5222 0.6317 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0905 0.0725 0.0995" rgba="0.6205 0.5222 0.6317 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.1492 2.763 0.8135" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.027 0.027 0.0535" rgba="0.98 0.8738 0.9085 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.027 0.027 0.0535" rgba="0.98 0.8738 0.9085 1"/>
    </body>
    <body name="ent25" mocap="true" pos="3.5743 4.5363 0.8825" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.037 0.037 0.0325" rgba="0.8804 0.1596 0.1295 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.0325" rgba="0.8804 0.1596 0.1295 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.3135 3.8638 1.013" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.134 0.134 0.093" rgba="0.4798 0.5125 0.4982 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.134 0.134 0.093" rgba="0.4798 0.5125 0.4982 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.8737 0.2828 1.2335" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.086 0.086 0.0335" rgba="0.2289 0.5204 0.8389 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.086 0.086 0.0335" rgba="0.2289 0.5204 0.8389 1"/>
    </body>
    <body name="ent28" mocap="true" pos="1.7508 2.35 0.7875" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.023 0.023 0.0275" rgba="0.98 0.919 0.8087 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.023 0.023 0.0275" rgba="0.98 0.919 0.8087 1"/>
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
    <text name="lacma.seed" data="43"/>
    <text name="lacma.size" data="4.75 4.75"/>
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
    <text name="lacma.ent15" data="Faucet on=ent01 spot=4"/>
    <text name="lacma.ent16" data="Apple on=ent00 spot=4"/>
    <text name="lacma.ent17" data="Bowl on=ent00 spot=0"/>
    <text name="lacma.ent18" data="Mug on=ent12 spot=3"/>
    <text name="lacma.ent19" data="Knife on=ent06 spot=1"/>
    <text name="lacma.ent20" data="Potato on=ent03 spot=1"/>
    <text name="lacma.ent21" data="Plate on=ent04 spot=3"/>
    <text name="lacma.ent22" data="Egg on=ent10 spot=2"/>
    <text name="lacma.ent23" data="Kettle on=ent00 spot=2"/>
    <text name="lacma.ent24" data="SaltShaker on=ent04 spot=5"/>
    <text name="lacma.ent25" data="Tomato on=ent10 spot=4"/>
    <text name="lacma.ent26" data="Pot on=ent03 spot=4"/>
    <text name="lacma.ent27" data="Bowl on=ent06 spot=2"/>
    <text name="lacma.ent28" data="Egg on=ent04 spot=0"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.75 3.25 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
