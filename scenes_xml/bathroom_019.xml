<mujoco model="bathroom_019">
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
    <light name="sun" directional="true" pos="1.625 1.75 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.625 1.75 0" size="0 0 0.05" rgba="0.835 0.8135 0.848 1"/>
    <geom name="wall_s" type="box" pos="1.625 -0.05 1.3" size="1.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8162 0.8313 0.7717 1"/>
    <geom name="wall_n" type="box" pos="1.625 3.55 1.3" size="1.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8162 0.8313 0.7717 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.75 1.3" size="0.05 1.75 1.3" contype="0" conaffinity="1" rgba="0.8162 0.8313 0.7717 1"/>
    <geom name="wall_e" type="box" pos="3.3 1.75 1.3" size="0.05 1.75 1.3" contype="0" conaffinity="1" rgba="0.8162 0.8313 0.7717 1"/>
    <geom name="ceiling" type="box" pos="1.625 1.75 2.65" size="1.725 1.85 0.05" group="1" rgba="0.8571 0.8729 0.8102 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.3 3.145 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1368 0.255 0.21" rgba="0.9505 0.9555 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.255 0.375" size="0.228 0.1 0.375" rgba="0.7604 0.7644 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.228 0.355 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="0.3535 1.5 0" euler="0 0 -1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.513 0.3535 0.4" rgba="0.8496 0.8442 0.9368 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2935 0.46" size="0.513 0.06 0.46" rgba="0.6797 0.6754 0.7494 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.513 0.3535 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.9 0.3955 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.791 0.3955 0.075" rgba="0.98 0.9262 0.8877 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.3455 0.275" size="0.791 0.05 0.275" rgba="0.784 0.7409 0.7102 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.791 0.3955 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2.9495 0.95 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.697 0.3005 0.44" rgba="0.7437 0.7548 0.7278 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.697 0.3005 0.02" rgba="0.595 0.6038 0.5823 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.697 0.3005 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.7 3.319 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.181 0.181 0.26" rgba="0.2558 0.4054 0.2754 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1629 0.1629 0.015" rgba="0.2046 0.3243 0.2203 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.181 0.181 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="2.4 0.058 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 -0.038 0.85" size="0.193 0.02 0.25" rgba="0.6267 0.6407 0.6921 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.193 0.058 0.02" rgba="0.5014 0.5125 0.5537 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.193 0.058 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="1.1 3.3445 0" euler="0 0 3.1416">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.399 0.1555 0.58" rgba="0.6936 0.6122 0.4503 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.399 0.1555 0.02" rgba="0.5549 0.4898 0.3602 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.399 0.1555 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="2.9975 2.35 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.2375 0.425" size="0.303 0.015 0.425" rgba="0.5699 0.4228 0.3193 1"/>
      <geom name="ent10_left" type="box" pos="-0.288 0 0.425" size="0.015 0.2525 0.425" rgba="0.5699 0.4228 0.3193 1"/>
      <geom name="ent10_right" type="box" pos="0.288 0 0.425" size="0.015 0.2525 0.425" rgba="0.5699 0.4228 0.3193 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.273 0.2225 0.015" rgba="0.5699 0.4228 0.3193 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.273 0.2225 0.015" rgba="0.5699 0.4228 0.3193 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.303 0.2525 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.303 0.2525 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.303 0.015 0.425" size="0.303 0.015 0.425" rgba="0.4844 0.3594 0.2714 1"/>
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
    <body name="ent13" pos="2.15 3.264 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.221 0.35" size="0.26 0.015 0.35" rgba="0.5433 0.3847 0.3048 1"/>
      <geom name="ent13_left" type="box" pos="-0.245 0 0.35" size="0.015 0.236 0.35" rgba="0.5433 0.3847 0.3048 1"/>
      <geom name="ent13_right" type="box" pos="0.245 0 0.35" size="0.015 0.236 0.35" rgba="0.5433 0.3847 0.3048 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.23 0.206 0.015" rgba="0.5433 0.3847 0.3048 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.23 0.206 0.015" rgba="0.5433 0.3847 0.3048 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.26 0.236 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.251 0.35" size="0.26 0.015 0.35" rgba="0.4618 0.327 0.2591 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2 0.206 0.015" rgba="0.3803 0.2693 0.2134 1"/>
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
    <body name="ent15" mocap="true" pos="0.12 1.5 0.964" euler="0 0 -1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.044 0.1095 0.164" rgba="0.7142 0.7847 0.8655 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.044 0.1095 0.164" rgba="0.7142 0.7847 0.8655 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.12 1.893 0.8145" euler="0 0 -1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.044 0.0295 0.0145" rgba="0.9391 0.6595 0.8487 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.044 0.0295 0.0145" rgba="0.9391 0.6595 0.8487 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.379 3.38 1.2105" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.134 0.134 0.0105" rgba="0.4992 0.3161 0.6757 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.134 0.134 0.0105" rgba="0.4992 0.3161 0.6757 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.3868 2.94 0.4775" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.0575 0.0575 0.0575" rgba="0.9783 0.98 0.902 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.0575 0.0575 0.0575" rgba="0.9783 0.98 0.902 1"/>
    </body>
    <body name="ent19" mocap="true" pos="1.1 3.309 1.3295" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.0415 0.0415 0.1295" rgba="0.2401 0.4843 0.8698 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.0415 0.0415 0.1295" rgba="0.2401 0.4843 0.8698 1"/>
    </body>
    <body name="ent20" mocap="true" pos="2.4 0.05 1.2875" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.163 0.027 0.2175" rgba="0.291 0.5222 0.8617 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.163 0.027 0.2175" rgba="0.291 0.5222 0.8617 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.769 0.373 1.0125" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.036 0.036 0.0925" rgba="0.4408 0.7235 0.4564 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.036 0.036 0.0925" rgba="0.4408 0.7235 0.4564 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.769 0.95 0.942" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.0545 0.0385 0.022" rgba="0.8738 0.9073 0.168 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.0545 0.0385 0.022" rgba="0.8738 0.9073 0.168 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.769 1.527 0.972" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.052 0.052 0.052" rgba="0.98 0.9675 0.98 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.052 0.052 0.052" rgba="0.98 0.9675 0.98 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.1 3.38 1.296" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0375 0.0375 0.096" rgba="0.4581 0.6657 0.4368 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0375 0.0375 0.096" rgba="0.4581 0.6657 0.4368 1"/>
    </body>
    <body name="ent25" mocap="true" pos="1.379 3.309 1.2465" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.0935 0.056 0.0465" rgba="0.6067 0.7393 0.7969 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.0935 0.056 0.0465" rgba="0.6067 0.7393 0.7969 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.587 1.107 0.8205" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.051 0.0355 0.0205" rgba="0.8714 0.8021 0.1672 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.051 0.0355 0.0205" rgba="0.8714 0.8021 0.1672 1"/>
    </body>
    <body name="ent27" mocap="true" pos="1.571 0.12 0.164" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.042 0.028 0.014" rgba="0.9492 0.7606 0.8653 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.042 0.028 0.014" rgba="0.9492 0.7606 0.8653 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.2132 3.35 0.572" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.061 0.061 0.152" rgba="0.2367 0.6092 0.2701 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.061 0.061 0.152" rgba="0.2367 0.6092 0.2701 1"/>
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
    <text name="lacma.room_type" data="bathroom"/>
    <text name="lacma.seed" data="19"/>
    <text name="lacma.size" data="3.25 3.5"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent06" data="Shelf"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=3"/>
    <text name="lacma.ent16" data="SoapBar on=ent01 spot=4"/>
    <text name="lacma.ent17" data="Cloth on=ent06 spot=4"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent00 spot=1"/>
    <text name="lacma.ent19" data="SprayBottle on=ent06 spot=0"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=3"/>
    <text name="lacma.ent21" data="SoapBottle on=ent03 spot=1"/>
    <text name="lacma.ent22" data="DishSponge on=ent03 spot=0"/>
    <text name="lacma.ent23" data="ToiletPaper on=ent03 spot=2"/>
    <text name="lacma.ent24" data="SoapBottle on=ent06 spot=3"/>
    <text name="lacma.ent25" data="TissueBox on=ent06 spot=1"/>
    <text name="lacma.ent26" data="DishSponge on=ent01 spot=2"/>
    <text name="lacma.ent27" data="SoapBar on=ent02 spot=5"/>
    <text name="lacma.ent28" data="ScrubBrush on=ent00 spot=5"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.75 2.5 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
