<mujoco model="kitchen_012">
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
    <light name="sun" directional="true" pos="3 2.625 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3 2.625 0" size="0 0 0.05" rgba="0.6742 0.6907 0.6166 1"/>
    <geom name="wall_s" type="box" pos="3 -0.05 1.3" size="3.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8043 0.8057 0.8122 1"/>
    <geom name="wall_n" type="box" pos="3 5.3 1.3" size="3.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8043 0.8057 0.8122 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.625 1.3" size="0.05 2.625 1.3" contype="0" conaffinity="1" rgba="0.8043 0.8057 0.8122 1"/>
    <geom name="wall_e" type="box" pos="6.05 2.625 1.3" size="0.05 2.625 1.3" contype="0" conaffinity="1" rgba="0.8043 0.8057 0.8122 1"/>
    <geom name="ceiling" type="box" pos="3 2.625 2.65" size="3.1 2.725 0.05" group="1" rgba="0.8446 0.846 0.8529 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="1.3 4.9835 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="1.057 0.2665 0.44" rgba="0.7073 0.8216 0.7605 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="1.057 0.2665 0.02" rgba="0.5658 0.6573 0.6084 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="1.057 0.2665 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="1.8 0.351 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.5095 0.351 0.4" rgba="0.9181 0.8152 0.9466 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.291 0.46" size="0.5095 0.06 0.46" rgba="0.7345 0.6522 0.7573 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.5095 0.351 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3.55 0.3075 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.397 0.3075 0.45" rgba="0.1833 0.2353 0.1479 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.367 0.2775 0.01" rgba="0.1467 0.1882 0.1183 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.397 0.3075 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="3.7 4.916 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.6565 0.334 0.44" rgba="0.8366 0.7706 0.7186 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.6565 0.334 0.02" rgba="0.6692 0.6165 0.5749 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.6565 0.334 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.2 2.9 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.718 0.4615 0.025" rgba="0.5257 0.3995 0.1498 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.4308 0.2769 0.355" rgba="0.4206 0.3196 0.1198 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.718 0.4615 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.1975 1 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1975 0.1975 0.26" rgba="0.295 0.3639 0.232 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1778 0.1778 0.015" rgba="0.236 0.2911 0.1856 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1975 0.1975 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="5.25 5.069 0" euler="0 0 3.1416">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.4655 0.181 0.58" rgba="0.6332 0.5468 0.3976 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.4655 0.181 0.02" rgba="0.5065 0.4374 0.3181 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.4655 0.181 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="5.5935 2.9 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.3915 0.9" size="0.4515 0.015 0.9" rgba="0.9632 0.8957 0.9438 1"/>
      <geom name="ent10_left" type="box" pos="-0.4365 0 0.9" size="0.015 0.4065 0.9" rgba="0.9632 0.8957 0.9438 1"/>
      <geom name="ent10_right" type="box" pos="0.4365 0 0.9" size="0.015 0.4065 0.9" rgba="0.9632 0.8957 0.9438 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.4215 0.3765 0.015" rgba="0.9632 0.8957 0.9438 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.4215 0.3765 0.015" rgba="0.9632 0.8957 0.9438 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.4515 0.4065 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.4515 0.4065 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="45.11" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.4515 0.015 0.9" size="0.4515 0.015 0.9" rgba="0.8187 0.7614 0.8022 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="3.323 5.0615 0.92" euler="0 0 3.1416">
      <geom name="ent11_back" type="box" pos="0 -0.1735 0.16" size="0.2595 0.015 0.16" rgba="0.153 0.201 0.1635 1"/>
      <geom name="ent11_left" type="box" pos="-0.2445 0 0.16" size="0.015 0.1885 0.16" rgba="0.153 0.201 0.1635 1"/>
      <geom name="ent11_right" type="box" pos="0.2445 0 0.16" size="0.015 0.1885 0.16" rgba="0.153 0.201 0.1635 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.2295 0.1585 0.015" rgba="0.153 0.201 0.1635 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2295 0.1585 0.015" rgba="0.153 0.201 0.1635 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.2595 0.1885 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2595 0.1885 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.76" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2595 0.015 0.16" size="0.2595 0.015 0.16" rgba="0.13 0.1709 0.139 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="5.7715 2.1 0" euler="0 0 1.5708">
      <geom name="ent12_back" type="box" pos="0 -0.2135 0.425" size="0.2745 0.015 0.425" rgba="0.6198 0.5751 0.2859 1"/>
      <geom name="ent12_left" type="box" pos="-0.2595 0 0.425" size="0.015 0.2285 0.425" rgba="0.6198 0.5751 0.2859 1"/>
      <geom name="ent12_right" type="box" pos="0.2595 0 0.425" size="0.015 0.2285 0.425" rgba="0.6198 0.5751 0.2859 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.2445 0.1985 0.015" rgba="0.6198 0.5751 0.2859 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.2445 0.1985 0.015" rgba="0.6198 0.5751 0.2859 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.2745 0.2285 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.2745 0.2285 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="41.96" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.2745 0.015 0.425" size="0.2745 0.015 0.425" rgba="0.5269 0.4888 0.243 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="0.261 3 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.246 0.35" size="0.2875 0.015 0.35" rgba="0.4725 0.3948 0.2331 1"/>
      <geom name="ent13_left" type="box" pos="-0.2725 0 0.35" size="0.015 0.261 0.35" rgba="0.4725 0.3948 0.2331 1"/>
      <geom name="ent13_right" type="box" pos="0.2725 0 0.35" size="0.015 0.261 0.35" rgba="0.4725 0.3948 0.2331 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2575 0.231 0.015" rgba="0.4725 0.3948 0.2331 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2575 0.231 0.015" rgba="0.4725 0.3948 0.2331 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2875 0.261 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.276 0.35" size="0.2875 0.015 0.35" rgba="0.4016 0.3356 0.1981 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2275 0.231 0.015" rgba="0.3307 0.2764 0.1632 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="1.4603 0.5565 0.962" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.043 0.108 0.162" rgba="0.7825 0.7317 0.8411 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.043 0.108 0.162" rgba="0.7825 0.7317 0.8411 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.7 4.749 0.96" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.04 0.04 0.04" rgba="0.7324 0.048 0.1143 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.04 0.04 0.04" rgba="0.7324 0.048 0.1143 1"/>
    </body>
    <body name="ent17" mocap="true" pos="3.6787 3.1307 0.798" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.0975 0.0975 0.038" rgba="0.2292 0.5441 0.7754 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.0975 0.0975 0.038" rgba="0.2292 0.5441 0.7754 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.7715 4.9835 0.973" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.048 0.048 0.053" rgba="0.9213 0.9332 0.7759 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.048 0.048 0.053" rgba="0.9213 0.9332 0.7759 1"/>
    </body>
    <body name="ent19" mocap="true" pos="5.25 5.1595 1.2105" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.154 0.0205 0.0105" rgba="0.7301 0.6781 0.7669 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.154 0.0205 0.0105" rgba="0.7301 0.6781 0.7669 1"/>
    </body>
    <body name="ent20" mocap="true" pos="4.1377 4.749 0.9535" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.048 0.0335 0.0335" rgba="0.5458 0.4347 0.183 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.048 0.0335 0.0335" rgba="0.5458 0.4347 0.183 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.2 2.6693 0.7765" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.1365 0.1365 0.0165" rgba="0.9295 0.8871 0.9019 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.1365 0.1365 0.0165" rgba="0.9295 0.8871 0.9019 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.7 5.083 0.9475" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.023 0.023 0.0275" rgba="0.9134 0.98 0.867 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.023 0.023 0.0275" rgba="0.9134 0.98 0.867 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.6787 2.6693 0.7705" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.1585 0.021 0.0105" rgba="0.6376 0.6769 0.7932 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.1585 0.021 0.0105" rgba="0.6376 0.6769 0.7932 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.8285 4.9835 0.928" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.1085 0.016 0.008" rgba="0.7372 0.722 0.846 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.1085 0.016 0.008" rgba="0.7372 0.722 0.846 1"/>
    </body>
    <body name="ent25" mocap="true" pos="5.7818 2.9 0.882" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0265 0.0265 0.032" rgba="0.98 0.9649 0.869 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0265 0.0265 0.032" rgba="0.98 0.9649 0.869 1"/>
    </body>
    <body name="ent26" mocap="true" pos="4.1377 5.083 0.929" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.077 0.018 0.009" rgba="0.78 0.7241 0.7756 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.077 0.018 0.009" rgba="0.78 0.7241 0.7756 1"/>
    </body>
    <body name="ent27" mocap="true" pos="5.5603 4.9785 1.2095" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.0795 0.0185 0.0095" rgba="0.7133 0.7636 0.7233 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.0795 0.0185 0.0095" rgba="0.7133 0.7636 0.7233 1"/>
    </body>
    <body name="ent28" mocap="true" pos="5.7818 3.181 0.918" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0775 0.0775 0.068" rgba="0.4628 0.7418 0.221 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0775 0.0775 0.068" rgba="0.4628 0.7418 0.221 1"/>
    </body>
    <body name="ent29" mocap="true" pos="1.1238 4.9835 0.954" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.087 0.087 0.034" rgba="0.28 0.4427 0.8901 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.087 0.087 0.034" rgba="0.28 0.4427 0.8901 1"/>
    </body>
    <body name="ent30" mocap="true" pos="5.5603 5.1595 1.2565" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.118 0.0565 0.0565" rgba="0.8847 0.6123 0.316 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.118 0.0565 0.0565" rgba="0.8847 0.6123 0.316 1"/>
    </body>
    <body name="ent31" mocap="true" pos="5.4052 2.9 0.877" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.0225 0.0225 0.027" rgba="0.9278 0.8568 0.9121 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.0225 0.0225 0.027" rgba="0.9278 0.8568 0.9121 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.4192 4.9835 0.93" euler="0 0 3.1416">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.1495 0.04 0.01" rgba="0.1981 0.2497 0.2496 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.1495 0.04 0.01" rgba="0.1981 0.2497 0.2496 1"/>
    </body>
    <body name="ent33" mocap="true" pos="4.9397 5.1595 1.2095" euler="0 0 3.1416">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.14 0.0375 0.0095" rgba="0.2754 0.1287 0.2461 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.14 0.0375 0.0095" rgba="0.2754 0.1287 0.2461 1"/>
    </body>
    <body name="ent34" mocap="true" pos="2.1397 0.5565 0.8205" euler="0 0 0">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.0515 0.036 0.0205" rgba="0.98 0.8907 0.2582 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.0515 0.036 0.0205" rgba="0.98 0.8907 0.2582 1"/>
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
    <text name="lacma.seed" data="12"/>
    <text name="lacma.size" data="6 5.25"/>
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
    <text name="lacma.ent15" data="Faucet on=ent01 spot=1"/>
    <text name="lacma.ent16" data="Apple on=ent03 spot=0"/>
    <text name="lacma.ent17" data="Bowl on=ent04 spot=2"/>
    <text name="lacma.ent18" data="Mug on=ent00 spot=3"/>
    <text name="lacma.ent19" data="Knife on=ent06 spot=3"/>
    <text name="lacma.ent20" data="Potato on=ent03 spot=1"/>
    <text name="lacma.ent21" data="Plate on=ent04 spot=3"/>
    <text name="lacma.ent22" data="Egg on=ent03 spot=3"/>
    <text name="lacma.ent23" data="Knife on=ent04 spot=5"/>
    <text name="lacma.ent24" data="ButterKnife on=ent00 spot=2"/>
    <text name="lacma.ent25" data="Egg on=ent10 spot=3"/>
    <text name="lacma.ent26" data="Spoon on=ent03 spot=4"/>
    <text name="lacma.ent27" data="Spoon on=ent06 spot=1"/>
    <text name="lacma.ent28" data="Lettuce on=ent10 spot=5"/>
    <text name="lacma.ent29" data="Bowl on=ent00 spot=1"/>
    <text name="lacma.ent30" data="Bread on=ent06 spot=4"/>
    <text name="lacma.ent31" data="Egg on=ent10 spot=0"/>
    <text name="lacma.ent32" data="Spatula on=ent00 spot=5"/>
    <text name="lacma.ent33" data="Spatula on=ent06 spot=5"/>
    <text name="lacma.ent34" data="DishSponge on=ent01 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="0.5 2.25 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
