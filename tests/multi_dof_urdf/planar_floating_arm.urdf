<?xml version="1.0"?>
<!-- A free-floating base carrying an arm with an inner planar joint (a
     carriage on a plane of the first link; normal z, the only normal
     Pinocchio reads from URDF) and, on a branch, a second free body joined
     by a floating joint (a drifting target). Made-up parameters for the
     tests against Pinocchio (tests/multi_dof_pinocchio.rs). -->
<robot name="planar_floating_arm">
  <link name="base"><inertial><origin xyz="0.05 -0.02 0.1" rpy="0.1 0.2 0.3"/><mass value="120"/><inertia ixx="14" ixy="0.3" ixz="-0.2" iyy="12" iyz="0.1" izz="10"/></inertial></link>
  <link name="upper"><inertial><origin xyz="0 0 0.3" rpy="0 0 0"/><mass value="6"/><inertia ixx="0.4" ixy="0" ixz="0" iyy="0.4" iyz="0" izz="0.05"/></inertial></link>
  <link name="carriage"><inertial><origin xyz="0.1 0.05 0.02" rpy="0.3 0 0"/><mass value="3"/><inertia ixx="0.05" ixy="0.01" ixz="0" iyy="0.07" iyz="0" izz="0.09"/></inertial></link>
  <link name="forearm"><inertial><origin xyz="0.2 0 0" rpy="0 0 0"/><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.08" iyz="0" izz="0.08"/></inertial></link>
  <link name="slide"><inertial><origin xyz="0 0 0.05" rpy="0 0 0"/><mass value="0.5"/><inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.001"/></inertial></link>
  <link name="hand"/>
  <link name="target"><inertial><origin xyz="0.01 0.02 -0.03" rpy="0 0.4 0"/><mass value="20"/><inertia ixx="1.2" ixy="0.05" ixz="0" iyy="0.9" iyz="0" izz="0.7"/></inertial></link>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/><origin xyz="0.4 0 0.5" rpy="0 0.3 0"/><axis xyz="0.2 0 1"/><limit lower="-3" upper="3" effort="100" velocity="2"/></joint>
  <joint name="table" type="planar"><parent link="upper"/><child link="carriage"/><origin xyz="0 0.1 0.6" rpy="0.4 -0.2 0.7"/><axis xyz="0 0 1"/></joint>
  <joint name="elbow" type="continuous"><parent link="carriage"/><child link="forearm"/><origin xyz="0.15 0 0.05" rpy="0 1.2 0"/><axis xyz="0 1 0"/></joint>
  <joint name="extend" type="prismatic"><parent link="forearm"/><child link="slide"/><origin xyz="0.4 0 0" rpy="0 0 0"/><axis xyz="1 0 0.3"/><limit lower="-0.2" upper="0.3" effort="50" velocity="1"/></joint>
  <joint name="tool" type="fixed"><parent link="slide"/><child link="hand"/><origin xyz="0.05 0.01 0.1" rpy="0.2 0.1 0"/></joint>
  <joint name="drift" type="floating"><parent link="base"/><child link="target"/><origin xyz="-1.5 0.3 0.2" rpy="0.5 0.1 -0.4"/></joint>
</robot>
