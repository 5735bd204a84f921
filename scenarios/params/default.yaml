# Calibrated by `faultline calibrate` from 240 episodes (pseudocount 1; the no-evidence symbols
# unobserved, idle and no_reference tied across latents). Samples per estimate:
#   models.vision.cpt.success: 45725
#   models.vision.cpt.failure: 2479
#   models.vision.evidence_weight: 48204
#   models.vision.prior: 336
#   models.vision.onset: 514
#   models.vision.recovery: 47
#   models.vision.detection.success: 107
#   models.vision.detection.failure: 34
#   models.vision.tick_onset: 251
#   models.gripper.cpt.success: 31744
#   models.gripper.cpt.failure: 2341
#   models.gripper.evidence_weight: 34085
#   models.gripper.prior: 240
#   models.gripper.onset: 341
#   models.gripper.recovery: 44
#   models.gripper.detection.success: 59
#   models.gripper.detection.failure: 44
#   models.gripper.tick_onset: 340
#   models.localization.cpt.success: 38357
#   models.localization.cpt.failure: 2252
#   models.localization.evidence_weight: 40609
#   models.localization.prior: 240
#   models.localization.onset: 556
#   models.localization.recovery: 58
#   models.localization.detection.success: 101
#   models.localization.detection.failure: 58
#   models.localization.tick_onset: 320
#   models.external.cpt.success: 33709
#   models.external.cpt.failure: 3088
#   models.external.evidence_weight: 36797
#   models.external.prior: 240
#   models.external.onset: 477
#   models.external.recovery: 40
#   models.external.detection.success: 88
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
    prior: 0.0680473372781
    onset: 0.0368217054264
    recovery: 0.0816326530612
    tick_onset: 0.146245059289
    evidence_weight: 0.0536055099162
    cpt:
      success: {unobserved: 0.546314348529, detected: 0.374919436739, displaced: 0.0380169083392, unrecognised: 0.0124141234362, missing: 0.0283351829557}
      failure: {unobserved: 0.546314348529, detected: 0.0466944571399, displaced: 0.000576474779505, unrecognised: 0.400073496977, missing: 0.00634122257456}
    detection:  # P(the check that found the failure | latent at the failed action)
      success: {effect: 0.115044247788, pose: 0.300884955752, held: 0.309734513274, grip: 0.115044247788, still: 0.0530973451327, seen: 0.106194690265}
      failure: {effect: 0.325, pose: 0.025, held: 0.025, grip: 0.025, still: 0.075, seen: 0.525}
  gripper:
    prior: 0.0826446280992
    onset: 0.0758017492711
    recovery: 0.0217391304348
    tick_onset: 0.122807017544
    evidence_weight: 0.0322135836878
    cpt:
      success: {idle: 0.491156542399, holding: 0.50067592443, weak: 3.07050119238e-05, empty: 0.00813682815981}
      failure: {idle: 0.491156542399, holding: 0.131145221031, weak: 0.029507674732, empty: 0.348190561838}
    detection:  # P(the check that found the failure | latent at the failed action)
      success: {effect: 0.261538461538, pose: 0.384615384615, held: 0.246153846154, grip: 0.0153846153846, still: 0.0461538461538, seen: 0.0461538461538}
      failure: {effect: 0.04, pose: 0.02, held: 0.6, grip: 0.3, still: 0.02, seen: 0.02}
  localization:
    prior: 0.119834710744
    onset: 0.0555555555556
    recovery: 0.0166666666667
    tick_onset: 0.167701863354
    evidence_weight: 0.0266197148415
    cpt:
      success: {no_reference: 0.0124085973853, consistent: 0.975748027455, common_shift: 0.000104346917705, partial_shift: 0.0117390282418}
      failure: {no_reference: 0.0124085973853, consistent: 0.00262773765662, common_shift: 0.662627845745, partial_shift: 0.322335819213}
    detection:  # P(the check that found the failure | latent at the failed action)
      success: {effect: 0.0841121495327, pose: 0.00934579439252, held: 0.420560747664, grip: 0.140186915888, still: 0.0654205607477, seen: 0.280373831776}
      failure: {effect: 0.015625, pose: 0.90625, held: 0.015625, grip: 0.015625, still: 0.03125, seen: 0.015625}
  external:
    prior: 0.0619834710744
    onset: 0.0521920668058
    recovery: 0.0238095238095
    tick_onset: 0.11963190184
    evidence_weight: 0.0658749354567
    cpt:
      success: {no_reference: 0.292444371994, as_expected: 0.62848630837, displaced: 0.0219394841326, gone: 0.0377765951952, all_shifted: 0.0193532403077}
      failure: {no_reference: 0.292444371994, as_expected: 0.243091721074, displaced: 0.187539832925, gone: 0.276506390637, all_shifted: 0.000417683369543}
    detection:  # P(the check that found the failure | latent at the failed action)
      success: {effect: 0.0531914893617, pose: 0.36170212766, held: 0.191489361702, grip: 0.106382978723, still: 0.0425531914894, seen: 0.244680851064}
      failure: {effect: 0.138888888889, pose: 0.0277777777778, held: 0.444444444444, grip: 0.0277777777778, still: 0.138888888889, seen: 0.222222222222}
