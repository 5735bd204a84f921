# Two faults at once, one seen only on the floor: the red box is painted grey as the hand closes over it (the camera sees none of it until the diagnostic look finds it), and the grip drops to 2% of nominal while the robot carries it, so the box slips out; the held check stops move-to-loc, and the look stands back from where the box landed.
name: two_faults_dropped_transport
seed: 7
robot: {urdf: ../../robots/urdf/faultline_mm.urdf, pose: [0.0, 0.0, 0.0]}
camera: {width: 640, height: 480, fov_deg: 58, rate_hz: 10}
objects:
  - {name: red_box, shape: box, size: [0.05, 0.05, 0.05], mass: 0.1, color: [0.9, 0.1, 0.1],
     friction: 0.8, pose: [1.2, 0.3, 0.025, 0.0]}
# Reference markers of the robot's map: flat discs on the floor, seen against the map to
# check the believed pose (placed so one is in view wherever the plan takes the robot).
markers:
  - {name: north, position: [2.0, 1.0], diameter: 0.25, color: [0.8, 0.1, 0.8]}
  - {name: east, position: [3.2, -0.1], diameter: 0.25, color: [0.1, 0.75, 0.8]}
locations: {dest: [2.0, -0.5, 0.0]}
plan: [move-to-obj(red_box), pick-up(red_box), move-to-loc(dest), put-down(red_box)]
jitter: {position_m: 0.03, yaw_deg: 10}
faults:
  - {type: vision, mode: degrade, target: red_box, intensity: 1.0, onset: {action: 1, time_s: 1.0}, persistent: true}
  - {type: gripper, mode: weak, intensity: 0.02, onset: {action: 2, time_s: 0.5}, persistent: true}
