<mujoco model="kitchen_032">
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
    <light name="sun" directional="true" pos="2.25 2.75 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.25 2.75 0" size="0 0 0.05" rgba="0.6532 0.7246 0.6279 1"/>
    <geom name="wall_s" type="box" pos="2.25 -0.05 1.3" size="2.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.8576 0.864 0.8495 1"/>
    <geom name="wall_n" type="box" pos="2.25 5.55 1.3" size="2.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.8576 0.864 0.8495 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.75 1.3" size="0.05 2.75 1.3" contype="0" conaffinity="1" rgba="0.8576 0.864 0.8495 1"/>
    <geom name="wall_e" type="box" pos="4.55 2.75 1.3" size="0.05 2.75 1.3" contype="0" conaffinity="1" rgba="0.8576 0.864 0.8495 1"/>
    <geom name="ceiling" type="box" pos="2.25 2.75 2.65" size="2.35 2.85 0.05" group="1" rgba="0.9004 0.9072 0.892 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="4.2165 4.1 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="0.8625 0.2835 0.44" rgba="0.7719 0.6881 0.7982 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="0.8625 0.2835 0.02" rgba="0.6175 0.5505 0.6385 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="0.8625 0.2835 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="1.5 5.16 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4935 0.34 0.4" rgba="0.9235 0.8325 0.8712 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.28 0.46" size="0.4935 0.06 0.46" rgba="0.7388 0.666 0.697 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4935 0.34 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.4 0.3525 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.4545 0.3525 0.45" rgba="0.2349 0.1911 0.1615 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.4245 0.3225 0.01" rgba="0.188 0.1528 0.1292 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.4545 0.3525 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="4.1665 1.6 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.0435 0.3335 0.44" rgba="0.8409 0.7958 0.6778 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.0435 0.3335 0.02" rgba="0.6727 0.6366 0.5423 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.0435 0.3335 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="1.5 3.1 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.734 0.472 0.025" rgba="0.533 0.3456 0.2053 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.4404 0.2832 0.355" rgba="0.4264 0.2765 0.1643 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.734 0.472 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.1795 4.05 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1795 0.1795 0.26" rgba="0.3535 0.3982 0.2309 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1615 0.1615 0.015" rgba="0.2828 0.3185 0.1847 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1795 0.1795 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.8 0.1645 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.423 0.1645 0.58" rgba="0.5732 0.479 0.3867 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.423 0.1645 0.02" rgba="0.4586 0.3832 0.3093 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.423 0.1645 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.3795 1.2 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.3645 0.9" size="0.4215 0.015 0.9" rgba="0.8687 0.8725 0.9365 1"/>
      <geom name="ent10_left" type="box" pos="-0.4065 0 0.9" size="0.015 0.3795 0.9" rgba="0.8687 0.8725 0.9365 1"/>
      <geom name="ent10_right" type="box" pos="0.4065 0 0.9" size="0.015 0.3795 0.9" rgba="0.8687 0.8725 0.9365 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.3915 0.3495 0.015" rgba="0.8687 0.8725 0.9365 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.3915 0.3495 0.015" rgba="0.8687 0.8725 0.9365 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.4215 0.3795 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.4215 0.3795 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="44.49" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.4215 0.015 0.9" size="0.4215 0.015 0.9" rgba="0.7384 0.7416 0.796 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="4.28 2.321 0.92" euler="0 0 1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.205 0.16" size="0.3025 0.015 0.16" rgba="0.1205 0.207 0.102 1"/>
      <geom name="ent11_left" type="box" pos="-0.2875 0 0.16" size="0.015 0.22 0.16" rgba="0.1205 0.207 0.102 1"/>
      <geom name="ent11_right" type="box" pos="0.2875 0 0.16" size="0.015 0.22 0.16" rgba="0.1205 0.207 0.102 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.2725 0.19 0.015" rgba="0.1205 0.207 0.102 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2725 0.19 0.015" rgba="0.1205 0.207 0.102 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.3025 0.22 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.3025 0.22 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="42.37" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.3025 0.015 0.16" size="0.3025 0.015 0.16" rgba="0.1024 0.1759 0.0867 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="3 5.2755 0" euler="0 0 3.1416">
      <geom name="ent12_back" type="box" pos="0 -0.2095 0.425" size="0.2695 0.015 0.425" rgba="0.5994 0.573 0.3323 1"/>
      <geom name="ent12_left" type="box" pos="-0.2545 0 0.425" size="0.015 0.2245 0.425" rgba="0.5994 0.573 0.3323 1"/>
      <geom name="ent12_right" type="box" pos="0.2545 0 0.425" size="0.015 0.2245 0.425" rgba="0.5994 0.573 0.3323 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.2395 0.1945 0.015" rgba="0.5994 0.573 0.3323 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.2395 0.1945 0.015" rgba="0.5994 0.573 0.3323 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.2695 0.2245 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.2695 0.2245 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="41.89" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.2695 0.015 0.425" size="0.2695 0.015 0.425" rgba="0.5095 0.487 0.2825 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="0.2265 2.65 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2115 0.35" size="0.249 0.015 0.35" rgba="0.4955 0.4001 0.2851 1"/>
      <geom name="ent13_left" type="box" pos="-0.234 0 0.35" size="0.015 0.2265 0.35" rgba="0.4955 0.4001 0.2851 1"/>
      <geom name="ent13_right" type="box" pos="0.234 0 0.35" size="0.015 0.2265 0.35" rgba="0.4955 0.4001 0.2851 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.219 0.1965 0.015" rgba="0.4955 0.4001 0.2851 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.219 0.1965 0.015" rgba="0.4955 0.4001 0.2851 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.249 0.2265 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2415 0.35" size="0.249 0.015 0.35" rgba="0.4212 0.3401 0.2424 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.189 0.1965 0.015" rgba="0.3469 0.2801 0.1996 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="0.231 3.35 0" euler="0 0 -1.5708">
      <geom name="ent14_back" type="box" pos="0 -0.216 0.35" size="0.254 0.015 0.35" rgba="0.6245 0.4223 0.2948 1"/>
      <geom name="ent14_left" type="box" pos="-0.239 0 0.35" size="0.015 0.231 0.35" rgba="0.6245 0.4223 0.2948 1"/>
      <geom name="ent14_right" type="box" pos="0.239 0 0.35" size="0.015 0.231 0.35" rgba="0.6245 0.4223 0.2948 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.224 0.201 0.015" rgba="0.6245 0.4223 0.2948 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.224 0.201 0.015" rgba="0.6245 0.4223 0.2948 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.254 0.231 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.246 0.35" size="0.254 0.015 0.35" rgba="0.5308 0.3589 0.2506 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.194 0.201 0.015" rgba="0.4371 0.2956 0.2063 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="1.171 5.24 0.9375" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0365 0.0915 0.1375" rgba="0.8119 0.8276 0.7824 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0365 0.0915 0.1375" rgba="0.8119 0.8276 0.7824 1"/>
    </body>
    <body name="ent16" mocap="true" pos="4.2165 3.3813 0.956" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.036 0.036 0.036" rgba="0.7479 0.0682 0.1416 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.036 0.036 0.036" rgba="0.7479 0.0682 0.1416 1"/>
    </body>
    <body name="ent17" mocap="true" pos="4.1665 0.7304 0.9575" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.0965 0.0965 0.0375" rgba="0.2487 0.4587 0.9104 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.0965 0.0965 0.0375" rgba="0.2487 0.4587 0.9104 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.082 0.0823 1.253" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.048 0.048 0.053" rgba="0.9636 0.9722 0.8148 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.048 0.048 0.053" rgba="0.9636 0.9722 0.8148 1"/>
    </body>
    <body name="ent19" mocap="true" pos="4.1665 1.7739 0.9305" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.1585 0.021 0.0105" rgba="0.6841 0.6529 0.8059 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.1585 0.021 0.0105" rgba="0.6841 0.6529 0.8059 1"/>
    </body>
    <body name="ent20" mocap="true" pos="1.264 3.1 0.798" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0545 0.038 0.038" rgba="0.6317 0.3748 0.3194 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0545 0.038 0.038" rgba="0.6317 0.3748 0.3194 1"/>
    </body>
    <body name="ent21" mocap="true" pos="4.2165 3.6687 0.936" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.135 0.135 0.016" rgba="0.9578 0.9135 0.8809 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.135 0.135 0.016" rgba="0.9578 0.9135 0.8809 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.5543 0.939 0.8795" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0245 0.0245 0.0295" rgba="0.9384 0.8793 0.8368 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0245 0.0245 0.0295" rgba="0.9384 0.8793 0.8368 1"/>
    </body>
    <body name="ent23" mocap="true" pos="1.264 2.6107 0.7705" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.1585 0.021 0.0105" rgba="0.6711 0.624 0.698 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.1585 0.021 0.0105" rgba="0.6711 0.624 0.698 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.736 3.5893 0.77" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.147 0.0195 0.01" rgba="0.7122 0.6379 0.7916 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.147 0.0195 0.01" rgba="0.7122 0.6379 0.7916 1"/>
    </body>
    <body name="ent25" mocap="true" pos="4.1665 1.4261 0.948" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.141 0.0375 0.028" rgba="0.2218 0.3429 0.3722 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.141 0.0375 0.028" rgba="0.2218 0.3429 0.3722 1"/>
    </body>
    <body name="ent26" mocap="true" pos="4.2165 4.2437 0.953" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.047 0.033 0.033" rgba="0.6607 0.5274 0.2862 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.047 0.033 0.033" rgba="0.6607 0.5274 0.2862 1"/>
    </body>
    <body name="ent27" mocap="true" pos="3 5.1783 0.062" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.082 0.082 0.032" rgba="0.3686 0.5476 0.7823 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.082 0.082 0.032" rgba="0.3686 0.5476 0.7823 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.2047 0.939 0.923" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0835 0.0835 0.073" rgba="0.4489 0.6983 0.2772 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0835 0.0835 0.073" rgba="0.4489 0.6983 0.2772 1"/>
    </body>
    <body name="ent29" mocap="true" pos="3.1597 5.3727 0.0805" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.046 0.046 0.0505" rgba="0.9544 0.9165 0.8043 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.046 0.046 0.0505" rgba="0.9544 0.9165 0.8043 1"/>
    </body>
    <body name="ent30" mocap="true" pos="2.117 0.5137 1.003" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.12 0.12 0.083" rgba="0.4254 0.5637 0.5268 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.12 0.12 0.083" rgba="0.4254 0.5637 0.5268 1"/>
    </body>
    <body name="ent31" mocap="true" pos="1.736 3.1 0.7945" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.089 0.089 0.0345" rgba="0.2832 0.4267 0.7984 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.089 0.089 0.0345" rgba="0.2832 0.4267 0.7984 1"/>
    </body>
    <body name="ent32" mocap="true" pos="3 5.3727 0.0865" euler="0 0 3.1416">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.0375 0.0375 0.0565" rgba="0.7777 0.9269 0.9459 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.0375 0.0375 0.0565" rgba="0.7777 0.9269 0.9459 1"/>
    </body>
    <body name="ent33" mocap="true" pos="0.5543 1.461 0.919" euler="0 0 -1.5708">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.0785 0.0785 0.069" rgba="0.455 0.7086 0.2203 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.0785 0.0785 0.069" rgba="0.455 0.7086 0.2203 1"/>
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
    <text name="lacma.seed" data="32"/>
    <text name="lacma.size" data="4.5 5.5"/>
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
    <text name="lacma.ent15" data="Faucet on=ent01 spot=5"/>
    <text name="lacma.ent16" data="Apple on=ent00 spot=4"/>
    <text name="lacma.ent17" data="Bowl on=ent03 spot=4"/>
    <text name="lacma.ent18" data="Mug on=ent06 spot=5"/>
    <text name="lacma.ent19" data="Knife on=ent03 spot=1"/>
    <text name="lacma.ent20" data="Potato on=ent04 spot=0"/>
    <text name="lacma.ent21" data="Plate on=ent00 spot=2"/>
    <text name="lacma.ent22" data="Egg on=ent10 spot=2"/>
    <text name="lacma.ent23" data="Knife on=ent04 spot=1"/>
    <text name="lacma.ent24" data="Knife on=ent04 spot=5"/>
    <text name="lacma.ent25" data="Ladle on=ent03 spot=0"/>
    <text name="lacma.ent26" data="Potato on=ent00 spot=1"/>
    <text name="lacma.ent27" data="Bowl on=ent12 spot=0"/>
    <text name="lacma.ent28" data="Lettuce on=ent10 spot=5"/>
    <text name="lacma.ent29" data="Mug on=ent12 spot=4"/>
    <text name="lacma.ent30" data="Pot on=ent02 spot=1"/>
    <text name="lacma.ent31" data="Bowl on=ent04 spot=3"/>
    <text name="lacma.ent32" data="Cup on=ent12 spot=3"/>
    <text name="lacma.ent33" data="Lettuce on=ent10 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="0.75 3 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
