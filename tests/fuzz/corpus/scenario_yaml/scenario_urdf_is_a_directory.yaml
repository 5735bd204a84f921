# The robot model names a folder, not a URDF file.
name: urdf_is_a_directory
robot: {urdf: ../../robots/urdf, pose: [0.0, 0.0, 0.0]}
objects:
  - {name: red_box, shape: box, size: [0.05, 0.05, 0.05], mass: 0.1, pose: [1.2, 0.3, 0.025, 0.0]}
plan: [move-to-obj(red_box)]
