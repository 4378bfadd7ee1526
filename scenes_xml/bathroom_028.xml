<mujoco model="bathroom_028">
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
    <geom name="floor" type="plane" pos="1.75 1.75 0" size="0 0 0.05" rgba="0.7629 0.7887 0.8389 1"/>
    <geom name="wall_s" type="box" pos="1.75 -0.05 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.878 0.8204 0.8009 1"/>
    <geom name="wall_n" type="box" pos="1.75 3.55 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.878 0.8204 0.8009 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.75 1.3" size="0.05 1.75 1.3" contype="0" conaffinity="1" rgba="0.878 0.8204 0.8009 1"/>
    <geom name="wall_e" type="box" pos="3.55 1.75 1.3" size="0.05 1.75 1.3" contype="0" conaffinity="1" rgba="0.878 0.8204 0.8009 1"/>
    <geom name="ceiling" type="box" pos="1.75 1.75 2.65" size="1.85 1.85 0.05" group="1" rgba="0.9219 0.8615 0.841 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.55 0.367 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1416 0.267 0.21" rgba="0.916 0.98 0.8918 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.267 0.375" size="0.236 0.1 0.375" rgba="0.7328 0.784 0.7134 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.236 0.367 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="1.25 0.2725 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.3955 0.2725 0.4" rgba="0.8857 0.9015 0.9785 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2125 0.46" size="0.3955 0.06 0.46" rgba="0.7085 0.7212 0.7828 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.3955 0.2725 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="3.1135 2.2 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.773 0.3865 0.075" rgba="0.98 0.98 0.8892 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.3365 0.275" size="0.773 0.05 0.275" rgba="0.784 0.784 0.7114 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.773 0.3865 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="1.7 3.1875 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.945 0.3125 0.44" rgba="0.7174 0.7316 0.7169 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.945 0.3125 0.02" rgba="0.5739 0.5853 0.5735 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.945 0.3125 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.1505 2.95 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1505 0.1505 0.26" rgba="0.3046 0.414 0.355 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1354 0.1354 0.015" rgba="0.2436 0.3312 0.284 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1505 0.1505 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.051 2.35 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 -0.031 0.85" size="0.1705 0.02 0.25" rgba="0.6624 0.7359 0.6644 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.1705 0.051 0.02" rgba="0.5299 0.5887 0.5315 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.1705 0.051 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="3.1 0.2255 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.2105 0.425" size="0.271 0.015 0.425" rgba="0.6025 0.5669 0.4342 1"/>
      <geom name="ent10_left" type="box" pos="-0.256 0 0.425" size="0.015 0.2255 0.425" rgba="0.6025 0.5669 0.4342 1"/>
      <geom name="ent10_right" type="box" pos="0.256 0 0.425" size="0.015 0.2255 0.425" rgba="0.6025 0.5669 0.4342 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.241 0.1955 0.015" rgba="0.6025 0.5669 0.4342 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.241 0.1955 0.015" rgba="0.6025 0.5669 0.4342 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.271 0.2255 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.271 0.2255 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.91" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.271 0.015 0.425" size="0.271 0.015 0.425" rgba="0.5121 0.4818 0.369 1" mass="1"/>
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
    <body name="ent13" pos="0.2135 1.2 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.1985 0.35" size="0.235 0.015 0.35" rgba="0.5436 0.3448 0.3156 1"/>
      <geom name="ent13_left" type="box" pos="-0.22 0 0.35" size="0.015 0.2135 0.35" rgba="0.5436 0.3448 0.3156 1"/>
      <geom name="ent13_right" type="box" pos="0.22 0 0.35" size="0.015 0.2135 0.35" rgba="0.5436 0.3448 0.3156 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.205 0.1835 0.015" rgba="0.5436 0.3448 0.3156 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.205 0.1835 0.015" rgba="0.5436 0.3448 0.3156 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.235 0.2135 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2285 0.35" size="0.235 0.015 0.35" rgba="0.4621 0.2931 0.2683 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.175 0.1835 0.015" rgba="0.3805 0.2414 0.2209 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="1.5137 0.2262 0.9445" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0385 0.0965 0.1445" rgba="0.7238 0.7893 0.8009 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0385 0.0965 0.1445" rgba="0.7238 0.7893 0.8009 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.8953 2.7153 0.165" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.045 0.03 0.015" rgba="0.98 0.6598 0.8468 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.045 0.03 0.015" rgba="0.98 0.6598 0.8468 1"/>
    </body>
    <body name="ent17" mocap="true" pos="3.2317 2.2 0.1605" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.131 0.131 0.0105" rgba="0.5106 0.2459 0.5355 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.131 0.131 0.0105" rgba="0.5106 0.2459 0.5355 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.9125 3.1875 0.9755" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.0555 0.0555 0.0555" rgba="0.98 0.9126 0.958 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.0555 0.0555 0.0555" rgba="0.98 0.9126 0.958 1"/>
    </body>
    <body name="ent19" mocap="true" pos="1.8575 3.1875 1.0535" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.043 0.043 0.1335" rgba="0.2045 0.5626 0.915 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.043 0.043 0.1335" rgba="0.2045 0.5626 0.915 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.051 2.3216 1.2545" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.1385 0.023 0.1845" rgba="0.3472 0.53 0.7868 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.1385 0.023 0.1845" rgba="0.3472 0.53 0.7868 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.4875 3.1875 0.968" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.0955 0.0575 0.048" rgba="0.6691 0.6877 0.8599 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.0955 0.0575 0.048" rgba="0.6691 0.6877 0.8599 1"/>
    </body>
    <body name="ent22" mocap="true" pos="1.5425 3.1875 0.939" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0475 0.0335 0.019" rgba="0.98 0.7839 0.1352 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0475 0.0335 0.019" rgba="0.98 0.7839 0.1352 1"/>
    </body>
    <body name="ent23" mocap="true" pos="1.2275 3.1875 0.94" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.05 0.035 0.02" rgba="0.8876 0.9208 0.1567 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.05 0.035 0.02" rgba="0.8876 0.9208 0.1567 1"/>
    </body>
    <body name="ent24" mocap="true" pos="3.2317 1.6847 0.2185" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.034 0.034 0.0685" rgba="0.9715 0.9335 0.791 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.034 0.034 0.0685" rgba="0.9715 0.9335 0.791 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.1725 3.1875 0.972" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.104 0.0625 0.052" rgba="0.6451 0.7348 0.826 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.104 0.0625 0.052" rgba="0.6451 0.7348 0.826 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.2317 2.7153 0.3815" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.077 0.077 0.2315" rgba="0.4894 0.1677 0.0523 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.077 0.077 0.2315" rgba="0.4894 0.1677 0.0523 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.8953 1.6847 0.1605" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.129 0.129 0.0105" rgba="0.5449 0.2989 0.5812 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.129 0.129 0.0105" rgba="0.5449 0.2989 0.5812 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.8953 2.2 0.1605" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.1325 0.1325 0.0105" rgba="0.4839 0.372 0.5672 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.1325 0.1325 0.0105" rgba="0.4839 0.372 0.5672 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.4792 0.289 0.4735" euler="0 0 0">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.0535 0.0535 0.0535" rgba="0.9219 0.98 0.98 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.0535 0.0535 0.0535" rgba="0.9219 0.98 0.98 1"/>
    </body>
    <body name="ent30" mocap="true" pos="1.25 0.2262 0.822" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0545 0.038 0.022" rgba="0.9576 0.8342 0.2672 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0545 0.038 0.022" rgba="0.9576 0.8342 0.2672 1"/>
    </body>
    <body name="ent31" mocap="true" pos="0.6208 0.645 0.5435" euler="0 0 0">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.0395 0.0395 0.1235" rgba="0.2397 0.529 0.9303 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.0395 0.0395 0.1235" rgba="0.2397 0.529 0.9303 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.9863 0.2262 0.8185" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.046 0.032 0.0185" rgba="0.98 0.8186 0.2436 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.046 0.032 0.0185" rgba="0.98 0.8186 0.2436 1"/>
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
    <text name="lacma.seed" data="28"/>
    <text name="lacma.size" data="3.5 3.5"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=5"/>
    <text name="lacma.ent16" data="SoapBar on=ent02 spot=2"/>
    <text name="lacma.ent17" data="Cloth on=ent02 spot=3"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent03 spot=5"/>
    <text name="lacma.ent19" data="SprayBottle on=ent03 spot=0"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=1"/>
    <text name="lacma.ent21" data="TissueBox on=ent03 spot=4"/>
    <text name="lacma.ent22" data="DishSponge on=ent03 spot=1"/>
    <text name="lacma.ent23" data="DishSponge on=ent03 spot=3"/>
    <text name="lacma.ent24" data="Candle on=ent02 spot=4"/>
    <text name="lacma.ent25" data="TissueBox on=ent03 spot=2"/>
    <text name="lacma.ent26" data="Plunger on=ent02 spot=5"/>
    <text name="lacma.ent27" data="Cloth on=ent02 spot=1"/>
    <text name="lacma.ent28" data="Cloth on=ent02 spot=0"/>
    <text name="lacma.ent29" data="ToiletPaper on=ent00 spot=4"/>
    <text name="lacma.ent30" data="DishSponge on=ent01 spot=3"/>
    <text name="lacma.ent31" data="SprayBottle on=ent00 spot=1"/>
    <text name="lacma.ent32" data="DishSponge on=ent01 spot=4"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.75 2.25 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
