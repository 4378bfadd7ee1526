<mujoco model="bedroom_017">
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
    <light name="sun" directional="true" pos="2.25 2.75 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.25 2.75 0" size="0 0 0.05" rgba="0.573 0.481 0.3976 1"/>
    <geom name="wall_s" type="box" pos="2.25 -0.05 1.3" size="2.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.8147 0.8831 0.761 1"/>
    <geom name="wall_n" type="box" pos="2.25 5.55 1.3" size="2.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.8147 0.8831 0.761 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.75 1.3" size="0.05 2.75 1.3" contype="0" conaffinity="1" rgba="0.8147 0.8831 0.761 1"/>
    <geom name="wall_e" type="box" pos="4.55 2.75 1.3" size="0.05 2.75 1.3" contype="0" conaffinity="1" rgba="0.8147 0.8831 0.761 1"/>
    <geom name="ceiling" type="box" pos="2.25 2.75 2.65" size="2.35 2.85 0.05" group="1" rgba="0.8554 0.9273 0.799 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.65 4.435 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.852 1.015 0.3" rgba="0.8007 0.8642 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -1.015 0.5" size="0.852 0.05 0.5" rgba="0.6406 0.6913 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.852 1.065 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.297 3.6 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.5935 0.297 0.025" rgba="0.5486 0.4174 0.2138 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.3561 0.1782 0.35" rgba="0.4388 0.3339 0.1711 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.5935 0.297 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="4.2715 3.65 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.5025 0.2285 0.43" rgba="0.409 0.2223 0.1259 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.5025 0.2285 0.02" rgba="0.3272 0.1778 0.1007 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.5025 0.2285 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.45 0.215 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.215 0.215 0.025" rgba="0.6517 0.4216 0.2702 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.129 0.129 0.275" rgba="0.5214 0.3373 0.2161 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.215 0.215 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.152 2.45 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.3905 0.152 0.58" rgba="0.628 0.58 0.4713 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.3905 0.152 0.02" rgba="0.5024 0.464 0.3771 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.3905 0.152 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.1745 5.25 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1745 0.1745 0.26" rgba="0.2526 0.3414 0.3283 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.157 0.157 0.015" rgba="0.202 0.2731 0.2627 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1745 0.1745 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="2.8 0.439 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0.1 0.225" size="0.439 0.339 0.225" rgba="0.6643 0.2684 0.3388 1"/>
      <geom name="ent06_v1" type="box" pos="0 -0.339 0.4" size="0.439 0.1 0.4" rgba="0.5314 0.2147 0.2711 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.4" size="0.439 0.439 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="1 0.238 0" euler="0 0 0">
      <geom name="ent07_v0" type="box" pos="0 0 0.575" size="0.238 0.238 0.025" rgba="0.6798 0.4936 0.2256 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.275" size="0.1428 0.1428 0.275" rgba="0.5438 0.3949 0.1805 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.3" size="0.238 0.238 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="4.249 0.9 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.236 0.425" size="0.301 0.015 0.425" rgba="0.5975 0.4821 0.3162 1"/>
      <geom name="ent10_left" type="box" pos="-0.286 0 0.425" size="0.015 0.251 0.425" rgba="0.5975 0.4821 0.3162 1"/>
      <geom name="ent10_right" type="box" pos="0.286 0 0.425" size="0.015 0.251 0.425" rgba="0.5975 0.4821 0.3162 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.271 0.221 0.015" rgba="0.5975 0.4821 0.3162 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.271 0.221 0.015" rgba="0.5975 0.4821 0.3162 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.301 0.251 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.301 0.251 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.35" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.301 0.015 0.425" size="0.301 0.015 0.425" rgba="0.5079 0.4098 0.2688 1" mass="1"/>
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
    <body name="ent13" pos="1.55 0.23 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.215 0.35" size="0.253 0.015 0.35" rgba="0.4905 0.4848 0.303 1"/>
      <geom name="ent13_left" type="box" pos="-0.238 0 0.35" size="0.015 0.23 0.35" rgba="0.4905 0.4848 0.303 1"/>
      <geom name="ent13_right" type="box" pos="0.238 0 0.35" size="0.015 0.23 0.35" rgba="0.4905 0.4848 0.303 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.223 0.2 0.015" rgba="0.4905 0.4848 0.303 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.223 0.2 0.015" rgba="0.4905 0.4848 0.303 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.253 0.23 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.245 0.35" size="0.253 0.015 0.35" rgba="0.4169 0.4121 0.2575 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.193 0.2 0.015" rgba="0.3434 0.3394 0.2121 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="4.3857 3.65 1.123" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.109 0.109 0.223" rgba="0.9567 0.8807 0.5564 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.109 0.109 0.223" rgba="0.9567 0.8807 0.5564 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.45 0.3225 0.62" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1105 0.0805 0.02" rgba="0.6287 0.1359 0.2765 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1105 0.0805 0.02" rgba="0.6287 0.1359 0.2765 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.228 2.7103 1.2075" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.039 0.073 0.0075" rgba="0.0225 0.0305 0.1018 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.039 0.073 0.0075" rgba="0.0225 0.0305 0.1018 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.119 0.0793 0.656" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.051 0.051 0.056" rgba="0.8687 0.9643 0.8531 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.051 0.051 0.056" rgba="0.8687 0.9643 0.8531 1"/>
    </body>
    <body name="ent19" mocap="true" pos="4.3857 3.985 0.9515" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.0615 0.036 0.0515" rgba="0.876 0.3085 0.2675 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.0615 0.036 0.0515" rgba="0.876 0.3085 0.2675 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.4455 3.2043 0.7545" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.077 0.0045 0.0045" rgba="0.98 0.7841 0.0852 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.077 0.0045 0.0045" rgba="0.98 0.7841 0.0852 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.1485 3.6 0.7555" euler="0 0 -1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.063 0.063 0.0055" rgba="0.7833 0.7935 0.9316 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.063 0.063 0.0055" rgba="0.7833 0.7935 0.9316 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.228 2.45 1.3125" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.054 0.054 0.1125" rgba="0.7878 0.6884 0.5376 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.054 0.054 0.1125" rgba="0.7878 0.6884 0.5376 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.4455 3.6 0.8725" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.172 0.1475 0.1225" rgba="0.7603 0.6638 0.391 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.172 0.1475 0.1225" rgba="0.7603 0.6638 0.391 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.881 0.238 0.7415" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.071 0.071 0.1415" rgba="0.3035 0.6586 0.5412 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.071 0.071 0.1415" rgba="0.3035 0.6586 0.5412 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.224 5.0617 0.6585" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.2195 0.1705 0.0585" rgba="0.8849 0.7981 0.672 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.2195 0.1705 0.0585" rgba="0.8849 0.7981 0.672 1"/>
    </body>
    <body name="ent26" mocap="true" pos="4.1573 3.65 0.908" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.042 0.079 0.008" rgba="0.1025 0.0399 0.0446 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.042 0.079 0.008" rgba="0.1025 0.0399 0.0446 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.45 0.1075 0.605" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.086 0.005 0.005" rgba="0.9675 0.7222 0.086 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.086 0.005 0.005" rgba="0.9675 0.7222 0.086 1"/>
    </body>
    <body name="ent28" mocap="true" pos="3.076 4.385 0.6155" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.175 0.1235 0.0155" rgba="0.3679 0.3683 0.3874 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.175 0.1235 0.0155" rgba="0.3679 0.3683 0.3874 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0 0 -50" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0 0 -50" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.15 0.15 0.15" rgba="0.5 0.5 0.5 1"/>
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
    <text name="lacma.room_type" data="bedroom"/>
    <text name="lacma.seed" data="17"/>
    <text name="lacma.size" data="4.5 5.5"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="ArmChair"/>
    <text name="lacma.ent07" data="SideTable"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent02 spot=3"/>
    <text name="lacma.ent16" data="Book on=ent03 spot=0"/>
    <text name="lacma.ent17" data="CellPhone on=ent04 spot=1"/>
    <text name="lacma.ent18" data="Mug on=ent07 spot=5"/>
    <text name="lacma.ent19" data="AlarmClock on=ent02 spot=5"/>
    <text name="lacma.ent20" data="Pencil on=ent01 spot=2"/>
    <text name="lacma.ent21" data="CD on=ent01 spot=3"/>
    <text name="lacma.ent22" data="Statue on=ent04 spot=0"/>
    <text name="lacma.ent23" data="Box on=ent01 spot=0"/>
    <text name="lacma.ent24" data="Vase on=ent07 spot=2"/>
    <text name="lacma.ent25" data="Pillow on=ent00 spot=5"/>
    <text name="lacma.ent26" data="CellPhone on=ent02 spot=0"/>
    <text name="lacma.ent27" data="Pencil on=ent03 spot=3"/>
    <text name="lacma.ent28" data="Laptop on=ent00 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="3.75 2 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
