# Calibrated by `faultline calibrate` from 240 episodes (pseudocount 1; the no-evidence symbols
# unobserved, idle and no_reference tied across latents;
# per-action emission tables smoothed towards each type's). Samples per estimate:
#   models.vision.cpt.success: 45725
#   models.vision.cpt.failure: 2479
#   models.vision.evidence_weight: 48204
#   models.vision.prior: 336
#   models.vision.onset: 514
#   models.vision.recovery: 47
#   models.vision.detection.success: 107
#   models.vision.detection.failure: 34
#   models.vision.by_action.move-to-obj.cpt.success: 10149
#   models.vision.by_action.move-to-obj.cpt.failure: 88
#   models.vision.by_action.move-to-obj.detection.success: 44
#   models.vision.by_action.move-to-obj.detection.failure: 21
#   models.vision.by_action.observe.cpt.success: 4648
#   models.vision.by_action.observe.cpt.failure: 600
#   models.vision.by_action.pick-up.cpt.success: 12907
#   models.vision.by_action.pick-up.cpt.failure: 711
#   models.vision.by_action.pick-up.detection.success: 38
#   models.vision.by_action.pick-up.detection.failure: 1
#   models.vision.by_action.put-down.cpt.success: 2984
#   models.vision.by_action.put-down.cpt.failure: 729
#   models.vision.by_action.put-down.detection.success: 0
#   models.vision.by_action.put-down.detection.failure: 9
#   models.vision.by_action.stack.cpt.success: 15037
#   models.vision.by_action.stack.cpt.failure: 351
#   models.vision.by_action.stack.detection.success: 25
#   models.vision.by_action.stack.detection.failure: 3
#   models.vision.tick_onset: 251
#   models.gripper.cpt.success: 31744
#   models.gripper.cpt.failure: 2341
#   models.gripper.evidence_weight: 34085
#   models.gripper.prior: 240
#   models.gripper.onset: 341
#   models.gripper.recovery: 44
#   models.gripper.detection.success: 59
#   models.gripper.detection.failure: 44
#   models.gripper.by_action.move-to-loc.cpt.success: 3759
#   models.gripper.by_action.move-to-loc.cpt.failure: 53
#   models.gripper.by_action.move-to-loc.detection.success: 24
#   models.gripper.by_action.move-to-loc.detection.failure: 17
#   models.gripper.by_action.observe.cpt.success: 3683
#   models.gripper.by_action.observe.cpt.failure: 1565
#   models.gripper.by_action.pick-up.cpt.success: 12911
#   models.gripper.by_action.pick-up.cpt.failure: 707
#   models.gripper.by_action.pick-up.detection.success: 17
#   models.gripper.by_action.pick-up.detection.failure: 22
#   models.gripper.by_action.put-down.cpt.success: 3713
#   models.gripper.by_action.put-down.cpt.failure: 0
#   models.gripper.by_action.put-down.detection.success: 9
#   models.gripper.by_action.put-down.detection.failure: 0
#   models.gripper.by_action.stack.cpt.success: 7678
#   models.gripper.by_action.stack.cpt.failure: 16
#   models.gripper.by_action.stack.detection.success: 9
#   models.gripper.by_action.stack.detection.failure: 5
#   models.gripper.tick_onset: 340
#   models.localization.cpt.success: 38357
#   models.localization.cpt.failure: 2252
#   models.localization.evidence_weight: 40609
#   models.localization.prior: 240
#   models.localization.onset: 556
#   models.localization.recovery: 58
#   models.localization.detection.success: 101
#   models.localization.detection.failure: 58
#   models.localization.by_action.move-to-loc.cpt.success: 3723
#   models.localization.by_action.move-to-loc.cpt.failure: 89
#   models.localization.by_action.move-to-loc.detection.success: 17
#   models.localization.by_action.move-to-loc.detection.failure: 24
#   models.localization.by_action.move-to-obj.cpt.success: 10133
#   models.localization.by_action.move-to-obj.cpt.failure: 104
#   models.localization.by_action.move-to-obj.detection.success: 31
#   models.localization.by_action.move-to-obj.detection.failure: 34
#   models.localization.by_action.observe.cpt.success: 3189
#   models.localization.by_action.observe.cpt.failure: 2059
#   models.localization.by_action.pick-up.cpt.success: 13618
#   models.localization.by_action.pick-up.cpt.failure: 0
#   models.localization.by_action.pick-up.detection.success: 39
#   models.localization.by_action.pick-up.detection.failure: 0
#   models.localization.by_action.stack.cpt.success: 7694
#   models.localization.by_action.stack.cpt.failure: 0
#   models.localization.by_action.stack.detection.success: 14
#   models.localization.by_action.stack.detection.failure: 0
#   models.localization.tick_onset: 320
#   models.external.cpt.success: 33709
#   models.external.cpt.failure: 3088
#   models.external.evidence_weight: 36797
#   models.external.prior: 240
#   models.external.onset: 477
#   models.external.recovery: 40
#   models.external.detection.success: 88
#   models.external.detection.failure: 30
#   models.external.by_action.move-to-obj.cpt.success: 9865
#   models.external.by_action.move-to-obj.cpt.failure: 372
#   models.external.by_action.move-to-obj.detection.success: 56
#   models.external.by_action.move-to-obj.detection.failure: 9
#   models.external.by_action.observe.cpt.success: 4345
#   models.external.by_action.observe.cpt.failure: 903
#   models.external.by_action.pick-up.cpt.success: 12297
#   models.external.by_action.pick-up.cpt.failure: 1321
#   models.external.by_action.pick-up.detection.success: 23
#   models.external.by_action.pick-up.detection.failure: 16
#   models.external.by_action.stack.cpt.success: 7202
#   models.external.by_action.stack.cpt.failure: 492
#   models.external.by_action.stack.detection.success: 9
#   models.external.by_action.stack.detection.failure: 5
#   models.external.tick_onset: 324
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
    by_action:  # the emissions within these actions
      move-to-obj:
        evidence_weight: 0.0469864218033
        cpt:
          success: {unobserved: 0.0103528896737, detected: 0.960658509833, displaced: 0.0185142284651, unrecognised: 0.00283310239543, missing: 0.00764126963233}
          failure: {unobserved: 0.0103528896737, detected: 0.109016866077, displaced: 0.000408338124611, unrecognised: 0.868136038955, missing: 0.0120858671691}
        detection:
          success: {effect: 0.0138053097345, pose: 0.69610619469, held: 0.0371681415929, grip: 0.0138053097345, still: 0.0863716814159, seen: 0.152743362832}
          failure: {effect: 0.0722222222222, pose: 0.00555555555556, held: 0.00555555555556, grip: 0.00555555555556, still: 0.0537037037037, seen: 0.857407407407}
      observe:
        evidence_weight: 0.0626905487805
        cpt:
          success: {unobserved: 0.413265987795, detected: 0.142095107698, displaced: 0.309840119085, unrecognised: 0.000914623199685, missing: 0.133884162222}
          failure: {unobserved: 0.413265987795, detected: 0.070179979389, displaced: 6.05173916354e-05, unrecognised: 0.515827824116, missing: 0.00066569130799}
      pick-up:
        evidence_weight: 0.043471875459
        cpt:
          success: {unobserved: 0.746124672214, detected: 0.240143791228, displaced: 0.00470999407195, unrecognised: 0.00543381530003, missing: 0.00358772718546}
          failure: {unobserved: 0.746124672214, detected: 0.0311455014493, displaced: 0.000102394260274, unrecognised: 0.221501095213, missing: 0.00112633686302}
        detection:
          success: {effect: 0.0384151246983, pose: 0.0410297666935, held: 0.724054706356, grip: 0.152051488335, still: 0.0299678197908, seen: 0.0144810941271}
          failure: {effect: 0.278571428571, pose: 0.0214285714286, held: 0.0214285714286, grip: 0.0214285714286, still: 0.207142857143, seen: 0.45}
      put-down:
        evidence_weight: 0.015082143819
        cpt:
          success: {unobserved: 0.978296421647, detected: 0.0179355316729, displaced: 0.0018186666169, unrecognised: 0.000593871328777, missing: 0.00135550873483}
          failure: {unobserved: 0.978296421647, detected: 0.00223378633625, displaced: 2.75776090895e-05, unrecognised: 0.0191388607081, missing: 0.000303353699984}
        detection:
          success: {effect: 0.115044247788, pose: 0.300884955752, held: 0.309734513274, grip: 0.115044247788, still: 0.0530973451327, seen: 0.106194690265}
          failure: {effect: 0.73, pose: 0.01, held: 0.01, grip: 0.01, still: 0.03, seen: 0.21}
      stack:
        evidence_weight: 0.0731739017416
        cpt:
          success: {unobserved: 0.666402251325, detected: 0.254957314645, displaced: 0.00786479341519, unrecognised: 0.0315237898439, missing: 0.0392518507704}
          failure: {unobserved: 0.666402251325, detected: 0.00868377889534, displaced: 0.000107207146856, unrecognised: 0.305683231882, missing: 0.0191235307505}
        detection:
          success: {effect: 0.377105338281, pose: 0.0582357978875, held: 0.188980873537, grip: 0.215815015701, still: 0.0102769055096, seen: 0.149586069084}
          failure: {effect: 0.55, pose: 0.0166666666667, held: 0.0166666666667, grip: 0.0166666666667, still: 0.05, seen: 0.35}
  gripper:
    prior: 0.0826446280992
    onset: 0.0758017492711
    recovery: 0.0217391304348
    tick_onset: 0.122807017544
    evidence_weight: 0.0324482910371
    cpt:
      success: {idle: 0.489955128017, holding: 0.501797495026, weak: 3.0773794617e-05, empty: 0.00643172307496, closed_empty: 0.00175410629317, off_command: 3.0773794617e-05}
      failure: {idle: 0.489955128017, holding: 0.124857985798, weak: 0.0280930468044, empty: 0.280306178115, closed_empty: 0.051816064106, off_command: 0.0249715971595}
    detection:  # P(the check that found the failure | latent at the failed action)
      success: {effect: 0.261538461538, pose: 0.384615384615, held: 0.246153846154, grip: 0.0153846153846, still: 0.0461538461538, seen: 0.0461538461538}
      failure: {effect: 0.04, pose: 0.02, held: 0.6, grip: 0.3, still: 0.02, seen: 0.02}
    by_action:  # the emissions within these actions
      move-to-loc:
        evidence_weight: 0.0291185729276
        cpt:
          success: {idle: 0.0433291805788, holding: 0.956043927044, weak: 1.41276134698e-06, empty: 0.000543539458007, closed_empty: 8.05273967781e-05, off_command: 1.41276134698e-06}
          failure: {idle: 0.0433291805788, holding: 0.247346414009, weak: 0.0467234552388, empty: 0.570391651739, closed_empty: 0.0622225347159, off_command: 0.0299867637185}
        detection:
          success: {effect: 0.0523076923077, pose: 0.876923076923, held: 0.0492307692308, grip: 0.00307692307692, still: 0.00923076923077, seen: 0.00923076923077}
          failure: {effect: 0.0104347826087, pose: 0.00521739130435, held: 0.678260869565, grip: 0.295652173913, still: 0.00521739130435, seen: 0.00521739130435}
      observe:
        evidence_weight: 0.0356326219512
        cpt:
          success: {idle: 0.668799526188, holding: 0.271004926205, weak: 1.67478244744e-06, empty: 0.0600967354424, closed_empty: 9.54625995039e-05, off_command: 1.67478244744e-06}
          failure: {idle: 0.668799526188, holding: 0.0820161110251, weak: 0.0199062345656, empty: 0.185948124529, closed_empty: 0.0412501876265, off_command: 0.00207981606542}
      pick-up:
        evidence_weight: 0.0384784843589
        cpt:
          success: {idle: 0.592243486871, holding: 0.403497411702, weak: 4.21309919174e-07, empty: 8.80537731074e-05, closed_empty: 0.00417020503332, off_command: 4.21309919174e-07}
          failure: {idle: 0.592243486871, holding: 0.0853419798227, weak: 0.010789763216, empty: 0.201126551245, closed_empty: 0.0199011188206, off_command: 0.0905971000242}
        detection:
          success: {effect: 0.0682274247492, pose: 0.100334448161, held: 0.716387959866, grip: 0.00401337792642, still: 0.0989966555184, seen: 0.0120401337793}
          failure: {effect: 0.0442857142857, pose: 0.00428571428571, held: 0.664285714286, grip: 0.278571428571, still: 0.00428571428571, seen: 0.00428571428571}
      put-down:
        evidence_weight: 0.0312415836251
        cpt:
          success: {idle: 0.577589822314, holding: 0.421496853272, weak: 1.47436180646e-06, empty: 0.000826337066906, closed_empty: 8.40386229681e-05, off_command: 1.47436180646e-06}
          failure: {idle: 0.577589822314, holding: 0.103405184256, weak: 0.0232661664576, empty: 0.232144638655, closed_empty: 0.0429131514663, off_command: 0.0206810368512}
        detection:
          success: {effect: 0.704615384615, pose: 0.153846153846, held: 0.0984615384615, grip: 0.00615384615385, still: 0.0184615384615, seen: 0.0184615384615}
          failure: {effect: 0.04, pose: 0.02, held: 0.6, grip: 0.3, still: 0.02, seen: 0.02}
      stack:
        evidence_weight: 0.0218351962568
        cpt:
          success: {idle: 0.375652620019, holding: 0.623900447227, weak: 7.21474836375e-07, empty: 0.000404365738129, closed_empty: 4.11240656734e-05, off_command: 7.21474836375e-07}
          failure: {idle: 0.375652620019, holding: 0.170289557775, weak: 0.0463803974646, empty: 0.327314882279, closed_empty: 0.0542283823121, off_command: 0.0261341601504}
        detection:
          success: {effect: 0.571282051282, pose: 0.153846153846, held: 0.0984615384615, grip: 0.00615384615385, still: 0.0184615384615, seen: 0.151794871795}
          failure: {effect: 0.0218181818182, pose: 0.0109090909091, held: 0.509090909091, grip: 0.436363636364, still: 0.0109090909091, seen: 0.0109090909091}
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
    by_action:  # the emissions within these actions
      move-to-loc:
        evidence_weight: 0.0346274921301
        cpt:
          success: {no_reference: 0.00163625469106, consistent: 0.997904452648, common_shift: 4.04663137784e-06, partial_shift: 0.000455246030007}
          failure: {no_reference: 0.00163625469106, consistent: 0.0142767525629, common_shift: 0.696287178766, partial_shift: 0.287799813981}
        detection:
          success: {effect: 0.0219422998781, pose: 0.00243803331979, held: 0.631450629825, grip: 0.253961804145, still: 0.0170662332385, seen: 0.0731409995937}
          failure: {effect: 0.003125, pose: 0.98125, held: 0.003125, grip: 0.003125, still: 0.00625, seen: 0.003125}
      move-to-obj:
        evidence_weight: 0.0317475822995
        cpt:
          success: {no_reference: 0.000638588516123, consistent: 0.99782716851, common_shift: 1.52452053494e-06, partial_shift: 0.00153271845321}
          failure: {no_reference: 0.000638588516123, consistent: 0.00948227641376, common_shift: 0.619926729029, partial_shift: 0.369952406041}
        detection:
          success: {effect: 0.0136398080323, pose: 0.00151553422581, held: 0.0681990401617, grip: 0.0227330133872, still: 0.118716847689, seen: 0.775195756504}
          failure: {effect: 0.00234375, pose: 0.9609375, held: 0.00234375, grip: 0.00234375, still: 0.0296875, seen: 0.00234375}
      observe:
        evidence_weight: 0.0455411585366
        cpt:
          success: {no_reference: 0.0129275963577, consistent: 0.900791986416, common_shift: 0.00091047108276, partial_shift: 0.0853699461431}
          failure: {no_reference: 0.0129275963577, consistent: 0.00017656579316, common_shift: 0.665636434046, partial_shift: 0.321259403803}
      pick-up:
        evidence_weight: 0.0181377588486
        cpt:
          success: {no_reference: 0.0292221355443, consistent: 0.967815446843, common_shift: 1.13904036425e-06, partial_shift: 0.00296127857221}
          failure: {no_reference: 0.0292221355443, consistent: 0.00258300096973, common_shift: 0.651346744533, partial_shift: 0.316848118953}
        detection:
          success: {effect: 0.0334371754933, pose: 0.001246105919, held: 0.722741433022, grip: 0.152024922118, still: 0.0531671858775, seen: 0.0373831775701}
          failure: {effect: 0.015625, pose: 0.90625, held: 0.015625, grip: 0.015625, still: 0.03125, seen: 0.015625}
      stack:
        evidence_weight: 0.0179360540681
        cpt:
          success: {no_reference: 0.00359360064801, consistent: 0.98152165758, common_shift: 1.99852870869e-06, partial_shift: 0.0148827432429}
          failure: {no_reference: 0.00359360064801, consistent: 0.0026511921934, common_shift: 0.668542298102, partial_shift: 0.325212909057}
        detection:
          success: {effect: 0.37523364486, pose: 0.00280373831776, held: 0.226168224299, grip: 0.192056074766, still: 0.0196261682243, seen: 0.184112149533}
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
    by_action:  # the emissions within these actions
      move-to-obj:
        evidence_weight: 0.0573410178763
        cpt:
          success: {no_reference: 0.00427324272963, as_expected: 0.965609971936, displaced: 0.00438350044754, gone: 0.0202652140027, all_shifted: 0.00546807088414}
          failure: {no_reference: 0.00427324272963, as_expected: 0.632587445529, displaced: 0.262517638981, gone: 0.100547519721, all_shifted: 7.41530396569e-05}
        detection:
          success: {effect: 0.00514756348662, pose: 0.567261496225, held: 0.0185312285518, grip: 0.0102951269732, still: 0.0363761153054, seen: 0.362388469458}
          failure: {effect: 0.0555555555556, pose: 0.0111111111111, held: 0.177777777778, grip: 0.0111111111111, still: 0.255555555556, seen: 0.488888888889}
      observe:
        evidence_weight: 0.0571646341463
        cpt:
          success: {no_reference: 0.335085176497, as_expected: 0.306297556891, displaced: 0.155716984153, gone: 0.0572046935688, all_shifted: 0.145695588891}
          failure: {no_reference: 0.335085176497, as_expected: 0.0474704647692, displaced: 0.191925723528, gone: 0.425491975901, all_shifted: 2.66593041561e-05}
      pick-up:
        evidence_weight: 0.0309883977089
        cpt:
          success: {no_reference: 0.558279155102, as_expected: 0.438648267575, displaced: 0.00227863454047, gone: 0.000681111288809, all_shifted: 0.000112831493254}
          failure: {no_reference: 0.558279155102, as_expected: 0.292236290505, displaced: 0.0695591588288, gone: 0.0798831779619, all_shifted: 4.22176021225e-05}
        detection:
          success: {effect: 0.0454878943507, pose: 0.074834922964, held: 0.556859867938, grip: 0.228906823184, still: 0.0432868672047, seen: 0.050623624358}
          failure: {effect: 0.0378787878788, pose: 0.00757575757576, held: 0.80303030303, grip: 0.00757575757576, still: 0.0833333333333, seen: 0.0606060606061}
      stack:
        evidence_weight: 0.144918118014
        cpt:
          success: {no_reference: 0.178234644786, as_expected: 0.701415416883, displaced: 0.00427231289763, gone: 0.115879434496, all_shifted: 0.000198190937388}
          failure: {no_reference: 0.178234644786, as_expected: 0.249846260746, displaced: 0.258562655636, gone: 0.313283402951, all_shifted: 7.30358802998e-05}
        detection:
          success: {effect: 0.221276595745, pose: 0.144680851064, held: 0.209929078014, grip: 0.242553191489, still: 0.0170212765957, seen: 0.164539007092}
          failure: {effect: 0.439393939394, pose: 0.0151515151515, held: 0.242424242424, grip: 0.0151515151515, still: 0.0757575757576, seen: 0.212121212121}
