# faultline isolator parameters, version 2 (loaded by faultline::isolation_yaml).
#
# Hand-set parameters: the starting point `faultline calibrate` refines into the
# bundled default.yaml (see the README), and the parameters the example traces under
# scenarios/traces/ were written for. Set from the feature definitions
# (isolation/features.h) and the sensor noise the simulator models. A symptom that a fault of one type
# produces only as a side effect of another type's fault (an object displaced by an
# external agent, seen by Vision; one object out of place, seen by Localization) is
# made no more likely under that model's failure than under its success, so a
# long run of such ticks does not accumulate into a false candidate. Each CPT row is P(symbol | latent)
# and must sum to 1. "No evidence" symbols (unobserved, idle, no_reference) carry
# the same probability under success and failure, so they do not move the belief.
version: 2
mode: exact            # vertical transition: exact (child-HMM likelihood) or paper (minimum)
threshold: 0.5         # isolateModels: P(failure) a failure-labelled node must reach
carry_belief: true     # carry each model's end-of-plan belief into the next plan
# The monitor's checks (tools/testbed monitor.h): which one found a failure is observed at the
# failed action's node. Hand-set: the same under success and failure, no evidence until calibrated.
detection_checks: [effect, pose, held, grip, still, seen]

features:
  position_tolerance_m: 0.05   # 5x the 1 cm segmentation accuracy
  shift_agreement_m: 0.04      # displaced objects agreeing within this share one offset
  min_grip_fraction: 0.5       # pads below this share of the grasp's commanded force: a weak grip
  min_grip_force_N: 2.0        # ... or below this, when a trace lacks the commanded force
  closed_gap_m: 0.01           # finger pads closer than this: closed shut (on nothing, if handempty)
  finger_hold_tolerance_m: 0.025  # open fingers this far off the opening held: off_command
  markers_frame: true          # vision and external judged where the markers in view put each object
  drop_radius_m: 0.25          # a dropped object rests this near where it lands (0.17 m measured)

baselines:
  flat_ticks_per_action: 20    # flat HMM: per-action rates spread over ~2 s at 10 Hz

# The action-failure relation table (Altan & Sariel-Talay 2014, Table 1). One
# deviation: move-to-loc also relates Gripper(Robot), because the object is carried
# during move-to-loc and a slipping grip drops it there.
relations:
  move-to-obj: [vision(arg1), external, localization]
  move-to-loc: [localization, gripper]
  pick-up:     [external, gripper, vision(arg1), localization]
  put-down:    [gripper, vision(arg1)]   # deviation: put-down is verified by seeing o at its spot
  stack:       [gripper, vision(arg1), vision(arg2), external, localization]
  unstack:     [gripper, vision(arg1), vision(arg2), external, localization]
  # the diagnostic look after a detection: observe(o), o the failed action's object
  observe:     [vision(arg1), external, localization, gripper]

models:
  vision:                 # Vision(o): one instance per object
    prior: 0.05           # P(failure) at the first related action of a plan
    onset: 0.05           # A(success -> failure) between related actions
    recovery: 0.10        # A(failure -> success); intermittent faults recover
    tick_onset: 0.2       # B: per-tick hazard of a fault starting within an action
    cpt:
      success: {unobserved: 0.30, detected: 0.60, displaced: 0.04, unrecognised: 0.03, missing: 0.03}
      failure: {unobserved: 0.30, detected: 0.05, displaced: 0.03, unrecognised: 0.59, missing: 0.03}
    detection:
      success: {effect: 0.2, pose: 0.2, held: 0.15, grip: 0.15, still: 0.15, seen: 0.15}
      failure: {effect: 0.2, pose: 0.2, held: 0.15, grip: 0.15, still: 0.15, seen: 0.15}
  gripper:                # Gripper(Robot): actuator/effector limitation, persistent
    prior: 0.05
    onset: 0.05
    recovery: 0.01
    tick_onset: 0.2
    cpt:
      # closed_empty: the fingers met nothing, which another cause explains as well (the
      # object moved or never where the hand went), but also a slipped weak grip.
      # off_command: open fingers that left the opening they held, a motor without force.
      success: {idle: 0.50, holding: 0.46, weak: 0.02, empty: 0.01, closed_empty: 0.005, off_command: 0.005}
      failure: {idle: 0.50, holding: 0.05, weak: 0.18, empty: 0.15, closed_empty: 0.07, off_command: 0.05}
    detection:
      success: {effect: 0.2, pose: 0.2, held: 0.15, grip: 0.15, still: 0.15, seen: 0.15}
      failure: {effect: 0.2, pose: 0.2, held: 0.15, grip: 0.15, still: 0.15, seen: 0.15}
  localization:           # Localization(Robot): believed pose off
    prior: 0.05
    onset: 0.05
    recovery: 0.10
    tick_onset: 0.2
    cpt:
      success: {no_reference: 0.30, consistent: 0.62, common_shift: 0.03, partial_shift: 0.05}
      failure: {no_reference: 0.30, consistent: 0.08, common_shift: 0.58, partial_shift: 0.04}
    detection:
      success: {effect: 0.2, pose: 0.2, held: 0.15, grip: 0.15, still: 0.15, seen: 0.15}
      failure: {effect: 0.2, pose: 0.2, held: 0.15, grip: 0.15, still: 0.15, seen: 0.15}
  external:               # ExternalEvent: another agent changed the world
    prior: 0.05
    onset: 0.05
    recovery: 0.10
    tick_onset: 0.2
    cpt:
      success: {no_reference: 0.30, as_expected: 0.64, displaced: 0.02, gone: 0.02, all_shifted: 0.02}
      failure: {no_reference: 0.30, as_expected: 0.08, displaced: 0.30, gone: 0.30, all_shifted: 0.02}
    detection:
      success: {effect: 0.2, pose: 0.2, held: 0.15, grip: 0.15, still: 0.15, seen: 0.15}
      failure: {effect: 0.2, pose: 0.2, held: 0.15, grip: 0.15, still: 0.15, seen: 0.15}
