# Calibrated by `faultline calibrate` from 240 episodes (pseudocount 1; the no-evidence symbols
# unobserved, idle and no_reference tied across latents;
# per-action emission tables smoothed towards each type's). Samples per estimate:
#   models.vision.cpt.success: 43527
#   models.vision.cpt.failure: 2003
#   models.vision.evidence_weight: 45530
#   models.vision.prior: 335
#   models.vision.onset: 503
#   models.vision.recovery: 44
#   models.vision.detection.success: 114
#   models.vision.detection.failure: 35
#   models.vision.by_action.move-to-obj.cpt.success: 9931
#   models.vision.by_action.move-to-obj.cpt.failure: 88
#   models.vision.by_action.move-to-obj.detection.success: 50
#   models.vision.by_action.move-to-obj.detection.failure: 21
#   models.vision.by_action.observe.cpt.success: 4975
#   models.vision.by_action.observe.cpt.failure: 692
#   models.vision.by_action.pick-up.cpt.success: 12231
#   models.vision.by_action.pick-up.cpt.failure: 525
#   models.vision.by_action.pick-up.detection.success: 40
#   models.vision.by_action.pick-up.detection.failure: 4
#   models.vision.by_action.put-down.cpt.success: 2595
#   models.vision.by_action.put-down.cpt.failure: 525
#   models.vision.by_action.put-down.detection.success: 0
#   models.vision.by_action.put-down.detection.failure: 6
#   models.vision.by_action.stack.cpt.success: 13795
#   models.vision.by_action.stack.cpt.failure: 173
#   models.vision.by_action.stack.detection.success: 24
#   models.vision.by_action.stack.detection.failure: 4
#   models.vision.tick_onset: 251
#   models.gripper.cpt.success: 29434
#   models.gripper.cpt.failure: 2341
#   models.gripper.evidence_weight: 31775
#   models.gripper.prior: 240
#   models.gripper.onset: 321
#   models.gripper.recovery: 44
#   models.gripper.detection.success: 61
#   models.gripper.detection.failure: 44
#   models.gripper.by_action.move-to-loc.cpt.success: 3195
#   models.gripper.by_action.move-to-loc.cpt.failure: 53
#   models.gripper.by_action.move-to-loc.detection.success: 24
#   models.gripper.by_action.move-to-loc.detection.failure: 17
#   models.gripper.by_action.observe.cpt.success: 4102
#   models.gripper.by_action.observe.cpt.failure: 1565
#   models.gripper.by_action.pick-up.cpt.success: 12049
#   models.gripper.by_action.pick-up.cpt.failure: 707
#   models.gripper.by_action.pick-up.detection.success: 22
#   models.gripper.by_action.pick-up.detection.failure: 22
#   models.gripper.by_action.put-down.cpt.success: 3120
#   models.gripper.by_action.put-down.cpt.failure: 0
#   models.gripper.by_action.put-down.detection.success: 6
#   models.gripper.by_action.put-down.detection.failure: 0
#   models.gripper.by_action.stack.cpt.success: 6968
#   models.gripper.by_action.stack.cpt.failure: 16
#   models.gripper.by_action.stack.detection.success: 9
#   models.gripper.by_action.stack.detection.failure: 5
#   models.gripper.tick_onset: 340
#   models.localization.cpt.success: 36422
#   models.localization.cpt.failure: 2252
#   models.localization.evidence_weight: 38674
#   models.localization.prior: 240
#   models.localization.onset: 544
#   models.localization.recovery: 58
#   models.localization.detection.success: 112
#   models.localization.detection.failure: 58
#   models.localization.by_action.move-to-loc.cpt.success: 3159
#   models.localization.by_action.move-to-loc.cpt.failure: 89
#   models.localization.by_action.move-to-loc.detection.success: 17
#   models.localization.by_action.move-to-loc.detection.failure: 24
#   models.localization.by_action.move-to-obj.cpt.success: 9915
#   models.localization.by_action.move-to-obj.cpt.failure: 104
#   models.localization.by_action.move-to-obj.detection.success: 37
#   models.localization.by_action.move-to-obj.detection.failure: 34
#   models.localization.by_action.observe.cpt.success: 3608
#   models.localization.by_action.observe.cpt.failure: 2059
#   models.localization.by_action.pick-up.cpt.success: 12756
#   models.localization.by_action.pick-up.cpt.failure: 0
#   models.localization.by_action.pick-up.detection.success: 44
#   models.localization.by_action.pick-up.detection.failure: 0
#   models.localization.by_action.stack.cpt.success: 6984
#   models.localization.by_action.stack.cpt.failure: 0
#   models.localization.by_action.stack.detection.success: 14
#   models.localization.by_action.stack.detection.failure: 0
#   models.localization.tick_onset: 320
#   models.external.cpt.success: 33317
#   models.external.cpt.failure: 2109
#   models.external.evidence_weight: 35426
#   models.external.prior: 240
#   models.external.onset: 475
#   models.external.recovery: 39
#   models.external.detection.success: 92
#   models.external.detection.failure: 37
#   models.external.by_action.move-to-obj.cpt.success: 9821
#   models.external.by_action.move-to-obj.cpt.failure: 198
#   models.external.by_action.move-to-obj.detection.success: 56
#   models.external.by_action.move-to-obj.detection.failure: 15
#   models.external.by_action.observe.cpt.success: 4531
#   models.external.by_action.observe.cpt.failure: 1136
#   models.external.by_action.pick-up.cpt.success: 12034
#   models.external.by_action.pick-up.cpt.failure: 722
#   models.external.by_action.pick-up.detection.success: 26
#   models.external.by_action.pick-up.detection.failure: 18
#   models.external.by_action.stack.cpt.success: 6931
#   models.external.by_action.stack.cpt.failure: 53
#   models.external.by_action.stack.detection.success: 10
#   models.external.by_action.stack.detection.failure: 4
#   models.external.tick_onset: 324
# Probability maps (Platt): fitted on the 176 detected episodes re-isolated with these tables, one pair
# per candidate (score, whether its model is a manifested fault's):
#   probability_maps.exact: 792 pairs, 176 causes
#   probability_maps.paper: 792 pairs, 176 causes, the scores conditioned on some model having failed
#   probability_maps.flat: 792 pairs, 176 causes, the scores conditioned on some model having failed
version: 2
mode: exact
emissions: independent
threshold: 0.5
carry_belief: true
detection_checks: [effect, pose, held, grip, still, seen]

features:
  position_tolerance_m: 0.05
  shift_agreement_m: 0.04
  min_grip_force_N: 2
  closed_gap_m: 0.01
  finger_hold_tolerance_m: 0.025

baselines:
  flat_ticks_per_action: 20

probability_maps:  # calibrated probability = sigmoid(slope * logit(score) + intercept), the
                   # scores first conditioned on some model having failed when `conditioned`
  exact: {slope: 0.919579374692, intercept: -0.647069999291}
  paper: {slope: 0.542255038652, intercept: -0.913694031257, conditioned: true}
  flat: {slope: 1.34001650787, intercept: -1.40944272237, conditioned: true}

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
    prior: 0.0682492581602
    onset: 0.0376237623762
    recovery: 0.0869565217391
    tick_onset: 0.146245059289
    evidence_weight: 0.0533274763892
    cpt:
      success: {unobserved: 0.531927975406, detected: 0.390766527105, displaced: 0.0382881001713, unrecognised: 0.0118738691603, missing: 0.0271435281571}
      failure: {unobserved: 0.531927975406, detected: 0.0487324344371, displaced: 0.000601634993051, unrecognised: 0.417534685177, missing: 0.0012032699861}
    detection:  # P(the check that found the failure | latent at the failed action)
      success: {effect: 0.0333333333333, pose: 0.283333333333, held: 0.275, grip: 0.108333333333, still: 0.183333333333, seen: 0.116666666667}
      failure: {effect: 0.219512195122, pose: 0.0243902439024, held: 0.0243902439024, grip: 0.0243902439024, still: 0.0731707317073, seen: 0.634146341463}
    by_action:  # the emissions within these actions
      move-to-obj:
        evidence_weight: 0.0477093522308
        cpt:
          success: {unobserved: 0.0103607736309, detected: 0.960428386681, displaced: 0.0186225739215, unrecognised: 0.00279088560009, missing: 0.00779738016649}
          failure: {unobserved: 0.0103607736309, detected: 0.109322878422, displaced: 0.000423280617419, unrecognised: 0.871542791254, missing: 0.00835027607594}
        detection:
          success: {effect: 0.00357142857143, pose: 0.619642857143, held: 0.0294642857143, grip: 0.0116071428571, still: 0.198214285714, seen: 0.1375}
          failure: {effect: 0.0487804878049, pose: 0.00542005420054, held: 0.00542005420054, grip: 0.00542005420054, still: 0.0532971996387, seen: 0.881662149955}
      observe:
        evidence_weight: 0.0591141697547
        cpt:
          success: {unobserved: 0.407163560453, detected: 0.174652975556, displaced: 0.29476892531, unrecognised: 0.000863836565453, missing: 0.122550702116}
          failure: {unobserved: 0.407163560453, detected: 0.0572527416085, displaced: 5.16164309955e-05, unrecognised: 0.535428848646, missing: 0.000103232861991}
      pick-up:
        evidence_weight: 0.0425682031985
        cpt:
          success: {unobserved: 0.743750309678, detected: 0.24444686238, displaced: 0.00477648925209, unrecognised: 0.00465813038772, missing: 0.00236820830222}
          failure: {unobserved: 0.743750309678, detected: 0.0354155096525, displaced: 0.00012057155669, unrecognised: 0.220472466, missing: 0.000241143113381}
        detection:
          success: {effect: 0.0260869565217, pose: 0.0369565217391, held: 0.644565217391, grip: 0.144565217391, still: 0.132608695652, seen: 0.0152173913043}
          failure: {effect: 0.131707317073, pose: 0.0146341463415, held: 0.0146341463415, grip: 0.0146341463415, still: 0.143902439024, seen: 0.680487804878}
      put-down:
        evidence_weight: 0.0150641025641
        cpt:
          success: {unobserved: 0.973462555656, detected: 0.0221545924981, displaced: 0.0021707520936, unrecognised: 0.000673191571884, missing: 0.00153890818064}
          failure: {unobserved: 0.973462555656, detected: 0.00276289587646, displaced: 3.41098256353e-05, unrecognised: 0.0236722189909, missing: 6.82196512705e-05}
        detection:
          success: {effect: 0.0333333333333, pose: 0.283333333333, held: 0.275, grip: 0.108333333333, still: 0.183333333333, seen: 0.116666666667}
          failure: {effect: 0.609756097561, pose: 0.0121951219512, held: 0.0121951219512, grip: 0.0121951219512, still: 0.0365853658537, seen: 0.317073170732}
      stack:
        evidence_weight: 0.0733820160367
        cpt:
          success: {unobserved: 0.66297437722, detected: 0.266688435357, displaced: 0.00304050702666, unrecognised: 0.0309914890389, missing: 0.0363051913571}
          failure: {unobserved: 0.66297437722, detected: 0.0308685577536, displaced: 0.0003810933056, unrecognised: 0.305013785109, missing: 0.000762186611201}
        detection:
          success: {effect: 0.0733333333333, pose: 0.0566666666667, held: 0.188333333333, grip: 0.221666666667, still: 0.236666666667, seen: 0.223333333333}
          failure: {effect: 0.331707317073, pose: 0.0146341463415, held: 0.0146341463415, grip: 0.0146341463415, still: 0.0439024390244, seen: 0.580487804878}
  gripper:
    prior: 0.0826446280992
    onset: 0.0804953560372
    recovery: 0.0217391304348
    tick_onset: 0.122807017544
    evidence_weight: 0.0329504327301
    cpt:
      success: {idle: 0.498537137824, holding: 0.496621654884, weak: 3.31589540552e-05, empty: 0.00308378272713, closed_empty: 0.00169110665681, off_command: 3.31589540552e-05}
      failure: {idle: 0.498537137824, holding: 0.122757126604, weak: 0.0276203534858, empty: 0.275589749225, closed_empty: 0.0509442075406, off_command: 0.0245514253208}
    detection:  # P(the check that found the failure | latent at the failed action)
      success: {effect: 0.134328358209, pose: 0.373134328358, held: 0.208955223881, grip: 0.0149253731343, still: 0.149253731343, seen: 0.119402985075}
      failure: {effect: 0.04, pose: 0.02, held: 0.6, grip: 0.3, still: 0.02, seen: 0.02}
    by_action:  # the emissions within these actions
      move-to-loc:
        evidence_weight: 0.0314039408867
        cpt:
          success: {idle: 0.0502629355424, holding: 0.949193302455, weak: 1.74496016179e-06, empty: 0.000451279114117, closed_empty: 8.8992968251e-05, off_command: 1.74496016179e-06}
          failure: {idle: 0.0502629355424, holding: 0.245825187573, weak: 0.0462616174371, empty: 0.567178666617, closed_empty: 0.0610499366257, off_command: 0.0294216562052}
        detection:
          success: {effect: 0.0268656716418, pose: 0.874626865672, held: 0.0417910447761, grip: 0.00298507462687, still: 0.0298507462687, seen: 0.0238805970149}
          failure: {effect: 0.0104347826087, pose: 0.00521739130435, held: 0.678260869565, grip: 0.295652173913, still: 0.00521739130435, seen: 0.00521739130435}
      observe:
        evidence_weight: 0.0344097406035
        cpt:
          success: {idle: 0.668949803964, holding: 0.30777726395, weak: 1.5809948842e-06, empty: 0.0231891393575, closed_empty: 8.06307390941e-05, off_command: 1.5809948842e-06}
          failure: {idle: 0.668949803964, holding: 0.081982741767, weak: 0.0199040153903, empty: 0.185879844229, closed_empty: 0.0412626035267, off_command: 0.0020209911227}
      pick-up:
        evidence_weight: 0.0389620570712
        cpt:
          success: {idle: 0.593860521163, holding: 0.402115380063, weak: 4.77528509283e-07, empty: 4.44101513633e-05, closed_empty: 0.0039787335653, off_command: 4.77528509283e-07}
          failure: {idle: 0.593860521163, holding: 0.0847797814847, weak: 0.0105665997817, empty: 0.199973973959, closed_empty: 0.0194895062641, off_command: 0.0913296173469}
        detection:
          success: {effect: 0.0287846481876, pose: 0.0799573560768, held: 0.509061833689, grip: 0.00319829424307, still: 0.246268656716, seen: 0.132729211087}
          failure: {effect: 0.0442857142857, pose: 0.00428571428571, held: 0.664285714286, grip: 0.278571428571, still: 0.00428571428571, seen: 0.00428571428571}
      put-down:
        evidence_weight: 0.0307692307692
        cpt:
          success: {idle: 0.577053134276, holding: 0.422371168739, weak: 1.8474411566e-06, empty: 0.000477782603173, closed_empty: 9.42194989864e-05, off_command: 1.8474411566e-06}
          failure: {idle: 0.577053134276, holding: 0.103536564437, weak: 0.0232957269982, empty: 0.23243958716, closed_empty: 0.0429676742412, off_command: 0.0207073128873}
        detection:
          success: {effect: 0.567164179104, pose: 0.186567164179, held: 0.10447761194, grip: 0.00746268656716, still: 0.0746268656716, seen: 0.0597014925373}
          failure: {effect: 0.04, pose: 0.02, held: 0.6, grip: 0.3, still: 0.02, seen: 0.02}
      stack:
        evidence_weight: 0.022479954181
        cpt:
          success: {idle: 0.3721408134, holding: 0.627457704513, weak: 8.4126326538e-07, empty: 0.000356895133618, closed_empty: 4.29044265344e-05, off_command: 8.4126326538e-07}
          failure: {idle: 0.3721408134, holding: 0.171737978617, weak: 0.0469783933329, empty: 0.328711525351, closed_empty: 0.0542747724537, off_command: 0.0261565168451}
        detection:
          success: {effect: 0.187064676617, pose: 0.149253731343, held: 0.0835820895522, grip: 0.00597014925373, still: 0.259701492537, seen: 0.314427860697}
          failure: {effect: 0.0218181818182, pose: 0.0109090909091, held: 0.509090909091, grip: 0.436363636364, still: 0.0109090909091, seen: 0.0109090909091}
  localization:
    prior: 0.119834710744
    onset: 0.0567765567766
    recovery: 0.0166666666667
    tick_onset: 0.167701863354
    evidence_weight: 0.0262967368258
    cpt:
      success: {no_reference: 0.00961687606639, consistent: 0.979670340177, common_shift: 0.000109874705193, partial_shift: 0.0106029090511}
      failure: {no_reference: 0.00961687606639, consistent: 0.00263516573996, common_shift: 0.975889712364, partial_shift: 0.0118582458298}
    detection:  # P(the check that found the failure | latent at the failed action)
      success: {effect: 0.0338983050847, pose: 0.00847457627119, held: 0.364406779661, grip: 0.127118644068, still: 0.169491525424, seen: 0.296610169492}
      failure: {effect: 0.015625, pose: 0.90625, held: 0.015625, grip: 0.015625, still: 0.03125, seen: 0.015625}
    by_action:  # the emissions within these actions
      move-to-loc:
        evidence_weight: 0.0375615763547
        cpt:
          success: {no_reference: 0.00138663938073, consistent: 0.998121390588, common_shift: 5.04584647007e-06, partial_shift: 0.000486924184362}
          failure: {no_reference: 0.00138663938073, consistent: 0.014171324336, common_shift: 0.926921595841, partial_shift: 0.0575204404425}
        detection:
          success: {effect: 0.00884303610906, pose: 0.00221075902727, held: 0.616801768607, grip: 0.250552689757, still: 0.0442151805453, seen: 0.0773765659543}
          failure: {effect: 0.003125, pose: 0.98125, held: 0.003125, grip: 0.003125, still: 0.00625, seen: 0.003125}
      move-to-obj:
        evidence_weight: 0.0323385567422
        cpt:
          success: {no_reference: 0.000477142633163, consistent: 0.998268491386, common_shift: 1.65994300442e-06, partial_shift: 0.00125270603803}
          failure: {no_reference: 0.000477142633163, consistent: 0.00942358243303, common_shift: 0.959468533225, partial_shift: 0.0306307417086}
        detection:
          success: {effect: 0.00472999605834, pose: 0.00118249901458, held: 0.0508474576271, grip: 0.0177374852188, still: 0.256208119827, seen: 0.669294442255}
          failure: {effect: 0.00234375, pose: 0.9609375, held: 0.00234375, grip: 0.00234375, still: 0.0296875, seen: 0.00234375}
      observe:
        evidence_weight: 0.0421739897653
        cpt:
          success: {no_reference: 0.00752369642586, consistent: 0.911396480299, common_shift: 0.000805569099692, partial_shift: 0.0802742541755}
          failure: {no_reference: 0.00752369642586, consistent: 0.000180037616437, common_shift: 0.987892848831, partial_shift: 0.00440341712657}
      pick-up:
        evidence_weight: 0.0179523361555
        cpt:
          success: {no_reference: 0.0234242334744, consistent: 0.973660096221, common_shift: 1.29498743862e-06, partial_shift: 0.00291437531746}
          failure: {no_reference: 0.0234242334744, consistent: 0.00259842776016, common_shift: 0.962284413845, partial_shift: 0.0116929249207}
        detection:
          success: {effect: 0.0240677966102, pose: 0.00101694915254, held: 0.603728813559, grip: 0.135254237288, still: 0.140338983051, seen: 0.095593220339}
          failure: {effect: 0.015625, pose: 0.90625, held: 0.015625, grip: 0.015625, still: 0.03125, seen: 0.015625}
      stack:
        evidence_weight: 0.0147479954181
        cpt:
          success: {no_reference: 0.00328278340339, consistent: 0.991024476536, common_shift: 2.34172280406e-06, partial_shift: 0.00569039833794}
          failure: {no_reference: 0.00328278340339, consistent: 0.00265201920159, common_shift: 0.982131110988, partial_shift: 0.0119340864071}
        detection:
          success: {effect: 0.110169491525, pose: 0.00254237288136, held: 0.209322033898, grip: 0.18813559322, still: 0.200847457627, seen: 0.288983050847}
          failure: {effect: 0.015625, pose: 0.90625, held: 0.015625, grip: 0.015625, still: 0.03125, seen: 0.015625}
  external:
    prior: 0.0619834710744
    onset: 0.0524109014675
    recovery: 0.0243902439024
    tick_onset: 0.11963190184
    evidence_weight: 0.0644724213854
    cpt:
      success: {no_reference: 0.278502088272, as_expected: 0.641671725269, displaced: 0.00505417195458, gone: 0.0375792550035, all_shifted: 0.0371927595011}
      failure: {no_reference: 0.278502088272, as_expected: 0.208840042194, displaced: 0.199953231888, gone: 0.312149212002, all_shifted: 0.000555425644133}
    detection:  # P(the check that found the failure | latent at the failed action)
      success: {effect: 0.0408163265306, pose: 0.34693877551, held: 0.183673469388, grip: 0.102040816327, still: 0.0408163265306, seen: 0.285714285714}
      failure: {effect: 0.0232558139535, pose: 0.0232558139535, held: 0.325581395349, grip: 0.0232558139535, still: 0.418604651163, seen: 0.186046511628}
    by_action:  # the emissions within these actions
      move-to-obj:
        evidence_weight: 0.0580896297036
        cpt:
          success: {no_reference: 0.00424578751795, as_expected: 0.965691840099, displaced: 0.000644411723728, gone: 0.0201545509707, all_shifted: 0.00926340968909}
          failure: {no_reference: 0.00424578751795, as_expected: 0.381106040995, displaced: 0.433297739852, gone: 0.181181535755, all_shifted: 0.000168895879041}
        detection:
          success: {effect: 0.00394996708361, pose: 0.565832784727, held: 0.0177748518762, grip: 0.00987491770902, still: 0.0362080315997, seen: 0.366359447005}
          failure: {effect: 0.00664451827243, pose: 0.00664451827243, held: 0.093023255814, grip: 0.00664451827243, still: 0.548172757475, seen: 0.338870431894}
      observe:
        evidence_weight: 0.0564672666314
        cpt:
          success: {no_reference: 0.315211948858, as_expected: 0.338241984011, displaced: 0.0240253870928, gone: 0.0571989985258, all_shifted: 0.265321681512}
          failure: {no_reference: 0.315211948858, as_expected: 0.160369175726, displaced: 0.155012395365, gone: 0.369376471506, all_shifted: 3.00085445361e-05}
      pick-up:
        evidence_weight: 0.0306522420822
        cpt:
          success: {no_reference: 0.543345983595, as_expected: 0.453439197138, displaced: 0.00227104726111, gone: 0.000713052047688, all_shifted: 0.000230719957655}
          failure: {no_reference: 0.543345983595, as_expected: 0.222755625803, displaced: 0.123368157971, gone: 0.1104250184, all_shifted: 0.000105214230109}
        detection:
          success: {effect: 0.0389030612245, pose: 0.0650510204082, held: 0.50318877551, grip: 0.206632653061, still: 0.0389030612245, seen: 0.147321428571}
          failure: {effect: 0.00581395348837, pose: 0.00581395348837, held: 0.623062015504, grip: 0.00581395348837, still: 0.312984496124, seen: 0.046511627907}
      stack:
        evidence_weight: 0.141895761741
        cpt:
          success: {no_reference: 0.160551928526, as_expected: 0.71872619612, displaced: 0.00432564843323, gone: 0.115985695049, all_shifted: 0.000410531872324}
          failure: {no_reference: 0.160551928526, as_expected: 0.187385530682, displaced: 0.331582454832, gone: 0.320099281046, all_shifted: 0.000380804913604}
        detection:
          success: {effect: 0.140306122449, pose: 0.130102040816, held: 0.19387755102, grip: 0.225765306122, still: 0.015306122449, seen: 0.294642857143}
          failure: {effect: 0.0139534883721, pose: 0.0139534883721, held: 0.195348837209, grip: 0.0139534883721, still: 0.551162790698, seen: 0.211627906977}
