<mujoco model="kitchen_042">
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
    <light name="sun" directional="true" pos="3.375 2 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.375 2 0" size="0 0 0.05" rgba="0.6552 0.7099 0.6437 1"/>
    <geom name="wall_s" type="box" pos="3.375 -0.05 1.3" size="3.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.8878 0.7894 0.7812 1"/>
    <geom name="wall_n" type="box" pos="3.375 4.05 1.3" size="3.475 0.05 1.3" contype="0" conaffinity="1" rgba="0.8878 0.7894 0.7812 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2 1.3" size="0.05 2 1.3" contype="0" conaffinity="1" rgba="0.8878 0.7894 0.7812 1"/>
    <geom name="wall_e" type="box" pos="6.8 2 1.3" size="0.05 2 1.3" contype="0" conaffinity="1" rgba="0.8878 0.7894 0.7812 1"/>
    <geom name="ceiling" type="box" pos="3.375 2 2.65" size="3.475 2.1 0.05" group="1" rgba="0.9322 0.8289 0.8203 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="1.85 3.679 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="0.817 0.321 0.44" rgba="0.7626 0.7792 0.7401 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="0.817 0.321 0.02" rgba="0.6101 0.6233 0.5921 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="0.817 0.321 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="6.451 2.8 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4335 0.299 0.4" rgba="0.883 0.883 0.8449 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.239 0.46" size="0.4335 0.06 0.46" rgba="0.7064 0.7064 0.6759 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4335 0.299 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.5 0.299 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.46" size="0.3855 0.299 0.46" rgba="0.2593 0.2265 0.2666 1"/>
      <geom name="ent02_v1" type="box" pos="0 0.05 0.93" size="0.2698 0.1794 0.01" rgba="0.2075 0.1812 0.2133 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.3855 0.299 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2.35 0.3085 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.0175 0.3085 0.44" rgba="0.7106 0.7294 0.6487 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.0175 0.3085 0.02" rgba="0.5685 0.5835 0.519 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.0175 0.3085 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="4.25 2.15 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.6335 0.4075 0.025" rgba="0.5254 0.4237 0.2583 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.3801 0.2445 0.355" rgba="0.4204 0.339 0.2067 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.6335 0.4075 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.196 1.75 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.196 0.196 0.26" rgba="0.2477 0.3293 0.3571 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1764 0.1764 0.015" rgba="0.1982 0.2634 0.2856 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.196 0.196 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="3.45 3.827 0" euler="0 0 3.1416">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.445 0.173 0.58" rgba="0.6445 0.5339 0.4867 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.445 0.173 0.02" rgba="0.5156 0.4271 0.3894 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.445 0.173 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.3665 3.4 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.3515 0.9" size="0.407 0.015 0.9" rgba="0.9177 0.9467 0.9168 1"/>
      <geom name="ent10_left" type="box" pos="-0.392 0 0.9" size="0.015 0.3665 0.9" rgba="0.9177 0.9467 0.9168 1"/>
      <geom name="ent10_right" type="box" pos="0.392 0 0.9" size="0.015 0.3665 0.9" rgba="0.9177 0.9467 0.9168 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.377 0.3365 0.015" rgba="0.9177 0.9467 0.9168 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.377 0.3365 0.015" rgba="0.9177 0.9467 0.9168 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.407 0.3665 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.407 0.3665 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.407 0.015 0.9" size="0.407 0.015 0.9" rgba="0.7801 0.8047 0.7793 1"/>
      </body>
    </body>
    <body name="ent11" pos="3.0775 0.1965 0.92" euler="0 0 0">
      <geom name="ent11_back" type="box" pos="0 -0.1815 0.16" size="0.27 0.015 0.16" rgba="0.1621 0.146 0.2013 1"/>
      <geom name="ent11_left" type="box" pos="-0.255 0 0.16" size="0.015 0.1965 0.16" rgba="0.1621 0.146 0.2013 1"/>
      <geom name="ent11_right" type="box" pos="0.255 0 0.16" size="0.015 0.1965 0.16" rgba="0.1621 0.146 0.2013 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.24 0.1665 0.015" rgba="0.1621 0.146 0.2013 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.24 0.1665 0.015" rgba="0.1621 0.146 0.2013 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.27 0.1965 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.27 0.1965 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.27 0.015 0.16" size="0.27 0.015 0.16" rgba="0.1378 0.1241 0.1711 1"/>
      </body>
    </body>
    <body name="ent12" pos="0.273 2.6 0" euler="0 0 -1.5708">
      <geom name="ent12_back" type="box" pos="0 -0.258 0.425" size="0.3275 0.015 0.425" rgba="0.6966 0.5218 0.3892 1"/>
      <geom name="ent12_left" type="box" pos="-0.3125 0 0.425" size="0.015 0.273 0.425" rgba="0.6966 0.5218 0.3892 1"/>
      <geom name="ent12_right" type="box" pos="0.3125 0 0.425" size="0.015 0.273 0.425" rgba="0.6966 0.5218 0.3892 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.2975 0.243 0.015" rgba="0.6966 0.5218 0.3892 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.2975 0.243 0.015" rgba="0.6966 0.5218 0.3892 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.3275 0.273 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.3275 0.273 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.3275 0.015 0.425" size="0.3275 0.015 0.425" rgba="0.5921 0.4436 0.3308 1"/>
      </body>
    </body>
    <body name="ent13" pos="4.6 0.287 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.272 0.35" size="0.3155 0.015 0.35" rgba="0.5917 0.3576 0.3219 1"/>
      <geom name="ent13_left" type="box" pos="-0.3005 0 0.35" size="0.015 0.287 0.35" rgba="0.5917 0.3576 0.3219 1"/>
      <geom name="ent13_right" type="box" pos="0.3005 0 0.35" size="0.015 0.287 0.35" rgba="0.5917 0.3576 0.3219 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2855 0.257 0.015" rgba="0.5917 0.3576 0.3219 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2855 0.257 0.015" rgba="0.5917 0.3576 0.3219 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.3155 0.287 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.302 0.35" size="0.3155 0.015 0.35" rgba="0.5029 0.304 0.2736 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2555 0.257 0.015" rgba="0.4142 0.2503 0.2253 1"/>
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
    <body name="ent15" mocap="true" pos="6.272 2.8 0.9375" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0365 0.0915 0.1375" rgba="0.6703 0.7989 0.877 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0365 0.0915 0.1375" rgba="0.6703 0.7989 0.877 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.583 3.657 0.066" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.036 0.036 0.036" rgba="0.7715 0.1203 0.055 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.036 0.036 0.036" rgba="0.7715 0.1203 0.055 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.396 2.6 0.063" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.085 0.085 0.033" rgba="0.2201 0.5368 0.781 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.085 0.085 0.033" rgba="0.2201 0.5368 0.781 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.4525 0.497 0.976" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.051 0.051 0.056" rgba="0.9597 0.9013 0.8959 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.051 0.051 0.056" rgba="0.9597 0.9013 0.8959 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.35 0.497 0.93" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.1475 0.0195 0.01" rgba="0.7619 0.7006 0.7871 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.1475 0.0195 0.01" rgba="0.7619 0.7006 0.7871 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.125 3.88 1.2335" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0475 0.0335 0.0335" rgba="0.5535 0.5059 0.2197 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0475 0.0335 0.0335" rgba="0.5535 0.5059 0.2197 1"/>
    </body>
    <body name="ent21" mocap="true" pos="1.153 3.88 0.9365" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.137 0.137 0.0165" rgba="0.9302 0.9497 0.9345 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.137 0.137 0.0165" rgba="0.9302 0.9497 0.9345 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.15 3.4 0.057" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0225 0.0225 0.027" rgba="0.9017 0.8642 0.7736 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0225 0.0225 0.027" rgba="0.9017 0.8642 0.7736 1"/>
    </body>
    <body name="ent23" mocap="true" pos="6.63 3.1135 0.821" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.053 0.037 0.021" rgba="0.8827 0.8083 0.1261 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.053 0.037 0.021" rgba="0.8827 0.8083 0.1261 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.153 3.478 0.983" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.131 0.063 0.063" rgba="0.7856 0.5737 0.3003 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.131 0.063 0.063" rgba="0.7856 0.5737 0.3003 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.547 3.478 0.9655" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.023 0.023 0.0455" rgba="0.98 0.9379 0.98 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.023 0.023 0.0455" rgba="0.98 0.9379 0.98 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.9625 2.6635 0.7705" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.1555 0.0205 0.0105" rgba="0.6423 0.6457 0.7895 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.1555 0.0205 0.0105" rgba="0.6423 0.6457 0.7895 1"/>
    </body>
    <body name="ent27" mocap="true" pos="3.775 3.88 1.2515" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.047 0.047 0.0515" rgba="0.8461 0.9331 0.8346 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.047 0.047 0.0515" rgba="0.8461 0.9331 0.8346 1"/>
    </body>
    <body name="ent28" mocap="true" pos="1.4525 0.12 0.9355" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.1285 0.1285 0.0155" rgba="0.8921 0.9005 0.98 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.1285 0.1285 0.0155" rgba="0.8921 0.9005 0.98 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.5 0.12 1.0545" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.104 0.0835 0.1145" rgba="0.6357 0.6031 0.6813 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.104 0.0835 0.1145" rgba="0.6357 0.6031 0.6813 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.45 3.774 1.2345" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.089 0.089 0.0345" rgba="0.2357 0.5431 0.8404 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.089 0.089 0.0345" rgba="0.2357 0.5431 0.8404 1"/>
    </body>
    <body name="ent31" mocap="true" pos="1.85 3.88 0.952" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.0455 0.032 0.032" rgba="0.5374 0.4431 0.2567 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.0455 0.032 0.032" rgba="0.5374 0.4431 0.2567 1"/>
    </body>
    <body name="ent32" mocap="true" pos="3.775 3.774 1.255" euler="0 0 3.1416">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.05 0.05 0.055" rgba="0.8997 0.9498 0.9021 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.05 0.05 0.055" rgba="0.8997 0.9498 0.9021 1"/>
    </body>
    <body name="ent33" mocap="true" pos="3.9625 2.15 0.7705" euler="0 0 1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.0875 0.0205 0.0105" rgba="0.7554 0.78 0.7628 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.0875 0.0205 0.0105" rgba="0.7554 0.78 0.7628 1"/>
    </body>
    <body name="ent34" mocap="true" pos="0.583 3.143 0.192" euler="0 0 -1.5708">
      <geom name="ent34_box" type="box" pos="0 0 -50" size="0.043 0.043 0.162" rgba="0.1816 0.4337 0.1644 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 0" size="0.043 0.043 0.162" rgba="0.1816 0.4337 0.1644 1"/>
    </body>
    <body name="ent35" mocap="true" pos="4.7355 0.15 0.098" euler="0 0 0">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.1055 0.016 0.008" rgba="0.7733 0.7414 0.779 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.1055 0.016 0.008" rgba="0.7733 0.7414 0.779 1"/>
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
    <text name="lacma.seed" data="42"/>
    <text name="lacma.size" data="6.75 4"/>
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
    <text name="lacma.ent15" data="Faucet on=ent01 spot=0"/>
    <text name="lacma.ent16" data="Apple on=ent10 spot=1"/>
    <text name="lacma.ent17" data="Bowl on=ent12 spot=0"/>
    <text name="lacma.ent18" data="Mug on=ent03 spot=1"/>
    <text name="lacma.ent19" data="Knife on=ent03 spot=0"/>
    <text name="lacma.ent20" data="Potato on=ent06 spot=5"/>
    <text name="lacma.ent21" data="Plate on=ent00 spot=5"/>
    <text name="lacma.ent22" data="Egg on=ent10 spot=3"/>
    <text name="lacma.ent23" data="DishSponge on=ent01 spot=5"/>
    <text name="lacma.ent24" data="Bread on=ent00 spot=2"/>
    <text name="lacma.ent25" data="SaltShaker on=ent00 spot=1"/>
    <text name="lacma.ent26" data="Knife on=ent04 spot=2"/>
    <text name="lacma.ent27" data="Mug on=ent06 spot=4"/>
    <text name="lacma.ent28" data="Plate on=ent03 spot=4"/>
    <text name="lacma.ent29" data="Kettle on=ent02 spot=3"/>
    <text name="lacma.ent30" data="Bowl on=ent06 spot=0"/>
    <text name="lacma.ent31" data="Potato on=ent00 spot=3"/>
    <text name="lacma.ent32" data="Mug on=ent06 spot=1"/>
    <text name="lacma.ent33" data="Spoon on=ent04 spot=0"/>
    <text name="lacma.ent34" data="WineBottle on=ent10 spot=2"/>
    <text name="lacma.ent35" data="ButterKnife on=ent13 spot=5"/>
  </custom>
  <keyframe>
    <key name="start" qpos="3.25 1.5 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
