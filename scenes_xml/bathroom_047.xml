<mujoco model="bathroom_047">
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
    <light name="sun" directional="true" pos="1.875 1.875 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.875 1.875 0" size="0 0 0.05" rgba="0.8161 0.8069 0.7801 1"/>
    <geom name="wall_s" type="box" pos="1.875 -0.05 1.3" size="1.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8524 0.8888 0.8013 1"/>
    <geom name="wall_n" type="box" pos="1.875 3.8 1.3" size="1.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8524 0.8888 0.8013 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.8524 0.8888 0.8013 1"/>
    <geom name="wall_e" type="box" pos="3.8 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.8524 0.8888 0.8013 1"/>
    <geom name="ceiling" type="box" pos="1.875 1.875 2.65" size="1.975 1.975 0.05" group="1" rgba="0.895 0.9332 0.8413 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.3075 2.35 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1188 0.2075 0.21" rgba="0.98 0.9643 0.894 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.2075 0.375" size="0.198 0.1 0.375" rgba="0.784 0.7715 0.7152 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.198 0.3075 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="3.4245 0.95 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4725 0.3255 0.4" rgba="0.7774 0.8421 0.9029 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2655 0.46" size="0.4725 0.06 0.46" rgba="0.6219 0.6737 0.7223 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4725 0.3255 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3.3765 2.3 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.7475 0.3735 0.075" rgba="0.9051 0.891 0.98 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.3235 0.275" size="0.7475 0.05 0.275" rgba="0.7241 0.7128 0.784 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.7475 0.3735 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2.65 3.482 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.687 0.268 0.44" rgba="0.7586 0.7677 0.7892 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.687 0.268 0.02" rgba="0.6069 0.6142 0.6314 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.687 0.268 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.1 0.191 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.191 0.191 0.26" rgba="0.2308 0.4095 0.2998 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1719 0.1719 0.015" rgba="0.1847 0.3276 0.2398 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.191 0.191 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="2.65 0.053 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 -0.033 0.85" size="0.177 0.02 0.25" rgba="0.6625 0.6561 0.7766 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.177 0.053 0.02" rgba="0.53 0.5249 0.6213 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.177 0.053 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.6 0.163 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.4195 0.163 0.58" rgba="0.5864 0.5875 0.3579 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.4195 0.163 0.02" rgba="0.4692 0.47 0.2863 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.4195 0.163 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.258 3.15 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.243 0.425" size="0.3095 0.015 0.425" rgba="0.6741 0.55 0.3929 1"/>
      <geom name="ent10_left" type="box" pos="-0.2945 0 0.425" size="0.015 0.258 0.425" rgba="0.6741 0.55 0.3929 1"/>
      <geom name="ent10_right" type="box" pos="0.2945 0 0.425" size="0.015 0.258 0.425" rgba="0.6741 0.55 0.3929 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2795 0.228 0.015" rgba="0.6741 0.55 0.3929 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2795 0.228 0.015" rgba="0.6741 0.55 0.3929 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.3095 0.258 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3095 0.258 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.48" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3095 0.015 0.425" size="0.3095 0.015 0.425" rgba="0.573 0.4675 0.334 1" mass="1"/>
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
    <body name="ent13" pos="1.7 0.2445 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.2295 0.35" size="0.269 0.015 0.35" rgba="0.5239 0.4882 0.3347 1"/>
      <geom name="ent13_left" type="box" pos="-0.254 0 0.35" size="0.015 0.2445 0.35" rgba="0.5239 0.4882 0.3347 1"/>
      <geom name="ent13_right" type="box" pos="0.254 0 0.35" size="0.015 0.2445 0.35" rgba="0.5239 0.4882 0.3347 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.239 0.2145 0.015" rgba="0.5239 0.4882 0.3347 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.239 0.2145 0.015" rgba="0.5239 0.4882 0.3347 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.269 0.2445 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2595 0.35" size="0.269 0.015 0.35" rgba="0.4453 0.415 0.2845 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.209 0.2145 0.015" rgba="0.3667 0.3417 0.2343 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="3.4973 0.635 0.954" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.041 0.1025 0.154" rgba="0.788 0.8246 0.7494 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.041 0.1025 0.154" rgba="0.788 0.8246 0.7494 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.65 3.348 0.935" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.045 0.03 0.015" rgba="0.9237 0.6402 0.785 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.045 0.03 0.015" rgba="0.9237 0.6402 0.785 1"/>
    </body>
    <body name="ent17" mocap="true" pos="3.108 3.616 0.93" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.1255 0.1255 0.01" rgba="0.517 0.3164 0.6634 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.1255 0.1255 0.01" rgba="0.517 0.3164 0.6634 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.192 3.348 0.975" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.055 0.055 0.055" rgba="0.98 0.9299 0.98 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.055 0.055 0.055" rgba="0.98 0.9299 0.98 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.4075 2.2906 0.557" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.044 0.044 0.137" rgba="0.1405 0.517 0.9717 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.044 0.044 0.137" rgba="0.1405 0.517 0.9717 1"/>
    </body>
    <body name="ent20" mocap="true" pos="2.6795 0.053 1.253" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.1375 0.023 0.183" rgba="0.2907 0.5437 0.8548 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.1375 0.023 0.183" rgba="0.2907 0.5437 0.8548 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.2317 1.265 0.821" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.052 0.0365 0.021" rgba="0.9653 0.787 0.1409 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.052 0.0365 0.021" rgba="0.9653 0.787 0.1409 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.4973 1.265 0.82" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.05 0.035 0.02" rgba="0.98 0.9215 0.2616 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.05 0.035 0.02" rgba="0.98 0.9215 0.2616 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.3203 0.2445 1.249" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.098 0.059 0.049" rgba="0.6783 0.7019 0.9232 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.098 0.059 0.049" rgba="0.6783 0.7019 0.9232 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.4075 2.4094 0.5515" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.042 0.042 0.1315" rgba="0.2359 0.5778 0.8774 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.042 0.042 0.1315" rgba="0.2359 0.5778 0.8774 1"/>
    </body>
    <body name="ent25" mocap="true" pos="3.4883 2.7983 0.215" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0325 0.0325 0.065" rgba="0.98 0.8461 0.7338 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0325 0.0325 0.065" rgba="0.98 0.8461 0.7338 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.5458 2.4094 0.5095" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.035 0.035 0.0895" rgba="0.37 0.7285 0.4183 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.035 0.035 0.0895" rgba="0.37 0.7285 0.4183 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.8797 0.0815 1.253" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.053 0.053 0.053" rgba="0.98 0.98 0.9053 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.053 0.053 0.053" rgba="0.98 0.98 0.9053 1"/>
    </body>
    <body name="ent28" mocap="true" pos="3.108 3.348 0.939" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.048 0.0335 0.019" rgba="0.9001 0.7907 0.2118 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.048 0.0335 0.019" rgba="0.9001 0.7907 0.2118 1"/>
    </body>
    <body name="ent29" mocap="true" pos="3.1647 2.3 0.1595" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.118 0.118 0.0095" rgba="0.5606 0.2563 0.6721 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.118 0.118 0.0095" rgba="0.5606 0.2563 0.6721 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.2692 2.2906 0.553" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.0425 0.0425 0.133" rgba="0.1764 0.5476 0.951 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.0425 0.0425 0.133" rgba="0.1764 0.5476 0.951 1"/>
    </body>
    <body name="ent31" mocap="true" pos="3.4883 1.8017 0.215" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.0325 0.0325 0.065" rgba="0.98 0.8655 0.6961 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.0325 0.0325 0.065" rgba="0.98 0.8655 0.6961 1"/>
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
    <text name="lacma.seed" data="47"/>
    <text name="lacma.size" data="3.75 3.75"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent06" data="Shelf"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=4"/>
    <text name="lacma.ent16" data="SoapBar on=ent03 spot=0"/>
    <text name="lacma.ent17" data="Cloth on=ent03 spot=4"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent03 spot=2"/>
    <text name="lacma.ent19" data="SprayBottle on=ent00 spot=3"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=1"/>
    <text name="lacma.ent21" data="DishSponge on=ent01 spot=2"/>
    <text name="lacma.ent22" data="DishSponge on=ent01 spot=5"/>
    <text name="lacma.ent23" data="TissueBox on=ent06 spot=1"/>
    <text name="lacma.ent24" data="SprayBottle on=ent00 spot=2"/>
    <text name="lacma.ent25" data="Candle on=ent02 spot=5"/>
    <text name="lacma.ent26" data="SoapBottle on=ent00 spot=0"/>
    <text name="lacma.ent27" data="ToiletPaper on=ent06 spot=5"/>
    <text name="lacma.ent28" data="DishSponge on=ent03 spot=1"/>
    <text name="lacma.ent29" data="Cloth on=ent02 spot=0"/>
    <text name="lacma.ent30" data="SprayBottle on=ent00 spot=5"/>
    <text name="lacma.ent31" data="Candle on=ent02 spot=4"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.25 2.75 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
