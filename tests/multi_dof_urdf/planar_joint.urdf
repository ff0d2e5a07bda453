<?xml version="1.0"?>
<!-- Valid since multi-DoF joints load: a planar joint (x, y and the angle about its axis, here z, the normal Pinocchio reads). -->
<robot name="planar_joint">
  <link name="base"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="carriage"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="slider" type="planar"><parent link="base"/><child link="carriage"/><origin xyz="0 0 0.5" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
</robot>
