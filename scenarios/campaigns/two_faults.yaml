# Two faults at once (issue 13): every episode injects two faults of different classes,
# each drawn as in default.yaml (own mode, target and onset), both persistent, so from the
# later onset on both are active together. Goal: in at least 100 episodes both faults
# manifest, and the isolator names both causes at or above its threshold in at least 80%
# of those it detects. Run and score it with
#   faultline campaign scenarios/campaigns/two_faults.yaml --out runs/two_faults --jobs 2
#   faultline report runs/two_faults
# and read report.md's "Two or more manifested faults" section (metrics.json "multi_fault"):
# every manifested fault, and apart the causes, the faults begun by the detection (a fault
# begun in the diagnostic look cannot have caused the detected failure).
# Episode count: the second fault only manifests if it starts before the first one's
# detection ends the plan. Pairing the single-fault episodes of runs/def_look2 (default.yaml,
# same scenario, different classes) and asking whether each fault started before the other's
# detection time estimates 38% of episodes with both manifested, so 360 episodes should give
# about 138 (binomial sd ~9; 100 is about 4 sd below). Fewer than 100 means more episodes,
# not another seed. At ~6 s per episode this is ~18 min with --jobs 2.
# Differences from default.yaml: name, master_seed, episodes, multiple_probability,
# none weight, vision persistent; everything else is the same.
# Format: tools/campaign/include/faultline/campaign/campaign_spec.h. Paths are relative
# to this file. Episode k is a pure function of (master_seed, k): changing anything here
# changes the campaign's hash, so results of the old file cannot be resumed or merged.
name: two_faults
master_seed: 20261219   # chosen blind (a date), before any episode ran
episodes: 360
timeout_s: 300            # wall-clock seconds per episode before the watchdog kills it
params: ../params/default.yaml
scenarios:
  - {path: ../transport.yaml, weight: 1}
  - {path: ../table.yaml, weight: 1}
  - {path: ../blocks_tower.yaml, weight: 1}
randomisation:
  jitter: {position_m: 0.03, yaw_deg: 10}
  multiple_probability: 1.0   # every episode: a second fault, of another class
  faults:
    none: {weight: 0}         # no fault-free episodes: default.yaml measures false alarms
    vision:
      weight: 1
      modes: [degrade, misidentify, flicker]   # misidentify only where there are two objects
      onset: {actions: [move-to-obj, pick-up, stack], time_s: [0.0, 1.5]}
      intensity: {degrade: [0.8, 1.0], misidentify: [1.0, 1.0], flicker: [0.5, 0.9]}
      persistent: 1.0         # default.yaml: 0.8; here no fault ends before the other starts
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
