<?xml version="1.0"?>
<!-- A box foot (10 kg, 0.2 x 0.1 x 0.04 m) under a light base without a collider, joined by
     a hinge through both centres of mass: a one-sole robot for the world tests. -->
<robot name="block">
  <link name="pelvis">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <joint name="l_ankle" type="revolute">
    <parent link="pelvis"/>
    <child link="l_foot"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.01" upper="0.01" effort="100" velocity="1"/>
  </joint>
  <link name="l_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="10.0"/>
      <inertia ixx="0.0098" ixy="0" ixz="0" iyy="0.0347" iyz="0" izz="0.0417"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.2 0.1 0.04"/></geometry>
    </collision>
  </link>
</robot>
