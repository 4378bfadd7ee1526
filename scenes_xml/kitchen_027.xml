<mujoco model="kitchen_027">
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
    <light name="sun" directional="true" pos="3.5 2.5 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.5 2.5 0" size="0 0 0.05" rgba="0.7069 0.639 0.5845 1"/>
    <geom name="wall_s" type="box" pos="3.5 -0.05 1.3" size="3.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.808 0.8121 0.8261 1"/>
    <geom name="wall_n" type="box" pos="3.5 5.05 1.3" size="3.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.808 0.8121 0.8261 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.5 1.3" size="0.05 2.5 1.3" contype="0" conaffinity="1" rgba="0.808 0.8121 0.8261 1"/>
    <geom name="wall_e" type="box" pos="7.05 2.5 1.3" size="0.05 2.5 1.3" contype="0" conaffinity="1" rgba="0.808 0.8121 0.8261 1"/>
    <geom name="ceiling" type="box" pos="3.5 2.5 2.65" size="3.6 2.6 0.05" group="1" rgba="0.8484 0.8527 0.8674 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.35 0.3415 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="0.7965 0.3415 0.44" rgba="0.8464 0.7007 0.7592 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="0.7965 0.3415 0.02" rgba="0.6771 0.5605 0.6074 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="0.7965 0.3415 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="5.45 4.722 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.404 0.278 0.4" rgba="0.9259 0.8333 0.9172 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.218 0.46" size="0.404 0.06 0.46" rgba="0.7407 0.6667 0.7337 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.404 0.278 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.3355 1 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.46" size="0.4325 0.3355 0.46" rgba="0.2226 0.2009 0.1598 1"/>
      <geom name="ent02_v1" type="box" pos="0 0.05 0.93" size="0.3027 0.2013 0.01" rgba="0.1781 0.1607 0.1279 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.4325 0.3355 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="2.4 4.6955 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.252 0.3045 0.44" rgba="0.7705 0.7265 0.6457 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.252 0.3045 0.02" rgba="0.6164 0.5812 0.5166 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.252 0.3045 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.9 2.45 0" euler="0 0 1.5708">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.772 0.496 0.025" rgba="0.6012 0.4086 0.2778 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.4632 0.2976 0.355" rgba="0.481 0.3269 0.2223 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.772 0.496 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.1895 4.6 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.1895 0.1895 0.26" rgba="0.2924 0.3939 0.2868 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1706 0.1706 0.015" rgba="0.2339 0.3151 0.2294 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.1895 0.1895 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="6.6155 2.75 0" euler="0 0 1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.3695 0.9" size="0.4275 0.015 0.9" rgba="0.9122 0.929 0.9196 1"/>
      <geom name="ent10_left" type="box" pos="-0.4125 0 0.9" size="0.015 0.3845 0.9" rgba="0.9122 0.929 0.9196 1"/>
      <geom name="ent10_right" type="box" pos="0.4125 0 0.9" size="0.015 0.3845 0.9" rgba="0.9122 0.929 0.9196 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.3975 0.3545 0.015" rgba="0.9122 0.929 0.9196 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.3975 0.3545 0.015" rgba="0.9122 0.929 0.9196 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.4275 0.3845 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.4275 0.3845 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.4275 0.015 0.9" size="0.4275 0.015 0.9" rgba="0.7753 0.7897 0.7816 1"/>
      </body>
    </body>
    <body name="ent11" pos="2.827 0.2175 0.92" euler="0 0 0">
      <geom name="ent11_back" type="box" pos="0 -0.2025 0.16" size="0.2995 0.015 0.16" rgba="0.1524 0.1834 0.1836 1"/>
      <geom name="ent11_left" type="box" pos="-0.2845 0 0.16" size="0.015 0.2175 0.16" rgba="0.1524 0.1834 0.1836 1"/>
      <geom name="ent11_right" type="box" pos="0.2845 0 0.16" size="0.015 0.2175 0.16" rgba="0.1524 0.1834 0.1836 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.2695 0.1875 0.015" rgba="0.1524 0.1834 0.1836 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2695 0.1875 0.015" rgba="0.1524 0.1834 0.1836 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.2995 0.2175 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2995 0.2175 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2995 0.015 0.16" size="0.2995 0.015 0.16" rgba="0.1295 0.1559 0.156 1"/>
      </body>
    </body>
    <body name="ent12" pos="6.73 3.75 0" euler="0 0 1.5708">
      <geom name="ent12_back" type="box" pos="0 -0.255 0.425" size="0.324 0.015 0.425" rgba="0.5632 0.4864 0.3944 1"/>
      <geom name="ent12_left" type="box" pos="-0.309 0 0.425" size="0.015 0.27 0.425" rgba="0.5632 0.4864 0.3944 1"/>
      <geom name="ent12_right" type="box" pos="0.309 0 0.425" size="0.015 0.27 0.425" rgba="0.5632 0.4864 0.3944 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.294 0.24 0.015" rgba="0.5632 0.4864 0.3944 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.294 0.24 0.015" rgba="0.5632 0.4864 0.3944 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.324 0.27 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.324 0.27 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="40.0" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.324 0.015 0.425" size="0.324 0.015 0.425" rgba="0.4787 0.4135 0.3352 1"/>
      </body>
    </body>
    <body name="ent13" pos="0.75 0.2225 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.2075 0.35" size="0.245 0.015 0.35" rgba="0.4911 0.3853 0.2607 1"/>
      <geom name="ent13_left" type="box" pos="-0.23 0 0.35" size="0.015 0.2225 0.35" rgba="0.4911 0.3853 0.2607 1"/>
      <geom name="ent13_right" type="box" pos="0.23 0 0.35" size="0.015 0.2225 0.35" rgba="0.4911 0.3853 0.2607 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.215 0.1925 0.015" rgba="0.4911 0.3853 0.2607 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.215 0.1925 0.015" rgba="0.4911 0.3853 0.2607 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.245 0.2225 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2375 0.35" size="0.245 0.015 0.35" rgba="0.4174 0.3275 0.2216 1"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.185 0.1925 0.015" rgba="0.3438 0.2697 0.1825 1"/>
      </body>
    </body>
    <body name="ent14" pos="6.741 1 0" euler="0 0 1.5708">
      <geom name="ent14_back" type="box" pos="0 -0.244 0.35" size="0.285 0.015 0.35" rgba="0.5826 0.3439 0.3444 1"/>
      <geom name="ent14_left" type="box" pos="-0.27 0 0.35" size="0.015 0.259 0.35" rgba="0.5826 0.3439 0.3444 1"/>
      <geom name="ent14_right" type="box" pos="0.27 0 0.35" size="0.015 0.259 0.35" rgba="0.5826 0.3439 0.3444 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.255 0.229 0.015" rgba="0.5826 0.3439 0.3444 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.255 0.229 0.015" rgba="0.5826 0.3439 0.3444 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.285 0.259 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="40.0" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.274 0.35" size="0.285 0.015 0.35" rgba="0.4952 0.2923 0.2927 1"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.225 0.229 0.015" rgba="0.4078 0.2407 0.2411 1"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="5.45 4.564 0.9495" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.04 0.0995 0.1495" rgba="0.8253 0.824 0.7789 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.04 0.0995 0.1495" rgba="0.8253 0.824 0.7789 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.35 0.563 0.9605" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.0405 0.0405 0.0405" rgba="0.8702 0.0557 0.075 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.0405 0.0405 0.0405" rgba="0.8702 0.0557 0.075 1"/>
    </body>
    <body name="ent17" mocap="true" pos="4.276 1.798 0.7985" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.099 0.099 0.0385" rgba="0.2921 0.4763 0.9099 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.099 0.099 0.0385" rgba="0.2921 0.4763 0.9099 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.0265 0.563 0.9735" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.049 0.049 0.0535" rgba="0.8696 0.9244 0.8677 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.049 0.049 0.0535" rgba="0.8696 0.9244 0.8677 1"/>
    </body>
    <body name="ent19" mocap="true" pos="1.6735 0.563 0.931" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.1635 0.022 0.011" rgba="0.7264 0.6752 0.7933 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.1635 0.022 0.011" rgba="0.7264 0.6752 0.7933 1"/>
    </body>
    <body name="ent20" mocap="true" pos="1.6735 0.12 0.955" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.05 0.035 0.035" rgba="0.5846 0.4071 0.2194 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.05 0.035 0.035" rgba="0.5846 0.4071 0.2194 1"/>
    </body>
    <body name="ent21" mocap="true" pos="6.61 3.576 0.045" euler="0 0 1.5708">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.1255 0.1255 0.015" rgba="0.8855 0.8994 0.8771 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.1255 0.1255 0.015" rgba="0.8855 0.8994 0.8771 1"/>
    </body>
    <body name="ent22" mocap="true" pos="3.532 4.511 0.9505" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.025 0.025 0.0305" rgba="0.9648 0.9422 0.8182 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.025 0.025 0.0305" rgba="0.9648 0.9422 0.8182 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.815 0.15 0.0995" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 0" size="0.0865 0.0145 0.0095" rgba="0.6428 0.7755 0.7893 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 -50" size="0.0865 0.0145 0.0095" rgba="0.6428 0.7755 0.7893 1"/>
    </body>
    <body name="ent24" mocap="true" pos="5.166 4.564 0.818" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.045 0.0315 0.018" rgba="0.98 0.7706 0.2633 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.045 0.0315 0.018" rgba="0.98 0.7706 0.2633 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.12 1 1.061" euler="0 0 -1.5708">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.11 0.088 0.121" rgba="0.6221 0.6149 0.5844 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.11 0.088 0.121" rgba="0.6221 0.6149 0.5844 1"/>
    </body>
    <body name="ent26" mocap="true" pos="6.632 1 0.0975" euler="0 0 1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.1005 0.015 0.0075" rgba="0.8541 0.8025 0.7734 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.1005 0.015 0.0075" rgba="0.8541 0.8025 0.7734 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.685 0.295 0.0995" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.143 0.038 0.0095" rgba="0.2214 0.1301 0.1607 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.143 0.038 0.0095" rgba="0.2214 0.1301 0.1607 1"/>
    </body>
    <body name="ent28" mocap="true" pos="2.35 0.12 0.969" euler="0 0 0">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0245 0.0245 0.049" rgba="0.98 0.8979 0.8868 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0245 0.0245 0.049" rgba="0.98 0.8979 0.8868 1"/>
    </body>
    <body name="ent29" mocap="true" pos="6.85 3.576 0.0465" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.1375 0.1375 0.0165" rgba="0.932 0.9265 0.962 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.1375 0.1375 0.0165" rgba="0.932 0.9265 0.962 1"/>
    </body>
    <body name="ent30" mocap="true" pos="1.268 4.88 1.072" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 -50" size="0.0405 0.0405 0.152" rgba="0.1869 0.3729 0.2107 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 0" size="0.0405 0.0405 0.152" rgba="0.1869 0.3729 0.2107 1"/>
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
    <text name="lacma.room_type" data="kitchen"/>
    <text name="lacma.seed" data="27"/>
    <text name="lacma.size" data="7 5"/>
    <text name="lacma.ent00" data="CounterTop"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="StoveBurner"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="DiningTable"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent10" data="Fridge"/>
    <text name="lacma.ent11" data="Microwave"/>
    <text name="lacma.ent12" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=0"/>
    <text name="lacma.ent16" data="Apple on=ent00 spot=0"/>
    <text name="lacma.ent17" data="Bowl on=ent04 spot=4"/>
    <text name="lacma.ent18" data="Mug on=ent00 spot=2"/>
    <text name="lacma.ent19" data="Knife on=ent00 spot=1"/>
    <text name="lacma.ent20" data="Potato on=ent00 spot=4"/>
    <text name="lacma.ent21" data="Plate on=ent12 spot=1"/>
    <text name="lacma.ent22" data="Egg on=ent03 spot=1"/>
    <text name="lacma.ent23" data="Fork on=ent13 spot=5"/>
    <text name="lacma.ent24" data="DishSponge on=ent01 spot=2"/>
    <text name="lacma.ent25" data="Kettle on=ent02 spot=3"/>
    <text name="lacma.ent26" data="ButterKnife on=ent14 spot=0"/>
    <text name="lacma.ent27" data="Spatula on=ent13 spot=1"/>
    <text name="lacma.ent28" data="SaltShaker on=ent00 spot=3"/>
    <text name="lacma.ent29" data="Plate on=ent12 spot=4"/>
    <text name="lacma.ent30" data="WineBottle on=ent03 spot=5"/>
  </custom>
  <keyframe>
    <key name="start" qpos="0.25 3.75 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
