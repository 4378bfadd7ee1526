<mujoco model="bathroom_037">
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
    <geom name="floor" type="plane" pos="1.75 1.875 0" size="0 0 0.05" rgba="0.8047 0.7482 0.7849 1"/>
    <geom name="wall_s" type="box" pos="1.75 -0.05 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8166 0.8 0.7493 1"/>
    <geom name="wall_n" type="box" pos="1.75 3.8 1.3" size="1.85 0.05 1.3" contype="0" conaffinity="1" rgba="0.8166 0.8 0.7493 1"/>
    <geom name="wall_w" type="box" pos="-0.05 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.8166 0.8 0.7493 1"/>
    <geom name="wall_e" type="box" pos="3.55 1.875 1.3" size="0.05 1.875 1.3" contype="0" conaffinity="1" rgba="0.8166 0.8 0.7493 1"/>
    <geom name="ceiling" type="box" pos="1.75 1.875 2.65" size="1.85 1.975 0.05" group="1" rgba="0.8574 0.84 0.7867 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.95 3.365 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0.1 0.21" size="0.1485 0.285 0.21" rgba="0.9706 0.8742 0.98 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.285 0.375" size="0.2475 0.1 0.375" rgba="0.7765 0.6994 0.784 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.375" size="0.2475 0.385 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="1.65 0.3355 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.487 0.3355 0.4" rgba="0.9149 0.9051 0.9219 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.2755 0.46" size="0.487 0.06 0.46" rgba="0.7319 0.7241 0.7375 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.487 0.3355 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="1.8 3.4035 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.075" size="0.693 0.3465 0.075" rgba="0.98 0.98 0.8972 1"/>
      <geom name="ent02_v1" type="box" pos="0 -0.2965 0.275" size="0.693 0.05 0.275" rgba="0.784 0.784 0.7178 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.275" size="0.693 0.3465 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="3.197 1.7 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.9445 0.303 0.44" rgba="0.8124 0.8298 0.7349 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.9445 0.303 0.02" rgba="0.65 0.6638 0.5879 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.9445 0.303 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="0.25 0.1785 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1785 0.1785 0.26" rgba="0.373 0.3784 0.3137 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1606 0.1606 0.015" rgba="0.2984 0.3027 0.251 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1785 0.1785 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.069 2.9 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 -0.049 0.85" size="0.23 0.02 0.25" rgba="0.7489 0.6246 0.796 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 1.05" size="0.23 0.069 0.02" rgba="0.5992 0.4997 0.6368 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.55" size="0.23 0.069 0.55" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.2805 1.35 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.2655 0.425" size="0.3365 0.015 0.425" rgba="0.5866 0.5658 0.4239 1"/>
      <geom name="ent10_left" type="box" pos="-0.3215 0 0.425" size="0.015 0.2805 0.425" rgba="0.5866 0.5658 0.4239 1"/>
      <geom name="ent10_right" type="box" pos="0.3215 0 0.425" size="0.015 0.2805 0.425" rgba="0.5866 0.5658 0.4239 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.835" size="0.3065 0.2505 0.015" rgba="0.5866 0.5658 0.4239 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.3065 0.2505 0.015" rgba="0.5866 0.5658 0.4239 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.425" size="0.3365 0.2805 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.3365 0.2805 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="42.91" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.3365 0.015 0.425" size="0.3365 0.015 0.425" rgba="0.4986 0.4809 0.3603 1" mass="1"/>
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
    <body name="ent13" pos="0.55 3.5125 0" euler="0 0 3.1416">
      <geom name="ent13_back" type="box" pos="0 -0.2225 0.35" size="0.261 0.015 0.35" rgba="0.6115 0.4778 0.3796 1"/>
      <geom name="ent13_left" type="box" pos="-0.246 0 0.35" size="0.015 0.2375 0.35" rgba="0.6115 0.4778 0.3796 1"/>
      <geom name="ent13_right" type="box" pos="0.246 0 0.35" size="0.015 0.2375 0.35" rgba="0.6115 0.4778 0.3796 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.231 0.2075 0.015" rgba="0.6115 0.4778 0.3796 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.231 0.2075 0.015" rgba="0.6115 0.4778 0.3796 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.261 0.2375 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2525 0.35" size="0.261 0.015 0.35" rgba="0.5198 0.4062 0.3226 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.201 0.2075 0.015" rgba="0.4281 0.3345 0.2657 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="1.3253 0.5333 0.9405" euler="0 0 0">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.0375 0.0935 0.1405" rgba="0.7298 0.6863 0.7903 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.0375 0.0935 0.1405" rgba="0.7298 0.6863 0.7903 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.197 1.8574 0.935" euler="0 0 1.5708">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.045 0.03 0.015" rgba="0.8836 0.6489 0.8769 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.045 0.03 0.015" rgba="0.8836 0.6489 0.8769 1"/>
    </body>
    <body name="ent17" mocap="true" pos="1.338 3.2053 0.1595" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.116 0.116 0.0095" rgba="0.4724 0.2756 0.6114 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.116 0.116 0.0095" rgba="0.4724 0.2756 0.6114 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.8758 3.455 0.472" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 -50" size="0.052 0.052 0.052" rgba="0.9444 0.8974 0.98 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 0" size="0.052 0.052 0.052" rgba="0.9444 0.8974 0.98 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.197 2.1723 1.04" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 -50" size="0.0385 0.0385 0.12" rgba="0.263 0.5217 0.912 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 0" size="0.0385 0.0385 0.12" rgba="0.263 0.5217 0.912 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.069 2.8617 1.2775" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.1555 0.026 0.2075" rgba="0.2832 0.5843 0.8708 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.1555 0.026 0.2075" rgba="0.2832 0.5843 0.8708 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.262 3.5018 0.3695" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.073 0.073 0.2195" rgba="0.5608 0.1312 0.0385 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.073 0.073 0.2195" rgba="0.5608 0.1312 0.0385 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.197 1.2277 0.9715" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0515 0.0515 0.0515" rgba="0.9553 0.98 0.98 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0515 0.0515 0.0515" rgba="0.9553 0.98 0.98 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.8758 3.075 0.6265" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.069 0.069 0.2065" rgba="0.501 0.2146 0.0402 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.069 0.069 0.2065" rgba="0.501 0.2146 0.0402 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.3253 0.2578 0.8215" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.054 0.0375 0.0215" rgba="0.98 0.8277 0.1269 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.054 0.0375 0.0215" rgba="0.98 0.8277 0.1269 1"/>
    </body>
    <body name="ent25" mocap="true" pos="3.197 2.4871 0.965" euler="0 0 1.5708">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.09 0.054 0.045" rgba="0.5897 0.6761 0.8035 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.09 0.054 0.045" rgba="0.5897 0.6761 0.8035 1"/>
    </body>
    <body name="ent26" mocap="true" pos="3.197 0.9129 0.968" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.096 0.0575 0.048" rgba="0.5396 0.7207 0.9117 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.096 0.0575 0.048" rgba="0.5396 0.7207 0.9117 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.8758 3.265 0.5525" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.0425 0.0425 0.1325" rgba="0.178 0.5099 0.8528 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.0425 0.0425 0.1325" rgba="0.178 0.5099 0.8528 1"/>
    </body>
    <body name="ent28" mocap="true" pos="1.65 0.5333 0.8195" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.048 0.0335 0.0195" rgba="0.9474 0.8254 0.2523 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.048 0.0335 0.0195" rgba="0.9474 0.8254 0.2523 1"/>
    </body>
    <body name="ent29" mocap="true" pos="3.0242 3.455 0.5345" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.0365 0.0365 0.1145" rgba="0.2325 0.4852 0.9593 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.0365 0.0365 0.1145" rgba="0.2325 0.4852 0.9593 1"/>
    </body>
    <body name="ent30" mocap="true" pos="3.197 1.5426 0.929" euler="0 0 1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.1135 0.1135 0.009" rgba="0.5274 0.2493 0.575 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.1135 0.1135 0.009" rgba="0.5274 0.2493 0.575 1"/>
    </body>
    <body name="ent31" mocap="true" pos="3.0242 3.075 0.538" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.038 0.038 0.118" rgba="0.1514 0.5436 0.8599 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.038 0.038 0.118" rgba="0.1514 0.5436 0.8599 1"/>
    </body>
    <body name="ent32" mocap="true" pos="3.0242 3.265 0.4725" euler="0 0 3.1416">
      <geom name="ent32_box" type="box" pos="0 0 -50" size="0.0525 0.0525 0.0525" rgba="0.9337 0.98 0.9739 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 0" size="0.0525 0.0525 0.0525" rgba="0.9337 0.98 0.9739 1"/>
    </body>
    <body name="ent33" mocap="true" pos="1.8 3.2053 0.1665" euler="0 0 3.1416">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.0495 0.033 0.0165" rgba="0.9549 0.7389 0.8288 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.0495 0.033 0.0165" rgba="0.9549 0.7389 0.8288 1"/>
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
    <text name="lacma.seed" data="37"/>
    <text name="lacma.size" data="3.5 3.75"/>
    <text name="lacma.ent00" data="Toilet"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="BathtubBasin"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="HandTowelHolder"/>
    <text name="lacma.ent10" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=1"/>
    <text name="lacma.ent16" data="SoapBar on=ent03 spot=1"/>
    <text name="lacma.ent17" data="Cloth on=ent02 spot=2"/>
    <text name="lacma.ent18" data="ToiletPaper on=ent00 spot=5"/>
    <text name="lacma.ent19" data="SprayBottle on=ent03 spot=3"/>
    <text name="lacma.ent20" data="HandTowel on=ent05 spot=1"/>
    <text name="lacma.ent21" data="Plunger on=ent02 spot=4"/>
    <text name="lacma.ent22" data="ToiletPaper on=ent03 spot=2"/>
    <text name="lacma.ent23" data="Plunger on=ent00 spot=1"/>
    <text name="lacma.ent24" data="DishSponge on=ent01 spot=4"/>
    <text name="lacma.ent25" data="TissueBox on=ent03 spot=5"/>
    <text name="lacma.ent26" data="TissueBox on=ent03 spot=4"/>
    <text name="lacma.ent27" data="SprayBottle on=ent00 spot=3"/>
    <text name="lacma.ent28" data="DishSponge on=ent01 spot=0"/>
    <text name="lacma.ent29" data="SprayBottle on=ent00 spot=4"/>
    <text name="lacma.ent30" data="Cloth on=ent03 spot=0"/>
    <text name="lacma.ent31" data="SprayBottle on=ent00 spot=0"/>
    <text name="lacma.ent32" data="ToiletPaper on=ent00 spot=2"/>
    <text name="lacma.ent33" data="SoapBar on=ent02 spot=0"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.5 2.25 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
