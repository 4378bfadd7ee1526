<mujoco model="kitchen_006">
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
    <light name="sun" directional="true" pos="2.25 3.125 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.25 3.125 0" size="0 0 0.05" rgba="0.643 0.6504 0.5898 1"/>
    <geom name="wall_s" type="box" pos="2.25 -0.05 1.3" size="2.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.8968 0.8869 0.8576 1"/>
    <geom name="wall_n" type="box" pos="2.25 6.3 1.3" size="2.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.8968 0.8869 0.8576 1"/>
    <geom name="wall_w" type="box" pos="-0.05 3.125 1.3" size="0.05 3.125 1.3" contype="0" conaffinity="1" rgba="0.8968 0.8869 0.8576 1"/>
    <geom name="wall_e" type="box" pos="4.55 3.125 1.3" size="0.05 3.125 1.3" contype="0" conaffinity="1" rgba="0.8968 0.8869 0.8576 1"/>
    <geom name="ceiling" type="box" pos="2.25 3.125 2.65" size="2.35 3.225 0.05" group="1" rgba="0.9417 0.9313 0.9005 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="4.1885 4.05 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="0.675 0.3115 0.44" rgba="0.7195 0.6846 0.6639 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="0.675 0.3115 0.02" rgba="0.5756 0.5477 0.5311 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="0.675 0.3115 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.335 2.6 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.486 0.335 0.4" rgba="0.8538 0.925 0.8716 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.275 0.46" size="0.486 0.06 0.46" rgba="0.683 0.74 0.6973 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.486 0.335 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="4.207 2.05 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.378 0.293 0.45" rgba="0.1832 0.1587 0.169 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.348 0.263 0.01" rgba="0.1466 0.127 0.1352 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.378 0.293 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2.75 0.3385 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.829 0.3385 0.44" rgba="0.7918 0.7686 0.7711 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.829 0.3385 0.02" rgba="0.6335 0.6149 0.6168 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.829 0.3385 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.4 3.05 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.734 0.472 0.025" rgba="0.6237 0.304 0.1321 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.4404 0.2832 0.355" rgba="0.4989 0.2432 0.1057 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.734 0.472 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="4.1 0.1835 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1835 0.1835 0.26" rgba="0.2567 0.3064 0.3276 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1651 0.1651 0.015" rgba="0.2054 0.2451 0.2621 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1835 0.1835 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.3725 4.45 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.3575 0.9" size="0.414 0.015 0.9" rgba="0.8301 0.8381 0.9261 1"/>
      <geom name="ent10_left" type="box" pos="-0.399 0 0.9" size="0.015 0.3725 0.9" rgba="0.8301 0.8381 0.9261 1"/>
      <geom name="ent10_right" type="box" pos="0.399 0 0.9" size="0.015 0.3725 0.9" rgba="0.8301 0.8381 0.9261 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.384 0.3425 0.015" rgba="0.8301 0.8381 0.9261 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.384 0.3425 0.015" rgba="0.8301 0.8381 0.9261 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.414 0.3725 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.414 0.3725 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="44.34" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.414 0.015 0.9" size="0.414 0.015 0.9" rgba="0.7055 0.7124 0.7872 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="3.311 0.1805 0.92" euler="0 0 0">
      <geom name="ent11_back" type="box" pos="0 -0.1655 0.16" size="0.248 0.015 0.16" rgba="0.0879 0.1599 0.1774 1"/>
      <geom name="ent11_left" type="box" pos="-0.233 0 0.16" size="0.015 0.1805 0.16" rgba="0.0879 0.1599 0.1774 1"/>
      <geom name="ent11_right" type="box" pos="0.233 0 0.16" size="0.015 0.1805 0.16" rgba="0.0879 0.1599 0.1774 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.218 0.1505 0.015" rgba="0.0879 0.1599 0.1774 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.218 0.1505 0.015" rgba="0.0879 0.1599 0.1774 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.248 0.1805 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.248 0.1805 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.61" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.248 0.015 0.16" size="0.248 0.015 0.16" rgba="0.0747 0.1359 0.1508 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="1 6.022 0" euler="0 0 3.1416">
      <geom name="ent12_back" type="box" pos="0 -0.213 0.425" size="0.2735 0.015 0.425" rgba="0.5489 0.4878 0.3761 1"/>
      <geom name="ent12_left" type="box" pos="-0.2585 0 0.425" size="0.015 0.228 0.425" rgba="0.5489 0.4878 0.3761 1"/>
      <geom name="ent12_right" type="box" pos="0.2585 0 0.425" size="0.015 0.228 0.425" rgba="0.5489 0.4878 0.3761 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.2435 0.198 0.015" rgba="0.5489 0.4878 0.3761 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.2435 0.198 0.015" rgba="0.5489 0.4878 0.3761 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.2735 0.228 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.2735 0.228 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="41.95" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.2735 0.015 0.425" size="0.2735 0.015 0.425" rgba="0.4666 0.4146 0.3197 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="2.7 5.972 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.263 0.35" size="0.306 0.015 0.35" rgba="0.6077 0.3807 0.3753 1"/>
      <geom name="ent13_left" type="box" pos="-0.291 0 0.35" size="0.015 0.278 0.35" rgba="0.6077 0.3807 0.3753 1"/>
      <geom name="ent13_right" type="box" pos="0.291 0 0.35" size="0.015 0.278 0.35" rgba="0.6077 0.3807 0.3753 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.276 0.248 0.015" rgba="0.6077 0.3807 0.3753 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.276 0.248 0.015" rgba="0.6077 0.3807 0.3753 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.306 0.278 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.293 0.35" size="0.306 0.015 0.35" rgba="0.5165 0.3236 0.319 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.246 0.248 0.015" rgba="0.4254 0.2665 0.2627 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="0.45 0.2155 0" euler="0 0 0">
      <geom name="ent14_back" type="box" pos="0 -0.2005 0.35" size="0.237 0.015 0.35" rgba="0.5188 0.482 0.3199 1"/>
      <geom name="ent14_left" type="box" pos="-0.222 0 0.35" size="0.015 0.2155 0.35" rgba="0.5188 0.482 0.3199 1"/>
      <geom name="ent14_right" type="box" pos="0.222 0 0.35" size="0.015 0.2155 0.35" rgba="0.5188 0.482 0.3199 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.207 0.1855 0.015" rgba="0.5188 0.482 0.3199 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.207 0.1855 0.015" rgba="0.5188 0.482 0.3199 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.237 0.2155 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.2305 0.35" size="0.237 0.015 0.35" rgba="0.441 0.4097 0.2719 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.177 0.1855 0.015" rgba="0.3631 0.3374 0.2239 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="0.5325 2.924 0.965" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.044 0.11 0.165" rgba="0.7798 0.7264 0.8488 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.044 0.11 0.165" rgba="0.7798 0.7264 0.8488 1"/>
    </body>
    <body name="ent16" mocap="true" pos="4.3443 3.6 0.9565" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.0365 0.0365 0.0365" rgba="0.7911 0.1719 0.1539 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.0365 0.0365 0.0365" rgba="0.7911 0.1719 0.1539 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.1973 0.1693 0.9535" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.0855 0.0855 0.0335" rgba="0.2641 0.5698 0.9221 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.0855 0.0855 0.0335" rgba="0.2641 0.5698 0.9221 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.164 3.5393 0.817" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.052 0.052 0.057" rgba="0.9629 0.9741 0.7816 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.052 0.052 0.057" rgba="0.9629 0.9741 0.7816 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.75 0.5077 0.9295" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.145 0.0195 0.0095" rgba="0.6317 0.6639 0.8193 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.145 0.0195 0.0095" rgba="0.6317 0.6639 0.8193 1"/>
    </body>
    <body name="ent20" mocap="true" pos="4.3443 4.5 0.956" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0515 0.036 0.036" rgba="0.5274 0.4021 0.325 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0515 0.036 0.036" rgba="0.5274 0.4021 0.325 1"/>
    </body>
    <body name="ent21" mocap="true" pos="4.0327 4.05 0.936" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.134 0.134 0.016" rgba="0.894 0.94 0.9153 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.134 0.134 0.016" rgba="0.894 0.94 0.9153 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.5438 4.706 0.8805" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0255 0.0255 0.0305" rgba="0.98 0.98 0.8374 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0255 0.0255 0.0305" rgba="0.98 0.98 0.8374 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.164 3.05 0.807" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0235 0.0235 0.047" rgba="0.98 0.973 0.9638 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0235 0.0235 0.047" rgba="0.98 0.973 0.9638 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.2012 4.706 0.9945" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0385 0.0385 0.1445" rgba="0.2108 0.3314 0.2453 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0385 0.0385 0.1445" rgba="0.2108 0.3314 0.2453 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.636 3.5393 0.811" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0255 0.0255 0.051" rgba="0.98 0.8762 0.98 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0255 0.0255 0.051" rgba="0.98 0.8762 0.98 1"/>
    </body>
    <body name="ent26" mocap="true" pos="4.0327 4.5 0.9635" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0435 0.0435 0.0435" rgba="0.7861 0.0535 0.0611 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0435 0.0435 0.0435" rgba="0.7861 0.0535 0.0611 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.2575 2.276 0.8195" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.0485 0.034 0.0195" rgba="0.9482 0.789 0.1234 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.0485 0.034 0.0195" rgba="0.9482 0.789 0.1234 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.75 0.1693 1.009" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.1285 0.1285 0.089" rgba="0.5752 0.5673 0.5909 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.1285 0.1285 0.089" rgba="0.5752 0.5673 0.5909 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.2012 4.45 0.926" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.087 0.087 0.076" rgba="0.4521 0.8154 0.27 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.087 0.087 0.076" rgba="0.4521 0.8154 0.27 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.5438 4.45 0.986" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.0365 0.0365 0.136" rgba="0.2228 0.3373 0.2026 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.0365 0.0365 0.136" rgba="0.2228 0.3373 0.2026 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.2012 4.194 0.9975" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.0395 0.0395 0.1475" rgba="0.1529 0.4344 0.203 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.0395 0.0395 0.1475" rgba="0.1529 0.4344 0.203 1"/>
    </body>
    <body name="ent32" mocap="true" pos="2.1973 0.5077 0.9735" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.027 0.027 0.0535" rgba="0.871 0.9502 0.98 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.027 0.027 0.0535" rgba="0.871 0.9502 0.98 1"/>
    </body>
    <body name="ent33" mocap="true" pos="4.3443 4.05 0.9505" euler="0 0 1.5708">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.1535 0.1535 0.0305" rgba="0.1337 0.097 0.0884 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.1535 0.1535 0.0305" rgba="0.1337 0.097 0.0884 1"/>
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
    <text name="lacma.seed" data="6"/>
    <text name="lacma.size" data="4.5 6.25"/>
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
    <text name="lacma.ent15" data="Faucet on=ent01 spot=1"/>
    <text name="lacma.ent16" data="Apple on=ent00 spot=4"/>
    <text name="lacma.ent17" data="Bowl on=ent03 spot=4"/>
    <text name="lacma.ent18" data="Mug on=ent04 spot=2"/>
    <text name="lacma.ent19" data="Knife on=ent03 spot=0"/>
    <text name="lacma.ent20" data="Potato on=ent00 spot=5"/>
    <text name="lacma.ent21" data="Plate on=ent00 spot=0"/>
    <text name="lacma.ent22" data="Egg on=ent10 spot=1"/>
    <text name="lacma.ent23" data="SaltShaker on=ent04 spot=0"/>
    <text name="lacma.ent24" data="WineBottle on=ent10 spot=4"/>
    <text name="lacma.ent25" data="SaltShaker on=ent04 spot=5"/>
    <text name="lacma.ent26" data="Apple on=ent00 spot=2"/>
    <text name="lacma.ent27" data="DishSponge on=ent01 spot=5"/>
    <text name="lacma.ent28" data="Pot on=ent03 spot=3"/>
    <text name="lacma.ent29" data="Lettuce on=ent10 spot=3"/>
    <text name="lacma.ent30" data="WineBottle on=ent10 spot=0"/>
    <text name="lacma.ent31" data="WineBottle on=ent10 spot=5"/>
    <text name="lacma.ent32" data="SaltShaker on=ent03 spot=1"/>
    <text name="lacma.ent33" data="Pan on=ent00 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1 0.5 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
