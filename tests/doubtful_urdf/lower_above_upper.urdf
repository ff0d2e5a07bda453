<?xml version="1.0"?>
<!-- Doubtful: joint elbow has lower limit 2 above upper limit -1; loads with a warning, the limits taken as the range [-1, 2]. -->
<robot name="bad_limits">
  <link name="base"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="forearm"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="elbow" type="revolute"><parent link="base"/><child link="forearm"/><origin xyz="0 0 0.5" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="2" upper="-1" effort="10" velocity="1"/></joint>
</robot>
