<?xml version="1.0"?>
<!-- Test model: one mesh found through package:// (package dir tests/data/robots),
     one through a path relative to this file. -->
<robot name="mesh_robot">
  <link name="base">
    <inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><mesh filename="package://faultline_test/meshes/cube.obj" scale="0.1 0.2 0.3"/></geometry></visual>
    <collision><geometry><mesh filename="cube.stl"/></geometry></collision>
  </link>
</robot>
