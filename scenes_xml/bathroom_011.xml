<mujoco model="bathroom_011">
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
    <light name="sun" directional="true" pos="1.75 1.875 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="1.75 1.875 0" size="0 0 0.05" rgba="0.8084 0.854 0.7877 1"/>
    <geom name="wall_s" type="box" pos="1.75 -0.05 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8069 0.8461 0.7816 1"/>
    <geom name="wall_n" type="box" pos="1.75 3.8 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8069 0.8461 0.7816 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.8069 0.8461 0.7816 1"/>
    <geom name="wall_e" type="box" pos="3.55 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.8069 0.8461 0.7816 1"/>
    <geom name="ceiling" type="box" pos="1.75 1.875 2.65" size="1.85 1.975 0.05" group="1" rgba="0.8472 0.8884 0.8207 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.149 1.55 0" euler="0 0 1.5708">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1353 0.251 0.21" rgba="0.9618 0.98 0.9271 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.251 0.375" size="0.2255 0.1 0.375" rgba="0.7695 0.784 0.7417 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.2255 0.351 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="2.3 3.453 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.431 0.297 0.4" rgba="0.8699 0.9028 0.9569 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.237 0.46" size="0.431 0.06 0.46" rgba="0.6959 0.7222 0.7655 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.431 0.297 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.35 0.4265 0" euler="0 0 0">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.8535 0.4265 0.075" rgba="0.916 0.98 0.98 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.3765 0.275" size="0.8535 0.05 0.275" rgba="0.7328 0.784 0.784 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.8535 0.4265 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="1 3.421 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.6985 0.329 0.44" rgba="0.8565 0.8124 0.7878 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.6985 0.329 0.02" rgba="0.6852 0.6499 0.6302 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.6985 0.329 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.339 2.1 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.161 0.161 0.26" rgba="0.2342 0.399 0.2993 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1449 0.1449 0.015" rgba="0.1874 0.3192 0.2394 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.161 0.161 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="3.1 3.684 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 -0.046 0.85" size="0.2205 0.02 0.25" rgba="0.6498 0.6982 0.733 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.2205 0.066 0.02" rgba="0.5199 0.5585 0.5864 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.2205 0.066 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="2.8 0.2315 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.2165 0.425" size="0.278 0.015 0.425" rgba="0.6819 0.4421 0.3791 1"/>
      <geom name="ent10_left" type="box" pos="-0.263 0 0.425" size="0.015 0.2315 0.425" rgba="0.6819 0.4421 0.3791 1"/>
      <geom name="ent10_right" type="box" pos="0.263 0 0.425" size="0.015 0.2315 0.425" rgba="0.6819 0.4421 0.3791 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.248 0.2015 0.015" rgba="0.6819 0.4421 0.3791 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.248 0.2015 0.015" rgba="0.6819 0.4421 0.3791 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.278 0.2315 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.278 0.2315 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.01" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.278 0.015 0.425" size="0.278 0.015 0.425" rgba="0.5796 0.3758 0.3222 1" mass="1"/>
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
    <body name="ent13" pos="0.264 2.75 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.249 0.35" size="0.2905 0.015 0.35" rgba="0.5636 0.4628 0.2283 1"/>
      <geom name="ent13_left" type="box" pos="-0.2755 0 0.35" size="0.015 0.264 0.35" rgba="0.5636 0.4628 0.2283 1"/>
      <geom name="ent13_right" type="box" pos="0.2755 0 0.35" size="0.015 0.264 0.35" rgba="0.5636 0.4628 0.2283 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2605 0.234 0.015" rgba="0.5636 0.4628 0.2283 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2605 0.234 0.015" rgba="0.5636 0.4628 0.2283 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2905 0.264 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.279 0.35" size="0.2905 0.015 0.35" rgba="0.4791 0.3934 0.194 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2305 0.234 0.015" rgba="0.3945 0.324 0.1598 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="2.0127 3.5115 0.9605" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.043 0.107 0.1605" rgba="0.7016 0.7121 0.8115 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.043 0.107 0.1605" rgba="0.7016 0.7121 0.8115 1"/>
    </body>
    <body name="ent16" mocap="true" pos="0.5343 3.5855 0.9345" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.044 0.0295 0.0145" rgba="0.98 0.7741 0.7456 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.044 0.0295 0.0145" rgba="0.98 0.7741 0.7456 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.919 0.6648 0.1595" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.12 0.12 0.0095" rgba="0.4932 0.3525 0.5382 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.12 0.12 0.0095" rgba="0.4932 0.3525 0.5382 1"/>
    </body>
    <body name="ent18" mocap="true" pos="1.4657 3.5855 0.9725" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.0525 0.0525 0.0525" rgba="0.91 0.98 0.9275 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.0525 0.0525 0.0525" rgba="0.91 0.98 0.9275 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.5343 3.2565 1.0425" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.039 0.039 0.1225" rgba="0.1559 0.5597 0.9614 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.039 0.039 0.1225" rgba="0.1559 0.5597 0.9614 1"/>
    </body>
    <body name="ent20" mocap="true" pos="3.0633 3.684 1.273" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.1525 0.0255 0.203" rgba="0.2837 0.5709 0.8547 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.1525 0.0255 0.203" rgba="0.2837 0.5709 0.8547 1"/>
    </body>
    <body name="ent21" mocap="true" pos="1 3.2565 1.009" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.0345 0.0345 0.089" rgba="0.4747 0.7154 0.4012 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.0345 0.0345 0.089" rgba="0.4747 0.7154 0.4012 1"/>
    </body>
    <body name="ent22" mocap="true" pos="0.781 0.2882 0.2165" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0335 0.0335 0.0665" rgba="0.9714 0.9698 0.7063 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0335 0.0335 0.0665" rgba="0.9714 0.9698 0.7063 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.2163 1.6176 0.476" euler="0 0 1.5708">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.056 0.056 0.056" rgba="0.98 0.98 0.9093 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.056 0.056 0.056" rgba="0.98 0.98 0.9093 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.8817 1.4824 0.504" euler="0 0 1.5708">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.0325 0.0325 0.084" rgba="0.3483 0.7383 0.4424 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.0325 0.0325 0.084" rgba="0.3483 0.7383 0.4424 1"/>
    </body>
    <body name="ent25" mocap="true" pos="3.049 1.4824 0.475" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.055 0.055 0.055" rgba="0.9325 0.8905 0.9341 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.055 0.055 0.055" rgba="0.9325 0.8905 0.9341 1"/>
    </body>
    <body name="ent26" mocap="true" pos="1 3.5855 1.0185" euler="0 0 3.1416">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0385 0.0385 0.0985" rgba="0.4033 0.6768 0.3305 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0385 0.0385 0.0985" rgba="0.4033 0.6768 0.3305 1"/>
    </body>
    <body name="ent27" mocap="true" pos="3.2163 1.4824 0.567" euler="0 0 1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.0585 0.0585 0.147" rgba="0.2165 0.6274 0.3734 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.0585 0.0585 0.147" rgba="0.2165 0.6274 0.3734 1"/>
    </body>
    <body name="ent28" mocap="true" pos="1.919 0.2882 0.2245" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.037 0.037 0.0745" rgba="0.9091 0.9371 0.7346 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.0745" rgba="0.9091 0.9371 0.7346 1"/>
    </body>
    <body name="ent29" mocap="true" pos="3.049 1.6176 0.5355" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.037 0.037 0.1155" rgba="0.1444 0.4246 0.8841 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.037 0.037 0.1155" rgba="0.1444 0.4246 0.8841 1"/>
    </body>
    <body name="ent30" mocap="true" pos="1.4657 3.2565 1.0175" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.038 0.038 0.0975" rgba="0.3927 0.7145 0.3864 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.038 0.038 0.0975" rgba="0.3927 0.7145 0.3864 1"/>
    </body>
    <body name="ent31" mocap="true" pos="2.8817 1.6176 0.5015" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.0315 0.0315 0.0815" rgba="0.4462 0.7662 0.4505 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.0315 0.0315 0.0815" rgba="0.4462 0.7662 0.4505 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.781 0.6648 0.1605" euler="0 0 0">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.131 0.131 0.0105" rgba="0.4741 0.3291 0.5879 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.131 0.131 0.0105" rgba="0.4741 0.3291 0.5879 1"/>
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
    <text name="lacma.seed" data="11"/>
    <text name="lacma.size" data="3.5 3.75"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=5"/>
    <text name="lacma.ent16" data="SoapBar on=ent03 spot=5"/>
    <text name="lacma.ent17" data="Cloth on=ent02 spot=2"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent03 spot=4"/>
    <text name="lacma.ent19" data="SprayBottle on=ent03 spot=2"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=1"/>
    <text name="lacma.ent21" data="SoapBottle on=ent03 spot=0"/>
    <text name="lacma.ent22" data="Candle on=ent02 spot=4"/>
    <text name="lacma.ent23" data="ToiletPaper on=ent00 spot=5"/>
    <text name="lacma.ent24" data="SoapBottle on=ent00 spot=0"/>
    <text name="lacma.ent25" data="ToiletPaper on=ent00 spot=2"/>
    <text name="lacma.ent26" data="SoapBottle on=ent03 spot=3"/>
    <text name="lacma.ent27" data="ScrubBrush on=ent00 spot=4"/>
    <text name="lacma.ent28" data="Candle on=ent02 spot=5"/>
    <text name="lacma.ent29" data="SprayBottle on=ent00 spot=3"/>
    <text name="lacma.ent30" data="SoapBottle on=ent03 spot=1"/>
    <text name="lacma.ent31" data="SoapBottle on=ent00 spot=1"/>
    <text name="lacma.ent32" data="Cloth on=ent02 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="0.25 1.5 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
