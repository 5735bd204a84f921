# Calibrated by `faultline calibrate` from 240 episodes (pseudocount 1; the no-evidence symbols
# unobserved, idle and no_reference tied across latents). Samples per estimate:
#   models.vision.cpt.success: 52732
#   models.vision.cpt.failure: 3736
#   models.vision.evidence_weight: 56468
#   models.vision.prior: 347
#   models.vision.onset: 463
#   models.vision.recovery: 39
#   models.vision.tick_onset: 255
#   models.gripper.cpt.success: 36670
#   models.gripper.cpt.failure: 3972
#   models.gripper.evidence_weight: 40642
#   models.gripper.prior: 205
#   models.gripper.onset: 355
#   models.gripper.recovery: 17
#   models.gripper.tick_onset: 342
#   models.localization.cpt.success: 41698
#   models.localization.cpt.failure: 5111
#   models.localization.evidence_weight: 46809
#   models.localization.prior: 240
#   models.localization.onset: 495
#   models.localization.recovery: 25
#   models.localization.tick_onset: 317
#   models.external.cpt.success: 36463
#   models.external.cpt.failure: 3107
#   models.external.evidence_weight: 39570
#   models.external.prior: 240
#   models.external.onset: 388
#   models.external.recovery: 13
#   models.external.tick_onset: 320
version: 1
mode: exact
threshold: 0.5
carry_belief: true

features:
  position_tolerance_m: 0.05
  shift_agreement_m: 0.04
  min_grip_force_N: 2

baselines:
  flat_ticks_per_action: 20

relations:
  move-to-loc: [localization, gripper]
  move-to-obj: [vision(arg1), external, localization]
  pick-up: [external, gripper, vision(arg1), localization]
  put-down: [gripper, vision(arg1)]
  stack: [gripper, vision(arg1), vision(arg2), external, localization]
  unstack: [gripper, vision(arg1), vision(arg2), external, localization]
  # the diagnostic look after a detection: observe(o), o the failed action's object
  observe: [vision(arg1), external, localization, gripper]

models:
  vision:
    prior: 0.0687679083095
    onset: 0.0430107526882
    recovery: 0.292682926829
    tick_onset: 0.151750972763
    evidence_weight: 0.0508606644471
    cpt:
      success: {unobserved: 0.587326038457, detected: 0.333604710324, displaced: 0.0409260366464, unrecognised: 0.0132833373703, missing: 0.0248598772014}
      failure: {unobserved: 0.587326038457, detected: 0.218177578915, displaced: 0.000388216332589, unrecognised: 0.189061353971, missing: 0.00504681232366}
  gripper:
    prior: 0.0966183574879
    onset: 0.0728291316527
    recovery: 0.0526315789474
    tick_onset: 0.122093023256
    evidence_weight: 0.0360710594951
    cpt:
      success: {idle: 0.412915129151, holding: 0.572578655636, weak: 0.000666952423571, empty: 0.0138392627891}
      failure: {idle: 0.412915129151, holding: 0.258926076665, weak: 0.0173617650744, empty: 0.310797029109}
  localization:
    prior: 0.119834710744
    onset: 0.0623742454728
    recovery: 0.037037037037
    tick_onset: 0.166144200627
    evidence_weight: 0.041872289517
    cpt:
      success: {no_reference: 0.433816775957, consistent: 0.559980608642, common_shift: 0.00490549050697, partial_shift: 0.00129712489367}
      failure: {no_reference: 0.433816775957, consistent: 0.0310268406775, common_shift: 0.49099409189, partial_shift: 0.0441622914753}
  external:
    prior: 0.0619834710744
    onset: 0.0615384615385
    recovery: 0.0666666666667
    tick_onset: 0.11801242236
    evidence_weight: 0.0649481930756
    cpt:
      success: {no_reference: 0.289590702375, as_expected: 0.602936301676, displaced: 0.0558155886698, gone: 0.0473926058524, all_shifted: 0.00426480142653}
      failure: {no_reference: 0.289590702375, as_expected: 0.302384312222, displaced: 0.141500351232, gone: 0.264586273195, all_shifted: 0.00193836097578}
