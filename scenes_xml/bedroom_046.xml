<mujoco model="bedroom_046">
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
    <light name="sun" directional="true" pos="3 2.5 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3 2.5 0" size="0 0 0.05" rgba="0.6566 0.4982 0.3327 1"/>
    <geom name="wall_s" type="box" pos="3 -0.05 1.3" size="3.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8443 0.8607 0.8134 1"/>
    <geom name="wall_n" type="box" pos="3 5.05 1.3" size="3.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.8443 0.8607 0.8134 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.5 1.3" size="0.05 2.5 1.3" contype="0" conaffinity="1" rgba="0.8443 0.8607 0.8134 1"/>
    <geom name="wall_e" type="box" pos="6.05 2.5 1.3" size="0.05 2.5 1.3" contype="0" conaffinity="1" rgba="0.8443 0.8607 0.8134 1"/>
    <geom name="ceiling" type="box" pos="3 2.5 2.65" size="3.1 2.6 0.05" group="1" rgba="0.8865 0.9038 0.8541 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="4.15 3.892 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.8865 1.058 0.3" rgba="0.8484 0.8958 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -1.058 0.5" size="0.8865 0.05 0.5" rgba="0.6788 0.7166 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.8865 1.108 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="5.6865 1.4 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.6265 0.3135 0.025" rgba="0.4398 0.3438 0.331 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.3759 0.1881 0.35" rgba="0.3518 0.275 0.2648 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.6265 0.3135 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2 0.2475 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.5445 0.2475 0.43" rgba="0.43 0.3006 0.1366 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.5445 0.2475 0.02" rgba="0.344 0.2405 0.1093 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.5445 0.2475 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="5.7525 2.7 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2475 0.2475 0.025" rgba="0.6783 0.4796 0.3094 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1485 0.1485 0.275" rgba="0.5427 0.3837 0.2475 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2475 0.2475 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="5.8345 3.7 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.426 0.1655 0.58" rgba="0.7216 0.5716 0.3827 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.426 0.1655 0.02" rgba="0.5773 0.4572 0.3062 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.426 0.1655 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.1975 2.5 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1975 0.1975 0.26" rgba="0.3303 0.418 0.3668 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1778 0.1778 0.015" rgba="0.2643 0.3344 0.2935 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1975 0.1975 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.4 0.2155 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.575" size="0.2155 0.2155 0.025" rgba="0.5965 0.4626 0.2662 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.275" size="0.1293 0.1293 0.275" rgba="0.4772 0.3701 0.213 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.3" size="0.2155 0.2155 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="2.9 4.7555 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.2295 0.275" size="0.2445 0.015 0.275" rgba="0.3069 0.4133 0.3561 1"/>
      <geom name="ent10_left" type="box" pos="-0.2295 0 0.275" size="0.015 0.2445 0.275" rgba="0.3069 0.4133 0.3561 1"/>
      <geom name="ent10_right" type="box" pos="0.2295 0 0.275" size="0.015 0.2445 0.275" rgba="0.3069 0.4133 0.3561 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.535" size="0.2145 0.2145 0.015" rgba="0.3069 0.4133 0.3561 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2145 0.2145 0.015" rgba="0.3069 0.4133 0.3561 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.275" size="0.2445 0.2445 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2445 0.2445 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.56" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2445 0.015 0.275" size="0.2445 0.015 0.275" rgba="0.2609 0.3513 0.3027 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="0.2275 4.45 0" euler="0 0 -1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.2125 0.425" size="0.273 0.015 0.425" rgba="0.6465 0.4973 0.4364 1"/>
      <geom name="ent11_left" type="box" pos="-0.258 0 0.425" size="0.015 0.2275 0.425" rgba="0.6465 0.4973 0.4364 1"/>
      <geom name="ent11_right" type="box" pos="0.258 0 0.425" size="0.015 0.2275 0.425" rgba="0.6465 0.4973 0.4364 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.835" size="0.243 0.1975 0.015" rgba="0.6465 0.4973 0.4364 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.243 0.1975 0.015" rgba="0.6465 0.4973 0.4364 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.425" size="0.273 0.2275 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.273 0.2275 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.94" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.273 0.015 0.425" size="0.273 0.015 0.425" rgba="0.5495 0.4227 0.371 1" mass="1"/>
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
    <body name="ent13" pos="3.75 0.279 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.264 0.35" size="0.307 0.015 0.35" rgba="0.615 0.4947 0.3151 1"/>
      <geom name="ent13_left" type="box" pos="-0.292 0 0.35" size="0.015 0.279 0.35" rgba="0.615 0.4947 0.3151 1"/>
      <geom name="ent13_right" type="box" pos="0.292 0 0.35" size="0.015 0.279 0.35" rgba="0.615 0.4947 0.3151 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.277 0.249 0.015" rgba="0.615 0.4947 0.3151 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.277 0.249 0.015" rgba="0.615 0.4947 0.3151 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.307 0.279 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.294 0.35" size="0.307 0.015 0.35" rgba="0.5227 0.4205 0.2678 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.247 0.249 0.015" rgba="0.4305 0.3463 0.2206 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="2 0.3713 1.104" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.0995 0.0995 0.204" rgba="0.8743 0.7763 0.5888 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.0995 0.0995 0.204" rgba="0.8743 0.7763 0.5888 1"/>
    </body>
    <body name="ent16" mocap="true" pos="5.5298 1.4 0.7695" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.106 0.077 0.0195" rgba="0.6692 0.1587 0.2118 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.106 0.077 0.0195" rgba="0.6692 0.1587 0.2118 1"/>
    </body>
    <body name="ent17" mocap="true" pos="5.8432 1.8177 0.757" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0385 0.0725 0.007" rgba="0.023 0.0304 0.0909 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0385 0.0725 0.007" rgba="0.023 0.0304 0.0909 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.2923 0.0718 0.656" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.051 0.051 0.056" rgba="0.8221 0.9617 0.9056 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.051 0.051 0.056" rgba="0.8221 0.9617 0.9056 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.363 0.1237 0.952" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0625 0.0365 0.052" rgba="0.806 0.2487 0.1507 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0625 0.0365 0.052" rgba="0.806 0.2487 0.1507 1"/>
    </body>
    <body name="ent20" mocap="true" pos="5.8763 2.535 0.6045" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.077 0.0045 0.0045" rgba="0.98 0.7323 0.024 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.077 0.0045 0.0045" rgba="0.98 0.7323 0.024 1"/>
    </body>
    <body name="ent21" mocap="true" pos="5.9173 3.7 1.2055" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0655 0.0655 0.0055" rgba="0.8815 0.9109 0.8917 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0655 0.0655 0.0055" rgba="0.8815 0.9109 0.8917 1"/>
    </body>
    <body name="ent22" mocap="true" pos="5.9173 3.416 1.2505" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.101 0.0605 0.0505" rgba="0.571 0.7231 0.8588 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.101 0.0605 0.0505" rgba="0.571 0.7231 0.8588 1"/>
    </body>
    <body name="ent23" mocap="true" pos="5.7517 3.416 1.3165" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.056 0.056 0.1165" rgba="0.8208 0.7121 0.6596 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.056 0.056 0.1165" rgba="0.8208 0.7121 0.6596 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.5077 0.3592 0.651" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.046 0.046 0.051" rgba="0.8879 0.8699 0.8127 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.046 0.046 0.051" rgba="0.8879 0.8699 0.8127 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.2923 0.3592 0.608" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.027 0.027 0.008" rgba="0.6625 0.6251 0.2278 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.027 0.027 0.008" rgba="0.6625 0.6251 0.2278 1"/>
    </body>
    <body name="ent26" mocap="true" pos="4.5933 3.1367 0.6145" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.165 0.1165 0.0145" rgba="0.2976 0.3694 0.3864 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.165 0.1165 0.0145" rgba="0.2976 0.3694 0.3864 1"/>
    </body>
    <body name="ent27" mocap="true" pos="5.8763 2.865 0.606" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.0765 0.006 0.006" rgba="0.0306 0.1725 0.6306 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.0765 0.006 0.006" rgba="0.0306 0.1725 0.6306 1"/>
    </body>
    <body name="ent28" mocap="true" pos="5.5298 0.9823 0.757" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0235 0.0235 0.007" rgba="0.6773 0.5706 0.204 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0235 0.0235 0.007" rgba="0.6773 0.5706 0.204 1"/>
    </body>
    <body name="ent29" mocap="true" pos="5.5298 1.8177 0.7645" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.165 0.1165 0.0145" rgba="0.408 0.4165 0.3596 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.165 0.1165 0.0145" rgba="0.408 0.4165 0.3596 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.7067 3.842 0.66" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.224 0.1745 0.06" rgba="0.8416 0.7502 0.5485 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.224 0.1745 0.06" rgba="0.8416 0.7502 0.5485 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.5077 0.0718 0.6535" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.1065 0.064 0.0535" rgba="0.5976 0.8083 0.8999 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.1065 0.064 0.0535" rgba="0.5976 0.8083 0.8999 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.2923 0.2155 0.61" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.0345 0.02 0.01" rgba="0.8954 0.7491 0.2656 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.0345 0.02 0.01" rgba="0.8954 0.7491 0.2656 1"/>
    </body>
    <body name="ent33" mocap="true" pos="5.6287 2.865 0.6525" euler="0 0 1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.063 0.0365 0.0525" rgba="0.7957 0.2439 0.2313 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.063 0.0365 0.0525" rgba="0.7957 0.2439 0.2313 1"/>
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
    <text name="lacma.room_type" data="bedroom"/>
    <text name="lacma.seed" data="46"/>
    <text name="lacma.size" data="6 5"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="SideTable"/>
    <text name="lacma.ent10" data="Safe"/>
    <text name="lacma.ent11" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent02 spot=0"/>
    <text name="lacma.ent16" data="Book on=ent01 spot=0"/>
    <text name="lacma.ent17" data="CellPhone on=ent01 spot=5"/>
    <text name="lacma.ent18" data="Mug on=ent06 spot=4"/>
    <text name="lacma.ent19" data="AlarmClock on=ent02 spot=5"/>
    <text name="lacma.ent20" data="Pencil on=ent03 spot=4"/>
    <text name="lacma.ent21" data="CD on=ent04 spot=3"/>
    <text name="lacma.ent22" data="TissueBox on=ent04 spot=4"/>
    <text name="lacma.ent23" data="Statue on=ent04 spot=1"/>
    <text name="lacma.ent24" data="Mug on=ent06 spot=1"/>
    <text name="lacma.ent25" data="Watch on=ent06 spot=0"/>
    <text name="lacma.ent26" data="Laptop on=ent00 spot=0"/>
    <text name="lacma.ent27" data="Pen on=ent03 spot=5"/>
    <text name="lacma.ent28" data="Watch on=ent01 spot=1"/>
    <text name="lacma.ent29" data="Laptop on=ent01 spot=2"/>
    <text name="lacma.ent30" data="Pillow on=ent00 spot=3"/>
    <text name="lacma.ent31" data="TissueBox on=ent06 spot=5"/>
    <text name="lacma.ent32" data="KeyChain on=ent06 spot=2"/>
    <text name="lacma.ent33" data="AlarmClock on=ent03 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2 3.75 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
