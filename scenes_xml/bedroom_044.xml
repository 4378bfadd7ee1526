<mujoco model="bedroom_044">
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
    <light name="sun" directional="true" pos="2.5 3 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="2.5 3 0" size="0 0 0.05" rgba="0.5869 0.4369 0.3646 1"/>
    <geom name="wall_s" type="box" pos="2.5 -0.05 1.3" size="2.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8276 0.8421 0.8456 1"/>
    <geom name="wall_n" type="box" pos="2.5 6.05 1.3" size="2.6 0.05 1.3" contype="0" conaffinity="1" rgba="0.8276 0.8421 0.8456 1"/>
    <geom name="wall_w" type="box" pos="-0.05 3 1.3" size="0.05 3 1.3" contype="0" conaffinity="1" rgba="0.8276 0.8421 0.8456 1"/>
    <geom name="wall_e" type="box" pos="5.05 3 1.3" size="0.05 3 1.3" contype="0" conaffinity="1" rgba="0.8276 0.8421 0.8456 1"/>
    <geom name="ceiling" type="box" pos="2.5 3 2.65" size="2.6 3.1 0.05" group="1" rgba="0.869 0.8842 0.8879 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.35 0.976 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0.05 0.3" size="0.7805 0.926 0.3" rgba="0.7956 0.8255 0.901 1"/>
      <geom name="ent00_v1" type="box" pos="0 -0.926 0.5" size="0.7805 0.05 0.5" rgba="0.6365 0.6604 0.7208 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.3" size="0.7805 0.976 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="3.5 5.718 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.725" size="0.564 0.282 0.025" rgba="0.4476 0.404 0.246 1"/>
      <geom name="ent01_v1" type="box" pos="0 0 0.35" size="0.3384 0.1692 0.35" rgba="0.358 0.3232 0.1968 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.375" size="0.564 0.282 0.375" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="4.778 5 0" euler="0 0 1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.43" size="0.488 0.222 0.43" rgba="0.4374 0.2264 0.1703 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.88" size="0.488 0.222 0.02" rgba="0.3499 0.1811 0.1362 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.45" size="0.488 0.222 0.45" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="0.2415 0.8 0" euler="0 0 -1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.575" size="0.2415 0.2415 0.025" rgba="0.6184 0.4808 0.3076 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.275" size="0.1449 0.1449 0.275" rgba="0.4947 0.3846 0.2461 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.3" size="0.2415 0.2415 0.3" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="1.75 5.814 0" euler="0 0 3.1416">
      <geom name="ent04_v0" type="box" pos="0 0 0.58" size="0.479 0.186 0.58" rgba="0.5898 0.6086 0.3889 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 1.18" size="0.479 0.186 0.02" rgba="0.4719 0.4868 0.3112 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.6" size="0.479 0.186 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="4.8 5.848 0" euler="0 0 3.1416">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.152 0.152 0.26" rgba="0.2692 0.3894 0.2835 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1368 0.1368 0.015" rgba="0.2154 0.3116 0.2268 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.152 0.152 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="0.368 2.2 0" euler="0 0 -1.5708">
      <geom name="ent06_v0" type="box" pos="0 0.1 0.225" size="0.368 0.268 0.225" rgba="0.5703 0.2329 0.3288 1"/>
      <geom name="ent06_v1" type="box" pos="0 -0.268 0.4" size="0.368 0.1 0.4" rgba="0.4563 0.1863 0.263 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.4" size="0.368 0.368 0.4" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="1.35 0.213 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.198 0.275" size="0.213 0.015 0.275" rgba="0.3261 0.4329 0.3828 1"/>
      <geom name="ent10_left" type="box" pos="-0.198 0 0.275" size="0.015 0.213 0.275" rgba="0.3261 0.4329 0.3828 1"/>
      <geom name="ent10_right" type="box" pos="0.198 0 0.275" size="0.015 0.213 0.275" rgba="0.3261 0.4329 0.3828 1"/>
      <geom name="ent10_top" type="box" pos="0 0 0.535" size="0.183 0.183 0.015" rgba="0.3261 0.4329 0.3828 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.015" size="0.183 0.183 0.015" rgba="0.3261 0.4329 0.3828 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.275" size="0.213 0.213 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.213 0.213 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="41.19" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.213 0.015 0.275" size="0.213 0.015 0.275" rgba="0.2771 0.368 0.3254 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="0.262 4.7 0" euler="0 0 -1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.247 0.425" size="0.3145 0.015 0.425" rgba="0.6121 0.5772 0.3274 1"/>
      <geom name="ent11_left" type="box" pos="-0.2995 0 0.425" size="0.015 0.262 0.425" rgba="0.6121 0.5772 0.3274 1"/>
      <geom name="ent11_right" type="box" pos="0.2995 0 0.425" size="0.015 0.262 0.425" rgba="0.6121 0.5772 0.3274 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.835" size="0.2845 0.232 0.015" rgba="0.6121 0.5772 0.3274 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2845 0.232 0.015" rgba="0.6121 0.5772 0.3274 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.425" size="0.3145 0.262 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.3145 0.262 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="42.56" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.3145 0.015 0.425" size="0.3145 0.015 0.425" rgba="0.5203 0.4906 0.2783 1" mass="1"/>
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
    <body name="ent13" pos="0.2265 3 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.2115 0.35" size="0.249 0.015 0.35" rgba="0.5935 0.4086 0.3668 1"/>
      <geom name="ent13_left" type="box" pos="-0.234 0 0.35" size="0.015 0.2265 0.35" rgba="0.5935 0.4086 0.3668 1"/>
      <geom name="ent13_right" type="box" pos="0.234 0 0.35" size="0.015 0.2265 0.35" rgba="0.5935 0.4086 0.3668 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.219 0.1965 0.015" rgba="0.5935 0.4086 0.3668 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.219 0.1965 0.015" rgba="0.5935 0.4086 0.3668 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.249 0.2265 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.2415 0.35" size="0.249 0.015 0.35" rgba="0.5045 0.3473 0.3118 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.189 0.1965 0.015" rgba="0.4154 0.286 0.2567 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="3.124 5.859 0.961" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 -50" size="0.103 0.103 0.211" rgba="0.8212 0.779 0.5828 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 0" size="0.103 0.103 0.211" rgba="0.8212 0.779 0.5828 1"/>
    </body>
    <body name="ent16" mocap="true" pos="1.75 5.907 1.22" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 0" size="0.11 0.08 0.02" rgba="0.5896 0.2514 0.2874 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 -50" size="0.11 0.08 0.02" rgba="0.5896 0.2514 0.2874 1"/>
    </body>
    <body name="ent17" mocap="true" pos="4.667 5.3253 0.9075" euler="0 0 1.5708">
      <geom name="ent17_box" type="box" pos="0 0 0" size="0.04 0.075 0.0075" rgba="0.0357 0.1318 0.1602 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 -50" size="0.04 0.075 0.0075" rgba="0.0357 0.1318 0.1602 1"/>
    </body>
    <body name="ent18" mocap="true" pos="0.3623 0.961 0.652" euler="0 0 -1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.047 0.047 0.052" rgba="0.8789 0.9358 0.8665 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.047 0.047 0.052" rgba="0.8789 0.9358 0.8665 1"/>
    </body>
    <body name="ent19" mocap="true" pos="4.667 5 0.9485" euler="0 0 1.5708">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.058 0.034 0.0485" rgba="0.7273 0.2625 0.1498 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.058 0.034 0.0485" rgba="0.7273 0.2625 0.1498 1"/>
    </body>
    <body name="ent20" mocap="true" pos="0.1207 0.8 0.6045" euler="0 0 -1.5708">
      <geom name="ent20_box" type="box" pos="0 0 0" size="0.08 0.0045 0.0045" rgba="0.98 0.8008 0.053 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 -50" size="0.08 0.0045 0.0045" rgba="0.98 0.8008 0.053 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.876 5.859 0.7545" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.056 0.056 0.0045" rgba="0.8721 0.8861 0.8539 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.056 0.056 0.0045" rgba="0.8721 0.8861 0.8539 1"/>
    </body>
    <body name="ent22" mocap="true" pos="4.889 5 0.907" euler="0 0 1.5708">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.0235 0.0235 0.007" rgba="0.6595 0.5674 0.2092 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.0235 0.0235 0.007" rgba="0.6595 0.5674 0.2092 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.0693 5.721 1.2335" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.0865 0.0865 0.0335" rgba="0.3479 0.5115 0.7741 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.0865 0.0865 0.0335" rgba="0.3479 0.5115 0.7741 1"/>
    </body>
    <body name="ent24" mocap="true" pos="2.0693 5.907 1.2055" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 0" size="0.0905 0.0055 0.0055" rgba="0.9366 0.7619 0.0843 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 -50" size="0.0905 0.0055 0.0055" rgba="0.9366 0.7619 0.0843 1"/>
    </body>
    <body name="ent25" mocap="true" pos="3.7402 1.026 0.616" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.182 0.1285 0.016" rgba="0.3987 0.4199 0.4238 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.182 0.1285 0.016" rgba="0.3987 0.4199 0.4238 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.3623 0.639 0.657" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 0" size="0.052 0.052 0.057" rgba="0.8351 0.887 0.879 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 -50" size="0.052 0.052 0.057" rgba="0.8351 0.887 0.879 1"/>
    </body>
    <body name="ent27" mocap="true" pos="3.124 5.577 0.756" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 0" size="0.074 0.006 0.006" rgba="0.1465 0.1345 0.7635 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 -50" size="0.074 0.006 0.006" rgba="0.1465 0.1345 0.7635 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.2265 3.0945 0.0955" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.0445 0.029 0.0055" rgba="0.2591 0.5068 0.7365 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.0445 0.029 0.0055" rgba="0.2591 0.5068 0.7365 1"/>
    </body>
    <body name="ent29" mocap="true" pos="4.667 4.6747 0.919" euler="0 0 1.5708">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.1055 0.0765 0.019" rgba="0.5775 0.2736 0.3183 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.1055 0.0765 0.019" rgba="0.5775 0.2736 0.3183 1"/>
    </body>
    <body name="ent30" mocap="true" pos="0.3623 0.8 0.6575" euler="0 0 -1.5708">
      <geom name="ent30_box" type="box" pos="0 0 0" size="0.0525 0.0525 0.0575" rgba="0.8589 0.9756 0.8391 1"/>
      <geom name="ent30_ell" type="ellipsoid" pos="0 0 -50" size="0.0525 0.0525 0.0575" rgba="0.8589 0.9756 0.8391 1"/>
    </body>
    <body name="ent31" mocap="true" pos="1.4307 5.721 1.2585" euler="0 0 3.1416">
      <geom name="ent31_box" type="box" pos="0 0 0" size="0.0535 0.0535 0.0585" rgba="0.9523 0.9563 0.8575 1"/>
      <geom name="ent31_ell" type="ellipsoid" pos="0 0 -50" size="0.0535 0.0535 0.0585" rgba="0.9523 0.9563 0.8575 1"/>
    </body>
    <body name="ent32" mocap="true" pos="4.889 5.3253 0.9075" euler="0 0 1.5708">
      <geom name="ent32_box" type="box" pos="0 0 0" size="0.041 0.077 0.0075" rgba="0.0536 0.084 0.1724 1"/>
      <geom name="ent32_ell" type="ellipsoid" pos="0 0 -50" size="0.041 0.077 0.0075" rgba="0.0536 0.084 0.1724 1"/>
    </body>
    <body name="ent33" mocap="true" pos="3.876 5.577 0.755" euler="0 0 3.1416">
      <geom name="ent33_box" type="box" pos="0 0 0" size="0.083 0.005 0.005" rgba="0.9044 0.7252 0.1078 1"/>
      <geom name="ent33_ell" type="ellipsoid" pos="0 0 -50" size="0.083 0.005 0.005" rgba="0.9044 0.7252 0.1078 1"/>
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
    <text name="lacma.seed" data="44"/>
    <text name="lacma.size" data="5 6"/>
    <text name="lacma.ent00" data="Bed"/>
    <text name="lacma.ent01" data="Desk"/>
    <text name="lacma.ent02" data="Dresser"/>
    <text name="lacma.ent03" data="SideTable"/>
    <text name="lacma.ent04" data="Shelf"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="ArmChair"/>
    <text name="lacma.ent10" data="Safe"/>
    <text name="lacma.ent11" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent15" data="DeskLamp on=ent01 spot=5"/>
    <text name="lacma.ent16" data="Book on=ent04 spot=3"/>
    <text name="lacma.ent17" data="CellPhone on=ent02 spot=2"/>
    <text name="lacma.ent18" data="Mug on=ent03 spot=1"/>
    <text name="lacma.ent19" data="AlarmClock on=ent02 spot=0"/>
    <text name="lacma.ent20" data="Pencil on=ent03 spot=3"/>
    <text name="lacma.ent21" data="CD on=ent01 spot=4"/>
    <text name="lacma.ent22" data="Watch on=ent02 spot=3"/>
    <text name="lacma.ent23" data="Bowl on=ent04 spot=1"/>
    <text name="lacma.ent24" data="Pencil on=ent04 spot=4"/>
    <text name="lacma.ent25" data="Laptop on=ent00 spot=3"/>
    <text name="lacma.ent26" data="Mug on=ent03 spot=2"/>
    <text name="lacma.ent27" data="Pen on=ent01 spot=2"/>
    <text name="lacma.ent28" data="CreditCard on=ent13 spot=2"/>
    <text name="lacma.ent29" data="Book on=ent02 spot=1"/>
    <text name="lacma.ent30" data="Mug on=ent03 spot=0"/>
    <text name="lacma.ent31" data="Mug on=ent04 spot=2"/>
    <text name="lacma.ent32" data="CellPhone on=ent02 spot=5"/>
    <text name="lacma.ent33" data="Pencil on=ent01 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="0.25 3.5 3.1416 0 0 0 0 0"/>
  </keyframe>
</mujoco>
