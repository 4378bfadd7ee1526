<mujoco model="living_room_023">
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
    <light name="sun" directional="true" pos="3.125 2.75 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.125 2.75 0" size="0 0 0.05" rgba="0.5318 0.4404 0.3085 1"/>
    <geom name="wall_s" type="box" pos="3.125 -0.05 1.3" size="3.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.873 0.8371 0.8293 1"/>
    <geom name="wall_n" type="box" pos="3.125 5.55 1.3" size="3.225 0.05 1.3" contype="0" conaffinity="1" rgba="0.873 0.8371 0.8293 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.75 1.3" size="0.05 2.75 1.3" contype="0" conaffinity="1" rgba="0.873 0.8371 0.8293 1"/>
    <geom name="wall_e" type="box" pos="6.3 2.75 1.3" size="0.05 2.75 1.3" contype="0" conaffinity="1" rgba="0.873 0.8371 0.8293 1"/>
    <geom name="ceiling" type="box" pos="3.125 2.75 2.65" size="3.225 2.85 0.05" group="1" rgba="0.9167 0.879 0.8708 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.65 4.988 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.225" size="1.1385 0.412 0.225" rgba="0.317 0.3855 0.6618 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.412 0.4" size="1.1385 0.1 0.4" rgba="0.2536 0.3084 0.5294 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.4" size="1.1385 0.512 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.2045 0.95 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.255" size="0.637 0.2045 0.255" rgba="0.2824 0.1762 0.3342 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.53" size="0.637 0.2045 0.02" rgba="0.2259 0.141 0.2673 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.275" size="0.637 0.2045 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="4.3 1.55 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.425" size="0.4365 0.262 0.025" rgba="0.4699 0.2477 0.1859 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.2" size="0.2619 0.1572 0.2" rgba="0.376 0.1981 0.1488 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.225" size="0.4365 0.262 0.225" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="6.0325 1.05 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2175 0.2175 0.025" rgba="0.6491 0.4718 0.2764 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1305 0.1305 0.275" rgba="0.5193 0.3774 0.2211 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2175 0.2175 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.4445 4.45 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0.1 0.225" size="0.4445 0.3445 0.225" rgba="0.5702 0.2774 0.3459 1"/>
      <geom name="ent04_v1" type="box" pos="0 -0.3445 0.4" size="0.4445 0.1 0.4" rgba="0.4562 0.2219 0.2767 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.4" size="0.4445 0.4445 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="2 5.347 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.58" size="0.394 0.153 0.58" rgba="0.6597 0.6227 0.3941 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.18" size="0.394 0.153 0.02" rgba="0.5278 0.4981 0.3153 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.6" size="0.394 0.153 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="5.9645 2.7 0" euler="0 0 1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.43" size="0.628 0.2855 0.43" rgba="0.4722 0.3404 0.2582 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 0.88" size="0.628 0.2855 0.02" rgba="0.3778 0.2723 0.2066 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.45" size="0.628 0.2855 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent07" pos="1.3 5.3325 0" euler="0 0 3.1416">
      <geom name="ent07_v0" type="box" pos="0 0 0.26" size="0.1675 0.1675 0.26" rgba="0.2462 0.3163 0.3065 1"/>
      <geom name="ent07_v1" type="box" pos="0 0 0.535" size="0.1508 0.1508 0.015" rgba="0.1969 0.253 0.2452 1"/>
      <geom name="ent07_col" type="box" pos="0 0 0.275" size="0.1675 0.1675 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent08" pos="5.9975 3.95 0" euler="0 0 1.5708">
      <geom name="ent08_v0" type="box" pos="0 0 0.575" size="0.2525 0.2525 0.025" rgba="0.6339 0.4438 0.3203 1"/>
      <geom name="ent08_v1" type="box" pos="0 0 0.275" size="0.1515 0.1515 0.275" rgba="0.5071 0.355 0.2562 1"/>
      <geom name="ent08_col" type="box" pos="0 0 0.3" size="0.2525 0.2525 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent09" pos="0 0 -50" euler="0 0 0">
      <geom name="ent09_v0" type="box" pos="0 0 0.13" size="0.15 0.15 0.13" rgba="0.5 0.5 0.5 1"/>
      <geom name="ent09_v1" type="box" pos="0 0 0.28" size="0.15 0.15 0.02" rgba="0.4 0.4 0.4 1"/>
      <geom name="ent09_col" type="box" pos="0 0 0.15" size="0.15 0.15 0.15" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent10" pos="0.247 2.15 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.232 0.425" size="0.2965 0.015 0.425" rgba="0.6961 0.4419 0.3849 1"/>
      <geom name="ent10_left" type="box" pos="-0.2815 0 0.425" size="0.015 0.247 0.425" rgba="0.6961 0.4419 0.3849 1"/>
      <geom name="ent10_right" type="box" pos="0.2815 0 0.425" size="0.015 0.247 0.425" rgba="0.6961 0.4419 0.3849 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2665 0.217 0.015" rgba="0.6961 0.4419 0.3849 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2665 0.217 0.015" rgba="0.6961 0.4419 0.3849 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.2965 0.247 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2965 0.247 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.28" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2965 0.015 0.425" size="0.2965 0.015 0.425" rgba="0.5917 0.3756 0.3271 1" mass="1"/>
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
    <body name="ent13" pos="0.214 3.7 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.199 0.35" size="0.2355 0.015 0.35" rgba="0.5221 0.3959 0.3759 1"/>
      <geom name="ent13_left" type="box" pos="-0.2205 0 0.35" size="0.015 0.214 0.35" rgba="0.5221 0.3959 0.3759 1"/>
      <geom name="ent13_right" type="box" pos="0.2205 0 0.35" size="0.015 0.214 0.35" rgba="0.5221 0.3959 0.3759 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2055 0.184 0.015" rgba="0.5221 0.3959 0.3759 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2055 0.184 0.015" rgba="0.5221 0.3959 0.3759 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2355 0.214 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.229 0.35" size="0.2355 0.015 0.35" rgba="0.4438 0.3365 0.3195 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.1755 0.184 0.015" rgba="0.3655 0.2771 0.2631 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="5.9965 0.2535 0.838" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1835 0.1835 0.838" rgba="0.7865 0.8164 0.5947 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1835 0.1835 0.838" rgba="0.7865 0.8164 0.5947 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.891 5.094 0.5665" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.163 0.1395 0.1165" rgba="0.7336 0.6642 0.4748 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.163 0.1395 0.1165" rgba="0.7336 0.6642 0.4748 1"/>
    </body>
    <body name="ent17" mocap="true" pos="6.0325 0.9412 0.6135" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.027 0.0965 0.0135" rgba="0.0439 0.1092 0.1553 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.027 0.0965 0.0135" rgba="0.0439 0.1092 0.1553 1"/>
    </body>
    <body name="ent18" mocap="true" pos="5.8875 1.1588 0.609" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.032 0.0185 0.009" rgba="0.9027 0.8169 0.3116 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.032 0.0185 0.009" rgba="0.9027 0.8169 0.3116 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.3367 3.6122 0.0945" euler="0 0 -1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.04 0.026 0.0045" rgba="0.1676 0.5139 0.8006 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.04 0.026 0.0045" rgba="0.1676 0.5139 0.8006 1"/>
    </body>
    <body name="ent20" mocap="true" pos="5.9975 4.0762 0.7365" euler="0 0 1.5708">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.0685 0.0685 0.1365" rgba="0.2449 0.6544 0.5659 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.0685 0.0685 0.1365" rgba="0.2449 0.6544 0.5659 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2 5.2705 1.2185" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.1015 0.074 0.0185" rgba="0.5274 0.1284 0.2014 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.1015 0.074 0.0185" rgba="0.5274 0.1284 0.2014 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.2045 0.6315 0.572" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.1205 0.0875 0.022" rgba="0.6338 0.1325 0.2886 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.1205 0.0875 0.022" rgba="0.6338 0.1325 0.2886 1"/>
    </body>
    <body name="ent23" mocap="true" pos="5.9975 3.8238 0.608" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0265 0.0265 0.008" rgba="0.6405 0.6027 0.2051 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0265 0.0265 0.008" rgba="0.6405 0.6027 0.2051 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.2045 1.2685 0.558" euler="0 0 -1.5708">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0425 0.0795 0.008" rgba="0.179 0.1217 0.1987 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0425 0.0795 0.008" rgba="0.179 0.1217 0.1987 1"/>
    </body>
    <body name="ent25" mocap="true" pos="4.169 1.55 0.464" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.1595 0.1125 0.014" rgba="0.329 0.3811 0.3977 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.1595 0.1125 0.014" rgba="0.329 0.3811 0.3977 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.3555 1.9723 0.064" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.088 0.088 0.034" rgba="0.2453 0.4594 0.9051 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.088 0.088 0.034" rgba="0.2453 0.4594 0.9051 1"/>
    </body>
    <body name="ent27" mocap="true" pos="5.8292 4.0762 0.607" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.024 0.024 0.007" rgba="0.6499 0.6688 0.1746 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.024 0.024 0.007" rgba="0.6499 0.6688 0.1746 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.2045 0.4192 0.558" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0435 0.0815 0.008" rgba="0.0471 0.0955 0.1668 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0435 0.0815 0.008" rgba="0.0471 0.0955 0.1668 1"/>
    </body>
    <body name="ent29" mocap="true" pos="6.1072 2.7 0.952" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.1045 0.0625 0.052" rgba="0.6255 0.6727 0.8514 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.1045 0.0625 0.052" rgba="0.6255 0.6727 0.8514 1"/>
    </body>
    <body name="ent30" mocap="true" pos="4.431 1.841 0.487" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.095 0.095 0.037" rgba="0.2309 0.5303 0.868 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.095 0.095 0.037" rgba="0.2309 0.5303 0.868 1"/>
    </body>
    <body name="ent31" mocap="true" pos="6.0325 1.1588 0.608" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.0265 0.0265 0.008" rgba="0.689 0.5677 0.2431 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.0265 0.0265 0.008" rgba="0.689 0.5677 0.2431 1"/>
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
    <text name="lacma.room_type" data="living_room"/>
    <text name="lacma.seed" data="23"/>
    <text name="lacma.size" data="6.25 5.5"/>
    <text name="lacma.ent00" data="Sofa"/>
    <text name="lacma.ent01" data="TVStand"/>
    <text name="lacma.ent02" data="CoffeeTable"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="ArmChair"/>
    <text name="lacma.ent05" data="Shelf"/>
    <text name="lacma.ent06" data="Dresser"/>
    <text name="lacma.ent07" data="GarbageCan"/>
    <text name="lacma.ent08" data="SideTable"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="FloorLamp on=world spot=0"/>
    <text name="lacma.ent16" data="Box on=ent00 spot=5"/>
    <text name="lacma.ent17" data="RemoteControl on=ent03 spot=2"/>
    <text name="lacma.ent18" data="KeyChain on=ent03 spot=1"/>
    <text name="lacma.ent19" data="CreditCard on=ent13 spot=1"/>
    <text name="lacma.ent20" data="Vase on=ent08 spot=3"/>
    <text name="lacma.ent21" data="Book on=ent05 spot=0"/>
    <text name="lacma.ent22" data="Book on=ent01 spot=3"/>
    <text name="lacma.ent23" data="Watch on=ent08 spot=2"/>
    <text name="lacma.ent24" data="CellPhone on=ent01 spot=2"/>
    <text name="lacma.ent25" data="Laptop on=ent02 spot=0"/>
    <text name="lacma.ent26" data="Bowl on=ent10 spot=2"/>
    <text name="lacma.ent27" data="Watch on=ent08 spot=1"/>
    <text name="lacma.ent28" data="CellPhone on=ent01 spot=5"/>
    <text name="lacma.ent29" data="TissueBox on=ent06 spot=3"/>
    <text name="lacma.ent30" data="Bowl on=ent02 spot=5"/>
    <text name="lacma.ent31" data="Watch on=ent03 spot=3"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.25 0.5 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
