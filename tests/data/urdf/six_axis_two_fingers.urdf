<?xml version="1.0" encoding="utf-8"?>
<!-- A 6-joint arm (joints 1, 4 and 6 continuous) with turned joint frames (origin rpy on every
     moving joint, a 60° tilt at the wrist) and two revolute fingers with fingertips on link_6
     beside a massless end-effector frame. Its fixed joints carry <limit lower="0" upper="0">, as
     some xacro expansions write them. Two branches carry mass, so the tip must be named; with
     tip end_effector the fingers are welded at zero into link_6. Numbers are made up (cylinders and
     boxes of plausible size and mass); written for robocert's tests, BSD-3-Clause. -->
<robot name="six_axis_two_fingers">
  <link name="root"/>
  <joint name="base_mount" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="root"/>
    <child link="base_link"/>
    <limit lower="0" upper="0" effort="100" velocity="1"/>
  </joint>
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.07" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.001191" ixy="0" ixz="0" iyy="0.001191" iyz="0" izz="0.0005062"/>
    </inertial>
  </link>
  <joint name="joint_1" type="continuous">
    <origin xyz="0 0 0.155" rpy="3.141592653589793 0 0"/>
    <parent link="base_link"/>
    <child link="link_1"/>
    <axis xyz="0 0 1"/>
    <limit effort="30" velocity="1.6"/>
  </joint>
  <link name="link_1">
    <inertial>
      <origin xyz="0 -0.002 -0.06" rpy="0 0 0"/>
      <mass value="0.75"/>
      <inertia ixx="0.001429" ixy="0" ixz="-6.721e-05" iyy="0.001436" iyz="0" izz="0.0007661"/>
    </inertial>
  </link>
  <joint name="joint_2" type="revolute">
    <origin xyz="0 0.002 -0.12" rpy="-1.5707963267948966 0 3.141592653589793"/>
    <parent link="link_1"/>
    <child link="link_2"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.7" upper="5.6" effort="30" velocity="1.6"/>
  </joint>
  <link name="link_2">
    <inertial>
      <origin xyz="0 -0.2 -0.015" rpy="0.1 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.01441" ixy="0" ixz="0" iyy="0.0008" iyz="0" izz="0.01441"/>
    </inertial>
  </link>
  <joint name="joint_3" type="revolute">
    <origin xyz="0 -0.41 0" rpy="0 3.141592653589793 0"/>
    <parent link="link_2"/>
    <child link="link_3"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.4" upper="5.9" effort="30" velocity="1.6"/>
  </joint>
  <link name="link_3">
    <inertial>
      <origin xyz="0 0.1 -0.012" rpy="0 0 0"/>
      <mass value="0.65"/>
      <inertia ixx="0.002566" ixy="0.0002175" ixz="0" iyy="0.0004199" iyz="0" izz="0.002588"/>
    </inertial>
  </link>
  <joint name="joint_4" type="continuous">
    <origin xyz="0 0.207 -0.01" rpy="-1.5707963267948966 0 3.141592653589793"/>
    <parent link="link_3"/>
    <child link="link_4"/>
    <axis xyz="0 0 1"/>
    <limit effort="7" velocity="1.6"/>
  </joint>
  <link name="link_4">
    <inertial>
      <origin xyz="0 -0.035 -0.05" rpy="0 0 0"/>
      <mass value="0.45"/>
      <inertia ixx="0.0005916" ixy="0" ixz="0" iyy="0.000564" iyz="8.92e-05" izz="0.0003032"/>
    </inertial>
  </link>
  <joint name="joint_5" type="revolute">
    <origin xyz="0 0 -0.103" rpy="1.0471975511965976 0 3.141592653589793"/>
    <parent link="link_4"/>
    <child link="link_5"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.6" upper="5.7" effort="7" velocity="1.6"/>
  </joint>
  <link name="link_5">
    <inertial>
      <origin xyz="0 -0.035 -0.05" rpy="0 0 0"/>
      <mass value="0.45"/>
      <inertia ixx="0.0005916" ixy="0" ixz="0" iyy="0.000564" iyz="8.92e-05" izz="0.0003032"/>
    </inertial>
  </link>
  <joint name="joint_6" type="continuous">
    <origin xyz="0 -0.08 -0.045" rpy="1.0471975511965976 0 3.141592653589793"/>
    <parent link="link_5"/>
    <child link="link_6"/>
    <axis xyz="0 0 1"/>
    <limit effort="7" velocity="1.6"/>
  </joint>
  <link name="link_6">
    <inertial>
      <origin xyz="0 0 -0.06" rpy="0 0 0.3"/>
      <mass value="0.8"/>
      <inertia ixx="0.001167" ixy="0" ixz="0" iyy="0.001167" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <joint name="end_effector_fixed" type="fixed">
    <origin xyz="0 0 -0.16" rpy="0 3.141592653589793 1.5707963267948966"/>
    <parent link="link_6"/>
    <child link="end_effector"/>
    <limit lower="0" upper="0" effort="100" velocity="1"/>
  </joint>
  <link name="end_effector"/>
  <joint name="finger_joint_1" type="revolute">
    <origin xyz="0.003 -0.03 -0.11" rpy="-1.5707963267948966 0.6 -1.5707963267948966"/>
    <parent link="link_6"/>
    <child link="finger_1"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="1.4" effort="2" velocity="1"/>
  </joint>
  <link name="finger_1">
    <inertial>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <mass value="0.012"/>
      <inertia ixx="4.68e-07" ixy="0" ixz="0" iyy="2.26e-06" iyz="0" izz="2.08e-06"/>
    </inertial>
  </link>
  <joint name="finger_tip_joint_1" type="fixed">
    <origin xyz="0.045 -0.003 0" rpy="0 0 0"/>
    <parent link="finger_1"/>
    <child link="finger_tip_1"/>
    <limit lower="0" upper="0" effort="2" velocity="1"/>
  </joint>
  <link name="finger_tip_1">
    <inertial>
      <origin xyz="0.018 0 0" rpy="0 0 0"/>
      <mass value="0.008"/>
      <inertia ixx="2.688e-07" ixy="-1.552e-07" ixz="0" iyy="1.003e-06" iyz="0" izz="9.307e-07"/>
    </inertial>
  </link>
  <joint name="finger_joint_2" type="revolute">
    <origin xyz="0.003 0.03 -0.11" rpy="-1.5707963267948966 0.6 1.5707963267948966"/>
    <parent link="link_6"/>
    <child link="finger_2"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="1.4" effort="2" velocity="1"/>
  </joint>
  <link name="finger_2">
    <inertial>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <mass value="0.012"/>
      <inertia ixx="4.68e-07" ixy="0" ixz="0" iyy="2.26e-06" iyz="0" izz="2.08e-06"/>
    </inertial>
  </link>
  <joint name="finger_tip_joint_2" type="fixed">
    <origin xyz="0.045 -0.003 0" rpy="0 0 0"/>
    <parent link="finger_2"/>
    <child link="finger_tip_2"/>
    <limit lower="0" upper="0" effort="2" velocity="1"/>
  </joint>
  <link name="finger_tip_2">
    <inertial>
      <origin xyz="0.018 0 0" rpy="0 0 0"/>
      <mass value="0.008"/>
      <inertia ixx="2.688e-07" ixy="-1.552e-07" ixz="0" iyy="1.003e-06" iyz="0" izz="9.307e-07"/>
    </inertial>
  </link>
</robot>
