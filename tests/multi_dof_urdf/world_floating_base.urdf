<?xml version="1.0"?>
<!-- The common `world -> base_link` pattern: a massless root link whose
     only child joint is floating. Loaded, that joint is the root
     free-flyer (a warning names it): the base is base_link, `world` is
     dropped. An inner planar joint rides on the arm. Made-up parameters
     for the tests against Pinocchio (tests/multi_dof_pinocchio.rs). -->
<robot name="world_floating_base">
  <link name="world"/>
  <link name="base_link"><inertial><origin xyz="0 0 0.2" rpy="0 0 0"/><mass value="80"/><inertia ixx="8" ixy="0" ixz="0.1" iyy="7" iyz="0" izz="6"/></inertial></link>
  <link name="l1"><inertial><origin xyz="0 0 0.25" rpy="0 0 0"/><mass value="4"/><inertia ixx="0.2" ixy="0" ixz="0" iyy="0.2" iyz="0" izz="0.03"/></inertial></link>
  <link name="puck"><inertial><origin xyz="0.02 0 0.01" rpy="0 0 0"/><mass value="1.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.012" iyz="0" izz="0.015"/></inertial></link>
  <joint name="free" type="floating"><parent link="world"/><child link="base_link"/><origin xyz="0 0 1" rpy="0 0 0"/></joint>
  <joint name="j1" type="revolute"><parent link="base_link"/><child link="l1"/><origin xyz="0.3 0 0.4" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="10" velocity="1"/></joint>
  <joint name="glide" type="planar"><parent link="l1"/><child link="puck"/><origin xyz="0 0 0.5" rpy="0.3 0.2 0.1"/><axis xyz="0 0 1"/></joint>
</robot>
