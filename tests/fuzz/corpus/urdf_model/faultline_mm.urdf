<?xml version="1.0"?>
<!--
  faultline_mm: the bundled mobile manipulator, in primitive geometry.

  Base: holonomic. The planar motion is modelled as three actuated joints from the
  fixed `odom` frame (base_x, base_y prismatic; base_yaw continuous), each driven by a
  velocity motor with a bounded force, so the base moves through the physics engine
  like an omnidirectional platform; the wheels are visual only. The base body floats
  2 cm above the floor and never touches it.
  Arm: 5 revolute joints (pan, shoulder, elbow, wrist pitch, wrist roll), enough for a
  top-down grasp at any yaw from the floor (z ~ 0) up to a 0.45 m table.
  Gripper: two prismatic fingers along the palm's +y / -y; q is the distance of each
  pad's contact face from the palm centre line (0 = closed, 0.05 = 10 cm opening).
  The right finger mimics the left (a symmetric linkage, as on most parallel grippers),
  so a grasped object stays centred; each finger still has its own bounded motor.
  Each finger carries a pressure-sensing pad link (left_pad, right_pad) with high
  friction. grasp_frame sits between the pads' centres; its +x is the approach axis.
  Camera: camera_link on a mast (x forward, z up) and camera_optical, the optical
  frame (+z optical axis, +x right, +y down).
  Friction: <contact><lateral_friction value=".."/></contact> inside a link (the
  PyBullet convention); faultline's loader reads it, links without it use 0.8.
  Inertias are those of the primitive solids (box: m/12 (b^2 + c^2), cylinder:
  m/12 (3 r^2 + h^2) and m r^2 / 2).
-->
<robot name="faultline_mm">
  <material name="dark"><color rgba="0.15 0.15 0.17 1"/></material>
  <material name="body"><color rgba="0.85 0.55 0.15 1"/></material>
  <material name="arm"><color rgba="0.75 0.75 0.78 1"/></material>
  <material name="pad"><color rgba="0.1 0.3 0.9 1"/></material>

  <link name="odom"/>

  <link name="base_x_link">
    <inertial><mass value="1.0"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="base_x" type="prismatic">
    <parent link="odom"/><child link="base_x_link"/>
    <axis xyz="1 0 0"/>
    <limit lower="-50" upper="50" effort="2000" velocity="1.0"/>
  </joint>

  <link name="base_y_link">
    <inertial><mass value="1.0"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="base_y" type="prismatic">
    <parent link="base_x_link"/><child link="base_y_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-50" upper="50" effort="2000" velocity="1.0"/>
  </joint>

  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.145"/>
      <mass value="20.0"/>
      <inertia ixx="0.3708" iyy="0.5208" izz="0.6833" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual><origin xyz="0 0 0.145"/><geometry><box size="0.5 0.4 0.25"/></geometry><material name="body"/></visual>
    <visual><origin xyz="-0.2 0 0.72"/><geometry><box size="0.04 0.04 0.9"/></geometry><material name="dark"/></visual>
    <visual><origin xyz="0.17 0.22 0.06" rpy="1.5708 0 0"/><geometry><cylinder radius="0.06" length="0.04"/></geometry><material name="dark"/></visual>
    <visual><origin xyz="0.17 -0.22 0.06" rpy="1.5708 0 0"/><geometry><cylinder radius="0.06" length="0.04"/></geometry><material name="dark"/></visual>
    <visual><origin xyz="-0.17 0.22 0.06" rpy="1.5708 0 0"/><geometry><cylinder radius="0.06" length="0.04"/></geometry><material name="dark"/></visual>
    <visual><origin xyz="-0.17 -0.22 0.06" rpy="1.5708 0 0"/><geometry><cylinder radius="0.06" length="0.04"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0 0 0.145"/><geometry><box size="0.5 0.4 0.25"/></geometry></collision>
    <collision><origin xyz="-0.2 0 0.72"/><geometry><box size="0.04 0.04 0.9"/></geometry></collision>
  </link>
  <joint name="base_yaw" type="continuous">
    <parent link="base_y_link"/><child link="base_link"/>
    <axis xyz="0 0 1"/>
    <limit effort="1000" velocity="2.0"/>
  </joint>

  <link name="camera_link">
    <inertial><mass value="0.1"/><inertia ixx="0.0001" iyy="0.0001" izz="0.0001" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><box size="0.03 0.1 0.03"/></geometry><material name="dark"/></visual>
  </link>
  <joint name="camera_mount" type="fixed">
    <parent link="base_link"/><child link="camera_link"/>
    <origin xyz="-0.17 0 1.2" rpy="0 0.8 0"/>
  </joint>
  <link name="camera_optical">
    <inertial><mass value="0.01"/><inertia ixx="0.00001" iyy="0.00001" izz="0.00001" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="camera_optical_joint" type="fixed">
    <parent link="camera_link"/><child link="camera_optical"/>
    <origin xyz="0 0 0" rpy="-1.5707963 0 -1.5707963"/>
  </joint>

  <link name="shoulder_link">
    <inertial>
      <origin xyz="0 0 0.09"/>
      <mass value="1.0"/>
      <inertia ixx="0.00333" iyy="0.00333" izz="0.00125" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual><origin xyz="0 0 0.09"/><geometry><cylinder radius="0.05" length="0.18"/></geometry><material name="arm"/></visual>
    <collision><origin xyz="0 0 0.09"/><geometry><cylinder radius="0.05" length="0.18"/></geometry></collision>
  </link>
  <joint name="shoulder_pan" type="revolute">
    <parent link="base_link"/><child link="shoulder_link"/>
    <origin xyz="0.18 0 0.27"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="80" velocity="1.5"/>
  </joint>

  <link name="upper_arm">
    <inertial>
      <origin xyz="0.175 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.00033" iyy="0.00833" izz="0.00833" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual><origin xyz="0.175 0 0"/><geometry><box size="0.35 0.05 0.05"/></geometry><material name="arm"/></visual>
    <collision><origin xyz="0.175 0 0"/><geometry><box size="0.35 0.05 0.05"/></geometry></collision>
  </link>
  <joint name="shoulder_lift" type="revolute">
    <parent link="shoulder_link"/><child link="upper_arm"/>
    <origin xyz="0 0 0.18"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="150" velocity="1.5"/>
  </joint>

  <link name="forearm">
    <inertial>
      <origin xyz="0.15 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00018" iyy="0.00459" izz="0.00459" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual><origin xyz="0.15 0 0"/><geometry><box size="0.3 0.04 0.04"/></geometry><material name="arm"/></visual>
    <collision><origin xyz="0.15 0 0"/><geometry><box size="0.3 0.04 0.04"/></geometry></collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/><child link="forearm"/>
    <origin xyz="0.35 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" effort="100" velocity="1.5"/>
  </joint>

  <link name="wrist_link">
    <inertial>
      <origin xyz="0.03 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.00003" iyy="0.00009" izz="0.00009" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual><origin xyz="0.03 0 0"/><geometry><box size="0.06 0.04 0.04"/></geometry><material name="arm"/></visual>
    <collision><origin xyz="0.03 0 0"/><geometry><box size="0.06 0.04 0.04"/></geometry></collision>
  </link>
  <joint name="wrist_pitch" type="revolute">
    <parent link="forearm"/><child link="wrist_link"/>
    <origin xyz="0.3 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" effort="40" velocity="2.0"/>
  </joint>

  <link name="palm">
    <inertial>
      <origin xyz="0.015 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.00042" iyy="0.00009" izz="0.00038" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual><origin xyz="0.015 0 0"/><geometry><box size="0.03 0.14 0.05"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0.015 0 0"/><geometry><box size="0.03 0.14 0.05"/></geometry></collision>
  </link>
  <joint name="wrist_roll" type="revolute">
    <parent link="wrist_link"/><child link="palm"/>
    <origin xyz="0.06 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.1" upper="3.1" effort="20" velocity="2.5"/>
  </joint>

  <link name="left_finger">
    <inertial>
      <origin xyz="0.035 0.014 0"/>
      <mass value="0.05"/>
      <inertia ixx="0.0000054" iyy="0.000024" izz="0.000022" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual><origin xyz="0.035 0.014 0"/><geometry><box size="0.07 0.02 0.03"/></geometry><material name="arm"/></visual>
    <collision><origin xyz="0.035 0.014 0"/><geometry><box size="0.07 0.02 0.03"/></geometry></collision>
    <contact><lateral_friction value="0.5"/></contact>
  </link>
  <joint name="left_finger_joint" type="prismatic">
    <parent link="palm"/><child link="left_finger"/>
    <origin xyz="0.03 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="0.05" effort="40" velocity="0.2"/>
  </joint>
  <link name="left_pad">
    <inertial>
      <origin xyz="0.05 0.002 0"/>
      <mass value="0.01"/>
      <inertia ixx="0.0000007" iyy="0.0000020" izz="0.0000013" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual><origin xyz="0.05 0.002 0"/><geometry><box size="0.04 0.004 0.028"/></geometry><material name="pad"/></visual>
    <collision><origin xyz="0.05 0.002 0"/><geometry><box size="0.04 0.004 0.028"/></geometry></collision>
    <contact><lateral_friction value="1.5"/></contact>
  </link>
  <joint name="left_pad_mount" type="fixed">
    <parent link="left_finger"/><child link="left_pad"/>
  </joint>

  <link name="right_finger">
    <inertial>
      <origin xyz="0.035 -0.014 0"/>
      <mass value="0.05"/>
      <inertia ixx="0.0000054" iyy="0.000024" izz="0.000022" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual><origin xyz="0.035 -0.014 0"/><geometry><box size="0.07 0.02 0.03"/></geometry><material name="arm"/></visual>
    <collision><origin xyz="0.035 -0.014 0"/><geometry><box size="0.07 0.02 0.03"/></geometry></collision>
    <contact><lateral_friction value="0.5"/></contact>
  </link>
  <joint name="right_finger_joint" type="prismatic">
    <parent link="palm"/><child link="right_finger"/>
    <origin xyz="0.03 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.0" upper="0.05" effort="40" velocity="0.2"/>
    <mimic joint="left_finger_joint" multiplier="1" offset="0"/>
  </joint>
  <link name="right_pad">
    <inertial>
      <origin xyz="0.05 -0.002 0"/>
      <mass value="0.01"/>
      <inertia ixx="0.0000007" iyy="0.0000020" izz="0.0000013" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual><origin xyz="0.05 -0.002 0"/><geometry><box size="0.04 0.004 0.028"/></geometry><material name="pad"/></visual>
    <collision><origin xyz="0.05 -0.002 0"/><geometry><box size="0.04 0.004 0.028"/></geometry></collision>
    <contact><lateral_friction value="1.5"/></contact>
  </link>
  <joint name="right_pad_mount" type="fixed">
    <parent link="right_finger"/><child link="right_pad"/>
  </joint>

  <link name="grasp_frame">
    <inertial><mass value="0.01"/><inertia ixx="0.000001" iyy="0.000001" izz="0.000001" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="grasp_frame_joint" type="fixed">
    <parent link="palm"/><child link="grasp_frame"/>
    <origin xyz="0.08 0 0"/>
  </joint>
</robot>
