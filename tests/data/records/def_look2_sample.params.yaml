# Calibrated by `faultline calibrate` from 240 episodes (pseudocount 1; the no-evidence symbols
# unobserved, idle and no_reference tied across latents). Samples per estimate:
#   models.vision.cpt.success: 46886
#   models.vision.cpt.failure: 3516
#   models.vision.evidence_weight: 50402
#   models.vision.prior: 335
#   models.vision.onset: 523
#   models.vision.recovery: 48
#   models.vision.detection.success: 108
#   models.vision.detection.failure: 15
#   models.vision.tick_onset: 251
#   models.gripper.cpt.success: 34071
#   models.gripper.cpt.failure: 2341
#   models.gripper.evidence_weight: 36412
#   models.gripper.prior: 240
#   models.gripper.onset: 363
#   models.gripper.recovery: 44
#   models.gripper.detection.success: 55
#   models.gripper.detection.failure: 44
#   models.gripper.tick_onset: 340
#   models.localization.cpt.success: 40310
#   models.localization.cpt.failure: 2252
#   models.localization.evidence_weight: 42562
#   models.localization.prior: 240
#   models.localization.onset: 564
#   models.localization.recovery: 58
#   models.localization.detection.success: 87
#   models.localization.detection.failure: 58
#   models.localization.tick_onset: 320
#   models.external.cpt.success: 34916
#   models.external.cpt.failure: 3088
#   models.external.evidence_weight: 38004
#   models.external.prior: 240
#   models.external.onset: 472
#   models.external.recovery: 40
#   models.external.detection.success: 74
#   models.external.detection.failure: 30
#   models.external.tick_onset: 324
version: 1
mode: exact
emissions: independent
threshold: 0.5
carry_belief: true
detection_checks: [effect, pose, held, grip, still, seen]

features:
  position_tolerance_m: 0.05
  shift_agreement_m: 0.04
  min_grip_force_N: 2

baselines:
  flat_ticks_per_action: 20

relations:
  move-to-loc: [localization, gripper]
  move-to-obj: [vision(arg1), external, localization]
  observe: [vision(arg1), external, localization, gripper]
  pick-up: [external, gripper, vision(arg1), localization]
  put-down: [gripper, vision(arg1)]
  stack: [gripper, vision(arg1), vision(arg2), external, localization]
  unstack: [gripper, vision(arg1), vision(arg2), external, localization]

models:
  vision:
    prior: 0.0652818991098
    onset: 0.0380952380952
    recovery: 0.2
    tick_onset: 0.146245059289
    evidence_weight: 0.0506527518749
    cpt:
      success: {unobserved: 0.559588986749, detected: 0.365039354439, displaced: 0.0362654831533, unrecognised: 0.0118396746029, missing: 0.0272665010558}
      failure: {unobserved: 0.559588986749, detected: 0.244469315048, displaced: 0.000457807706082, unrecognised: 0.189990198024, missing: 0.00549369247298}
    detection:  # P(the check that found the failure | latent at the failed action)
      success: {effect: 0.131578947368, pose: 0.298245614035, held: 0.30701754386, grip: 0.114035087719, still: 0.0526315789474, seen: 0.0964912280702}
      failure: {effect: 0.380952380952, pose: 0.047619047619, held: 0.047619047619, grip: 0.047619047619, still: 0.0952380952381, seen: 0.380952380952}
  gripper:
    prior: 0.0826446280992
    onset: 0.0712328767123
    recovery: 0.0217391304348
    tick_onset: 0.122807017544
    evidence_weight: 0.0316928485115
    cpt:
      success: {idle: 0.480862163646, holding: 0.51192241885, weak: 2.8632609142e-05, empty: 0.00718678489464}
      failure: {idle: 0.480862163646, holding: 0.133798411431, weak: 0.0301046425721, empty: 0.35523478235}
    detection:  # P(the check that found the failure | latent at the failed action)
      success: {effect: 0.213114754098, pose: 0.409836065574, held: 0.262295081967, grip: 0.016393442623, still: 0.0491803278689, seen: 0.0491803278689}
      failure: {effect: 0.04, pose: 0.02, held: 0.6, grip: 0.3, still: 0.02, seen: 0.02}
  localization:
    prior: 0.119834710744
    onset: 0.0547703180212
    recovery: 0.0166666666667
    tick_onset: 0.167701863354
    evidence_weight: 0.0256566890654
    cpt:
      success: {no_reference: 0.0129903688043, consistent: 0.977055633356, common_shift: 9.92917490263e-05, partial_shift: 0.00985470609086}
      failure: {no_reference: 0.0129903688043, consistent: 0.00262618970606, common_shift: 0.662237504212, partial_shift: 0.322145937277}
    detection:  # P(the check that found the failure | latent at the failed action)
      success: {effect: 0.10752688172, pose: 0.010752688172, held: 0.483870967742, grip: 0.161290322581, still: 0.0645161290323, seen: 0.172043010753}
      failure: {effect: 0.015625, pose: 0.90625, held: 0.015625, grip: 0.015625, still: 0.03125, seen: 0.015625}
  external:
    prior: 0.0619834710744
    onset: 0.0527426160338
    recovery: 0.0238095238095
    tick_onset: 0.11963190184
    evidence_weight: 0.0652036627723
    cpt:
      success: {no_reference: 0.304466775399, as_expected: 0.61992567695, displaced: 0.0196748265263, gone: 0.0372135290298, all_shifted: 0.0187191920951}
      failure: {no_reference: 0.304466775399, as_expected: 0.238961237732, displaced: 0.185585016245, gone: 0.270576384305, all_shifted: 0.000410586319127}
    detection:  # P(the check that found the failure | latent at the failed action)
      success: {effect: 0.075, pose: 0.425, held: 0.225, grip: 0.125, still: 0.0375, seen: 0.1125}
      failure: {effect: 0.138888888889, pose: 0.0277777777778, held: 0.444444444444, grip: 0.0277777777778, still: 0.138888888889, seen: 0.222222222222}
