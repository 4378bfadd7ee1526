<mujoco model="kitchen_028">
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
    <light name="sun" directional="true" pos="3 2.875 5" dir="-0.3 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="3 2.875 0" size="0 0 0.05" rgba="0.6817 0.7327 0.5972 1"/>
    <geom name="wall_s" type="box" pos="3 -0.05 1.3" size="3.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.9012 0.8698 0.7955 1"/>
    <geom name="wall_n" type="box" pos="3 5.8 1.3" size="3.1 0.05 1.3" contype="0" conaffinity="1" rgba="0.9012 0.8698 0.7955 1"/>
    <geom name="wall_w" type="box" pos="-0.05 2.875 1.3" size="0.05 2.875 1.3" contype="0" conaffinity="1" rgba="0.9012 0.8698 0.7955 1"/>
    <geom name="wall_e" type="box" pos="6.05 2.875 1.3" size="0.05 2.875 1.3" contype="0" conaffinity="1" rgba="0.9012 0.8698 0.7955 1"/>
    <geom name="ceiling" type="box" pos="3 2.875 2.65" size="3.1 2.975 0.05" group="1" rgba="0.9462 0.9133 0.8353 1"/>
    <body name="agent" pos="0 0 0.3">
      <joint name="agent_x" type="slide" axis="1 0 0"/>
      <joint name="agent_y" type="slide" axis="0 1 0"/>
      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>
      <geom name="agent_col" type="sphere" size="0.12" mass="40" contype="1" conaffinity="0" margin="0.1" group="3"/>
      <geom name="agent_body" type="capsule" fromto="0 0 -0.15 0 0 0.95" size="0.12" group="2" rgba="0.2 0.6 0.9 1"/>
      <camera name="ego" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    </body>
    <body name="ent00" pos="3.3 0.321 0" euler="0 0 0">
      <geom name="ent00_v0" type="box" pos="0 0 0.44" size="1.193 0.321 0.44" rgba="0.7499 0.7939 0.7919 1"/>
      <geom name="ent00_v1" type="box" pos="0 0 0.9" size="1.193 0.321 0.02" rgba="0.5999 0.6351 0.6335 1"/>
      <geom name="ent00_col" type="box" pos="0 0 0.46" size="1.193 0.321 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent01" pos="5.702 0.65 0" euler="0 0 1.5708">
      <geom name="ent01_v0" type="box" pos="0 0 0.4" size="0.4325 0.298 0.4" rgba="0.8076 0.7962 0.8615 1"/>
      <geom name="ent01_v1" type="box" pos="0 -0.238 0.46" size="0.4325 0.06 0.46" rgba="0.646 0.637 0.6892 1"/>
      <geom name="ent01_col" type="box" pos="0 0 0.46" size="0.4325 0.298 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent02" pos="0.85 5.462 0" euler="0 0 3.1416">
      <geom name="ent02_v0" type="box" pos="0 0 0.45" size="0.3715 0.288 0.45" rgba="0.2519 0.2347 0.2895 1"/>
      <geom name="ent02_v1" type="box" pos="0 0 0.91" size="0.3415 0.258 0.01" rgba="0.2015 0.1877 0.2316 1"/>
      <geom name="ent02_col" type="box" pos="0 0 0.46" size="0.3715 0.288 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent03" pos="4.05 5.4835 0" euler="0 0 3.1416">
      <geom name="ent03_v0" type="box" pos="0 0 0.44" size="0.941 0.2665 0.44" rgba="0.8513 0.8277 0.7517 1"/>
      <geom name="ent03_v1" type="box" pos="0 0 0.9" size="0.941 0.2665 0.02" rgba="0.681 0.6621 0.6014 1"/>
      <geom name="ent03_col" type="box" pos="0 0 0.46" size="0.941 0.2665 0.46" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent04" pos="3.35 3.45 0" euler="0 0 0">
      <geom name="ent04_v0" type="box" pos="0 0 0.735" size="0.6225 0.4 0.025" rgba="0.5802 0.3499 0.2495 1"/>
      <geom name="ent04_v1" type="box" pos="0 0 0.355" size="0.3735 0.24 0.355" rgba="0.4642 0.2799 0.1996 1"/>
      <geom name="ent04_col" type="box" pos="0 0 0.38" size="0.6225 0.4 0.38" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent05" pos="5.8 3.35 0" euler="0 0 1.5708">
      <geom name="ent05_v0" type="box" pos="0 0 0.26" size="0.2 0.2 0.26" rgba="0.3086 0.3032 0.2942 1"/>
      <geom name="ent05_v1" type="box" pos="0 0 0.535" size="0.18 0.18 0.015" rgba="0.2469 0.2426 0.2353 1"/>
      <geom name="ent05_col" type="box" pos="0 0 0.275" size="0.2 0.2 0.275" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
    </body>
    <body name="ent06" pos="1.05 0.1595 0" euler="0 0 0">
      <geom name="ent06_v0" type="box" pos="0 0 0.58" size="0.4105 0.1595 0.58" rgba="0.6792 0.5728 0.426 1"/>
      <geom name="ent06_v1" type="box" pos="0 0 1.18" size="0.4105 0.1595 0.02" rgba="0.5433 0.4583 0.3408 1"/>
      <geom name="ent06_col" type="box" pos="0 0 0.6" size="0.4105 0.1595 0.6" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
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
    <body name="ent10" pos="0.3965 1.1 0" euler="0 0 -1.5708">
      <geom name="ent10_back" type="box" pos="0 -0.3815 0.9" size="0.4405 0.015 0.9" rgba="0.8785 0.9231 0.9772 1"/>
      <geom name="ent10_left" type="box" pos="-0.4255 0 0.9" size="0.015 0.3965 0.9" rgba="0.8785 0.9231 0.9772 1"/>
      <geom name="ent10_right" type="box" pos="0.4255 0 0.9" size="0.015 0.3965 0.9" rgba="0.8785 0.9231 0.9772 1"/>
      <geom name="ent10_top" type="box" pos="0 0 1.785" size="0.4105 0.3665 0.015" rgba="0.8785 0.9231 0.9772 1"/>
      <geom name="ent10_bottom" type="box" pos="0 0 0.835" size="0.4105 0.3665 0.015" rgba="0.8785 0.9231 0.9772 1"/>
      <geom name="ent10_col" type="box" pos="0 0 0.9" size="0.4405 0.3965 0.9" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent10_door" pos="-0.4405 0.3965 0">
        <joint name="ent10_joint" type="hinge" axis="0 0 1" damping="44.88" armature="1.0"/>
        <geom name="ent10_door" type="box" pos="0.4405 0.015 0.9" size="0.4405 0.015 0.9" rgba="0.7467 0.7846 0.8306 1" mass="1"/>
      </body>
    </body>
    <body name="ent11" pos="4.2055 0.1945 0.92" euler="0 0 0">
      <geom name="ent11_back" type="box" pos="0 -0.1795 0.16" size="0.2675 0.015 0.16" rgba="0.1558 0.0784 0.2045 1"/>
      <geom name="ent11_left" type="box" pos="-0.2525 0 0.16" size="0.015 0.1945 0.16" rgba="0.1558 0.0784 0.2045 1"/>
      <geom name="ent11_right" type="box" pos="0.2525 0 0.16" size="0.015 0.1945 0.16" rgba="0.1558 0.0784 0.2045 1"/>
      <geom name="ent11_top" type="box" pos="0 0 0.305" size="0.2375 0.1645 0.015" rgba="0.1558 0.0784 0.2045 1"/>
      <geom name="ent11_bottom" type="box" pos="0 0 0.015" size="0.2375 0.1645 0.015" rgba="0.1558 0.0784 0.2045 1"/>
      <geom name="ent11_col" type="box" pos="0 0 0.16" size="0.2675 0.1945 0.16" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent11_door" pos="-0.2675 0.1945 0">
        <joint name="ent11_joint" type="hinge" axis="0 0 1" damping="41.86" armature="1.0"/>
        <geom name="ent11_door" type="box" pos="0.2675 0.015 0.16" size="0.2675 0.015 0.16" rgba="0.1324 0.0666 0.1739 1" mass="1"/>
      </body>
    </body>
    <body name="ent12" pos="5.761 2.25 0" euler="0 0 1.5708">
      <geom name="ent12_back" type="box" pos="0 -0.224 0.425" size="0.2865 0.015 0.425" rgba="0.5542 0.538 0.3791 1"/>
      <geom name="ent12_left" type="box" pos="-0.2715 0 0.425" size="0.015 0.239 0.425" rgba="0.5542 0.538 0.3791 1"/>
      <geom name="ent12_right" type="box" pos="0.2715 0 0.425" size="0.015 0.239 0.425" rgba="0.5542 0.538 0.3791 1"/>
      <geom name="ent12_top" type="box" pos="0 0 0.835" size="0.2565 0.209 0.015" rgba="0.5542 0.538 0.3791 1"/>
      <geom name="ent12_bottom" type="box" pos="0 0 0.015" size="0.2565 0.209 0.015" rgba="0.5542 0.538 0.3791 1"/>
      <geom name="ent12_col" type="box" pos="0 0 0.425" size="0.2865 0.239 0.425" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent12_door" pos="-0.2865 0.239 0">
        <joint name="ent12_joint" type="hinge" axis="0 0 1" damping="42.13" armature="1.0"/>
        <geom name="ent12_door" type="box" pos="0.2865 0.015 0.425" size="0.2865 0.015 0.425" rgba="0.4711 0.4573 0.3223 1" mass="1"/>
      </body>
    </body>
    <body name="ent13" pos="5.738 4.7 0" euler="0 0 1.5708">
      <geom name="ent13_back" type="box" pos="0 -0.247 0.35" size="0.2885 0.015 0.35" rgba="0.5898 0.4964 0.2767 1"/>
      <geom name="ent13_left" type="box" pos="-0.2735 0 0.35" size="0.015 0.262 0.35" rgba="0.5898 0.4964 0.2767 1"/>
      <geom name="ent13_right" type="box" pos="0.2735 0 0.35" size="0.015 0.262 0.35" rgba="0.5898 0.4964 0.2767 1"/>
      <geom name="ent13_top" type="box" pos="0 0 0.685" size="0.2585 0.232 0.015" rgba="0.5898 0.4964 0.2767 1"/>
      <geom name="ent13_bottom" type="box" pos="0 0 0.015" size="0.2585 0.232 0.015" rgba="0.5898 0.4964 0.2767 1"/>
      <geom name="ent13_col" type="box" pos="0 0 0.35" size="0.2885 0.262 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent13_door" pos="0 0 0">
        <joint name="ent13_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent13_front" type="box" pos="0 0.277 0.35" size="0.2885 0.015 0.35" rgba="0.5014 0.422 0.2352 1" mass="0.5"/>
        <geom name="ent13_tray" type="box" pos="0 0 0.075" size="0.2285 0.232 0.015" rgba="0.4129 0.3475 0.1937 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent14" pos="0.285 2.45 0" euler="0 0 -1.5708">
      <geom name="ent14_back" type="box" pos="0 -0.27 0.35" size="0.3135 0.015 0.35" rgba="0.4899 0.4188 0.3409 1"/>
      <geom name="ent14_left" type="box" pos="-0.2985 0 0.35" size="0.015 0.285 0.35" rgba="0.4899 0.4188 0.3409 1"/>
      <geom name="ent14_right" type="box" pos="0.2985 0 0.35" size="0.015 0.285 0.35" rgba="0.4899 0.4188 0.3409 1"/>
      <geom name="ent14_top" type="box" pos="0 0 0.685" size="0.2835 0.255 0.015" rgba="0.4899 0.4188 0.3409 1"/>
      <geom name="ent14_bottom" type="box" pos="0 0 0.015" size="0.2835 0.255 0.015" rgba="0.4899 0.4188 0.3409 1"/>
      <geom name="ent14_col" type="box" pos="0 0 0.35" size="0.3135 0.285 0.35" contype="0" conaffinity="1" group="3" rgba="0.9 0.2 0.2 0.3"/>
      <body name="ent14_door" pos="0 0 0">
        <joint name="ent14_joint" type="slide" axis="0 1 0" damping="56.57" armature="1.0"/>
        <geom name="ent14_front" type="box" pos="0 0.3 0.35" size="0.3135 0.015 0.35" rgba="0.4164 0.356 0.2898 1" mass="0.5"/>
        <geom name="ent14_tray" type="box" pos="0 0 0.075" size="0.2535 0.255 0.015" rgba="0.3429 0.2932 0.2386 1" mass="0.5"/>
      </body>
    </body>
    <body name="ent15" mocap="true" pos="5.761 0.65 0.9615" euler="0 0 1.5708">
      <geom name="ent15_box" type="box" pos="0 0 0" size="0.043 0.1075 0.1615" rgba="0.7742 0.7333 0.7902 1"/>
      <geom name="ent15_ell" type="ellipsoid" pos="0 0 -50" size="0.043 0.1075 0.1615" rgba="0.7742 0.7333 0.7902 1"/>
    </body>
    <body name="ent16" mocap="true" pos="3.8932 5.4835 0.9615" euler="0 0 3.1416">
      <geom name="ent16_box" type="box" pos="0 0 -50" size="0.0415 0.0415 0.0415" rgba="0.8078 0.0305 0.0869 1"/>
      <geom name="ent16_ell" type="ellipsoid" pos="0 0 0" size="0.0415 0.0415 0.0415" rgba="0.8078 0.0305 0.0869 1"/>
    </body>
    <body name="ent17" mocap="true" pos="3.35 3.25 0.798" euler="0 0 0">
      <geom name="ent17_box" type="box" pos="0 0 -50" size="0.0975 0.0975 0.038" rgba="0.2969 0.5008 0.8016 1"/>
      <geom name="ent17_ell" type="ellipsoid" pos="0 0 0" size="0.0975 0.0975 0.038" rgba="0.2969 0.5008 0.8016 1"/>
    </body>
    <body name="ent18" mocap="true" pos="2.935 3.65 0.816" euler="0 0 0">
      <geom name="ent18_box" type="box" pos="0 0 0" size="0.051 0.051 0.056" rgba="0.9066 0.8521 0.8047 1"/>
      <geom name="ent18_ell" type="ellipsoid" pos="0 0 -50" size="0.051 0.051 0.056" rgba="0.9066 0.8521 0.8047 1"/>
    </body>
    <body name="ent19" mocap="true" pos="3.35 3.65 0.7705" euler="0 0 0">
      <geom name="ent19_box" type="box" pos="0 0 0" size="0.154 0.0205 0.0105" rgba="0.6407 0.6516 0.7154 1"/>
      <geom name="ent19_ell" type="ellipsoid" pos="0 0 -50" size="0.154 0.0205 0.0105" rgba="0.6407 0.6516 0.7154 1"/>
    </body>
    <body name="ent20" mocap="true" pos="4.5205 5.4835 0.953" euler="0 0 3.1416">
      <geom name="ent20_box" type="box" pos="0 0 -50" size="0.047 0.033 0.033" rgba="0.6449 0.52 0.247 1"/>
      <geom name="ent20_ell" type="ellipsoid" pos="0 0 0" size="0.047 0.033 0.033" rgba="0.6449 0.52 0.247 1"/>
    </body>
    <body name="ent21" mocap="true" pos="3.765 3.25 0.7755" euler="0 0 0">
      <geom name="ent21_box" type="box" pos="0 0 -50" size="0.129 0.129 0.0155" rgba="0.98 0.98 0.903 1"/>
      <geom name="ent21_ell" type="ellipsoid" pos="0 0 0" size="0.129 0.129 0.0155" rgba="0.98 0.98 0.903 1"/>
    </body>
    <body name="ent22" mocap="true" pos="2.935 3.25 0.7925" euler="0 0 0">
      <geom name="ent22_box" type="box" pos="0 0 -50" size="0.027 0.027 0.0325" rgba="0.98 0.9294 0.8275 1"/>
      <geom name="ent22_ell" type="ellipsoid" pos="0 0 0" size="0.027 0.027 0.0325" rgba="0.98 0.9294 0.8275 1"/>
    </body>
    <body name="ent23" mocap="true" pos="3.4988 0.321 0.936" euler="0 0 0">
      <geom name="ent23_box" type="box" pos="0 0 -50" size="0.132 0.132 0.016" rgba="0.9194 0.9651 0.8702 1"/>
      <geom name="ent23_ell" type="ellipsoid" pos="0 0 0" size="0.132 0.132 0.016" rgba="0.9194 0.9651 0.8702 1"/>
    </body>
    <body name="ent24" mocap="true" pos="1.3237 0.0797 1.282" euler="0 0 0">
      <geom name="ent24_box" type="box" pos="0 0 -50" size="0.032 0.032 0.082" rgba="0.3911 0.6853 0.3791 1"/>
      <geom name="ent24_ell" type="ellipsoid" pos="0 0 0" size="0.032 0.032 0.082" rgba="0.3911 0.6853 0.3791 1"/>
    </body>
    <body name="ent25" mocap="true" pos="4.2068 5.4835 0.929" euler="0 0 3.1416">
      <geom name="ent25_box" type="box" pos="0 0 0" size="0.137 0.0185 0.009" rgba="0.6749 0.7521 0.7046 1"/>
      <geom name="ent25_ell" type="ellipsoid" pos="0 0 -50" size="0.137 0.0185 0.009" rgba="0.6749 0.7521 0.7046 1"/>
    </body>
    <body name="ent26" mocap="true" pos="0.5797 0.8263 0.891" euler="0 0 -1.5708">
      <geom name="ent26_box" type="box" pos="0 0 -50" size="0.041 0.041 0.041" rgba="0.8161 0.1373 0.0266 1"/>
      <geom name="ent26_ell" type="ellipsoid" pos="0 0 0" size="0.041 0.041 0.041" rgba="0.8161 0.1373 0.0266 1"/>
    </body>
    <body name="ent27" mocap="true" pos="0.85 5.333 1.022" euler="0 0 3.1416">
      <geom name="ent27_box" type="box" pos="0 0 -50" size="0.093 0.074 0.102" rgba="0.6757 0.6688 0.617 1"/>
      <geom name="ent27_ell" type="ellipsoid" pos="0 0 0" size="0.093 0.074 0.102" rgba="0.6757 0.6688 0.617 1"/>
    </body>
    <body name="ent28" mocap="true" pos="0.2133 1.3737 0.8935" euler="0 0 -1.5708">
      <geom name="ent28_box" type="box" pos="0 0 -50" size="0.0435 0.0435 0.0435" rgba="0.7759 0.1454 0.18 1"/>
      <geom name="ent28_ell" type="ellipsoid" pos="0 0 0" size="0.0435 0.0435 0.0435" rgba="0.7759 0.1454 0.18 1"/>
    </body>
    <body name="ent29" mocap="true" pos="1.0777 5.333 1.0335" euler="0 0 3.1416">
      <geom name="ent29_box" type="box" pos="0 0 -50" size="0.1035 0.0825 0.1135" rgba="0.5975 0.6153 0.703 1"/>
      <geom name="ent29_ell" type="ellipsoid" pos="0 0 0" size="0.1035 0.0825 0.1135" rgba="0.5975 0.6153 0.703 1"/>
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
    <text name="lacma.seed" data="28"/>
    <text name="lacma.size" data="6 5.75"/>
    <text name="lacma.ent00" data="CounterTop"/>
    <text name="lacma.ent01" data="SinkBasin"/>
    <text name="lacma.ent02" data="StoveBurner"/>
    <text name="lacma.ent03" data="CounterTop"/>
    <text name="lacma.ent04" data="DiningTable"/>
    <text name="lacma.ent05" data="GarbageCan"/>
    <text name="lacma.ent06" data="Shelf"/>
    <text name="lacma.ent10" data="Fridge"/>
    <text name="lacma.ent11" data="Microwave"/>
    <text name="lacma.ent12" data="Cabinet"/>
    <text name="lacma.ent13" data="Drawer"/>
    <text name="lacma.ent14" data="Drawer"/>
    <text name="lacma.ent15" data="Faucet on=ent01 spot=3"/>
    <text name="lacma.ent16" data="Apple on=ent03 spot=1"/>
    <text name="lacma.ent17" data="Bowl on=ent04 spot=3"/>
    <text name="lacma.ent18" data="Mug on=ent04 spot=1"/>
    <text name="lacma.ent19" data="Knife on=ent04 spot=0"/>
    <text name="lacma.ent20" data="Potato on=ent03 spot=2"/>
    <text name="lacma.ent21" data="Plate on=ent04 spot=5"/>
    <text name="lacma.ent22" data="Egg on=ent04 spot=4"/>
    <text name="lacma.ent23" data="Plate on=ent00 spot=1"/>
    <text name="lacma.ent24" data="SoapBottle on=ent06 spot=5"/>
    <text name="lacma.ent25" data="Knife on=ent03 spot=0"/>
    <text name="lacma.ent26" data="Apple on=ent10 spot=2"/>
    <text name="lacma.ent27" data="Kettle on=ent02 spot=0"/>
    <text name="lacma.ent28" data="Apple on=ent10 spot=4"/>
    <text name="lacma.ent29" data="Kettle on=ent02 spot=1"/>
  </custom>
  <keyframe>
    <key name="start" qpos="1.25 2.25 1.5708 0 0 0 0 0"/>
  </keyframe>
</mujoco>
