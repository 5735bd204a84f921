# Labelled episodes for `faultline calibrate` (same randomisation as default.yaml, another
# master seed, so the default campaign is never scored on the episodes it was fitted to).
#   faultline campaign scenarios/campaigns/calibration.yaml --out runs/calibration --jobs 2
#   faultline calibrate runs/calibration --base scenarios/params/handset.yaml --by-action \
#       --out scenarios/params/default.yaml
# Format: tools/src/campaign/campaign_spec.h. Paths are relative to this file.
# Episode k is a pure function of (master_seed, k): changing anything here changes
# the campaign's hash, so results of the old file cannot be resumed or merged with it.
name: calibration
master_seed: 777001
episodes: 240
timeout_s: 300            # wall-clock seconds per episode before the watchdog kills it
params: ../params/handset.yaml   # the isolator's output is not used for calibration
scenarios:
  - {path: ../transport.yaml, weight: 1}
  - {path: ../table.yaml, weight: 1}
  - {path: ../blocks_tower.yaml, weight: 1}
randomisation:
  jitter: {position_m: 0.03, yaw_deg: 10}
  multiple_probability: 0.0
  faults:
    none: {weight: 1}
    vision:
      weight: 1
      modes: [degrade, misidentify, flicker]   # misidentify only where there are two objects
      onset: {actions: [move-to-obj, pick-up, stack], time_s: [0.0, 1.5]}
      intensity: {degrade: [0.8, 1.0], misidentify: [1.0, 1.0], flicker: [0.5, 0.9]}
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
