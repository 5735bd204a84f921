# The hold-out campaign (issue 13): default.yaml with another master seed and nothing else
# changed, so the same code and parameters score episodes nobody tuned them on. The seed is
# the date this file was written, chosen blind: no holdout episode had been run or looked
# at, and it must not be changed to one that scores better. Run both and compare:
#   faultline campaign scenarios/campaigns/default.yaml --out runs/default --jobs 2
#   faultline campaign scenarios/campaigns/holdout.yaml --out runs/holdout --jobs 2
#   faultline report runs/holdout --compare runs/default
# report.md's "Comparison" section (metrics.json "comparison") gives, per isolator, both
# runs' headline figures with Wilson 95% intervals and the gap. Keep everything below
# name and master_seed equal to default.yaml: a gap is only a generalisation gap if the
# two campaigns differ in nothing but their episodes.
# Format: tools/campaign/include/faultline/campaign/campaign_spec.h. Paths are relative
# to this file. Episode k is a pure function of (master_seed, k): changing anything here
# changes the campaign's hash, so results of the old file cannot be resumed or merged.
name: holdout
master_seed: 20261218   # the date it was written (2026-12-18), fixed before any holdout episode ran
episodes: 240
timeout_s: 300            # wall-clock seconds per episode before the watchdog kills it
params: ../params/default.yaml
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
