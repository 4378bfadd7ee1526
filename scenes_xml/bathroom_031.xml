<mujoco model="bathroom_031">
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
    <light name="sun" directional="true" pos="1.75 1.625 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.75 1.625 0" size="0 0 0.05" rgba="0.77 0.8438 0.7775 1"/>
    <geom name="wall_s" type="box" pos="1.75 -0.05 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.812 0.8533 0.8297 1"/>
    <geom name="wall_n" type="box" pos="1.75 3.3 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.812 0.8533 0.8297 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.625 1.3" size="0.05 1.625 1.3" contype="0" conaffinity="1" rgba="0.812 0.8533 0.8297 1"/>
    <geom name="wall_e" type="box" pos="3.55 1.625 1.3" size="0.05 1.625 1.3" contype="0" conaffinity="1" rgba="0.812 0.8533 0.8297 1"/>
    <geom name="ceiling" type="box" pos="1.75 1.625 2.65" size="1.85 1.725 0.05" group="1" rgba="0.8526 0.8959 0.8712 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.199 1.3 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1161 0.201 0.21" rgba="0.98 0.9248 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.201 0.375" size="0.1935 0.1 0.375" rgba="0.784 0.7399 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.1935 0.301 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="2.35 0.313 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4545 0.313 0.4" rgba="0.846 0.9008 0.9161 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.253 0.46" size="0.4545 0.06 0.46" rgba="0.6768 0.7206 0.7329 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4545 0.313 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.452 1.55 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.904 0.452 0.075" rgba="0.98 0.8661 0.9555 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.402 0.275" size="0.904 0.05 0.275" rgba="0.784 0.6929 0.7644 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.904 0.452 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="1.8 2.9275 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.9075 0.3225 0.44" rgba="0.745 0.8225 0.7661 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.9075 0.3225 0.02" rgba="0.596 0.658 0.6129 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.9075 0.3225 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.158 0.3 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.158 0.158 0.26" rgba="0.2302 0.4282 0.2941 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1422 0.1422 0.015" rgba="0.1841 0.3425 0.2353 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.158 0.158 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="3.4345 2.9 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 -0.0455 0.85" size="0.2175 0.02 0.25" rgba="0.7362 0.7443 0.6947 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.2175 0.0655 0.02" rgba="0.5889 0.5955 0.5558 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.2175 0.0655 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3.28 2.05 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.205 0.425" size="0.2645 0.015 0.425" rgba="0.5535 0.5168 0.4368 1"/>
      <geom name="ent10_left" type="box" pos="-0.2495 0 0.425" size="0.015 0.22 0.425" rgba="0.5535 0.5168 0.4368 1"/>
      <geom name="ent10_right" type="box" pos="0.2495 0 0.425" size="0.015 0.22 0.425" rgba="0.5535 0.5168 0.4368 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2345 0.19 0.015" rgba="0.5535 0.5168 0.4368 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2345 0.19 0.015" rgba="0.5535 0.5168 0.4368 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.2645 0.22 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2645 0.22 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2645 0.015 0.425" size="0.2645 0.015 0.425" rgba="0.4704 0.4393 0.3713 1"/>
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
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.15 0.015 0.15" size="0.15 0.015 0.15" rgba="0.425 0.425 0.425 1"/>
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
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.15 0.015 0.15" size="0.15 0.015 0.15" rgba="0.425 0.425 0.425 1"/>
      </body>
    </body>
    <body name="ent13" pos="0.55 2.991 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.244 0.35" size="0.285 0.015 0.35" rgba="0.6064 0.492 0.3756 1"/>
      <geom name="ent13_left" type="box" pos="-0.27 0 0.35" size="0.015 0.259 0.35" rgba="0.6064 0.492 0.3756 1"/>
      <geom name="ent13_right" type="box" pos="0.27 0 0.35" size="0.015 0.259 0.35" rgba="0.6064 0.492 0.3756 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.255 0.229 0.015" rgba="0.6064 0.492 0.3756 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.255 0.229 0.015" rgba="0.6064 0.492 0.3756 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.285 0.259 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.274 0.35" size="0.285 0.015 0.35" rgba="0.5154 0.4182 0.3193 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.225 0.229 0.015" rgba="0.4245 0.3444 0.2629 1"/>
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
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.165 0.15" size="0.15 0.015 0.15" rgba="0.425 0.425 0.425 1"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.09 0.12 0.015" rgba="0.35 0.35 0.35 1"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="2.35 0.12 0.951" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0405 0.101 0.151" rgba="0.79 0.7832 0.7629 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0405 0.101 0.151" rgba="0.79 0.7832 0.7629 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.35 1.3661 0.436" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.0475 0.0315 0.016" rgba="0.98 0.6786 0.7364 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.0475 0.0315 0.016" rgba="0.98 0.6786 0.7364 1"/>
    </body>
    <body name="ent17" mocap="true" pos="3.048 1.2339 0.43" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.1245 0.1245 0.01" rgba="0.6264 0.2337 0.5615 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.1245 0.1245 0.01" rgba="0.6264 0.2337 0.5615 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.8 2.725 0.9705" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.0505 0.0505 0.0505" rgba="0.9318 0.922 0.98 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.0505 0.0505 0.0505" rgba="0.9318 0.922 0.98 1"/>
    </body>
    <body name="ent19" mocap="true" pos="1.0125 2.725 1.054" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.043 0.043 0.134" rgba="0.271 0.5739 0.9288 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.043 0.043 0.134" rgba="0.271 0.5739 0.9288 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.45 2.7325 1.2735" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.1525 0.0255 0.2035" rgba="0.3271 0.5386 0.8314 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.1525 0.0255 0.2035" rgba="0.3271 0.5386 0.8314 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.5875 3.13 0.94" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.0495 0.035 0.02" rgba="0.9663 0.797 0.2351 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.0495 0.035 0.02" rgba="0.9663 0.797 0.2351 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.35 0.506 0.822" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0545 0.038 0.022" rgba="0.8954 0.8713 0.1755 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0545 0.038 0.022" rgba="0.8954 0.8713 0.1755 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.35 1.3 0.515" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.037 0.037 0.095" rgba="0.4155 0.736 0.4262 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.095" rgba="0.4155 0.736 0.4262 1"/>
    </body>
    <body name="ent24" mocap="true" pos="3.35 1.2339 0.546" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0405 0.0405 0.126" rgba="0.2789 0.5297 0.9213 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0405 0.0405 0.126" rgba="0.2789 0.5297 0.9213 1"/>
    </body>
    <body name="ent25" mocap="true" pos="1.8 3.13 0.9295" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.121 0.121 0.0095" rgba="0.5352 0.2302 0.5478 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.121 0.121 0.0095" rgba="0.5352 0.2302 0.5478 1"/>
    </body>
    <body name="ent26" mocap="true" pos="1.0125 3.13 0.9705" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.1005 0.0605 0.0505" rgba="0.6212 0.7645 0.8755 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.1005 0.0605 0.0505" rgba="0.6212 0.7645 0.8755 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.12 0.766 0.3555" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0685 0.0685 0.2055" rgba="0.5673 0.1925 0.0268 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0685 0.0685 0.2055" rgba="0.5673 0.1925 0.0268 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.12 2.334 0.1605" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.1305 0.1305 0.0105" rgba="0.5361 0.3714 0.5975 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.1305 0.1305 0.0105" rgba="0.5361 0.3714 0.5975 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2.6845 0.12 0.814" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0415 0.028 0.014" rgba="0.9573 0.6445 0.7624 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0415 0.028 0.014" rgba="0.9573 0.6445 0.7624 1"/>
    </body>
    <body name="ent30" mocap="true" pos="2.5875 2.725 1.013" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.036 0.036 0.093" rgba="0.3934 0.7524 0.3275 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.036 0.036 0.093" rgba="0.3934 0.7524 0.3275 1"/>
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
    <text name="lacma.seed" data="31"/>
    <text name="lacma.size" data="3.5 3.25"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=3"/>
    <text name="lacma.ent16" data="SoapBar on=ent00 spot=5"/>
    <text name="lacma.ent17" data="Cloth on=ent00 spot=1"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent03 spot=0"/>
    <text name="lacma.ent19" data="SprayBottle on=ent03 spot=2"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=4"/>
    <text name="lacma.ent21" data="DishSponge on=ent03 spot=4"/>
    <text name="lacma.ent22" data="DishSponge on=ent01 spot=0"/>
    <text name="lacma.ent23" data="SoapBottle on=ent00 spot=3"/>
    <text name="lacma.ent24" data="SprayBottle on=ent00 spot=4"/>
    <text name="lacma.ent25" data="Cloth on=ent03 spot=3"/>
    <text name="lacma.ent26" data="TissueBox on=ent03 spot=5"/>
    <text name="lacma.ent27" data="Plunger on=ent02 spot=5"/>
    <text name="lacma.ent28" data="Cloth on=ent02 spot=4"/>
    <text name="lacma.ent29" data="SoapBar on=ent01 spot=5"/>
    <text name="lacma.ent30" data="SoapBottle on=ent03 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.75 2.25 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
