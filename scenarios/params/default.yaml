# Calibrated by `faultline calibrate` from 240 episodes (pseudocount 1; the no-evidence symbols
# unobserved, idle and no_reference tied across latents). Samples per estimate:
#   models.vision.cpt.success: 45358
#   models.vision.cpt.failure: 2469
#   models.vision.evidence_weight: 47827
#   models.vision.prior: 336
#   models.vision.onset: 512
#   models.vision.recovery: 47
#   models.vision.detection.success: 108
#   models.vision.detection.failure: 34
#   models.vision.tick_onset: 252
#   models.gripper.cpt.success: 31520
#   models.gripper.cpt.failure: 2313
#   models.gripper.evidence_weight: 33833
#   models.gripper.prior: 240
#   models.gripper.onset: 339
#   models.gripper.recovery: 44
#   models.gripper.detection.success: 60
#   models.gripper.detection.failure: 44
#   models.gripper.tick_onset: 343
#   models.localization.cpt.success: 38122
#   models.localization.cpt.failure: 2271
#   models.localization.evidence_weight: 40393
#   models.localization.prior: 240
#   models.localization.onset: 555
#   models.localization.recovery: 58
#   models.localization.detection.success: 102
#   models.localization.detection.failure: 58
#   models.localization.tick_onset: 321
#   models.external.cpt.success: 33707
#   models.external.cpt.failure: 2931
#   models.external.evidence_weight: 36638
#   models.external.prior: 240
#   models.external.onset: 478
#   models.external.recovery: 39
#   models.external.detection.success: 88
#   models.external.detection.failure: 31
#   models.external.tick_onset: 323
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
    onset: 0.0369649805447
    recovery: 0.0816326530612
    tick_onset: 0.145669291339
    evidence_weight: 0.0550734940515
    cpt:
      success: {unobserved: 0.522461692832, detected: 0.393960969102, displaced: 0.0443591114312, unrecognised: 0.0131450472016, missing: 0.0260731794329}
      failure: {unobserved: 0.522461692832, detected: 0.048387476239, displaced: 0.000576041383797, unrecognised: 0.42166229294, missing: 0.00691249660557}
    detection:  # P(the check that found the failure | latent at the failed action)
      success: {effect: 0.105263157895, pose: 0.298245614035, held: 0.315789473684, grip: 0.114035087719, still: 0.0614035087719, seen: 0.105263157895}
      failure: {effect: 0.325, pose: 0.025, held: 0.025, grip: 0.025, still: 0.075, seen: 0.525}
  gripper:
    prior: 0.0826446280992
    onset: 0.0762463343109
    recovery: 0.0217391304348
    tick_onset: 0.124637681159
    evidence_weight: 0.032217066178
    cpt:
      success: {idle: 0.492834136107, holding: 0.499530710094, weak: 3.09115538424e-05, empty: 0.00760424224524}
      failure: {idle: 0.492834136107, holding: 0.126791465973, weak: 0.0301884442793, empty: 0.35018595364}
    detection:  # P(the check that found the failure | latent at the failed action)
      success: {effect: 0.257575757576, pose: 0.378787878788, held: 0.257575757576, grip: 0.0151515151515, still: 0.0454545454545, seen: 0.0454545454545}
      failure: {effect: 0.04, pose: 0.02, held: 0.6, grip: 0.3, still: 0.02, seen: 0.02}
  localization:
    prior: 0.119834710744
    onset: 0.0556552962298
    recovery: 0.0166666666667
    tick_onset: 0.167182662539
    evidence_weight: 0.0271581709702
    cpt:
      success: {no_reference: 0.00935620405436, consistent: 0.971775140106, common_shift: 0.00120717408709, partial_shift: 0.0176614817524}
      failure: {no_reference: 0.00935620405436, consistent: 0.00304947518541, common_shift: 0.66696378698, partial_shift: 0.32063053378}
    detection:  # P(the check that found the failure | latent at the failed action)
      success: {effect: 0.0740740740741, pose: 0.00925925925926, held: 0.425925925926, grip: 0.138888888889, still: 0.0740740740741, seen: 0.277777777778}
      failure: {effect: 0.015625, pose: 0.90625, held: 0.015625, grip: 0.015625, still: 0.03125, seen: 0.015625}
  external:
    prior: 0.0619834710744
    onset: 0.0520833333333
    recovery: 0.0243902439024
    tick_onset: 0.12
    evidence_weight: 0.0704459850429
    cpt:
      success: {no_reference: 0.274230517354, as_expected: 0.640747102571, displaced: 0.0261517516468, gone: 0.0395194996985, all_shifted: 0.0193511287298}
      failure: {no_reference: 0.274230517354, as_expected: 0.237174091904, displaced: 0.239269269394, gone: 0.24890708585, all_shifted: 0.000419035498063}
    detection:  # P(the check that found the failure | latent at the failed action)
      success: {effect: 0.0531914893617, pose: 0.36170212766, held: 0.191489361702, grip: 0.106382978723, still: 0.0425531914894, seen: 0.244680851064}
      failure: {effect: 0.108108108108, pose: 0.027027027027, held: 0.459459459459, grip: 0.027027027027, still: 0.162162162162, seen: 0.216216216216}
