<?xml version="1.0" encoding="utf-8"?>
<!-- A 7-revolute arm ending in a hand on a fixed joint. The hand carries two prismatic fingers
     with mass, a camera on a revolute joint whose limits are written the way CAD exporters write
     "not set" (lower = upper = effort = velocity = 0), and a massless tool-centre frame "tcp": the
     tree branches into several parts carrying mass, so the tip must be named (tip_link flange or
     hand lumps the hand and all on it into link_7). Joint 4's limits exclude zero: welded at zero
     it warns. Numbers are made up (boxes and cylinders of plausible size and mass); written for
     robocert's tests, BSD-3-Clause. -->
<robot name="seven_axis_hand">
  <link name="world"/>
  <joint name="world_mount" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="world"/>
    <child link="link_0"/>
  </joint>
  <link name="link_0">
    <inertial>
      <origin xyz="-0.04 0 0.06" rpy="0 0 0"/>
      <mass value="3.4"/>
      <inertia ixx="0.01281" ixy="0" ixz="0" iyy="0.01927" iyz="0" izz="0.02097"/>
    </inertial>
  </link>
  <joint name="joint_1" type="revolute">
    <origin xyz="0 0 0.35" rpy="0 0 0"/>
    <parent link="link_0"/>
    <child link="link_1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="85" velocity="2.2"/>
  </joint>
  <link name="link_1">
    <inertial>
      <origin xyz="0 -0.035 -0.08" rpy="0 0 0"/>
      <mass value="2.7"/>
      <inertia ixx="0.01649" ixy="0" ixz="0" iyy="0.01623" iyz="0.001719" izz="0.00512"/>
    </inertial>
  </link>
  <joint name="joint_2" type="revolute">
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <parent link="link_1"/>
    <child link="link_2"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.75" upper="1.75" effort="85" velocity="2.2"/>
  </joint>
  <link name="link_2">
    <inertial>
      <origin xyz="0 -0.08 0.035" rpy="0 0 0"/>
      <mass value="2.6"/>
      <inertia ixx="0.01572" ixy="0.001331" ixz="0" iyy="0.004841" iyz="0" izz="0.01588"/>
    </inertial>
  </link>
  <joint name="joint_3" type="revolute">
    <origin xyz="0 -0.3 0" rpy="1.5707963267948966 0 0"/>
    <parent link="link_2"/>
    <child link="link_3"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="85" velocity="2.2"/>
  </joint>
  <link name="link_3">
    <inertial>
      <origin xyz="0.045 0.025 -0.06" rpy="0 0 0"/>
      <mass value="2.3"/>
      <inertia ixx="0.009058" ixy="-0.0002855" ixz="0.001365" iyy="0.009172" iyz="0.001118" izz="0.004061"/>
    </inertial>
  </link>
  <joint name="joint_4" type="revolute">
    <origin xyz="0.08 0 0" rpy="1.5707963267948966 0 0"/>
    <parent link="link_3"/>
    <child link="link_4"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0" upper="-0.08" effort="85" velocity="2.2"/>
  </joint>
  <link name="link_4">
    <inertial>
      <origin xyz="-0.05 0.06 0.025" rpy="0 0 0"/>
      <mass value="2.4"/>
      <inertia ixx="0.009571" ixy="0.001204" ixz="0" iyy="0.003874" iyz="0" izz="0.009815"/>
    </inertial>
  </link>
  <joint name="joint_5" type="revolute">
    <origin xyz="-0.08 0.4 0" rpy="-1.5707963267948966 0 0"/>
    <parent link="link_4"/>
    <child link="link_5"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="12" velocity="2.6"/>
  </joint>
  <link name="link_5">
    <inertial>
      <origin xyz="0 0.04 -0.11" rpy="0 0 0"/>
      <mass value="3.0"/>
      <inertia ixx="0.02437" ixy="0" ixz="0" iyy="0.02417" iyz="-0.002049" izz="0.003956"/>
    </inertial>
  </link>
  <joint name="joint_6" type="revolute">
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <parent link="link_5"/>
    <child link="link_6"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.02" upper="3.7" effort="12" velocity="2.6"/>
  </joint>
  <link name="link_6">
    <inertial>
      <origin xyz="0.06 -0.01 0.01" rpy="0 0 0"/>
      <mass value="1.6"/>
      <inertia ixx="0.002794" ixy="-0.0004986" ixz="0" iyy="0.004619" iyz="0" izz="0.004747"/>
    </inertial>
  </link>
  <joint name="joint_7" type="revolute">
    <origin xyz="0.09 0 0" rpy="1.5707963267948966 0 0"/>
    <parent link="link_6"/>
    <child link="link_7"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="12" velocity="2.6"/>
  </joint>
  <link name="link_7">
    <inertial>
      <origin xyz="0.005 0.005 0.075" rpy="0 0 0"/>
      <mass value="0.55"/>
      <inertia ixx="0.0005133" ixy="0" ixz="0" iyy="0.0005133" iyz="0" izz="0.00044"/>
    </inertial>
  </link>
  <joint name="flange_fixed" type="fixed">
    <origin xyz="0 0 0.11" rpy="0 0 0"/>
    <parent link="link_7"/>
    <child link="flange"/>
  </joint>
  <link name="flange"/>
  <joint name="hand_fixed" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 -0.7853981633974483"/>
    <parent link="flange"/>
    <child link="hand"/>
  </joint>
  <link name="hand">
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <mass value="0.72"/>
      <inertia ixx="0.002694" ixy="0" ixz="0" iyy="0.00051" iyz="0" izz="0.002616"/>
    </inertial>
  </link>
  <joint name="finger_left_joint" type="prismatic">
    <origin xyz="0 0 0.058" rpy="0 0 0"/>
    <parent link="hand"/>
    <child link="finger_left"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="20" velocity="0.2"/>
  </joint>
  <link name="finger_left">
    <inertial>
      <origin xyz="0 0.01 0.025" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="3.625e-06" ixy="0" ixz="0" iyy="3.625e-06" iyz="0" izz="1e-06"/>
    </inertial>
  </link>
  <joint name="finger_right_joint" type="prismatic">
    <origin xyz="0 0 0.058" rpy="0 0 0"/>
    <parent link="hand"/>
    <child link="finger_right"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" effort="20" velocity="0.2"/>
  </joint>
  <link name="finger_right">
    <inertial>
      <origin xyz="0 -0.01 0.025" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="3.625e-06" ixy="0" ixz="0" iyy="3.625e-06" iyz="0" izz="1e-06"/>
    </inertial>
  </link>
  <joint name="camera_joint" type="revolute">
    <origin xyz="0.05 0 0.04" rpy="0 1.5707963267948966 0"/>
    <parent link="hand"/>
    <child link="camera"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0" effort="0" velocity="0"/>
  </joint>
  <link name="camera">
    <inertial>
      <origin xyz="0.01 0 0" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="8.725e-05" ixy="0" ixz="0" iyy="1.525e-05" iyz="0" izz="9e-05"/>
    </inertial>
  </link>
  <joint name="tcp_fixed" type="fixed">
    <origin xyz="0 0 0.105" rpy="0 0 0"/>
    <parent link="hand"/>
    <child link="tcp"/>
  </joint>
  <link name="tcp"/>
</robot>
