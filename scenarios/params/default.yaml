# Calibrated by `faultline calibrate` from 240 episodes (pseudocount 1; the no-evidence symbols
# unobserved, idle and no_reference tied across latents). Samples per estimate:
#   models.vision.cpt.success: 51771
#   models.vision.cpt.failure: 3736
#   models.vision.prior: 347
#   models.vision.onset: 456
#   models.vision.recovery: 39
#   models.vision.tick_onset: 255
#   models.gripper.cpt.success: 36207
#   models.gripper.cpt.failure: 3769
#   models.gripper.prior: 205
#   models.gripper.onset: 351
#   models.gripper.recovery: 16
#   models.gripper.tick_onset: 338
#   models.localization.cpt.success: 41579
#   models.localization.cpt.failure: 4629
#   models.localization.prior: 240
#   models.localization.onset: 494
#   models.localization.recovery: 22
#   models.localization.tick_onset: 317
#   models.external.cpt.success: 35848
#   models.external.cpt.failure: 3186
#   models.external.prior: 240
#   models.external.onset: 385
#   models.external.recovery: 13
#   models.external.tick_onset: 326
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

models:
  vision:
    prior: 0.0687679083095
    onset: 0.0436681222707
    recovery: 0.292682926829
    tick_onset: 0.151750972763
    cpt:
      success: {unobserved: 0.583136696868, detected: 0.33895745465, displaced: 0.0402648836472, unrecognised: 0.013138471176, missing: 0.0245024936587}
      failure: {unobserved: 0.583136696868, detected: 0.222196005915, displaced: 0.000393267267106, unrecognised: 0.189554822745, missing: 0.00471920720527}
  gripper:
    prior: 0.0966183574879
    onset: 0.070821529745
    recovery: 0.0555555555556
    tick_onset: 0.120588235294
    cpt:
      success: {idle: 0.412890156062, holding: 0.571320360599, weak: 0.000675485918241, empty: 0.0151139974206}
      failure: {idle: 0.412890156062, holding: 0.261561364508, weak: 0.00808258293757, empty: 0.317465896492}
  localization:
    prior: 0.119834710744
    onset: 0.0625
    recovery: 0.0416666666667
    tick_onset: 0.166144200627
    cpt:
      success: {no_reference: 0.429851133806, consistent: 0.563760643603, common_shift: 0.00500569680591, partial_shift: 0.00138252578449}
      failure: {no_reference: 0.429851133806, consistent: 0.0358834950751, common_shift: 0.491814961912, partial_shift: 0.0424504092065}
  external:
    prior: 0.0619834710744
    onset: 0.0645994832041
    recovery: 0.0666666666667
    tick_onset: 0.118902439024
    cpt:
      success: {no_reference: 0.285677696957, as_expected: 0.60944508073, displaced: 0.0557236285606, gone: 0.0448276449071, all_shifted: 0.00432594884507}
      failure: {no_reference: 0.285677696957, as_expected: 0.308567797573, displaced: 0.14140665999, gone: 0.262404111322, all_shifted: 0.00194373415794}
