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
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.281 0.015 0.425" size="0.281 0.015 0.425" rgba="0.4725 0.447 0.3546 1"/>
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
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2145 0.015 0.275" size="0.2145 0.015 0.275" rgba="0.362 0.288 0.3608 1"/>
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
    <body name="ent13" pos="5.001 0.45 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.234 0.35" size="0.274 0.015 0.35" rgba="0.5724 0.3787 0.2363 1"/>
      <geom name="ent13_left" type="box" pos="-0.259 0 0.35" size="0.015 0.249 0.35" rgba="0.5724 0.3787 0.2363 1"/>
      <geom name="ent13_right" type="box" pos="0.259 0 0.35" size="0.015 0.249 0.35" rgba="0.5724 0.3787 0.2363 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.244 0.219 0.015" rgba="0.5724 0.3787 0.2363 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.244 0.219 0.015" rgba="0.5724 0.3787 0.2363 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.274 0.249 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.264 0.35" size="0.274 0.015 0.35" rgba="0.4865 0.3219 0.2009 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.214 0.219 0.015" rgba="0.4007 0.2651 0.1654 1"/>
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
    <body name="ent15" mocap="true" pos="0.239 0.239 0.773" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.169 0.169 0.773" rgba="0.8357 0.8666 0.6301 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.169 0.169 0.773" rgba="0.8357 0.8666 0.6301 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.256 1.8885 0.5725" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1715 0.147 0.1225" rgba="0.7534 0.6279 0.4284 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1715 0.147 0.1225" rgba="0.7534 0.6279 0.4284 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.406 3.293 0.6125" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.0255 0.0915 0.0125" rgba="0.1332 0.199 0.1811 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.0255 0.0915 0.0125" rgba="0.1332 0.199 0.1811 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.435 0.859 0.91" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.035 0.02 0.01" rgba="0.86 0.8136 0.2296 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.035 0.02 0.01" rgba="0.86 0.8136 0.2296 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.435 1.841 0.905" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0425 0.0275 0.005" rgba="0.2262 0.5231 0.8335 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0425 0.0275 0.005" rgba="0.2262 0.5231 0.8335 1"/>
    </body>
    <body name="ent20" mocap="true" pos="4.978 4.4 0.682" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.066 0.066 0.132" rgba="0.3486 0.5535 0.5491 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.066 0.066 0.132" rgba="0.3486 0.5535 0.5491 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.65 1.8885 0.455" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.0425 0.0275 0.005" rgba="0.24 0.5007 0.8702 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.0425 0.0275 0.005" rgba="0.24 0.5007 0.8702 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.346 4.9 0.6505" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.101 0.0605 0.0505" rgba="0.5646 0.766 0.8835 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.101 0.0605 0.0505" rgba="0.5646 0.766 0.8835 1"/>
    </body>
    <body name="ent23" mocap="true" pos="5.1 0.45 0.095" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.0415 0.027 0.005" rgba="0.2149 0.5617 0.7934 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.0415 0.027 0.005" rgba="0.2149 0.5617 0.7934 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.0885 5.53 0.5085" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.2195 0.171 0.0585" rgba="0.9509 0.7702 0.6547 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.2195 0.171 0.0585" rgba="0.9509 0.7702 0.6547 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.12 1.35 1.0485" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0745 0.0745 0.1485" rgba="0.2742 0.6552 0.6664 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0745 0.0745 0.1485" rgba="0.2742 0.6552 0.6664 1"/>
    </body>
    <body name="ent26" mocap="true" pos="4.978 4.8895 0.562" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.0245 0.088 0.012" rgba="0.1343 0.075 0.1907 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.0245 0.088 0.012" rgba="0.1343 0.075 0.1907 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.8235 0.12 1.2675" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0335 0.0335 0.0675" rgba="0.98 0.8925 0.6732 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0335 0.0335 0.0675" rgba="0.98 0.8925 0.6732 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.45 0.12 1.25" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.1 0.06 0.05" rgba="0.5596 0.7299 0.9198 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.1 0.06 0.05" rgba="0.5596 0.7299 0.9198 1"/>
    </body>
    <body name="ent29" mocap="true" pos="2.9 5.53 0.566" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.1625 0.139 0.116" rgba="0.7161 0.5788 0.3912 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.1625 0.139 0.116" rgba="0.7161 0.5788 0.3912 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.12 3.15 0.7345" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0645 0.0645 0.1345" rgba="0.8135 0.6651 0.6654 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0645 0.0645 0.1345" rgba="0.8135 0.6651 0.6654 1"/>
    </body>
    <body name="ent31" mocap="true" pos="2.0885 5.132 0.516" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.247 0.192 0.066" rgba="0.967 0.8546 0.5545 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.247 0.192 0.066" rgba="0.967 0.8546 0.5545 1"/>
    </body>
    <body name="ent32" mocap="true" pos="3.044 1.8885 0.5165" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.0335 0.0335 0.0665" rgba="0.9377 0.9098 0.7154 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.0335 0.0335 0.0665" rgba="0.9377 0.9098 0.7154 1"/>
    </body>
    <body name="ent33" mocap="true" pos="0.406 3.15 0.653" euler="0 0 -1.5708">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.106 0.0635 0.053" rgba="0.6199 0.7181 0.7839 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.106 0.0635 0.053" rgba="0.6199 0.7181 0.7839 1"/>
    </body>
    <body name="ent34" mocap="true" pos="0.9145 5.471 0.0405" euler="0 0 3.1416">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.0365 0.021 0.0105" rgba="0.8097 0.7806 0.3557 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.0365 0.021 0.0105" rgba="0.8097 0.7806 0.3557 1"/>
    </body>
    <body name="ent35" mocap="true" pos="3.044 1.5115 0.4635" euler="0 0 0">
      <geom name="ent35_box" type="box" pos="0 0 0" size="0.0275 0.0985 0.0135" rgba="0.1917 0.1216 0.1825 1"/>
      <geom name="ent35_ell" type="ellipsoid" pos="0 0 -50" size="0.0275 0.0985 0.0135" rgba="0.1917 0.1216 0.1825 1"/>
    </body>
    <body name="ent36" mocap="true" pos="0.12 0.859 1.025" euler="0 0 -1.5708">
      <geom name="ent36_box" type="box" pos="0 0 0" size="0.06 0.06 0.125" rgba="0.7274 0.626 0.6485 1"/>
      <geom name="ent36_ell" type="ellipsoid" pos="0 0 -50" size="0.06 0.06 0.125" rgba="0.7274 0.626 0.6485 1"/>
    </body>
    <body name="ent37" mocap="true" pos="0.12 4.787 0.62" euler="0 0 -1.5708">
      <geom name="ent37_box" type="box" pos="0 0 0" size="0.1095 0.08 0.02" rgba="0.6649 0.1638 0.2095 1"/>
      <geom name="ent37_ell" type="ellipsoid" pos="0 0 -50" size="0.1095 0.08 0.02" rgba="0.6649 0.1638 0.2095 1"/>
    </body>
    <body name="ent38" mocap="true" pos="0.12 3.293 0.6725" euler="0 0 -1.5708">
      <geom name="ent38_box" type="box" pos="0 0 -50" size="0.036 0.036 0.0725" rgba="0.98 0.9342 0.7168 1"/>
      <geom name="ent38_ell" type="ellipsoid" pos="0 0 0" size="0.036 0.036 0.0725" rgba="0.98 0.9342 0.7168 1"/>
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
    <text name="lacma.ent16" data="Box on=ent02 spot=1"/>
    <text name="lacma.ent17" data="RemoteControl on=ent03 spot=1"/>
    <text name="lacma.ent18" data="KeyChain on=ent05 spot=2"/>
    <text name="lacma.ent19" data="CreditCard on=ent05 spot=1"/>
    <text name="lacma.ent20" data="Vase on=ent01 spot=0"/>
    <text name="lacma.ent21" data="CreditCard on=ent02 spot=0"/>
    <text name="lacma.ent22" data="TissueBox on=ent07 spot=0"/>
    <text name="lacma.ent23" data="CreditCard on=ent13 spot=3"/>
    <text name="lacma.ent24" data="Pillow on=ent00 spot=5"/>
    <text name="lacma.ent25" data="Vase on=ent05 spot=3"/>
    <text name="lacma.ent26" data="RemoteControl on=ent01 spot=2"/>
    <text name="lacma.ent27" data="Candle on=ent04 spot=5"/>
    <text name="lacma.ent28" data="TissueBox on=ent04 spot=3"/>
    <text name="lacma.ent29" data="Box on=ent00 spot=3"/>
    <text name="lacma.ent30" data="Statue on=ent03 spot=3"/>
    <text name="lacma.ent31" data="Pillow on=ent00 spot=2"/>
    <text name="lacma.ent32" data="Candle on=ent02 spot=2"/>
    <text name="lacma.ent33" data="TissueBox on=ent03 spot=0"/>
    <text name="lacma.ent34" data="KeyChain on=ent11 spot=1"/>
    <text name="lacma.ent35" data="RemoteControl on=ent02 spot=5"/>
    <text name="lacma.ent36" data="Statue on=ent05 spot=5"/>
    <text name="lacma.ent37" data="Book on=ent07 spot=5"/>
    <text name="lacma.ent38" data="Candle on=ent03 spot=4"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.75 3.5 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
