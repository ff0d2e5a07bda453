<?xml version="1.0"?>
<!--
  airbearing_planar: a planar three-link arm on an air-bearing platform, as
  laboratory test beds of space robots float a base on a granite table
  (x, y and yaw free; load it with the planar root, `root = planar`).
  ASSUMED numbers chosen for this project, not the data of a published bed.

  Layout (base link frame at the platform centre, z up, the arm moving in
  the horizontal plane z = 0.10 m, all joints revolute about z):
  - base: the floating platform (air pads, gas tank, drive of joint 1), a
    cylinder of radius 0.15 m and height 0.20 m, 12 kg, centroid at the
    origin: Izz = m r^2 / 2 = 0.135, Ixx = Iyy = m (3 r^2 + h^2) / 12 =
    0.1075 kg m^2.
  - joint1 at (0.15, 0, 0.10), on the platform's rim.
  - link1: 0.30 m, 1.2 kg, centroid 0.15 m from joint 1; Iyy = Izz =
    m l^2 / 12 = 0.009, Ixx = 0.0006 kg m^2 (rod approximation).
  - link2: 0.25 m, 0.9 kg, centroid 0.125 m; Iyy = Izz = 0.0046875,
    Ixx = 0.0004 kg m^2.
  - link3: 0.20 m, 0.5 kg, centroid 0.10 m; Iyy = Izz = 0.0016666666666666668,
    Ixx = 0.0002 kg m^2.
  - hand: massless frame on a fixed joint at 0.20 m along link3.

  Total mass 14.6 kg (platform 12, arm 2.6), 3 DOF. At q = 0 the arm lies
  along +x and the hand is at (0.90, 0, 0.10) m.
-->
<robot name="airbearing_planar">

  <material name="platform"><color rgba="0.55 0.6 0.68 1"/></material>
  <material name="tube"><color rgba="0.86 0.87 0.9 1"/></material>
  <material name="drive"><color rgba="0.3 0.33 0.4 1"/></material>

  <link name="base">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="12"/>
      <inertia ixx="0.1075" ixy="0" ixz="0" iyy="0.1075" iyz="0" izz="0.135"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.15" length="0.20"/></geometry>
      <material name="platform"/>
    </visual>
  </link>

  <joint name="joint1" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0.15 0 0.10" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6179938779914944" upper="2.6179938779914944" effort="5" velocity="2"/>
  </joint>

  <link name="link1">
    <inertial>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.0006" ixy="0" ixz="0" iyy="0.009" iyz="0" izz="0.009"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.05"/></geometry>
      <material name="drive"/>
    </visual>
    <visual>
      <origin xyz="0.15 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.015" length="0.3"/></geometry>
      <material name="tube"/>
    </visual>
  </link>

  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.30 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6179938779914944" upper="2.6179938779914944" effort="5" velocity="2"/>
  </joint>

  <link name="link2">
    <inertial>
      <origin xyz="0.125 0 0" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0046875" iyz="0" izz="0.0046875"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.05"/></geometry>
      <material name="drive"/>
    </visual>
    <visual>
      <origin xyz="0.125 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.015" length="0.25"/></geometry>
      <material name="tube"/>
    </visual>
  </link>

  <joint name="joint3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.25 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6179938779914944" upper="2.6179938779914944" effort="5" velocity="2"/>
  </joint>

  <link name="link3">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0016666666666666668" iyz="0" izz="0.0016666666666666668"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.05"/></geometry>
      <material name="drive"/>
    </visual>
    <visual>
      <origin xyz="0.1 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.015" length="0.2"/></geometry>
      <material name="tube"/>
    </visual>
  </link>

  <joint name="hand_joint" type="fixed">
    <parent link="link3"/>
    <child link="hand"/>
    <origin xyz="0.2 0 0" rpy="0 0 0"/>
  </joint>

  <link name="hand"/>

</robot>
