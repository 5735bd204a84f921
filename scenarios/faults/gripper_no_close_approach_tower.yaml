# Gripper: the finger motors lose their force while the open hand approaches the blue block;
# the fingers drift shut off the opening they are held at, and the hand pushes the block aside.
name: gripper_no_close_approach_tower
seed: 11
robot: {urdf: ../../robots/urdf/faultline_mm.urdf, pose: [0.0, 0.0, 0.0]}
camera: {width: 640, height: 480, fov_deg: 58, rate_hz: 10}
objects:
  - {name: red_block, shape: box, size: [0.05, 0.05, 0.05], mass: 0.1, color: [0.9, 0.1, 0.1],
     pose: [1.2, 0.0, 0.025, 0.0]}
  - {name: green_block, shape: box, size: [0.05, 0.05, 0.05], mass: 0.1, color: [0.1, 0.8, 0.2],
     pose: [1.0, 0.6, 0.025, 0.0]}
  - {name: blue_block, shape: box, size: [0.05, 0.05, 0.05], mass: 0.1, color: [0.1, 0.2, 0.9],
     pose: [1.0, -0.6, 0.025, 0.0]}
# Reference markers of the robot's map: flat discs on the floor, seen against the map to
# check the believed pose (placed so one is in view wherever the plan takes the robot).
markers:
  - {name: north, position: [2.2, 0.8], diameter: 0.25, color: [0.8, 0.1, 0.8]}
  - {name: south, position: [2.2, -0.8], diameter: 0.25, color: [0.1, 0.75, 0.8]}
plan:
  - move-to-obj(green_block)
  - pick-up(green_block)
  - stack(green_block, red_block)
  - move-to-obj(blue_block)
  - pick-up(blue_block)
  - stack(blue_block, green_block)
jitter: {position_m: 0.03, yaw_deg: 10}
faults:
  - {type: gripper, mode: no_close, onset: {action: 4, time_s: 1.0}, persistent: true}
