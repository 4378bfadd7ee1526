<mujoco model="bedroom_029">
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
    <light name="sun" directional="true" pos="2.875 2.875 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.875 2.875 0" size="0 0 0.05" rgba="0.5512 0.4328 0.3294 1"/>
    <geom name="wall_s" type="box" pos="2.875 -0.05 1.3" size="2.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8675 0.8193 0.7562 1"/>
    <geom name="wall_n" type="box" pos="2.875 5.8 1.3" size="2.975 0.05 1.3" contype="0" conaffinity="1" rgba="0.8675 0.8193 0.7562 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.875 1.3" size="0.05 2.875 1.3" contype="0" conaffinity="1" rgba="0.8675 0.8193 0.7562 1"/>
    <geom name="wall_e" type="box" pos="5.8 2.875 1.3" size="0.05 2.875 1.3" contype="0" conaffinity="1" rgba="0.8675 0.8193 0.7562 1"/>
    <geom name="ceiling" type="box" pos="2.875 2.875 2.65" size="2.975 2.975 0.05" group="1" rgba="0.9108 0.8603 0.7941 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="4.5 1.1 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.88 1.05 0.3" rgba="0.794 0.8638 0.9461 1"/>
      <geom name="ent00_v1" type="box" pos="0 -1.05 0.5" size="0.88 0.05 0.5" rgba="0.6352 0.691 0.7569 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.88 1.1 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="2.9 0.31 0" euler="0 0 0">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.6195 0.31 0.025" rgba="0.485 0.4195 0.2633 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.3717 0.186 0.35" rgba="0.388 0.3356 0.2106 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.6195 0.31 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.95 5.4785 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.5975 0.2715 0.43" rgba="0.4008 0.2726 0.1235 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.5975 0.2715 0.02" rgba="0.3207 0.2181 0.0988 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.5975 0.2715 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="5.537 4.6 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.213 0.213 0.025" rgba="0.5944 0.3889 0.3678 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1278 0.1278 0.275" rgba="0.4755 0.3112 0.2942 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.213 0.213 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="4.15 5.5945 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.26" size="0.1555 0.1555 0.26" rgba="0.2484 0.3317 0.3427 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.535" size="0.1399 0.1399 0.015" rgba="0.1988 0.2653 0.2741 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.275" size="0.1555 0.1555 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="0.252 4.85 0" euler="0 0 -1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.575" size="0.252 0.252 0.025" rgba="0.6606 0.4735 0.3168 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.275" size="0.1512 0.1512 0.275" rgba="0.5285 0.3788 0.2534 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.3" size="0.252 0.252 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.2695 1.9 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.2545 0.275" size="0.2695 0.015 0.275" rgba="0.3105 0.2967 0.4347 1"/>
      <geom name="ent10_left" type="box" pos="-0.2545 0 0.275" size="0.015 0.2695 0.275" rgba="0.3105 0.2967 0.4347 1"/>
      <geom name="ent10_right" type="box" pos="0.2545 0 0.275" size="0.015 0.2695 0.275" rgba="0.3105 0.2967 0.4347 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.535" size="0.2395 0.2395 0.015" rgba="0.3105 0.2967 0.4347 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.2395 0.2395 0.015" rgba="0.3105 0.2967 0.4347 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.275" size="0.2695 0.2695 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.2695 0.2695 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.89" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.2695 0.015 0.275" size="0.2695 0.015 0.275" rgba="0.2639 0.2522 0.3695 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="3.15 5.536 0" euler="0 0 3.1416">
      <geom name="ent11_back" type="box" pos="0 -0.199 0.425" size="0.257 0.015 0.425" rgba="0.6836 0.5354 0.3012 1"/>
      <geom name="ent11_left" type="box" pos="-0.242 0 0.425" size="0.015 0.214 0.425" rgba="0.6836 0.5354 0.3012 1"/>
      <geom name="ent11_right" type="box" pos="0.242 0 0.425" size="0.015 0.214 0.425" rgba="0.6836 0.5354 0.3012 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.835" size="0.227 0.184 0.015" rgba="0.6836 0.5354 0.3012 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.227 0.184 0.015" rgba="0.6836 0.5354 0.3012 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.425" size="0.257 0.214 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.257 0.214 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.72" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.257 0.015 0.425" size="0.257 0.015 0.425" rgba="0.5811 0.4551 0.256 1" mass="1"/>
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
    <body name="ent13" pos="0.75 0.287 0" euler="0 0 0">
      <geom name="ent13_back" type="box" pos="0 -0.272 0.35" size="0.3155 0.015 0.35" rgba="0.5378 0.373 0.2615 1"/>
      <geom name="ent13_left" type="box" pos="-0.3005 0 0.35" size="0.015 0.287 0.35" rgba="0.5378 0.373 0.2615 1"/>
      <geom name="ent13_right" type="box" pos="0.3005 0 0.35" size="0.015 0.287 0.35" rgba="0.5378 0.373 0.2615 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2855 0.257 0.015" rgba="0.5378 0.373 0.2615 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2855 0.257 0.015" rgba="0.5378 0.373 0.2615 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.3155 0.287 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.302 0.35" size="0.3155 0.015 0.35" rgba="0.4571 0.3171 0.2223 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2555 0.257 0.015" rgba="0.3764 0.2611 0.183 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="5.537 4.7065 0.814" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.1045 0.1045 0.214" rgba="0.9048 0.8472 0.6426 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.1045 0.1045 0.214" rgba="0.9048 0.8472 0.6426 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.313 0.465 0.7705" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.1125 0.0815 0.0205" rgba="0.5924 0.2542 0.2606 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.1125 0.0815 0.0205" rgba="0.5924 0.2542 0.2606 1"/>
    </body>
    <body name="ent17" mocap="true" pos="3.313 0.155 0.7575" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.041 0.077 0.0075" rgba="0.0582 0.1345 0.1467 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.041 0.077 0.0075" rgba="0.0582 0.1345 0.1467 1"/>
    </body>
    <body name="ent18" mocap="true" pos="3.15 5.444 0.083" euler="0 0 3.1416">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.048 0.048 0.053" rgba="0.884 0.8555 0.7885 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.048 0.048 0.053" rgba="0.884 0.8555 0.7885 1"/>
    </body>
    <body name="ent19" mocap="true" pos="0.5517 5.6142 0.952" euler="0 0 3.1416">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.062 0.0365 0.052" rgba="0.7362 0.3319 0.1328 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.062 0.0365 0.052" rgba="0.7362 0.3319 0.1328 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.378 4.85 0.6055" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.0935 0.0055 0.0055" rgba="0.98 0.7722 0.0298 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.0935 0.0055 0.0055" rgba="0.98 0.7722 0.0298 1"/>
    </body>
    <body name="ent21" mocap="true" pos="0.8777 0.4583 0.0955" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.065 0.065 0.0055" rgba="0.7808 0.9108 0.9112 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.065 0.065 0.0055" rgba="0.7808 0.9108 0.9112 1"/>
    </body>
    <body name="ent22" mocap="true" pos="4.06 0.45 0.664" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.24 0.1865 0.064" rgba="0.9297 0.7528 0.6413 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.24 0.1865 0.064" rgba="0.9297 0.7528 0.6413 1"/>
    </body>
    <body name="ent23" mocap="true" pos="0.95 5.3428 0.932" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0825 0.0825 0.032" rgba="0.3715 0.4832 0.8696 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0825 0.0825 0.032" rgba="0.3715 0.4832 0.8696 1"/>
    </body>
    <body name="ent24" mocap="true" pos="4.06 1.85 0.6095" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.033 0.019 0.0095" rgba="0.8905 0.8166 0.3402 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.033 0.019 0.0095" rgba="0.8905 0.8166 0.3402 1"/>
    </body>
    <body name="ent25" mocap="true" pos="0.5517 5.3428 1.051" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 -50" size="0.0755 0.0755 0.151" rgba="0.2427 0.5499 0.6478 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 0" size="0.0755 0.0755 0.151" rgba="0.2427 0.5499 0.6478 1"/>
    </body>
    <body name="ent26" mocap="true" pos="2.9 0.155 0.8725" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.1715 0.147 0.1225" rgba="0.8096 0.5523 0.4462 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.1715 0.147 0.1225" rgba="0.8096 0.5523 0.4462 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.126 4.85 0.605" euler="0 0 -1.5708">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.043 0.028 0.005" rgba="0.2318 0.5281 0.8497 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.043 0.028 0.005" rgba="0.2318 0.5281 0.8497 1"/>
    </body>
    <body name="ent28" mocap="true" pos="1.3483 5.6142 1.03" euler="0 0 3.1416">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.065 0.065 0.13" rgba="0.2497 0.535 0.5823 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.065 0.065 0.13" rgba="0.2497 0.535 0.5823 1"/>
    </body>
    <body name="ent29" mocap="true" pos="0.95 5.6142 0.949" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0985 0.059 0.049" rgba="0.6706 0.7881 0.8849 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0985 0.059 0.049" rgba="0.6706 0.7881 0.8849 1"/>
    </body>
    <body name="ent30" mocap="true" pos="1.3483 5.3428 0.908" euler="0 0 3.1416">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0415 0.0775 0.008" rgba="0.1368 0.0744 0.0465 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0415 0.0775 0.008" rgba="0.1368 0.0744 0.0465 1"/>
    </body>
    <body name="ent31" mocap="true" pos="5.679 4.4935 0.6075" euler="0 0 1.5708">
      <geom name="ent31_box" type="box" pos="0 0 -50" size="0.026 0.026 0.0075" rgba="0.64 0.6279 0.2727 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 0" size="0.026 0.026 0.0075" rgba="0.64 0.6279 0.2727 1"/>
    </body>
    <body name="ent32" mocap="true" pos="0.378 5.018 0.6075" euler="0 0 -1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.0395 0.074 0.0075" rgba="0.1513 0.0429 0.0901 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.0395 0.074 0.0075" rgba="0.1513 0.0429 0.0901 1"/>
    </body>
    <body name="ent33" mocap="true" pos="2.487 0.465 0.758" euler="0 0 0">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.0425 0.0795 0.008" rgba="0.1109 0.0887 0.1616 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.0425 0.0795 0.008" rgba="0.1109 0.0887 0.1616 1"/>
    </body>
    <body name="ent34" mocap="true" pos="4.06 1.15 0.6135" euler="0 0 0">
      <geom name="ent34_box" type="box" pos="0 0 0" size="0.154 0.109 0.0135" rgba="0.3153 0.3588 0.4133 1"/>
      <geom name="ent34_ell" type="ellipsoid" pos="0 0 -50" size="0.154 0.109 0.0135" rgba="0.3153 0.3588 0.4133 1"/>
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
    <text name="lacma.seed" data="29"/>
    <text name="lacma.size" data="5.75 5.75"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="GarbageCan"/>
    <text name="lacma.ent05" data="SideTable"/>
    <text name="lacma.ent10" data="Safe"/>
    <text name="lacma.ent11" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent03 spot=3"/>
    <text name="lacma.ent16" data="Book on=ent01 spot=2"/>
    <text name="lacma.ent17" data="CellPhone on=ent01 spot=5"/>
    <text name="lacma.ent18" data="Mug on=ent11 spot=0"/>
    <text name="lacma.ent19" data="AlarmClock on=ent02 spot=5"/>
    <text name="lacma.ent20" data="Pencil on=ent05 spot=0"/>
    <text name="lacma.ent21" data="CD on=ent13 spot=1"/>
    <text name="lacma.ent22" data="Pillow on=ent00 spot=4"/>
    <text name="lacma.ent23" data="Bowl on=ent02 spot=0"/>
    <text name="lacma.ent24" data="KeyChain on=ent00 spot=0"/>
    <text name="lacma.ent25" data="Vase on=ent02 spot=2"/>
    <text name="lacma.ent26" data="Box on=ent01 spot=3"/>
    <text name="lacma.ent27" data="CreditCard on=ent05 spot=3"/>
    <text name="lacma.ent28" data="Vase on=ent02 spot=4"/>
    <text name="lacma.ent29" data="TissueBox on=ent02 spot=3"/>
    <text name="lacma.ent30" data="CellPhone on=ent02 spot=1"/>
    <text name="lacma.ent31" data="Watch on=ent03 spot=4"/>
    <text name="lacma.ent32" data="CellPhone on=ent05 spot=1"/>
    <text name="lacma.ent33" data="CellPhone on=ent01 spot=1"/>
    <text name="lacma.ent34" data="Laptop on=ent00 spot=2"/>
  </custom>
  <keyframe>
    <key name="start" qpos="2 5 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
