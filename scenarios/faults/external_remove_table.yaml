# External: the yellow box is taken off the table while the robot drives to it.
name: external_remove_table
seed: 5
robot: {urdf: ../../robots/urdf/faultline_mm.urdf, pose: [0.0, 0.0, 0.0]}
camera: {width: 640, height: 480, fov_deg: 58, rate_hz: 10}
table: {center: [1.45, 0.0], yaw: 0.0, size: [0.6, 1.0, 0.4], color: [0.55, 0.4, 0.25], friction: 1.0}
objects:
  - {name: yellow_box, shape: box, size: [0.05, 0.05, 0.05], mass: 0.1, color: [0.9, 0.8, 0.1],
     pose: [1.3, 0.15, 0.425, 0.0]}
locations: {dest: [0.2, -1.0, -1.5708]}
plan: [move-to-obj(yellow_box), pick-up(yellow_box), move-to-loc(dest), put-down(yellow_box)]
jitter: {position_m: 0.03, yaw_deg: 10}
faults:
  - {type: external, target: yellow_box, mode: remove, offset: [0.0, 2.0], onset: {action: 0, time_s: 1.0}, persistent: true}
