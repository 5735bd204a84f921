# External, during pick-up: the box on the table is tipped over an edge before the fingers
# close on it; it lies a few centimetres from where the robot saw it.
name: external_knock_pickup_table
seed: 5
robot: {urdf: ../../robots/urdf/faultline_mm.urdf, pose: [0.0, 0.0, 0.0]}
camera: {width: 640, height: 480, fov_deg: 58, rate_hz: 10}
table: {center: [1.45, 0.0], yaw: 0.0, size: [0.6, 1.0, 0.4], color: [0.55, 0.4, 0.25], friction: 1.0}
objects:
  - {name: yellow_box, shape: box, size: [0.05, 0.05, 0.05], mass: 0.1, color: [0.9, 0.8, 0.1],
     pose: [1.3, 0.15, 0.425, 0.0]}
# Reference markers of the robot's map: flat discs on the floor, seen against the map to
# check the believed pose (placed so one is in view wherever the plan takes the robot).
markers:
  - {name: left, position: [2.1, 1.0], diameter: 0.25, color: [0.8, 0.1, 0.8]}
  - {name: right, position: [2.3, -0.95], diameter: 0.25, color: [1.0, 0.5, 0.0]}
  - {name: south, position: [0.6, -2.3], diameter: 0.25, color: [0.1, 0.75, 0.8]}
locations: {dest: [0.2, -1.0, -1.5708]}
plan: [move-to-obj(yellow_box), pick-up(yellow_box), move-to-loc(dest), put-down(yellow_box)]
jitter: {position_m: 0.03, yaw_deg: 10}
faults:
  - {type: external, target: yellow_box, mode: knock, onset: {action: 1, time_s: 0.5}, persistent: true}
