<?xml version="1.0"?>
<!-- bad on purpose: joint j2's parent and child are the same link b -->
<robot name="self_loop">
  <link name="a"/>
  <link name="b"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="j1" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint>
  <joint name="j2" type="continuous"><parent link="b"/><child link="b"/><axis xyz="0 1 0"/></joint>
</robot>
