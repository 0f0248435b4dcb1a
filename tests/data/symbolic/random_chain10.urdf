<?xml version="1.0"?>
<!-- random 10-joint chain, seed 1: tests/data/symbolic/make_random_chain.py -->
<robot name="random_chain_10">
  <link name="base"/>
  <link name="link1">
    <inertial><origin xyz="-0.098 -0.002 -0.02" rpy="0 0 0"/><mass value="3.432"/><inertia ixx="0.049" ixy="0" ixz="0" iyy="0.256" iyz="0" izz="0.281"/></inertial>
  </link>
  <joint name="joint1" type="revolute"><parent link="base"/><child link="link1"/><origin xyz="-0.054 0.21 -0.398" rpy="0 0 1.5707963267948966"/><axis xyz="0 1 0"/><limit lower="-3.14" upper="3.14" effort="100" velocity="2"/></joint>
  <link name="link2">
    <inertial><origin xyz="0.178 0.161 -0.188" rpy="0 0 0"/><mass value="0.615"/><inertia ixx="0.139" ixy="0" ixz="0" iyy="0.219" iyz="0" izz="0.144"/></inertial>
  </link>
  <joint name="joint2" type="revolute"><parent link="link1"/><child link="link2"/><origin xyz="0.181 0.022 0.211" rpy="-1.5707963267948966 0 1.5707963267948966"/><axis xyz="0 1 0"/><limit lower="-3.14" upper="3.14" effort="100" velocity="2"/></joint>
  <link name="link3">
    <inertial><origin xyz="0.071 0.104 0.181" rpy="0 0 0"/><mass value="4.669"/><inertia ixx="0.282" ixy="0" ixz="0" iyy="0.17" iyz="0" izz="0.23"/></inertial>
  </link>
  <joint name="joint3" type="revolute"><parent link="link2"/><child link="link3"/><origin xyz="0.103 0.179 -0.163" rpy="1.5707963267948966 -1.5707963267948966 -1.5707963267948966"/><axis xyz="1 0 0"/><limit lower="-3.14" upper="3.14" effort="100" velocity="2"/></joint>
  <link name="link4">
    <inertial><origin xyz="0.0 0.187 0.003" rpy="0 0 0"/><mass value="4.596"/><inertia ixx="0.226" ixy="0" ixz="0" iyy="0.27" iyz="0" izz="0.483"/></inertial>
  </link>
  <joint name="joint4" type="revolute"><parent link="link3"/><child link="link4"/><origin xyz="-0.085 0.283 -0.016" rpy="0 1.5707963267948966 1.5707963267948966"/><axis xyz="0 0 -1"/><limit lower="-3.14" upper="3.14" effort="100" velocity="2"/></joint>
  <link name="link5">
    <inertial><origin xyz="-0.053 0.153 0.11" rpy="0 0 0"/><mass value="3.822"/><inertia ixx="0.226" ixy="0" ixz="0" iyy="0.127" iyz="0" izz="0.268"/></inertial>
  </link>
  <joint name="joint5" type="revolute"><parent link="link4"/><child link="link5"/><origin xyz="0.017 -0.085 -0.008" rpy="0 1.5707963267948966 -1.5707963267948966"/><axis xyz="1 0 0"/><limit lower="-3.14" upper="3.14" effort="100" velocity="2"/></joint>
  <link name="link6">
    <inertial><origin xyz="0.193 0.037 -0.043" rpy="0 0 0"/><mass value="1.267"/><inertia ixx="0.019" ixy="0" ixz="0" iyy="0.023" iyz="0" izz="0.03"/></inertial>
  </link>
  <joint name="joint6" type="revolute"><parent link="link5"/><child link="link6"/><origin xyz="0.336 0.039 -0.076" rpy="-1.5707963267948966 0 0"/><axis xyz="0 0 1"/><limit lower="-3.14" upper="3.14" effort="100" velocity="2"/></joint>
  <link name="link7">
    <inertial><origin xyz="0.164 0.064 0.044" rpy="0 0 0"/><mass value="3.782"/><inertia ixx="0.11" ixy="0" ixz="0" iyy="0.256" iyz="0" izz="0.224"/></inertial>
  </link>
  <joint name="joint7" type="revolute"><parent link="link6"/><child link="link7"/><origin xyz="0.222 -0.236 0.36" rpy="1.5707963267948966 -1.5707963267948966 -1.5707963267948966"/><axis xyz="0 0 1"/><limit lower="-3.14" upper="3.14" effort="100" velocity="2"/></joint>
  <link name="link8">
    <inertial><origin xyz="0.176 -0.035 0.125" rpy="0 0 0"/><mass value="2.365"/><inertia ixx="0.15" ixy="0" ixz="0" iyy="0.116" iyz="0" izz="0.163"/></inertial>
  </link>
  <joint name="joint8" type="revolute"><parent link="link7"/><child link="link8"/><origin xyz="0.08 0.244 0.108" rpy="0 -1.5707963267948966 -1.5707963267948966"/><axis xyz="0 -1 0"/><limit lower="-3.14" upper="3.14" effort="100" velocity="2"/></joint>
  <link name="link9">
    <inertial><origin xyz="0.02 0.141 0.172" rpy="0 0 0"/><mass value="0.646"/><inertia ixx="0.17" ixy="0" ixz="0" iyy="0.062" iyz="0" izz="0.12"/></inertial>
  </link>
  <joint name="joint9" type="revolute"><parent link="link8"/><child link="link9"/><origin xyz="-0.388 0.204 -0.2" rpy="-1.5707963267948966 0 0"/><axis xyz="0 1 0"/><limit lower="-3.14" upper="3.14" effort="100" velocity="2"/></joint>
  <link name="link10">
    <inertial><origin xyz="-0.172 -0.136 0.011" rpy="0 0 0"/><mass value="1.257"/><inertia ixx="0.042" ixy="0" ixz="0" iyy="0.191" iyz="0" izz="0.178"/></inertial>
  </link>
  <joint name="joint10" type="revolute"><parent link="link9"/><child link="link10"/><origin xyz="0.162 -0.003 -0.309" rpy="1.5707963267948966 -1.5707963267948966 -1.5707963267948966"/><axis xyz="0 -1 0"/><limit lower="-3.14" upper="3.14" effort="100" velocity="2"/></joint>
</robot>
