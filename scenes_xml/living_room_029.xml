<mujoco model="living_room_029">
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
    <light name="sun" directional="true" pos="2.625 2.875 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.625 2.875 0" size="0 0 0.05" rgba="0.5779 0.4728 0.2804 1"/>
    <geom name="wall_s" type="box" pos="2.625 -0.05 1.3" size="2.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8019 0.8991 0.8089 1"/>
    <geom name="wall_n" type="box" pos="2.625 5.8 1.3" size="2.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8019 0.8991 0.8089 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.875 1.3" size="0.05 2.875 1.3" contype="0" conaffinity="1" rgba="0.8019 0.8991 0.8089 1"/>
    <geom name="wall_e" type="box" pos="5.3 2.875 1.3" size="0.05 2.875 1.3" contype="0" conaffinity="1" rgba="0.8019 0.8991 0.8089 1"/>
    <geom name="ceiling" type="box" pos="2.625 2.875 2.65" size="2.725 2.975 0.05" group="1" rgba="0.842 0.9441 0.8494 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.9 5.331 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="0.9315 0.319 0.225" rgba="0.3187 0.383 0.6217 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.319 0.4" size="0.9315 0.1 0.4" rgba="0.255 0.3064 0.4974 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="0.9315 0.419 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="5.054 4.4 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.6095 0.196 0.255" rgba="0.2699 0.1976 0.2866 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.6095 0.196 0.02" rgba="0.2159 0.1581 0.2293 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.6095 0.196 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="2.65 1.7 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.514 0.3085 0.025" rgba="0.4027 0.2944 0.2058 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.3084 0.1851 0.2" rgba="0.3221 0.2355 0.1646 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.514 0.3085 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.263 3.15 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.263 0.263 0.025" rgba="0.5691 0.386 0.2534 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1578 0.1578 0.275" rgba="0.4553 0.3088 0.2027 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.263 0.263 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.45 0.192 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.4935 0.192 0.58" rgba="0.597 0.5142 0.3422 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.4935 0.192 0.02" rgba="0.4776 0.4113 0.2737 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.4935 0.192 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.2775 1.35 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.43" size="0.611 0.2775 0.43" rgba="0.3922 0.216 0.2348 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.88" size="0.611 0.2775 0.02" rgba="0.3137 0.1728 0.1878 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.45" size="0.611 0.2775 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.9 0.2 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.26" size="0.2 0.2 0.26" rgba="0.3628 0.2937 0.2858 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.535" size="0.18 0.18 0.015" rgba="0.2902 0.235 0.2286 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.275" size="0.2 0.2 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="0.233 4.9 0" euler="0 0 -1.5708">
      <geom name="ent07_v0" type="box" pos="0 0 0.575" size="0.233 0.233 0.025" rgba="0.5712 0.4958 0.2376 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.275" size="0.1398 0.1398 0.275" rgba="0.4569 0.3966 0.19 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.3" size="0.233 0.233 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent08" pos="2.6 3.35 0" euler="0 0 1.5708">
      <geom name="ent08_v0" type="box" pos="0 0 0.19" size="0.2655 0.2655 0.19" rgba="0.5431 0.4776 0.5293 1"/>
      <geom name="ent08_v1" type="box" pos="0 0 0.4" size="0.2655 0.2655 0.02" rgba="0.4345 0.3821 0.4234 1"/>
      <geom name="ent08_col" type="box" pos="0 0 0.21" size="0.2655 0.2655 0.21" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent09" pos="0 0 -50" euler="0 0 0">
      <geom name="ent09_v0" type="box" pos="0 0 0.13" size="0.15 0.15 0.13" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent09_v1" type="box" pos="0 0 0.28" size="0.15 0.15 0.02" rgba="0.4 0.4 0.4 1"/>
      <geom name="ent09_col" type="box" pos="0 0 0.15" size="0.15 0.15 0.15" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent10" pos="5.016 1.2 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.219 0.425" size="0.281 0.015 0.425" rgba="0.5559 0.5259 0.4172 1"/>
      <geom name="ent10_left" type="box" pos="-0.266 0 0.425" size="0.015 0.234 0.425" rgba="0.5559 0.5259 0.4172 1"/>
      <geom name="ent10_right" type="box" pos="0.266 0 0.425" size="0.015 0.234 0.425" rgba="0.5559 0.5259 0.4172 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.251 0.204 0.015" rgba="0.5559 0.5259 0.4172 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.251 0.204 0.015" rgba="0.5559 0.5259 0.4172 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.281 0.234 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.281 0.234 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.05" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.281 0.015 0.425" size="0.281 0.015 0.425" rgba="0.4725 0.447 0.3546 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="0.85 5.5355 0" euler="0 0 3.1416">
      <geom name="ent11_back" type="box" pos="0 -0.1995 0.275" size="0.2145 0.015 0.275" rgba="0.4259 0.3388 0.4245 1"/>
      <geom name="ent11_left" type="box" pos="-0.1995 0 0.275" size="0.015 0.2145 0.275" rgba="0.4259 0.3388 0.4245 1"/>
      <geom name="ent11_right" type="box" pos="0.1995 0 0.275" size="0.015 0.2145 0.275" rgba="0.4259 0.3388 0.4245 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.535" size="0.1845 0.1845 0.015" rgba="0.4259 0.3388 0.4245 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.1845 0.1845 0.015" rgba="0.4259 0.3388 0.4245 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.275" size="0.2145 0.2145 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2145 0.2145 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.21" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2145 0.015 0.275" size="0.2145 0.015 0.275" rgba="0.362 0.288 0.3608 1" mass="1"/>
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
    <body name="ent13" pos="5.001 0.45 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.234 0.35" size="0.274 0.015 0.35" rgba="0.5724 0.3787 0.2363 1"/>
      <geom name="ent13_left" type="box" pos="-0.259 0 0.35" size="0.015 0.249 0.35" rgba="0.5724 0.3787 0.2363 1"/>
      <geom name="ent13_right" type="box" pos="0.259 0 0.35" size="0.015 0.249 0.35" rgba="0.5724 0.3787 0.2363 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.244 0.219 0.015" rgba="0.5724 0.3787 0.2363 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.244 0.219 0.015" rgba="0.5724 0.3787 0.2363 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.274 0.249 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.264 0.35" size="0.274 0.015 0.35" rgba="0.4865 0.3219 0.2009 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.214 0.219 0.015" rgba="0.4007 0.2651 0.1654 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="0.239 5.511 0.773" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.169 0.169 0.773" rgba="0.9166 0.7801 0.6329 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.169 0.169 0.773" rgba="0.9166 0.7801 0.6329 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.279 5.0715 0.578" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1795 0.154 0.128" rgba="0.7779 0.6284 0.4121 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1795 0.154 0.128" rgba="0.7779 0.6284 0.4121 1"/>
    </body>
    <body name="ent17" mocap="true" pos="2.9927 1.8542 0.4625" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0255 0.0915 0.0125" rgba="0.199 0.1611 0.1446 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0255 0.0915 0.0125" rgba="0.199 0.1611 0.1446 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.121 0.288 1.2105" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0365 0.021 0.0105" rgba="0.9136 0.6796 0.2953 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0365 0.021 0.0105" rgba="0.9136 0.6796 0.2953 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.45 0.288 1.205" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.044 0.0285 0.005" rgba="0.2231 0.5335 0.7531 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.044 0.0285 0.005" rgba="0.2231 0.5335 0.7531 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.4383 3.0185 0.7345" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0675 0.0675 0.1345" rgba="0.2535 0.5491 0.5967 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0675 0.0675 0.1345" rgba="0.2535 0.5491 0.5967 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.1387 1.7573 0.9055" euler="0 0 -1.5708">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.0445 0.029 0.0055" rgba="0.2007 0.5702 0.8066 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.0445 0.029 0.0055" rgba="0.2007 0.5702 0.8066 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.0877 3.0185 0.646" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.092 0.0555 0.046" rgba="0.616 0.7835 0.8293 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.092 0.0555 0.046" rgba="0.616 0.7835 0.8293 1"/>
    </body>
    <body name="ent23" mocap="true" pos="5.054 4.9079 0.555" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.0435 0.028 0.005" rgba="0.2617 0.4934 0.781 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.0435 0.028 0.005" rgba="0.2617 0.4934 0.781 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.3073 1.5458 0.599" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0745 0.0745 0.149" rgba="0.3547 0.6486 0.5742 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0745 0.0745 0.149" rgba="0.3547 0.6486 0.5742 1"/>
    </body>
    <body name="ent25" mocap="true" pos="5.054 4.5016 0.5635" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0265 0.096 0.0135" rgba="0.1864 0.1019 0.18 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0265 0.096 0.0135" rgba="0.1864 0.1019 0.18 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.263 3.2815 0.6715" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0355 0.0355 0.0715" rgba="0.98 0.871 0.7871 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0355 0.0355 0.0715" rgba="0.98 0.871 0.7871 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.779 0.288 1.2495" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.099 0.0595 0.0495" rgba="0.5232 0.7494 0.8187 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.099 0.0595 0.0495" rgba="0.5232 0.7494 0.8187 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.279 5.3905 0.5685" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.166 0.1425 0.1185" rgba="0.8198 0.5418 0.3661 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.166 0.1425 0.1185" rgba="0.8198 0.5418 0.3661 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.263 3.0185 0.7215" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0585 0.0585 0.1215" rgba="0.7412 0.7608 0.6331 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0585 0.0585 0.1215" rgba="0.7412 0.7608 0.6331 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.1165 5.0553 0.667" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.0335 0.0335 0.067" rgba="0.98 0.967 0.8046 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.0335 0.0335 0.067" rgba="0.98 0.967 0.8046 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.3495 4.9 0.647" euler="0 0 -1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.0945 0.0565 0.047" rgba="0.5625 0.6749 0.8377 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.0945 0.0565 0.047" rgba="0.5625 0.6749 0.8377 1"/>
    </body>
    <body name="ent32" mocap="true" pos="2.121 0.096 1.21" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.0355 0.02 0.01" rgba="0.897 0.7699 0.2681 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.0355 0.02 0.01" rgba="0.897 0.7699 0.2681 1"/>
    </body>
    <body name="ent33" mocap="true" pos="5.054 4.0953 0.5615" euler="0 0 1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.023 0.0825 0.0115" rgba="0.1566 0.1273 0.0997 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.023 0.0825 0.0115" rgba="0.1566 0.1273 0.0997 1"/>
    </body>
    <body name="ent34" mocap="true" pos="2.779 0.096 1.33" euler="0 0 0">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.0625 0.0625 0.13" rgba="0.8247 0.7717 0.6016 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.0625 0.0625 0.13" rgba="0.8247 0.7717 0.6016 1"/>
    </body>
    <body name="ent35" mocap="true" pos="0.4163 0.9427 0.921" euler="0 0 -1.5708">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.116 0.0845 0.021" rgba="0.6016 0.2723 0.2274 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.116 0.0845 0.021" rgba="0.6016 0.2723 0.2274 1"/>
    </body>
    <body name="ent36" mocap="true" pos="0.3495 4.7447 0.6635" euler="0 0 -1.5708">
      <geom name="ent36_box" type="box" pos="0 0 -50" size="0.032 0.032 0.0635" rgba="0.9475 0.9649 0.7138 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 0" size="0.032 0.032 0.0635" rgba="0.9475 0.9649 0.7138 1"/>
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
    <text name="lacma.room_type" data="living_room"/>
    <text name="lacma.seed" data="29"/>
    <text name="lacma.size" data="5.25 5.75"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="Dresser"/>
    <text name="lacma.ent06" data="GarbageCan"/>
    <text name="lacma.ent07" data="SideTable"/>
    <text name="lacma.ent08" data="Ottoman"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent11" data="Safe"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent00 spot=2"/>
    <text name="lacma.ent17" data="RemoteControl on=ent02 spot=2"/>
    <text name="lacma.ent18" data="KeyChain on=ent04 spot=1"/>
    <text name="lacma.ent19" data="CreditCard on=ent04 spot=0"/>
    <text name="lacma.ent20" data="Vase on=ent03 spot=1"/>
    <text name="lacma.ent21" data="CreditCard on=ent05 spot=4"/>
    <text name="lacma.ent22" data="TissueBox on=ent03 spot=5"/>
    <text name="lacma.ent23" data="CreditCard on=ent01 spot=5"/>
    <text name="lacma.ent24" data="Vase on=ent02 spot=4"/>
    <text name="lacma.ent25" data="RemoteControl on=ent01 spot=1"/>
    <text name="lacma.ent26" data="Candle on=ent03 spot=2"/>
    <text name="lacma.ent27" data="TissueBox on=ent04 spot=2"/>
    <text name="lacma.ent28" data="Box on=ent00 spot=5"/>
    <text name="lacma.ent29" data="Statue on=ent03 spot=3"/>
    <text name="lacma.ent30" data="Candle on=ent07 spot=4"/>
    <text name="lacma.ent31" data="TissueBox on=ent07 spot=0"/>
    <text name="lacma.ent32" data="KeyChain on=ent04 spot=4"/>
    <text name="lacma.ent33" data="RemoteControl on=ent01 spot=2"/>
    <text name="lacma.ent34" data="Statue on=ent04 spot=5"/>
    <text name="lacma.ent35" data="Book on=ent05 spot=2"/>
    <text name="lacma.ent36" data="Candle on=ent07 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="4.25 2.75 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
