<mujoco model="bathroom_024">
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
    <geom name="floor" type="plane" pos="1.625 1.75 0" size="0 0 0.05" rgba="0.7638 0.8263 0.7721 1"/>
    <geom name="wall_s" type="box" pos="1.625 -0.05 1.3" size="1.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8985 0.8299 0.8309 1"/>
    <geom name="wall_n" type="box" pos="1.625 3.55 1.3" size="1.725 0.05 1.3" contype="0" conaffinity="1" rgba="0.8985 0.8299 0.8309 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.75 1.3" size="0.05 1.75 1.3" contype="0" conaffinity="1" rgba="0.8985 0.8299 0.8309 1"/>
    <geom name="wall_e" type="box" pos="3.3 1.75 1.3" size="0.05 1.75 1.3" contype="0" conaffinity="1" rgba="0.8985 0.8299 0.8309 1"/>
    <geom name="ceiling" type="box" pos="1.625 1.75 2.65" size="1.725 1.85 0.05" group="1" rgba="0.9435 0.8714 0.8724 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="0.95 0.3895 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1503 0.2895 0.21" rgba="0.9182 0.9212 0.908 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.2895 0.375" size="0.2505 0.1 0.375" rgba="0.7345 0.737 0.7264 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.2505 0.3895 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="2.968 2.85 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4095 0.282 0.4" rgba="0.8376 0.8819 0.9308 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.222 0.46" size="0.4095 0.06 0.46" rgba="0.6701 0.7055 0.7446 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4095 0.282 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.3925 2.6 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.7855 0.3925 0.075" rgba="0.9353 0.8869 0.8934 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.3425 0.275" size="0.7855 0.05 0.275" rgba="0.7483 0.7095 0.7147 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.7855 0.3925 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="1.95 0.301 0" euler="0 0 0">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.69 0.301 0.44" rgba="0.7862 0.7992 0.7306 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.69 0.301 0.02" rgba="0.629 0.6394 0.5845 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.69 0.301 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.1595 0.8 0" euler="0 0 -1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1595 0.1595 0.26" rgba="0.3791 0.3408 0.2964 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1436 0.1436 0.015" rgba="0.3033 0.2726 0.2371 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1595 0.1595 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="2.2 3.447 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 -0.033 0.85" size="0.177 0.02 0.25" rgba="0.7739 0.6987 0.7959 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.177 0.053 0.02" rgba="0.6192 0.559 0.6367 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.177 0.053 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="1.25 3.279 0" euler="0 0 3.1416">
      <geom name="ent10_back" type="box" pos="0 -0.206 0.425" size="0.2655 0.015 0.425" rgba="0.6494 0.5139 0.3891 1"/>
      <geom name="ent10_left" type="box" pos="-0.2505 0 0.425" size="0.015 0.221 0.425" rgba="0.6494 0.5139 0.3891 1"/>
      <geom name="ent10_right" type="box" pos="0.2505 0 0.425" size="0.015 0.221 0.425" rgba="0.6494 0.5139 0.3891 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.2355 0.191 0.015" rgba="0.6494 0.5139 0.3891 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2355 0.191 0.015" rgba="0.6494 0.5139 0.3891 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.2655 0.221 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2655 0.221 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2655 0.015 0.425" size="0.2655 0.015 0.425" rgba="0.552 0.4368 0.3308 1"/>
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
    <body name="ent13" pos="2.9955 0.65 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2395 0.35" size="0.2795 0.015 0.35" rgba="0.6261 0.3935 0.2499 1"/>
      <geom name="ent13_left" type="box" pos="-0.2645 0 0.35" size="0.015 0.2545 0.35" rgba="0.6261 0.3935 0.2499 1"/>
      <geom name="ent13_right" type="box" pos="0.2645 0 0.35" size="0.015 0.2545 0.35" rgba="0.6261 0.3935 0.2499 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2495 0.2245 0.015" rgba="0.6261 0.3935 0.2499 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2495 0.2245 0.015" rgba="0.6261 0.3935 0.2499 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2795 0.2545 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2695 0.35" size="0.2795 0.015 0.35" rgba="0.5322 0.3345 0.2124 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2195 0.2245 0.015" rgba="0.4383 0.2755 0.175 1"/>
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
    <body name="ent15" mocap="true" pos="3.13 3.1395 0.9355" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.036 0.09 0.1355" rgba="0.6769 0.7737 0.7838 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.036 0.09 0.1355" rgba="0.6769 0.7737 0.7838 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.52 0.482 0.9345" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.043 0.0285 0.0145" rgba="0.98 0.7205 0.8081 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.043 0.0285 0.0145" rgba="0.98 0.7205 0.8081 1"/>
    </body>
    <body name="ent17" mocap="true" pos="0.665 3.2655 0.16" euler="0 0 -1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.1275 0.1275 0.01" rgba="0.5387 0.3503 0.631 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.1275 0.1275 0.01" rgba="0.5387 0.3503 0.631 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.38 0.482 0.98" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.06 0.06 0.06" rgba="0.9405 0.9756 0.98 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.06 0.06 0.06" rgba="0.9405 0.9756 0.98 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.9197 0.559 0.5525" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.0425 0.0425 0.1325" rgba="0.2525 0.4445 0.9142 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.0425 0.0425 0.1325" rgba="0.2525 0.4445 0.9142 1"/>
    </body>
    <body name="ent20" mocap="true" pos="2.2 3.444 1.275" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.154 0.0255 0.205" rgba="0.3153 0.6721 0.8844 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.154 0.0255 0.205" rgba="0.3153 0.6721 0.8844 1"/>
    </body>
    <body name="ent21" mocap="true" pos="1.38 0.12 0.941" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 0" size="0.0525 0.037 0.021" rgba="0.8872 0.7988 0.1976 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 -50" size="0.0525 0.037 0.021" rgba="0.8872 0.7988 0.1976 1"/>
    </body>
    <body name="ent22" mocap="true" pos="1.95 0.12 0.9735" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 0" size="0.107 0.064 0.0535" rgba="0.6018 0.7339 0.8144 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 -50" size="0.107 0.064 0.0535" rgba="0.6018 0.7339 0.8144 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.665 1.9345 0.2235" euler="0 0 -1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.037 0.037 0.0735" rgba="0.9686 0.8906 0.6814 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.0735" rgba="0.9686 0.8906 0.6814 1"/>
    </body>
    <body name="ent24" mocap="true" pos="0.9803 0.22 0.5765" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0625 0.0625 0.1565" rgba="0.2685 0.5759 0.3668 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0625 0.0625 0.1565" rgba="0.2685 0.5759 0.3668 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.073 3.444 1.262" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.144 0.024 0.192" rgba="0.3008 0.6253 0.8643 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.144 0.024 0.192" rgba="0.3008 0.6253 0.8643 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.12 3.2655 0.2215" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.036 0.036 0.0715" rgba="0.98 0.8721 0.8021 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.036 0.036 0.0715" rgba="0.98 0.8721 0.8021 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.2 3.45 1.2785" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.1565 0.026 0.2085" rgba="0.2745 0.6399 0.8109 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.1565 0.026 0.2085" rgba="0.2745 0.6399 0.8109 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.12 2.6 0.218" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.034 0.034 0.068" rgba="0.9242 0.8604 0.7644 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.034 0.034 0.068" rgba="0.9242 0.8604 0.7644 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.665 2.6 0.221" euler="0 0 -1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.0355 0.0355 0.071" rgba="0.9705 0.8677 0.6996 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.0355 0.0355 0.071" rgba="0.9705 0.8677 0.6996 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.95 0.559 0.5155" euler="0 0 0">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.037 0.037 0.0955" rgba="0.3784 0.6651 0.3762 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.0955" rgba="0.3784 0.6651 0.3762 1"/>
    </body>
    <body name="ent31" mocap="true" pos="2.327 3.45 1.2665" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.1475 0.0245 0.1965" rgba="0.2593 0.5874 0.902 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.1475 0.0245 0.1965" rgba="0.2593 0.5874 0.902 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.9803 0.559 0.623" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.0675 0.0675 0.203" rgba="0.524 0.1793 0.157 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.0675 0.0675 0.203" rgba="0.524 0.1793 0.157 1"/>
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
    <text name="lacma.seed" data="24"/>
    <text name="lacma.size" data="3.25 3.5"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=5"/>
    <text name="lacma.ent16" data="SoapBar on=ent03 spot=2"/>
    <text name="lacma.ent17" data="Cloth on=ent02 spot=1"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent03 spot=1"/>
    <text name="lacma.ent19" data="SprayBottle on=ent00 spot=1"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=0"/>
    <text name="lacma.ent21" data="DishSponge on=ent03 spot=4"/>
    <text name="lacma.ent22" data="TissueBox on=ent03 spot=3"/>
    <text name="lacma.ent23" data="Candle on=ent02 spot=2"/>
    <text name="lacma.ent24" data="ScrubBrush on=ent00 spot=5"/>
    <text name="lacma.ent25" data="HandTowel on=ent05 spot=2"/>
    <text name="lacma.ent26" data="Candle on=ent02 spot=4"/>
    <text name="lacma.ent27" data="HandTowel on=ent05 spot=3"/>
    <text name="lacma.ent28" data="Candle on=ent02 spot=3"/>
    <text name="lacma.ent29" data="Candle on=ent02 spot=0"/>
    <text name="lacma.ent30" data="SoapBottle on=ent00 spot=0"/>
    <text name="lacma.ent31" data="HandTowel on=ent05 spot=4"/>
    <text name="lacma.ent32" data="Plunger on=ent00 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2 1.25 4.7124 0 0 0 0 0"/>
  </keyframe>
</mujoco>
