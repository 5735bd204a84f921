# Two plans: yaml-cpp alone would run the first and ignore the second.
name: duplicate_plan
robot: {urdf: ../../robots/urdf/faultline_mm.urdf, pose: [0.0, 0.0, 0.0]}
objects:
  - {name: red_box, shape: box, size: [0.05, 0.05, 0.05], mass: 0.1, pose: [1.2, 0.3, 0.025, 0.0]}
locations: {dest: [2.0, -0.5, 0.0]}
plan: [move-to-obj(red_box), pick-up(red_box)]
plan: [move-to-loc(dest)]
