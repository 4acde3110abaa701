<?xml version="1.0"?>
<!--
  TORO (DLR's torque-controlled humanoid), authored for dcmstress from public facts.

  Sources (collected in docs/toro.md): the seed paper
  (foot 0.19 m x 0.095 m, section VI), DLR's overview of TORO (76.4 kg, 1.74 m,
  27 joints) and the link and joint data of a CAD-derived TORO model used in a
  university course (segment lengths, joint positions, link masses, position,
  velocity and effort limits).

  Published and used as is: total mass 76.4 kg; height 1.74 m; hip roll axis at
  y = +-0.100 m, 0.1255 m below the pelvis frame; hip pitch/yaw at y = +-0.135 m,
  0.2455 m below; thigh 0.400 m; shank 0.400 m with the ankle 0.022 m inboard of
  the knee (ankles at y = +-0.113 m); ankle roll to pitch 0.020 m; ankle pitch
  axis to sole 0.080 m, foot centre 0.04 m ahead of it (pelvis frame 1.1455 m
  above the soles with straight legs); masses of pelvis 5.62, hip unit 2.78,
  thigh 4.88, shank 5.70, ankle 0.39, foot 1.42, trunk 18.98, arm 8.99,
  neck + head 2.79 kg; shoulders at y = +-0.259 m, 0.355 m above the waist axis,
  first shoulder axis tilted 60 deg about x; upper arm 0.313 m, forearm 0.306 m;
  neck yaw axis at (0.055, 0, 0.351) m from the waist axis, pitch 0.05 m above;
  the position, velocity and effort limits of the legs and the waist; the
  position and effort limits of the arms and the neck.

  Estimates (est.): the split of the hip unit (1.50 + 1.28 kg), of an arm
  (1.50, 1.60, 2.20, 1.60, 1.40, 0.69 kg) and of neck + head (0.40 + 2.39 kg);
  a hand of 0.345 kg lumped into each wrist link (75.71 kg + 2 x 0.345 kg =
  76.40 kg); the velocity of each arm joint within the published 2.1-2.7 rad/s;
  the neck velocity limit (3.0 rad/s); the wrist flange-to-hand geometry; every
  shape and its placement. The shapes were placed so that the CoM is 1.006 m
  above the soles with straight legs (published).

  Geometry: primitives only (box, cylinder, sphere); visual = collision. Each
  inertia is that of the link's primitive, uniform density with the link's mass,
  about its centre (box: m (b^2 + c^2) / 12 ...; cylinder: m r^2 / 2 about its
  axis, m (3 r^2 + h^2) / 12 across; sphere: 2 m r^2 / 5). Each foot has one
  box collision, 0.19 m x 0.095 m footprint, 0.05 m high.

  Conventions (fixed, shared by lib/model, lib/sim, lib/control): root link
  `pelvis` (the floating base); with every joint at zero the robot stands
  straight, x forward, y left, z up, soles parallel to the ground; every link
  frame is then aligned with the pelvis frame. Left limits mirror the right
  ones where a joint's range is not symmetric.
-->
<robot name="toro">
  <link name="pelvis">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="5.62"/>
      <inertia ixx="0.0513293" ixy="0" ixz="0" iyy="0.0279127" iyz="0" izz="0.0608833"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.2 0.3 0.14"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.2 0.3 0.14"/></geometry>
    </collision>
  </link>
  <!-- Left leg -->
  <joint name="l_hip_roll" type="revolute">
    <parent link="pelvis"/>
    <child link="l_hip_roll_link"/>
    <origin xyz="0 0.1 -0.1255" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.785" upper="1.571" effort="176" velocity="1.92"/>
  </joint>
  <link name="l_hip_roll_link">  <!-- hip unit, part 1 (2.78 kg split est.) -->
    <inertial>
      <origin xyz="0 0.0175 -0.06" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0030625" ixy="0" ixz="0" iyy="0.0037" iyz="0" izz="0.0018625"/>
    </inertial>
    <visual>
      <origin xyz="0 0.0175 -0.06" rpy="0 0 0"/>
      <geometry><box size="0.1 0.07 0.14"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0.0175 -0.06" rpy="0 0 0"/>
      <geometry><box size="0.1 0.07 0.14"/></geometry>
    </collision>
  </link>
  <joint name="l_hip_pitch" type="revolute">
    <parent link="l_hip_roll_link"/>
    <child link="l_hip_pitch_link"/>
    <origin xyz="0 0.035 -0.12" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.007" upper="1.571" effort="100" velocity="2.74"/>
  </joint>
  <link name="l_hip_pitch_link">  <!-- hip unit, part 2 -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.28"/>
      <inertia ixx="0.00203467" ixy="0" ixz="0" iyy="0.001936" iyz="0" izz="0.00203467"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.055" length="0.1"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.055" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="l_hip_yaw" type="revolute">
    <parent link="l_hip_pitch_link"/>
    <child link="l_thigh"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.094" upper="2.094" effort="100" velocity="2.74"/>
  </joint>
  <link name="l_thigh">
    <inertial>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <mass value="4.88"/>
      <inertia ixx="0.0362747" ixy="0" ixz="0" iyy="0.0362747" iyz="0" izz="0.008784"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.28"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.28"/></geometry>
    </collision>
  </link>
  <joint name="l_knee" type="revolute">
    <parent link="l_thigh"/>
    <child link="l_shank"/>
    <origin xyz="0 0 -0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.2" upper="1.833" effort="165" velocity="3.07"/>
  </joint>
  <link name="l_shank">
    <inertial>
      <origin xyz="0 -0.011 -0.2" rpy="0 0 0"/>
      <mass value="5.7"/>
      <inertia ixx="0.0470606" ixy="0" ixz="0" iyy="0.0470606" iyz="0" izz="0.00862125"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.011 -0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.3"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 -0.011 -0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.3"/></geometry>
    </collision>
  </link>
  <joint name="l_ankle_roll" type="revolute">
    <parent link="l_shank"/>
    <child link="l_ankle"/>
    <origin xyz="0 -0.022 -0.4" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.34" upper="0.34" effort="50" velocity="2.09"/>
  </joint>
  <link name="l_ankle">
    <inertial>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <mass value="0.39"/>
      <inertia ixx="0.00013325" ixy="0" ixz="0" iyy="0.00013325" iyz="0" izz="0.0001625"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.04"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.04"/></geometry>
    </collision>
  </link>
  <joint name="l_ankle_pitch" type="revolute">
    <parent link="l_ankle"/>
    <child link="l_foot"/>
    <origin xyz="0 0 -0.02" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.78" upper="0.78" effort="165" velocity="3.07"/>
  </joint>
  <link name="l_foot">  <!-- sole at z = -0.08, foot centre 0.04 m ahead of the ankle axis -->
    <inertial>
      <origin xyz="0.04 0 -0.055" rpy="0 0 0"/>
      <mass value="1.42"/>
      <inertia ixx="0.00136379" ixy="0" ixz="0" iyy="0.00456767" iyz="0" izz="0.00533979"/>
    </inertial>
    <visual>
      <origin xyz="0.04 0 -0.055" rpy="0 0 0"/>
      <geometry><box size="0.19 0.095 0.05"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.04 0 -0.055" rpy="0 0 0"/>
      <geometry><box size="0.19 0.095 0.05"/></geometry>
    </collision>
  </link>
  <!-- Right leg -->
  <joint name="r_hip_roll" type="revolute">
    <parent link="pelvis"/>
    <child link="r_hip_roll_link"/>
    <origin xyz="0 -0.1 -0.1255" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.571" upper="0.785" effort="176" velocity="1.92"/>
  </joint>
  <link name="r_hip_roll_link">  <!-- hip unit, part 1 (2.78 kg split est.) -->
    <inertial>
      <origin xyz="0 -0.0175 -0.06" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0030625" ixy="0" ixz="0" iyy="0.0037" iyz="0" izz="0.0018625"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.0175 -0.06" rpy="0 0 0"/>
      <geometry><box size="0.1 0.07 0.14"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 -0.0175 -0.06" rpy="0 0 0"/>
      <geometry><box size="0.1 0.07 0.14"/></geometry>
    </collision>
  </link>
  <joint name="r_hip_pitch" type="revolute">
    <parent link="r_hip_roll_link"/>
    <child link="r_hip_pitch_link"/>
    <origin xyz="0 -0.035 -0.12" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.007" upper="1.571" effort="100" velocity="2.74"/>
  </joint>
  <link name="r_hip_pitch_link">  <!-- hip unit, part 2 -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.28"/>
      <inertia ixx="0.00203467" ixy="0" ixz="0" iyy="0.001936" iyz="0" izz="0.00203467"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.055" length="0.1"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.055" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="r_hip_yaw" type="revolute">
    <parent link="r_hip_pitch_link"/>
    <child link="r_thigh"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.094" upper="2.094" effort="100" velocity="2.74"/>
  </joint>
  <link name="r_thigh">
    <inertial>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <mass value="4.88"/>
      <inertia ixx="0.0362747" ixy="0" ixz="0" iyy="0.0362747" iyz="0" izz="0.008784"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.28"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.28"/></geometry>
    </collision>
  </link>
  <joint name="r_knee" type="revolute">
    <parent link="r_thigh"/>
    <child link="r_shank"/>
    <origin xyz="0 0 -0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.2" upper="1.833" effort="165" velocity="3.07"/>
  </joint>
  <link name="r_shank">
    <inertial>
      <origin xyz="0 0.011 -0.2" rpy="0 0 0"/>
      <mass value="5.7"/>
      <inertia ixx="0.0470606" ixy="0" ixz="0" iyy="0.0470606" iyz="0" izz="0.00862125"/>
    </inertial>
    <visual>
      <origin xyz="0 0.011 -0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.3"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0.011 -0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.3"/></geometry>
    </collision>
  </link>
  <joint name="r_ankle_roll" type="revolute">
    <parent link="r_shank"/>
    <child link="r_ankle"/>
    <origin xyz="0 0.022 -0.4" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.34" upper="0.34" effort="50" velocity="2.09"/>
  </joint>
  <link name="r_ankle">
    <inertial>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <mass value="0.39"/>
      <inertia ixx="0.00013325" ixy="0" ixz="0" iyy="0.00013325" iyz="0" izz="0.0001625"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.04"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.04"/></geometry>
    </collision>
  </link>
  <joint name="r_ankle_pitch" type="revolute">
    <parent link="r_ankle"/>
    <child link="r_foot"/>
    <origin xyz="0 0 -0.02" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.78" upper="0.78" effort="165" velocity="3.07"/>
  </joint>
  <link name="r_foot">  <!-- sole at z = -0.08, foot centre 0.04 m ahead of the ankle axis -->
    <inertial>
      <origin xyz="0.04 0 -0.055" rpy="0 0 0"/>
      <mass value="1.42"/>
      <inertia ixx="0.00136379" ixy="0" ixz="0" iyy="0.00456767" iyz="0" izz="0.00533979"/>
    </inertial>
    <visual>
      <origin xyz="0.04 0 -0.055" rpy="0 0 0"/>
      <geometry><box size="0.19 0.095 0.05"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.04 0 -0.055" rpy="0 0 0"/>
      <geometry><box size="0.19 0.095 0.05"/></geometry>
    </collision>
  </link>
  <!-- Upper body -->
  <joint name="waist_yaw" type="revolute">
    <parent link="pelvis"/>
    <child link="torso"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.094" upper="2.094" effort="100" velocity="2.74"/>
  </joint>
  <link name="torso">
    <inertial>
      <origin xyz="-0.02 0 0.267" rpy="0 0 0"/>
      <mass value="18.98"/>
      <inertia ixx="0.365681" ixy="0" ixz="0" iyy="0.246107" iyz="0" izz="0.246107"/>
    </inertial>
    <visual>
      <origin xyz="-0.02 0 0.267" rpy="0 0 0"/>
      <geometry><box size="0.2 0.34 0.34"/></geometry>
    </visual>
    <collision>
      <origin xyz="-0.02 0 0.267" rpy="0 0 0"/>
      <geometry><box size="0.2 0.34 0.34"/></geometry>
    </collision>
  </link>
  <joint name="neck_yaw" type="revolute">
    <parent link="torso"/>
    <child link="neck"/>
    <origin xyz="0.055 0 0.351" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.571" upper="1.571" effort="8.4" velocity="3"/>
  </joint>
  <link name="neck">  <!-- 2.79 kg neck + head split est. -->
    <inertial>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.000143333" ixy="0" ixz="0" iyy="0.000143333" iyz="0" izz="0.00018"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.04"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.04"/></geometry>
    </collision>
  </link>
  <joint name="neck_pitch" type="revolute">
    <parent link="neck"/>
    <child link="head"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.524" upper="1.571" effort="8.4" velocity="3"/>
  </joint>
  <link name="head">
    <inertial>
      <origin xyz="0 0 0.0835" rpy="0 0 0"/>
      <mass value="2.39"/>
      <inertia ixx="0.0115676" ixy="0" ixz="0" iyy="0.0115676" iyz="0" izz="0.0115676"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0835" rpy="0 0 0"/>
      <geometry><sphere radius="0.11"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.0835" rpy="0 0 0"/>
      <geometry><sphere radius="0.11"/></geometry>
    </collision>
  </link>
  <!-- Left arm -->
  <joint name="l_arm_j1" type="revolute">  <!-- y axis tilted 60 deg about x -->
    <parent link="torso"/>
    <child link="l_arm_link1"/>
    <origin xyz="0 0.259 0.355" rpy="0 0 0"/>
    <axis xyz="0 0.5 0.866025"/>
    <limit lower="-2.094" upper="2.094" effort="100" velocity="2.1"/>
  </joint>
  <link name="l_arm_link1">  <!-- arm mass split (8.99 kg) est. -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.00216" ixy="0" ixz="0" iyy="0.00216" iyz="0" izz="0.00216"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
    </collision>
  </link>
  <joint name="l_arm_j2" type="revolute">
    <parent link="l_arm_link1"/>
    <child link="l_arm_link2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.262" upper="3.142" effort="100" velocity="2.1"/>
  </joint>
  <link name="l_arm_link2">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.6"/>
      <inertia ixx="0.00254333" ixy="0" ixz="0" iyy="0.00254333" iyz="0" izz="0.00242"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.1"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="l_arm_j3" type="revolute">
    <parent link="l_arm_link2"/>
    <child link="l_arm_link3"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.833" upper="1.833" effort="40" velocity="2.7"/>
  </joint>
  <link name="l_arm_link3">
    <inertial>
      <origin xyz="0 0 -0.156" rpy="0 0 0"/>
      <mass value="2.2"/>
      <inertia ixx="0.00870833" ixy="0" ixz="0" iyy="0.00870833" iyz="0" izz="0.00275"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.156" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.2"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.156" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="l_arm_j4" type="revolute">  <!-- elbow -->
    <parent link="l_arm_link3"/>
    <child link="l_arm_link4"/>
    <origin xyz="0 0 -0.313" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="2.583" effort="40" velocity="2.7"/>
  </joint>
  <link name="l_arm_link4">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.6"/>
      <inertia ixx="0.00233333" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.00233333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.05" length="0.1"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.05" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="l_arm_j5" type="revolute">  <!-- wrist rotation -->
    <parent link="l_arm_link4"/>
    <child link="l_arm_link5"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.531" upper="2.06" effort="40" velocity="2.7"/>
  </joint>
  <link name="l_arm_link5">
    <inertial>
      <origin xyz="0 0 -0.16" rpy="0 0 0"/>
      <mass value="1.4"/>
      <inertia ixx="0.00537542" ixy="0" ixz="0" iyy="0.00537542" iyz="0" izz="0.0014175"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.16" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.2"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.16" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="l_arm_j6" type="revolute">  <!-- wrist -->
    <parent link="l_arm_link5"/>
    <child link="l_arm_link6"/>
    <origin xyz="0 0 -0.306" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.833" upper="1.833" effort="40" velocity="2.7"/>
  </joint>
  <link name="l_arm_link6">  <!-- wrist flange (0.69 kg est.) + hand (0.345 kg est.) -->
    <inertial>
      <origin xyz="0 0 -0.09" rpy="0 0 0"/>
      <mass value="1.035"/>
      <inertia ixx="0.00276" ixy="0" ixz="0" iyy="0.00242362" iyz="0" izz="0.000767625"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.09" rpy="0 0 0"/>
      <geometry><box size="0.05 0.08 0.16"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.09" rpy="0 0 0"/>
      <geometry><box size="0.05 0.08 0.16"/></geometry>
    </collision>
  </link>
  <!-- Right arm -->
  <joint name="r_arm_j1" type="revolute">  <!-- y axis tilted 60 deg about x -->
    <parent link="torso"/>
    <child link="r_arm_link1"/>
    <origin xyz="0 -0.259 0.355" rpy="0 0 0"/>
    <axis xyz="0 0.5 -0.866025"/>
    <limit lower="-2.094" upper="2.094" effort="100" velocity="2.1"/>
  </joint>
  <link name="r_arm_link1">  <!-- arm mass split (8.99 kg) est. -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.00216" ixy="0" ixz="0" iyy="0.00216" iyz="0" izz="0.00216"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
    </collision>
  </link>
  <joint name="r_arm_j2" type="revolute">
    <parent link="r_arm_link1"/>
    <child link="r_arm_link2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.142" upper="0.262" effort="100" velocity="2.1"/>
  </joint>
  <link name="r_arm_link2">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.6"/>
      <inertia ixx="0.00254333" ixy="0" ixz="0" iyy="0.00254333" iyz="0" izz="0.00242"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.1"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="r_arm_j3" type="revolute">
    <parent link="r_arm_link2"/>
    <child link="r_arm_link3"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.833" upper="1.833" effort="40" velocity="2.7"/>
  </joint>
  <link name="r_arm_link3">
    <inertial>
      <origin xyz="0 0 -0.156" rpy="0 0 0"/>
      <mass value="2.2"/>
      <inertia ixx="0.00870833" ixy="0" ixz="0" iyy="0.00870833" iyz="0" izz="0.00275"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.156" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.2"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.156" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="r_arm_j4" type="revolute">  <!-- elbow -->
    <parent link="r_arm_link3"/>
    <child link="r_arm_link4"/>
    <origin xyz="0 0 -0.313" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="2.583" effort="40" velocity="2.7"/>
  </joint>
  <link name="r_arm_link4">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.6"/>
      <inertia ixx="0.00233333" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.00233333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.05" length="0.1"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.05" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="r_arm_j5" type="revolute">  <!-- wrist rotation -->
    <parent link="r_arm_link4"/>
    <child link="r_arm_link5"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.06" upper="2.531" effort="40" velocity="2.7"/>
  </joint>
  <link name="r_arm_link5">
    <inertial>
      <origin xyz="0 0 -0.16" rpy="0 0 0"/>
      <mass value="1.4"/>
      <inertia ixx="0.00537542" ixy="0" ixz="0" iyy="0.00537542" iyz="0" izz="0.0014175"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.16" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.2"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.16" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="r_arm_j6" type="revolute">  <!-- wrist -->
    <parent link="r_arm_link5"/>
    <child link="r_arm_link6"/>
    <origin xyz="0 0 -0.306" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.833" upper="1.833" effort="40" velocity="2.7"/>
  </joint>
  <link name="r_arm_link6">  <!-- wrist flange (0.69 kg est.) + hand (0.345 kg est.) -->
    <inertial>
      <origin xyz="0 0 -0.09" rpy="0 0 0"/>
      <mass value="1.035"/>
      <inertia ixx="0.00276" ixy="0" ixz="0" iyy="0.00242362" iyz="0" izz="0.000767625"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.09" rpy="0 0 0"/>
      <geometry><box size="0.05 0.08 0.16"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.09" rpy="0 0 0"/>
      <geometry><box size="0.05 0.08 0.16"/></geometry>
    </collision>
  </link>
</robot>
