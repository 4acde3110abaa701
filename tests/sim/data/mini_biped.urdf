<?xml version="1.0"?>
<!-- A small biped for lib/sim's tests: a box pelvis with an off-centre,
     rotated, non-diagonal inertia; a fixed head (lumped into the pelvis);
     per side hip pitch, knee and ankle pitch; box feet with a fixed sole frame.
     Pelvis origin 0.98 m above the soles with all joints at zero. -->
<robot name="mini_biped">
  <link name="pelvis">
    <inertial>
      <origin xyz="0.01 -0.005 0.03" rpy="0.1 -0.2 0.3"/>
      <mass value="10.0"/>
      <inertia ixx="0.12" ixy="0.01" ixz="-0.02" iyy="0.10" iyz="0.005" izz="0.08"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.2 0.3 0.2"/></geometry>
    </collision>
  </link>
  <joint name="head_mount" type="fixed">
    <parent link="pelvis"/>
    <child link="head"/>
    <origin xyz="0.02 0 0.25" rpy="0 0 0.5"/>
  </joint>
  <link name="head">
    <inertial>
      <origin xyz="0 0.01 0.05" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.012" iyz="0" izz="0.008"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><sphere radius="0.1"/></geometry>
    </collision>
  </link>

  <joint name="l_hip_pitch" type="revolute">
    <parent link="pelvis"/>
    <child link="l_thigh"/>
    <origin xyz="0 0.1 -0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="150" velocity="5"/>
  </joint>
  <link name="l_thigh">
    <inertial>
      <origin xyz="0.005 0 -0.2" rpy="0 0 0"/>
      <mass value="3.0"/>
      <inertia ixx="0.04" ixy="0.001" ixz="0" iyy="0.04" iyz="0" izz="0.005"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.3"/></geometry>
    </collision>
  </link>
  <joint name="l_knee" type="revolute">
    <parent link="l_thigh"/>
    <child link="l_shank"/>
    <origin xyz="0 0 -0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="2.0" effort="150" velocity="5"/>
  </joint>
  <link name="l_shank">
    <inertial>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <mass value="2.5"/>
      <inertia ixx="0.035" ixy="0" ixz="0" iyy="0.035" iyz="0" izz="0.004"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.3"/></geometry>
    </collision>
  </link>
  <joint name="l_ankle_pitch" type="revolute">
    <parent link="l_shank"/>
    <child link="l_foot"/>
    <origin xyz="0 0 -0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.8" upper="0.8" effort="100" velocity="5"/>
  </joint>
  <link name="l_foot">
    <inertial>
      <origin xyz="0.03 0 -0.05" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.004"/>
    </inertial>
    <collision>
      <origin xyz="0.04 0 -0.055" rpy="0 0 0"/>
      <geometry><box size="0.19 0.095 0.05"/></geometry>
    </collision>
  </link>
  <joint name="l_sole_mount" type="fixed">
    <parent link="l_foot"/>
    <child link="l_sole"/>
    <origin xyz="0.04 0 -0.08" rpy="0 0 0"/>
  </joint>
  <link name="l_sole"/>

  <joint name="r_hip_pitch" type="revolute">
    <parent link="pelvis"/>
    <child link="r_thigh"/>
    <origin xyz="0 -0.1 -0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="150" velocity="5"/>
  </joint>
  <link name="r_thigh">
    <inertial>
      <origin xyz="0.005 0 -0.2" rpy="0 0 0"/>
      <mass value="3.0"/>
      <inertia ixx="0.04" ixy="-0.001" ixz="0" iyy="0.04" iyz="0" izz="0.005"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.3"/></geometry>
    </collision>
  </link>
  <joint name="r_knee" type="revolute">
    <parent link="r_thigh"/>
    <child link="r_shank"/>
    <origin xyz="0 0 -0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="2.0" effort="150" velocity="5"/>
  </joint>
  <link name="r_shank">
    <inertial>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <mass value="2.5"/>
      <inertia ixx="0.035" ixy="0" ixz="0" iyy="0.035" iyz="0" izz="0.004"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.3"/></geometry>
    </collision>
  </link>
  <joint name="r_ankle_pitch" type="revolute">
    <parent link="r_shank"/>
    <child link="r_foot"/>
    <origin xyz="0 0 -0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.8" upper="0.8" effort="100" velocity="5"/>
  </joint>
  <link name="r_foot">
    <inertial>
      <origin xyz="0.03 0 -0.05" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.004"/>
    </inertial>
    <collision>
      <origin xyz="0.04 0 -0.055" rpy="0 0 0"/>
      <geometry><box size="0.19 0.095 0.05"/></geometry>
    </collision>
  </link>
</robot>
