<mujoco model="bathroom_032">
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
    <light name="sun" directional="true" pos="1.875 1.5 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.875 1.5 0" size="0 0 0.05" rgba="0.8404 0.7601 0.8499 1"/>
    <geom name="wall_s" type="box" pos="1.875 -0.05 1.3" size="1.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8882 0.8694 0.7444 1"/>
    <geom name="wall_n" type="box" pos="1.875 3.05 1.3" size="1.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8882 0.8694 0.7444 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.5 1.3" size="0.05 1.5 1.3" contype="0" conaffinity="1" rgba="0.8882 0.8694 0.7444 1"/>
    <geom name="wall_e" type="box" pos="3.8 1.5 1.3" size="0.05 1.5 1.3" contype="0" conaffinity="1" rgba="0.8882 0.8694 0.7444 1"/>
    <geom name="ceiling" type="box" pos="1.875 1.5 2.65" size="1.975 1.6 0.05" group="1" rgba="0.9326 0.9129 0.7816 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.3075 0.4 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1188 0.2075 0.21" rgba="0.9458 0.9376 0.918 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.2075 0.375" size="0.198 0.1 0.375" rgba="0.7566 0.75 0.7344 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.198 0.3075 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="3.4625 0.5 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4175 0.2875 0.4" rgba="0.8109 0.8788 0.9454 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2275 0.46" size="0.4175 0.06 0.46" rgba="0.6487 0.7031 0.7563 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4175 0.2875 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.95 2.5575 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.885 0.4425 0.075" rgba="0.8902 0.9216 0.98 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.3925 0.275" size="0.885 0.05 0.275" rgba="0.7121 0.7373 0.784 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.885 0.4425 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2.1 0.308 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.638 0.308 0.44" rgba="0.8333 0.6831 0.6517 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.638 0.308 0.02" rgba="0.6666 0.5465 0.5213 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.638 0.308 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.55 2.8025 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1975 0.1975 0.26" rgba="0.3597 0.3565 0.3231 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1778 0.1778 0.015" rgba="0.2878 0.2852 0.2584 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1975 0.1975 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.0615 2.4 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 -0.0415 0.85" size="0.205 0.02 0.25" rgba="0.6701 0.7458 0.7016 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.205 0.0615 0.02" rgba="0.536 0.5966 0.5613 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.205 0.0615 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.2645 1.6 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.2495 0.425" size="0.3175 0.015 0.425" rgba="0.6407 0.5605 0.3829 1"/>
      <geom name="ent10_left" type="box" pos="-0.3025 0 0.425" size="0.015 0.2645 0.425" rgba="0.6407 0.5605 0.3829 1"/>
      <geom name="ent10_right" type="box" pos="0.3025 0 0.425" size="0.015 0.2645 0.425" rgba="0.6407 0.5605 0.3829 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2875 0.2345 0.015" rgba="0.6407 0.5605 0.3829 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2875 0.2345 0.015" rgba="0.6407 0.5605 0.3829 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.3175 0.2645 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3175 0.2645 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.6" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3175 0.015 0.425" size="0.3175 0.015 0.425" rgba="0.5446 0.4764 0.3255 1" mass="1"/>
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
    <body name="ent13" pos="3.526 1.6 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.209 0.35" size="0.246 0.015 0.35" rgba="0.486 0.3753 0.2406 1"/>
      <geom name="ent13_left" type="box" pos="-0.231 0 0.35" size="0.015 0.224 0.35" rgba="0.486 0.3753 0.2406 1"/>
      <geom name="ent13_right" type="box" pos="0.231 0 0.35" size="0.015 0.224 0.35" rgba="0.486 0.3753 0.2406 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.216 0.194 0.015" rgba="0.486 0.3753 0.2406 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.216 0.194 0.015" rgba="0.486 0.3753 0.2406 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.246 0.224 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.239 0.35" size="0.246 0.015 0.35" rgba="0.4131 0.319 0.2045 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.186 0.194 0.015" rgba="0.3402 0.2627 0.1684 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="3.5163 0.5 0.9385" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.037 0.0925 0.1385" rgba="0.67 0.7098 0.7569 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.037 0.0925 0.1385" rgba="0.67 0.7098 0.7569 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.5253 0.154 0.935" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.045 0.03 0.015" rgba="0.98 0.6368 0.7485 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.045 0.03 0.015" rgba="0.98 0.6368 0.7485 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.6747 0.154 0.9305" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.1335 0.1335 0.0105" rgba="0.479 0.2529 0.5527 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.1335 0.1335 0.0105" rgba="0.479 0.2529 0.5527 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.5253 0.462 0.9735" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.0535 0.0535 0.0535" rgba="0.98 0.9795 0.98 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.0535 0.0535 0.0535" rgba="0.98 0.9795 0.98 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.5458 0.4594 0.5365" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.0375 0.0375 0.1165" rgba="0.2076 0.5739 0.8675 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.0375 0.0375 0.1165" rgba="0.2076 0.5739 0.8675 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.0615 2.4342 1.2775" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.1555 0.026 0.2075" rgba="0.2309 0.5549 0.8413 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.1555 0.026 0.2075" rgba="0.2309 0.5549 0.8413 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.1 0.154 0.975" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.11 0.066 0.055" rgba="0.5743 0.7272 0.7887 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.11 0.066 0.055" rgba="0.5743 0.7272 0.7887 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.1 0.462 0.9695" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0495 0.0495 0.0495" rgba="0.98 0.9535 0.98 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0495 0.0495 0.0495" rgba="0.98 0.9535 0.98 1"/>
    </body>
    <body name="ent23" mocap="true" pos="1.6747 0.462 0.9715" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.103 0.062 0.0515" rgba="0.5673 0.7917 0.8031 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.103 0.062 0.0515" rgba="0.5673 0.7917 0.8031 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.2692 0.3406 0.566" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0585 0.0585 0.146" rgba="0.1571 0.6539 0.3218 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0585 0.0585 0.146" rgba="0.1571 0.6539 0.3218 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.4075 0.3406 0.5575" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.055 0.055 0.1375" rgba="0.1853 0.6761 0.2742 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.055 0.055 0.1375" rgba="0.1853 0.6761 0.2742 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.2692 0.4594 0.546" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0405 0.0405 0.126" rgba="0.2488 0.5052 0.8474 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0405 0.0405 0.126" rgba="0.2488 0.5052 0.8474 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.54 2.3112 0.2185" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.034 0.034 0.0685" rgba="0.98 0.965 0.7825 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.034 0.034 0.0685" rgba="0.98 0.965 0.7825 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.5458 0.3406 0.543" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0395 0.0395 0.123" rgba="0.2549 0.4513 0.9068 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0395 0.0395 0.123" rgba="0.2549 0.4513 0.9068 1"/>
    </body>
    <body name="ent29" mocap="true" pos="1.95 2.3112 0.16" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.1225 0.1225 0.01" rgba="0.5438 0.276 0.6689 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.1225 0.1225 0.01" rgba="0.5438 0.276 0.6689 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.4075 0.4594 0.4715" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.0515 0.0515 0.0515" rgba="0.957 0.9144 0.98 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.0515 0.0515 0.0515" rgba="0.957 0.9144 0.98 1"/>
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
    <text name="lacma.room_type" data="bathroom"/>
    <text name="lacma.seed" data="32"/>
    <text name="lacma.size" data="3.75 3"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=3"/>
    <text name="lacma.ent16" data="SoapBar on=ent03 spot=5"/>
    <text name="lacma.ent17" data="Cloth on=ent03 spot=4"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent03 spot=2"/>
    <text name="lacma.ent19" data="SprayBottle on=ent00 spot=0"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=0"/>
    <text name="lacma.ent21" data="TissueBox on=ent03 spot=3"/>
    <text name="lacma.ent22" data="ToiletPaper on=ent03 spot=0"/>
    <text name="lacma.ent23" data="TissueBox on=ent03 spot=1"/>
    <text name="lacma.ent24" data="ScrubBrush on=ent00 spot=5"/>
    <text name="lacma.ent25" data="ScrubBrush on=ent00 spot=3"/>
    <text name="lacma.ent26" data="SprayBottle on=ent00 spot=4"/>
    <text name="lacma.ent27" data="Candle on=ent02 spot=1"/>
    <text name="lacma.ent28" data="SprayBottle on=ent00 spot=1"/>
    <text name="lacma.ent29" data="Cloth on=ent02 spot=0"/>
    <text name="lacma.ent30" data="ToiletPaper on=ent00 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1 1.25 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
