<mujoco model="bathroom_049">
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
    <light name="sun" directional="true" pos="1.5 1.875 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.5 1.875 0" size="0 0 0.05" rgba="0.8584 0.7726 0.7668 1"/>
    <geom name="wall_s" type="box" pos="1.5 -0.05 1.3" size="1.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8366 0.8533 0.7661 1"/>
    <geom name="wall_n" type="box" pos="1.5 3.8 1.3" size="1.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8366 0.8533 0.7661 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.8366 0.8533 0.7661 1"/>
    <geom name="wall_e" type="box" pos="3.05 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.8366 0.8533 0.7661 1"/>
    <geom name="ceiling" type="box" pos="1.5 1.875 2.65" size="1.6 1.975 0.05" group="1" rgba="0.8784 0.8959 0.8044 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.6045 1.05 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1527 0.2955 0.21" rgba="0.98 0.8933 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.2955 0.375" size="0.2545 0.1 0.375" rgba="0.784 0.7146 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.2545 0.3955 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="2.656 2.85 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4995 0.344 0.4" rgba="0.8705 0.878 0.9019 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.284 0.46" size="0.4995 0.06 0.46" rgba="0.6964 0.7024 0.7215 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4995 0.344 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.1 3.334 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.832 0.416 0.075" rgba="0.8917 0.98 0.9026 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.366 0.275" size="0.832 0.05 0.275" rgba="0.7133 0.784 0.7221 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.832 0.416 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.2885 1.15 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.6805 0.2885 0.44" rgba="0.7603 0.7124 0.7414 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.6805 0.2885 0.02" rgba="0.6082 0.5699 0.5931 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.6805 0.2885 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.4 0.161 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.161 0.161 0.26" rgba="0.3054 0.3759 0.2604 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1449 0.1449 0.015" rgba="0.2443 0.3007 0.2083 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.161 0.161 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="2.9315 1.7 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 -0.0485 0.85" size="0.228 0.02 0.25" rgba="0.7364 0.6214 0.7078 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.228 0.0685 0.02" rgba="0.5891 0.4971 0.5662 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.228 0.0685 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.215 2.5 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.2 0.425" size="0.2585 0.015 0.425" rgba="0.6616 0.5249 0.4075 1"/>
      <geom name="ent10_left" type="box" pos="-0.2435 0 0.425" size="0.015 0.215 0.425" rgba="0.6616 0.5249 0.4075 1"/>
      <geom name="ent10_right" type="box" pos="0.2435 0 0.425" size="0.015 0.215 0.425" rgba="0.6616 0.5249 0.4075 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2285 0.185 0.015" rgba="0.6616 0.5249 0.4075 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2285 0.185 0.015" rgba="0.6616 0.5249 0.4075 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.2585 0.215 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2585 0.215 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.74" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2585 0.015 0.425" size="0.2585 0.015 0.425" rgba="0.5624 0.4461 0.3464 1" mass="1"/>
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
    <body name="ent13" pos="1.05 0.254 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.239 0.35" size="0.279 0.015 0.35" rgba="0.5053 0.3608 0.3391 1"/>
      <geom name="ent13_left" type="box" pos="-0.264 0 0.35" size="0.015 0.254 0.35" rgba="0.5053 0.3608 0.3391 1"/>
      <geom name="ent13_right" type="box" pos="0.264 0 0.35" size="0.015 0.254 0.35" rgba="0.5053 0.3608 0.3391 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.249 0.224 0.015" rgba="0.5053 0.3608 0.3391 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.249 0.224 0.015" rgba="0.5053 0.3608 0.3391 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.279 0.254 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.269 0.35" size="0.279 0.015 0.35" rgba="0.4295 0.3067 0.2883 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.219 0.224 0.015" rgba="0.3537 0.2525 0.2374 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="2.738 3.183 0.946" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.039 0.0975 0.146" rgba="0.7752 0.7118 0.7761 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.039 0.0975 0.146" rgba="0.7752 0.7118 0.7761 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.7015 0.9736 0.4335" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.041 0.0275 0.0135" rgba="0.922 0.7321 0.8253 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.041 0.0275 0.0135" rgba="0.922 0.7321 0.8253 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.1 3.101 0.16" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.126 0.126 0.01" rgba="0.6103 0.3304 0.5439 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.126 0.126 0.01" rgba="0.6103 0.3304 0.5439 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.7015 1.1264 0.475" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.055 0.055 0.055" rgba="0.98 0.9782 0.9668 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.055 0.055 0.055" rgba="0.98 0.9782 0.9668 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.3075 0.9736 0.5475" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.041 0.041 0.1275" rgba="0.1576 0.4968 0.8649 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.041 0.041 0.1275" rgba="0.1576 0.4968 0.8649 1"/>
    </body>
    <body name="ent20" mocap="true" pos="2.9315 1.738 1.2695" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.1495 0.025 0.1995" rgba="0.2803 0.5538 0.8388 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.1495 0.025 0.1995" rgba="0.2803 0.5538 0.8388 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.738 2.85 0.819" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.047 0.033 0.019" rgba="0.9661 0.8109 0.2227 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.047 0.033 0.019" rgba="0.9661 0.8109 0.2227 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.3075 1.1264 0.4355" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.047 0.0315 0.0155" rgba="0.98 0.7657 0.758 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.047 0.0315 0.0155" rgba="0.98 0.7657 0.758 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.4328 1.6037 0.9695" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.0995 0.0595 0.0495" rgba="0.5662 0.8142 0.8366 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.0995 0.0595 0.0495" rgba="0.5662 0.8142 0.8366 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.1442 1.6037 1.049" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0415 0.0415 0.129" rgba="0.1854 0.4942 0.9751 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0415 0.0415 0.129" rgba="0.1854 0.4942 0.9751 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.1442 1.15 0.941" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0525 0.0365 0.021" rgba="0.9477 0.8457 0.1626 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0525 0.0365 0.021" rgba="0.9477 0.8457 0.1626 1"/>
    </body>
    <body name="ent26" mocap="true" pos="2.454 3.183 0.8165" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.0495 0.033 0.0165" rgba="0.98 0.7116 0.7499 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.0495 0.033 0.0165" rgba="0.98 0.7116 0.7499 1"/>
    </body>
    <body name="ent27" mocap="true" pos="1.6547 3.467 0.392" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0805 0.0805 0.242" rgba="0.5243 0.1551 0.1471 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0805 0.0805 0.242" rgba="0.5243 0.1551 0.1471 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.1442 0.6963 0.9395" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0485 0.034 0.0195" rgba="0.8836 0.8351 0.1987 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0485 0.034 0.0195" rgba="0.8836 0.8351 0.1987 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2.5045 0.9736 0.5365" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.0375 0.0375 0.1165" rgba="0.2765 0.5469 0.8437 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.0375 0.0375 0.1165" rgba="0.2765 0.5469 0.8437 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.5453 3.467 0.381" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.077 0.077 0.231" rgba="0.4513 0.2597 0.1361 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.077 0.077 0.231" rgba="0.4513 0.2597 0.1361 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.4328 1.15 0.9405" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.0505 0.0355 0.0205" rgba="0.9655 0.8553 0.2362 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.0505 0.0355 0.0205" rgba="0.9655 0.8553 0.2362 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.4328 0.6963 1.048" euler="0 0 -1.5708">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.041 0.041 0.128" rgba="0.1216 0.5039 0.9532 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.041 0.041 0.128" rgba="0.1216 0.5039 0.9532 1"/>
    </body>
    <body name="ent33" mocap="true" pos="1.6547 3.101 0.2135" euler="0 0 3.1416">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.0315 0.0315 0.0635" rgba="0.881 0.9083 0.7483 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.0315 0.0315 0.0635" rgba="0.881 0.9083 0.7483 1"/>
    </body>
    <body name="ent34" mocap="true" pos="0.5453 3.101 0.1595" euler="0 0 3.1416">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.1175 0.1175 0.0095" rgba="0.473 0.2734 0.5438 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.1175 0.1175 0.0095" rgba="0.473 0.2734 0.5438 1"/>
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
    <text name="lacma.room_type" data="bathroom"/>
    <text name="lacma.seed" data="49"/>
    <text name="lacma.size" data="3 3.75"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=5"/>
    <text name="lacma.ent16" data="SoapBar on=ent00 spot=4"/>
    <text name="lacma.ent17" data="Cloth on=ent02 spot=0"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent00 spot=5"/>
    <text name="lacma.ent19" data="SprayBottle on=ent00 spot=0"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=1"/>
    <text name="lacma.ent21" data="DishSponge on=ent01 spot=3"/>
    <text name="lacma.ent22" data="SoapBar on=ent00 spot=1"/>
    <text name="lacma.ent23" data="TissueBox on=ent03 spot=1"/>
    <text name="lacma.ent24" data="SprayBottle on=ent03 spot=4"/>
    <text name="lacma.ent25" data="DishSponge on=ent03 spot=3"/>
    <text name="lacma.ent26" data="SoapBar on=ent01 spot=2"/>
    <text name="lacma.ent27" data="Plunger on=ent02 spot=4"/>
    <text name="lacma.ent28" data="DishSponge on=ent03 spot=5"/>
    <text name="lacma.ent29" data="SprayBottle on=ent00 spot=2"/>
    <text name="lacma.ent30" data="Plunger on=ent02 spot=5"/>
    <text name="lacma.ent31" data="DishSponge on=ent03 spot=0"/>
    <text name="lacma.ent32" data="SprayBottle on=ent03 spot=2"/>
    <text name="lacma.ent33" data="Candle on=ent02 spot=1"/>
    <text name="lacma.ent34" data="Cloth on=ent02 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2 1.75 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
