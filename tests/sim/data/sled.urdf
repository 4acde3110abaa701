<?xml version="1.0"?>
<!-- A flat 10 kg box lying on the ground (the base) with a small foot on a
     hinge above it that never touches the ground: for friction tests. -->
<robot name="sled">
  <link name="pelvis">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="10.0"/>
      <inertia ixx="0.14167" ixy="0" ixz="0" iyy="0.14167" iyz="0" izz="0.26667"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.4 0.4 0.1"/></geometry>
    </collision>
  </link>
  <joint name="l_ankle" type="revolute">
    <parent link="pelvis"/>
    <child link="l_foot"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.1" upper="0.1" effort="10" velocity="1"/>
  </joint>
  <link name="l_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.1 0.05 0.02"/></geometry>
    </collision>
  </link>
</robot>
