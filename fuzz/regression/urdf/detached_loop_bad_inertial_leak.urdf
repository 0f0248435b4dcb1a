<?xml version="1.0"?>
<!-- bad on purpose: links c and d form a loop of their own (each the child of the other), so no
     joint connects them to the root a; they would be dropped without a word -->
<robot name="detached_loop">
  <link name="a"/>
  <link name="b"><inertial><masx value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="c"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="d"><inertial><masx value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="j1" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint>
  <joint name="j2" type="continuous"><parent link="c"/><child link="d"/><axis xyz="0 1 0"/></joint>
  <joint name="j3" type="continuous"><parent link="d"/><child link="c"/><axis xyz="1 0 0"/></joint>
</robot>
