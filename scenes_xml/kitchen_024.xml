<mujoco model="kitchen_024">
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
    <light name="sun" directional="true" pos="2.5 2.125 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.5 2.125 0" size="0 0 0.05" rgba="0.7409 0.6663 0.6693 1"/>
    <geom name="wall_s" type="box" pos="2.5 -0.05 1.3" size="2.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8593 0.8256 0.7436 1"/>
    <geom name="wall_n" type="box" pos="2.5 4.3 1.3" size="2.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8593 0.8256 0.7436 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.125 1.3" size="0.05 2.125 1.3" contype="0" conaffinity="1" rgba="0.8593 0.8256 0.7436 1"/>
    <geom name="wall_e" type="box" pos="5.05 2.125 1.3" size="0.05 2.125 1.3" contype="0" conaffinity="1" rgba="0.8593 0.8256 0.7436 1"/>
    <geom name="ceiling" type="box" pos="2.5 2.125 2.65" size="2.6 2.225 0.05" group="1" rgba="0.9023 0.8669 0.7807 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.339 2.95 0" euler="0 0 -1.5708">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="1.2065 0.339 0.44" rgba="0.8079 0.7062 0.7499 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="1.2065 0.339 0.02" rgba="0.6464 0.565 0.5999 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="1.2065 0.339 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="3.25 0.3525 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.5115 0.3525 0.4" rgba="0.9158 0.801 0.8994 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2925 0.46" size="0.5115 0.06 0.46" rgba="0.7326 0.6408 0.7195 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.5115 0.3525 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3.8 3.961 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.373 0.289 0.45" rgba="0.2323 0.1466 0.2507 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.343 0.259 0.01" rgba="0.1859 0.1173 0.2006 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.373 0.289 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="1.05 0.273 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.91 0.273 0.44" rgba="0.7725 0.7181 0.7527 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.91 0.273 0.02" rgba="0.618 0.5745 0.6022 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.91 0.273 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="1.95 2.5 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.6475 0.4165 0.025" rgba="0.6296 0.3374 0.2092 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.3885 0.2499 0.355" rgba="0.5037 0.2699 0.1674 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.6475 0.4165 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="4.851 1.35 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.149 0.149 0.26" rgba="0.2666 0.3049 0.333 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1341 0.1341 0.015" rgba="0.2133 0.2439 0.2664 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.149 0.149 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.3825 1.2 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.3675 0.9" size="0.425 0.015 0.9" rgba="0.9072 0.8521 0.947 1"/>
      <geom name="ent10_left" type="box" pos="-0.41 0 0.9" size="0.015 0.3825 0.9" rgba="0.9072 0.8521 0.947 1"/>
      <geom name="ent10_right" type="box" pos="0.41 0 0.9" size="0.015 0.3825 0.9" rgba="0.9072 0.8521 0.947 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.395 0.3525 0.015" rgba="0.9072 0.8521 0.947 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.395 0.3525 0.015" rgba="0.9072 0.8521 0.947 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.425 0.3825 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.425 0.3825 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="44.56" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.425 0.015 0.9" size="0.425 0.015 0.9" rgba="0.7711 0.7243 0.805 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="0.1925 2.028 0.92" euler="0 0 -1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.1775 0.16" size="0.2645 0.015 0.16" rgba="0.2145 0.1093 0.0905 1"/>
      <geom name="ent11_left" type="box" pos="-0.2495 0 0.16" size="0.015 0.1925 0.16" rgba="0.2145 0.1093 0.0905 1"/>
      <geom name="ent11_right" type="box" pos="0.2495 0 0.16" size="0.015 0.1925 0.16" rgba="0.2145 0.1093 0.0905 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.2345 0.1625 0.015" rgba="0.2145 0.1093 0.0905 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2345 0.1625 0.015" rgba="0.2145 0.1093 0.0905 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.2645 0.1925 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2645 0.1925 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.82" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2645 0.015 0.16" size="0.2645 0.015 0.16" rgba="0.1824 0.0929 0.0769 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="4.3 0.286 0" euler="0 0 0">
      <geom name="ent12_back" type="box" pos="0 -0.271 0.425" size="0.343 0.015 0.425" rgba="0.6214 0.4632 0.4296 1"/>
      <geom name="ent12_left" type="box" pos="-0.328 0 0.425" size="0.015 0.286 0.425" rgba="0.6214 0.4632 0.4296 1"/>
      <geom name="ent12_right" type="box" pos="0.328 0 0.425" size="0.015 0.286 0.425" rgba="0.6214 0.4632 0.4296 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.313 0.256 0.015" rgba="0.6214 0.4632 0.4296 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.313 0.256 0.015" rgba="0.6214 0.4632 0.4296 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.343 0.286 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.343 0.286 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="43.02" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.343 0.015 0.425" size="0.343 0.015 0.425" rgba="0.5282 0.3937 0.3652 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="4.777 2.05 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.208 0.35" size="0.2455 0.015 0.35" rgba="0.5547 0.4672 0.3179 1"/>
      <geom name="ent13_left" type="box" pos="-0.2305 0 0.35" size="0.015 0.223 0.35" rgba="0.5547 0.4672 0.3179 1"/>
      <geom name="ent13_right" type="box" pos="0.2305 0 0.35" size="0.015 0.223 0.35" rgba="0.5547 0.4672 0.3179 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2155 0.193 0.015" rgba="0.5547 0.4672 0.3179 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2155 0.193 0.015" rgba="0.5547 0.4672 0.3179 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2455 0.223 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.238 0.35" size="0.2455 0.015 0.35" rgba="0.4715 0.3971 0.2702 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.1855 0.193 0.015" rgba="0.3883 0.327 0.2225 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="2.3 0.2565 0" euler="0 0 0">
      <geom name="ent14_back" type="box" pos="0 -0.2415 0.35" size="0.282 0.015 0.35" rgba="0.5359 0.4395 0.3222 1"/>
      <geom name="ent14_left" type="box" pos="-0.267 0 0.35" size="0.015 0.2565 0.35" rgba="0.5359 0.4395 0.3222 1"/>
      <geom name="ent14_right" type="box" pos="0.267 0 0.35" size="0.015 0.2565 0.35" rgba="0.5359 0.4395 0.3222 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.252 0.2265 0.015" rgba="0.5359 0.4395 0.3222 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.252 0.2265 0.015" rgba="0.5359 0.4395 0.3222 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.282 0.2565 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.2715 0.35" size="0.282 0.015 0.35" rgba="0.4555 0.3736 0.2739 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.222 0.2265 0.015" rgba="0.3751 0.3077 0.2255 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="3.25 0.5587 0.9375" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0365 0.092 0.1375" rgba="0.6822 0.6819 0.8199 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0365 0.092 0.1375" rgba="0.6822 0.6819 0.8199 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.5587 1.4633 0.8885" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.0385 0.0385 0.0385" rgba="0.7541 0.0454 0.1611 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.0385 0.0385 0.0385" rgba="0.7541 0.0454 0.1611 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.1583 2.0683 0.798" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.0975 0.0975 0.038" rgba="0.3039 0.5548 0.8404 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.0975 0.0975 0.038" rgba="0.3039 0.5548 0.8404 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.339 3.9554 0.975" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.05 0.05 0.055" rgba="0.8572 0.8929 0.7846 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.05 0.05 0.055" rgba="0.8572 0.8929 0.7846 1"/>
    </body>
    <body name="ent19" mocap="true" pos="1.7417 2.0683 0.7705" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.16 0.0215 0.0105" rgba="0.7753 0.7777 0.7608 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.16 0.0215 0.0105" rgba="0.7753 0.7777 0.7608 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.339 3.1511 0.956" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0515 0.036 0.036" rgba="0.5805 0.3926 0.2011 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0515 0.036 0.036" rgba="0.5805 0.3926 0.2011 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.339 3.5533 0.9355" euler="0 0 -1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.1285 0.1285 0.0155" rgba="0.9284 0.9004 0.8789 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.1285 0.1285 0.0155" rgba="0.9284 0.9004 0.8789 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.2917 0.273 0.951" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.026 0.026 0.031" rgba="0.8906 0.9417 0.9285 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.026 0.026 0.031" rgba="0.8906 0.9417 0.9285 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.1583 2.5 0.7915" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.081 0.081 0.0315" rgba="0.3598 0.5319 0.9294 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.081 0.081 0.0315" rgba="0.3598 0.5319 0.9294 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.7417 2.5 0.769" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.138 0.0185 0.009" rgba="0.6991 0.6856 0.7857 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.138 0.0185 0.009" rgba="0.6991 0.6856 0.7857 1"/>
    </body>
    <body name="ent25" mocap="true" pos="4.6483 1.9573 0.099" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.083 0.014 0.009" rgba="0.6686 0.7438 0.7786 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.083 0.014 0.009" rgba="0.6686 0.7438 0.7786 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.8983 0.273 1.0035" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.1205 0.1205 0.0835" rgba="0.4368 0.482 0.5282 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.1205 0.1205 0.0835" rgba="0.4368 0.482 0.5282 1"/>
    </body>
    <body name="ent27" mocap="true" pos="1.505 0.273 0.9525" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.084 0.084 0.0325" rgba="0.2343 0.4723 0.9024 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.084 0.084 0.0325" rgba="0.2343 0.4723 0.9024 1"/>
    </body>
    <body name="ent28" mocap="true" pos="1.2017 0.273 1.0115" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.132 0.132 0.0915" rgba="0.5647 0.4955 0.5487 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.132 0.132 0.0915" rgba="0.5647 0.4955 0.5487 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2.189 0.2565 0.101" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.097 0.016 0.011" rgba="0.6487 0.7278 0.709 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.097 0.016 0.011" rgba="0.6487 0.7278 0.709 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.595 0.273 0.965" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.0225 0.0225 0.045" rgba="0.98 0.98 0.98 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.0225 0.0225 0.045" rgba="0.98 0.98 0.98 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.5587 0.9367 0.889" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.039 0.039 0.039" rgba="0.7599 0.0743 0.0556 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.039 0.039 0.039" rgba="0.7599 0.0743 0.0556 1"/>
    </body>
    <body name="ent32" mocap="true" pos="4.0913 0.414 0.0895" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.054 0.054 0.0595" rgba="0.8842 0.9606 0.8712 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.054 0.054 0.0595" rgba="0.8842 0.9606 0.8712 1"/>
    </body>
    <body name="ent33" mocap="true" pos="1.7417 2.9317 0.771" euler="0 0 1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.0975 0.0165 0.011" rgba="0.733 0.6828 0.7097 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.0975 0.0165 0.011" rgba="0.733 0.6828 0.7097 1"/>
    </body>
    <body name="ent34" mocap="true" pos="2.1583 2.9317 0.919" euler="0 0 1.5708">
      <geom name="ent34_box" type="box" pos="0 0 -50" size="0.0425 0.0425 0.159" rgba="0.1464 0.4612 0.2016 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 0" size="0.0425 0.0425 0.159" rgba="0.1464 0.4612 0.2016 1"/>
    </body>
    <body name="ent35" mocap="true" pos="0.339 2.7489 1.0065" euler="0 0 -1.5708">
      <geom name="ent35_box" type="box" pos="0 0 -50" size="0.0335 0.0335 0.0865" rgba="0.4238 0.7468 0.3369 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 0" size="0.0335 0.0335 0.0865" rgba="0.4238 0.7468 0.3369 1"/>
    </body>
    <body name="ent36" mocap="true" pos="1.8083 0.273 0.981" euler="0 0 0">
      <geom name="ent36_box" type="box" pos="0 0 0" size="0.1275 0.061 0.061" rgba="0.8761 0.7173 0.334 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 -50" size="0.1275 0.061 0.061" rgba="0.8761 0.7173 0.334 1"/>
    </body>
    <body name="ent37" mocap="true" pos="3.8 4.0905 1.001" euler="0 0 3.1416">
      <geom name="ent37_box" type="box" pos="0 0 0" size="0.117 0.117 0.081" rgba="0.446 0.5228 0.5065 1"/>
      <geom name="ent37_ell" type="ellipsoid" pos="0 0 -50" size="0.117 0.117 0.081" rgba="0.446 0.5228 0.5065 1"/>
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
    <text name="lacma.seed" data="24"/>
    <text name="lacma.size" data="5 4.25"/>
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
    <text name="lacma.ent15" data="Faucet on=ent01 spot=0"/>
    <text name="lacma.ent16" data="Apple on=ent10 spot=1"/>
    <text name="lacma.ent17" data="Bowl on=ent04 spot=4"/>
    <text name="lacma.ent18" data="Mug on=ent00 spot=4"/>
    <text name="lacma.ent19" data="Knife on=ent04 spot=1"/>
    <text name="lacma.ent20" data="Potato on=ent00 spot=0"/>
    <text name="lacma.ent21" data="Plate on=ent00 spot=2"/>
    <text name="lacma.ent22" data="Egg on=ent03 spot=4"/>
    <text name="lacma.ent23" data="Bowl on=ent04 spot=3"/>
    <text name="lacma.ent24" data="Knife on=ent04 spot=0"/>
    <text name="lacma.ent25" data="Fork on=ent13 spot=0"/>
    <text name="lacma.ent26" data="Pot on=ent03 spot=0"/>
    <text name="lacma.ent27" data="Bowl on=ent03 spot=3"/>
    <text name="lacma.ent28" data="Pot on=ent03 spot=1"/>
    <text name="lacma.ent29" data="Fork on=ent14 spot=2"/>
    <text name="lacma.ent30" data="SaltShaker on=ent03 spot=2"/>
    <text name="lacma.ent31" data="Apple on=ent10 spot=2"/>
    <text name="lacma.ent32" data="Mug on=ent12 spot=1"/>
    <text name="lacma.ent33" data="Fork on=ent04 spot=2"/>
    <text name="lacma.ent34" data="WineBottle on=ent04 spot=5"/>
    <text name="lacma.ent35" data="SoapBottle on=ent00 spot=1"/>
    <text name="lacma.ent36" data="Bread on=ent03 spot=5"/>
    <text name="lacma.ent37" data="Pot on=ent02 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.25 1 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
