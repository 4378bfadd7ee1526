<mujoco model="bathroom_038">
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
    <geom name="floor" type="plane" pos="1.75 1.625 0" size="0 0 0.05" rgba="0.778 0.8475 0.78 1"/>
    <geom name="wall_s" type="box" pos="1.75 -0.05 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.9181 0.8644 0.8557 1"/>
    <geom name="wall_n" type="box" pos="1.75 3.3 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.9181 0.8644 0.8557 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.625 1.3" size="0.05 1.625 1.3" contype="0" conaffinity="1" rgba="0.9181 0.8644 0.8557 1"/>
    <geom name="wall_e" type="box" pos="3.55 1.625 1.3" size="0.05 1.625 1.3" contype="0" conaffinity="1" rgba="0.9181 0.8644 0.8557 1"/>
    <geom name="ceiling" type="box" pos="1.75 1.625 2.65" size="1.85 1.725 0.05" group="1" rgba="0.964 0.9076 0.8985 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.5 2.879 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1431 0.271 0.21" rgba="0.9502 0.98 0.9259 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.271 0.375" size="0.2385 0.1 0.375" rgba="0.7601 0.784 0.7407 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.2385 0.371 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="3.212 0.6 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4175 0.288 0.4" rgba="0.8731 0.8352 0.8964 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.228 0.46" size="0.4175 0.06 0.46" rgba="0.6985 0.6681 0.7171 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4175 0.288 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.65 0.3605 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.7205 0.3605 0.075" rgba="0.9764 0.9671 0.9234 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.3105 0.275" size="0.7205 0.05 0.275" rgba="0.7811 0.7737 0.7387 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.7205 0.3605 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.28 1.4 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.1405 0.28 0.44" rgba="0.7842 0.7872 0.6761 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.1405 0.28 0.02" rgba="0.6274 0.6297 0.5409 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.1405 0.28 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.177 2.8 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.177 0.177 0.26" rgba="0.3736 0.3729 0.2613 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1593 0.1593 0.015" rgba="0.2988 0.2983 0.209 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.177 0.177 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="2.9 0.0615 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 -0.0415 0.85" size="0.2055 0.02 0.25" rgba="0.6365 0.7303 0.747 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.2055 0.0615 0.02" rgba="0.5092 0.5843 0.5976 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.2055 0.0615 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="3.312 2.7 0" euler="0 0 1.5708">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.4835 0.188 0.58" rgba="0.6619 0.5421 0.3968 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.4835 0.188 0.02" rgba="0.5295 0.4337 0.3174 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.4835 0.188 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="1.45 2.9675 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.2675 0.425" size="0.339 0.015 0.425" rgba="0.6171 0.4763 0.3311 1"/>
      <geom name="ent10_left" type="box" pos="-0.324 0 0.425" size="0.015 0.2825 0.425" rgba="0.6171 0.4763 0.3311 1"/>
      <geom name="ent10_right" type="box" pos="0.324 0 0.425" size="0.015 0.2825 0.425" rgba="0.6171 0.4763 0.3311 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.309 0.2525 0.015" rgba="0.6171 0.4763 0.3311 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.309 0.2525 0.015" rgba="0.6171 0.4763 0.3311 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.339 0.2825 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.339 0.2825 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.96" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.339 0.015 0.425" size="0.339 0.015 0.425" rgba="0.5246 0.4048 0.2814 1" mass="1"/>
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
    <body name="ent13" pos="3.254 1.55 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.231 0.35" size="0.2705 0.015 0.35" rgba="0.5124 0.3459 0.338 1"/>
      <geom name="ent13_left" type="box" pos="-0.2555 0 0.35" size="0.015 0.246 0.35" rgba="0.5124 0.3459 0.338 1"/>
      <geom name="ent13_right" type="box" pos="0.2555 0 0.35" size="0.015 0.246 0.35" rgba="0.5124 0.3459 0.338 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2405 0.216 0.015" rgba="0.5124 0.3459 0.338 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2405 0.216 0.015" rgba="0.5124 0.3459 0.338 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2705 0.246 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.261 0.35" size="0.2705 0.015 0.35" rgba="0.4355 0.294 0.2873 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2105 0.216 0.015" rgba="0.3587 0.2421 0.2366 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="3.266 0.8783 0.957" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.042 0.1045 0.157" rgba="0.7406 0.6879 0.8439 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.042 0.1045 0.157" rgba="0.7406 0.6879 0.8439 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.1303 0.5657 0.164" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.042 0.028 0.014" rgba="0.98 0.6946 0.7773 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.042 0.028 0.014" rgba="0.98 0.6946 0.7773 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.28 0.8298 0.931" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.1375 0.1375 0.011" rgba="0.5911 0.3552 0.6152 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.1375 0.1375 0.011" rgba="0.5911 0.3552 0.6152 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.218 2.7 1.258" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.058 0.058 0.058" rgba="0.98 0.9737 0.9457 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.058 0.058 0.058" rgba="0.98 0.9737 0.9457 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.5715 2.9597 0.544" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.0395 0.0395 0.124" rgba="0.1498 0.5627 0.9526 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.0395 0.0395 0.124" rgba="0.1498 0.5627 0.9526 1"/>
    </body>
    <body name="ent20" mocap="true" pos="2.9342 0.0615 1.2615" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.1435 0.024 0.1915" rgba="0.2886 0.6729 0.8408 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.1435 0.024 0.1915" rgba="0.2886 0.6729 0.8408 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.4285 2.9597 0.557" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.055 0.055 0.137" rgba="0.2073 0.537 0.3492 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.055 0.055 0.137" rgba="0.2073 0.537 0.3492 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.28 1.9702 0.967" euler="0 0 -1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0935 0.056 0.047" rgba="0.5226 0.7268 0.9146 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0935 0.056 0.047" rgba="0.5226 0.7268 0.9146 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.28 1.5901 0.9725" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.105 0.063 0.0525" rgba="0.6262 0.6766 0.8099 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.105 0.063 0.0525" rgba="0.6262 0.6766 0.8099 1"/>
    </body>
    <body name="ent24" mocap="true" pos="3.218 3.0223 1.2815" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.032 0.032 0.0815" rgba="0.4025 0.7255 0.3837 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.032 0.032 0.0815" rgba="0.4025 0.7255 0.3837 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.1303 0.2552 0.3795" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0765 0.0765 0.2295" rgba="0.5468 0.1265 0.1087 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0765 0.0765 0.2295" rgba="0.5468 0.1265 0.1087 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.038 0.3217 0.821" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.053 0.037 0.021" rgba="0.98 0.8701 0.2695 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.053 0.037 0.021" rgba="0.98 0.8701 0.2695 1"/>
    </body>
    <body name="ent27" mocap="true" pos="1.1697 0.2552 0.371" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0735 0.0735 0.221" rgba="0.5426 0.1547 0.1229 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0735 0.0735 0.221" rgba="0.5426 0.1547 0.1229 1"/>
    </body>
    <body name="ent28" mocap="true" pos="3.406 3.0223 1.2895" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.035 0.035 0.0895" rgba="0.346 0.6742 0.3207 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.035 0.035 0.0895" rgba="0.346 0.6742 0.3207 1"/>
    </body>
    <body name="ent29" mocap="true" pos="3.038 0.8783 0.82" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.05 0.035 0.02" rgba="0.9554 0.897 0.2519 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.05 0.035 0.02" rgba="0.9554 0.897 0.2519 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.406 2.3777 1.258" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.058 0.058 0.058" rgba="0.98 0.9414 0.98 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.058 0.058 0.058" rgba="0.98 0.9414 0.98 1"/>
    </body>
    <body name="ent31" mocap="true" pos="3.266 0.6 0.816" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.0485 0.032 0.016" rgba="0.98 0.7403 0.8747 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.0485 0.032 0.016" rgba="0.98 0.7403 0.8747 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.28 1.2099 0.9745" euler="0 0 -1.5708">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.0545 0.0545 0.0545" rgba="0.9308 0.98 0.98 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.0545 0.0545 0.0545" rgba="0.9308 0.98 0.98 1"/>
    </body>
    <body name="ent33" mocap="true" pos="2.5715 2.5983 0.58" euler="0 0 3.1416">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.064 0.064 0.16" rgba="0.2404 0.6784 0.3529 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.064 0.064 0.16" rgba="0.2404 0.6784 0.3529 1"/>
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
    <text name="lacma.seed" data="38"/>
    <text name="lacma.size" data="3.5 3.25"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent06" data="Shelf"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=5"/>
    <text name="lacma.ent16" data="SoapBar on=ent02 spot=2"/>
    <text name="lacma.ent17" data="Cloth on=ent03 spot=3"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent06 spot=0"/>
    <text name="lacma.ent19" data="SprayBottle on=ent00 spot=4"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=1"/>
    <text name="lacma.ent21" data="ScrubBrush on=ent00 spot=5"/>
    <text name="lacma.ent22" data="TissueBox on=ent03 spot=2"/>
    <text name="lacma.ent23" data="TissueBox on=ent03 spot=0"/>
    <text name="lacma.ent24" data="SoapBottle on=ent06 spot=2"/>
    <text name="lacma.ent25" data="Plunger on=ent02 spot=5"/>
    <text name="lacma.ent26" data="DishSponge on=ent01 spot=1"/>
    <text name="lacma.ent27" data="Plunger on=ent02 spot=4"/>
    <text name="lacma.ent28" data="SoapBottle on=ent06 spot=5"/>
    <text name="lacma.ent29" data="DishSponge on=ent01 spot=2"/>
    <text name="lacma.ent30" data="ToiletPaper on=ent06 spot=4"/>
    <text name="lacma.ent31" data="SoapBar on=ent01 spot=3"/>
    <text name="lacma.ent32" data="ToiletPaper on=ent03 spot=1"/>
    <text name="lacma.ent33" data="ScrubBrush on=ent00 spot=0"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2.25 1.75 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
