<?xml version="1.0"?>
<!-- Valid since multi-DoF joints load: a floating joint between two bodies (a second free body; its axis is ignored). -->
<robot name="floating_joint">
  <link name="base"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="carriage"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="slider" type="floating"><parent link="base"/><child link="carriage"/><origin xyz="0 0 0.5" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
</robot>
