# Campaign throughput benchmark (issue 6): the transport scenario alone with the default
# campaign's fault mix, full perception in the loop. tools/bench/campaign_benchmark.sh runs it
# at --jobs 1 and --jobs 2 and prints episodes/hour/core, the scaling and the workers'
# resident size over the run; with --episodes 1000 it is the memory-flatness check.
# Format: tools/src/campaign/campaign_spec.h. Paths are relative to this file.
name: throughput
master_seed: 20261214
episodes: 40
timeout_s: 300            # wall-clock seconds per episode before the watchdog kills it
params: ../params/default.yaml
scenarios:
  - {path: ../transport.yaml, weight: 1}
randomisation:
  jitter: {position_m: 0.03, yaw_deg: 10}
  multiple_probability: 0.0
  faults:
    none: {weight: 1}
    vision:
      weight: 1
      modes: [degrade, flicker]   # one object: nothing to misidentify it with
      onset: {actions: [move-to-obj, pick-up, stack], time_s: [0.0, 1.5]}
      intensity: {degrade: [0.8, 1.0], flicker: [0.5, 0.9]}
      persistent: 0.8
      duration_s: [1.0, 3.0]
    gripper:
      weight: 1
      modes: [weak, no_close, drop]
      onset: {actions: [pick-up, move-to-loc, stack], time_s: [0.0, 1.5]}
      intensity: {weak: [0.02, 0.2], no_close: 1.0, drop: 1.0}   # weak: factor on the grip force
      persistent: 1.0
    localization:
      weight: 1
      # drift is left out: the base controller servoes on the drifting odometry and keeps
      # chasing it until the action's time limit (see the README's known limitations).
      modes: [bias, jump]
      onset: {actions: [move-to-obj, move-to-loc], time_s: [0.0, 1.0]}
      intensity: {bias: [0.1, 0.3], jump: [0.1, 0.3]}   # m
      persistent: 1.0
      direction_deg: [0, 360]
      yaw_deg: [-15, 15]
    external:
      weight: 1
      modes: [move, remove, knock]
      onset: {actions: [move-to-obj, pick-up, stack], time_s: [0.0, 1.5]}
      persistent: 1.0
      distance_m: [0.2, 0.4]
