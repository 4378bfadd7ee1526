<mujoco model="kitchen_021">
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
    <light name="sun" directional="true" pos="3.25 2.5 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3.25 2.5 0" size="0 0 0.05" rgba="0.6612 0.6579 0.6382 1"/>
    <geom name="wall_s" type="box" pos="3.25 -0.05 1.3" size="3.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.9046 0.8307 0.7851 1"/>
    <geom name="wall_n" type="box" pos="3.25 5.05 1.3" size="3.35 0.05 1.3" contype="0" conaffinity="1" rgba="0.9046 0.8307 0.7851 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.5 1.3" size="0.05 2.5 1.3" contype="0" conaffinity="1" rgba="0.9046 0.8307 0.7851 1"/>
    <geom name="wall_e" type="box" pos="6.55 2.5 1.3" size="0.05 2.5 1.3" contype="0" conaffinity="1" rgba="0.9046 0.8307 0.7851 1"/>
    <geom name="ceiling" type="box" pos="3.25 2.5 2.65" size="3.35 2.6 0.05" group="1" rgba="0.9498 0.8723 0.8243 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="2.4 4.724 0" euler="0 0 3.1416">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="1.062 0.276 0.44" rgba="0.7669 0.8177 0.7469 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="1.062 0.276 0.02" rgba="0.6135 0.6542 0.5975 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="1.062 0.276 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="4.95 4.673 0" euler="0 0 3.1416">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4745 0.327 0.4" rgba="0.8248 0.8991 0.9233 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.267 0.46" size="0.4745 0.06 0.46" rgba="0.6598 0.7193 0.7387 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4745 0.327 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.303 0.75 0" euler="0 0 -1.5708">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.391 0.303 0.45" rgba="0.1247 0.1361 0.2046 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.361 0.273 0.01" rgba="0.0997 0.1089 0.1637 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.391 0.303 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="6.199 2.25 0" euler="0 0 1.5708">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="1.126 0.301 0.44" rgba="0.8284 0.8064 0.6493 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="1.126 0.301 0.02" rgba="0.6627 0.6451 0.5194 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="1.126 0.301 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="2.1 2.3 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.628 0.4035 0.025" rgba="0.4723 0.3108 0.1876 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.3768 0.2421 0.355" rgba="0.3778 0.2486 0.15 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.628 0.4035 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="1.2 0.151 0" euler="0 0 0">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.151 0.151 0.26" rgba="0.3323 0.2712 0.2392 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.1359 0.1359 0.015" rgba="0.2659 0.2169 0.1913 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.151 0.151 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="2.45 0.411 0" euler="0 0 0">
      <geom name="ent10_back" type="box" pos="0 -0.396 0.9" size="0.4565 0.015 0.9" rgba="0.834 0.896 0.9093 1"/>
      <geom name="ent10_left" type="box" pos="-0.4415 0 0.9" size="0.015 0.411 0.9" rgba="0.834 0.896 0.9093 1"/>
      <geom name="ent10_right" type="box" pos="0.4415 0 0.9" size="0.015 0.411 0.9" rgba="0.834 0.896 0.9093 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.4265 0.381 0.015" rgba="0.834 0.896 0.9093 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.4265 0.381 0.015" rgba="0.834 0.896 0.9093 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.4565 0.411 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.4565 0.411 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="45.22" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.4565 0.015 0.9" size="0.4565 0.015 0.9" rgba="0.7089 0.7616 0.7729 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="6.314 3.1 0.92" euler="0 0 1.5708">
      <geom name="ent11_back" type="box" pos="0 -0.171 0.16" size="0.256 0.015 0.16" rgba="0.0969 0.1415 0.2356 1"/>
      <geom name="ent11_left" type="box" pos="-0.241 0 0.16" size="0.015 0.186 0.16" rgba="0.0969 0.1415 0.2356 1"/>
      <geom name="ent11_right" type="box" pos="0.241 0 0.16" size="0.015 0.186 0.16" rgba="0.0969 0.1415 0.2356 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.226 0.156 0.015" rgba="0.0969 0.1415 0.2356 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.226 0.156 0.015" rgba="0.0969 0.1415 0.2356 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.256 0.186 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.256 0.186 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.71" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.256 0.015 0.16" size="0.256 0.015 0.16" rgba="0.0824 0.1203 0.2002 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="0.259 3.6 0" euler="0 0 -1.5708">
      <geom name="ent12_back" type="box" pos="0 -0.244 0.425" size="0.3105 0.015 0.425" rgba="0.6916 0.5752 0.2918 1"/>
      <geom name="ent12_left" type="box" pos="-0.2955 0 0.425" size="0.015 0.259 0.425" rgba="0.6916 0.5752 0.2918 1"/>
      <geom name="ent12_right" type="box" pos="0.2955 0 0.425" size="0.015 0.259 0.425" rgba="0.6916 0.5752 0.2918 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.2805 0.229 0.015" rgba="0.6916 0.5752 0.2918 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.2805 0.229 0.015" rgba="0.6916 0.5752 0.2918 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.3105 0.259 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.3105 0.259 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="42.49" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.3105 0.015 0.425" size="0.3105 0.015 0.425" rgba="0.5879 0.4889 0.248 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="0.284 4.45 0" euler="0 0 -1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.269 0.35" size="0.312 0.015 0.35" rgba="0.5665 0.4035 0.3187 1"/>
      <geom name="ent13_left" type="box" pos="-0.297 0 0.35" size="0.015 0.284 0.35" rgba="0.5665 0.4035 0.3187 1"/>
      <geom name="ent13_right" type="box" pos="0.297 0 0.35" size="0.015 0.284 0.35" rgba="0.5665 0.4035 0.3187 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.282 0.254 0.015" rgba="0.5665 0.4035 0.3187 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.282 0.254 0.015" rgba="0.5665 0.4035 0.3187 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.312 0.284 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.299 0.35" size="0.312 0.015 0.35" rgba="0.4815 0.343 0.2709 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.252 0.254 0.015" rgba="0.3966 0.2825 0.2231 1" mass="0.5"/>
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
    <body name="ent15" mocap="true" pos="4.6337 4.4795 0.953" euler="0 0 3.1416">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.041 0.102 0.153" rgba="0.7486 0.6856 0.7919 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.041 0.102 0.153" rgba="0.7486 0.6856 0.7919 1"/>
    </body>
    <body name="ent16" mocap="true" pos="2.45 0.6015 0.892" euler="0 0 0">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.042 0.042 0.042" rgba="0.8699 0.0636 0.1229 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.042 0.042 0.042" rgba="0.8699 0.0636 0.1229 1"/>
    </body>
    <body name="ent17" mocap="true" pos="3.285 4.724 0.955" euler="0 0 3.1416">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.0905 0.0905 0.035" rgba="0.36 0.5745 0.8165 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.0905 0.0905 0.035" rgba="0.36 0.5745 0.8165 1"/>
    </body>
    <body name="ent18" mocap="true" pos="6.199 1.3117 0.979" euler="0 0 1.5708">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.0535 0.0535 0.059" rgba="0.8878 0.8871 0.8597 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.0535 0.0535 0.059" rgba="0.8878 0.8871 0.8597 1"/>
    </body>
    <body name="ent19" mocap="true" pos="2.1 2.5017 0.77" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.1535 0.0205 0.01" rgba="0.6681 0.625 0.8242 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.1535 0.0205 0.01" rgba="0.6681 0.625 0.8242 1"/>
    </body>
    <body name="ent20" mocap="true" pos="2.5187 2.0983 0.7945" euler="0 0 0">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.049 0.0345 0.0345" rgba="0.5668 0.3808 0.2095 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.049 0.0345 0.0345" rgba="0.5668 0.3808 0.2095 1"/>
    </body>
    <body name="ent21" mocap="true" pos="2.577 4.724 0.9345" euler="0 0 3.1416">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.1205 0.1205 0.0145" rgba="0.9353 0.9162 0.9778 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.1205 0.1205 0.0145" rgba="0.9353 0.9162 0.9778 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.931 4.724 0.9475" euler="0 0 3.1416">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.023 0.023 0.0275" rgba="0.9637 0.934 0.8113 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.023 0.023 0.0275" rgba="0.9637 0.934 0.8113 1"/>
    </body>
    <body name="ent23" mocap="true" pos="2.223 4.724 0.962" euler="0 0 3.1416">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.042 0.042 0.042" rgba="0.7722 0.1097 0.1748 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.042 0.042 0.042" rgba="0.7722 0.1097 0.1748 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.869 4.724 0.9685" euler="0 0 3.1416">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.024 0.024 0.0485" rgba="0.1148 0.104 0.1774 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.024 0.024 0.0485" rgba="0.1148 0.104 0.1774 1"/>
    </body>
    <body name="ent25" mocap="true" pos="2.1 2.0983 0.7705" euler="0 0 0">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.1575 0.021 0.0105" rgba="0.7233 0.7309 0.805 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.1575 0.021 0.0105" rgba="0.7233 0.7309 0.805 1"/>
    </body>
    <body name="ent26" mocap="true" pos="1.6813 2.0983 0.809" euler="0 0 0">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.0245 0.0245 0.049" rgba="0.98 0.9252 0.98 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.0245 0.0245 0.049" rgba="0.98 0.9252 0.98 1"/>
    </body>
    <body name="ent27" mocap="true" pos="2.1657 0.6015 0.8825" euler="0 0 0">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.027 0.027 0.0325" rgba="0.9361 0.9734 0.8372 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.027 0.027 0.0325" rgba="0.9361 0.9734 0.8372 1"/>
    </body>
    <body name="ent28" mocap="true" pos="6.199 2.0623 0.9495" euler="0 0 1.5708">
      <geom name="ent28_box" type="box" pos="0 0 0" size="0.147 0.0395 0.0295" rgba="0.3663 0.2467 0.3714 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 -50" size="0.147 0.0395 0.0295" rgba="0.3663 0.2467 0.3714 1"/>
    </body>
    <body name="ent29" mocap="true" pos="5.2663 4.4795 0.8205" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 0" size="0.0505 0.0355 0.0205" rgba="0.9466 0.7859 0.1265 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 -50" size="0.0505 0.0355 0.0205" rgba="0.9466 0.7859 0.1265 1"/>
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
    <text name="lacma.room_type" data="kitchen"/>
    <text name="lacma.seed" data="21"/>
    <text name="lacma.size" data="6.5 5"/>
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
    <text name="lacma.ent15" data="Faucet on=ent01 spot=2"/>
    <text name="lacma.ent16" data="Apple on=ent10 spot=0"/>
    <text name="lacma.ent17" data="Bowl on=ent00 spot=4"/>
    <text name="lacma.ent18" data="Mug on=ent03 spot=4"/>
    <text name="lacma.ent19" data="Knife on=ent04 spot=0"/>
    <text name="lacma.ent20" data="Potato on=ent04 spot=5"/>
    <text name="lacma.ent21" data="Plate on=ent00 spot=0"/>
    <text name="lacma.ent22" data="Egg on=ent00 spot=2"/>
    <text name="lacma.ent23" data="Apple on=ent00 spot=1"/>
    <text name="lacma.ent24" data="PepperShaker on=ent00 spot=3"/>
    <text name="lacma.ent25" data="Knife on=ent04 spot=3"/>
    <text name="lacma.ent26" data="SaltShaker on=ent04 spot=4"/>
    <text name="lacma.ent27" data="Egg on=ent10 spot=1"/>
    <text name="lacma.ent28" data="Ladle on=ent03 spot=0"/>
    <text name="lacma.ent29" data="DishSponge on=ent01 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="4.25 0.75 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
