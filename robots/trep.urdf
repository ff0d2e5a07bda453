<?xml version="1.0"?>
<!--
  trep: a TREP-like flexible-base test bed (synthetic numbers chosen for this
  project, no external source): a planar 3-link arm on a platform carried
  by a flexible beam flexure. The flexure is in robots/trep.flex.toml; this
  file holds the rigid bodies only.

  Layout (base link frame at the platform centre, z up, the arm moving in
  the horizontal plane z = 0.05 m, all joints revolute about z):
  - base: the platform, an aluminium plate with the joint-1 drive,
    0.40 x 0.40 x 0.06 m box, 24 kg, centroid at the origin,
    Ixx = Iyy = m (a^2 + c^2) / 12 = 24 (0.16 + 0.0036) / 12 = 0.3272,
    Izz = m (a^2 + b^2) / 12 = 24 (0.16 + 0.16) / 12 = 0.64 kg m^2.
  - joint1 at (0, 0, 0.05) on the platform.
  - link1: 0.40 m, 3.0 kg (tube and the joint-2 drive at its far end),
    centroid 0.24 m from joint 1; Iyy = Izz = 0.045, Ixx = 0.002 kg m^2
    (cylinder approximation, rounded up for the drive).
  - joint2 at 0.40 m along link1.
  - link2: 0.35 m, 1.5 kg (tube and the joint-3 drive), centroid 0.20 m;
    Iyy = Izz = 0.018, Ixx = 0.0008 kg m^2.
  - joint3 at 0.35 m along link2.
  - link3: 0.25 m, 0.5 kg (the hand link), centroid 0.125 m;
    Iyy = Izz = 0.003, Ixx = 0.0002 kg m^2.
  - hand: massless frame on a fixed joint at 0.25 m along link3.

  Total mass 29.0 kg (platform 24, arm 5.0), 3 DOF. At q = 0 the arm lies
  along +x and the hand is at (1.00, 0, 0.05) m.
-->
<robot name="trep">

  <!-- Visuals (drawing only; the dynamics use the inertials): the platform
       plate at its stated size, the links as tubes of the stated lengths
       along x (radii assumed), drives as short cylinders about z. -->
  <material name="plate"><color rgba="0.62 0.66 0.72 1"/></material>
  <material name="tube"><color rgba="0.86 0.87 0.9 1"/></material>
  <material name="drive"><color rgba="0.3 0.33 0.4 1"/></material>

  <link name="base">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="24"/>
      <inertia ixx="0.3272" ixy="0" ixz="0" iyy="0.3272" iyz="0" izz="0.64"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.40 0.40 0.06"/></geometry>
      <material name="plate"/>
    </visual>
  </link>

  <joint name="joint1" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="20" velocity="4"/>
  </joint>

  <link name="link1">
    <inertial>
      <origin xyz="0.24 0 0" rpy="0 0 0"/>
      <mass value="3.0"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.045" iyz="0" izz="0.045"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.05"/></geometry>
      <material name="drive"/>
    </visual>
    <visual>
      <origin xyz="0.200 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.02" length="0.40"/></geometry>
      <material name="tube"/>
    </visual>
  </link>

  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.40 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="20" velocity="4"/>
  </joint>

  <link name="link2">
    <inertial>
      <origin xyz="0.20 0 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0008" ixy="0" ixz="0" iyy="0.018" iyz="0" izz="0.018"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.033" length="0.05"/></geometry>
      <material name="drive"/>
    </visual>
    <visual>
      <origin xyz="0.175 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.018" length="0.35"/></geometry>
      <material name="tube"/>
    </visual>
  </link>

  <joint name="joint3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.35 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="20" velocity="4"/>
  </joint>

  <link name="link3">
    <inertial>
      <origin xyz="0.125 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.003"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.030" length="0.05"/></geometry>
      <material name="drive"/>
    </visual>
    <visual>
      <origin xyz="0.125 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.015" length="0.25"/></geometry>
      <material name="tube"/>
    </visual>
  </link>

  <joint name="hand_joint" type="fixed">
    <parent link="link3"/>
    <child link="hand"/>
    <origin xyz="0.25 0 0" rpy="0 0 0"/>
  </joint>

  <link name="hand"/>

</robot>
