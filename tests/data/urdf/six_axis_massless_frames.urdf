<?xml version="1.0" encoding="utf-8"?>
<!-- A 6-revolute arm (shoulder, elbow, three wrist joints) whose chain from the root ends in
     massless frames: a "base" frame beside the first joint and "ee_link" and "tool0" on the last
     link, all on fixed joints. The automatic tip choice follows the mass and must skip them, ending
     at link_6. Numbers are made up (solid cylinders of plausible size and mass); written for
     robocert's tests, BSD-3-Clause. -->
<robot name="six_axis_massless_frames">
  <link name="world"/>
  <joint name="world_mount" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="world"/>
    <child link="base_link"/>
  </joint>
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.035" rpy="0 0 0"/>
      <mass value="4.2"/>
      <inertia ixx="0.008741" ixy="0" ixz="0" iyy="0.008741" iyz="0" izz="0.01181"/>
    </inertial>
  </link>
  <joint name="joint_1" type="revolute">
    <origin xyz="0 0 0.092" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="link_1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="140" velocity="3.0"/>
    <dynamics damping="0.2" friction="0.5"/>
  </joint>
  <link name="link_1">
    <inertial>
      <origin xyz="0 0.008 -0.004" rpy="0 0 0"/>
      <mass value="3.6"/>
      <inertia ixx="0.01055" ixy="0" ixz="0" iyy="0.007612" iyz="-0.0001471" izz="0.01055"/>
    </inertial>
  </link>
  <joint name="joint_2" type="revolute">
    <origin xyz="0 0.138 0" rpy="0 1.5707963267948966 0"/>
    <parent link="link_1"/>
    <child link="link_2"/>
    <axis xyz="0 1 0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="140" velocity="3.0"/>
  </joint>
  <link name="link_2">
    <inertial>
      <origin xyz="0.002 -0.01 0.215" rpy="0 0 0"/>
      <mass value="8.2"/>
      <inertia ixx="0.1337" ixy="-1.343e-05" ixz="-0.002272" iyy="0.1337" iyz="-0.000703" izz="0.01481"/>
    </inertial>
  </link>
  <joint name="joint_3" type="revolute">
    <origin xyz="0 -0.121 0.43" rpy="0 0 0"/>
    <parent link="link_2"/>
    <child link="link_3"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="120" velocity="3.0"/>
  </joint>
  <link name="link_3">
    <inertial>
      <origin xyz="0 0.003 0.19" rpy="0 0 0"/>
      <mass value="2.3"/>
      <inertia ixx="0.03032" ixy="0" ixz="0" iyy="0.03029" iyz="0.0008391" izz="0.002354"/>
    </inertial>
  </link>
  <joint name="joint_4" type="revolute">
    <origin xyz="0 0 0.392" rpy="0 1.5707963267948966 0"/>
    <parent link="link_3"/>
    <child link="link_4"/>
    <axis xyz="0 1 0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="30" velocity="3.5"/>
  </joint>
  <link name="link_4">
    <inertial>
      <origin xyz="0 0.08 0.002" rpy="0 0 0"/>
      <mass value="1.25"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.002"/>
    </inertial>
  </link>
  <joint name="joint_5" type="revolute">
    <origin xyz="0 0.094 0" rpy="0 0 0"/>
    <parent link="link_4"/>
    <child link="link_5"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="30" velocity="3.5"/>
  </joint>
  <link name="link_5">
    <inertial>
      <origin xyz="0.001 0 0.08" rpy="0 0 0"/>
      <mass value="1.25"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <joint name="joint_6" type="revolute">
    <origin xyz="0 0 0.094" rpy="0 0 0"/>
    <parent link="link_5"/>
    <child link="link_6"/>
    <axis xyz="0 1 0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="30" velocity="3.5"/>
  </joint>
  <link name="link_6">
    <inertial>
      <origin xyz="0 0.065 0" rpy="0 0 0"/>
      <mass value="0.22"/>
      <inertia ixx="8.388e-05" ixy="0" ixz="0" iyy="0.0001348" iyz="0" izz="8.388e-05"/>
    </inertial>
  </link>
  <joint name="ee_fixed" type="fixed">
    <origin xyz="0 0.081 0" rpy="0 0 1.5707963267948966"/>
    <parent link="link_6"/>
    <child link="ee_link"/>
  </joint>
  <link name="ee_link"/>
  <joint name="tool_fixed" type="fixed">
    <origin xyz="0 0.081 0" rpy="-1.5707963267948966 0 0"/>
    <parent link="link_6"/>
    <child link="tool0"/>
  </joint>
  <link name="tool0"/>
  <joint name="base_frame_fixed" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 3.141592653589793"/>
    <parent link="base_link"/>
    <child link="base"/>
  </joint>
  <link name="base"/>
</robot>
