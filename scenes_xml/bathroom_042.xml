<mujoco model="bathroom_042">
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
    <light name="sun" directional="true" pos="1.75 1.75 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.75 1.75 0" size="0 0 0.05" rgba="0.7751 0.7454 0.8628 1"/>
    <geom name="wall_s" type="box" pos="1.75 -0.05 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.9155 0.7954 0.8284 1"/>
    <geom name="wall_n" type="box" pos="1.75 3.55 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.9155 0.7954 0.8284 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.75 1.3" size="0.05 1.75 1.3" contype="0" conaffinity="1" rgba="0.9155 0.7954 0.8284 1"/>
    <geom name="wall_e" type="box" pos="3.55 1.75 1.3" size="0.05 1.75 1.3" contype="0" conaffinity="1" rgba="0.9155 0.7954 0.8284 1"/>
    <geom name="ceiling" type="box" pos="1.75 1.75 2.65" size="1.85 1.85 0.05" group="1" rgba="0.9613 0.8352 0.8698 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.3715 0.95 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1434 0.2715 0.21" rgba="0.98 0.9298 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.2715 0.375" size="0.239 0.1 0.375" rgba="0.784 0.7438 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.239 0.3715 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="1.95 3.2015 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4335 0.2985 0.4" rgba="0.8998 0.9247 0.8588 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2385 0.46" size="0.4335 0.06 0.46" rgba="0.7199 0.7398 0.687 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4335 0.2985 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3.117 1.15 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.7665 0.383 0.075" rgba="0.8649 0.914 0.9769 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.333 0.275" size="0.7665 0.05 0.275" rgba="0.6919 0.7312 0.7816 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.7665 0.383 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.305 2.05 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.7335 0.305 0.44" rgba="0.8511 0.7982 0.7617 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.7335 0.305 0.02" rgba="0.6809 0.6385 0.6094 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.7335 0.305 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.95 3.3335 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1665 0.1665 0.26" rgba="0.2228 0.3222 0.3092 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1499 0.1499 0.015" rgba="0.1783 0.2578 0.2474 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1665 0.1665 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.65 0.067 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 -0.047 0.85" size="0.2225 0.02 0.25" rgba="0.7248 0.6605 0.6805 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.2225 0.067 0.02" rgba="0.5798 0.5284 0.5444 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.2225 0.067 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="3.3175 2.8 0" euler="0 0 1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.469 0.1825 0.58" rgba="0.6293 0.5084 0.4552 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.469 0.1825 0.02" rgba="0.5034 0.4067 0.3642 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.469 0.1825 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="1.85 0.2775 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.2625 0.425" size="0.333 0.015 0.425" rgba="0.5795 0.4519 0.3978 1"/>
      <geom name="ent10_left" type="box" pos="-0.318 0 0.425" size="0.015 0.2775 0.425" rgba="0.5795 0.4519 0.3978 1"/>
      <geom name="ent10_right" type="box" pos="0.318 0 0.425" size="0.015 0.2775 0.425" rgba="0.5795 0.4519 0.3978 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.303 0.2475 0.015" rgba="0.5795 0.4519 0.3978 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.303 0.2475 0.015" rgba="0.5795 0.4519 0.3978 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.333 0.2775 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.333 0.2775 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.333 0.015 0.425" size="0.333 0.015 0.425" rgba="0.4926 0.3841 0.3382 1"/>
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
    <body name="ent13" pos="0.223 3.15 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.208 0.35" size="0.245 0.015 0.35" rgba="0.5084 0.4389 0.3483 1"/>
      <geom name="ent13_left" type="box" pos="-0.23 0 0.35" size="0.015 0.223 0.35" rgba="0.5084 0.4389 0.3483 1"/>
      <geom name="ent13_right" type="box" pos="0.23 0 0.35" size="0.015 0.223 0.35" rgba="0.5084 0.4389 0.3483 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.215 0.193 0.015" rgba="0.5084 0.4389 0.3483 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.215 0.193 0.015" rgba="0.5084 0.4389 0.3483 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.245 0.223 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.238 0.35" size="0.245 0.015 0.35" rgba="0.4321 0.3731 0.2961 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.185 0.193 0.015" rgba="0.3559 0.3073 0.2438 1"/>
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
    <body name="ent15" mocap="true" pos="1.95 3.023 0.952" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0405 0.1015 0.152" rgba="0.824 0.7253 0.8172 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0405 0.1015 0.152" rgba="0.824 0.7253 0.8172 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.6365 3.023 0.816" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.0475 0.0315 0.016" rgba="0.98 0.7076 0.7334 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.0475 0.0315 0.016" rgba="0.98 0.7076 0.7334 1"/>
    </body>
    <body name="ent17" mocap="true" pos="3.255 2.8 1.2105" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.131 0.131 0.0105" rgba="0.4792 0.279 0.5896 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.131 0.131 0.0105" rgba="0.4792 0.279 0.5896 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.593 0.8566 0.4775" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.0575 0.0575 0.0575" rgba="0.98 0.9094 0.9064 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.0575 0.0575 0.0575" rgba="0.98 0.9094 0.9064 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.38 2.451 1.3285" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.041 0.041 0.1285" rgba="0.2772 0.5038 0.924 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.041 0.041 0.1285" rgba="0.2772 0.5038 0.924 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.4775 0.05 1.275" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.154 0.0255 0.205" rgba="0.2918 0.5469 0.8939 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.154 0.0255 0.205" rgba="0.2918 0.5469 0.8939 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.49 2.05 0.9665" euler="0 0 -1.5708">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.093 0.056 0.0465" rgba="0.6759 0.7454 0.9072 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.093 0.056 0.0465" rgba="0.6759 0.7454 0.9072 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.12 2.6635 0.935" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0445 0.0295 0.015" rgba="0.9593 0.7339 0.8488 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0445 0.0295 0.015" rgba="0.9593 0.7339 0.8488 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.65 0.084 1.276" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.1545 0.0255 0.206" rgba="0.2728 0.6128 0.7827 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.1545 0.0255 0.206" rgba="0.2728 0.6128 0.7827 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.15 1.0434 0.543" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0395 0.0395 0.123" rgba="0.1773 0.524 0.9162 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0395 0.0395 0.123" rgba="0.1773 0.524 0.9162 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.2635 3.023 0.8215" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0535 0.0375 0.0215" rgba="0.9676 0.8898 0.2187 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0535 0.0375 0.0215" rgba="0.9676 0.8898 0.2187 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.12 2.05 0.971" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.1015 0.061 0.051" rgba="0.5707 0.7396 0.7823 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.1015 0.061 0.051" rgba="0.5707 0.7396 0.7823 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.49 1.4365 0.935" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.0455 0.0305 0.015" rgba="0.98 0.622 0.7449 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.0455 0.0305 0.015" rgba="0.98 0.622 0.7449 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.49 2.6635 0.997" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0385 0.0385 0.077" rgba="0.8884 0.8445 0.6703 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0385 0.0385 0.077" rgba="0.8884 0.8445 0.6703 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.593 0.95 0.5015" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.0315 0.0315 0.0815" rgba="0.4421 0.6717 0.4161 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.0315 0.0315 0.0815" rgba="0.4421 0.6717 0.4161 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.15 0.8566 0.514" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.0365 0.0365 0.094" rgba="0.3252 0.6792 0.4123 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.0365 0.0365 0.094" rgba="0.3252 0.6792 0.4123 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.8225 0.05 1.2715" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.151 0.025 0.2015" rgba="0.2382 0.6521 0.858 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.151 0.025 0.2015" rgba="0.2382 0.6521 0.858 1"/>
    </body>
    <body name="ent32" mocap="true" pos="3.38 1.7965 0.214" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.032 0.032 0.064" rgba="0.8809 0.9568 0.7975 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.032 0.032 0.064" rgba="0.8809 0.9568 0.7975 1"/>
    </body>
    <body name="ent33" mocap="true" pos="3.38 3.149 1.269" euler="0 0 1.5708">
      <geom name="ent33_box" type="box" pos="0 0 -50" size="0.0345 0.0345 0.069" rgba="0.9573 0.9092 0.6836 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 0" size="0.0345 0.0345 0.069" rgba="0.9573 0.9092 0.6836 1"/>
    </body>
    <body name="ent34" mocap="true" pos="1.6365 3.38 0.8215" euler="0 0 3.1416">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.054 0.0375 0.0215" rgba="0.98 0.8993 0.2289 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.054 0.0375 0.0215" rgba="0.98 0.8993 0.2289 1"/>
    </body>
    <body name="ent35" mocap="true" pos="1.95 3.38 0.8195" euler="0 0 3.1416">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.049 0.034 0.0195" rgba="0.9619 0.8217 0.1591 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.049 0.034 0.0195" rgba="0.9619 0.8217 0.1591 1"/>
    </body>
    <body name="ent36" mocap="true" pos="0.12 1.4365 0.94" euler="0 0 -1.5708">
      <geom name="ent36_box" type="box" pos="0 0 0" size="0.0495 0.0345 0.02" rgba="0.9395 0.8958 0.2659 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 -50" size="0.0495 0.0345 0.02" rgba="0.9395 0.8958 0.2659 1"/>
    </body>
    <body name="ent37" mocap="true" pos="0.593 1.0434 0.5585" euler="0 0 -1.5708">
      <geom name="ent37_box" type="box" pos="0 0 0" size="0.0555 0.0555 0.1385" rgba="0.2562 0.5225 0.2993 1"/>
      <geom name="ent37_ell" type="ellipsoid" pos="0 0 -50" size="0.0555 0.0555 0.1385" rgba="0.2562 0.5225 0.2993 1"/>
    </body>
    <body name="ent38" mocap="true" pos="2.2635 3.38 0.82" euler="0 0 3.1416">
      <geom name="ent38_box" type="box" pos="0 0 0" size="0.0495 0.0345 0.02" rgba="0.98 0.8529 0.196 1"/>
      <geom name="ent38_ell" type="ellipsoid" pos="0 0 -50" size="0.0495 0.0345 0.02" rgba="0.98 0.8529 0.196 1"/>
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
    <text name="lacma.seed" data="42"/>
    <text name="lacma.size" data="3.5 3.5"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent06" data="Shelf"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=0"/>
    <text name="lacma.ent16" data="SoapBar on=ent01 spot=2"/>
    <text name="lacma.ent17" data="Cloth on=ent06 spot=0"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent00 spot=2"/>
    <text name="lacma.ent19" data="SprayBottle on=ent06 spot=4"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=4"/>
    <text name="lacma.ent21" data="TissueBox on=ent03 spot=0"/>
    <text name="lacma.ent22" data="SoapBar on=ent03 spot=4"/>
    <text name="lacma.ent23" data="HandTowel on=ent05 spot=0"/>
    <text name="lacma.ent24" data="SprayBottle on=ent00 spot=4"/>
    <text name="lacma.ent25" data="DishSponge on=ent01 spot=1"/>
    <text name="lacma.ent26" data="TissueBox on=ent03 spot=3"/>
    <text name="lacma.ent27" data="SoapBar on=ent03 spot=2"/>
    <text name="lacma.ent28" data="Candle on=ent03 spot=1"/>
    <text name="lacma.ent29" data="SoapBottle on=ent00 spot=0"/>
    <text name="lacma.ent30" data="SoapBottle on=ent00 spot=5"/>
    <text name="lacma.ent31" data="HandTowel on=ent05 spot=5"/>
    <text name="lacma.ent32" data="Candle on=ent02 spot=5"/>
    <text name="lacma.ent33" data="Candle on=ent06 spot=5"/>
    <text name="lacma.ent34" data="DishSponge on=ent01 spot=5"/>
    <text name="lacma.ent35" data="DishSponge on=ent01 spot=3"/>
    <text name="lacma.ent36" data="DishSponge on=ent03 spot=5"/>
    <text name="lacma.ent37" data="ScrubBrush on=ent00 spot=1"/>
    <text name="lacma.ent38" data="DishSponge on=ent01 spot=4"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2 1.75 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
