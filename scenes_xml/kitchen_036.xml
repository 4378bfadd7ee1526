<mujoco model="kitchen_036">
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
    <light name="sun" directional="true" pos="2.875 2.5 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.875 2.5 0" size="0 0 0.05" rgba="0.6505 0.6873 0.6602 1"/>
    <geom name="wall_s" type="box" pos="2.875 -0.05 1.3" size="2.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8246 0.8855 0.7764 1"/>
    <geom name="wall_n" type="box" pos="2.875 5.05 1.3" size="2.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8246 0.8855 0.7764 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.5 1.3" size="0.05 2.5 1.3" contype="0" conaffinity="1" rgba="0.8246 0.8855 0.7764 1"/>
    <geom name="wall_e" type="box" pos="5.8 2.5 1.3" size="0.05 2.5 1.3" contype="0" conaffinity="1" rgba="0.8246 0.8855 0.7764 1"/>
    <geom name="ceiling" type="box" pos="2.875 2.5 2.65" size="2.975 2.6 0.05" group="1" rgba="0.8658 0.9297 0.8152 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="5.4725 3.25 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="1.0825 0.2775 0.44" rgba="0.797 0.7074 0.7465 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="1.0825 0.2775 0.02" rgba="0.6376 0.5659 0.5972 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="1.0825 0.2775 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.85 4.6495 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.5085 0.3505 0.4" rgba="0.8793 0.8438 0.8784 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2905 0.46" size="0.5085 0.06 0.46" rgba="0.7035 0.675 0.7027 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.5085 0.3505 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.65 0.3335 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.4305 0.3335 0.45" rgba="0.2564 0.1508 0.224 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.4005 0.3035 0.01" rgba="0.2051 0.1207 0.1792 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.4305 0.3335 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="3.85 0.289 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.0605 0.289 0.44" rgba="0.7448 0.8199 0.7248 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.0605 0.289 0.02" rgba="0.5958 0.6559 0.5798 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.0605 0.289 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.05 2.35 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.5995 0.385 0.025" rgba="0.5623 0.302 0.2117 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.3597 0.231 0.355" rgba="0.4498 0.2416 0.1694 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.5995 0.385 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="1.65 0.185 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.185 0.185 0.26" rgba="0.3268 0.3177 0.3405 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1665 0.1665 0.015" rgba="0.2615 0.2542 0.2724 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.185 0.185 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.385 1.65 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.37 0.9" size="0.428 0.015 0.9" rgba="0.9075 0.9191 0.98 1"/>
      <geom name="ent10_left" type="box" pos="-0.413 0 0.9" size="0.015 0.385 0.9" rgba="0.9075 0.9191 0.98 1"/>
      <geom name="ent10_right" type="box" pos="0.413 0 0.9" size="0.015 0.385 0.9" rgba="0.9075 0.9191 0.98 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.398 0.355 0.015" rgba="0.9075 0.9191 0.98 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.398 0.355 0.015" rgba="0.9075 0.9191 0.98 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.428 0.385 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.428 0.385 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="44.62" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.428 0.015 0.9" size="0.428 0.015 0.9" rgba="0.7713 0.7812 0.833 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="5.5725 4.0685 0.92" euler="0 0 1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.1625 0.16" size="0.244 0.015 0.16" rgba="0.1142 0.1974 0.103 1"/>
      <geom name="ent11_left" type="box" pos="-0.229 0 0.16" size="0.015 0.1775 0.16" rgba="0.1142 0.1974 0.103 1"/>
      <geom name="ent11_right" type="box" pos="0.229 0 0.16" size="0.015 0.1775 0.16" rgba="0.1142 0.1974 0.103 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.214 0.1475 0.015" rgba="0.1142 0.1974 0.103 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.214 0.1475 0.015" rgba="0.1142 0.1974 0.103 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.244 0.1775 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.244 0.1775 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.56" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.244 0.015 0.16" size="0.244 0.015 0.16" rgba="0.0971 0.1678 0.0876 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="0.2615 2.9 0" euler="0 0 -1.5708">
      <geom name="ent12_back" type="box" pos="0 -0.2465 0.425" size="0.3135 0.015 0.425" rgba="0.6849 0.5272 0.3215 1"/>
      <geom name="ent12_left" type="box" pos="-0.2985 0 0.425" size="0.015 0.2615 0.425" rgba="0.6849 0.5272 0.3215 1"/>
      <geom name="ent12_right" type="box" pos="0.2985 0 0.425" size="0.015 0.2615 0.425" rgba="0.6849 0.5272 0.3215 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.2835 0.2315 0.015" rgba="0.6849 0.5272 0.3215 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.2835 0.2315 0.015" rgba="0.6849 0.5272 0.3215 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.3135 0.2615 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.3135 0.2615 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="42.54" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.3135 0.015 0.425" size="0.3135 0.015 0.425" rgba="0.5821 0.4481 0.2733 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="3.3 4.734 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.251 0.35" size="0.293 0.015 0.35" rgba="0.6075 0.4126 0.2359 1"/>
      <geom name="ent13_left" type="box" pos="-0.278 0 0.35" size="0.015 0.266 0.35" rgba="0.6075 0.4126 0.2359 1"/>
      <geom name="ent13_right" type="box" pos="0.278 0 0.35" size="0.015 0.266 0.35" rgba="0.6075 0.4126 0.2359 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.263 0.236 0.015" rgba="0.6075 0.4126 0.2359 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.263 0.236 0.015" rgba="0.6075 0.4126 0.2359 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.293 0.266 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.281 0.35" size="0.293 0.015 0.35" rgba="0.5163 0.3507 0.2005 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.233 0.236 0.015" rgba="0.4252 0.2888 0.1651 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="5.48 1.35 0" euler="0 0 1.5708">
      <geom name="ent14_back" type="box" pos="0 -0.255 0.35" size="0.297 0.015 0.35" rgba="0.5079 0.4524 0.3774 1"/>
      <geom name="ent14_left" type="box" pos="-0.282 0 0.35" size="0.015 0.27 0.35" rgba="0.5079 0.4524 0.3774 1"/>
      <geom name="ent14_right" type="box" pos="0.282 0 0.35" size="0.015 0.27 0.35" rgba="0.5079 0.4524 0.3774 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.267 0.24 0.015" rgba="0.5079 0.4524 0.3774 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.267 0.24 0.015" rgba="0.5079 0.4524 0.3774 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.297 0.27 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.285 0.35" size="0.297 0.015 0.35" rgba="0.4317 0.3846 0.3208 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.237 0.24 0.015" rgba="0.3555 0.3167 0.2642 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="0.85 4.7347 0.947" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0395 0.098 0.147" rgba="0.7692 0.8098 0.8586 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0395 0.098 0.147" rgba="0.7692 0.8098 0.8586 1"/>
    </body>
    <body name="ent16" mocap="true" pos="5.4725 2.3479 0.958" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.038 0.038 0.038" rgba="0.7217 0.1063 0.0574 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.038 0.038 0.038" rgba="0.7217 0.1063 0.0574 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.3772 3.089 0.062" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.0825 0.0825 0.032" rgba="0.3758 0.447 0.7808 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.0825 0.0825 0.032" rgba="0.3758 0.447 0.7808 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.2425 2.7497 0.812" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0475 0.0475 0.052" rgba="0.8341 0.8434 0.9285 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0475 0.0475 0.052" rgba="0.8341 0.8434 0.9285 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.2425 1.9503 0.7705" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.155 0.0205 0.0105" rgba="0.7641 0.6764 0.8087 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.155 0.0205 0.0105" rgba="0.7641 0.6764 0.8087 1"/>
    </body>
    <body name="ent20" mocap="true" pos="5.4725 2.7088 0.954" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.049 0.034 0.034" rgba="0.5372 0.4231 0.2374 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.049 0.034 0.034" rgba="0.5372 0.4231 0.2374 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.3197 0.289 0.9345" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.1215 0.1215 0.0145" rgba="0.8975 0.8846 0.98 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.1215 0.1215 0.0145" rgba="0.8975 0.8846 0.98 1"/>
    </body>
    <body name="ent22" mocap="true" pos="1.8575 2.7497 0.788" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.023 0.023 0.028" rgba="0.98 0.98 0.9066 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.023 0.023 0.028" rgba="0.98 0.98 0.9066 1"/>
    </body>
    <body name="ent23" mocap="true" pos="4.0268 0.289 1.014" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0365 0.0365 0.094" rgba="0.4119 0.6708 0.439 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0365 0.0365 0.094" rgba="0.4119 0.6708 0.439 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.5625 1.9153 0.887" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.037 0.037 0.037" rgba="0.8719 0.1383 0.1401 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.037" rgba="0.8719 0.1383 0.1401 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.9662 0.289 0.93" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.089 0.015 0.01" rgba="0.799 0.7183 0.7874 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.089 0.015 0.01" rgba="0.799 0.7183 0.7874 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.6732 0.289 0.9525" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.037 0.037 0.0325" rgba="0.902 0.139 0.1305 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.0325" rgba="0.902 0.139 0.1305 1"/>
    </body>
    <body name="ent27" mocap="true" pos="4.3803 0.289 1.0015" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.1175 0.1175 0.0815" rgba="0.5608 0.4972 0.5368 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.1175 0.1175 0.0815" rgba="0.5608 0.4972 0.5368 1"/>
    </body>
    <body name="ent28" mocap="true" pos="5.4725 3.0696 0.9395" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0485 0.034 0.0195" rgba="0.8856 0.8131 0.1552 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0485 0.034 0.0195" rgba="0.8856 0.8131 0.1552 1"/>
    </body>
    <body name="ent29" mocap="true" pos="1.8575 2.35 0.767" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0955 0.0145 0.007" rgba="0.7872 0.8298 0.8787 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0955 0.0145 0.007" rgba="0.7872 0.8298 0.8787 1"/>
    </body>
    <body name="ent30" mocap="true" pos="4.7338 0.289 0.954" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.0875 0.0875 0.034" rgba="0.3159 0.4873 0.7935 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.0875 0.0875 0.034" rgba="0.3159 0.4873 0.7935 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.3772 2.9 0.096" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.044 0.044 0.066" rgba="0.6835 0.8282 0.98 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.044 0.044 0.066" rgba="0.6835 0.8282 0.98 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.2075 1.3847 0.9145" euler="0 0 -1.5708">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.0735 0.0735 0.0645" rgba="0.3844 0.7356 0.3576 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.0735 0.0735 0.0645" rgba="0.3844 0.7356 0.3576 1"/>
    </body>
    <body name="ent33" mocap="true" pos="1.8575 1.9503 0.7985" euler="0 0 1.5708">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.099 0.099 0.0385" rgba="0.3201 0.4671 0.7961 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.099 0.099 0.0385" rgba="0.3201 0.4671 0.7961 1"/>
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
    <text name="lacma.seed" data="36"/>
    <text name="lacma.size" data="5.75 5"/>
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
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=3"/>
    <text name="lacma.ent16" data="Apple on=ent00 spot=4"/>
    <text name="lacma.ent17" data="Bowl on=ent12 spot=1"/>
    <text name="lacma.ent18" data="Mug on=ent04 spot=5"/>
    <text name="lacma.ent19" data="Knife on=ent04 spot=4"/>
    <text name="lacma.ent20" data="Potato on=ent00 spot=2"/>
    <text name="lacma.ent21" data="Plate on=ent03 spot=2"/>
    <text name="lacma.ent22" data="Egg on=ent04 spot=2"/>
    <text name="lacma.ent23" data="SoapBottle on=ent03 spot=1"/>
    <text name="lacma.ent24" data="Apple on=ent10 spot=1"/>
    <text name="lacma.ent25" data="Fork on=ent03 spot=4"/>
    <text name="lacma.ent26" data="Tomato on=ent03 spot=0"/>
    <text name="lacma.ent27" data="Pot on=ent03 spot=3"/>
    <text name="lacma.ent28" data="DishSponge on=ent00 spot=0"/>
    <text name="lacma.ent29" data="ButterKnife on=ent04 spot=0"/>
    <text name="lacma.ent30" data="Bowl on=ent03 spot=5"/>
    <text name="lacma.ent31" data="Cup on=ent12 spot=0"/>
    <text name="lacma.ent32" data="Lettuce on=ent10 spot=5"/>
    <text name="lacma.ent33" data="Bowl on=ent04 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1 1 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
